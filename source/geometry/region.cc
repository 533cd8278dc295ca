// Region predicates: the text forms of region.h and the inside test.

#include <pfem/core/input.h>
#include <pfem/geometry/region.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace pfem
{
  namespace
  {
    std::string
      lower(std::string s)
    {
      std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) {
        return std::tolower(c);
      });
      return s;
    }

    [[noreturn]] void
      fail(const std::string &text, const std::string &reason)
    {
      throw std::invalid_argument("Region '" + text + "': " + reason);
    }

    /// "a, b, c" -> numbers; throws naming the piece that is not a number.
    std::vector<double>
      numbers_of(const std::string &list, const std::string &text)
    {
      std::vector<double> result;
      for (const std::string &piece : split_trimmed(list, ','))
        {
          const char  *begin = piece.c_str();
          char        *end   = nullptr;
          const double v     = std::strtod(begin, &end);
          if (piece.empty() || *end != '\0' || !std::isfinite(v))
            fail(text, "'" + piece + "' is not a finite number");
          result.push_back(v);
        }
      return result;
    }
  } // namespace

  template <int dim>
  Region<dim>
    Region<dim>::parse(const std::string &input)
  {
    Region<dim>       r;
    const std::string text = Utilities::trim(input);
    r.text                 = text;
    if (lower(text) == "everywhere")
      {
        r.kind = Kind::everywhere;
        return r;
      }

    const std::size_t open  = text.find('(');
    const std::size_t close = text.rfind(')');
    const std::string forms =
      "expected box(...), ball(...), half-space(...), everywhere, or "
      "(for a boundary condition's Region) boundary id(N)";
    if (open == std::string::npos)
      fail(text, forms);
    const std::string name = lower(Utilities::trim(text.substr(0, open)));
    if (name != "box" && name != "ball" && name != "half-space")
      fail(text, "unknown region '" + name + "': " + forms);
    if (close == std::string::npos || close < open)
      fail(text, name + "(...) has no closing ')'");
    if (!Utilities::trim(text.substr(close + 1)).empty())
      fail(text, "unexpected text after ')'");

    const std::string inside    = text.substr(open + 1, close - open - 1);
    const std::size_t semicolon = inside.find(';');
    const std::string d         = std::to_string(dim);
    const std::string usage =
      (name == "box") ? "box(...) needs two corners of " + d +
                          " coordinates each, separated by ';'" :
      (name == "ball") ? "ball(...) needs a center of " + d +
                           " coordinates and a radius > 0, "
                           "separated by ';'" :
                         "half-space(...) needs a point and a normal of " + d +
                           " coordinates each, separated by ';'";
    if (semicolon == std::string::npos ||
        inside.find(';', semicolon + 1) != std::string::npos)
      fail(text, usage);
    const std::vector<double> a = numbers_of(inside.substr(0, semicolon), text);
    const std::vector<double> b =
      numbers_of(inside.substr(semicolon + 1), text);
    const unsigned int n_b = (name == "ball") ? 1 : dim;
    if (a.size() != dim || b.size() != n_b)
      fail(text, usage);

    for (unsigned int i = 0; i < dim; ++i)
      r.p0[i] = a[i];
    if (name == "box")
      {
        r.kind = Kind::box;
        for (unsigned int i = 0; i < dim; ++i)
          {
            r.p1[i] = b[i];
            if (r.p1[i] < r.p0[i])
              fail(text,
                   "box(...) needs the first corner below the second on "
                   "every axis");
          }
        // A box may be flat (it then selects a line or a plane); its
        // tolerance is then relative to how far it is from the origin,
        // which sets the round-off of the coordinates it is compared with.
        r.scale =
          std::max(r.p0.distance(r.p1), std::max(r.p0.norm(), r.p1.norm()));
      }
    else if (name == "ball")
      {
        r.kind   = Kind::ball;
        r.radius = b[0];
        if (!(r.radius > 0.))
          fail(text, usage);
        r.scale = r.radius;
      }
    else
      {
        r.kind = Kind::half_space;
        for (unsigned int i = 0; i < dim; ++i)
          r.normal[i] = b[i];
        if (!(r.normal.norm() > 0.))
          fail(text, "half-space(...) needs a nonzero normal");
        r.normal /= r.normal.norm();
        // A half-space has no size: its point's distance from the origin
        // sets the round-off of (x - p).n.
        r.scale = r.p0.norm();
      }
    // A region at the origin with no extent (a point box at 0, a plane
    // through 0): nothing to be relative to, so the tolerance is taken
    // relative to 1 m.
    if (!(r.scale > 0.))
      r.scale = 1.;
    return r;
  }

  template <int dim>
  bool
    Region<dim>::contains(const Point<dim> &x) const
  {
    const double tol = tolerance * scale;
    switch (kind)
      {
        case Kind::everywhere:
          return true;
        case Kind::box:
          for (unsigned int i = 0; i < dim; ++i)
            if (x[i] < p0[i] - tol || x[i] > p1[i] + tol)
              return false;
          return true;
        case Kind::ball:
          return x.distance(p0) <= radius + tol;
        case Kind::half_space:
          return (x - p0) * normal >= -tol;
      }
    return false;
  }

  template class Region<2>;
  template class Region<3>;
} // namespace pfem
