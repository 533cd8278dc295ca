// Validation: the large-deflection elastica of a cantilever under a dead
// tip load, P L^2 / (E I) = 2.
//
// Reference (inextensible Euler elastica, dead vertical tip load):
// tip deflection / L = 0.49346, horizontal shortening / L = 0.16064.
//
// A 1 m x 0.05 m beam (slenderness 20; plane strain, E = 1 GPa, nu = 0)
// clamped at x = 0; P = 2 E I / L^2 = 20833.3 N shared by the particles of
// the end x = 1 (a dead load: its direction stays -y), ramped over 10
// quasi-static steps. At slenderness 20 the beam differs from the elastica
// by its shear (3 E I / (kappa G A L^2) = 0.15 % of the deflection) and
// its stretch (P / (E A) = 4e-4): both well below the tolerances.
// Monitor: the particle at the middle of the loaded end.
//
// Measured (tip deflection / L, shortening / L, error vs the elastica):
//   8 over the depth,  FEM (Remesh = false): 0.47918 (-2.9 %), 0.15022 (-6.5 %)
//   16 over the depth, FEM (Remesh = false): 0.49055 (-0.6 %), 0.15820 (-1.5 %)
//   16 over the depth, PFEM, patch recovery: 0.49281 (-0.13 %), 0.15982 (-0.5
//   %) 16 over the depth, PFEM, volume average: 0.49615 (+0.5 %), 0.16224 (+1.0
//   %) Richardson 8/16 of FEM:                  0.49434 (+0.18 %), 0.16086
//   (+0.14 %)
// (20 steps instead of 10 change PFEM by < 0.03 %.)
#include <pfem/postprocess/summaries.h>
#include <pfem/simulator/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

using namespace pfem;

namespace
{
  constexpr double length = 1.;
  constexpr double depth  = 0.05;
  constexpr double young  = 1e9;
  /// P L^2 / (E I) of the reference solution.
  constexpr double load_parameter = 2.;
  /// Elastica for load_parameter = 2 (dead load): tip deflection / L and
  /// horizontal shortening / L.
  constexpr double reference_deflection = 0.49346;
  constexpr double reference_shortening = 0.16064;

  std::string
    input(const unsigned int n, const bool remesh)
  {
    const double inertia = depth * depth * depth / 12.;
    const double force   = load_parameter * young * inertia / (length * length);
    std::ostringstream s;
    s.precision(17);
    s << "set Dimension = 2\n"
         "set Number of bodies = 1\n"
         "set Number of boundary conditions = 2\n"
         "subsection Time\n"
         "  set End time = 1\n"
         "  set Time step = 0.1\n"
         "end\n"
         "subsection Time integration\n"
         "  set Quasi-static = true\n"
         "end\n"
         "subsection Body 1\n"
         "  set Name = beam\n"
         "  set Geometry = rectangle\n"
         "  set Corner 1 = 0, 0\n"
         "  set Corner 2 = "
      << length << ", " << depth
      << "\n"
         "  set Spacing = "
      << depth / n
      << "\n"
         "  subsection Material\n"
         "    set Model = linear elastic\n"
         "    set Young's modulus = "
      << young
      << "\n"
         "    set Poisson's ratio = 0\n"
         "    set Density = 1000\n"
         "  end\n"
         "end\n"
         "subsection Boundary condition 1\n"
         "  set Type = fixed\n"
         "  set Body = beam\n"
         "  set Region = boundary id(1)\n"
         "end\n"
         "subsection Boundary condition 2\n"
         "  set Type = point load\n"
         "  set Body = beam\n"
         "  set Region = boundary id(2)\n"
         "  set Value = 0, "
      << -force
      << "\n"
         "  set Ramp time = 1\n"
         "end\n"
         "subsection Meshing\n"
         "  set Remesh = "
      << (remesh ? "true" : "false")
      << "\n"
         "  set Stress transfer = patch recovery\n"
         "end\n"
         "subsection Monitor\n"
         "  set Points = "
      << length << ", " << depth / 2
      << "\n"
         "end\n"
         "subsection Output\n"
         "  set Base name = elastica_"
      << n << (remesh ? "_pfem" : "_fem")
      << "\n"
         "  set Write VTU = false\n"
         "  set Progress = false\n"
         "end\n";
    return s.str();
  }

  /// Tip deflection / L and shortening / L (both positive).
  std::pair<double, double>
    run(const unsigned int n, const bool remesh)
  {
    InputLayout layout;
    layout.dimension    = 2;
    layout.n_bodies     = 1;
    layout.n_conditions = 2;
    ParameterHandler prm;
    declare_all_parameters(prm, layout);
    prm.parse_input_from_string(input(n, remesh));
    std::ostringstream log;
    Simulator<2>       simulator(MPI_COMM_WORLD, prm, layout, ".", log);
    simulator.setup();
    const RunSummary<2> summary = simulator.run();
    EXPECT_EQ(summary.step_cuts, 0u);
    const auto &u = summary_monitor_displacement(summary)[0];
    std::cout << (remesh ? "PFEM" : "FEM") << ", " << n
              << " over the depth: deflection / L " << -u[1] / length << " ("
              << 100 * (-u[1] / length / reference_deflection - 1)
              << " %), shortening / L " << -u[0] / length << " ("
              << 100 * (-u[0] / length / reference_shortening - 1) << " %)\n";
    return {-u[1] / length, -u[0] / length};
  }
} // namespace

// PFEM, remeshing every step, 16 elements over the depth.
//
// Tolerances 1 % (deflection) and 2 % (shortening). Two errors of opposite
// sign add up here: the bending stiffness of linear triangles (FEM on the
// same particles: -0.6 %, -1.5 %) and the softening PFEM picks up over the
// remeshes (PFEM - FEM: +0.5 %, +1.0 %), which leave -0.13 %, -0.5 %.
// The tolerances are not set on that lucky sum: each admits either error
// alone with a margin of a third (the shortening, a second-order quantity,
// has about twice the relative error of the deflection), so the test stays
// valid when the transfer improves, and fails if either error doubles.
TEST(ValidationElastica, PfemTipWithinDiscretisationError)
{
  const auto [deflection, shortening] = run(16, true);
  EXPECT_NEAR(deflection / reference_deflection, 1., 0.01);
  EXPECT_NEAR(shortening / reference_shortening, 1., 0.02);
}

// FEM on the initial mesh (Remesh = false) at 8 and 16 elements over the
// depth, extrapolated (Richardson, h^2): this checks the large-rotation
// kinematics and the dead load apart from the bending error of P1.
// Measured +0.18 % and +0.14 %: what remains is the higher-order
// remainder of the extrapolation plus the shear and the stretch of a beam
// of slenderness 20 (0.15 %, 0.04 %). The tolerance 0.4 % admits those;
// for scale, linear theory (P L^3 / (3 E I) = 2/3 L) is 35 % off, so any
// error in the large-rotation kinematics or in the direction of the dead
// load shows.
TEST(ValidationElastica, ExtrapolatedFemMatchesElastica)
{
  const auto [d8, s8]     = run(8, false);
  const auto [d16, s16]   = run(16, false);
  const double deflection = (4. * d16 - d8) / 3.;
  const double shortening = (4. * s16 - s8) / 3.;
  std::cout << "extrapolated: deflection / L " << deflection
            << ", shortening / L " << shortening << "\n";
  EXPECT_NEAR(deflection / reference_deflection, 1., 0.004);
  EXPECT_NEAR(shortening / reference_shortening, 1., 0.004);
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
