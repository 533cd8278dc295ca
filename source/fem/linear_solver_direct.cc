// Linear solver = direct, klu, mumps: the direct solvers of the registry.
#include <pfem/fem/direct_solver.h>
#include <pfem/fem/linear_solver.h>

#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_solver.h>

namespace pfem
{
  namespace
  {
    /// SuiteSparse on rank 0 (direct_solver.h), its ordering kept from
    /// step to step while the pattern is the same.
    class SuiteSparseSolver : public LinearSolver
    {
    public:
      explicit SuiteSparseSolver(const MPI_Comm comm)
          : direct(comm)
      {
      }
      unsigned int
        solve(const LinearSolveContext &,
              const TrilinosWrappers::SparseMatrix &A,
              TrilinosWrappers::MPI::Vector        &x,
              const TrilinosWrappers::MPI::Vector  &b) override
      {
        direct.solve(A, x, b);
        return 0;
      }
      void
        new_step() override
      {
        direct.new_step();
      }

    private:
      SparseDirectSolver direct;
    };

    /// Trilinos Amesos (KLU or MUMPS), factored at every solve.
    class AmesosSolver : public LinearSolver
    {
    public:
      explicit AmesosSolver(const std::string &package)
          : package(package)
      {
      }
      unsigned int
        solve(const LinearSolveContext &,
              const TrilinosWrappers::SparseMatrix &A,
              TrilinosWrappers::MPI::Vector        &x,
              const TrilinosWrappers::MPI::Vector  &b) override
      {
        SolverControl                  control(1, 0);
        TrilinosWrappers::SolverDirect solver(
          control,
          TrilinosWrappers::SolverDirect::AdditionalData(false, package));
        solver.solve(A, x, b);
        return 0;
      }

    private:
      std::string package;
    };

    LinearSolverInfo
      suitesparse_info()
    {
      return solver_without_entries(
        "direct",
        0,
        false,
        "sparse Cholesky (SuiteSparse CHOLMOD) when "
        "the tangent is symmetric and positive definite, "
        "else sparse LU (UMFPACK), on rank 0, the ordering "
        "kept while the sparsity pattern does not change, "
        "and a matrix of that pattern first solved by "
        "iterative refinement with the last factorization "
        "(to 1e-12 of the right-hand side, else factored)",
        [](const MPI_Comm comm) {
          return std::make_unique<SuiteSparseSolver>(comm);
        });
    }

    LinearSolverInfo
      amesos_info(const std::string &name,
                  const std::string &package,
                  const int          order,
                  const std::string &description)
    {
      return solver_without_entries(
        name, order, false, description, [package](const MPI_Comm) {
          return std::make_unique<AmesosSolver>(package);
        });
    }
  } // namespace
} // namespace pfem

PFEM_REGISTER_LINEAR_SOLVER(pfem::suitesparse_info())
PFEM_REGISTER_LINEAR_SOLVER(
  pfem::amesos_info("klu",
                    "Amesos_Klu",
                    1,
                    "sparse LU by Trilinos Amesos KLU (the default "
                    "before pfem 0.13, slower)"))
PFEM_REGISTER_LINEAR_SOLVER(
  pfem::amesos_info("mumps",
                    "Amesos_Mumps",
                    2,
                    "sparse LU by MUMPS (Amesos), distributed over the MPI "
                    "ranks"))
