// Helpers of the mesher (§2.3) shared by its source files: the vertices of
// an element, its positive orientation, and the facets of a set of elements
// sorted so that neighbours are adjacent. Private to source/meshing.
#pragma once

#include <pfem/core/particle_cloud.h>
#include <pfem/meshing/simplex_geometry.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace pfem
{
  namespace meshing_internal
  {
    /// The positions of the nodes of an element.
    template <int dim>
    std::array<Point<dim>, dim + 1>
      vertices_of(const std::array<unsigned int, dim + 1> &cell,
                  const ParticleCloud<dim>                &cloud)
    {
      return cell_vertices(cloud, cell);
    }

    /// Swaps two nodes of an element of negative volume.
    template <int dim>
    void
      orient_positively(std::array<unsigned int, dim + 1> &cell,
                        const ParticleCloud<dim>          &cloud)
    {
      if (simplex::signed_volume<dim>(vertices_of<dim>(cell, cloud)) < 0)
        std::swap(cell[0], cell[1]);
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
  } // namespace meshing_internal
} // namespace pfem
