// Validation: PFEM (a new mesh of the particles every step) agrees with
// plain FEM (the initial mesh kept: Remesh = false) on the same input.
//
// Input: prm/cantilever_2d.prm, the documented example: a 1 m x 0.1 m
// cantilever (E = 1 GPa, nu = 0) under a 1 kN tip load ramped over 10
// quasi-static steps, as it is (8 elements over the depth) and with the
// spacing halved (16 over the depth). Compared: the tip deflection.
//
// Why they differ at all: the particles of a structured rectangle are
// cocircular in fours, so each remesh of the deformed lattice picks its own
// diagonals (another P1 mesh, with another bending error), and the stress
// is carried to the new elements through the particles (Box 1), which is
// not exact for the piecewise-constant stress of P1. Both are O(h^2), so
// the difference must shrink like the discretisation error.
//
// Measured tip deflection (m) and PFEM - FEM:
//                      8 over the depth       16 over the depth
//   FEM                3.8155e-3              3.9696e-3
//   PFEM, patch recov. 3.9326e-3 (+3.07 %)    4.0000e-3 (+0.77 %)
//   PFEM, vol. average 4.1063e-3 (+7.62 %)    4.0454e-3 (+1.91 %)
// With 2 load steps instead of 10 the 16-over-the-depth differences are
// +0.43 % (patch recovery) and +1.05 % (volume average): the volume average
// accumulates over the steps, the patch recovery much less.
#include <pfem/core/input.h>
#include <pfem/postprocess/summaries.h>
#include <pfem/simulator/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>

using namespace pfem;

namespace
{
  const std::string input_file =
    std::string(PFEM_SOURCE_DIR) + "/prm/cantilever_2d.prm";

  /// Tip deflection (downward, m) of prm/cantilever_2d.prm with the given
  /// overrides; spacing_factor divides the particle spacing of the file.
  double
    tip_deflection(const bool         remesh,
                   const std::string &transfer,
                   const unsigned int spacing_factor)
  {
    static std::map<std::string, double> cache;
    const std::string                    key =
      std::to_string(remesh) + transfer + std::to_string(spacing_factor);
    if (cache.count(key) != 0)
      return cache[key];

    const InputLayout layout = read_input_layout(input_file);
    ParameterHandler  prm;
    declare_all_parameters(prm, layout);
    prm.parse_input(input_file);

    prm.enter_subsection("Body 1");
    const double spacing = prm.get_double("Spacing");
    prm.set("Spacing", spacing / spacing_factor);
    prm.leave_subsection();
    prm.enter_subsection("Meshing");
    prm.set("Remesh", remesh);
    prm.set("Stress transfer", transfer);
    prm.leave_subsection();
    prm.enter_subsection("Output");
    prm.set("Base name",
            "pfem_vs_fem_" + std::string(remesh ? "pfem" : "fem") + "_" +
              std::to_string(spacing_factor));
    prm.set("Write VTU", false);
    prm.set("Progress", false);
    prm.leave_subsection();

    std::ostringstream log;
    Simulator<2>       simulator(
      MPI_COMM_WORLD, prm, layout, std::string(PFEM_SOURCE_DIR) + "/prm", log);
    simulator.setup();
    const RunSummary<2> summary = simulator.run();
    EXPECT_EQ(summary.steps, 10u);
    const double d = -summary_monitor_displacement(summary)[0][1];
    std::cout << (remesh ? "PFEM (" + transfer + ")" : std::string("FEM"))
              << ", spacing / " << spacing_factor << ": tip " << d << " m\n";
    cache[key] = d;
    return d;
  }

  double
    difference(const std::string &transfer, const unsigned int spacing_factor)
  {
    const double fem  = tip_deflection(false, "volume average", spacing_factor);
    const double pfem = tip_deflection(true, transfer, spacing_factor);
    const double d    = (pfem - fem) / fem;
    std::cout << "PFEM (" << transfer << ") - FEM, spacing / " << spacing_factor
              << ": " << 100 * d << " %\n";
    return d;
  }
} // namespace

// One test, so that the six runs (about 15 s) are made once.
//
// The tolerances hold the measured differences with a margin of about a
// third (4 % / 1 % for the patch recovery at 8 / 16 over the depth, 10 % /
// 2.5 % for the volume average): a regression of the remesh or of the
// transfer that adds a percent at the fine mesh fails.
// Convergence: halving h divides the difference by 4.0 (both rules,
// measured); at least 3 is demanded, which an O(h) error (a factor 2)
// fails.
// The reason the patch recovery exists: it is closer to FEM than the
// volume average, 2.5 times at both meshes (measured); at least 1.5 times
// is demanded.
TEST(ValidationPfemVsFem, CantileverTipDeflection)
{
  const double patch_coarse  = difference("patch recovery", 1);
  const double patch_fine    = difference("patch recovery", 2);
  const double volume_coarse = difference("volume average", 1);
  const double volume_fine   = difference("volume average", 2);

  EXPECT_LT(std::abs(patch_coarse), 0.04);
  EXPECT_LT(std::abs(patch_fine), 0.01);
  EXPECT_GT(std::abs(patch_coarse) / std::abs(patch_fine), 3.);

  EXPECT_LT(std::abs(volume_coarse), 0.10);
  EXPECT_LT(std::abs(volume_fine), 0.025);
  EXPECT_GT(std::abs(volume_coarse) / std::abs(volume_fine), 3.);

  EXPECT_GT(std::abs(volume_coarse), 1.5 * std::abs(patch_coarse));
  EXPECT_GT(std::abs(volume_fine), 1.5 * std::abs(patch_fine));
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
