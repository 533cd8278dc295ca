// What is measured on a mesh and its particles (§2.3): the volume of the
// body elements, the spatial order of elements, their unique edges and the
// adjacency of the nodes, the alpha sizes of Eq. (1), and the free-surface
// flags and normals.
#include <pfem/meshing/alpha_shape_mesher.h>

#include "mesher_internal.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace pfem
{
  using meshing_internal::vertices_of;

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
