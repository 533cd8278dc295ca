// §4.3: which particles a step releases (damage_released_particles) and
// the volume counted for them (tributary_volumes), on a remeshed lattice
// whose elements are given a damage field by hand.
#include <pfem/excavation/damage_release.h>
#include <pfem/excavation/release_marks.h>
#include <pfem/materials/material.h>
#include <pfem/system/fe_space.h>

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include "test_mpi_environment.h"

#include "test_meshing_common.h"

#include <algorithm>
#include <cmath>
#include <set>

using namespace pfem;
using namespace pfem::test;

// A 0.3 x 0.1 m rectangle, spacing 0.05 (7 x 3 particles). Elements whose
// centroid lies at x < 0.1 get d = 1, the others d = 0.5. Released must be
// exactly the free-surface particles all of whose elements lie at x < 0.1,
// i.e. those at x <= 0.05 (every element around a particle at x = 0.05
// spans x in [0, 0.1]), minus the one marked prescribed; the tributary
// volumes must add up to the area (0.03 m^2, exact for straight edges).
TEST(TransferRelease, BrokenSurfaceParticlesOnly)
{
  AlphaShapeMesher<2> mesher;
  ParticleCloud<2>    cloud;
  Cells<2>            cells;
  add_body(generators::rectangle(Point<2>(0, 0), Point<2>(0.3, 0.1), 0.05),
           0,
           cloud,
           cells);
  initial_topology(mesher, cloud, cells);
  const MeshTopology<2> topology = mesher.build(cloud);
  FESpace<2>            space(MPI_COMM_WORLD);
  space.reinit(cloud, topology);

  MaterialProperties props;
  props.model          = "Simo-Ju damage";
  props.release_damage = 0.99;
  std::vector<std::unique_ptr<Material<2>>> materials;
  materials.push_back(create_material<2>(props));

  ReleaseMarks<2>    marks(cloud); // the excavation room declares them
  StepResult<2>      result;
  const unsigned int n_cells = space.cell_particles.size();
  result.new_states.resize(n_cells);
  result.cell_owned.assign(n_cells, false);
  for (const auto &cell : space.triangulation.active_cell_iterators())
    if (cell->is_locally_owned())
      result.cell_owned[cell->active_cell_index()] = true;
  for (unsigned int c = 0; c < n_cells; ++c)
    {
      double x = 0.;
      for (const unsigned int p : space.cell_particles[c])
        x += cloud.position[p][0] / 3.;
      result.new_states[c].internal[InternalVariable::damage] =
        x < 0.1 ? 1. : 0.5;
    }
  // one candidate is prescribed: (0, 0.05), the middle of the left face
  unsigned int prescribed = numbers::invalid_unsigned_int;
  for (unsigned int p = 0; p < cloud.size(); ++p)
    if (cloud.position[p].distance(Point<2>(0, 0.05)) < 1e-9)
      prescribed = p;
  ASSERT_NE(prescribed, numbers::invalid_unsigned_int);
  cloud.set_flag(prescribed, ParticleFlags::prescribed, true);

  const auto released =
    damage_released_particles(result, space, cloud, materials);
  std::set<unsigned int> expected;
  for (unsigned int p = 0; p < cloud.size(); ++p)
    if (cloud.position[p][0] < 0.05 + 1e-9 &&
        cloud.has_flag(p, ParticleFlags::free_surface) && p != prescribed)
      expected.insert(p);
  // (0, 0), (0, 0.1), (0.05, 0), (0.05, 0.1): the other particle at
  // x <= 0.05, (0.05, 0.05), is inside
  EXPECT_EQ(expected.size(), 4u);
  EXPECT_EQ(std::set<unsigned int>(released.begin(), released.end()), expected);

  const auto volumes = tributary_volumes(cloud, space);
  double     total   = 0.;
  for (const double v : volumes)
    total += v;
  EXPECT_NEAR(total, 0.03, 1e-12);

  // an already released particle is not released again; below Release
  // damage nothing is released
  marks.damage_released[*expected.begin()] = 1;
  EXPECT_EQ(damage_released_particles(result, space, cloud, materials).size(),
            3u);
  for (auto &s : result.new_states)
    s.internal[InternalVariable::damage] =
      std::min(s.internal[InternalVariable::damage], 0.98);
  EXPECT_TRUE(
    damage_released_particles(result, space, cloud, materials).empty());
}
