// Linear solver = direct (SparseDirectSolver): Cholesky for a symmetric
// positive definite matrix, LU for a symmetric indefinite or unsymmetric
// one, the ordering kept while the pattern is the same, a singular matrix
// refused, a nearby matrix of the same pattern solved by refinement with
// the last factorization. Each system is made from a known solution x* (b = A
// x*), and x must be x* to 1e-10: the matrices are tridiagonal of size 200 with
// a condition number below 2e4, so a backward-stable factorization is off by
// about cond * eps = 4e-12. Runs on 1 and 2 ranks (the matrix gathered on
// rank 0).
#include <pfem/fem/direct_solver.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "test_mpi_environment.h"

using namespace dealii;

namespace
{
  constexpr unsigned int n = 200;

  IndexSet
    owned_rows()
  {
    const unsigned int ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    const unsigned int rank  = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    IndexSet           owned(n);
    owned.add_range(rank * n / ranks, (rank + 1) * n / ranks);
    return owned;
  }

  /// Tridiagonal: diagonal d, below -1 - c, above -1 + c.
  void
    make_matrix(TrilinosWrappers::SparseMatrix &A,
                const double                    d,
                const double                    c)
  {
    const IndexSet         owned = owned_rows();
    DynamicSparsityPattern dsp(n, n);
    for (const auto i : owned)
      for (int j = static_cast<int>(i) - 1; j <= static_cast<int>(i) + 1; ++j)
        if (j >= 0 && j < static_cast<int>(n))
          dsp.add(i, j);
    A.reinit(owned, owned, dsp, MPI_COMM_WORLD);
    for (const auto i : owned)
      {
        A.set(i, i, d);
        if (i > 0)
          A.set(i, i - 1, -1. - c);
        if (i + 1 < n)
          A.set(i, i + 1, -1. + c);
      }
    A.compress(VectorOperation::insert);
  }

  /// Solves A x = A x* and returns max |x - x*|.
  double
    solve_error(pfem::SparseDirectSolver             &solver,
                const TrilinosWrappers::SparseMatrix &A)
  {
    const IndexSet                owned = owned_rows();
    TrilinosWrappers::MPI::Vector exact(owned, MPI_COMM_WORLD),
      b(owned, MPI_COMM_WORLD), x(owned, MPI_COMM_WORLD);
    for (const auto i : owned)
      exact[i] = std::sin(0.1 * i) + 1.;
    exact.compress(VectorOperation::insert);
    A.vmult(b, exact);
    solver.solve(A, x, b);
    x -= exact;
    return x.linfty_norm();
  }

  bool
    root()
  {
    return Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  }

  /// Solves with one solver the tridiagonal systems of the given
  /// diagonals in turn (each solution to 1e-10); rank 0's counters.
  pfem::SparseDirectSolver::Counters
    solve_each(const std::vector<double> &diagonals, const double c)
  {
    pfem::SparseDirectSolver       solver(MPI_COMM_WORLD);
    TrilinosWrappers::SparseMatrix A;
    for (const double d : diagonals)
      {
        make_matrix(A, d, c);
        EXPECT_LE(solve_error(solver, A), 1e-10) << "diagonal " << d;
      }
    return solver.counters();
  }

  void
    expect_counts(const pfem::SparseDirectSolver::Counters &counters,
                  const unsigned int                        analyses,
                  const unsigned int                        cholesky,
                  const unsigned int                        lu,
                  const unsigned int                        reused)
  {
    if (!root())
      return;
    EXPECT_EQ(counters.analyses, analyses);
    EXPECT_EQ(counters.cholesky, cholesky);
    EXPECT_EQ(counters.lu, lu);
    EXPECT_EQ(counters.reused, reused);
  }
} // namespace

TEST(DirectSolver, CholeskyForSymmetricPositiveDefiniteAndTheOrderingKept)
{
  // new values on the same pattern: no new analysis (and too far from
  // the first for its factorization to serve)
  expect_counts(solve_each({2.01, 3.}, 0.), 1, 2, 0, 0);
}

TEST(DirectSolver, NearbyMatrixSolvedWithTheLastFactorization)
{
  // the diagonal 2.5 -> 2.5 + 1e-6: iterative refinement with the first
  // factorization reaches 1e-12 at once (contraction about 1e-6 / 0.5);
  // 2.5 -> 30 does not (contraction above 1), so it is factored
  expect_counts(solve_each({2.5, 2.5 + 1e-6, 30.}, 0.), 1, 2, 0, 1);
}

TEST(DirectSolver, LuForSymmetricIndefinite)
{
  // eigenvalues 1.5 - 2 cos(k pi / 201): of both signs, none within 1e-3
  // of zero. The pattern found indefinite goes to LU at once (1.4: too
  // far from 1.5 for the last factorization to serve).
  expect_counts(solve_each({1.5, 1.4}, 0.), 1, 1, 2, 0);
}

TEST(DirectSolver, LuForUnsymmetric)
{
  expect_counts(solve_each({2.5}, 0.3), 1, 0, 1, 0);
}

TEST(DirectSolver, NewPatternNewAnalysis)
{
  pfem::SparseDirectSolver       solver(MPI_COMM_WORLD);
  TrilinosWrappers::SparseMatrix A, B;
  make_matrix(A, 2.5, 0.);
  EXPECT_LE(solve_error(solver, A), 1e-10);
  // a diagonal matrix: another pattern
  const IndexSet         owned = owned_rows();
  DynamicSparsityPattern dsp(n, n);
  for (const auto i : owned)
    dsp.add(i, i);
  B.reinit(owned, owned, dsp, MPI_COMM_WORLD);
  for (const auto i : owned)
    B.set(i, i, 1. + i);
  B.compress(VectorOperation::insert);
  EXPECT_LE(solve_error(solver, B), 1e-10);
  if (root())
    {
      EXPECT_EQ(solver.counters().analyses, 2u);
    }
}

TEST(DirectSolver, SingularRefusedOnEveryRank)
{
  pfem::SparseDirectSolver       solver(MPI_COMM_WORLD);
  TrilinosWrappers::SparseMatrix A;
  const IndexSet                 owned = owned_rows();
  DynamicSparsityPattern         dsp(n, n);
  for (const auto i : owned)
    dsp.add(i, i);
  A.reinit(owned, owned, dsp, MPI_COMM_WORLD);
  for (const auto i : owned)
    A.set(i, i, i == n / 2 ? 0. : 1.);
  A.compress(VectorOperation::insert);
  std::string message;
  try
    {
      solve_error(solver, A);
    }
  catch (const std::exception &e)
    {
      message = e.what();
    }
  EXPECT_NE(message.find("singular"), std::string::npos) << message;
}
