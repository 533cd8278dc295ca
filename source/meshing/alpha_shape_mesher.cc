// The PFEM mesher of §2.3: Delaunay tessellation of all particles, alpha
// shape (Eqs. 1-2), sliver removal, Box 2 boundary refinement, and the
// classification into body and interface elements (Fig. 8).
#include <pfem/core/input.h>
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/meshing/simplex_geometry.h>

#include <deal.II/base/exceptions.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <utility>

namespace pfem
{
  namespace
  {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

    template <int dim>
    struct Delaunay;

    template <>
    struct Delaunay<2>
    {
      using Vb =
        CGAL::Triangulation_vertex_base_with_info_2<unsigned int, Kernel>;
      using Tds           = CGAL::Triangulation_data_structure_2<Vb>;
      using Triangulation = CGAL::Delaunay_triangulation_2<Kernel, Tds>;

      static Kernel::Point_2
        point(const Point<2> &p)
      {
        return Kernel::Point_2(p[0], p[1]);
      }

      /// All finite elements as particle-index tuples, in CGAL's
      /// (deterministic) iteration order.
      static std::vector<std::array<unsigned int, 3>>
        elements(const std::vector<Point<2>> &positions)
      {
        std::vector<std::pair<Kernel::Point_2, unsigned int>> points;
        points.reserve(positions.size());
        for (unsigned int i = 0; i < positions.size(); ++i)
          points.emplace_back(point(positions[i]), i);
        // The range insert sorts spatially with a fixed-seed shuffle, so
        // the result is the same on every rank for the same input.
        Triangulation triangulation(points.begin(), points.end());

        std::vector<std::array<unsigned int, 3>> result;
        result.reserve(triangulation.number_of_faces());
        for (const auto f : triangulation.finite_face_handles())
          result.push_back({{f->vertex(0)->info(),
                             f->vertex(1)->info(),
                             f->vertex(2)->info()}});
        return result;
      }
    };

    template <>
    struct Delaunay<3>
    {
      using Vb =
        CGAL::Triangulation_vertex_base_with_info_3<unsigned int, Kernel>;
      using Cb            = CGAL::Delaunay_triangulation_cell_base_3<Kernel>;
      using Tds           = CGAL::Triangulation_data_structure_3<Vb, Cb>;
      using Triangulation = CGAL::Delaunay_triangulation_3<Kernel, Tds>;

      static Kernel::Point_3
        point(const Point<3> &p)
      {
        return Kernel::Point_3(p[0], p[1], p[2]);
      }

      static std::vector<std::array<unsigned int, 4>>
        elements(const std::vector<Point<3>> &positions)
      {
        std::vector<std::pair<Kernel::Point_3, unsigned int>> points;
        points.reserve(positions.size());
        for (unsigned int i = 0; i < positions.size(); ++i)
          points.emplace_back(point(positions[i]), i);
        Triangulation triangulation(points.begin(), points.end());

        std::vector<std::array<unsigned int, 4>> result;
        if (triangulation.dimension() < 3)
          return result;
        result.reserve(triangulation.number_of_finite_cells());
        for (const auto c : triangulation.finite_cell_handles())
          result.push_back({{c->vertex(0)->info(),
                             c->vertex(1)->info(),
                             c->vertex(2)->info(),
                             c->vertex(3)->info()}});
        return result;
      }
    };

    template <int dim>
    std::array<Point<dim>, dim + 1>
      vertices_of(const std::array<unsigned int, dim + 1> &cell,
                  const ParticleCloud<dim>                &cloud)
    {
      std::array<Point<dim>, dim + 1> x;
      for (unsigned int k = 0; k <= dim; ++k)
        x[k] = cloud.position[cell[k]];
      return x;
    }

    /// A facet of element `cell`: its nodes sorted (`key`), and the local
    /// index of the element's node opposite it.
    template <int dim>
    struct Facet
    {
      std::array<unsigned int, dim> key;
      unsigned int                  cell;
      unsigned int                  opposite;
    };

    /// Every facet of elements 0 .. n - 1 (element(e) gives their nodes),
    /// sorted by key and then element: the facets elements share are
    /// neighbours, in a deterministic order.
    template <int dim, typename ElementOf>
    std::vector<Facet<dim>>
      sorted_facets(const std::size_t n, const ElementOf &element)
    {
      std::vector<Facet<dim>> unsorted;
      unsorted.reserve(n * (dim + 1));
      unsigned int largest = 0;
      for (std::size_t e = 0; e < n; ++e)
        for (unsigned int k = 0; k <= dim; ++k)
          {
            Facet<dim>   f;
            unsigned int m = 0;
            for (unsigned int l = 0; l <= dim; ++l)
              if (l != k)
                f.key[m++] = element(e)[l];
            std::sort(f.key.begin(), f.key.end());
            f.cell     = e;
            f.opposite = k;
            largest    = std::max(largest, f.key[0]);
            unsorted.push_back(f);
          }
      // A counting sort by the smallest node (stable: each bucket keeps the
      // elements in order), then each bucket (a node's few facets) by the
      // rest of the key: the same order as one comparison sort by (key,
      // element), in linear time (a kept 2D remesh spent most of its mesher
      // time in the two sorts of a step's facets).
      std::vector<std::size_t> start(unsorted.empty() ? 1 : largest + 2, 0);
      for (const Facet<dim> &f : unsorted)
        ++start[f.key[0] + 1];
      for (std::size_t b = 1; b < start.size(); ++b)
        start[b] += start[b - 1];
      std::vector<Facet<dim>>  facets(unsorted.size());
      std::vector<std::size_t> next(start.begin(), start.end() - 1);
      for (const Facet<dim> &f : unsorted)
        facets[next[f.key[0]]++] = f;
      for (std::size_t b = 0; b + 1 < start.size(); ++b)
        if (start[b + 1] - start[b] > 1)
          std::sort(facets.begin() + start[b],
                    facets.begin() + start[b + 1],
                    [](const Facet<dim> &a, const Facet<dim> &c) {
                      return a.key < c.key ||
                             (a.key == c.key && a.cell < c.cell);
                    });
      return facets;
    }

    template <int dim>
    void
      orient_positively(std::array<unsigned int, dim + 1> &cell,
                        const ParticleCloud<dim>          &cloud)
    {
      if (simplex::signed_volume<dim>(vertices_of<dim>(cell, cloud)) < 0)
        std::swap(cell[0], cell[1]);
    }

    /// True when all nodes are in one body.
    template <int dim>
    bool
      single_body(const std::array<unsigned int, dim + 1> &cell,
                  const ParticleCloud<dim>                &cloud)
    {
      for (unsigned int k = 1; k <= dim; ++k)
        if (cloud.body[cell[k]] != cloud.body[cell[0]])
          return false;
      return true;
    }

    /// Box 2 step D for one body element: true when it is to be removed.
    template <int dim>
    bool
      box2_rejects(const std::array<unsigned int, dim + 1> &cell,
                   const ParticleCloud<dim>                &cloud,
                   const double                             tolerance)
    {
      // D.1: only elements whose nodes all lie on the previous boundary.
      for (const unsigned int i : cell)
        if (!cloud.has_flag(i, ParticleFlags::free_surface))
          return false;

      const auto       x                = vertices_of<dim>(cell, cloud);
      const Point<dim> c                = simplex::centroid<dim>(x);
      unsigned int     n_false_vertices = 0;
      for (unsigned int k = 0; k <= dim; ++k)
        {
          // D.3: the cloud stores the outward normal; Box 2 projects on the
          // inward one. A particle without a normal gives no information.
          const Tensor<1, dim> n_in = -cloud.normal[cell[k]];
          if (n_in.norm_square() == 0.)
            continue;
          const Tensor<1, dim> d = c - x[k];
          // Relative tolerance: a vertex is false only when d points out of
          // the body by more than asin(tolerance) from the tangent plane.
          if (n_in * d < -tolerance * d.norm())
            ++n_false_vertices;
        }
      // D.4: a tetrahedron keeps one false vertex (it may touch the surface
      // at a convex edge); a triangle does not.
      return (dim == 2) ? (n_false_vertices >= 1) : (n_false_vertices > 1);
    }

    /// Classification, boundary facets, flags and normals of a set of
    /// elements that are kept (shared by build and from_cells).
    ///
    /// `slivers` are elements that passed the alpha test but were dropped
    /// for their shape: they never reach the solver, but they still fill
    /// space for the boundary recognition. Otherwise every dropped interior
    /// sliver would open a tiny void whose nodes become free surface, and
    /// Box 2 would then eat the body from those voids step after step.
    template <int dim>
    void
      classify_and_finish(
        const std::vector<std::array<unsigned int, dim + 1>> &kept,
        const std::vector<std::array<unsigned int, dim + 1>> &slivers,
        const std::vector<std::array<unsigned int, dim + 1>> &rejected,
        ParticleCloud<dim>                                   &cloud,
        const bool                                            use_box2,
        const double                                          box2_tolerance,
        MeshTopology<dim>                                    &topology)
    {
      for (std::array<unsigned int, dim + 1> cell : kept)
        {
          orient_positively<dim>(cell, cloud);
          if (!single_body<dim>(cell, cloud))
            {
              topology.interface_cells.push_back(cell);
              continue;
            }
          if (use_box2 && box2_rejects<dim>(cell, cloud, box2_tolerance))
            {
              ++topology.n_removed_box2;
              topology.open_cells.push_back(cell);
              continue;
            }
          topology.cells.push_back(cell);
          topology.cell_body.push_back(cloud.body[cell[0]]);
        }

      topology.particle_in_mesh.assign(cloud.size(), false);
      for (const auto &cell : topology.cells)
        for (const unsigned int i : cell)
          topology.particle_in_mesh[i] = true;

      // A facet of a body element lies on the free surface when no other
      // body element shares it. Two body elements sharing a facet share
      // dim nodes of one body, hence belong to the same body, so facets need
      // not be keyed by body. Sorting (instead of hashing) keeps the order
      // of boundary_faces deterministic.
      // Space fillers: the single-body slivers, indexed after the cells.
      std::vector<std::array<unsigned int, dim + 1>> fillers;
      for (const auto &cell : slivers)
        if (single_body<dim>(cell, cloud))
          fillers.push_back(cell);
      for (std::array<unsigned int, dim + 1> cell : fillers)
        {
          orient_positively<dim>(cell, cloud);
          topology.open_cells.push_back(cell);
        }
      for (std::array<unsigned int, dim + 1> cell : rejected)
        {
          orient_positively<dim>(cell, cloud);
          topology.open_cells.push_back(cell);
        }
      const unsigned int n_cells = topology.cells.size();
      auto               element = [&](const unsigned int e) -> const auto &
      {
        return e < n_cells ? topology.cells[e] : fillers[e - n_cells];
      };

      const std::vector<Facet<dim>> facets =
        sorted_facets<dim>(n_cells + fillers.size(), element);

      for (std::size_t i = 0; i < facets.size();)
        {
          std::size_t j = i + 1;
          while (j < facets.size() && facets[j].key == facets[i].key)
            ++j;
          if (j == i + 1)
            {
              std::array<unsigned int, dim> face = facets[i].key;
              const unsigned int            opposite =
                element(facets[i].cell)[facets[i].opposite];
              std::array<Point<dim>, dim> y;
              for (unsigned int m = 0; m < dim; ++m)
                y[m] = cloud.position[face[m]];
              // Outward: the right-hand normal points away from the node
              // opposite the facet.
              if (simplex::facet_normal<dim>(y) *
                    (y[0] - cloud.position[opposite]) <
                  0)
                std::swap(face[0], face[1]);
              topology.boundary_faces.push_back(face);
              topology.boundary_face_cell.push_back(
                facets[i].cell < n_cells ? facets[i].cell :
                                           numbers::invalid_unsigned_int);
            }
          i = j;
        }

      update_surface_flags_and_normals(topology, cloud);
    }
  } // namespace

  namespace
  {
    /**
     * The surface particles that face a surface particle of another body
     * within band * h (h the larger alpha size of the two): the points of
     * the contact-domain tessellation. Only these: a thin element across a
     * gap has a huge circumcircle, and any other surface particle in it
     * (one on a lateral face near a corner, say) would break the
     * tessellation of the gap. "Facing": each lies on the outer side of
     * the other's tangent plane.
     */
    template <int dim>
    std::vector<unsigned int>
      contact_band_particles(const ParticleCloud<dim> &cloud,
                             const MeshTopology<dim>  &topology,
                             const double              band)
    {
      std::vector<unsigned int> surface;
      double                    h_max = 0.;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (topology.particle_in_mesh[p] &&
            cloud.has_flag(p, ParticleFlags::free_surface) &&
            cloud.normal[p].norm_square() > 0.)
          {
            surface.push_back(p);
            h_max = std::max(h_max, cloud.alpha_size[p]);
          }
      std::vector<unsigned int> result;
      if (surface.empty() || !(h_max > 0.))
        return result;
      // uniform grid of cell size band * h_max: neighbours are in the 3^dim
      // cells around
      const double cell = band * h_max;
      using Key         = std::array<long, dim>;
      auto key_of       = [&](const Point<dim> &x) {
        Key k;
        for (unsigned int d = 0; d < dim; ++d)
          k[d] = static_cast<long>(std::floor(x[d] / cell));
        return k;
      };
      std::vector<std::pair<Key, unsigned int>> grid;
      grid.reserve(surface.size());
      for (const unsigned int p : surface)
        grid.emplace_back(key_of(cloud.position[p]), p);
      std::sort(grid.begin(), grid.end());
      std::vector<bool> in_band(cloud.size(), false);
      for (const unsigned int p : surface)
        {
          if (in_band[p])
            continue;
          const Key k            = key_of(cloud.position[p]);
          const int n_neighbours = (dim == 2) ? 9 : 27;
          for (int m = 0; m < n_neighbours && !in_band[p]; ++m)
            {
              Key q = k;
              int r = m;
              for (unsigned int d = 0; d < dim; ++d, r /= 3)
                q[d] += (r % 3) - 1;
              auto it = std::lower_bound(grid.begin(),
                                         grid.end(),
                                         std::make_pair(q, 0u));
              for (; it != grid.end() && it->first == q; ++it)
                {
                  const unsigned int o = it->second;
                  if (cloud.body[o] == cloud.body[p])
                    continue;
                  const Tensor<1, dim> d =
                    cloud.position[o] - cloud.position[p];
                  const double l = d.norm();
                  if (l > band * std::max(cloud.alpha_size[p],
                                          cloud.alpha_size[o]) ||
                      d * cloud.normal[p] <= 0.05 * l ||
                      -(d * cloud.normal[o]) <= 0.05 * l)
                    continue;
                  in_band[p] = in_band[o] = true;
                  break;
                }
            }
        }
      for (const unsigned int p : surface)
        if (in_band[p])
          result.push_back(p);
      return result;
    }
  } // namespace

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

    /// A body's previous tessellation in current particle indices, when
    /// its nodes are exactly the body's particles now (`index`) and it is
    /// still Delaunay; empty otherwise.
    template <int dim>
    std::vector<std::array<unsigned int, dim + 1>>
      reusable_tessellation(const MeshTopology<dim>         &previous,
                            const std::vector<unsigned int> &of_body,
                            const std::vector<unsigned int> &index,
                            const ParticleCloud<dim>        &cloud,
                            const double                     tolerance)
    {
      if (index.empty())
        return {};
      // The body's particles by id: a table over the ids' range where the
      // ids are dense (as the cloud numbers them), else a sorted list.
      std::uint64_t lo = cloud.id[index[0]], hi = lo;
      for (const unsigned int p : index)
        {
          lo = std::min(lo, cloud.id[p]);
          hi = std::max(hi, cloud.id[p]);
        }
      const bool dense = hi - lo < 4 * static_cast<std::uint64_t>(index.size());
      constexpr unsigned int    absent = numbers::invalid_unsigned_int;
      std::vector<unsigned int> table; // id - lo -> position in index
      std::vector<std::pair<std::uint64_t, unsigned int>> by_id;
      if (dense)
        {
          table.assign(hi - lo + 1, absent);
          for (unsigned int k = 0; k < index.size(); ++k)
            table[cloud.id[index[k]] - lo] = k;
        }
      else
        {
          by_id.reserve(index.size());
          for (unsigned int k = 0; k < index.size(); ++k)
            by_id.emplace_back(cloud.id[index[k]], k);
          std::sort(by_id.begin(), by_id.end());
        }
      const auto position = [&](const std::uint64_t id) -> unsigned int {
        if (id < lo || id > hi)
          return absent;
        if (dense)
          return table[id - lo];
        const auto it =
          std::lower_bound(by_id.begin(), by_id.end(), std::make_pair(id, 0u));
        return (it != by_id.end() && it->first == id) ? it->second : absent;
      };

      // The same particles: every node of the last tessellation is a
      // particle of the body now and every particle of the body is a node
      // (none inserted, released, removed or worn away).
      std::vector<std::array<unsigned int, dim + 1>> cells(of_body.size());
      std::vector<bool> is_node(index.size(), false);
      std::size_t       n_nodes = 0;
      for (std::size_t c = 0; c < of_body.size(); ++c)
        for (unsigned int k = 0; k <= dim; ++k)
          {
            const unsigned int q =
              position(previous.tessellation[of_body[c]][k]);
            if (q == absent)
              return {};
            if (!is_node[q])
              {
                is_node[q] = true;
                ++n_nodes;
              }
            cells[c][k] = index[q];
          }
      if (n_nodes != index.size())
        return {};
      double worst = 0.;
      if (still_delaunay<dim>(cells, cloud, tolerance, worst) !=
          DelaunayDefect::none)
        return {};
      return cells;
    }
  } // namespace

  template <int dim>
  void
    sort_cells_spatially(std::vector<std::array<unsigned int, dim + 1>> &cells,
                         const ParticleCloud<dim>                       &cloud)
  {
    const std::size_t n = cells.size();
    if (n == 0)
      return;
    std::vector<Point<dim>> centroid(n);
    Point<dim>              lo = cloud.position[cells[0][0]], hi = lo;
    for (std::size_t c = 0; c < n; ++c)
      {
        centroid[c] = simplex::centroid<dim>(vertices_of<dim>(cells[c], cloud));
        for (unsigned int d = 0; d < dim; ++d)
          {
            lo[d] = std::min(lo[d], centroid[c][d]);
            hi[d] = std::max(hi[d], centroid[c][d]);
          }
      }
    // 21 bits per axis fit three axes in 64 bits.
    constexpr unsigned int                             bits = 21;
    std::vector<std::pair<std::uint64_t, std::size_t>> key(n);
    for (std::size_t c = 0; c < n; ++c)
      {
        std::uint64_t q[dim];
        for (unsigned int d = 0; d < dim; ++d)
          {
            const double span = std::max(hi[d] - lo[d], 1e-300);
            q[d]              = static_cast<std::uint64_t>(
              std::min(1., std::max(0., (centroid[c][d] - lo[d]) / span)) *
              ((1u << bits) - 1));
          }
        std::uint64_t k = 0;
        for (unsigned int b = 0; b < bits; ++b)
          for (unsigned int d = 0; d < dim; ++d)
            k |= ((q[d] >> b) & 1u) << (b * dim + d);
        key[c] = {k, c};
      }
    // (key, position) pairs: a stable order for equal keys
    std::sort(key.begin(), key.end());
    std::vector<std::array<unsigned int, dim + 1>> sorted(n);
    for (std::size_t c = 0; c < n; ++c)
      sorted[c] = cells[key[c].second];
    cells = std::move(sorted);
  }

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

  template <int dim>
  double
    MeshTopology<dim>::volume(const ParticleCloud<dim> &cloud,
                              const unsigned int        body) const
  {
    double v = 0;
    for (unsigned int e = 0; e < cells.size(); ++e)
      if (body == numbers::invalid_unsigned_int || cell_body[e] == body)
        v += std::abs(
          simplex::signed_volume<dim>(vertices_of<dim>(cells[e], cloud)));
    return v;
  }

  template <int dim>
  void
    AlphaShapeMesher<dim>::declare_parameters(ParameterHandler &prm)
  {
    const AlphaShapeMesher<dim> defaults;
    prm.enter_subsection("Meshing");
    prm.declare_entry(
      "Alpha",
      Patterns::Tools::to_string(defaults.alpha),
      Patterns::Double(0.),
      "Alpha-shape parameter of Eq. (2), dimensionless: a Delaunay element is "
      "kept when its circumradius R <= Alpha * h_e, h_e being the mean alpha "
      "size (Eq. 1) of its nodes. Defaults: 0.78 in 2D, 0.88 in 3D. "
      "Undistorted meshes have R/h_e <= 0.68 (2D lattice and Gmsh) and "
      "<= 0.75 (3D lattice; <= 0.85 in Gmsh tetrahedra), so they are "
      "recovered exactly. Across a gap of 1.5 h the elements have R/h_e "
      ">= 0.75 in 2D (kept open with Box 2) and 0.73-0.82 in 3D (bridged; "
      "gaps of 2 h and more, R/h_e >= 0.90, stay open).");
    prm.declare_entry(
      "Sliver threshold",
      Patterns::Tools::to_string(defaults.sliver_threshold),
      Patterns::Double(0., 1.),
      "Minimum shape quality of a kept element, dimensionless: the quality "
      "is V / l_rms^dim divided by the same ratio of the regular simplex "
      "(1 for the equilateral triangle / regular tetrahedron, 0 for a "
      "degenerate one; l_rms is the root mean square edge length). Elements "
      "below it (slivers, near-collinear triangles) are dropped.");
    prm.declare_entry(
      "Contact band",
      Patterns::Tools::to_string(defaults.contact_band),
      Patterns::Double(0.),
      "Radius of the contact search, dimensionless, times the larger alpha "
      "size of a particle pair: a surface particle takes part in the "
      "tessellation of the contact domain between bodies (Fig. 8) when a "
      "surface particle of another body faces it within this distance. "
      "Must exceed Contact/Detection distance plus about half a spacing.");
    prm.declare_entry(
      "Reuse Delaunay",
      defaults.reuse_delaunay ? "true" : "false",
      Patterns::Bool(),
      "Keep a body's tessellation from the last remesh while it is still a "
      "Delaunay tessellation of the moved particles (to Reuse tolerance) "
      "and the body has the same particles; otherwise tessellate it anew. "
      "The alpha test, Box 2 and the sliver test run on it as on a new one. "
      "Points in degenerate position (a lattice: four cocircular or five "
      "cospherical points) have many Delaunay tessellations, and a new one "
      "of slightly moved points splits them another way at every step, in "
      "3D with flat slivers between the splits; keeping the last one keeps "
      "the elements the state was computed on. false: a new CGAL Delaunay "
      "of every body at every step.");
    prm.declare_entry(
      "Reuse tolerance",
      Patterns::Tools::to_string(defaults.reuse_tolerance),
      Patterns::Double(0., 1.),
      "Relative tolerance of the test of Reuse Delaunay, dimensionless: a "
      "kept tessellation must have positive element volumes, every node "
      "across an interior facet must lie at least (1 - tolerance) R from the "
      "circumcentre of the element (R its circumradius), and the hull must "
      "stay convex (a node at most tolerance times its distance to the "
      "shared ridge outside a neighbouring hull facet's plane). 0 accepts "
      "only exact Delaunay tessellations (rounding then rejects degenerate "
      "ones).");
    prm.declare_entry(
      "Box 2 refinement",
      defaults.box2_refinement ? "true" : "false",
      Patterns::Bool(),
      "Apply the boundary refinement of Box 2: body elements whose nodes all "
      "lay on the previous free surface are dropped when their centre lies "
      "outside the body as seen along the inward normals of their nodes.");
    prm.declare_entry(
      "Box 2 tolerance",
      Patterns::Tools::to_string(defaults.box2_tolerance),
      Patterns::Double(0., 1.),
      "Box 2 marks a vertex false when n_in . d < -tolerance * |d|, with d "
      "the vector from the vertex to the element centre, dimensionless (the "
      "sine of the angle by which d may point out of the tangent plane "
      "before the vertex counts as outside; absorbs the error of normals "
      "averaged from the previous mesh).");
    prm.leave_subsection();
  }

  template <int dim>
  void
    AlphaShapeMesher<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Meshing");
    alpha            = prm.get_double("Alpha");
    sliver_threshold = prm.get_double("Sliver threshold");
    box2_refinement  = prm.get_bool("Box 2 refinement");
    box2_tolerance   = prm.get_double("Box 2 tolerance");
    contact_band     = prm.get_double("Contact band");
    reuse_delaunay   = prm.get_bool("Reuse Delaunay");
    reuse_tolerance  = prm.get_double("Reuse tolerance");
    prm.leave_subsection();
    if (!(alpha > 0.))
      throw InputError("Meshing/Alpha",
                       "must be > 0: with Alpha = 0 the alpha-shape test "
                       "keeps no element and every body vanishes");
  }

  template <int dim>
  MeshTopology<dim>
    AlphaShapeMesher<dim>::build(ParticleCloud<dim>      &cloud,
                                 const MeshTopology<dim> *previous) const
  {
    Assert(cloud.is_consistent(), ExcInternalError());
    MeshTopology<dim> topology;

    std::vector<std::array<unsigned int, dim + 1>> kept, slivers, rejected;
    // Each body is tessellated on its own: in one Delaunay of all particles
    // a body close to another loses the elements of its surface layer (the
    // other body's particles fall into their circumcircles). The contact
    // domain between bodies is tessellated afterwards from the surfaces.
    std::vector<std::vector<unsigned int>> particles_of_body;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      {
        if (cloud.body[p] >= particles_of_body.size())
          particles_of_body.resize(cloud.body[p] + 1);
        // debris of wear and excavation stays out of its body's mesh
        if (!cloud.has_flag(p, ParticleFlags::debris))
          particles_of_body[cloud.body[p]].push_back(p);
      }
    const unsigned int n_bodies = particles_of_body.size();
    // the previous tessellation of each body
    std::vector<std::vector<unsigned int>> previous_of_body;
    if (reuse_delaunay && previous != nullptr)
      for (unsigned int t = 0; t < previous->tessellation.size(); ++t)
        {
          const unsigned int b = previous->tessellation_body[t];
          if (b >= previous_of_body.size())
            previous_of_body.resize(b + 1);
          previous_of_body[b].push_back(t);
        }
    std::vector<std::array<unsigned int, dim + 1>> delaunay;
    for (unsigned int b = 0; b < n_bodies; ++b)
      {
        const auto &index = particles_of_body[b];
        if (index.size() <= dim)
          continue;
        std::vector<std::array<unsigned int, dim + 1>> cells;
        if (b < previous_of_body.size() && !previous_of_body[b].empty())
          cells = reusable_tessellation<dim>(
            *previous, previous_of_body[b], index, cloud, reuse_tolerance);
        if (!cells.empty())
          ++topology.n_bodies_reused;
        else
          {
            ++topology.n_bodies_tessellated;
            std::vector<Point<dim>> x(index.size());
            for (unsigned int k = 0; k < index.size(); ++k)
              x[k] = cloud.position[index[k]];
            cells = Delaunay<dim>::elements(x);
            for (auto &cell : cells)
              {
                for (auto &i : cell)
                  i = index[i];
                orient_positively<dim>(cell, cloud);
              }
            sort_cells_spatially<dim>(cells, cloud);
          }
        for (const auto &cell : cells)
          {
            std::array<std::uint64_t, dim + 1> ids;
            for (unsigned int k = 0; k <= dim; ++k)
              ids[k] = cloud.id[cell[k]];
            topology.tessellation.push_back(ids);
            topology.tessellation_body.push_back(b);
            delaunay.push_back(cell);
          }
      }
    {
      topology.n_delaunay_cells = delaunay.size();
      kept.reserve(delaunay.size());
      for (const auto &cell : delaunay)
        {
          const auto x = vertices_of<dim>(cell, cloud);
          double     h = 0;
          for (const unsigned int i : cell)
            h += cloud.alpha_size[i];
          h /= (dim + 1);
          // Eq. (2), read as R <= alpha * h_e (see declare_parameters).
          if (!(simplex::circumradius<dim>(x) <= alpha * h))
            {
              ++topology.n_removed_alpha;
              if (simplex::signed_volume<dim>(x) != 0.)
                rejected.push_back(cell);
              continue;
            }
          if (simplex::quality<dim>(x) < sliver_threshold)
            {
              ++topology.n_slivers;
              slivers.push_back(cell);
              continue;
            }
          kept.push_back(cell);
        }
    }

    classify_and_finish<dim>(kept,
                             slivers,
                             rejected,
                             cloud,
                             box2_refinement,
                             box2_tolerance,
                             topology);

    // The contact domain (Fig. 8): a Delaunay of the surface particles of
    // all bodies; its elements with nodes of two or more bodies fill the
    // gaps between them. Their shape does not matter (a thin element across
    // a small gap has a large circumradius): the contact room selects them
    // by the gap across them.
    if (n_bodies > 1)
      {
        const std::vector<unsigned int> index =
          contact_band_particles(cloud, topology, contact_band);
        if (index.size() > dim)
          {
            std::vector<Point<dim>> x(index.size());
            for (unsigned int k = 0; k < index.size(); ++k)
              x[k] = cloud.position[index[k]];
            for (auto cell : Delaunay<dim>::elements(x))
              {
                for (auto &i : cell)
                  i = index[i];
                if (single_body<dim>(cell, cloud) ||
                    simplex::signed_volume<dim>(
                      vertices_of<dim>(cell, cloud)) == 0.)
                  continue;
                orient_positively<dim>(cell, cloud);
                topology.interface_cells.push_back(cell);
              }
          }
      }
    return topology;
  }

  template <int dim>
  MeshTopology<dim>
    AlphaShapeMesher<dim>::from_cells(
      ParticleCloud<dim>                                   &cloud,
      const std::vector<std::array<unsigned int, dim + 1>> &cells) const
  {
    MeshTopology<dim> topology;
    for (const auto &cell : cells)
      for (const unsigned int i : cell)
        {
          (void)i;
          AssertIndexRange(i, cloud.size());
        }
    classify_and_finish<dim>(cells, {}, {}, cloud, false, 0., topology);
    // No tessellation: the first remesh makes a Delaunay one. (The given
    // elements, a structured or Gmsh mesh, need not be Delaunay; and where
    // they are, their surface facets may split a square face another way
    // than the Delaunay tessellation of the contact domain does.)
    return topology;
  }

  template <int dim>
  std::vector<std::pair<unsigned int, unsigned int>>
    unique_edges(const std::vector<std::array<unsigned int, dim + 1>> &cells)
  {
    unsigned int largest = 0;
    for (const auto &cell : cells)
      for (const unsigned int i : cell)
        largest = std::max(largest, i);
    // the far ends j of the edges from each node i < j, bucketed by i
    std::vector<std::size_t> start(cells.empty() ? 1 : largest + 2, 0);
    for (const auto &cell : cells)
      for (unsigned int a = 0; a <= dim; ++a)
        for (unsigned int b = a + 1; b <= dim; ++b)
          ++start[std::min(cell[a], cell[b]) + 1];
    for (std::size_t i = 1; i < start.size(); ++i)
      start[i] += start[i - 1];
    std::vector<unsigned int> far(start.back());
    {
      std::vector<std::size_t> next(start.begin(), start.end() - 1);
      for (const auto &cell : cells)
        for (unsigned int a = 0; a <= dim; ++a)
          for (unsigned int b = a + 1; b <= dim; ++b)
            far[next[std::min(cell[a], cell[b])]++] =
              std::max(cell[a], cell[b]);
    }
    std::vector<std::pair<unsigned int, unsigned int>> edges;
    edges.reserve(far.size() / 2);
    for (std::size_t i = 0; i + 1 < start.size(); ++i)
      {
        const auto first = far.begin() + start[i],
                   last  = far.begin() + start[i + 1];
        std::sort(first, last);
        for (auto j = first; j != last; ++j)
          if (j == first || *j != *(j - 1))
            edges.emplace_back(i, *j);
      }
    return edges;
  }

  NodeAdjacency::NodeAdjacency(
    const std::vector<std::pair<unsigned int, unsigned int>> &edges,
    const unsigned int                                        n_nodes)
      : start(n_nodes + 1, 0)
      , neighbour(2 * edges.size())
  {
    for (const auto &[i, j] : edges)
      {
        ++start[i + 1];
        ++start[j + 1];
      }
    for (unsigned int i = 0; i < n_nodes; ++i)
      start[i + 1] += start[i];
    std::vector<unsigned int> next(start.begin(), start.end() - 1);
    for (const auto &[i, j] : edges)
      {
        neighbour[next[i]++] = j;
        neighbour[next[j]++] = i;
      }
  }

  template <int dim>
  void
    compute_alpha_sizes(const MeshTopology<dim> &topology,
                        ParticleCloud<dim>      &cloud)
  {
    // Eq. (1) counts each neighbour once, however many elements it shares
    // with j: the unique edges of the body elements.
    const std::vector<std::pair<unsigned int, unsigned int>> edges =
      unique_edges<dim>(topology.cells);

    std::vector<double>       sum(cloud.size(), 0.);
    std::vector<unsigned int> count(cloud.size(), 0);
    for (const auto &[i, j] : edges)
      {
        const double d = cloud.position[i].distance(cloud.position[j]);
        sum[i] += d;
        sum[j] += d;
        ++count[i];
        ++count[j];
      }
    for (unsigned int i = 0; i < cloud.size(); ++i)
      if (count[i] > 0)
        cloud.alpha_size[i] = sum[i] / count[i];
  }

  template <int dim>
  void
    update_surface_flags_and_normals(const MeshTopology<dim> &topology,
                                     ParticleCloud<dim>      &cloud)
  {
    AssertDimension(topology.particle_in_mesh.size(), cloud.size());
    std::vector<Tensor<1, dim>> normal(cloud.size());
    std::vector<bool>           on_surface(cloud.size(), false);
    for (const auto &face : topology.boundary_faces)
      {
        std::array<Point<dim>, dim> y;
        for (unsigned int m = 0; m < dim; ++m)
          y[m] = cloud.position[face[m]];
        // The facet normal's length is proportional to the facet's measure,
        // so the sum is the area-weighted mean direction.
        const Tensor<1, dim> n = simplex::facet_normal<dim>(y);
        for (const unsigned int i : face)
          {
            normal[i] += n;
            on_surface[i] = true;
          }
      }
    for (unsigned int i = 0; i < cloud.size(); ++i)
      {
        const double norm = normal[i].norm();
        cloud.normal[i]   = (norm > 0) ? normal[i] / norm : Tensor<1, dim>();
        cloud.set_flag(i, ParticleFlags::free_surface, on_surface[i]);
        cloud.set_flag(i,
                       ParticleFlags::free_flying,
                       !topology.particle_in_mesh[i]);
      }
  }

  template struct MeshTopology<2>;
  template struct MeshTopology<3>;
  template class AlphaShapeMesher<2>;
  template class AlphaShapeMesher<3>;
  template std::vector<std::pair<unsigned int, unsigned int>>
    unique_edges<2>(const std::vector<std::array<unsigned int, 3>> &);
  template std::vector<std::pair<unsigned int, unsigned int>>
    unique_edges<3>(const std::vector<std::array<unsigned int, 4>> &);
  template void
    sort_cells_spatially<2>(std::vector<std::array<unsigned int, 3>> &,
                            const ParticleCloud<2> &);
  template void
    sort_cells_spatially<3>(std::vector<std::array<unsigned int, 4>> &,
                            const ParticleCloud<3> &);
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
  template void
    compute_alpha_sizes<2>(const MeshTopology<2> &, ParticleCloud<2> &);
  template void
    compute_alpha_sizes<3>(const MeshTopology<3> &, ParticleCloud<3> &);
  template void
    update_surface_flags_and_normals<2>(const MeshTopology<2> &,
                                        ParticleCloud<2> &);
  template void
    update_surface_flags_and_normals<3>(const MeshTopology<3> &,
                                        ParticleCloud<3> &);
} // namespace pfem
