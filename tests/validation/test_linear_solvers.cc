// The Newton/Linear solver choices give the same answer: Lame's thick
// cylinder (prm/thick_cylinder_2d.prm: 2398 DoFs, a pressure load, whose
// tangent is not symmetric) and the 3D Neo-Hookean block under pressure
// (tests/validation/pressure_block_3d.prm, without remeshing) with
// direct, klu, mumps, cg-amg, gmres-amg, cg-hypre and gmres-hypre (hypre's
// BoomerAMG through PETSc). Each must converge without a
// time-step cut, and its monitored displacements must equal the direct
// solver's to 1e-7 relative: the iterative solves stop at a relative
// residual of 1e-6 and Newton at its own tolerance (1e-8 of the residual),
// so the answers agree to about 1e-8 (measured: 8e-16, Newton takes each
// to round-off). gmres-amg preconditions from the right: preconditioned
// from the left its test saw about 1/E of the residual and stopped at
// once (4e-3 off the direct solution; the test caught it).
#include <gtest/gtest.h>

#include "validation_run.h"

using namespace pfem_test;

namespace
{
  template <int dim>
  std::vector<dealii::Tensor<1, dim>>
    monitors(const std::string                 &input,
             const std::string                 &solver,
             const std::string                 &csv,
             std::map<std::string, std::string> overrides)
  {
    overrides["Newton/Linear solver"] = solver;
    const auto r =
      run_input<dim>(input, "linear_solver_" + solver, csv, overrides);
    EXPECT_EQ(r.summary.step_cuts, 0u) << solver;
    return summary_monitor_displacement(r.summary);
  }

  template <int dim>
  void
    same_answer(const std::string                        &input,
                const std::string                        &csv,
                const std::map<std::string, std::string> &overrides)
  {
    const auto reference = monitors<dim>(input, "direct", csv, overrides);
    ASSERT_FALSE(reference.empty());
    for (const std::string solver :
         {"klu", "mumps", "cg-amg", "gmres-amg", "cg-hypre", "gmres-hypre"})
      {
        const auto u = monitors<dim>(input, solver, csv, overrides);
        ASSERT_EQ(u.size(), reference.size()) << solver;
        double worst = 0.;
        for (unsigned int k = 0; k < u.size(); ++k)
          {
            EXPECT_LE((u[k] - reference[k]).norm(), 1e-7 * reference[k].norm())
              << solver << ", monitor " << k + 1;
            worst =
              std::max(worst,
                       (u[k] - reference[k]).norm() / reference[k].norm());
          }
        std::cout << solver << ": largest relative difference " << worst
                  << std::endl;
      }
  }
} // namespace

TEST(LinearSolvers, SameAnswerOnTheThickCylinder)
{
  same_answer<2>(std::string(PFEM_SOURCE_DIR) + "/prm/thick_cylinder_2d.prm",
                 "thick_cylinder_2d.csv",
                 {});
}

TEST(LinearSolvers, SameAnswerOnThe3dBlockUnderPressure)
{
  same_answer<3>(std::string(PFEM_SOURCE_DIR) +
                   "/tests/validation/pressure_block_3d.prm",
                 "solution.csv",
                 {{"Meshing/Remesh", "false"}});
}

// Newton/Linear solver fallback = direct: a Krylov solve that does not
// converge is done again by the direct solver. Forced here by Linear
// maximum iterations = 1 (no AMG-GMRES solve of the thick cylinder
// converges in one iteration): every Newton iteration falls back, the CSV
// counts each (linear_fallbacks = newton_iterations at every step), the
// run needs no time-step cut, and its displacements are the direct
// solver's to 1e-10 (the same systems, solved the same way).
// With the fallback off the same run cannot take a step.
TEST(LinearSolvers, FallbackToTheDirectSolver)
{
  const std::string input =
    std::string(PFEM_SOURCE_DIR) + "/prm/thick_cylinder_2d.prm";
  const auto reference =
    monitors<2>(input, "direct", "thick_cylinder_2d.csv", {});
  const auto r = run_input<2>(input,
                              "linear_solver_fallback",
                              "thick_cylinder_2d.csv",
                              {{"Newton/Linear solver", "gmres-amg"},
                               {"Newton/Linear maximum iterations", "1"}});
  EXPECT_EQ(r.summary.step_cuts, 0u);
  ASSERT_FALSE(r.csv.rows.empty());
  for (const auto &row : r.csv.rows)
    {
      EXPECT_GT(row[r.csv.column("newton_iterations")], 0.);
      EXPECT_EQ(row[r.csv.column("linear_fallbacks")],
                row[r.csv.column("newton_iterations")]);
    }
  const auto &u = summary_monitor_displacement(r.summary);
  ASSERT_EQ(u.size(), reference.size());
  for (unsigned int k = 0; k < u.size(); ++k)
    EXPECT_LE((u[k] - reference[k]).norm(), 1e-10 * reference[k].norm());

  // without the fallback the first step fails at every time step down to
  // the minimum: the run stops with the step's failure (runtime_error)
  EXPECT_THROW(run_input<2>(input,
                            "linear_solver_no_fallback",
                            "thick_cylinder_2d.csv",
                            {{"Newton/Linear solver", "gmres-amg"},
                             {"Newton/Linear maximum iterations", "1"},
                             {"Newton/Linear solver fallback", "none"}}),
               std::runtime_error);
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
