// Linear solver = cg-hypre, gmres-hypre: PETSc's CG or GMRES preconditioned
// by hypre's BoomerAMG (hypre_solver.h).
#include <pfem/fem/hypre_solver.h>
#include <pfem/fem/linear_solver.h>

#include <deal.II/lac/solver_control.h>

namespace pfem
{
  namespace
  {
    class BoomerAmgSolver : public LinearSolver
    {
    public:
      BoomerAmgSolver(const MPI_Comm comm, const bool gmres)
          : comm(comm)
          , gmres(gmres)
      {
      }
      unsigned int
        solve(const LinearSolveContext             &context,
              const TrilinosWrappers::SparseMatrix &matrix,
              TrilinosWrappers::MPI::Vector        &x,
              const TrilinosWrappers::MPI::Vector  &b) override
      {
        const bool first = !hypre;
        if (first)
          hypre = std::make_unique<HypreSolver>(matrix.get_mpi_communicator(),
                                                context.block_size,
                                                gmres);
        x = 0.;
        try
          {
            return hypre->solve(matrix,
                                x,
                                b,
                                context.tolerance,
                                context.max_iterations,
                                first || context.setup_every_solve);
          }
        catch (const SolverControl::NoConvergence &e)
          {
            // counted as the whole budget of iterations
            throw SolverControl::NoConvergence(context.max_iterations,
                                               e.last_residual);
          }
      }
      void
        new_step() override
      {
        hypre.reset();
      }
      void
        end_step() override
      {
        hypre.reset();
      }

    private:
      MPI_Comm                     comm;
      bool                         gmres;
      std::unique_ptr<HypreSolver> hypre;
    };

    LinearSolverInfo
      hypre_info(const bool gmres)
    {
      return solver_without_entries(
        gmres ? "gmres-hypre" : "cg-hypre",
        gmres ? 21 : 20,
        true,
        gmres ? "GMRES (PETSc's) preconditioned by hypre's BoomerAMG, as "
                "cg-hypre" :
                "CG (PETSc's) preconditioned by hypre's BoomerAMG with nodal "
                "coarsening, the matrix copied into PETSc at each Newton "
                "iteration; 2.6 times slower than cg-amg on the 3D bench of "
                "162 k DoFs, offered to compare (the environment variable "
                "PFEM_PETSC_OPTIONS passes PETSc options, prefix -pfem_)",
        [gmres](const MPI_Comm comm) {
          return std::make_unique<BoomerAmgSolver>(comm, gmres);
        });
    }
  } // namespace
} // namespace pfem

PFEM_REGISTER_LINEAR_SOLVER(pfem::hypre_info(false))
PFEM_REGISTER_LINEAR_SOLVER(pfem::hypre_info(true))
