// The Krylov solve of the Newton system preconditioned by hypre's
// BoomerAMG (Linear solver = cg-hypre, gmres-hypre), through PETSc: the
// Trilinos matrix of the step is copied into a PETSc AIJ matrix with the
// nodal block size (dim), and PETSc's CG or GMRES with the BoomerAMG
// preconditioner solves it. Offered next to Trilinos ML (cg-amg,
// gmres-amg) so that the two algebraic multigrids can be compared on the
// same problems (doc/performance.md: ML is the faster). Debian's MueLu is
// built without Epetra (HAVE_MUELU_EPETRA) and deal.II 9.4 without MueLu,
// so MueLu cannot take pfem's Epetra matrices. PETSc options in the
// environment variable PFEM_PETSC_OPTIONS (with the prefix -pfem_)
// override the BoomerAMG settings of source/fem/hypre_solver.cc.
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>

namespace pfem
{
  using namespace dealii;

  class HypreSolver
  {
  public:
    /// `block_size`: the unknowns per node (dim; a node's DoFs are
    /// consecutive), for BoomerAMG's nodal coarsening. `gmres`: GMRES(50)
    /// with right preconditioning, else CG.
    HypreSolver(const MPI_Comm     comm,
                const unsigned int block_size,
                const bool         gmres);
    ~HypreSolver();
    HypreSolver(const HypreSolver &) = delete;
    HypreSolver &
      operator=(const HypreSolver &) = delete;

    /// x = A^-1 b to |b - A x| <= tolerance |b| (collective), from x = 0.
    /// The matrix is copied at every call; the BoomerAMG hierarchy is
    /// built at the first call and again when `new_hierarchy`, else the
    /// last one preconditions the new matrix. Returns the Krylov
    /// iterations; throws SolverControl::NoConvergence when the tolerance
    /// is not reached in max_iterations.
    unsigned int
      solve(const TrilinosWrappers::SparseMatrix &A,
            TrilinosWrappers::MPI::Vector        &x,
            const TrilinosWrappers::MPI::Vector  &b,
            const double                          tolerance,
            const unsigned int                    max_iterations,
            const bool                            new_hierarchy);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl;
  };
} // namespace pfem
