// The 2D mesher (§2.3): an undistorted initial mesh is recovered from its
// vertices alone, bodies are not joined, notches stay open, jittered
// particles give no slivers, Box 2 keeps convex corners, flags and normals.
#include "test_meshing_common.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace pfem;
using namespace pfem::test;

namespace
{
  // Volumes are sums of ~1e3 simplex volumes each exact to a few ulp;
  // their round-off is ~1e-14 relative, so 1e-12 separates "the same
  // elements' union" from losing or adding even one element (~1e-3).
  constexpr double volume_tolerance = 1e-12;

  /// Initial mesh -> particles -> initial topology -> build. Returns the
  /// topology of build and the initial volume.
  struct Rebuilt
  {
    ParticleCloud<2> cloud;
    Cells<2>         initial_cells;
    MeshTopology<2>  topology;
    double           initial_volume;
  };

  Rebuilt
    rebuild(const std::vector<InitialMesh<2>> &bodies,
            const std::vector<Tensor<1, 2>>   &shifts,
            const AlphaShapeMesher<2>         &mesher)
  {
    Rebuilt r;
    for (unsigned int b = 0; b < bodies.size(); ++b)
      add_body(bodies[b], b, r.cloud, r.initial_cells, shifts[b]);
    initial_topology(mesher, r.cloud, r.initial_cells);
    r.initial_volume = volume(r.cloud, r.initial_cells);
    r.topology       = mesher.build(r.cloud);
    return r;
  }

  Rebuilt
    rebuild(const InitialMesh<2> &mesh, const AlphaShapeMesher<2> &mesher = {})
  {
    return rebuild({mesh}, {Tensor<1, 2>()}, mesher);
  }

  void
    expect_recovered(const Rebuilt &r, const std::string &name)
  {
    const MeshTopology<2> &t = r.topology;
    std::cout << name << ": " << r.cloud.size() << " particles, "
              << r.initial_cells.size() << " initial / " << t.cells.size()
              << " rebuilt cells, Delaunay " << t.n_delaunay_cells
              << ", alpha-removed " << t.n_removed_alpha << ", Box 2 "
              << t.n_removed_box2 << ", slivers " << t.n_slivers
              << ", relative volume error "
              << t.volume(r.cloud) / r.initial_volume - 1 << std::endl;
    EXPECT_NEAR(t.volume(r.cloud) / r.initial_volume, 1., volume_tolerance)
      << name;
    // Every triangulation of the same vertices covering the same domain
    // has the same number of triangles (Euler: 2 n - n_boundary - 2 +
    // 2 n_holes), whichever diagonal CGAL picks for cocircular points.
    EXPECT_EQ(t.cells.size(), r.initial_cells.size()) << name;
    EXPECT_TRUE(t.interface_cells.empty()) << name;
    EXPECT_EQ(std::count(t.particle_in_mesh.begin(),
                         t.particle_in_mesh.end(),
                         false),
              0)
      << name;
    // Outward facets: the boundary integral gives the same volume.
    EXPECT_NEAR(volume_from_boundary(r.cloud, t) / r.initial_volume,
                1.,
                volume_tolerance)
      << name;
    EXPECT_GE(min_quality(r.cloud, t.cells),
              AlphaShapeMesher<2>().sliver_threshold);
  }
} // namespace

TEST(MeshingAlphaShape2D, RecoversRectangle)
{
  expect_recovered(rebuild(generators::rectangle({0, 0}, {2, 1}, 0.05)),
                   "rectangle");
}

TEST(MeshingAlphaShape2D, RecoversDisk)
{
  expect_recovered(rebuild(generators::disk({0.1, -0.2}, 0.5, 0.04)), "disk");
}

TEST(MeshingAlphaShape2D, RecoversAnnulus)
{
  expect_recovered(rebuild(generators::annulus({0, 0}, 0.3, 0.6, 0.03)),
                   "annulus");
}

TEST(MeshingAlphaShape2D, RecoversLShapeFromGmsh)
{
  const Rebuilt r =
    rebuild(read_gmsh<2>(std::string(PFEM_TEST_DATA_DIR) + "/l_shape.msh"));
  expect_recovered(r, "Gmsh L-shape");
  EXPECT_NEAR(r.topology.volume(r.cloud), 0.75, 1e-12);
  // The triangle across the re-entrant corner has R = 0.69 h_e and passes
  // the alpha test; only Box 2 removes it (Fig. 6).
  EXPECT_GE(r.topology.n_removed_box2, 1u);
}

TEST(MeshingAlphaShape2D, RecoversPlateWithHoleFromGmsh)
{
  expect_recovered(rebuild(read_gmsh<2>(std::string(PFEM_TEST_DATA_DIR) +
                                        "/plate_with_hole.msh")),
                   "Gmsh plate with hole");
}

TEST(MeshingAlphaShape2D, TwoBodiesOneAndAHalfHApartAreNotJoined)
{
  const double h = 0.05;
  for (const double offset : {0., 0.5 * h})
    {
      const auto a = generators::rectangle({0, 0}, {1, 1}, h);
      const auto r =
        rebuild({a, a},
                {Tensor<1, 2>(), Tensor<1, 2>({1 + 1.5 * h, offset})},
                AlphaShapeMesher<2>());
      const auto &t = r.topology;
      EXPECT_TRUE(classification_is_consistent(r.cloud, t));
      // Each body keeps exactly its own elements.
      EXPECT_NEAR(t.volume(r.cloud, 0), 1., volume_tolerance);
      EXPECT_NEAR(t.volume(r.cloud, 1), 1., volume_tolerance);
      EXPECT_EQ(t.cells.size(), r.initial_cells.size());
      // Gap elements (R/h_e = 0.75 for the offset lattice, 0.81 aligned)
      // are interface elements (Fig. 8) when they pass the alpha test.
      std::cout << "gap 1.5 h, offset " << offset / h
                << " h: interface elements " << t.interface_cells.size()
                << ", alpha-removed " << t.n_removed_alpha << std::endl;
      if (offset > 0)
        {
          EXPECT_GT(t.interface_cells.size(), 0u);
        }
    }
}

TEST(MeshingAlphaShape2D, SlotInOneBodyStaysOpen)
{
  const double h = 0.05;
  const auto   a = generators::rectangle({0, 0}, {1, 1}, h);
  // Two parts of one body side by side. The alpha test alone bridges
  // gaps up to ~1.56 h (default alpha), whatever the offset of the sides;
  // Box 2 keeps an existing narrower slot open.
  for (const double width : {1.5, 1.75})
    for (const double offset : {0., 0.5 * h})
      for (const bool box2 : {false, true})
        {
          AlphaShapeMesher<2> mesher;
          mesher.box2_refinement = box2;
          ParticleCloud<2> cloud;
          Cells<2>         cells;
          add_body(a, 0, cloud, cells);
          add_body(a, 0, cloud, cells, Tensor<1, 2>({1 + width * h, offset}));
          initial_topology(mesher, cloud, cells);
          const MeshTopology<2> t     = mesher.build(cloud);
          const double          error = t.volume(cloud) / 2. - 1;
          std::cout << "slot " << width << " h, offset " << offset / h
                    << " h, Box 2 " << box2 << ": relative volume change "
                    << error << ", Box 2 removed " << t.n_removed_box2
                    << std::endl;
          // Box 2 keeps an existing 1.5 h slot open; the alpha test alone
          // keeps 1.75 h open.
          if (box2 || width > 1.7)
            {
              EXPECT_NEAR(error, 0., volume_tolerance);
            }
        }
}

TEST(MeshingAlphaShape2D, NotchNeedsBox2AtReentrantCorners)
{
  // Rectangle 2 x 1 with a notch 2 h wide and 0.5 deep cut from the top.
  const double h = 0.05;
  const auto   mesh =
    cut(generators::rectangle({0, 0}, {2, 1}, h), [h](const Point<2> &c) {
      return !(c[0] > 1 && c[0] < 1 + 2 * h && c[1] > 0.5);
    });
  AlphaShapeMesher<2> with_box2, without_box2;
  without_box2.box2_refinement = false;
  const Rebuilt r              = rebuild(mesh, with_box2);
  expect_recovered(r, "notched rectangle");
  // The two re-entrant corners each have a right triangle R = h/sqrt2 in
  // the notch that the alpha test cannot tell from a body element.
  EXPECT_EQ(r.topology.n_removed_box2, 2u);
  const Rebuilt s = rebuild(mesh, without_box2);
  EXPECT_NEAR(s.topology.volume(s.cloud) - s.initial_volume, h * h, 1e-12);
}

TEST(MeshingAlphaShape2D, JitteredParticlesGiveNoSliversAndKeepTheArea)
{
  const double h = 0.05;
  for (const double amplitude : {0.1, 0.15, 0.2})
    for (const unsigned int seed : {1u, 2u, 3u})
      {
        AlphaShapeMesher<2> mesher;
        ParticleCloud<2>    cloud;
        Cells<2>            cells;
        add_body(generators::rectangle({0, 0}, {2, 1}, h), 0, cloud, cells);
        initial_topology(mesher, cloud, cells);
        jitter(cloud, amplitude, seed);
        const MeshTopology<2> t     = mesher.build(cloud);
        const double          error = t.volume(cloud) / 2. - 1;
        std::cout << "jitter " << amplitude << " h, seed " << seed
                  << ": area change " << error << ", min quality "
                  << min_quality(cloud, t.cells) << ", alpha-removed "
                  << t.n_removed_alpha << ", slivers " << t.n_slivers
                  << ", boundary facets " << t.boundary_faces.size()
                  << std::endl;
        EXPECT_GE(min_quality(cloud, t.cells), mesher.sliver_threshold);
        // Moving each of the 120 boundary particles by up to 0.2 h changes
        // the area by at most 0.2 h * perimeter = 2.4 % (6 h^2 of 800 h^2);
        // random signs average out to well below 1 % (observed <= 0.2 %
        // for 15 %, <= 0.7 % for 20 %). A missing interior element costs
        // 0.06 %.
        EXPECT_LT(std::abs(error), 0.01);
        EXPECT_TRUE(std::none_of(t.particle_in_mesh.begin(),
                                 t.particle_in_mesh.end(),
                                 [](const bool b) { return !b; }));
      }
}

TEST(MeshingAlphaShape2D, Box2KeepsConvexCorners)
{
  // Coarse rectangles, including one element thick (every node on the
  // surface, so Box 2 examines every element).
  for (const double height : {1.0, 0.25, 0.125})
    {
      const Rebuilt r =
        rebuild(generators::rectangle({0, 0}, {1, height}, 0.125));
      EXPECT_EQ(r.topology.n_removed_box2, 0u) << height;
      EXPECT_NEAR(r.topology.volume(r.cloud), height, 1e-14);
    }
}

TEST(MeshingAlphaShape2D, FreeSurfaceFlagsAndNormalsOfARectangle)
{
  const double        h = 0.25;
  AlphaShapeMesher<2> mesher;
  ParticleCloud<2>    cloud;
  Cells<2>            cells;
  add_body(generators::rectangle({0, 0}, {2, 1}, h), 0, cloud, cells);
  // A stray particle far away belongs to no element: free flying.
  const unsigned int stray = cloud.add_particle(Point<2>(10, 10), 0, 0, h);
  initial_topology(mesher, cloud, cells);
  for (const bool rebuilt : {false, true})
    {
      const MeshTopology<2> t =
        rebuilt ? mesher.build(cloud) : mesher.from_cells(cloud, cells);
      EXPECT_EQ(t.boundary_faces.size(), 2 * (8 + 4));
      for (unsigned int i = 0; i < cloud.size(); ++i)
        {
          const Point<2> &x = cloud.position[i];
          if (i == stray)
            {
              EXPECT_FALSE(t.particle_in_mesh[i]);
              EXPECT_TRUE(cloud.has_flag(i, ParticleFlags::free_flying));
              EXPECT_FALSE(cloud.has_flag(i, ParticleFlags::free_surface));
              continue;
            }
          EXPECT_FALSE(cloud.has_flag(i, ParticleFlags::free_flying));
          Tensor<1, 2> expected;
          if (x[0] == 0)
            expected[0] = -1;
          if (x[0] == 2)
            expected[0] = 1;
          if (x[1] == 0)
            expected[1] = -1;
          if (x[1] == 1)
            expected[1] = 1;
          const bool on_surface = expected.norm() > 0;
          EXPECT_EQ(cloud.has_flag(i, ParticleFlags::free_surface), on_surface);
          if (on_surface)
            // Corners: equal edge lengths, so the area-weighted mean is
            // the diagonal; the lattice coordinates are exact, so are the
            // normals up to round-off.
            expected /= expected.norm();
          EXPECT_NEAR((cloud.normal[i] - expected).norm(), 0., 1e-14)
            << "particle at " << x;
        }
    }
}

TEST(MeshingAlphaShape2D, AlphaSizesOfALattice)
{
  const double        h = 0.1;
  AlphaShapeMesher<2> mesher;
  ParticleCloud<2>    cloud;
  Cells<2>            cells;
  add_body(generators::rectangle({0, 0}, {1, 1}, h), 0, cloud, cells);
  const unsigned int isolated = cloud.add_particle(Point<2>(5, 5), 0, 0, 0.3);
  initial_topology(mesher, cloud, cells);
  // Eq. (1): an interior node of the right-triangle lattice has 4
  // neighbours at h and 2 at sqrt(2) h.
  const double interior = (4 + 2 * std::sqrt(2.)) / 6 * h;
  for (unsigned int i = 0; i + 1 < cloud.size(); ++i)
    {
      const Point<2> &x = cloud.position[i];
      if (x[0] > 0 && x[0] < 1 && x[1] > 0 && x[1] < 1)
        {
          EXPECT_NEAR(cloud.alpha_size[i], interior, 1e-15);
        }
    }
  // A particle in no element keeps its h.
  EXPECT_EQ(cloud.alpha_size[isolated], 0.3);
}

TEST(MeshingAlphaShape2D, DeterministicAndParameters)
{
  AlphaShapeMesher<2> mesher;
  ParticleCloud<2>    cloud;
  Cells<2>            cells;
  add_body(generators::disk({0, 0}, 1, 0.1), 0, cloud, cells);
  initial_topology(mesher, cloud, cells);
  jitter(cloud, 0.15, 7);
  ParticleCloud<2>      copy = cloud;
  const MeshTopology<2> a    = mesher.build(cloud);
  const MeshTopology<2> b    = mesher.build(copy);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.boundary_faces, b.boundary_faces);

  ParameterHandler prm;
  AlphaShapeMesher<2>::table().declare(prm, "Meshing");
  prm.enter_subsection("Meshing");
  EXPECT_EQ(prm.get_double("Alpha"), AlphaShapeMesher<2>::default_alpha);
  prm.set("Alpha", "0.9");
  prm.set("Box 2 refinement", "false");
  prm.leave_subsection();
  AlphaShapeMesher<2>::table().parse(prm, "Meshing", mesher);
  EXPECT_EQ(mesher.alpha, 0.9);
  EXPECT_FALSE(mesher.box2_refinement);
}
