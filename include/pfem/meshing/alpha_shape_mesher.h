// The PFEM mesher (§2.3): CGAL Delaunay of all particles, the alpha-shape
// test of every element, the Box 2 boundary refinement, sliver removal, and
// the classification of elements into bodies and interface elements.
#pragma once

#include <pfem/core/parameter_table.h>
#include <pfem/core/particle_cloud.h>
#include <pfem/meshing/mesh_topology.h>

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <vector>

namespace pfem
{
  /**
   * Builds a MeshTopology from the particle positions, deterministically
   * (every MPI rank gets the same result from the same cloud).
   */
  template <int dim>
  class AlphaShapeMesher
  {
  public:
    /// The mesher's entries of subsection "Meshing": the loop declares
    /// and reads them with the rest of the subsection, as one table.
    static const ParameterTable<AlphaShapeMesher> &
      table();

    /// Delaunay + alpha test + Box 2 + sliver removal + classification.
    /// Box 2 uses the free-surface flags and normals the cloud carries from
    /// the previous mesh. On return the cloud's free_surface / free_flying
    /// flags and outward normals describe the new mesh.
    ///
    /// With `previous` (the last mesh) and reuse_delaunay, a body whose
    /// particles are those of its previous tessellation keeps that
    /// tessellation while it is still Delaunay to reuse_tolerance
    /// (still_delaunay); the others get a new CGAL Delaunay.
    MeshTopology<dim>
      build(ParticleCloud<dim>      &cloud,
            const MeshTopology<dim> *previous = nullptr) const;

    /// The topology of a given set of elements (the initial mesh, or the
    /// previous step's connectivity when remeshing is off): classification,
    /// boundary facets, flags and normals, no Delaunay and no alpha test.
    MeshTopology<dim>
      from_cells(
        ParticleCloud<dim>                                   &cloud,
        const std::vector<std::array<unsigned int, dim + 1>> &cells) const;

    /// Default of `Alpha` (Eq. 2, R <= alpha h_e). Measured R/h_e: kept
    /// elements of undistorted meshes <= 0.68 (2D lattices, Gmsh 0.65),
    /// <= 0.85 (3D: Kuhn lattice 0.75, Gmsh tetrahedra 0.85); elements
    /// across a gap of 1.5 h >= 0.75 (2D), across 2 h >= 0.90 (3D). 2D takes
    /// the margin towards distorted bodies (a 20 % jitter keeps its interior
    /// at 0.78, not at 0.72); see table().
    static constexpr double default_alpha = (dim == 2) ? 0.78 : 0.88;

    // parameters (public for tests; set through table() in runs)
    double alpha           = default_alpha; ///< see table()
    bool   box2_refinement = true;
    double box2_tolerance  = 0.0;
    /// Elements of shape quality (simplex::quality) below this are
    /// slivers. Undistorted meshes have >= 0.57 (lattices), >= 0.26 (Gmsh
    /// tetrahedra); a Delaunay of nearly coplanar surface points gives
    /// 1e-16.
    double sliver_threshold = 0.01;
    /// Radius of the contact search, times h (see table()).
    double contact_band = 2.0;
    /// Keep a body's previous tessellation while still Delaunay.
    bool reuse_delaunay = true;
    /// Relative tolerance of that test (see table()).
    double reuse_tolerance = 0.05;
  };

  /// Sort elements in Morton (Z-curve) order of their centroids: the FE
  /// space numbers cells and DoFs in element order, and a spatially
  /// coherent order keeps the assembly and the solvers cache friendly
  /// (CGAL's storage order costs 1.5x in assembly and solve on 400 k DoFs).
  /// Done where elements are made (a new tessellation, the initial mesh),
  /// not at every step: a kept tessellation keeps its order, so a kept
  /// mesh is numbered as a rebuilt one would be.
  template <int dim>
  void
    sort_cells_spatially(std::vector<std::array<unsigned int, dim + 1>> &cells,
                         const ParticleCloud<dim>                       &cloud);

  /// What still_delaunay found wrong first (none when it returns true).
  enum class DelaunayDefect
  {
    none,
    inverted,     ///< an element of zero or negative volume
    non_manifold, ///< a facet shared by more than two elements
    open_hull,    ///< a hull ridge not shared by two hull facets
    not_delaunay, ///< a neighbour inside an element's circumsphere
    concave_hull  ///< the hull is no longer convex
  };

  /**
   * True when `cells` (positively oriented when made) is still a Delaunay
   * tessellation of the current particle positions to within `tolerance`:
   * every element has positive volume; every interior facet is locally
   * Delaunay, i.e. the node across it lies no closer to the circumcentre
   * of the element than (1 - tolerance) R; and the hull is locally
   * convex: across each hull ridge the far node of one hull facet lies no
   * further than tolerance * (its distance to the ridge) outside the plane
   * of the other. By the Delaunay lemma this makes it a Delaunay
   * tessellation (with tolerance 0) of the convex hull of its nodes.
   * `worst` returns the largest relative violation of the sphere test.
   */
  template <int dim>
  DelaunayDefect
    still_delaunay(const std::vector<std::array<unsigned int, dim + 1>> &cells,
                   const ParticleCloud<dim>                             &cloud,
                   const double tolerance,
                   double      &worst);

  /// The distinct edges (i, j), i < j, of `cells`, in increasing (i, j)
  /// order: the order of sorting all edges and removing duplicates, made
  /// in linear time (a counting sort by i, then each node's few j).
  template <int dim>
  std::vector<std::pair<unsigned int, unsigned int>>
    unique_edges(const std::vector<std::array<unsigned int, dim + 1>> &cells);

  /// The nodes adjacent to each node of `n_nodes` through `edges` (both
  /// ends of each edge): node p's are neighbour[start[p]] to
  /// neighbour[start[p + 1] - 1], in the order of the edges.
  struct NodeAdjacency
  {
    NodeAdjacency(
      const std::vector<std::pair<unsigned int, unsigned int>> &edges,
      const unsigned int                                        n_nodes);
    std::vector<unsigned int> start, neighbour;
  };

  /// Eq. (1): alpha size h_j = mean distance from particle j to the
  /// particles it shares a body element with. Particles in no element keep
  /// their h.
  template <int dim>
  void
    compute_alpha_sizes(const MeshTopology<dim> &topology,
                        ParticleCloud<dim>      &cloud);

  /// Outward unit normals of the free-surface particles (area-weighted mean
  /// of their boundary facets' normals) and the free_surface / free_flying
  /// flags, from a topology.
  template <int dim>
  void
    update_surface_flags_and_normals(const MeshTopology<dim> &topology,
                                     ParticleCloud<dim>      &cloud);

  /// What one call of ParticleRefinement::refine did.
  struct RefinementStatistics
  {
    unsigned int inserted = 0;
    unsigned int released = 0;
  };

  /**
   * Box 4 step 4: insert particles where body elements have grown too large
   * and release particles that have come too close to another particle of
   * their body. New particles get the state interpolated linearly from the
   * element they are inserted in; a released particle's momentum is handed
   * to its neighbours so that the total (lumped) momentum is unchanged.
   * Thresholds are the documented entries of subsection "Meshing".
   */
  template <int dim>
  class ParticleRefinement
  {
  public:
    /// The refinement's entries of subsection "Meshing" (with the rest of
    /// the subsection, as AlphaShapeMesher::table).
    static const ParameterTable<ParticleRefinement> &
      table();

    /// Modifies the cloud; the topology is invalid afterwards.
    RefinementStatistics
      refine(ParticleCloud<dim>      &cloud,
             const MeshTopology<dim> &topology) const;

    bool   enabled          = true;
    double insertion_factor = 2.0;  ///< see table()
    double release_factor   = 0.25; ///< see table()
  };
} // namespace pfem
