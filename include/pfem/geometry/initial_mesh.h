// Initial meshes: the source of each body's particles (Box 4 step 1).
// A body's particles are the vertices of an initial simplex mesh, read from
// a Gmsh file or made by a built-in generator.
#pragma once

#include <deal.II/base/point.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace pfem
{
  using namespace dealii;

  /**
   * A simplex mesh (triangles in 2D, tetrahedra in 3D) with tagged boundary
   * facets. Vertices not referenced by any cell are never present.
   */
  template <int dim>
  struct InitialMesh
  {
    std::vector<Point<dim>>                        vertices;
    std::vector<std::array<unsigned int, dim + 1>> cells;
    /// Physical group of each cell (0 when the file gives none).
    std::vector<int> cell_tags;
    /// Tagged boundary facets (segments in 2D, triangles in 3D): vertex
    /// indices, and the tag (Gmsh physical group, or the generator's
    /// boundary id documented with each generator).
    std::vector<std::array<unsigned int, dim>> boundary_faces;
    std::vector<int>                           boundary_face_tags;

    /// Sum of the (absolute) simplex volumes, m^dim.
    double
      volume() const;

    /// Make every cell positively oriented (swap two vertices of cells with
    /// negative signed volume).
    void
      orient_cells();

    /// Vertex indices that lie on a facet with the given tag (sorted).
    std::vector<unsigned int>
      vertices_with_tag(const int tag) const;

    /// Signed volume of one cell (positive for a positively oriented one:
    /// counter-clockwise in 2D, right-handed in 3D), m^dim.
    double
      signed_cell_volume(const unsigned int cell) const;

    /// Radius ratio of one cell, dim * inradius / circumradius: 1 for the
    /// regular simplex, 0 for a degenerate one.
    double
      cell_quality(const unsigned int cell) const;

    /// The smallest cell_quality() of all cells (1 for an empty mesh).
    double
      min_quality() const;
  };

  /**
   * Read a Gmsh mesh (ASCII format 2.2 or 4.1) with triangles (dim = 2) or
   * tetrahedra (dim = 3). Physical groups of dimension dim-1 become
   * boundary-facet tags, of dimension dim cell tags. Lower-dimensional
   * elements and other element types are ignored; unreferenced nodes are
   * dropped. Throws std::runtime_error naming the file, the line and the
   * reason on any error (missing file, unsupported format, no cell of the
   * right dimension, a zero-volume cell ...).
   */
  template <int dim>
  InitialMesh<dim>
    read_gmsh(const std::string &filename);

  /// How to mesh a Gmsh geometry (.geo) file.
  struct GmshGeometryOptions
  {
    /// > 0: cap on the element size (Gmsh's Mesh.MeshSizeMax), m.
    double mesh_size = 0.;
    /// Factor on every element size of the .geo (Mesh.MeshSizeFactor).
    double size_factor = 1.;
    /// Numbers given to the .geo before it is read (Gmsh's -setnumber):
    /// the .geo reads them with DefineConstant[ name = default ];.
    std::vector<std::pair<std::string, double>> parameters;
  };

  /**
   * Mesh a Gmsh geometry file (.geo) through the Gmsh API (libgmsh) and
   * read the mesh as read_gmsh does. Gmsh runs on one thread with its
   * default algorithms, so that the same file gives the same mesh on every
   * rank and in every run, and the same mesh as `gmsh -2|-3 file.geo`.
   * Throws std::runtime_error naming the file and Gmsh's message on any
   * error.
   */
  template <int dim>
  InitialMesh<dim>
    mesh_gmsh_geometry(const std::string         &filename,
                       const GmshGeometryOptions &options = {});

  /// Built-in generators. Every generator takes a target spacing h > 0
  /// (the particle distance, m) and returns a positively oriented simplex
  /// mesh whose boundary vertices lie exactly on the nominal boundary
  /// (to round-off). The cells cover the convex hull of the vertices for the
  /// convex shapes, so that a Delaunay triangulation of the same vertices
  /// covers the same volume. boundary_faces are exactly the facets of one
  /// cell, ordered so that their right-hand normal points out of the body.
  /// cell_tags are 0. Throws std::invalid_argument on h <= 0 or an empty
  /// shape.
  namespace generators
  {
    /// Rectangle [p0, p1] (2D). Boundary ids: 1 x = x0, 2 x = x1,
    /// 3 y = y0, 4 y = y1.
    InitialMesh<2>
      rectangle(const Point<2> &p0, const Point<2> &p1, const double h);

    /// Box [p0, p1] (3D). Boundary ids: 1 x = x0, 2 x = x1, 3 y = y0,
    /// 4 y = y1, 5 z = z0, 6 z = z1.
    InitialMesh<3>
      box(const Point<3> &p0, const Point<3> &p1, const double h);

    /// Disk of the given radius (2D). Boundary id 1: the circle.
    InitialMesh<2>
      disk(const Point<2> &center, const double radius, const double h);

    /// Annulus inner_radius < r < outer_radius (2D). Boundary ids:
    /// 1 inner circle, 2 outer circle.
    InitialMesh<2>
      annulus(const Point<2> &center,
              const double    inner_radius,
              const double    outer_radius,
              const double    h);

    /// Circular cylinder with its axis along z, from base_center to
    /// base_center + height e_z (3D). Boundary ids: 1 lateral surface,
    /// 2 bottom, 3 top.
    InitialMesh<3>
      cylinder(const Point<3> &base_center,
               const double    radius,
               const double    height,
               const double    h);

    /// Ball (3D). Boundary id 1: the sphere.
    InitialMesh<3>
      sphere(const Point<3> &center, const double radius, const double h);
  } // namespace generators
} // namespace pfem
