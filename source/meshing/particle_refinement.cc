// Box 4 step 4: insert particles where body elements have grown, release
// particles that have come too close to another particle of their body.
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/meshing/simplex_geometry.h>

#include "mesher_internal.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace pfem
{
  template <int dim>
  RefinementStatistics
    ParticleRefinement<dim>::refine(ParticleCloud<dim>      &cloud,
                                    const MeshTopology<dim> &topology) const
  {
    RefinementStatistics statistics;
    if (!enabled)
      return statistics;
    const unsigned int n = cloud.size();
    AssertDimension(topology.particle_in_mesh.size(), n);

    // Neighbours in the sense of Eq. (1): particles sharing a body element
    // (so always of the same body), as unique edges and as an adjacency.
    const std::vector<std::pair<unsigned int, unsigned int>> edges =
      unique_edges<dim>(topology.cells);
    const NodeAdjacency adjacency(edges, n);
    const auto         &offset   = adjacency.start;
    const auto         &adjacent = adjacency.neighbour;

    // ---- release ----
    // Close pairs, closest first (ties by index, so the result does not
    // depend on anything but the cloud and the topology).
    std::vector<std::tuple<double, unsigned int, unsigned int>> close_pairs;
    for (const auto &[i, j] : edges)
      {
        const double d = cloud.position[i].distance(cloud.position[j]);
        if (d <
            release_factor * 0.5 * (cloud.alpha_size[i] + cloud.alpha_size[j]))
          close_pairs.emplace_back(d, i, j);
      }
    std::sort(close_pairs.begin(), close_pairs.end());

    std::vector<bool> released(n, false);
    // A particle that gave or received momentum in this call is neither
    // released nor receives again: the releases are then independent of
    // their order, and each close pair loses at most one particle.
    std::vector<bool> locked(n, false);
    const auto        releasable = [&](const unsigned int i) {
      return !locked[i] && !cloud.has_flag(i, ParticleFlags::prescribed);
    };
    for (const auto &[d, i, j] : close_pairs)
      {
        (void)d;
        if (locked[i] || locked[j])
          continue;
        unsigned int r;
        if (releasable(i) && releasable(j))
          {
            // Keep the surface well resolved: release an interior particle
            // before a surface one, else the later-added particle.
            const bool si = cloud.has_flag(i, ParticleFlags::free_surface);
            const bool sj = cloud.has_flag(j, ParticleFlags::free_surface);
            r             = (si != sj) ? (si ? j : i) : j;
          }
        else if (releasable(i))
          r = i;
        else if (releasable(j))
          r = j;
        else
          continue;

        // The released particle's lumped mass (proxy m = h^dim, the volume
        // it represents for a uniform density) passes to its neighbours in
        // proportion to their own, and its momentum with it:
        //   m_n' = m_n + m_r m_n / M,   m_n' v_n' = m_n v_n + (m_r m_n / M)
        //   v_r,
        // with M the neighbours' total mass. Sum m h^dim and sum m v are
        // unchanged, and a uniform velocity stays uniform. The new mass is
        // stored as h_n' = (m_n')^(1/dim); the next Eq. (1) supersedes it.
        const double m_r = std::pow(cloud.alpha_size[r], dim);
        double       M   = 0;
        for (unsigned int k = offset[r]; k < offset[r + 1]; ++k)
          M += std::pow(cloud.alpha_size[adjacent[k]], dim);
        if (!(M > 0))
          continue;
        for (unsigned int k = offset[r]; k < offset[r + 1]; ++k)
          {
            const unsigned int q   = adjacent[k];
            const double       m_q = std::pow(cloud.alpha_size[q], dim);
            const double       dm  = m_r * m_q / M;
            cloud.velocity[q] =
              (m_q * cloud.velocity[q] + dm * cloud.velocity[r]) / (m_q + dm);
            cloud.alpha_size[q] = std::pow(m_q + dm, 1. / dim);
            locked[q]           = true;
          }
        released[r] = true;
        locked[r]   = true;
        ++statistics.released;
      }

    // ---- insertion ----
    const std::vector<double> weights(dim + 1, 1. / (dim + 1));
    for (const auto &cell : topology.cells)
      {
        bool touched = false;
        for (const unsigned int i : cell)
          touched = touched || released[i];
        if (touched)
          continue;
        std::array<Point<dim>, dim + 1> x;
        double                          h = 0;
        for (unsigned int k = 0; k <= dim; ++k)
          {
            x[k] = cloud.position[cell[k]];
            h += cloud.alpha_size[cell[k]] / (dim + 1);
          }
        if (!(simplex::longest_edge<dim>(x) > insertion_factor * h))
          continue;
        // A centroid that close to a node would be released by the next
        // call (a needle element): inserting there only churns particles.
        const Point<dim> c       = simplex::centroid<dim>(x);
        double           nearest = std::numeric_limits<double>::max();
        for (const auto &p : x)
          nearest = std::min(nearest, c.distance(p));
        if (nearest < release_factor * h)
          continue;
        // Barycentric interpolation at the centroid: exact for fields
        // linear over the element (position, velocity, stress, ...).
        cloud.add_interpolated_particle(std::vector<unsigned int>(cell.begin(),
                                                                  cell.end()),
                                        weights);
        ++statistics.inserted;
      }

    released.resize(cloud.size(), false);
    if (statistics.released > 0)
      cloud.remove_particles(released);
    return statistics;
  }

  template class ParticleRefinement<2>;
  template class ParticleRefinement<3>;
} // namespace pfem
