// The distance between two small simplices (a point, a segment or a
// triangle each): the length of the shortest segment joining a point of
// one to a point of the other. The contact detection measures with it how
// far a contact element's two sides really are apart when the foot of its
// normal lies outside a side (include/pfem/contact/contact.h, Contact::
// detect).
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pfem
{
  using namespace dealii;

  namespace simplex
  {
    /**
     * Distance between the convex hulls of a and b, each of 1 to 3 points
     * (in 2D: 1 or 2). The minimum over all pairs of faces (vertex, edge,
     * triangle) of a and of b of the distance between their affine hulls,
     * taken only where the closest points of the two hulls lie in both
     * faces (all barycentric coordinates >= 0): the closest pair of points
     * of two convex polytopes lies in the relative interior of some pair of
     * faces, so this minimum is the distance. Degenerate pairs (parallel
     * edges, a collapsed triangle) are skipped; their lower-dimensional
     * faces give the same distance.
     */
    template <int dim>
    double
      hull_distance(const std::vector<Point<dim>> &a,
                    const std::vector<Point<dim>> &b)
    {
      double             best = std::numeric_limits<double>::max();
      const unsigned int na = a.size(), nb = b.size();
      // every non-empty subset of a's and b's points (bit masks)
      for (unsigned int ma = 1; ma < (1u << na); ++ma)
        for (unsigned int mb = 1; mb < (1u << nb); ++mb)
          {
            std::vector<Point<dim>> fa, fb;
            for (unsigned int i = 0; i < na; ++i)
              if (ma & (1u << i))
                fa.push_back(a[i]);
            for (unsigned int j = 0; j < nb; ++j)
              if (mb & (1u << j))
                fb.push_back(b[j]);
            // x(t) = fa0 + sum_i t_i (fa_i - fa0) - fb0 - sum_j s_j (fb_j -
            // fb0): unknowns u = (t_1.., s_1..), columns c_k; minimise
            // |r + C u|^2 with r = fa0 - fb0.
            std::vector<Tensor<1, dim>> c;
            for (unsigned int i = 1; i < fa.size(); ++i)
              c.push_back(fa[i] - fa[0]);
            for (unsigned int j = 1; j < fb.size(); ++j)
              c.push_back(fb[0] - fb[j]);
            const Tensor<1, dim> r = fa[0] - fb[0];
            const unsigned int   n = c.size();
            if (n > 3)
              continue;
            // normal equations (C^T C) u = -C^T r, solved by Gauss-Jordan
            double m[3][4];
            double scale = 0.;
            for (unsigned int k = 0; k < n; ++k)
              {
                for (unsigned int l = 0; l < n; ++l)
                  m[k][l] = c[k] * c[l];
                m[k][n] = -(c[k] * r);
                scale   = std::max(scale, m[k][k]);
              }
            bool singular = false;
            for (unsigned int k = 0; k < n && !singular; ++k)
              {
                unsigned int pivot = k;
                for (unsigned int l = k + 1; l < n; ++l)
                  if (std::abs(m[l][k]) > std::abs(m[pivot][k]))
                    pivot = l;
                if (!(std::abs(m[pivot][k]) > 1e-12 * scale))
                  {
                    singular = true;
                    break;
                  }
                for (unsigned int l = 0; l <= n; ++l)
                  std::swap(m[k][l], m[pivot][l]);
                for (unsigned int l = 0; l < n; ++l)
                  if (l != k)
                    {
                      const double f = m[l][k] / m[k][k];
                      for (unsigned int q = k; q <= n; ++q)
                        m[l][q] -= f * m[k][q];
                    }
              }
            if (singular)
              continue;
            double u[3] = {0., 0., 0.};
            for (unsigned int k = 0; k < n; ++k)
              u[k] = m[k][n] / m[k][k];
            // barycentric coordinates of both closest points must be >= 0
            const double       tol   = 1e-12;
            double             sum_t = 0., sum_s = 0.;
            bool               inside = true;
            const unsigned int n_t    = fa.size() - 1;
            for (unsigned int k = 0; k < n; ++k)
              {
                inside = inside && u[k] >= -tol;
                (k < n_t ? sum_t : sum_s) += u[k];
              }
            if (!inside || sum_t > 1. + tol || sum_s > 1. + tol)
              continue;
            Tensor<1, dim> x = r;
            for (unsigned int k = 0; k < n; ++k)
              x += u[k] * c[k];
            best = std::min(best, x.norm());
          }
      return best;
    }
  } // namespace simplex
} // namespace pfem
