// Newton's correction halving (Newton/Maximum correction halvings) and its
// log (Newton/Log iterations), on tests/validation/newton_block_3d.prm: a
// Neo-Hookean cube (E = 1 MPa, nu = 0.3) under a dead compressive traction
// of t = 3 MPa on three sides, symmetry on the other three, in one
// quasi-static step, without remeshing.
//
// The first Newton correction is the linear answer, a stretch of
// 1 - t / (2 mu + 3 lambda) = -0.64 per unit length: the cube turned
// inside out, every element at det F < 0. Halved once it is a stretch of
// 0.18, from which Newton converges. The answer is homogeneous, so P1
// elements hold it exactly: the stretch s with mu (s^2 - 1) + lambda ln s^3
// = -t s (the traction is per unit area at the start of the step: a
// nominal traction, P = -t), s = 0.498269, u = s - 1 at the corner (1, 1,
// 1), checked to 1e-6 (Newton's tolerance is 1e-8 of the residual;
// measured 1e-9). Each symmetry plane carries t times its reference area
// of 1 m^2, to 1e-9. The CSV counts the one halving (newton_halvings), the
// log says so, and no time-step cut was needed. With Maximum correction
// halvings = 0 the same step fails and is cut instead.
#include <gtest/gtest.h>

#include "validation_run.h"

#include <cmath>

using namespace pfem_test;

namespace
{
  const std::string input =
    std::string(PFEM_SOURCE_DIR) + "/tests/validation/newton_block_3d.prm";
  constexpr double t = 3e6;

  /// mu (s^2 - 1) + lambda ln s^3 + t s = 0 by bisection on (0, 1)
  double
    stretch()
  {
    const double E = 1e6, nu = 0.3;
    const double mu     = E / (2. * (1. + nu));
    const double lambda = E * nu / ((1. + nu) * (1. - 2. * nu));
    double       lo = 1e-3, hi = 1.;
    for (unsigned int k = 0; k < 200; ++k)
      {
        const double s = 0.5 * (lo + hi);
        if (mu * (s * s - 1.) + lambda * std::log(s * s * s) + t * s < 0.)
          lo = s;
        else
          hi = s;
      }
    return 0.5 * (lo + hi);
  }
} // namespace

TEST(Newton, HalvesACorrectionThatInvertsElements)
{
  const auto r = run_input<3>(input, "newton_halving", "solution.csv", {});
  EXPECT_EQ(r.summary.steps, 1u);
  EXPECT_EQ(r.summary.step_cuts, 0u);
  ASSERT_EQ(r.csv.rows.size(), 1u);
  EXPECT_EQ(r.csv.rows[0][r.csv.column("newton_halvings")], 1.);
  EXPECT_NE(r.log.find("the correction halved"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("step 1: 1 Newton corrections halved"),
            std::string::npos)
    << r.log;
  // one log line per iteration: "newton 0:" ... and the halved one
  EXPECT_NE(r.log.find("newton 0: residual"), std::string::npos) << r.log;

  const double s = stretch();
  std::cout << "s = " << s << ", corner "
            << summary_monitor_displacement(r.summary).at(0) << ", "
            << r.summary.total_newton_iterations << " Newton iterations"
            << std::endl;
  EXPECT_GT(s, 0.49);
  EXPECT_LT(s, 0.51);
  for (unsigned int d = 0; d < 3; ++d)
    EXPECT_NEAR(summary_monitor_displacement(r.summary).at(0)[d] / (s - 1.),
                1.,
                1e-6)
      << "component " << d;
  // the symmetry planes are conditions 1, 2 and 5
  const unsigned int planes[3] = {0, 1, 4};
  for (unsigned int d = 0; d < 3; ++d)
    EXPECT_NEAR(summary_reactions(r.summary).at(planes[d])[d] / t, 1., 1e-9)
      << "plane " << d;
}

TEST(Newton, WithoutHalvingsTheStepIsCut)
{
  const auto r = run_input<3>(input,
                              "newton_no_halving",
                              "solution.csv",
                              {{"Newton/Maximum correction halvings", "0"}});
  EXPECT_GT(r.summary.step_cuts, 0u);
  EXPECT_EQ(r.log.find("the correction halved"), std::string::npos) << r.log;
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
