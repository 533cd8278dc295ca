// The test of Meshing/Reuse Delaunay (§2.3): whether a body's elements of
// the last remesh are still a Delaunay tessellation of the moved particles.
#include <pfem/meshing/alpha_shape_mesher.h>

#include "mesher_internal.h"

#include <algorithm>
#include <vector>

namespace pfem
{
  using meshing_internal::Facet;
  using meshing_internal::sorted_facets;
  using meshing_internal::vertices_of;

  namespace
  {
    /// Centre of the circumscribed circle / sphere; infinite coordinates
    /// for a degenerate simplex.
    template <int dim>
    Point<dim>
      circumcentre(const std::array<Point<dim>, dim + 1> &x);

    template <>
    Point<2>
      circumcentre<2>(const std::array<Point<2>, 3> &x)
    {
      const Tensor<1, 2> a = x[1] - x[0], b = x[2] - x[0];
      const double       d  = 2. * (a[0] * b[1] - a[1] * b[0]);
      const double       aa = a.norm_square(), bb = b.norm_square();
      return x[0] + Tensor<1, 2>({(b[1] * aa - a[1] * bb) / d,
                                  (a[0] * bb - b[0] * aa) / d});
    }

    template <>
    Point<3>
      circumcentre<3>(const std::array<Point<3>, 4> &x)
    {
      const Tensor<1, 3> a = x[1] - x[0], b = x[2] - x[0], c = x[3] - x[0];
      const Tensor<1, 3> bc = cross_product_3d(b, c);
      const double       d  = 2. * (a * bc);
      return x[0] +
             (a.norm_square() * bc + b.norm_square() * cross_product_3d(c, a) +
              c.norm_square() * cross_product_3d(a, b)) /
               d;
    }
  } // namespace

  template <int dim>
  DelaunayDefect
    still_delaunay(const std::vector<std::array<unsigned int, dim + 1>> &cells,
                   const ParticleCloud<dim>                             &cloud,
                   const double tolerance,
                   double      &worst)
  {
    worst                     = 0.;
    const std::size_t       n = cells.size();
    std::vector<Point<dim>> centre(n);
    std::vector<double>     radius(n);
    for (std::size_t c = 0; c < n; ++c)
      {
        const auto x = vertices_of<dim>(cells[c], cloud);
        if (!(simplex::signed_volume<dim>(x) > 0.))
          return DelaunayDefect::inverted;
        centre[c] = circumcentre<dim>(x);
        radius[c] = centre[c].distance(x[0]);
      }

    const std::vector<Facet<dim>> facets = sorted_facets<dim>(
      n, [&](const std::size_t c) -> const auto & { return cells[c]; });

    // the relative amount by which node e lies inside the circumsphere of c
    auto violation = [&](const unsigned int c, const unsigned int e) {
      return 1. - cloud.position[e].distance(centre[c]) / radius[c];
    };
    std::vector<const Facet<dim> *> hull;
    for (std::size_t i = 0; i < facets.size();)
      {
        std::size_t j = i + 1;
        while (j < facets.size() && facets[j].key == facets[i].key)
          ++j;
        if (j == i + 1)
          hull.push_back(&facets[i]);
        else if (j == i + 2)
          {
            const Facet<dim> &a = facets[i], &b = facets[i + 1];
            const double      v =
              std::max(violation(a.cell, cells[b.cell][b.opposite]),
                       violation(b.cell, cells[a.cell][a.opposite]));
            worst = std::max(worst, v);
            if (!(v <= tolerance))
              return DelaunayDefect::not_delaunay;
          }
        else
          return DelaunayDefect::non_manifold;
        i = j;
      }

    // Local convexity of the hull: across each ridge (the dim - 1 nodes two
    // hull facets share) the far node of each facet lies on the inner side
    // of the other's plane, to the tolerance.
    std::vector<Tensor<1, dim>> outward(hull.size());
    for (std::size_t h = 0; h < hull.size(); ++h)
      {
        std::array<Point<dim>, dim> y;
        for (unsigned int m = 0; m < dim; ++m)
          y[m] = cloud.position[hull[h]->key[m]];
        Tensor<1, dim> normal = simplex::facet_normal<dim>(y);
        if (normal *
              (y[0] - cloud.position[cells[hull[h]->cell][hull[h]->opposite]]) <
            0.)
          normal = -normal;
        outward[h] = normal / normal.norm();
      }
    struct Ridge
    {
      std::array<unsigned int, dim - 1> key;
      unsigned int                      facet;
      unsigned int                      far;
    };
    std::vector<Ridge> ridges;
    ridges.reserve(hull.size() * dim);
    for (std::size_t h = 0; h < hull.size(); ++h)
      for (unsigned int k = 0; k < dim; ++k)
        {
          Ridge        r;
          unsigned int m = 0;
          for (unsigned int l = 0; l < dim; ++l)
            if (l != k)
              r.key[m++] = hull[h]->key[l];
          r.facet = h;
          r.far   = hull[h]->key[k];
          ridges.push_back(r);
        }
    std::sort(ridges.begin(), ridges.end(), [](const Ridge &a, const Ridge &b) {
      return a.key < b.key;
    });
    for (std::size_t i = 0; i < ridges.size(); i += 2)
      {
        if (i + 1 >= ridges.size() || ridges[i + 1].key != ridges[i].key ||
            (i + 2 < ridges.size() && ridges[i + 2].key == ridges[i].key))
          return DelaunayDefect::open_hull;
        for (unsigned int s = 0; s < 2; ++s)
          {
            const Ridge      &a = ridges[i + s], &b = ridges[i + 1 - s];
            const Point<dim> &w = cloud.position[b.far];
            const Point<dim> &o = cloud.position[a.key[0]];
            if (!(outward[a.facet] * (w - o) <= tolerance * w.distance(o)))
              return DelaunayDefect::concave_hull;
          }
      }
    return DelaunayDefect::none;
  }

  template DelaunayDefect
    still_delaunay<2>(const std::vector<std::array<unsigned int, 3>> &,
                      const ParticleCloud<2> &,
                      const double,
                      double &);
  template DelaunayDefect
    still_delaunay<3>(const std::vector<std::array<unsigned int, 4>> &,
                      const ParticleCloud<3> &,
                      const double,
                      double &);
} // namespace pfem
