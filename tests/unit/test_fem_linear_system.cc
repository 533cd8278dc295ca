// The solver's parts alone (doc/architecture.md, "The solver's parts"): a
// small nonlinear problem assembled through LinearSystem and solved by the
// NewtonDriver with a registered linear solver, no mesh, no mechanics.
//
// Four nodes of a unit square, two triangles (0, 1, 2) and (0, 2, 3), two
// DoFs per node, DoF 2 n + d. Each triangle's edges are springs of
// stiffness k on each component; a spring of stiffness k joins nodes 1 and
// 3, which share no triangle (a Couplings entry of the pattern); the free
// nodes carry a cubic ground spring c u^3 and a load f. Node 0 is fixed and
// node 1 prescribed to (0.1, -0.05): the first correction imposes it
// through the linear system (inhomogeneous constraints).
//
// The independent check: the residual of the converged iterate, computed
// here edge by edge (not by the LinearSystem), is zero to 1e-12 of the
// loads (Newton's tolerance 1e-14 relative, the direct solve exact to
// round-off), the prescribed DoFs take their values exactly, and Newton
// converges quadratically (at most 6 iterations from 0 for this
// smooth, convex problem).
#include <pfem/fem/linear_solver.h>
#include <pfem/fem/newton.h>
#include <pfem/system/linear_system.h>

#include <deal.II/base/index_set.h>

#include <gtest/gtest.h>

#include "test_mpi_environment.h"

#include <array>
#include <cmath>
#include <utility>
#include <vector>

using namespace pfem;

namespace
{
  constexpr double k = 3., c = 50., load = 0.7;

  const std::vector<std::array<unsigned int, 3>>           cells = {{{0, 1, 2}},
                                                                    {{0, 2, 3}}};
  const std::vector<std::pair<unsigned int, unsigned int>> springs =
    {{0, 1}, {1, 2}, {2, 0}, {0, 2}, {2, 3}, {3, 0}, {1, 3}};

  types::global_dof_index
    dof(const unsigned int node, const unsigned int d)
  {
    return 2 * node + d;
  }

  /// The residual of the whole problem at u, edge by edge (the check).
  std::vector<double>
    residual(const Vector<double> &u)
  {
    std::vector<double> R(8, 0.);
    for (const auto &[a, b] : springs)
      for (unsigned int d = 0; d < 2; ++d)
        {
          const double f = k * (u[dof(a, d)] - u[dof(b, d)]);
          R[dof(a, d)] += f;
          R[dof(b, d)] -= f;
        }
    for (const unsigned int n : {2u, 3u})
      for (unsigned int d = 0; d < 2; ++d)
        R[dof(n, d)] += c * std::pow(u[dof(n, d)], 3) - load;
    return R;
  }

  class SpringProblem : public NewtonProblem
  {
  public:
    SpringProblem()
        : system(MPI_COMM_WORLD, all_dofs(), all_dofs(), 8)
        , solver(MPI_COMM_WORLD, "direct", std::any(), false)
    {
      std::vector<bool>   prescribed(8, false);
      std::vector<double> value(8, 0.);
      for (unsigned int d = 0; d < 2; ++d)
        prescribed[dof(0, d)] = prescribed[dof(1, d)] = true;
      value[dof(1, 0)] = 0.1;
      value[dof(1, 1)] = -0.05;
      system.set_constraints(prescribed, value, true);
      system.first_iterate(u);
      node_dofs = {{{0, 1}}, {{2, 3}}, {{4, 5}}, {{6, 7}}};
      for (const auto &cell : cells)
        {
          std::vector<types::global_dof_index> d;
          for (const unsigned int n : cell)
            for (unsigned int a = 0; a < 2; ++a)
              d.push_back(dof(n, a));
          cell_dofs.push_back(d);
        }
      Couplings                         couplings;
      const std::array<unsigned int, 2> pair = {{1, 3}};
      couplings.add(pair.begin(), pair.end());
      system.reinit(cells, {true, true}, cell_dofs, node_dofs, couplings);
    }

    NewtonAssembly
      assemble() override
    {
      system.zero(true);
      for (unsigned int e = 0; e < cells.size(); ++e)
        {
          // the element's springs (the edge 0-2 is in both triangles: one
          // spring each); local DoF 2 i + a
          FullMatrix<double> K(6, 6);
          Vector<double>     rhs(6);
          for (unsigned int i = 0; i < 3; ++i)
            {
              const unsigned int j = (i + 1) % 3;
              for (unsigned int a = 0; a < 2; ++a)
                {
                  const unsigned int li = 2 * i + a, lj = 2 * j + a;
                  K(li, li) += k;
                  K(lj, lj) += k;
                  K(li, lj) -= k;
                  K(lj, li) -= k;
                  const double f =
                    k * (u[cell_dofs[e][li]] - u[cell_dofs[e][lj]]);
                  rhs(li) -= f;
                  rhs(lj) += f;
                }
            }
          system.add_cell(e, &K, rhs);
        }
      for (unsigned int a = 0; a < 2; ++a)
        {
          // the spring 1-3 (no common element)
          const double f = k * (u[dof(1, a)] - u[dof(3, a)]);
          system.add_residual(dof(1, a), f);
          system.add_residual(dof(3, a), -f);
          for (const auto &[row, sign] :
               {std::make_pair(dof(1, a), 1.), std::make_pair(dof(3, a), -1.)})
            if (!system.prescribed(row))
              {
                system.add_matrix_entry(row, dof(1, a), sign * k);
                system.add_matrix_entry(row, dof(3, a), -sign * k);
              }
          // the cubic ground springs and the loads
          for (const unsigned int n : {2u, 3u})
            {
              const double x = u[dof(n, a)];
              system.add_residual(dof(n, a), c * x * x * x - load);
              system.add_matrix_entry(dof(n, a), dof(n, a), 3. * c * x * x);
            }
        }
      system.compress(true);
      NewtonAssembly a;
      a.ok            = true;
      a.residual_norm = system.rhs().l2_norm();
      a.force_scale   = std::sqrt(system.force_scale());
      return a;
    }
    NewtonCorrection
      solve_and_correct() override
    {
      unsigned int fallbacks = 0;
      solver.solve(LinearSolveContext(),
                   system.matrix(),
                   system.solution(),
                   system.rhs(),
                   fallbacks);
      system.correction(delta);
      u += delta;
      NewtonCorrection c;
      c.ok              = true;
      c.correction_norm = delta.l2_norm();
      c.iterate_norm    = u.l2_norm();
      return c;
    }
    NewtonCorrection
      halve_correction() override
    {
      ADD_FAILURE() << "no element can invert here";
      return NewtonCorrection();
    }

    Vector<double> u, delta;

  private:
    static IndexSet
      all_dofs()
    {
      IndexSet all(8);
      all.add_range(0, 8);
      return all;
    }
    LinearSystem<2>                                     system;
    LinearSolverChain                                   solver;
    std::vector<std::array<types::global_dof_index, 2>> node_dofs;
    std::vector<std::vector<types::global_dof_index>>   cell_dofs;
  };
} // namespace

TEST(LinearSystem, NewtonSolvesSpringsThroughTheSystemAlone)
{
  SpringProblem    problem;
  NewtonParameters parameters;
  parameters.residual_tolerance     = 1e-14;
  parameters.displacement_tolerance = 1e-14;
  const double        external = std::sqrt(4.) * load; // |f| on the free DoFs
  const NewtonDriver  driver(parameters, external, 8);
  const NewtonOutcome outcome = driver.solve(problem);
  ASSERT_TRUE(outcome.converged) << outcome.failure;
  EXPECT_LE(outcome.iterations, 6u);
  EXPECT_GE(outcome.iterations, 3u); // nonlinear: not in one solve
  const std::vector<double> R = residual(problem.u);
  for (const unsigned int n : {2u, 3u})
    for (unsigned int d = 0; d < 2; ++d)
      EXPECT_LE(std::abs(R[dof(n, d)]), 1e-12 * load) << "DoF " << dof(n, d);
  EXPECT_EQ(problem.u[dof(0, 0)], 0.);
  EXPECT_EQ(problem.u[dof(0, 1)], 0.);
  EXPECT_EQ(problem.u[dof(1, 0)], 0.1);
  EXPECT_EQ(problem.u[dof(1, 1)], -0.05);
  // the load pushes the free nodes up and to the right
  for (const unsigned int n : {2u, 3u})
    EXPECT_GT(problem.u[dof(n, 1)], 0.);
}

TEST(LinearSystem, RegistryHasTheSolversOfTheDocumentation)
{
  std::vector<std::string> names;
  for (const auto &info : registered_linear_solvers())
    names.push_back(info.name);
  const std::vector<std::string> expected = {
    "direct", "klu", "mumps", "cg-amg", "gmres-amg", "cg-hypre", "gmres-hypre"};
  EXPECT_EQ(names, expected);
  EXPECT_FALSE(linear_solver_info("direct").iterative);
  EXPECT_TRUE(linear_solver_info("cg-amg").iterative);
  EXPECT_THROW(linear_solver_info("no such solver"), std::invalid_argument);
}
