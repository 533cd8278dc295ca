// The PFEM mesher of §2.3: Delaunay tessellation of each body, alpha
// shape (Eqs. 1-2), sliver removal, Box 2 boundary refinement, the
// classification into body and interface elements and the contact domain
// (Fig. 8). The Reuse Delaunay test is in still_delaunay.cc, the measures
// of a mesh in mesh_topology.cc.
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/meshing/simplex_geometry.h>

#include <deal.II/base/exceptions.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "mesher_internal.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace pfem
{
  using meshing_internal::Facet;
  using meshing_internal::orient_positively;
  using meshing_internal::sorted_facets;
  using meshing_internal::vertices_of;

  namespace
  {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

    /// CGAL's Delaunay triangulation in dim dimensions, the vertices
    /// carrying their index in the input.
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

      static auto
        simplices(const Triangulation &triangulation)
      {
        return triangulation.finite_face_handles();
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

      static auto
        simplices(const Triangulation &triangulation)
      {
        return triangulation.finite_cell_handles();
      }
    };

    /// All finite elements of the Delaunay triangulation of `positions` as
    /// index tuples, in CGAL's (deterministic) iteration order; none when
    /// the points span fewer than dim dimensions.
    template <int dim>
    std::vector<std::array<unsigned int, dim + 1>>
      delaunay_elements(const std::vector<Point<dim>> &positions)
    {
      using Triangulation = typename Delaunay<dim>::Triangulation;
      std::vector<std::pair<typename Triangulation::Point, unsigned int>>
        points;
      points.reserve(positions.size());
      for (unsigned int i = 0; i < positions.size(); ++i)
        points.emplace_back(Delaunay<dim>::point(positions[i]), i);
      // The range insert sorts spatially with a fixed-seed shuffle, so
      // the result is the same on every rank for the same input.
      const Triangulation triangulation(points.begin(), points.end());

      std::vector<std::array<unsigned int, dim + 1>> result;
      if (triangulation.dimension() < dim)
        return result;
      for (const auto handle : Delaunay<dim>::simplices(triangulation))
        {
          std::array<unsigned int, dim + 1> element;
          for (unsigned int k = 0; k <= dim; ++k)
            element[k] = handle->vertex(k)->info();
          result.push_back(element);
        }
      return result;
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

    /// The Delaunay elements of the particles `index` of the cloud, in
    /// particle indices (CGAL's order).
    template <int dim>
    std::vector<std::array<unsigned int, dim + 1>>
      delaunay_of(const ParticleCloud<dim>        &cloud,
                  const std::vector<unsigned int> &index)
    {
      std::vector<Point<dim>> x(index.size());
      for (unsigned int k = 0; k < index.size(); ++k)
        x[k] = cloud.position[index[k]];
      std::vector<std::array<unsigned int, dim + 1>> cells =
        delaunay_elements<dim>(x);
      for (auto &cell : cells)
        for (auto &i : cell)
          i = index[i];
      return cells;
    }

    /// The particles of each body that its mesh is made of.
    template <int dim>
    std::vector<std::vector<unsigned int>>
      particles_of_bodies(const ParticleCloud<dim> &cloud)
    {
      std::vector<std::vector<unsigned int>> particles_of_body;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          if (cloud.body[p] >= particles_of_body.size())
            particles_of_body.resize(cloud.body[p] + 1);
          // debris of wear and excavation stays out of its body's mesh
          if (!cloud.has_flag(p, ParticleFlags::detached))
            particles_of_body[cloud.body[p]].push_back(p);
        }
      return particles_of_body;
    }

    /// The elements of each body in a tessellation (MeshTopology::
    /// tessellation).
    template <int dim>
    std::vector<std::vector<unsigned int>>
      tessellation_of_bodies(const MeshTopology<dim> &previous)
    {
      std::vector<std::vector<unsigned int>> previous_of_body;
      for (unsigned int t = 0; t < previous.tessellation.size(); ++t)
        {
          const unsigned int b = previous.tessellation_body[t];
          if (b >= previous_of_body.size())
            previous_of_body.resize(b + 1);
          previous_of_body[b].push_back(t);
        }
      return previous_of_body;
    }

    /// The tessellation of each body, recorded in topology.tessellation:
    /// its previous one (`previous_of_body`, elements of `previous`) where
    /// reusable_tessellation keeps it, else a new CGAL Delaunay in spatial
    /// order. Returns the elements of all bodies, body after body.
    template <int dim>
    std::vector<std::array<unsigned int, dim + 1>>
      tessellate_bodies(
        const ParticleCloud<dim>                     &cloud,
        const std::vector<std::vector<unsigned int>> &particles_of_body,
        const MeshTopology<dim>                      *previous,
        const std::vector<std::vector<unsigned int>> &previous_of_body,
        const double                                  reuse_tolerance,
        MeshTopology<dim>                            &topology)
    {
      std::vector<std::array<unsigned int, dim + 1>> delaunay;
      for (unsigned int b = 0; b < particles_of_body.size(); ++b)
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
              cells = delaunay_of<dim>(cloud, index);
              for (auto &cell : cells)
                orient_positively<dim>(cell, cloud);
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
      return delaunay;
    }

    /// The alpha-shape test (Eq. 2, read as R <= alpha * h_e, see
    /// declare_parameters) and the sliver test of every Delaunay element:
    /// it is kept, a sliver, or rejected (those outside the alpha shape
    /// that are not flat: the candidates of self-contact).
    template <int dim>
    void
      alpha_test(const std::vector<std::array<unsigned int, dim + 1>> &delaunay,
                 const ParticleCloud<dim>                             &cloud,
                 const double                                          alpha,
                 const double sliver_threshold,
                 std::vector<std::array<unsigned int, dim + 1>> &kept,
                 std::vector<std::array<unsigned int, dim + 1>> &slivers,
                 std::vector<std::array<unsigned int, dim + 1>> &rejected,
                 MeshTopology<dim>                              &topology)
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

    /// The contact domain (Fig. 8): a Delaunay of the surface particles of
    /// all bodies near another body (contact_band_particles); its elements
    /// with nodes of two or more bodies fill the gaps between them. Their
    /// shape does not matter (a thin element across a small gap has a large
    /// circumradius): the contact room selects them by the gap across them.
    template <int dim>
    void
      add_contact_domain(const ParticleCloud<dim> &cloud,
                         const double              contact_band,
                         MeshTopology<dim>        &topology)
    {
      const std::vector<unsigned int> index =
        contact_band_particles(cloud, topology, contact_band);
      if (index.size() <= dim)
        return;
      for (auto cell : delaunay_of<dim>(cloud, index))
        {
          if (single_body<dim>(cell, cloud) ||
              simplex::signed_volume<dim>(vertices_of<dim>(cell, cloud)) == 0.)
            continue;
          orient_positively<dim>(cell, cloud);
          topology.interface_cells.push_back(cell);
        }
    }
  } // namespace

  template <int dim>
  MeshTopology<dim>
    AlphaShapeMesher<dim>::build(ParticleCloud<dim>      &cloud,
                                 const MeshTopology<dim> *previous) const
  {
    Assert(cloud.is_consistent(), ExcInternalError());
    MeshTopology<dim> topology;

    // Each body is tessellated on its own: in one Delaunay of all particles
    // a body close to another loses the elements of its surface layer (the
    // other body's particles fall into their circumcircles). The contact
    // domain between bodies is tessellated afterwards from the surfaces.
    const std::vector<std::vector<unsigned int>> particles_of_body =
      particles_of_bodies(cloud);
    std::vector<std::vector<unsigned int>> previous_of_body;
    if (reuse_delaunay && previous != nullptr)
      previous_of_body = tessellation_of_bodies(*previous);
    const std::vector<std::array<unsigned int, dim + 1>> delaunay =
      tessellate_bodies(cloud,
                        particles_of_body,
                        previous,
                        previous_of_body,
                        reuse_tolerance,
                        topology);

    std::vector<std::array<unsigned int, dim + 1>> kept, slivers, rejected;
    alpha_test(delaunay,
               cloud,
               alpha,
               sliver_threshold,
               kept,
               slivers,
               rejected,
               topology);
    classify_and_finish<dim>(kept,
                             slivers,
                             rejected,
                             cloud,
                             box2_refinement,
                             box2_tolerance,
                             topology);

    if (particles_of_body.size() > 1)
      add_contact_domain(cloud, contact_band, topology);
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

  template class AlphaShapeMesher<2>;
  template class AlphaShapeMesher<3>;
} // namespace pfem
