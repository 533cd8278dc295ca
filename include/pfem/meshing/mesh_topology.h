// What one remesh produces (§2.3): the body elements, the interface and
// open elements, the free-surface facets. Its own header, so that the rooms
// that read a mesh (contact, transfer, the step modules) include only this.
#pragma once

#include <pfem/core/particle_cloud.h>

#include <array>
#include <cstdint>
#include <vector>

namespace pfem
{
  /**
   * What one remesh produces. Everything refers to particle indices of the
   * cloud it was built from; it is valid for one step only.
   */
  template <int dim>
  struct MeshTopology
  {
    /// Body elements: all nodes in one body; positively oriented.
    std::vector<std::array<unsigned int, dim + 1>> cells;
    /// Body of each element of `cells`.
    std::vector<unsigned int> cell_body;
    /// Interface elements (Fig. 8): Delaunay elements with nodes in two or
    /// more bodies, whatever their shape (build) or those of the given
    /// cells (from_cells); positively oriented. Never part of the
    /// mechanics of a body; the contact room selects its elements from
    /// them by the gap across them.
    std::vector<std::array<unsigned int, dim + 1>> interface_cells;
    /// Delaunay elements of one body that are not body elements (dropped
    /// by the alpha test, Box 2 or as slivers); positively oriented. The
    /// candidates of self-contact (Box 3).
    std::vector<std::array<unsigned int, dim + 1>> open_cells;
    /// Free-surface facets of the body elements (a facet of exactly one
    /// body element of its body), ordered so that their right-hand normal
    /// points out of the body.
    std::vector<std::array<unsigned int, dim>> boundary_faces;
    /// The element of `cells` each boundary facet belongs to; invalid for
    /// a facet of a dropped sliver at the surface (slivers fill space for
    /// the boundary recognition, but are not in `cells`).
    std::vector<unsigned int> boundary_face_cell;
    /// Per particle: true when it is a node of at least one body element.
    std::vector<bool> particle_in_mesh;
    /// The tessellation each body's elements were taken from: every finite
    /// Delaunay element of the body (alpha-rejected, Box 2 and slivers
    /// included), positively oriented, as particle ids (which survive the
    /// insertion and removal of particles); `tessellation_body` is the body
    /// of each. The next remesh keeps a body's tessellation while it is
    /// still Delaunay to Meshing/Reuse tolerance (AlphaShapeMesher::build).
    std::vector<std::array<std::uint64_t, dim + 1>> tessellation;
    std::vector<unsigned int>                       tessellation_body;

    // statistics of the remesh
    unsigned int n_delaunay_cells = 0; ///< finite Delaunay elements
    unsigned int n_removed_alpha  = 0; ///< dropped by the alpha test (Eq. 2)
    unsigned int n_removed_box2   = 0; ///< dropped by the Box 2 refinement
    unsigned int n_slivers        = 0; ///< near-degenerate elements dropped
    /// bodies whose previous tessellation was kept (not checkpointed)
    unsigned int n_bodies_reused = 0;
    /// bodies tessellated anew by CGAL (not checkpointed)
    unsigned int n_bodies_tessellated = 0;

    /// Sum of the volumes of the body elements (of one body if given).
    double
      volume(const ParticleCloud<dim> &cloud,
             const unsigned int body = numbers::invalid_unsigned_int) const;
  };

} // namespace pfem
