// Linear solver = cg-amg, gmres-amg: deal.II's CG or GMRES preconditioned
// by Trilinos ML algebraic multigrid, the rigid-body modes of the DoFs'
// positions as its near-null space.
#include <pfem/fem/linear_solver.h>

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

namespace pfem
{
  namespace
  {
    /// The rigid-body modes of the owned DoFs (dim 2: 3, dim 3: 6), for
    /// ML's near-null space.
    void
      set_rigid_body_modes(const LinearSolveContext             &context,
                           const TrilinosWrappers::SparseMatrix &matrix,
                           Teuchos::ParameterList               &list,
                           std::unique_ptr<Epetra_MultiVector>  &modes)
    {
      const unsigned int dim     = context.block_size;
      const unsigned int n_modes = dim == 2 ? 3 : 6;
      modes                      = std::make_unique<Epetra_MultiVector>(
        matrix.trilinos_matrix().DomainMap(), n_modes);
      std::vector<Point<3>>     x;
      std::vector<unsigned int> component;
      context.dof_geometry(x, component);
      for (unsigned int local = 0; local < x.size(); ++local)
        {
          const unsigned int c = component[local];
          // translations
          for (unsigned int m = 0; m < dim; ++m)
            (*modes)[m][local] = (m == c) ? 1. : 0.;
          // rotations: u = e_axis x x
          if (dim == 2)
            (*modes)[2][local] = (c == 0) ? -x[local][1] : x[local][0];
          else
            {
              // about x: (0, -z, y); about y: (z, 0, -x); about z: (-y, x, 0)
              const Point<3> &p     = x[local];
              const double    rx[3] = {0., -p[2], p[1]};
              const double    ry[3] = {p[2], 0., -p[0]};
              const double    rz[3] = {-p[1], p[0], 0.};
              (*modes)[3][local]    = rx[c];
              (*modes)[4][local]    = ry[c];
              (*modes)[5][local]    = rz[c];
            }
        }
      list.set("null space: type", "pre-computed");
      list.set("null space: dimension", static_cast<int>(n_modes));
      list.set("null space: vectors", modes->Values());
    }

    class AmgSolver : public LinearSolver
    {
    public:
      explicit AmgSolver(const bool gmres)
          : gmres(gmres)
      {
      }
      unsigned int
        solve(const LinearSolveContext             &context,
              const TrilinosWrappers::SparseMatrix &matrix,
              TrilinosWrappers::MPI::Vector        &x,
              const TrilinosWrappers::MPI::Vector  &b) override
      {
        if (!amg || context.setup_every_solve)
          {
            // the old hierarchy goes before the modes it references
            amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
            TrilinosWrappers::PreconditionAMG::AdditionalData data;
            data.elliptic              = true;
            data.aggregation_threshold = 1e-3;
            data.smoother_sweeps       = 2;
            Teuchos::ParameterList              list;
            std::unique_ptr<Epetra_MultiVector> ignored;
            data.set_parameters(list, ignored, matrix);
            set_rigid_body_modes(context, matrix, list, modes);
            amg->initialize(matrix, list);
          }
        SolverControl control(context.max_iterations,
                              context.tolerance * b.l2_norm());
        x = 0.;
        try
          {
            if (gmres)
              {
                // right preconditioning: the convergence test sees the
                // true residual (with left preconditioning it would see
                // the preconditioned one, about 1/E of it, and stop at
                // once)
                SolverGMRES<TrilinosWrappers::MPI::Vector> solver(
                  control,
                  SolverGMRES<TrilinosWrappers::MPI::Vector>::AdditionalData(
                    50, /*right_preconditioning=*/true));
                solver.solve(matrix, x, b, *amg);
              }
            else
              {
                SolverCG<TrilinosWrappers::MPI::Vector> solver(control);
                solver.solve(matrix, x, b, *amg);
              }
          }
        catch (const SolverControl::NoConvergence &)
          {
            throw SolverControl::NoConvergence(control.last_step(),
                                               control.last_value());
          }
        return control.last_step();
      }
      void
        new_step() override
      {
        end_step();
      }
      void
        end_step() override
      {
        // the hierarchy goes before the matrix it was built from
        amg.reset();
        modes.reset();
      }

    private:
      bool                                               gmres;
      std::unique_ptr<Epetra_MultiVector>                modes;
      std::unique_ptr<TrilinosWrappers::PreconditionAMG> amg;
    };

    LinearSolverInfo
      amg_info(const bool gmres)
    {
      return solver_without_entries(
        gmres ? "gmres-amg" : "cg-amg",
        gmres ? 11 : 10,
        true,
        gmres ? "the same preconditioner with GMRES, which does not assume "
                "symmetry" :
                "conjugate gradients preconditioned by Trilinos ML algebraic "
                "multigrid with the rigid-body modes as near-null space, for "
                "large 3D problems (the tangent with friction or pressure is "
                "not symmetric, which CG assumes)",
        [gmres](const MPI_Comm) { return std::make_unique<AmgSolver>(gmres); });
    }
  } // namespace
} // namespace pfem

PFEM_REGISTER_LINEAR_SOLVER(pfem::amg_info(false))
PFEM_REGISTER_LINEAR_SOLVER(pfem::amg_info(true))
