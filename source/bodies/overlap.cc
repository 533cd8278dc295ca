// Checks of the bodies at setup: particles of one body inside the initial
// mesh of another (find_interpenetration), and the rigid-body motions that
// a body's constraints leave free (free_rigid_motion).
#include <pfem/bodies/overlap.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace pfem
{
  namespace
  {
    /// Barycentric coordinates above this count as inside an element.
    constexpr double inside_tolerance = 1e-6;

    /// One body's initial mesh prepared for the test of points: its
    /// bounding box, a grid of buckets of its elements (about two mean
    /// element edges wide, at most 512 a direction) and its surface
    /// particles.
    template <int dim>
    class HostMesh
    {
    public:
      HostMesh(const ParticleCloud<dim>                             &cloud,
               const std::vector<std::array<unsigned int, dim + 1>> &cells,
               const std::vector<unsigned int>                      &mine)
          : cloud(cloud)
          , cells(cells)
          , lo(cloud.position[cells[mine[0]][0]])
          , hi(lo)
      {
        const double edge = bound_and_find_surface(mine);
        fill_buckets(mine, edge);
      }

      /// Whether x lies strictly inside an element (all barycentric
      /// coordinates above inside_tolerance).
      bool
        contains(const Point<dim> &x) const
      {
        bool outside = false;
        for (unsigned int d = 0; d < dim; ++d)
          outside = outside || x[d] <= lo[d] || x[d] >= hi[d];
        if (outside)
          return false;
        std::size_t index = 0, stride = 1;
        for (unsigned int d = 0; d < dim; ++d)
          {
            index += stride * bucket_index(x, d);
            stride *= n_buckets[d];
          }
        for (const unsigned int c : buckets[index])
          {
            const Point<dim> &x0 = cloud.position[cells[c][0]];
            Tensor<2, dim>    J;
            for (unsigned int v = 1; v < dim + 1; ++v)
              for (unsigned int d = 0; d < dim; ++d)
                J[d][v - 1] = cloud.position[cells[c][v]][d] - x0[d];
            if (!(std::abs(determinant(J)) > 0.))
              continue;
            const Tensor<1, dim> lambda = invert(J) * (x - x0);
            double               rest   = 1.;
            double               least  = 1.;
            for (unsigned int d = 0; d < dim; ++d)
              {
                rest -= lambda[d];
                least = std::min(least, lambda[d]);
              }
            least = std::min(least, rest);
            if (least > inside_tolerance)
              return true;
          }
        return false;
      }

      /// The distance from x to the nearest surface particle, m.
      double
        depth(const Point<dim> &x) const
      {
        double depth = std::numeric_limits<double>::max();
        for (const unsigned int s : surface)
          depth = std::min(depth, x.distance(cloud.position[s]));
        return depth;
      }

    private:
      /// The bounding box and the surface particles (those of facets of one
      /// element); returns the mean length of the elements' first edges.
      double
        bound_and_find_surface(const std::vector<unsigned int> &mine)
      {
        double                                                edge = 0.;
        std::map<std::array<unsigned int, dim>, unsigned int> facet_count;
        for (const unsigned int c : mine)
          {
            for (unsigned int v = 0; v < dim + 1; ++v)
              {
                const Point<dim> &x = cloud.position[cells[c][v]];
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    lo[d] = std::min(lo[d], x[d]);
                    hi[d] = std::max(hi[d], x[d]);
                  }
                std::array<unsigned int, dim> f;
                for (unsigned int w = 0, n = 0; w < dim + 1; ++w)
                  if (w != v)
                    f[n++] = cells[c][w];
                std::sort(f.begin(), f.end());
                ++facet_count[f];
              }
            edge +=
              cloud.position[cells[c][0]].distance(cloud.position[cells[c][1]]);
          }
        edge /= mine.size();
        for (const auto &[f, n] : facet_count)
          if (n == 1)
            surface.insert(surface.end(), f.begin(), f.end());
        std::sort(surface.begin(), surface.end());
        surface.erase(std::unique(surface.begin(), surface.end()),
                      surface.end());
        return edge;
      }

      /// Each element into every bucket its bounding box touches.
      void
        fill_buckets(const std::vector<unsigned int> &mine, const double edge)
      {
        std::size_t total = 1;
        for (unsigned int d = 0; d < dim; ++d)
          {
            n_buckets[d] =
              std::max(1u,
                       std::min(512u,
                                (unsigned int)((hi[d] - lo[d]) / (2. * edge))));
            total *= n_buckets[d];
          }
        buckets.resize(total);
        for (const unsigned int c : mine)
          {
            std::array<unsigned int, dim> a, b;
            for (unsigned int d = 0; d < dim; ++d)
              {
                a[d] = n_buckets[d];
                b[d] = 0;
                for (unsigned int v = 0; v < dim + 1; ++v)
                  {
                    const unsigned int i =
                      bucket_index(cloud.position[cells[c][v]], d);
                    a[d] = std::min(a[d], i);
                    b[d] = std::max(b[d], i);
                  }
              }
            if constexpr (dim == 2)
              {
                for (unsigned int i = a[0]; i <= b[0]; ++i)
                  for (unsigned int j = a[1]; j <= b[1]; ++j)
                    buckets[i + n_buckets[0] * j].push_back(c);
              }
            else
              {
                for (unsigned int i = a[0]; i <= b[0]; ++i)
                  for (unsigned int j = a[1]; j <= b[1]; ++j)
                    for (unsigned int k = a[2]; k <= b[2]; ++k)
                      buckets[i + n_buckets[0] * (j + n_buckets[1] * k)]
                        .push_back(c);
              }
          }
      }

      /// The bucket of x in direction d.
      unsigned int
        bucket_index(const Point<dim> &x, const unsigned int d) const
      {
        const double t = (x[d] - lo[d]) / std::max(hi[d] - lo[d], 1e-300);
        return std::min<unsigned int>(n_buckets[d] - 1,
                                      (unsigned int)std::max(0.,
                                                             t * n_buckets[d]));
      }

      const ParticleCloud<dim>                             &cloud;
      const std::vector<std::array<unsigned int, dim + 1>> &cells;
      Point<dim>                                            lo, hi;
      std::vector<unsigned int>                             surface;
      std::array<unsigned int, dim>                         n_buckets;
      std::vector<std::vector<unsigned int>>                buckets;
    };
  } // namespace

  template <int dim>
  Interpenetration<dim>
    find_interpenetration(
      const ParticleCloud<dim>                             &cloud,
      const std::vector<std::array<unsigned int, dim + 1>> &cells)
  {
    Interpenetration<dim> result;
    unsigned int          n_bodies = 0;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      n_bodies = std::max(n_bodies, cloud.body[p] + 1);
    if (n_bodies < 2)
      return result;

    std::vector<std::vector<unsigned int>> cells_of(n_bodies);
    for (unsigned int c = 0; c < cells.size(); ++c)
      cells_of[cloud.body[cells[c][0]]].push_back(c);

    for (unsigned int host = 0; host < n_bodies; ++host)
      {
        if (cells_of[host].empty())
          continue;
        const HostMesh<dim> mesh(cloud, cells, cells_of[host]);
        for (unsigned int p = 0; p < cloud.size(); ++p)
          {
            if (cloud.body[p] == host || !mesh.contains(cloud.position[p]))
              continue;
            const double depth = mesh.depth(cloud.position[p]);
            ++result.n_inside;
            if (depth > result.depth)
              {
                result.depth       = depth;
                result.point       = cloud.position[p];
                result.inside_body = cloud.body[p];
                result.host_body   = host;
              }
          }
      }
    return result;
  }

  template Interpenetration<2>
    find_interpenetration(const ParticleCloud<2> &,
                          const std::vector<std::array<unsigned int, 3>> &);
  template Interpenetration<3>
    find_interpenetration(const ParticleCloud<3> &,
                          const std::vector<std::array<unsigned int, 4>> &);
} // namespace pfem

#include <pfem/bodies/body.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/vector.h>

#include <sstream>

namespace pfem
{
  template <int dim>
  std::string
    free_rigid_motion(const ParticleCloud<dim>                  &cloud,
                      const std::vector<BoundaryCondition<dim>> &conditions,
                      const unsigned int                         body)
  {
    constexpr unsigned int n_rotations = dim == 2 ? 1 : 3;
    constexpr unsigned int n_modes     = dim + n_rotations;
    // centroid and size of the body: rotations in units of its size
    Point<dim>   centre;
    unsigned int n = 0;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if (cloud.body[p] == body)
        {
          centre += cloud.position[p];
          ++n;
        }
    if (n == 0)
      return "";
    centre /= n;
    double size = 0.;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if (cloud.body[p] == body)
        size = std::max(size, cloud.position[p].distance(centre));
    size = std::max(size, 1e-300);

    LAPACKFullMatrix<double> gram(n_modes, n_modes);
    for (unsigned int p = 0; p < cloud.size(); ++p)
      {
        if (cloud.body[p] != body)
          continue;
        std::array<bool, dim> held{};
        for (const auto &c : conditions)
          if (c.is_constraint() && c.selects(cloud, p))
            for (unsigned int d = 0; d < dim; ++d)
              held[d] = held[d] || c.components[d];
        const Tensor<1, dim> r = (cloud.position[p] - centre) / size;
        for (unsigned int d = 0; d < dim; ++d)
          {
            if (!held[d])
              continue;
            // component d of every mode at p
            std::array<double, n_modes> row{};
            row[d] = 1.;
            if constexpr (dim == 2)
              row[2] = d == 0 ? -r[1] : r[0];
            else
              for (unsigned int k = 0; k < 3; ++k)
                {
                  // (e_k x r)_d
                  Tensor<1, 3> e;
                  e[k]       = 1.;
                  row[3 + k] = cross_product_3d(e, Tensor<1, 3>(r))[d];
                }
            for (unsigned int a = 0; a < n_modes; ++a)
              for (unsigned int b = 0; b < n_modes; ++b)
                gram(a, b) += row[a] * row[b];
          }
      }
    double largest = 0.;
    for (unsigned int a = 0; a < n_modes; ++a)
      largest = std::max(largest, gram(a, a));
    if (largest == 0.)
      return "every rigid-body motion (it has no constrained particle)";
    gram.set_property(LAPACKSupport::symmetric);
    Vector<double>     values;
    FullMatrix<double> vectors;
    gram.compute_eigenvalues_symmetric(
      -1., 2. * n_modes * largest * n, 0., values, vectors);
    for (unsigned int k = 0; k < values.size(); ++k)
      if (values[k] <= 1e-10 * largest)
        {
          // name the mode by its largest part
          unsigned int big = 0;
          for (unsigned int a = 1; a < n_modes; ++a)
            if (std::abs(vectors(a, k)) > std::abs(vectors(big, k)))
              big = a;
          std::ostringstream s;
          const char        *axis[] = {"x", "y", "z"};
          if (big < dim)
            s << "a translation along " << axis[big];
          else
            s << "a rotation about "
              << (dim == 2 ? std::string("z") : axis[big - dim])
              << " (about its centroid (" << centre << "))";
          return s.str();
        }
    return "";
  }

  template std::string
    free_rigid_motion(const ParticleCloud<2> &,
                      const std::vector<BoundaryCondition<2>> &,
                      unsigned int);
  template std::string
    free_rigid_motion(const ParticleCloud<3> &,
                      const std::vector<BoundaryCondition<3>> &,
                      unsigned int);
} // namespace pfem
