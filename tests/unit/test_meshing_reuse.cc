// Meshing/Reuse Delaunay: a body keeps its previous tessellation while it is
// still Delaunay (still_delaunay), and gets a new CGAL one otherwise.
//
// The lattice of a generated box is the degenerate case the reuse is for:
// every square (cube) has four (eight) cocircular (cospherical) corners, so
// the structured elements are one of many Delaunay tessellations, and a new
// Delaunay of slightly moved particles splits the cells another way -- in
// 3D with flat slivers between the splits, which the sliver test drops.
#include "test_meshing_common.h"

#include <iostream>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace pfem;
using namespace pfem::test;

namespace
{
  template <int dim>
  InitialMesh<dim>
    lattice_box(const double h)
  {
    if constexpr (dim == 2)
      return generators::rectangle({0, 0}, {1.2, 0.8}, h);
    else
      return generators::box({0, 0, 0}, {1.2, 1.0, 0.8}, h);
  }

  /// The elements as sets of particle ids (orientation and order free).
  template <int dim>
  std::set<std::set<std::uint64_t>>
    as_sets(const ParticleCloud<dim> &cloud, const Cells<dim> &cells)
  {
    std::set<std::set<std::uint64_t>> result;
    for (const auto &c : cells)
      {
        std::set<std::uint64_t> s;
        for (const unsigned int i : c)
          s.insert(cloud.id[i]);
        result.insert(s);
      }
    return result;
  }

  /// A lattice box and its first remesh (t = 0: the lattice exactly).
  template <int dim>
  struct Lattice
  {
    AlphaShapeMesher<dim> mesher;
    ParticleCloud<dim>    cloud;
    Cells<dim>            initial_cells;
    MeshTopology<dim>     initial;
    /// the first remesh: the elements to keep
    MeshTopology<dim> first;
    Cells<dim>        cells;

    explicit Lattice(const double h = 0.1)
    {
      add_body(lattice_box<dim>(h), 0, cloud, initial_cells);
      initial = initial_topology(mesher, cloud, initial_cells);
      // the initial mesh has no tessellation to keep: a new Delaunay
      first = mesher.build(cloud, &initial);
      EXPECT_EQ(first.n_bodies_tessellated, 1u);
      // exact lattice points: every element is a lattice simplex, no sliver
      EXPECT_EQ(first.n_slivers, 0u);
      EXPECT_EQ(first.cells.size(), initial_cells.size());
      cells = first.cells;
    }
  };

  /// Moved by a small random amount: the first remesh's elements stay
  /// Delaunay to the tolerance and are kept; a new Delaunay splits the
  /// squares / cubes anew (in 3D with slivers).
  template <int dim>
  void
    small_motion_keeps_the_elements()
  {
    Lattice<dim> l;
    jitter(l.cloud, 1e-3, 1);
    // (build sets the cloud's surface flags, which Box 2 reads: each build
    // gets its own copy)
    ParticleCloud<dim>      copy  = l.cloud;
    const MeshTopology<dim> kept  = l.mesher.build(l.cloud, &l.first);
    const MeshTopology<dim> fresh = l.mesher.build(copy);
    std::cout << dim << "D lattice moved by 1e-3 h: kept " << kept.cells.size()
              << " elements (" << kept.n_slivers << " slivers), a new Delaunay "
              << fresh.cells.size() << " (" << fresh.n_slivers << " slivers)"
              << std::endl;
    EXPECT_EQ(kept.n_bodies_reused, 1u);
    EXPECT_EQ(kept.n_bodies_tessellated, 0u);
    EXPECT_EQ(fresh.n_bodies_tessellated, 1u);
    EXPECT_EQ(kept.n_slivers, 0u);
    // exactly the first remesh's elements, in their order
    EXPECT_EQ(kept.cells, l.cells);
    // the new Delaunay's split differs from the first one
    EXPECT_NE(as_sets(l.cloud, fresh.cells), as_sets(l.cloud, l.cells));
    if (dim == 3)
      EXPECT_GT(fresh.n_slivers, 0u);
    // The kept tessellation is passed on: the next remesh keeps it again.
    const MeshTopology<dim> again = l.mesher.build(l.cloud, &kept);
    EXPECT_EQ(again.n_bodies_reused, 1u);
    EXPECT_EQ(again.cells, l.cells);
  }

  /// Moved by 20 % of h: not Delaunay any more; the new tessellation is the
  /// CGAL one, the same as without a previous mesh.
  template <int dim>
  void
    large_motion_tessellates_anew()
  {
    Lattice<dim> l;
    jitter(l.cloud, 0.2, 2);
    double worst = 0;
    EXPECT_EQ(still_delaunay<dim>(l.cells, l.cloud, 0.05, worst),
              DelaunayDefect::not_delaunay);
    EXPECT_GT(worst, 0.05);
    ParticleCloud<dim>      copy  = l.cloud;
    const MeshTopology<dim> t     = l.mesher.build(l.cloud, &l.first);
    const MeshTopology<dim> fresh = l.mesher.build(copy);
    EXPECT_EQ(t.n_bodies_reused, 0u);
    EXPECT_EQ(t.n_bodies_tessellated, 1u);
    EXPECT_EQ(t.cells, fresh.cells);
    EXPECT_EQ(t.tessellation, fresh.tessellation);
  }

  /// A particle more or fewer: the tessellation is of other particles.
  template <int dim>
  void
    other_particles_tessellate_anew()
  {
    Lattice<dim>      l;
    std::vector<bool> remove(l.cloud.size(), false);
    remove[l.cloud.size() / 2] = true;
    l.cloud.remove_particles(remove);
    const MeshTopology<dim> t = l.mesher.build(l.cloud, &l.first);
    EXPECT_EQ(t.n_bodies_reused, 0u);
    EXPECT_EQ(t.n_bodies_tessellated, 1u);

    // Reuse off: always a new Delaunay.
    Lattice<dim> m;
    m.mesher.reuse_delaunay      = false;
    ParticleCloud<dim>      copy = m.cloud;
    const MeshTopology<dim> u    = m.mesher.build(m.cloud, &m.first);
    EXPECT_EQ(u.n_bodies_reused, 0u);
    EXPECT_EQ(u.cells, m.mesher.build(copy).cells);
  }

  /// Ids far apart (a cloud numbered by another program, or after most of
  /// its particles were removed): the body's particles are looked up by a
  /// sorted list instead of a table over the ids' range; the same
  /// elements are kept, and a missing particle is still noticed.
  template <int dim>
  void
    sparse_ids_keep_the_elements()
  {
    Lattice<dim> l;
    for (auto &id : l.cloud.id)
      id = 1000 * id + 7;
    for (auto &cell : l.first.tessellation)
      for (auto &id : cell)
        id = 1000 * id + 7;
    jitter(l.cloud, 1e-3, 1);
    ParticleCloud<dim>      copy = l.cloud;
    const MeshTopology<dim> kept = l.mesher.build(l.cloud, &l.first);
    EXPECT_EQ(kept.n_bodies_reused, 1u);
    EXPECT_EQ(kept.cells, l.cells);

    std::vector<bool> remove(copy.size(), false);
    remove[copy.size() / 3] = true;
    copy.remove_particles(remove);
    EXPECT_EQ(l.mesher.build(copy, &l.first).n_bodies_reused, 0u);
  }

  /// unique_edges against sorting all edges and removing the duplicates.
  template <int dim>
  void
    unique_edges_are_the_sorted_distinct_edges()
  {
    Lattice<dim> l;
    // the elements in a shuffled order, each with its nodes rotated
    Cells<dim>   cells = l.cells;
    std::mt19937 random(3);
    std::shuffle(cells.begin(), cells.end(), random);
    for (auto &cell : cells)
      std::rotate(cell.begin(),
                  cell.begin() + random() % (dim + 1),
                  cell.end());
    std::vector<std::pair<unsigned int, unsigned int>> expected;
    for (const auto &cell : cells)
      for (unsigned int a = 0; a <= dim; ++a)
        for (unsigned int b = a + 1; b <= dim; ++b)
          expected.emplace_back(std::min(cell[a], cell[b]),
                                std::max(cell[a], cell[b]));
    std::sort(expected.begin(), expected.end());
    expected.erase(std::unique(expected.begin(), expected.end()),
                   expected.end());
    EXPECT_EQ(unique_edges<dim>(cells), expected);
    EXPECT_TRUE(unique_edges<dim>(Cells<dim>()).empty());
  }
} // namespace

TEST(MeshingReuse, SparseIdsKeepTheElements2D)
{
  sparse_ids_keep_the_elements<2>();
}
TEST(MeshingReuse, SparseIdsKeepTheElements3D)
{
  sparse_ids_keep_the_elements<3>();
}
TEST(MeshingReuse, UniqueEdges2D)
{
  unique_edges_are_the_sorted_distinct_edges<2>();
}
TEST(MeshingReuse, UniqueEdges3D)
{
  unique_edges_are_the_sorted_distinct_edges<3>();
}

TEST(MeshingReuse, SmallMotionKeepsTheElements2D)
{
  small_motion_keeps_the_elements<2>();
}
TEST(MeshingReuse, SmallMotionKeepsTheElements3D)
{
  small_motion_keeps_the_elements<3>();
}
TEST(MeshingReuse, LargeMotionTessellatesAnew2D)
{
  large_motion_tessellates_anew<2>();
}
TEST(MeshingReuse, LargeMotionTessellatesAnew3D)
{
  large_motion_tessellates_anew<3>();
}
TEST(MeshingReuse, OtherParticlesTessellateAnew2D)
{
  other_particles_tessellate_anew<2>();
}
TEST(MeshingReuse, OtherParticlesTessellateAnew3D)
{
  other_particles_tessellate_anew<3>();
}

TEST(MeshingReuse, DefectsOfSmallTessellations)
{
  // A strip of two squares, four triangles, mirror-symmetric:
  //   3 --- 4 --- 5
  //   |  /  |  \  |
  //   0 --- 1 --- 2
  ParticleCloud<2> cloud;
  for (const auto &x :
       std::vector<Point<2>>{{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}})
    cloud.add_particle(x, 0, 0, 1.);
  const Cells<2> cells = {{{0, 1, 3}}, {{1, 4, 3}}, {{1, 2, 5}}, {{1, 5, 4}}};
  double         worst = 1;
  // cocircular corners: Delaunay to rounding
  EXPECT_EQ(still_delaunay<2>(cells, cloud, 1e-12, worst),
            DelaunayDefect::none);
  EXPECT_LT(worst, 1e-15);

  // Node 1 pulled up by 0.2: both squares stay Delaunay (node 4 lies
  // 0.766 from the centre (0.42, 0.5) of the circle of (0, 1, 3), R =
  // 0.653; the same on the right), the bottom of the hull turns concave
  // at node 1 (node 2 lies 0.38 of its distance outside the line 0-1).
  ParticleCloud<2> dent = cloud;
  dent.position[1]      = Point<2>(1, 0.2);
  EXPECT_EQ(still_delaunay<2>(cells, dent, 0.05, worst),
            DelaunayDefect::concave_hull);
  // by 0.01: concave by 0.02, inside the tolerance 0.05, outside 0.01
  dent.position[1] = Point<2>(1, 0.01);
  EXPECT_EQ(still_delaunay<2>(cells, dent, 0.05, worst), DelaunayDefect::none);
  EXPECT_EQ(still_delaunay<2>(cells, dent, 0.01, worst),
            DelaunayDefect::concave_hull);

  // Node 4 moved to the left of node 3: element (1, 4, 3) turns over.
  ParticleCloud<2> flipped = cloud;
  flipped.position[4]      = Point<2>(-0.5, 1);
  EXPECT_EQ(still_delaunay<2>(cells, flipped, 0.05, worst),
            DelaunayDefect::inverted);

  // Node 3 moved to (-0.5, 1): node 4 lies 0.515 from the centre
  // (0.5, 0.875) of the circle of (0, 1, 3), R = 1.008.
  ParticleCloud<2> skew = cloud;
  skew.position[3]      = Point<2>(-0.5, 1);
  EXPECT_EQ(still_delaunay<2>(cells, skew, 0.05, worst),
            DelaunayDefect::not_delaunay);
  EXPECT_NEAR(worst, 1 - 0.5154 / 1.0078, 1e-3);

  // A facet in three elements
  const Cells<2> three = {{{0, 1, 3}}, {{1, 4, 3}}, {{1, 2, 3}}};
  EXPECT_EQ(still_delaunay<2>(three, cloud, 0.05, worst),
            DelaunayDefect::non_manifold);
}
