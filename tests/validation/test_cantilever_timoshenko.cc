// Validation: the tip deflection of a 2D cantilever under a small tip load
// against Euler-Bernoulli with Timoshenko's shear term.
//
// A 1 m x 0.1 m beam (plane strain, 1 m thick, E = 1 GPa, nu = 0, so plane
// strain is plane stress), clamped at x = 0, carries P = 1 kN at x = 1.
// Reference: delta = P L^3 / (3 E I) + P L / (kappa G A) = 4.000e-3 m
// + 2.4e-5 m = 4.024e-3 m (I = 0.1^3 / 12, kappa = 5/6, G = E / 2).
// The load is small (delta / L = 0.4 %), so one quasi-static step solves
// the linear problem; the step meshes the particles (Delaunay + alpha
// shape) like every PFEM step.
//
// Linear triangles are stiff in bending: the error falls as h^2. Measured
// (spacing h, elements over the depth: tip deflection, error):
//    8: 3.8155e-3 (-5.18 %)   16: 3.9696e-3 (-1.35 %)
//   24: 3.9995e-3 (-0.61 %)   32: 4.0101e-3 (-0.35 %)
// The test runs 16 and 32 and checks the error at 32, the observed order
// of convergence, and the Richardson extrapolation of the two, which
// removes the h^2 term (measured 4.0236e-3, -0.01 %).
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
  constexpr double length    = 1.;
  constexpr double depth     = 0.1;
  constexpr double young     = 1e9;
  constexpr double tip_force = 1000.;

  /// Euler-Bernoulli bending plus Timoshenko's shear deflection.
  double
    reference_deflection()
  {
    const double inertia = depth * depth * depth / 12.;
    const double shear   = young / 2.; // G = E / (2 (1 + nu)), nu = 0
    const double kappa   = 5. / 6.;
    return tip_force * std::pow(length, 3) / (3. * young * inertia) +
           tip_force * length / (kappa * shear * depth);
  }

  /// The cantilever with n elements over the depth, one load step.
  std::string
    input(const unsigned int n)
  {
    std::ostringstream s;
    s.precision(17);
    s << "set Dimension = 2\n"
         "set Number of bodies = 1\n"
         "set Number of boundary conditions = 2\n"
         "subsection Time\n"
         "  set End time = 1\n"
         "  set Time step = 1\n"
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
      << -tip_force
      << "\n"
         "  set Ramp time = 1\n"
         "end\n"
         "subsection Monitor\n"
         "  set Points = "
      << length << ", " << depth / 2
      << "\n"
         "end\n"
         "subsection Output\n"
         "  set Base name = cantilever_timoshenko_"
      << n
      << "\n"
         "  set Write VTU = false\n"
         "  set Progress = false\n"
         "end\n";
    return s.str();
  }

  struct Result
  {
    double deflection; // downward, m
    double reaction;   // vertical reaction of the clamp, N
  };

  Result
    run(const unsigned int n)
  {
    InputLayout layout;
    layout.dimension    = 2;
    layout.n_bodies     = 1;
    layout.n_conditions = 2;
    ParameterHandler prm;
    declare_all_parameters(prm, layout);
    prm.parse_input_from_string(input(n));
    std::ostringstream log;
    Simulator<2>       simulator(MPI_COMM_WORLD, prm, layout, ".", log);
    simulator.setup();
    const RunSummary<2> summary = simulator.run();
    return {-summary_monitor_displacement(summary)[0][1],
            summary_reactions(summary)[0][1]};
  }
} // namespace

TEST(ValidationCantilever, TipDeflectionConvergesToTimoshenko)
{
  const double reference = reference_deflection();
  ASSERT_NEAR(reference, 4.024e-3, 1e-12);

  const Result coarse = run(16);
  const Result fine   = run(32);

  // Equilibrium: the clamp carries the whole tip load. The Newton residual
  // tolerance is 1e-8 relative; 1e-6 leaves a margin for the assembly.
  EXPECT_NEAR(coarse.reaction, tip_force, 1e-6 * tip_force);
  EXPECT_NEAR(fine.reaction, tip_force, 1e-6 * tip_force);

  const double error_coarse = (coarse.deflection - reference) / reference;
  const double error_fine   = (fine.deflection - reference) / reference;
  std::cout << "tip deflection: 16 over the depth " << coarse.deflection
            << " m (" << 100 * error_coarse << " %), 32 over the depth "
            << fine.deflection << " m (" << 100 * error_fine << " %)\n";

  // 32 elements over the depth: the P1 error is -0.35 % (measured). The
  // tolerance 0.6 % is that error with a margin of 70 %: a loss of bending
  // accuracy (a locking or assembly regression) of more than ~1/4 % of
  // the deflection fails, while mesh-generator round-off passes.
  EXPECT_NEAR(error_fine, 0., 0.006);

  // Linear elements converge in energy as h^2: the observed order between
  // the two meshes is log2(e16 / e32) = 1.95 (measured). [1.7, 2.3] admits
  // the pre-asymptotic shift and the O(h^4) / modelling terms below, and
  // rejects first-order (a bad transfer or a wrong quadrature) or a
  // second-order that only looks so because the error changed sign.
  const double order = std::log2(error_coarse / error_fine);
  std::cout << "observed order " << order << "\n";
  EXPECT_GT(order, 1.7);
  EXPECT_LT(order, 2.3);

  // Richardson's extrapolation removes the h^2 term. What remains: the
  // 2D-elasticity solution of a fully clamped end differs from Timoshenko's
  // beam by O((depth / L)^2 * shear term) ~ 1e-4 relative, the geometric
  // nonlinearity of a 0.4 % deflection is O((delta / L)^2) ~ 1e-5, and the
  // O(h^4) remainder. Measured -0.01 %; the tolerance 0.1 % is ten times
  // that and still five times tighter than the error of the fine mesh.
  const double extrapolated = (4. * fine.deflection - coarse.deflection) / 3.;
  std::cout << "extrapolated " << extrapolated << " m, reference " << reference
            << " m\n";
  EXPECT_NEAR(extrapolated / reference, 1., 0.001);
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
