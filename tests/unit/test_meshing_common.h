// Helpers shared by the meshing unit tests: particles from initial meshes,
// the initial topology (Box 4 step 2), jitter, quality measures.
#pragma once

#include <pfem/core/particle_cloud.h>
#include <pfem/geometry/initial_mesh.h>
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/meshing/simplex_geometry.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace pfem
{
  namespace test
  {
    template <int dim>
    using Cells = std::vector<std::array<unsigned int, dim + 1>>;

    /// Append the vertices of `mesh` as particles of `body` (shifted by
    /// `shift`) and its cells, renumbered, to `cells`.
    template <int dim>
    void
      add_body(const InitialMesh<dim> &mesh,
               const unsigned int      body,
               ParticleCloud<dim>     &cloud,
               Cells<dim>             &cells,
               const Tensor<1, dim>   &shift = Tensor<1, dim>())
    {
      const unsigned int offset = cloud.size();
      for (const auto &x : mesh.vertices)
        cloud.add_particle(x + shift, body, 0, 1.);
      for (auto c : mesh.cells)
        {
          for (auto &v : c)
            v += offset;
          cells.push_back(c);
        }
    }

    /// The mesh restricted to the cells whose centroid satisfies `keep`,
    /// unreferenced vertices dropped.
    template <int dim, typename Predicate>
    InitialMesh<dim>
      cut(const InitialMesh<dim> &mesh, const Predicate &keep)
    {
      InitialMesh<dim>          result;
      std::vector<unsigned int> renumber(mesh.vertices.size(),
                                         numbers::invalid_unsigned_int);
      for (auto c : mesh.cells)
        {
          std::array<Point<dim>, dim + 1> x;
          for (unsigned int k = 0; k <= dim; ++k)
            x[k] = mesh.vertices[c[k]];
          if (!keep(simplex::centroid<dim>(x)))
            continue;
          for (auto &v : c)
            {
              if (renumber[v] == numbers::invalid_unsigned_int)
                {
                  renumber[v] = result.vertices.size();
                  result.vertices.push_back(mesh.vertices[v]);
                }
              v = renumber[v];
            }
          result.cells.push_back(c);
        }
      return result;
    }

    /// Box 4 step 2 on the initial mesh: alpha sizes (Eq. 1) and the
    /// free-surface flags and normals the first remesh's Box 2 reads.
    template <int dim>
    MeshTopology<dim>
      initial_topology(const AlphaShapeMesher<dim> &mesher,
                       ParticleCloud<dim>          &cloud,
                       const Cells<dim>            &cells)
    {
      const MeshTopology<dim> topology = mesher.from_cells(cloud, cells);
      compute_alpha_sizes(topology, cloud);
      return topology;
    }

    /// Sum of the absolute simplex volumes of a cell list.
    template <int dim>
    double
      volume(const ParticleCloud<dim> &cloud, const Cells<dim> &cells)
    {
      double v = 0;
      for (const auto &c : cells)
        {
          std::array<Point<dim>, dim + 1> x;
          for (unsigned int k = 0; k <= dim; ++k)
            x[k] = cloud.position[c[k]];
          v += std::abs(simplex::signed_volume<dim>(x));
        }
      return v;
    }

    template <int dim>
    std::array<Point<dim>, dim + 1>
      vertices(const ParticleCloud<dim>                &cloud,
               const std::array<unsigned int, dim + 1> &c)
    {
      return cell_vertices(cloud, c);
    }

    template <int dim>
    double
      min_quality(const ParticleCloud<dim> &cloud, const Cells<dim> &cells)
    {
      double q = 1;
      for (const auto &c : cells)
        q = std::min(q, simplex::quality<dim>(vertices(cloud, c)));
      return q;
    }

    /// Divergence theorem: sum over the boundary facets of x_f . n_f / dim
    /// (n_f the facet's right-hand normal scaled to the facet's measure)
    /// is the enclosed volume only if every facet is oriented outward.
    template <int dim>
    double
      volume_from_boundary(const ParticleCloud<dim> &cloud,
                           const MeshTopology<dim>  &topology)
    {
      double v = 0;
      for (const auto &f : topology.boundary_faces)
        {
          std::array<Point<dim>, dim> y;
          Point<dim>                  mid;
          for (unsigned int m = 0; m < dim; ++m)
            {
              y[m] = cloud.position[f[m]];
              mid += y[m] / dim;
            }
          // facet_normal has the facet's length (2D) / twice its area (3D)
          const double scale = (dim == 2) ? 1. : 0.5;
          v += scale * (simplex::facet_normal<dim>(y) * mid) / dim;
        }
      return v;
    }

    /// Move every particle by a random vector of length <= amplitude * h
    /// (uniform in the ball), reproducibly.
    template <int dim>
    void
      jitter(ParticleCloud<dim> &cloud,
             const double        amplitude,
             const unsigned int  seed)
    {
      std::mt19937                           generator(seed);
      std::uniform_real_distribution<double> uniform(-1., 1.);
      for (unsigned int i = 0; i < cloud.size(); ++i)
        {
          Tensor<1, dim> d;
          do
            for (unsigned int k = 0; k < dim; ++k)
              d[k] = uniform(generator);
          while (d.norm() > 1.);
          cloud.position[i] += amplitude * cloud.alpha_size[i] * d;
        }
    }

    /// True when every node of every body element is in that element's
    /// body, and every interface element spans two bodies or more.
    template <int dim>
    bool
      classification_is_consistent(const ParticleCloud<dim> &cloud,
                                   const MeshTopology<dim>  &topology)
    {
      for (unsigned int e = 0; e < topology.cells.size(); ++e)
        for (const unsigned int i : topology.cells[e])
          if (cloud.body[i] != topology.cell_body[e])
            return false;
      for (const auto &c : topology.interface_cells)
        {
          bool mixed = false;
          for (const unsigned int i : c)
            mixed = mixed || (cloud.body[i] != cloud.body[c[0]]);
          if (!mixed)
            return false;
        }
      return true;
    }
  } // namespace test
} // namespace pfem
