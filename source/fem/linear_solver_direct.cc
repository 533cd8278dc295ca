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
      LinearSolverInfo info;
      info.name        = "direct";
      info.order       = 0;
      info.description = "sparse Cholesky (SuiteSparse CHOLMOD) when "
                         "the tangent is symmetric and positive definite, "
                         "else sparse LU (UMFPACK), on rank 0, the ordering "
                         "kept while the sparsity pattern does not change, "
                         "and a matrix of that pattern first solved by "
                         "iterative refinement with the last factorization "
                         "(to 1e-12 of the right-hand side, else factored)";
      info.create      = [](const MPI_Comm comm, const std::any &) {
        return std::make_unique<SuiteSparseSolver>(comm);
      };
      return info;
    }

    LinearSolverInfo
      amesos_info(const std::string &name,
                  const std::string &package,
                  const int          order,
                  const std::string &description)
    {
      LinearSolverInfo info;
      info.name        = name;
      info.order       = order;
      info.description = description;
      info.create      = [package](const MPI_Comm, const std::any &) {
        return std::make_unique<AmesosSolver>(package);
      };
      return info;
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
