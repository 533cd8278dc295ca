// Small geometric measures of one simplex (triangle / tetrahedron) used by
// the mesher's tests of §2.3 and by the particle refinement.
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pfem
{
  using namespace dealii;

  namespace simplex
  {
    /// Signed measure (area / volume): positive for positive orientation.
    template <int dim>
    double
      signed_volume(const std::array<Point<dim>, dim + 1> &x);

    template <>
    inline double
      signed_volume<2>(const std::array<Point<2>, 3> &x)
    {
      const Tensor<1, 2> a = x[1] - x[0], b = x[2] - x[0];
      return 0.5 * (a[0] * b[1] - a[1] * b[0]);
    }

    template <>
    inline double
      signed_volume<3>(const std::array<Point<3>, 4> &x)
    {
      const Tensor<1, 3> a = x[1] - x[0], b = x[2] - x[0], c = x[3] - x[0];
      return a * cross_product_3d(b, c) / 6.;
    }

    /// Radius of the circumscribed circle / sphere (R^(e) of Eq. 2);
    /// infinite for a degenerate simplex.
    template <int dim>
    double
      circumradius(const std::array<Point<dim>, dim + 1> &x);

    template <>
    inline double
      circumradius<2>(const std::array<Point<2>, 3> &x)
    {
      const Tensor<1, 2> a = x[1] - x[0], b = x[2] - x[0];
      const double       d = 2. * (a[0] * b[1] - a[1] * b[0]);
      if (d == 0.)
        return std::numeric_limits<double>::infinity();
      const double aa = a.norm_square(), bb = b.norm_square();
      const double ox = (b[1] * aa - a[1] * bb) / d;
      const double oy = (a[0] * bb - b[0] * aa) / d;
      return std::sqrt(ox * ox + oy * oy);
    }

    template <>
    inline double
      circumradius<3>(const std::array<Point<3>, 4> &x)
    {
      const Tensor<1, 3> a = x[1] - x[0], b = x[2] - x[0], c = x[3] - x[0];
      const Tensor<1, 3> bc = cross_product_3d(b, c);
      const double       d  = 2. * (a * bc);
      if (d == 0.)
        return std::numeric_limits<double>::infinity();
      const Tensor<1, 3> o =
        (a.norm_square() * bc + b.norm_square() * cross_product_3d(c, a) +
         c.norm_square() * cross_product_3d(a, b)) /
        d;
      return o.norm();
    }

    /// Root mean square of the dim(dim+1)/2 edge lengths.
    template <int dim>
    double
      rms_edge_length(const std::array<Point<dim>, dim + 1> &x)
    {
      double       s = 0;
      unsigned int n = 0;
      for (unsigned int i = 0; i <= dim; ++i)
        for (unsigned int j = i + 1; j <= dim; ++j, ++n)
          s += x[i].distance_square(x[j]);
      return std::sqrt(s / n);
    }

    /// Longest edge length.
    template <int dim>
    double
      longest_edge(const std::array<Point<dim>, dim + 1> &x)
    {
      double s = 0;
      for (unsigned int i = 0; i <= dim; ++i)
        for (unsigned int j = i + 1; j <= dim; ++j)
          s = std::max(s, x[i].distance_square(x[j]));
      return std::sqrt(s);
    }

    /// Shape quality |V| / l_rms^dim normalised by the regular simplex:
    /// 1 for the equilateral triangle / regular tetrahedron, 0 for a
    /// degenerate simplex. It vanishes for every kind of sliver (unlike the
    /// radius ratio alone it needs no circumcentre) and is what the "Sliver
    /// threshold" compares against. Reference values: right isosceles
    /// triangle 0.866, Kuhn tetrahedron of a cube 0.657, the worst
    /// tetrahedron spanned by cube vertices 0.570.
    template <int dim>
    double
      quality(const std::array<Point<dim>, dim + 1> &x)
    {
      // |V| / l^dim of the regular simplex of edge l: sqrt(3)/4 (triangle),
      // 1/(6 sqrt(2)) (tetrahedron).
      constexpr double regular =
        (dim == 2) ? 0.4330127018922193 : 0.11785113019775792;
      const double l = rms_edge_length<dim>(x);
      if (l == 0.)
        return 0.;
      return std::abs(signed_volume<dim>(x)) / (regular * std::pow(l, dim));
    }

    template <int dim>
    Point<dim>
      centroid(const std::array<Point<dim>, dim + 1> &x)
    {
      Point<dim> c;
      for (const auto &p : x)
        c += p / (dim + 1.);
      return c;
    }

    /// Right-hand normal of a facet (segment (a, b) in 2D: (b-a) rotated by
    /// -90 degrees; triangle (a, b, c) in 3D: (b-a) x (c-a)). Its length is
    /// proportional to the facet's measure (length, twice the area).
    template <int dim>
    Tensor<1, dim>
      facet_normal(const std::array<Point<dim>, dim> &y);

    template <>
    inline Tensor<1, 2>
      facet_normal<2>(const std::array<Point<2>, 2> &y)
    {
      const Tensor<1, 2> t = y[1] - y[0];
      Tensor<1, 2>       n;
      n[0] = t[1];
      n[1] = -t[0];
      return n;
    }

    template <>
    inline Tensor<1, 3>
      facet_normal<3>(const std::array<Point<3>, 3> &y)
    {
      return cross_product_3d(y[1] - y[0], y[2] - y[0]);
    }
    /// Area vector of a facet: its outward measure times its unit normal
    /// (2D: the segment's length times the right-hand normal; 3D: the
    /// triangle's area times it), and in dA[m] its derivative with respect
    /// to the position of node m: dA_i / dy_m,j = dA[m][i][j]. A uniform
    /// pressure p gives each node the force -p A / dim (P1), whose
    /// derivative is the follower load's tangent.
    template <int dim>
    Tensor<1, dim>
      facet_area_vector(const std::array<Point<dim>, dim> &y,
                        std::array<Tensor<2, dim>, dim>   &dA);

    template <>
    inline Tensor<1, 2>
      facet_area_vector<2>(const std::array<Point<2>, 2> &y,
                           std::array<Tensor<2, 2>, 2>   &dA)
    {
      // A = (t_1, -t_0), t = y_1 - y_0: dA / dy_1 = J, dA / dy_0 = -J
      Tensor<2, 2> J;
      J[0][1] = 1.;
      J[1][0] = -1.;
      dA[1]   = J;
      dA[0]   = -J;
      return facet_normal<2>(y);
    }

    template <>
    inline Tensor<1, 3>
      facet_area_vector<3>(const std::array<Point<3>, 3> &y,
                           std::array<Tensor<2, 3>, 3>   &dA)
    {
      // A = (y_0 x y_1 + y_1 x y_2 + y_2 x y_0) / 2: dA / dy_0 = [y_2 -
      // y_1]_x / 2, and cyclically, with [v]_x w = v x w
      auto cross_matrix = [](const Tensor<1, 3> &v) {
        Tensor<2, 3> m;
        m[0][1] = -v[2];
        m[0][2] = v[1];
        m[1][0] = v[2];
        m[1][2] = -v[0];
        m[2][0] = -v[1];
        m[2][1] = v[0];
        return 0.5 * m;
      };
      dA[0] = cross_matrix(y[2] - y[1]);
      dA[1] = cross_matrix(y[0] - y[2]);
      dA[2] = cross_matrix(y[1] - y[0]);
      return 0.5 * facet_normal<3>(y);
    }
  } // namespace simplex
} // namespace pfem
