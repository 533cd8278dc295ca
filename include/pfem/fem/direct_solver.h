// The sparse direct solve of the Newton system (Linear solver = direct):
// SuiteSparse on rank 0, Cholesky (CHOLMOD, supernodal) when the matrix is
// symmetric and positive definite, LU (UMFPACK) otherwise. The ordering and
// the symbolic factorization are kept while the sparsity pattern does not
// change: the Newton iterations of a step, and every step without a remesh.
// While the pattern is the same, a new matrix is first solved by iterative
// refinement with the last factorization (the tangent of the next Newton
// iteration differs little); only when that does not reach a relative
// residual of 1e-12 quickly is the matrix factored.
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>

namespace pfem
{
  using namespace dealii;

  class SparseDirectSolver
  {
  public:
    explicit SparseDirectSolver(const MPI_Comm comm);
    ~SparseDirectSolver();
    SparseDirectSolver(const SparseDirectSolver &) = delete;
    SparseDirectSolver &
      operator=(const SparseDirectSolver &) = delete;

    /// x = A^-1 b (collective). The matrix is gathered on rank 0 and
    /// factored there. Throws on every rank (the same message) when the
    /// matrix is singular.
    void
      solve(const TrilinosWrappers::SparseMatrix &A,
            TrilinosWrappers::MPI::Vector        &x,
            const TrilinosWrappers::MPI::Vector  &b);

    /// A new time step: forget the numerical factorization (the sparsity
    /// analysis stays while the pattern does), so that the first solve of
    /// the step factors its own matrix. A step's result then does not
    /// depend on the steps before it, and a resumed run repeats the
    /// uninterrupted one bit for bit.
    void
      new_step();

    /// What the solves did so far (rank 0's count; zero elsewhere).
    struct Counters
    {
      /// orderings and symbolic factorizations (a new sparsity pattern)
      unsigned int analyses = 0;
      /// numerical factorizations by Cholesky and by LU
      unsigned int cholesky = 0, lu = 0;
      /// solves done by the last factorization (of an earlier matrix of
      /// the same pattern) with iterative refinement, no new one
      unsigned int reused = 0;
    };
    const Counters &
      counters() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl;
  };
} // namespace pfem
