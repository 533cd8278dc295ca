// The meshing room's entries of subsection "Meshing": those of the mesher
// (AlphaShapeMesher) and of the particle refinement (ParticleRefinement).
// The loop declares and reads them with the rest of the subsection, as one
// table (simulator/parameters.cc).
#include <pfem/core/input.h>
#include <pfem/meshing/alpha_shape_mesher.h>

namespace pfem
{
  template <int dim>
  const ParameterTable<AlphaShapeMesher<dim>> &
    AlphaShapeMesher<dim>::table()
  {
    static const AlphaShapeMesher<dim> defaults;

    static const auto rows =
      ParameterTable<AlphaShapeMesher<dim>>()
        .add(
          "Alpha",
          Patterns::Tools::to_string(defaults.alpha),
          Patterns::Double(0.),
          "Alpha-shape parameter of Eq. (2), dimensionless: a Delaunay element "
          "is kept when its circumradius R <= Alpha * h_e, h_e being the mean "
          "alpha size (Eq. 1) of its nodes. Defaults: 0.78 in 2D, 0.88 in 3D. "
          "Undistorted meshes have R/h_e <= 0.68 (2D lattice and Gmsh) and <= "
          "0.75 (3D lattice; <= 0.85 in Gmsh tetrahedra), so they are "
          "recovered "
          "exactly. Across a gap of 1.5 h the elements have R/h_e >= 0.75 in "
          "2D "
          "(kept open with Box 2) and 0.73-0.82 in 3D (bridged; gaps of 2 h "
          "and "
          "more, R/h_e >= 0.90, stay open).",
          [](ParameterHandler &prm, AlphaShapeMesher<dim> &mesher) {
            mesher.alpha = prm.get_double("Alpha");
            if (!(mesher.alpha > 0.))
              throw InputError("Meshing/Alpha",
                               "must be > 0: with Alpha = 0 the alpha-shape "
                               "test keeps no element and every body "
                               "vanishes");
          })
        .add(
          "Sliver threshold",
          Patterns::Tools::to_string(defaults.sliver_threshold),
          Patterns::Double(0., 1.),
          "Minimum shape quality of a kept element, dimensionless: the quality "
          "is V / l_rms^dim divided by the same ratio of the regular simplex "
          "(1 "
          "for the equilateral triangle / regular tetrahedron, 0 for a "
          "degenerate one; l_rms is the root mean square edge length). "
          "Elements "
          "below it (slivers, near-collinear triangles) are dropped.",
          &AlphaShapeMesher<dim>::sliver_threshold)
        .add(
          "Contact band",
          Patterns::Tools::to_string(defaults.contact_band),
          Patterns::Double(0.),
          "Radius of the contact search, dimensionless, times the larger alpha "
          "size of a particle pair: a surface particle takes part in the "
          "tessellation of the contact domain between bodies (Fig. 8) when a "
          "surface particle of another body faces it within this distance. "
          "Must "
          "exceed Contact/Detection distance plus about half a spacing.",
          &AlphaShapeMesher<dim>::contact_band)
        .add(
          "Reuse Delaunay",
          defaults.reuse_delaunay ? "true" : "false",
          Patterns::Bool(),
          "Keep a body's tessellation from the last remesh while it is still a "
          "Delaunay tessellation of the moved particles (to Reuse tolerance) "
          "and the body has the same particles; otherwise tessellate it anew. "
          "The alpha test, Box 2 and the sliver test run on it as on a new "
          "one. "
          "Points in degenerate position (a lattice: four cocircular or five "
          "cospherical points) have many Delaunay tessellations, and a new one "
          "of slightly moved points splits them another way at every step, in "
          "3D with flat slivers between the splits; keeping the last one keeps "
          "the elements the state was computed on. false: a new CGAL Delaunay "
          "of every body at every step.",
          &AlphaShapeMesher<dim>::reuse_delaunay)
        .add(
          "Reuse tolerance",
          Patterns::Tools::to_string(defaults.reuse_tolerance),
          Patterns::Double(0., 1.),
          "Relative tolerance of the test of Reuse Delaunay, dimensionless: a "
          "kept tessellation must have positive element volumes, every node "
          "across an interior facet must lie at least (1 - tolerance) R from "
          "the circumcentre of the element (R its circumradius), and the hull "
          "must stay convex (a node at most tolerance times its distance to "
          "the "
          "shared ridge outside a neighbouring hull facet's plane). 0 accepts "
          "only exact Delaunay tessellations (rounding then rejects degenerate "
          "ones).",
          &AlphaShapeMesher<dim>::reuse_tolerance)
        .add(
          "Box 2 refinement",
          defaults.box2_refinement ? "true" : "false",
          Patterns::Bool(),
          "Apply the boundary refinement of Box 2: body elements whose nodes "
          "all lay on the previous free surface are dropped when their centre "
          "lies outside the body as seen along the inward normals of their "
          "nodes.",
          &AlphaShapeMesher<dim>::box2_refinement)
        .add(
          "Box 2 tolerance",
          Patterns::Tools::to_string(defaults.box2_tolerance),
          Patterns::Double(0., 1.),
          "Box 2 marks a vertex false when n_in . d < -tolerance * |d|, with d "
          "the vector from the vertex to the element centre, dimensionless "
          "(the "
          "sine of the angle by which d may point out of the tangent plane "
          "before the vertex counts as outside; absorbs the error of normals "
          "averaged from the previous mesh).",
          &AlphaShapeMesher<dim>::box2_tolerance);
    return rows;
  }

  template <int dim>
  const ParameterTable<ParticleRefinement<dim>> &
    ParticleRefinement<dim>::table()
  {
    static const ParticleRefinement<dim> defaults;

    static const auto rows =
      ParameterTable<ParticleRefinement<dim>>()
        .add("Particle refinement",
             defaults.enabled ? "true" : "false",
             Patterns::Bool(),
             "Insert and release particles before each remesh (Box 4 step 4).",
             &ParticleRefinement<dim>::enabled)
        .add(
          "Insertion size factor",
          Patterns::Tools::to_string(defaults.insertion_factor),
          Patterns::Double(1.),
          "A particle is inserted at the centroid of a body element whose "
          "longest edge exceeds this factor times h_e (the mean alpha size of "
          "its nodes, Eq. 1), dimensionless. Undistorted meshes have longest "
          "edge / h_e <= 1.6, so the default acts only on elements stretched "
          "by "
          "about 25 % or more.",
          &ParticleRefinement<dim>::insertion_factor)
        .add(
          "Release distance factor",
          Patterns::Tools::to_string(defaults.release_factor),
          Patterns::Double(0., 1.),
          "A particle is released when it is closer than this factor times the "
          "mean alpha size of the pair to another particle of its body it "
          "shares an element with, dimensionless. Of each close pair at most "
          "one particle is released per call; prescribed particles never are, "
          "interior ones before free-surface ones.",
          &ParticleRefinement<dim>::release_factor);
    return rows;
  }

  template const ParameterTable<AlphaShapeMesher<2>> &
    AlphaShapeMesher<2>::table();
  template const ParameterTable<AlphaShapeMesher<3>> &
    AlphaShapeMesher<3>::table();
  template const ParameterTable<ParticleRefinement<2>> &
    ParticleRefinement<2>::table();
  template const ParameterTable<ParticleRefinement<3>> &
    ParticleRefinement<3>::table();
} // namespace pfem
