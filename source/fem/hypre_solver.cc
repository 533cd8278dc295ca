#include <pfem/fem/hypre_solver.h>

#include "epetra_rows.h"

#include <deal.II/lac/solver_control.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>
#include <Epetra_MultiVector.h>
#include <petscksp.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace pfem
{
  namespace
  {
    void
      check(const PetscErrorCode code, const char *what)
    {
      if (code != 0)
        throw std::runtime_error(std::string("hypre solver: PETSc's ") + what +
                                 " failed (error " + std::to_string(code) +
                                 ")");
    }

    using fem_internal::global_row;
  } // namespace

  struct HypreSolver::Impl
  {
    MPI_Comm     comm;
    unsigned int block_size;
    bool         gmres;
    Mat          A         = nullptr;
    Vec          x         = nullptr;
    Vec          b         = nullptr;
    KSP          ksp       = nullptr;
    int          first_row = 0, n_rows = 0;

    ~Impl()
    {
      if (ksp != nullptr)
        KSPDestroy(&ksp);
      if (x != nullptr)
        VecDestroy(&x);
      if (b != nullptr)
        VecDestroy(&b);
      if (A != nullptr)
        MatDestroy(&A);
    }

    /// The PETSc matrix of M's pattern, preallocated (the first call).
    void
      create(const Epetra_CrsMatrix &M)
    {
      n_rows    = M.NumMyRows();
      first_row = n_rows > 0 ? M.RowMap().GID(0) : 0;
      for (int i = 0; i < n_rows; ++i)
        if (M.RowMap().GID(i) != first_row + i)
          throw std::logic_error("hypre solver: a rank's rows are not "
                                 "consecutive global DoFs");
      const int             last = first_row + n_rows;
      std::vector<PetscInt> diagonal(n_rows, 0), off(n_rows, 0), columns;
      for (int i = 0; i < n_rows; ++i)
        {
          global_row(M, i, columns);
          for (const PetscInt j : columns)
            ++((j >= first_row && j < last) ? diagonal[i] : off[i]);
        }
      const PetscInt n = n_rows, N = M.NumGlobalRows();
      check(MatCreate(comm, &A), "MatCreate");
      check(MatSetSizes(A, n, n, N, N), "MatSetSizes");
      check(MatSetType(A, MATAIJ), "MatSetType");
      if (n % block_size == 0 && N % block_size == 0)
        check(MatSetBlockSize(A, block_size), "MatSetBlockSize");
      check(MatSeqAIJSetPreallocation(A, 0, diagonal.data()),
            "MatSeqAIJSetPreallocation");
      check(MatMPIAIJSetPreallocation(A, 0, diagonal.data(), 0, off.data()),
            "MatMPIAIJSetPreallocation");
      check(VecCreateMPI(comm, n, N, &x), "VecCreateMPI");
      check(VecDuplicate(x, &b), "VecDuplicate");
    }

    void
      copy_values(const Epetra_CrsMatrix &M)
    {
      std::vector<PetscInt> columns;
      for (int i = 0; i < n_rows; ++i)
        {
          const double  *entries = global_row(M, i, columns);
          const PetscInt row     = first_row + i;
          check(MatSetValues(A,
                             1,
                             &row,
                             columns.size(),
                             columns.data(),
                             entries,
                             INSERT_VALUES),
                "MatSetValues");
        }
      check(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
      check(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
    }

    void
      create_solver()
    {
      check(KSPCreate(comm, &ksp), "KSPCreate");
      check(KSPSetOperators(ksp, A, A), "KSPSetOperators");
      // the options of this solver only, under a prefix of its own
      check(KSPSetOptionsPrefix(ksp, "pfem_"), "KSPSetOptionsPrefix");
      if (gmres)
        {
          check(KSPSetType(ksp, KSPGMRES), "KSPSetType");
          check(KSPGMRESSetRestart(ksp, 50), "KSPGMRESSetRestart");
          // right preconditioning: the test sees the true residual
          check(KSPSetPCSide(ksp, PC_RIGHT), "KSPSetPCSide");
        }
      else
        check(KSPSetType(ksp, KSPCG), "KSPSetType");
      check(KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
      PC pc;
      check(KSPGetPC(ksp, &pc), "KSPGetPC");
      check(PCSetType(pc, PCHYPRE), "PCSetType");
      check(PCHYPRESetType(pc, "boomeramg"), "PCHYPRESetType");
      // Measured on the 3D bench (162 k DoFs, doc/performance.md): HMIS
      // coarsening with ext+i interpolation (at most 4 entries a row),
      // nodal coarsening on a node's block of unknowns, one level of
      // aggressive coarsening, a strong threshold of 0.7 and the
      // l1-scaled symmetric hybrid Gauss-Seidel smoother were the fastest
      // of the variants tried (the rigid-body modes as interpolation
      // vectors cost more than they saved). Trilinos ML (cg-amg) is still
      // 2.6 times faster there.
      for (const auto &[option, value] :
           {std::make_pair("-pfem_pc_hypre_boomeramg_strong_threshold", "0.7"),
            std::make_pair("-pfem_pc_hypre_boomeramg_coarsen_type", "HMIS"),
            std::make_pair("-pfem_pc_hypre_boomeramg_interp_type", "ext+i"),
            std::make_pair("-pfem_pc_hypre_boomeramg_P_max", "4"),
            std::make_pair("-pfem_pc_hypre_boomeramg_nodal_coarsen", "4"),
            std::make_pair("-pfem_pc_hypre_boomeramg_agg_nl", "1"),
            std::make_pair("-pfem_pc_hypre_boomeramg_relax_type_all",
                           "l1scaled-SOR/Jacobi")})
        check(PetscOptionsSetValue(nullptr, option, value),
              "PetscOptionsSetValue");
      // PETSc options of this solver, given in the environment
      // (PFEM_PETSC_OPTIONS="-pfem_pc_hypre_boomeramg_strong_threshold
      // 0.7"), override these
      if (const char *more = std::getenv("PFEM_PETSC_OPTIONS"))
        check(PetscOptionsInsertString(nullptr, more),
              "PetscOptionsInsertString");
      check(KSPSetFromOptions(ksp), "KSPSetFromOptions");
    }
  };

  HypreSolver::HypreSolver(const MPI_Comm     comm,
                           const unsigned int block_size,
                           const bool         gmres)
      : impl(std::make_unique<Impl>())
  {
    impl->comm       = comm;
    impl->block_size = block_size;
    impl->gmres      = gmres;
  }

  HypreSolver::~HypreSolver() = default;

  unsigned int
    HypreSolver::solve(const TrilinosWrappers::SparseMatrix &matrix,
                       TrilinosWrappers::MPI::Vector        &x,
                       const TrilinosWrappers::MPI::Vector  &b,
                       const double                          tolerance,
                       const unsigned int                    max_iterations,
                       const bool                            new_hierarchy)
  {
    Impl                   &s = *impl;
    const Epetra_CrsMatrix &M = matrix.trilinos_matrix();
    if (s.A == nullptr)
      s.create(M);
    s.copy_values(M);
    if (s.ksp == nullptr)
      s.create_solver();
    check(KSPSetReusePreconditioner(s.ksp,
                                    new_hierarchy ? PETSC_FALSE : PETSC_TRUE),
          "KSPSetReusePreconditioner");
    check(KSPSetTolerances(s.ksp, tolerance, 0., PETSC_DEFAULT, max_iterations),
          "KSPSetTolerances");

    PetscScalar *values = nullptr;
    check(VecGetArray(s.b, &values), "VecGetArray");
    for (int i = 0; i < s.n_rows; ++i)
      values[i] = b.trilinos_vector()[0][i];
    check(VecRestoreArray(s.b, &values), "VecRestoreArray");

    if (new_hierarchy)
      check(KSPSetUp(s.ksp), "KSPSetUp");
    check(KSPSolve(s.ksp, s.b, s.x), "KSPSolve");
    KSPConvergedReason reason;
    check(KSPGetConvergedReason(s.ksp, &reason), "KSPGetConvergedReason");
    PetscInt iterations = 0;
    check(KSPGetIterationNumber(s.ksp, &iterations), "KSPGetIterationNumber");
    if (reason < 0)
      {
        PetscReal residual = 0.;
        KSPGetResidualNorm(s.ksp, &residual);
        throw SolverControl::NoConvergence(iterations, residual);
      }

    const PetscScalar *solution = nullptr;
    check(VecGetArrayRead(s.x, &solution), "VecGetArrayRead");
    for (int i = 0; i < s.n_rows; ++i)
      x.trilinos_vector()[0][i] = solution[i];
    check(VecRestoreArrayRead(s.x, &solution), "VecRestoreArrayRead");
    return iterations;
  }
} // namespace pfem
