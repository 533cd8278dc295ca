// Small helpers shared by the step modules' report lines.
#pragma once

#include <deal.II/base/tensor.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace pfem
{
  using namespace dealii;

  /// A vector is known to about this times its largest component: the
  /// solvers' tolerances (Newton 1e-8 relative, the linear solve 1e-10 or
  /// below) and the round-off of its sums bound it there. A component is
  /// printed no finer than the decade above that absolute resolution: one
  /// below it as 0, a small one with fewer than 8 significant digits (-0.1089
  /// of a vector of 1.1e5, not -0.10887545, whose last digits are the order of
  /// a sum and differ between runs on 1 and 2 ranks). The expected outputs
  /// of the tests then compare every printed number relatively
  /// (tests/numdiff.in).
  constexpr double printed_round_off = 1e-10;

  /// Significant digits of x printed at the absolute resolution
  /// `resolution`: down to the decade above it (a margin of 10 against a
  /// digit that rounds either way), 8 at most, at least 1; 0 when
  /// |x| <= resolution (then x is printed as 0).
  inline int
    printed_digits(const double x, const double resolution)
  {
    if (!(std::abs(x) > resolution))
      return 0;
    if (!(resolution > 0.))
      return 8;
    const int leading = static_cast<int>(std::floor(std::log10(std::abs(x))));
    const int last    = static_cast<int>(std::floor(std::log10(resolution)));
    return std::clamp(leading - last, 1, 8);
  }

  /// "(x, y[, z])" with 8 significant digits, each component no finer than
  /// printed_round_off times the largest (round-off components as 0).
  template <int dim>
  std::string
    format_vector(const Tensor<1, dim> &v)
  {
    double largest = 0.;
    for (unsigned int d = 0; d < dim; ++d)
      largest = std::max(largest, std::abs(v[d]));
    const double       resolution = printed_round_off * largest;
    std::ostringstream s;
    s << "(";
    for (unsigned int d = 0; d < dim; ++d)
      {
        const int digits = printed_digits(v[d], resolution);
        s << (d ? ", " : "") << std::setprecision(std::max(digits, 1))
          << (digits == 0 ? 0. : v[d]);
      }
    s << ")";
    return s.str();
  }

  /// The column-name suffix of axis d: 'x', 'y', 'z'.
  inline char
    axis_name(const unsigned int d)
  {
    return "xyz"[d];
  }
} // namespace pfem
