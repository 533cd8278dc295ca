// Newton's convergence test at any scale (issue 12): the residual floor of
// the round-off of the element forces, the step strain formed from the
// displacement gradient. prm/cantilever_2d.prm (quasi-static, a tip load
// ramped to 1000 N over 1 s; one step of 0.1 s here, 100 N):
//
// (1) E and the load scaled together by 1e-6 ... 1e6 give the same strains:
//     the same Newton iterations, and the tip deflection to 1e-8 (the
//     Newton tolerance; measured 1e-12).
// (2) E scaled by 1e6 under the same load (a stiff body, strains of 1e-9):
//     converges (it stalled at round-off and was cut to the minimum time
//     step), and deflects 1e-6 of the flexible body's linear deflection:
//     the response at that strain is linear, so the ratio holds to the
//     geometric nonlinearity of the reference (measured 2e-5; 1e-3).
// (3) 4x finer spacing: the same Newton iterations as the base mesh.
// (The old test, |r| <= 1e-8 max(r0, |f_ext|) alone, failed (1) at 1e6
// and (2).)
#include <gtest/gtest.h>

#include "validation_run.h"

using namespace pfem_test;

namespace
{
  const std::string input =
    std::string(PFEM_SOURCE_DIR) + "/prm/cantilever_2d.prm";

  struct Step
  {
    unsigned int iterations = 0;
    double       deflection = 0.; ///< y of the tip monitor, m
  };

  Step
    one_step(const std::string &name,
             const double       young,
             const double       load,
             const double       spacing = 0.0125)
  {
    const auto r =
      run_input<2>(input,
                   "newton_scale_" + name,
                   "cantilever_2d.csv",
                   {{"Time/End time", "0.1"},
                    {"Body 1/Material/Young's modulus", std::to_string(young)},
                    {"Body 1/Spacing", std::to_string(spacing)},
                    {"Boundary condition 2/Value",
                     "0, " + std::to_string(-load)}});
    EXPECT_EQ(r.summary.steps, 1u) << name;
    return {r.summary.total_newton_iterations,
            summary_monitor_displacement(r.summary).at(0)[1]};
  }
} // namespace

TEST(NewtonScale, SameIterationsWhenEAndTheLoadScaleTogether)
{
  const Step base = one_step("base", 1e9, 1000.);
  EXPECT_GE(base.iterations, 2u);
  for (const double s : {1e-6, 1e-3, 1e3, 1e6})
    {
      const Step scaled =
        one_step("scaled_" + std::to_string(s), 1e9 * s, 1000. * s);
      EXPECT_EQ(scaled.iterations, base.iterations) << "scale " << s;
      EXPECT_NEAR(scaled.deflection / base.deflection, 1., 1e-8)
        << "scale " << s;
    }
}

TEST(NewtonScale, StiffBodyUnderASmallLoadConverges)
{
  const Step linear = one_step("linear", 1e9, 1e-3); // strain ~1e-9
  const Step stiff  = one_step("stiff", 1e15, 1000.);
  EXPECT_NEAR(stiff.deflection / linear.deflection, 1., 1e-8);
  const Step base = one_step("base", 1e9, 1000.);
  EXPECT_NEAR(stiff.deflection / (1e-6 * base.deflection), 1., 1e-3);
}

TEST(NewtonScale, SameIterationsOnAFourTimesFinerMesh)
{
  const Step base = one_step("coarse", 1e9, 1000.);
  const Step fine = one_step("fine", 1e9, 1000., 0.0125 / 4.);
  EXPECT_EQ(fine.iterations, base.iterations);
  // the same beam: P1 triangles are too stiff in bending and converge from
  // above, so the finer beam deflects more (measured 5.1 %), by less than
  // 10 %
  EXPECT_GT(fine.deflection / base.deflection, 1.);
  EXPECT_LT(fine.deflection / base.deflection, 1.1);
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
