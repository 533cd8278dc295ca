// Validation: a drag pick ploughing a groove through a rock block with
// Drucker-Prager damage (§4.2-4.3, Eqs. 23, 27-29; prm/pick_groove_2d.prm).
//
// The pick (a steel disc of radius 0.02 m, its hub driven at (1, -0.02)
// m/s) slides over a 0.3 m x 0.1 m rock block (c = 4 MPa, phi = 30 deg)
// and excavates it by the drag pick law, K_dp = 1, H_dp = 5e6 Pa.
//
// (1) The groove: the run ends (no element inverts: that would fail the
// step and cut dt below its minimum), the rock releases at least 15
// surface particles (measured 20: two rows of the 1 cm lattice over the
// pick's path), and the mesh of the particles at the end is valid: every
// element positively oriented and the boundary of each body closed (every
// boundary vertex has exactly two boundary edges of its body). Volume:
// body + removed (excavation and damage release, the drop of the mesh
// when the particles leave) - the mesher's own change = initial, within
// 1e-3 (measured 2e-4: the elastic compression under the pick).
//
// (2) Eq. (23) against the run's own force history. With the damage
// coupling off (Damage cap = 0 on the rock) the excavated volume is
// K_dp / H_dp times the rock's integral of |F_N| |v_t| dt
// (excavation_force_path_1) to rounding, 1e-9; and K_dp / H_dp times the
// pick's integral of the same (tool_1_force_path, the other side of the
// same contact elements) to rounding too: measured 2e-10 and 3e-10 (layer
// on, off), bound 1e-9. Each contact element's F_N v_t goes whole to both
// of its sides (contact_slip_power). (Until 2026-12-24 each particle's own
// |F_N| |v_t| was used, a product of sums that the two sides form from
// different elements: -12 % and -10 % apart, bound 15 %.)
//
// (3) The 1/(1 - d) effect, Eq. (28): with the elastic contact layer off
// (so that the surface particles the pick reaches carry damage), the run
// with the coupling (Damage cap 0.99) excavates 1.117 times the volume of
// the run without (cap 0), and its volume is 1.105 times K_dp / H_dp times
// its own force path: the mean 1 / (1 - d) over the load. Bound: 1.05.
// (Until the contact measured the gap of a node beside a facet as its
// distance from the surface, doc/theory.md, these were 1.43 and 1.42 with
// a bound of 1.2: the pick's nodes level with the top face beside the
// groove's edge got elements of nearly zero gap, whose forces damaged the
// rock more.)
#include <pfem/core/input.h>
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/meshing/simplex_geometry.h>
#include <pfem/simulator/simulator.h>

#include "validation_run.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

using namespace pfem;
using namespace pfem_test;

namespace
{
  const std::string input_file =
    std::string(PFEM_SOURCE_DIR) + "/prm/pick_groove_2d.prm";
  constexpr double K_over_H = 1. / 5e6;

  using PickRun = InputRun<2>;

  PickRun
    run(const std::string                        &name,
        const std::map<std::string, std::string> &overrides)
  {
    return run_input<2>(input_file,
                        "pick_groove_" + name,
                        "pick_groove_2d.csv",
                        overrides);
  }
} // namespace

TEST(PickGroove, GrooveKeepsTheMeshValidAndTheVolume)
{
  PickRun r = run("base", {});
  EXPECT_GE(last(r.csv, "removed_particles_1"), 15.);
  // the rock's volume is accounted for
  const double V = last(r.csv, "body_volume_1") +
                   last(r.csv, "removed_volume_1") +
                   last(r.csv, "damage_removed_volume_1") -
                   last(r.csv, "mesh_volume_change_1");
  EXPECT_NEAR(V / 0.03, 1., 1e-3);
  // no sliver reached the solver in any step (they are dropped and
  // counted), and the step never had to be abandoned
  for (const auto &row : r.csv.rows)
    EXPECT_LT(row[r.csv.column("newton_iterations")], 26.);
  // Few time-step cuts: a step that fails with the consistent damage
  // tangent is solved again at its dt with the secant one before dt is cut.
  // Measured 4 cuts in 84 steps (9 steps retried, 5 of them saved by the
  // secant); with the consistent tangent alone 37 cuts in 118 steps.
  // Bound: 8 cuts, 100 steps.
  double cuts = 0.;
  for (const auto &row : r.csv.rows)
    cuts += row[r.csv.column("step_cuts")];
  EXPECT_LE(cuts, 8.);
  EXPECT_LE(r.csv.rows.size(), 100u);

  // the mesh of the final particles
  AlphaShapeMesher<2>     mesher;
  const MeshTopology<2>   topology = mesher.build(r.cloud);
  std::map<unsigned, int> edges_at; // boundary edges at each vertex
  for (unsigned int c = 0; c < topology.cells.size(); ++c)
    {
      std::array<Point<2>, 3> x;
      for (unsigned int k = 0; k < 3; ++k)
        x[k] = r.cloud.position[topology.cells[c][k]];
      EXPECT_GT(simplex::signed_volume<2>(x), 0.) << "cell " << c;
    }
  for (const auto &face : topology.boundary_faces)
    for (const unsigned int p : face)
      ++edges_at[p];
  for (const auto &[p, n] : edges_at)
    EXPECT_EQ(n, 2) << "particle " << p << " at " << r.cloud.position[p];
  // the groove is there: the rock's top surface under the pick's path
  // (x in [0.08, 0.2]) went down by at least one particle row
  double top = 0.;
  for (unsigned int p = 0; p < r.cloud.size(); ++p)
    if (r.cloud.body[p] == 0 && r.cloud.position[p][0] > 0.08 &&
        r.cloud.position[p][0] < 0.2)
      top = std::max(top, r.cloud.position[p][1]);
  EXPECT_LT(top, 0.1 - 0.009);
}

TEST(PickGroove, ExcavatedVolumeIsEq23OfTheForceHistory)
{
  for (const std::string layer : {"true", "false"})
    {
      const PickRun r =
        run("no_coupling_" + layer,
            {{"Body 1/Wear and excavation/Damage cap", "0"},
             {"Body 1/Wear and excavation/Elastic contact layer", layer}});
      const double V = last(r.csv, "excavated_volume_1");
      EXPECT_GT(V, 1e-3);
      EXPECT_NEAR(V / (K_over_H * last(r.csv, "excavation_force_path_1")),
                  1.,
                  1e-9);
      EXPECT_NEAR(V / (K_over_H * last(r.csv, "tool_1_force_path")), 1., 1e-9)
        << "layer " << layer;
    }
}

TEST(PickGroove, DamageAmplifiesTheExcavation)
{
  const PickRun on =
    run("coupling",
        {{"Body 1/Wear and excavation/Elastic contact layer", "false"}});
  const PickRun off =
    run("no_coupling",
        {{"Body 1/Wear and excavation/Damage cap", "0"},
         {"Body 1/Wear and excavation/Elastic contact layer", "false"}});
  const double V_on  = last(on.csv, "excavated_volume_1");
  const double V_off = last(off.csv, "excavated_volume_1");
  EXPECT_GT(V_on / V_off, 1.05);
  EXPECT_GT(V_on / (K_over_H * last(on.csv, "excavation_force_path_1")), 1.05);
}

// Removed particles = debris: the excavated particles stay as free
// particles (none is deleted by the excavation; the damage module may
// still delete broken ones), out of the rock's mesh while they are within
// h of where they left, never in the pick's mesh, and their volume is
// booked as removed.
TEST(PickGroove, DebrisStaysAsFreeParticles)
{
  const PickRun r =
    run("debris", {{"Body 1/Wear and excavation/Removed particles", "debris"}});
  const double released = last(r.csv, "removed_particles_1");
  EXPECT_GE(released, 10.);
  double most_debris = 0.;
  for (const auto &row : r.csv.rows)
    most_debris =
      std::max(most_debris, row[r.csv.column("debris_particles_1")]);
  EXPECT_GT(most_debris, 0.);
  EXPECT_GT(last(r.csv, "removed_volume_1"), 0.);
  // the particles the run deleted are the damage module's (flagged at the
  // end of a step, gone in the next) and the refinement's only: at least
  // the count that leaves (the two overlap where the refinement releases a
  // flagged particle: 380 against 378 measured; deleting the 19 excavated
  // particles would give 361)
  const auto &rows     = r.csv.rows;
  double      expected = rows.front()[r.csv.column("particles")];
  for (unsigned int k = 1; k < rows.size(); ++k)
    expected += rows[k][r.csv.column("inserted")] -
                rows[k][r.csv.column("released")] -
                rows[k - 1][r.csv.column("damage_released")];
  EXPECT_GE(last(r.csv, "particles"), expected);
  EXPECT_LE(last(r.csv, "particles"), expected + 5.);
  // debris is never meshed with the pick: every element of the final mesh
  // is of one body, and the pick's elements hold pick particles only
  ParticleCloud<2>      cloud = r.cloud;
  AlphaShapeMesher<2>   mesher;
  const MeshTopology<2> topology = mesher.build(cloud);
  for (unsigned int c = 0; c < topology.cells.size(); ++c)
    for (const unsigned int p : topology.cells[c])
      EXPECT_EQ(cloud.body[p], topology.cell_body[c]);
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
