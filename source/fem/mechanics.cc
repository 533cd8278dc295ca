#include <pfem/core/input.h>
#include <pfem/core/step_error.h>
#include <pfem/fem/direct_solver.h>
#include <pfem/fem/hypre_solver.h>
#include <pfem/fem/mechanics.h>
#include <pfem/meshing/simplex_geometry.h>

#include <deal.II/base/utilities.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parallel.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace pfem
{
  namespace
  {
    /// The round-off floor of the Newton residual and of its correction,
    /// in units of eps times their scale: the sum over the elements of a
    /// node and the solve's own error fit well within it (measured: the
    /// residual of a converged linear step sits at 1-30 eps of the element
    /// forces).
    constexpr double round_off_margin = 1e3;
  } // namespace

  void
    TimeIntegrationParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Quasi-static",
                      "false",
                      Patterns::Bool(),
                      "Drop inertia and damping: each step is a static "
                      "equilibrium under the loads at its end time "
                      "(use Ramp time on the loads).");
    prm.declare_entry("Bossak alpha",
                      "0",
                      Patterns::Double(-1. / 3., 0.),
                      "Bossak-alpha parameter in [-1/3, 0]. When it is not "
                      "zero, Newmark beta and gamma are taken as "
                      "beta = (1 - alpha)^2 / 4, gamma = 1/2 - alpha "
                      "(numerical damping of high frequencies).");
    prm.declare_entry("Newmark beta",
                      "0.25",
                      Patterns::Double(0., 0.5),
                      "Newmark beta (0.25: trapezoidal rule, energy "
                      "conserving for linear problems).");
    prm.declare_entry("Newmark gamma",
                      "0.5",
                      Patterns::Double(0., 1.),
                      "Newmark gamma (0.5: no numerical damping).");
  }

  void
    TimeIntegrationParameters::parse_parameters(ParameterHandler &prm)
  {
    quasi_static = prm.get_bool("Quasi-static");
    bossak_alpha = prm.get_double("Bossak alpha");
    beta         = prm.get_double("Newmark beta");
    gamma        = prm.get_double("Newmark gamma");
    if (bossak_alpha != 0.)
      {
        beta  = 0.25 * (1. - bossak_alpha) * (1. - bossak_alpha);
        gamma = 0.5 - bossak_alpha;
      }
    if (beta <= 0.)
      throw InputError("Time integration/Newmark beta", "beta must be > 0");
  }

  void
    NewtonParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Maximum iterations",
                      "25",
                      Patterns::Integer(1),
                      "Newton iterations before the step is declared "
                      "failed and retried with half the time step.");
    prm.declare_entry("Residual tolerance",
                      "1e-8",
                      Patterns::Double(0.),
                      "Converged when |residual| <= this * reference, the "
                      "reference being the larger of the first residual of "
                      "the step and the norm of the external forces, or "
                      "when the residual reaches its round-off floor, 1e3 "
                      "eps times the norm of the element forces before "
                      "they cancel (a stiff body under a small load, a "
                      "body at rest, a fine mesh), or the correction is "
                      "1e3 eps of the step's displacement. So the test "
                      "holds at any scale of E and the loads.");
    prm.declare_entry("Displacement tolerance",
                      "1e-8",
                      Patterns::Double(0.),
                      "... and |correction| <= this * |displacement "
                      "increment of the step|. A residual 1000 times below "
                      "its tolerance is accepted without this test.");
    prm.declare_entry(
      "Linear solver",
      "direct",
      Patterns::Selection(
        "direct|klu|mumps|cg-amg|gmres-amg|cg-hypre|gmres-hypre"),
      "direct: sparse Cholesky (SuiteSparse CHOLMOD) when "
      "the tangent is symmetric and positive definite, "
      "else sparse LU (UMFPACK), on rank 0, the ordering "
      "kept while the sparsity pattern does not change, "
      "and a matrix of that pattern first solved by "
      "iterative refinement with the last factorization "
      "(to 1e-12 of the right-hand side, else factored); "
      "klu: sparse LU by Trilinos Amesos KLU (the default "
      "before pfem 0.13, slower); "
      "mumps: sparse LU by MUMPS (Amesos), distributed "
      "over the MPI ranks; "
      "cg-amg: conjugate gradients preconditioned by "
      "Trilinos ML algebraic multigrid with the rigid-body "
      "modes as near-null space, for large 3D problems "
      "(the tangent with friction or pressure is not "
      "symmetric, which CG assumes); gmres-amg: the same "
      "preconditioner with GMRES, which does not assume "
      "symmetry; cg-hypre and gmres-hypre: the same Krylov "
      "solvers (PETSc's) preconditioned by hypre's "
      "BoomerAMG with nodal coarsening, the matrix copied "
      "into PETSc at each Newton iteration; 2.6 times slower "
      "than cg-amg on the 3D bench of 162 k DoFs, offered to "
      "compare (the environment variable PFEM_PETSC_OPTIONS "
      "passes PETSc options, prefix -pfem_). "
      "doc/performance.md compares them all.");
    prm.declare_entry("AMG setup",
                      "once per step",
                      Patterns::Selection("once per step|every iteration"),
                      "cg-amg, gmres-amg, cg-hypre, gmres-hypre: build the "
                      "multigrid hierarchy "
                      "at the first Newton iteration of a step and keep it "
                      "for the step's other iterations (the tangent "
                      "changes little within a step, and the Krylov solver "
                      "still converges to the Linear tolerance: 3D 162k "
                      "DoFs, the solves of a step 1.7 times faster), or "
                      "build it at every iteration.");
    prm.declare_entry("Linear tolerance",
                      "1e-6",
                      Patterns::Double(0.),
                      "Relative residual reduction of the iterative "
                      "solver (cg-amg, gmres-amg, cg-hypre, gmres-hypre) at "
                      "each Newton "
                      "iteration. Newton's own test (Residual tolerance) "
                      "decides the accuracy of the step; the linear solve "
                      "only has to make Newton converge. 3D roadheader, "
                      "129 k DoFs: 1e-6 gives the same 3 Newton "
                      "iterations as 1e-10 (the former default) "
                      "with half the Krylov iterations (doc/performance.md).");
    prm.declare_entry("Linear maximum iterations",
                      "2000",
                      Patterns::Integer(1),
                      "Iterations of the iterative solver.");
    prm.declare_entry("Maximum correction halvings",
                      "4",
                      Patterns::Integer(0),
                      "A Newton correction that takes an element to det F "
                      "<= 0 (an overshoot: the tangent of the iterate "
                      "before it promised less) is halved and the iterate "
                      "assembled again, at most this many times in a step; "
                      "then the step fails and is retried with half the "
                      "time step. The CSV counts them (newton_halvings). 0: "
                      "the step fails at the first such correction.");
    prm.declare_entry("Log iterations",
                      "false",
                      Patterns::Bool(),
                      "true: each Newton iteration goes to the run's log "
                      "(residual against its tolerance, the correction "
                      "against the step's displacement, Krylov "
                      "iterations, halvings), failed tries included: to "
                      "see why a step does not converge.");
    prm.declare_entry("Linear solver fallback",
                      "direct",
                      Patterns::Selection("direct|none"),
                      "The iterative solvers: when the Krylov solver does "
                      "not reach the Linear tolerance in Linear maximum "
                      "iterations (a pick striking the rock in the 3D "
                      "roadheader), direct: solve that Newton iteration's "
                      "system with the direct solver instead, and say so "
                      "(the run's log, CSV linear_fallbacks); none: the "
                      "step fails and is retried with half the time step, "
                      "which rarely helps the iterative solver.");
  }

  void
    NewtonParameters::parse_parameters(ParameterHandler &prm)
  {
    max_iterations         = prm.get_integer("Maximum iterations");
    residual_tolerance     = prm.get_double("Residual tolerance");
    displacement_tolerance = prm.get_double("Displacement tolerance");
    linear_solver          = prm.get("Linear solver");
    linear_tolerance       = prm.get_double("Linear tolerance");
    linear_max_iterations  = prm.get_integer("Linear maximum iterations");
    amg_every_iteration    = prm.get("AMG setup") == "every iteration";
    fallback_to_direct     = prm.get("Linear solver fallback") == "direct";
    max_halvings           = prm.get_integer("Maximum correction halvings");
    log_iterations         = prm.get_bool("Log iterations");
    // 0 can never be reached in floating point: every step would be cut to
    // the minimum time step before the run gives up
    for (const auto &[entry, value] :
         {std::make_pair("Residual tolerance", residual_tolerance),
          std::make_pair("Displacement tolerance", displacement_tolerance),
          std::make_pair("Linear tolerance", linear_tolerance)})
      if (!(value > 0.))
        throw InputError(std::string("Newton/") + entry,
                         "must be > 0: a tolerance of 0 is never reached in "
                         "floating point");
  }

  // ----------------------------------------------------------------------

  template <int dim>
  MechanicsSolver<dim>::MechanicsSolver(
    const MPI_Comm                                     comm,
    const std::vector<std::unique_ptr<Material<dim>>> &materials,
    const std::vector<BoundaryCondition<dim>>         &conditions,
    const TimeIntegrationParameters                   &time,
    const NewtonParameters                            &newton,
    const Tensor<1, dim>                              &gravity)
      : comm(comm)
      , materials(materials)
      , conditions(conditions)
      , time_parameters(time)
      , newton(newton)
      , gravity(gravity)
  {
    // the contributions of an element, in the order they are summed
    cell_terms.push_back(create_internal_force<dim>());
    if (!time.quasi_static)
      cell_terms.push_back(create_inertia<dim>());
    if (gravity.norm() > 0.)
      cell_terms.push_back(create_gravity<dim>(gravity));
    const bool iterative = newton.linear_solver != "direct" &&
                           newton.linear_solver != "klu" &&
                           newton.linear_solver != "mumps";
    if (newton.linear_solver == "direct" ||
        (iterative && newton.fallback_to_direct))
      direct_solver = std::make_unique<SparseDirectSolver>(comm);
  }

  namespace
  {
    /// Constant P1 shape-function gradients and volume of one element in
    /// the configuration at t.
    template <int dim>
    struct ElementGeometry
    {
      std::array<Tensor<1, dim>, dim + 1> grad;
      double                              volume = 0.;
      Point<dim>                          centroid;
    };

    /// Everything the assembly needs that does not change during Newton.
    template <int dim>
    struct StepSetup
    {
      std::vector<ElementGeometry<dim>> geometry; // per active cell
      std::vector<bool>                 owned;    // per active cell
      std::vector<std::vector<types::global_dof_index>> cell_dofs;
      AffineConstraints<double>      constraints;      // homogeneous
      std::vector<double>            prescribed_value; // per DoF
      std::vector<bool>              prescribed;       // per DoF
      Vector<double>                 loads;            // per DoF, N
      TrilinosWrappers::SparseMatrix matrix;
      TrilinosWrappers::MPI::Vector  rhs, solution;
      /// Where the entries of the owned cells' matrices go: per owned
      /// cell (in cell order) and local entry (i, j), the position in its
      /// row of the matrix's value array (this rank's rows, compressed;
      /// the row starts at row_start[row]), dropped (a constrained row or
      /// column) or another rank's row. 16 bits an entry: 144 a
      /// tetrahedron, their reading and writing bound the assembly's adds
      /// and the search of the positions. Empty when the matrix does not
      /// store its values in one array (or a row is longer than 65533).
      std::vector<std::uint16_t> entry;
      std::vector<unsigned int>  entry_cell; // owned cell -> its block
      double                    *values    = nullptr;
      const int                 *row_start = nullptr;
      /// per owned cell and local DoF: this rank's row of the DoF (-1:
      /// another rank's)
      std::vector<int> entry_row;
    };

    /// StepSetup::entry: not in the matrix (a constrained row or column),
    /// and a row another rank owns.
    constexpr std::uint16_t dropped_entry = 0xFFFF, remote_entry = 0xFFFE;

    /// Volume of a simplex from its vertices.
    template <int dim>
    double
      face_measure(const std::array<Point<dim>, dim> &x)
    {
      if constexpr (dim == 2)
        return (x[1] - x[0]).norm();
      else
        return 0.5 * cross_product_3d(x[1] - x[0], x[2] - x[0]).norm();
    }

    /// Rigid-body modes of the DoFs owned by this rank, for ML.
    template <int dim>
    void
      set_rigid_body_modes(const FESpace<dim>                   &space,
                           const ParticleCloud<dim>             &cloud,
                           const TrilinosWrappers::SparseMatrix &matrix,
                           Teuchos::ParameterList               &list,
                           std::unique_ptr<Epetra_MultiVector>  &modes)
    {
      const unsigned int n_modes = dim == 2 ? 3 : 6;
      modes                      = std::make_unique<Epetra_MultiVector>(
        matrix.trilinos_matrix().DomainMap(), n_modes);
      const IndexSet &owned = space.locally_owned_dofs;
      unsigned int    local = 0;
      for (const auto dof : owned)
        {
          const auto     pc = space.dof_to_particle[dof];
          const auto    &x  = cloud.position[pc.first];
          const unsigned c  = pc.second;
          // translations
          for (unsigned int m = 0; m < dim; ++m)
            (*modes)[m][local] = (m == c) ? 1. : 0.;
          // rotations: u = e_axis x x
          if constexpr (dim == 2)
            (*modes)[2][local] = (c == 0) ? -x[1] : x[0];
          else
            {
              // about x: (0, -z, y); about y: (z, 0, -x); about z: (-y, x, 0)
              const double rx[3] = {0., -x[2], x[1]};
              const double ry[3] = {x[2], 0., -x[0]};
              const double rz[3] = {-x[1], x[0], 0.};
              (*modes)[3][local] = rx[c];
              (*modes)[4][local] = ry[c];
              (*modes)[5][local] = rz[c];
            }
          ++local;
        }
      list.set("null space: type", "pre-computed");
      list.set("null space: dimension", static_cast<int>(n_modes));
      list.set("null space: vectors", modes->Values());
    }

    /// The multigrid preconditioner of a step (cg-amg, gmres-amg) and the
    /// rigid-body modes it references.
    struct AmgCache
    {
      std::unique_ptr<Epetra_MultiVector>                modes;
      std::unique_ptr<TrilinosWrappers::PreconditionAMG> amg;
      /// cg-hypre, gmres-hypre: the PETSc copy of the matrix, the Krylov
      /// solver and its BoomerAMG preconditioner
      std::unique_ptr<HypreSolver> hypre;
    };

    /// Solves matrix x = b; returns the iterations of the Krylov solver
    /// (0 for a direct solver). A Krylov solve that does not converge is
    /// done again by `direct` when there is one (Linear solver fallback),
    /// counted in `fallbacks`.
    template <int dim>
    unsigned int
      solve_linear_system(const NewtonParameters              &newton,
                          unsigned int                        &fallbacks,
                          const FESpace<dim>                  &space,
                          const ParticleCloud<dim>            &cloud,
                          SparseDirectSolver                  *direct,
                          AmgCache                            &cache,
                          TrilinosWrappers::SparseMatrix      &matrix,
                          TrilinosWrappers::MPI::Vector       &x,
                          const TrilinosWrappers::MPI::Vector &b)
    {
      if (newton.linear_solver == "direct")
        {
          direct->solve(matrix, x, b);
          return 0;
        }
      else if (newton.linear_solver == "klu" || newton.linear_solver == "mumps")
        {
          SolverControl                  control(1, 0);
          TrilinosWrappers::SolverDirect solver(
            control,
            TrilinosWrappers::SolverDirect::AdditionalData(
              false,
              newton.linear_solver == "mumps" ? "Amesos_Mumps" : "Amesos_Klu"));
          solver.solve(matrix, x, b);
          return 0;
        }
      // A Krylov solve that did not converge (called from its handler):
      // the direct solver solves the system, when there is one. Every
      // rank's Krylov solve ends at the same iteration: the ranks fall back
      // together.
      const auto fall_back = [&](const unsigned int iterations) {
        if (direct == nullptr)
          throw;
        ++fallbacks;
        direct->solve(matrix, x, b);
        return iterations;
      };
      if (newton.linear_solver == "cg-hypre" ||
          newton.linear_solver == "gmres-hypre")
        {
          const bool first = !cache.hypre;
          if (first)
            cache.hypre =
              std::make_unique<HypreSolver>(matrix.get_mpi_communicator(),
                                            dim,
                                            newton.linear_solver ==
                                              "gmres-hypre");
          x = 0.;
          try
            {
              return cache.hypre->solve(matrix,
                                        x,
                                        b,
                                        newton.linear_tolerance,
                                        newton.linear_max_iterations,
                                        first || newton.amg_every_iteration);
            }
          catch (const SolverControl::NoConvergence &)
            {
              return fall_back(newton.linear_max_iterations);
            }
        }
      else
        {
          if (!cache.amg || newton.amg_every_iteration)
            {
              // the old hierarchy goes before the modes it references
              cache.amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
              TrilinosWrappers::PreconditionAMG::AdditionalData data;
              data.elliptic              = true;
              data.aggregation_threshold = 1e-3;
              data.smoother_sweeps       = 2;
              Teuchos::ParameterList              list;
              std::unique_ptr<Epetra_MultiVector> ignored;
              data.set_parameters(list, ignored, matrix);
              set_rigid_body_modes(space, cloud, matrix, list, cache.modes);
              cache.amg->initialize(matrix, list);
            }
          const TrilinosWrappers::PreconditionAMG &amg = *cache.amg;
          SolverControl control(newton.linear_max_iterations,
                                newton.linear_tolerance * b.l2_norm());
          x = 0.;
          try
            {
              if (newton.linear_solver == "gmres-amg")
                {
                  // right preconditioning: the convergence test sees the
                  // true residual (with left preconditioning it would see
                  // the preconditioned one, about 1/E of it, and stop at
                  // once)
                  SolverGMRES<TrilinosWrappers::MPI::Vector> gmres(
                    control,
                    SolverGMRES<TrilinosWrappers::MPI::Vector>::AdditionalData(
                      50, /*right_preconditioning=*/true));
                  gmres.solve(matrix, x, b, amg);
                }
              else
                {
                  SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
                  cg.solve(matrix, x, b, amg);
                }
            }
          catch (const SolverControl::NoConvergence &)
            {
              return fall_back(control.last_step());
            }
          return control.last_step();
        }
    }
  } // namespace

  template <int dim>
  StepResult<dim>
    MechanicsSolver<dim>::solve_step(
      const ParticleCloud<dim>                   &cloud,
      const MeshTopology<dim>                    &topology,
      const FESpace<dim>                         &space,
      const std::vector<MaterialPointState<dim>> &old_states,
      const double                                time,
      const double                                dt,
      const std::vector<ContactElement<dim>>     &contact,
      const unsigned int                          active_set_iterations) const
  {
    return do_solve(cloud,
                    topology,
                    space,
                    old_states,
                    time,
                    dt,
                    false,
                    contact,
                    active_set_iterations);
  }

  template <int dim>
  StepResult<dim>
    MechanicsSolver<dim>::initial_state(
      const ParticleCloud<dim>                   &cloud,
      const MeshTopology<dim>                    &topology,
      const FESpace<dim>                         &space,
      const std::vector<MaterialPointState<dim>> &states,
      const double                                time,
      const std::vector<ContactElement<dim>>     &contact) const
  {
    // Bodies that start inside each other's prior gap are pushed apart
    // from t = 0: the contact forces of the initial state enter f_int.
    StepResult<dim> r =
      do_solve(cloud, topology, space, states, time, 1., true, contact, 1);
    if (!r.converged)
      throw std::runtime_error("the initial acceleration could not be "
                               "computed: " +
                               r.failure);
    return r;
  }

  namespace
  {
    /// deal.II's exception text is a page (file, line, stack trace): its
    /// "Additional information" on one line.
    std::string
      short_message(const std::string &what)
    {
      const auto  info = what.find("Additional information:");
      std::string message =
        info == std::string::npos ?
          Utilities::trim(what.substr(0, what.find('\n'))) :
          Utilities::trim(
            what.substr(info + 23, what.find("\n\n", info) - info - 23));
      for (char &c : message)
        if (c == '\n')
          c = ' ';
      return message.empty() ? std::string("unknown error") : message;
    }

    /**
     * One solve: a step (kind.initial == false) or the initial acceleration
     * M a0 = f_ext - f_int - C v0 (one linear solve with the mass matrix,
     * constrained DoFs at zero acceleration). The set-up functions build
     * what stays fixed during Newton; assemble() evaluates the
     * contributions at the iterate du; newton() iterates; results() fills
     * the StepResult.
     */
    template <int dim>
    class StepSystem
    {
    public:
      StepSystem(
        const MPI_Comm                                             comm,
        const std::vector<std::unique_ptr<Material<dim>>>         &materials,
        const std::vector<BoundaryCondition<dim>>                 &conditions,
        const std::vector<std::unique_ptr<CellContribution<dim>>> &terms,
        const NewtonParameters                                    &newton,
        const ParticleCloud<dim>                                  &cloud,
        const MeshTopology<dim>                                   &topology,
        const FESpace<dim>                                        &space,
        const std::vector<MaterialPointState<dim>>                &old_states,
        const std::vector<ContactElement<dim>>                    &contact,
        const double                                               time,
        const double                                               dt,
        const StepKind                                            &kind,
        const double                                               thickness,
        const std::function<bool()>                               &stop_check,
        SparseDirectSolver                                        *direct)
          : comm(comm)
          , materials(materials)
          , conditions(conditions)
          , terms(terms)
          , newton(newton)
          , cloud(cloud)
          , topology(topology)
          , space(space)
          , old_states(old_states)
          , contact(contact)
          , time(time)
          , dt(dt)
          , t_new(time + (kind.initial ? 0. : dt))
          , kind(kind)
          , thickness(thickness)
          , stop_check(stop_check)
          , direct(direct)
          , n_cells(space.triangulation.n_active_cells())
          , n_dofs(space.n_dofs())
      {
        AssertDimension(old_states.size(), n_cells);
      }

      void
        setup_geometry();
      void
        setup_conditions();
      void
        setup_constraints();
      void
        setup_matrix();
      void
        setup_cells();
      void
        locate_cell_entries();
      /// One cell's contributions, computed on a thread.
      struct CellWork
      {
        FullMatrix<double> matrix;
        Vector<double>     rhs;
        double             mass = 0., kinetic = 0., strain = 0., gravity = 0.;
        bool               ok = true;
        /// the failure is an UnrecoverableStepError
        bool fatal = false;
        /// the failure is an element at det F <= 0
        bool        inverted = false;
        std::string why;
      };
      void
        compute_cell(const unsigned int c,
                     const bool         with_matrix,
                     CellState<dim>    &cell,
                     CellOutput<dim>   &out,
                     CellWork          &w);
      /// the contributions of a chunk of cells (assemble)
      static constexpr unsigned int chunk = 1024;
      std::vector<CellWork>         work;
      void
        add_cell_matrix(const unsigned int        c,
                        const FullMatrix<double> &cell_matrix);
      void
        add_cell_rhs(const unsigned int c, const Vector<double> &cell_rhs);
      /// Newton; true when it converged (else result.failure says why).
      bool
        newton_iterations(const unsigned int active_set_iterations);
      void
        results();

      StepResult<dim> result;

    private:
      bool
        assemble(const bool with_matrix, std::string &why);
      /// Newton/Log iterations: where the last assembly's residual is
      /// largest on this rank's free DoFs ("; largest at a particle of
      /// body B at x: R N"; empty when no particle has a free DoF)
      std::string
        largest_residual() const;
      void
        assemble_contact(const bool with_matrix);
      void
        assemble_pressure(const bool with_matrix);
      /// The nodal force -p t A / dim of pressure facet k at the
      /// configuration x_t + u (u per DoF; none: at t) under its pressure at
      /// time t_eval; its DoFs (node-major) and the derivative dA of the
      /// facet's area vector.
      Tensor<1, dim>
        pressure_facet_force(
          const unsigned int                              k,
          const double                                    t_eval,
          const Vector<double>                           *u,
          std::array<types::global_dof_index, dim * dim> &dofs,
          std::array<Tensor<2, dim>, dim>                &dA) const;
      /// The nodal forces of all pressure facets (pressure_facet_force),
      /// added to f (all DoFs).
      void
        add_pressure_forces(const double          t_eval,
                            const Vector<double> *u,
                            Vector<double>       &f) const;
      bool
        solve_linear(std::string &why);
      void
        update_iterate();

      const MPI_Comm                                             comm;
      const std::vector<std::unique_ptr<Material<dim>>>         &materials;
      const std::vector<BoundaryCondition<dim>>                 &conditions;
      const std::vector<std::unique_ptr<CellContribution<dim>>> &terms;
      const NewtonParameters                                    &newton;
      const ParticleCloud<dim>                                  &cloud;
      const MeshTopology<dim>                                   &topology;
      const FESpace<dim>                                        &space;
      const std::vector<MaterialPointState<dim>>                &old_states;
      const std::vector<ContactElement<dim>>                    &contact;
      const double   time, dt, t_new;
      const StepKind kind;
      /// 2D: the slab's thickness (1 in 3D), m
      const double                  thickness;
      const std::function<bool()>  &stop_check;
      SparseDirectSolver           *direct;
      const unsigned int            n_cells;
      const types::global_dof_index n_dofs;

      StepSetup<dim> s;
      /// declared after s: the hierarchy goes before the matrix it was
      /// built from
      AmgCache amg;
      // the loads at the start of the step (the work of a quasi-static
      // step, StepResult::external_work_increment)
      Vector<double> loads_old;
      /// Which particles each condition selects, decided once per step and
      /// shared by the constraints, the loads and the reactions.
      std::vector<std::vector<bool>> in_set;
      /// The free-surface facets a pressure condition acts on this step,
      /// and the condition of each.
      std::vector<std::array<unsigned int, dim>> pressure_faces;
      std::vector<unsigned int>                  pressure_condition;
      /// The pressures' nodal forces at the last assembly (at the iterate,
      /// under the pressures at t + dt), and at the start of the iterate
      /// (du = 0) under the same pressures: the reference of the residual.
      Vector<double> follower, follower_start;
      /// The prescribed increments through the linear system (first
      /// iteration of a step with prescribed motion).
      AffineConstraints<double> lifting;
      bool                      has_lifting = false, use_lifting = false;
      // per cell: the law, the small-strain elasticity of each material
      // (the damping stress), the state at t with its crack-band size
      std::vector<unsigned int>            cell_material;
      std::vector<SymmetricTensor<4, dim>> elasticity;
      std::vector<MaterialPointState<dim>> old_with_size;
      std::vector<unsigned int>            component, node;

      // the iterate and what its assembly gave
      Vector<double> du, full_residual;
      /// The boundary condition whose reaction each DoF counts in (-1:
      /// not constrained).
      std::vector<int>                     reaction_owner;
      std::vector<MaterialPointState<dim>> new_states;
      std::vector<SymmetricTensor<2, dim>> strain_increment;
      double kinetic = 0., strain = 0., pe = 0., mass = 0.;
      // contact state of each contact element at the last assembly, for
      // the active-set test
      std::vector<std::uint8_t> contact_state;
      unsigned int              contact_changes = 0;
      double                    contact_energy  = 0.;
      double                    correction      = 0.;
      /// the last Newton correction (free DoFs), halved when its iterate
      /// inverts an element
      Vector<double> last_delta;
      /// the last assembly failed at an element with det F <= 0 (on any
      /// rank)
      bool inverted = false;
      /// Sum of the squares of the element force contributions to the free
      /// DoFs at the last assembly (this rank's): their magnitude before
      /// they cancel in the assembled residual.
      double force_scale = 0.;
    };

    // ---- geometry of the configuration at t (fixed during Newton) ----
    template <int dim>
    void
      StepSystem<dim>::setup_geometry()
    {
      ScopedPhase phase(result.timings.build);
      s.geometry.resize(n_cells);
      s.owned.assign(n_cells, false);
      s.cell_dofs.resize(n_cells);
      FEValues<dim> fe_values(space.mapping,
                              space.fe,
                              space.quadrature,
                              update_gradients | update_JxW_values);
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        {
          const unsigned int c = cell->active_cell_index();
          s.owned[c]           = cell->is_locally_owned();
          if (!s.owned[c])
            continue;
          s.cell_dofs[c].resize(space.fe.n_dofs_per_cell());
          cell->get_dof_indices(s.cell_dofs[c]);
          fe_values.reinit(cell);
          ElementGeometry<dim> &g = s.geometry[c];
          g.volume                = fe_values.JxW(0);
          if (!(g.volume > 0.))
            throw std::runtime_error("an element of the mesh has no volume");
          for (unsigned int i = 0; i < space.fe.n_dofs_per_cell(); ++i)
            {
              const auto ci = space.fe.system_to_component_index(i);
              if (ci.first == 0)
                g.grad[ci.second] = fe_values.shape_grad_component(i, 0, 0);
            }
          for (unsigned int k = 0; k < dim + 1; ++k)
            g.centroid += cloud.position[space.cell_particles[c][k]] /
                          static_cast<double>(dim + 1);
        }
      result.cell_owned = s.owned;
    }

    // ---- prescribed motions and loads at t + dt (and the loads at t) ----
    template <int dim>
    void
      StepSystem<dim>::setup_conditions()
    {
      s.prescribed.assign(n_dofs, false);
      reaction_owner.assign(n_dofs, -1);
      s.prescribed_value.assign(n_dofs, 0.);
      s.loads.reinit(n_dofs);
      loads_old.reinit(n_dofs);
      result.reactions.assign(conditions.size(), Tensor<1, dim>());
      in_set.resize(conditions.size());
      for (unsigned int b = 0; b < conditions.size(); ++b)
        {
          in_set[b].resize(cloud.size());
          for (unsigned int p = 0; p < cloud.size(); ++p)
            in_set[b][p] = conditions[b].selects(cloud, p);
        }
      auto in_mesh = [&](const unsigned int p) {
        return space.particle_dofs[p][0] != numbers::invalid_dof_index;
      };
      for (unsigned int b = 0; b < conditions.size(); ++b)
        {
          const auto &bc = conditions[b];
          if (bc.is_constraint())
            {
              for (unsigned int p = 0; p < cloud.size(); ++p)
                {
                  if (!in_mesh(p) || !in_set[b][p])
                    continue;
                  for (unsigned int d = 0; d < dim; ++d)
                    if (bc.components[d])
                      {
                        const auto dof    = space.particle_dofs[p][d];
                        double     target = 0.;
                        if (bc.type == ConditionType::displacement)
                          target =
                            bc.value_at(t_new)[d] - cloud.displacement[p][d];
                        else if (bc.type == ConditionType::velocity)
                          // trapezoidal: exact for the linear ramp
                          target =
                            0.5 * dt *
                            (bc.value_at(time)[d] + bc.value_at(t_new)[d]);
                        else if (bc.type == ConditionType::rigid_motion)
                          // from the current position, so that the closed
                          // form motion is followed without drift
                          target = bc.rigid_motion_position(cloud.position[p],
                                                            time,
                                                            t_new)[d] -
                                   cloud.position[p][d];
                        if (kind.initial)
                          target = 0.; // prescribed acceleration: zero
                        s.prescribed[dof]       = true;
                        s.prescribed_value[dof] = target;
                        // the condition whose value the DoF takes (the
                        // last that constrains it) owns its reaction
                        reaction_owner[dof] = b;
                      }
                }
            }
          else if (bc.type == ConditionType::point_load)
            {
              std::vector<unsigned int> selected;
              for (unsigned int p = 0; p < cloud.size(); ++p)
                if (in_mesh(p) && in_set[b][p])
                  selected.push_back(p);
              if (selected.empty())
                continue;
              const double         n     = selected.size();
              const Tensor<1, dim> f     = bc.value_at(t_new) / n;
              const Tensor<1, dim> f_old = bc.value_at(time) / n;
              for (const unsigned int p : selected)
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    s.loads[space.particle_dofs[p][d]] += f[d];
                    loads_old[space.particle_dofs[p][d]] += f_old[d];
                  }
            }
          else if (bc.type == ConditionType::pressure)
            {
              for (const auto &face : topology.boundary_faces)
                if (std::all_of(face.begin(),
                                face.end(),
                                [&](const unsigned int p) {
                                  return in_set[b][p];
                                }))
                  {
                    pressure_faces.push_back(face);
                    pressure_condition.push_back(b);
                  }
            }
          else if (bc.type == ConditionType::traction)
            {
              const Tensor<1, dim> t     = bc.value_at(t_new);
              const Tensor<1, dim> t_old = bc.value_at(time);
              for (const auto &face : topology.boundary_faces)
                {
                  bool                        all = true;
                  std::array<Point<dim>, dim> x;
                  for (unsigned int k = 0; k < dim; ++k)
                    {
                      all  = all && in_set[b][face[k]];
                      x[k] = cloud.position[face[k]];
                    }
                  if (!all)
                    continue;
                  // P1: a constant traction gives each node 1/dim of it.
                  const double share = thickness * face_measure<dim>(x) / dim;
                  for (unsigned int k = 0; k < dim; ++k)
                    for (unsigned int d = 0; d < dim; ++d)
                      {
                        const auto dof = space.particle_dofs[face[k]][d];
                        s.loads[dof] += share * t[d];
                        loads_old[dof] += share * t_old[d];
                      }
                }
            }
        }
      // the pressures at t on the configuration at t (the work of the
      // step), and at t + dt on it (the scale of the external forces)
      follower.reinit(n_dofs);
      follower_start.reinit(n_dofs);
      add_pressure_forces(time, nullptr, loads_old);
      add_pressure_forces(t_new, nullptr, follower_start);
    }

    template <int dim>
    void
      StepSystem<dim>::add_pressure_forces(const double          t_eval,
                                           const Vector<double> *u,
                                           Vector<double>       &f) const
    {
      std::array<types::global_dof_index, dim * dim> dofs;
      std::array<Tensor<2, dim>, dim>                dA;
      for (unsigned int k = 0; k < pressure_faces.size(); ++k)
        {
          const Tensor<1, dim> force =
            pressure_facet_force(k, t_eval, u, dofs, dA);
          for (unsigned int i = 0; i < dim * dim; ++i)
            f[dofs[i]] += force[i % dim];
        }
    }

    template <int dim>
    Tensor<1, dim>
      StepSystem<dim>::pressure_facet_force(
        const unsigned int                              k,
        const double                                    t_eval,
        const Vector<double>                           *u,
        std::array<types::global_dof_index, dim * dim> &dofs,
        std::array<Tensor<2, dim>, dim>                &dA) const
    {
      const auto                 &face = pressure_faces[k];
      std::array<Point<dim>, dim> y;
      for (unsigned int m = 0; m < dim; ++m)
        {
          y[m] = cloud.position[face[m]];
          for (unsigned int a = 0; a < dim; ++a)
            {
              dofs[m * dim + a] = space.particle_dofs[face[m]][a];
              if (u != nullptr)
                y[m][a] += (*u)[dofs[m * dim + a]];
            }
        }
      const double p = conditions[pressure_condition[k]].pressure_at(t_eval);
      return (-p * thickness / dim) * simplex::facet_area_vector<dim>(y, dA);
    }

    template <int dim>
    void
      StepSystem<dim>::setup_constraints()
    {
      IndexSet all(n_dofs);
      all.add_range(0, n_dofs);
      s.constraints.clear();
      s.constraints.reinit(all);
      for (types::global_dof_index i = 0; i < n_dofs; ++i)
        if (s.prescribed[i])
          s.constraints.add_line(i);
      s.constraints.close();
      // The first Newton iteration of a step with prescribed motion starts
      // from du = 0 and imposes the prescribed increments through the
      // linear system (inhomogeneous constraints): the predictor spreads
      // them over the body with the tangent of the state at t. Starting
      // from du = the prescribed values instead strains only the elements
      // at the constrained particles, which drives a softening law far past
      // its peak in the first iterate (a singular tangent there).
      for (types::global_dof_index i = 0; i < n_dofs; ++i)
        if (s.prescribed[i] && s.prescribed_value[i] != 0.)
          has_lifting = true;
      has_lifting = has_lifting && !kind.initial;
      if (has_lifting)
        {
          lifting.reinit(all);
          for (types::global_dof_index i = 0; i < n_dofs; ++i)
            if (s.prescribed[i])
              {
                lifting.add_line(i);
                lifting.set_inhomogeneity(i, s.prescribed_value[i]);
              }
          lifting.close();
        }
      // the first iterate of the displacement increment, replicated
      du.reinit(n_dofs);
      if (!has_lifting)
        for (types::global_dof_index i = 0; i < n_dofs; ++i)
          if (s.prescribed[i])
            du[i] = s.prescribed_value[i];
      use_lifting = has_lifting;
    }

    // ---- linear algebra ----
    template <int dim>
    void
      StepSystem<dim>::setup_matrix()
    {
      ScopedPhase            phase(result.timings.build);
      DynamicSparsityPattern dsp(space.locally_relevant_dofs);
      // What AffineConstraints::add_entries_local_to_global(cell DoFs, dsp,
      // false) adds over the owned cells, for constraints that only fix
      // DoFs (the prescribed ones): a free DoF is coupled with each free
      // DoF of the particles it shares an owned cell with, a prescribed DoF
      // with itself. Built per particle from the cells' unique edges, a
      // sorted row at a time (the per-cell insertion was 0.25 s a step at
      // 162k DoFs).
      {
        std::vector<std::array<unsigned int, dim + 1>> owned_cells;
        for (unsigned int c = 0; c < n_cells; ++c)
          if (s.owned[c])
            owned_cells.push_back(space.cell_particles[c]);
        const std::vector<std::pair<unsigned int, unsigned int>> edges =
          unique_edges<dim>(owned_cells);
        const unsigned int  n_particles = space.particle_dofs.size();
        const NodeAdjacency adjacency(edges, n_particles);
        std::vector<bool>   in_owned_cell(n_particles, false);
        for (const auto &cell : owned_cells)
          for (const unsigned int p : cell)
            in_owned_cell[p] = true;
        std::vector<types::global_dof_index> columns;
        for (unsigned int p = 0; p < n_particles; ++p)
          {
            if (!in_owned_cell[p])
              continue;
            columns.clear();
            const auto add_free = [&](const unsigned int q) {
              for (unsigned int b = 0; b < dim; ++b)
                if (!s.prescribed[space.particle_dofs[q][b]])
                  columns.push_back(space.particle_dofs[q][b]);
            };
            add_free(p);
            for (unsigned int k = adjacency.start[p];
                 k < adjacency.start[p + 1];
                 ++k)
              add_free(adjacency.neighbour[k]);
            std::sort(columns.begin(), columns.end());
            for (unsigned int a = 0; a < dim; ++a)
              {
                const auto row = space.particle_dofs[p][a];
                if (s.prescribed[row])
                  dsp.add(row, row);
                else
                  dsp.add_entries(row, columns.begin(), columns.end(), true);
              }
          }
      }
      // Contact elements couple particles that share no body element. Each
      // rank assembles the rows it owns of every contact element (all ranks
      // hold all of them), so only owned rows get entries here.
      for (const auto &e : contact)
        for (const unsigned int p : e.nodes)
          for (unsigned int a = 0; a < dim; ++a)
            {
              const auto row = space.particle_dofs[p][a];
              if (!space.locally_owned_dofs.is_element(row) ||
                  s.prescribed[row])
                continue;
              for (const unsigned int q : e.nodes)
                for (unsigned int b = 0; b < dim; ++b)
                  if (!s.prescribed[space.particle_dofs[q][b]])
                    dsp.add(row, space.particle_dofs[q][b]);
            }
      // a pressure facet couples its nodes (a facet of a dropped sliver
      // at the surface belongs to no body element)
      for (const auto &face : pressure_faces)
        for (const unsigned int p : face)
          for (unsigned int a = 0; a < dim; ++a)
            {
              const auto row = space.particle_dofs[p][a];
              if (!space.locally_owned_dofs.is_element(row) ||
                  s.prescribed[row])
                continue;
              for (const unsigned int q : face)
                for (unsigned int b = 0; b < dim; ++b)
                  if (!s.prescribed[space.particle_dofs[q][b]])
                    dsp.add(row, space.particle_dofs[q][b]);
            }
      SparsityTools::distribute_sparsity_pattern(dsp,
                                                 space.locally_owned_dofs,
                                                 comm,
                                                 space.locally_relevant_dofs);
      s.matrix.reinit(space.locally_owned_dofs,
                      space.locally_owned_dofs,
                      dsp,
                      comm);
      s.rhs.reinit(space.locally_owned_dofs, comm);
      s.solution.reinit(space.locally_owned_dofs, comm);
      locate_cell_entries();
    }

    // The position of every entry of every owned cell's matrix in the
    // matrix's value array, found once per step: the assembly then adds
    // an element matrix without a search per entry (the index lookups of
    // Epetra's SumIntoGlobalValues were half of the assembly). Timed as
    // part of setup_matrix, its caller.
    template <int dim>
    void
      StepSystem<dim>::locate_cell_entries()
    {
      const Epetra_CrsMatrix &M       = s.matrix.trilinos_matrix();
      int                    *offsets = nullptr, *columns = nullptr;
      if (M.ExtractCrsDataPointers(offsets, columns, s.values) != 0)
        {
          s.values = nullptr; // the deal.II path
          return;
        }
      s.row_start                = offsets;
      const unsigned int n_local = space.fe.n_dofs_per_cell();
      // Epetra sorts the columns of a row when it fills the matrix
      // (checked: a binary search needs it)
      bool sorted = true;
      for (int r = 0; r < M.NumMyRows() && sorted; ++r)
        sorted = std::is_sorted(columns + offsets[r], columns + offsets[r + 1]);
      s.entry_cell.assign(n_cells, numbers::invalid_unsigned_int);
      unsigned int n_owned = 0;
      for (unsigned int c = 0; c < n_cells; ++c)
        if (s.owned[c])
          s.entry_cell[c] = n_owned++;
      s.entry.assign(std::size_t(n_owned) * n_local * n_local, dropped_entry);
      s.entry_row.assign(std::size_t(n_owned) * n_local, -1);
      // The local row and column of each DoF, looked up in Epetra's maps
      // once, before the threads (and not once per cell the DoF is in).
      std::vector<int> local_row(n_dofs, -1), local_col(n_dofs, -1);
      for (const auto dof : space.locally_relevant_dofs)
        {
          local_row[dof] = M.LRID(static_cast<int>(dof));
          local_col[dof] = M.LCID(static_cast<int>(dof));
        }
      // Each cell's entries are its own: the cells are located on the
      // threads. A node's DoFs are consecutive columns of a row, so an
      // entry is first looked for right after the one found before it.
      std::atomic<bool> missing{false}, too_long{false};
      parallel::apply_to_subranges(
        0u,
        n_cells,
        [&](const unsigned int first, const unsigned int last) {
          std::vector<int> local_column(n_local);
          for (unsigned int c = first; c < last; ++c)
            {
              if (!s.owned[c])
                continue;
              const auto &dofs = s.cell_dofs[c];
              for (unsigned int j = 0; j < n_local; ++j)
                local_column[j] = local_col[dofs[j]];
              std::uint16_t *e =
                &s.entry[std::size_t(s.entry_cell[c]) * n_local * n_local];
              for (unsigned int i = 0; i < n_local; ++i)
                {
                  const int row = local_row[dofs[i]];
                  s.entry_row[std::size_t(s.entry_cell[c]) * n_local + i] = row;
                  const int *begin = nullptr, *end = nullptr;
                  if (row >= 0)
                    {
                      begin = columns + offsets[row];
                      end   = columns + offsets[row + 1];
                    }
                  const int *last_found = nullptr;
                  for (unsigned int j = 0; j < n_local; ++j)
                    {
                      std::uint16_t &where = e[i * n_local + j];
                      // a constrained row keeps its diagonal only
                      if (s.prescribed[dofs[i]] ? i != j :
                                                  s.prescribed[dofs[j]])
                        continue;
                      if (row < 0)
                        {
                          where = remote_entry;
                          continue;
                        }
                      const int *it;
                      if (last_found != nullptr && last_found + 1 < end &&
                          last_found[1] == local_column[j])
                        it = last_found + 1;
                      else
                        it = sorted ?
                               std::lower_bound(begin, end, local_column[j]) :
                               std::find(begin, end, local_column[j]);
                      if (it == end || *it != local_column[j])
                        {
                          missing = true;
                          return;
                        }
                      if (it - begin >= remote_entry)
                        {
                          too_long = true;
                          return;
                        }
                      where      = static_cast<std::uint16_t>(it - begin);
                      last_found = it;
                    }
                }
            }
        },
        64);
      if (missing)
        throw std::logic_error("an element's entry is not in the sparsity "
                               "pattern");
      if (too_long) // the deal.II path
        {
          s.values = nullptr;
          s.entry.clear();
        }
    }

    /// Adds an owned cell's right-hand side as AffineConstraints::
    /// distribute_local_to_global does for homogeneous constraints (the
    /// constrained entries dropped), at the rows found once per step.
    template <int dim>
    void
      StepSystem<dim>::add_cell_rhs(const unsigned int    c,
                                    const Vector<double> &cell_rhs)
    {
      const auto        &dofs    = s.cell_dofs[c];
      const unsigned int n_local = dofs.size();
      const int *row = &s.entry_row[std::size_t(s.entry_cell[c]) * n_local];
      double    *rhs = s.rhs.trilinos_vector()[0];
      for (unsigned int i = 0; i < n_local; ++i)
        {
          if (s.prescribed[dofs[i]])
            continue;
          if (row[i] >= 0)
            rhs[row[i]] += cell_rhs(i);
          else
            {
              const types::global_dof_index dof   = dofs[i];
              const double                  value = cell_rhs(i);
              s.rhs.add(1, &dof, &value);
            }
        }
    }

    /// Adds an owned cell's matrix as AffineConstraints::
    /// distribute_local_to_global does for homogeneous constraints: the
    /// constrained rows and columns dropped, a constrained DoF's diagonal
    /// given |its local diagonal| (the average |diagonal| of the cell when
    /// that is 0). The same sums in the same order: the same matrix to the
    /// last bit.
    template <int dim>
    void
      StepSystem<dim>::add_cell_matrix(const unsigned int        c,
                                       const FullMatrix<double> &cell_matrix)
    {
      const auto          &dofs    = s.cell_dofs[c];
      const unsigned int   n_local = dofs.size();
      const std::uint16_t *e =
        &s.entry[std::size_t(s.entry_cell[c]) * n_local * n_local];
      const int *row     = &s.entry_row[std::size_t(s.entry_cell[c]) * n_local];
      double     average = 0.;
      for (unsigned int i = 0; i < n_local; ++i)
        average += std::abs(cell_matrix(i, i));
      average /= n_local;
      for (unsigned int i = 0; i < n_local; ++i)
        {
          double *row_values =
            row[i] >= 0 ? s.values + s.row_start[row[i]] : nullptr;
          for (unsigned int j = 0; j < n_local; ++j)
            {
              const std::uint16_t where = e[i * n_local + j];
              if (where == dropped_entry)
                continue;
              double value = cell_matrix(i, j);
              if (s.prescribed[dofs[i]])
                value =
                  std::abs(value) != 0. ? std::abs(value) : average; // i == j
              if (where == remote_entry)
                s.matrix.add(dofs[i], dofs[j], value);
              else
                row_values[where] += value;
            }
        }
    }

    template <int dim>
    void
      StepSystem<dim>::setup_cells()
    {
      for (const auto &material : materials)
        elasticity.push_back(material->elasticity_tensor());
      // The law of each cell: the material most of its particles carry (a
      // body can hold two, by region); a tie takes the lower index, the
      // body's main Material.
      constexpr unsigned int n_nodes = dim + 1;
      cell_material.resize(n_cells);
      old_with_size = old_states;
      // the nodes of this step's contact elements (the contact surface)
      std::vector<bool> in_contact(cloud.size(), false);
      for (const auto &e : contact)
        for (const unsigned int p : e.nodes)
          in_contact[p] = true;
      for (unsigned int c = 0; c < n_cells; ++c)
        {
          std::array<unsigned int, n_nodes> ids;
          for (unsigned int k = 0; k < n_nodes; ++k)
            ids[k] = cloud.material[space.cell_particles[c][k]];
          std::sort(ids.begin(), ids.end());
          unsigned int best = ids[0], best_count = 0;
          for (unsigned int k = 0; k < n_nodes;)
            {
              unsigned int n = 1;
              while (k + n < n_nodes && ids[k + n] == ids[k])
                ++n;
              if (n > best_count)
                best = ids[k], best_count = n;
              k += n;
            }
          AssertThrow(best < materials.size(),
                      ExcMessage("particle material index out of range"));
          cell_material[c] = best;
          // crack band of the element's reference volume: the current one
          // grows as a crack opens (less dissipation, measured)
          if (s.owned[c])
            {
              old_with_size[c].element_size = characteristic_length(
                dim,
                s.geometry[c].volume /
                  std::abs(determinant(old_states[c].deformation_gradient)));
              // §4.3: an element of a body with an elastic contact layer
              // that touches this step's contact surface keeps its damage
              for (const unsigned int p : space.cell_particles[c])
                if (in_contact[p] &&
                    cloud.has_flag(p, ParticleFlags::elastic_layer))
                  old_with_size[c].freeze_damage = true;
            }
        }
      for (unsigned int i = 0; i < space.fe.n_dofs_per_cell(); ++i)
        {
          const auto ci = space.fe.system_to_component_index(i);
          component.push_back(ci.first);
          node.push_back(ci.second);
        }
      new_states.resize(n_cells);
      strain_increment.resize(n_cells);
      work.resize(std::min(chunk, n_cells));
      for (auto &w : work)
        {
          w.matrix.reinit(space.fe.n_dofs_per_cell(),
                          space.fe.n_dofs_per_cell());
          w.rhs.reinit(space.fe.n_dofs_per_cell());
        }
      full_residual.reinit(n_dofs);
      contact_state.assign(contact.size(), 255u);
    }

    /*
     * Assemble the residual R = f_int + f_inertia + f_damping - f_ext at
     * the iterate du, and (if with_matrix) the tangent dR/d(du): the cell
     * contributions, then the contact elements, then the loads. rhs = -R
     * on the free DoFs. Returns false when an element fails (on any rank).
     */
    template <int dim>
    bool
      StepSystem<dim>::assemble(const bool with_matrix, std::string &why)
    {
      ScopedPhase phase(result.timings.build);
      inverted = false;
      if (with_matrix)
        s.matrix = 0.;
      s.rhs         = 0.;
      full_residual = 0.;
      force_scale   = 0.;
      kinetic = strain = pe = mass = 0.;
      const unsigned int n_local   = dim * (dim + 1);
      bool               ok        = true;
      bool               fatal     = false;
      bool               flipped   = false;
      std::string        local_why;
      // Cells in chunks: the element contributions of a chunk are
      // computed on the threads (Threads), then added in cell order on
      // this one, so that every sum is the one of a serial run to the last
      // bit whatever the number of threads.
      for (unsigned int first = 0; first < n_cells && ok; first += chunk)
        {
          const unsigned int last = std::min(first + chunk, n_cells);
          parallel::apply_to_subranges(
            first,
            last,
            [&](const unsigned int begin, const unsigned int end) {
              CellState<dim> cell;
              cell.component = &component;
              cell.node      = &node;
              CellOutput<dim> out;
              for (unsigned int c = begin; c < end; ++c)
                if (s.owned[c])
                  compute_cell(c, with_matrix, cell, out, work[c - first]);
            },
            16);
          for (unsigned int c = first; c < last; ++c)
            {
              if (!s.owned[c])
                continue;
              CellWork   &w    = work[c - first];
              const auto &dofs = s.cell_dofs[c];
              if (!w.ok)
                {
                  ok        = false;
                  fatal     = w.fatal;
                  flipped   = w.inverted;
                  local_why = w.why;
                  break;
                }
              for (unsigned int i = 0; i < n_local; ++i)
                {
                  full_residual[dofs[i]] -= w.rhs(i);
                  if (!s.prescribed[dofs[i]])
                    force_scale += w.rhs(i) * w.rhs(i);
                }
              mass += w.mass;
              kinetic += w.kinetic;
              strain += w.strain;
              pe += w.gravity;
              if (with_matrix && use_lifting)
                lifting.distribute_local_to_global(
                  w.matrix,
                  w.rhs,
                  dofs,
                  s.matrix,
                  s.rhs,
                  /*use_inhomogeneities_for_rhs=*/true);
              else if (with_matrix && s.values != nullptr)
                {
                  add_cell_rhs(c, w.rhs);
                  add_cell_matrix(c, w.matrix);
                }
              else if (with_matrix)
                s.constraints.distribute_local_to_global(
                  w.matrix, w.rhs, dofs, s.matrix, s.rhs);
              else
                s.constraints.distribute_local_to_global(w.rhs, dofs, s.rhs);
            }
        }
      contact_changes = 0;
      contact_energy  = 0.;
      if (ok)
        assemble_contact(with_matrix);
      if (ok)
        assemble_pressure(with_matrix);
      // point loads and tractions, added once (by the owner of the DoF)
      if (ok)
        for (const auto dof : space.locally_owned_dofs)
          if (s.loads[dof] != 0.)
            {
              if (!s.prescribed[dof])
                s.rhs[dof] += s.loads[dof];
              full_residual[dof] -= s.loads[dof];
            }
      if (Utilities::MPI::min(ok ? 1 : 0, comm) != 1)
        {
          why =
            local_why.empty() ? "an element failed on another rank" : local_why;
          result.cut_cannot_help =
            Utilities::MPI::max(fatal ? 1 : 0, comm) != 0;
          inverted = Utilities::MPI::max(flipped ? 1 : 0, comm) != 0;
          return false;
        }
      if (with_matrix)
        s.matrix.compress(VectorOperation::add);
      s.rhs.compress(VectorOperation::add);
      return true;
    }

    template <int dim>
    std::string
      StepSystem<dim>::largest_residual() const
    {
      double       largest = 0.;
      unsigned int where   = numbers::invalid_unsigned_int;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          if (space.particle_dofs[p][0] == numbers::invalid_dof_index)
            continue;
          double r2 = 0.;
          for (const auto i : space.particle_dofs[p])
            if (space.locally_owned_dofs.is_element(i) && !s.prescribed[i])
              r2 += s.rhs[i] * s.rhs[i];
          if (r2 > largest)
            {
              largest = r2;
              where   = p;
            }
        }
      if (where == numbers::invalid_unsigned_int)
        return "";
      std::ostringstream text;
      text << std::setprecision(3) << "; largest at a particle of body "
           << cloud.body[where] + 1 << " at " << cloud.position[where] << ": "
           << std::sqrt(largest) << " N";
      return text.str();
    }

    /// The contributions of owned cell c at the iterate (on a thread):
    /// rhs = -residual, the matrix, the energies, the new state.
    template <int dim>
    void
      StepSystem<dim>::compute_cell(const unsigned int c,
                                    const bool         with_matrix,
                                    CellState<dim>    &cell,
                                    CellOutput<dim>   &out,
                                    CellWork          &w)
    {
      constexpr unsigned int      n_nodes = dim + 1;
      const unsigned int          n_local = dim * n_nodes;
      const ElementGeometry<dim> &g       = s.geometry[c];
      const auto                 &dofs    = s.cell_dofs[c];
      w.ok                                = true;
      w.fatal                             = false;
      w.inverted                          = false;
      cell.grad                           = g.grad;
      cell.volume                         = g.volume * thickness;
      cell.centroid                       = g.centroid;
      cell.material                       = materials[cell_material[c]].get();
      cell.elasticity                     = &elasticity[cell_material[c]];
      cell.old_state                      = &old_with_size[c];
      cell.density = cell.material->properties().density /
                     determinant(old_states[c].deformation_gradient);
      // nodal kinematics in local vertex order
      for (unsigned int i = 0; i < n_local; ++i)
        cell.u[node[i]][component[i]] = du[dofs[i]];
      for (unsigned int k = 0; k < n_nodes; ++k)
        {
          const unsigned int p = space.cell_particles[c][k];
          cell.v_old[k]        = cloud.velocity[p];
          cell.a_old[k]        = cloud.acceleration[p];
          if (kind.initial)
            {
              cell.v_new[k] = cell.v_old[k];
              cell.a_new[k] = Tensor<1, dim>();
            }
          else
            {
              const Newmark &nm = kind.newmark;
              cell.a_new[k] =
                nm.acceleration(cell.u[k], cell.v_old[k], cell.a_old[k]);
              cell.v_new[k] =
                nm.velocity(cell.v_old[k], cell.a_old[k], cell.a_new[k]);
            }
        }
      Tensor<2, dim> grad_du, grad_v;
      for (unsigned int k = 0; k < n_nodes; ++k)
        {
          grad_du += outer_product(cell.u[k], g.grad[k]);
          grad_v += outer_product(cell.v_new[k], g.grad[k]);
        }
      cell.F      = Tensor<2, dim>(unit_symmetric_tensor<dim>()) + grad_du;
      cell.grad_v = grad_v;
      // the digits of a small step strain (MaterialPointState)
      old_with_size[c].step_gradient     = grad_du;
      old_with_size[c].has_step_gradient = true;
      if (!(determinant(cell.F) > 0.))
        {
          // say where: a user finds the body and the place in the VTU
          std::ostringstream where;
          where << std::setprecision(4) << "an element of body "
                << cloud.body[space.cell_particles[c][0]] + 1
                << " inverted (det F <= 0) at (";
          for (unsigned int d = 0; d < dim; ++d)
            where << (d > 0 ? ", " : "") << g.centroid[d];
          where << ")";
          w.ok       = false;
          w.inverted = true;
          w.why      = where.str();
          return;
        }
      out.residual.assign(n_local, 0.);
      w.matrix           = 0.;
      out.matrix         = with_matrix ? &w.matrix : nullptr;
      out.kinetic_energy = out.strain_energy = out.gravity_energy = 0.;
      try
        {
          for (const auto &term : terms)
            term->add(cell, kind, out);
        }
      catch (const UnrecoverableStepError &e)
        {
          w.ok    = false;
          w.fatal = true;
          w.why   = e.what();
          return;
        }
      catch (const std::exception &e)
        {
          w.ok  = false;
          w.why = e.what();
          return;
        }
      new_states[c]       = out.new_state;
      strain_increment[c] = symmetrize(grad_du);
      for (unsigned int i = 0; i < n_local; ++i)
        w.rhs(i) = -out.residual[i];
      w.mass    = cell.density * cell.volume;
      w.kinetic = out.kinetic_energy;
      w.strain  = out.strain_energy;
      w.gravity = out.gravity_energy;
    }

    // contact elements (§3.2): every rank evaluates all of them (the
    // increments are replicated) and adds the rows it owns
    template <int dim>
    void
      StepSystem<dim>::assemble_contact(const bool with_matrix)
    {
      for (unsigned int c = 0; c < contact.size(); ++c)
        {
          const ContactElement<dim>                          &e = contact[c];
          std::array<Tensor<1, dim>, dim + 1>                 u;
          std::array<types::global_dof_index, dim *(dim + 1)> dofs;
          for (unsigned int k = 0; k <= dim; ++k)
            for (unsigned int a = 0; a < dim; ++a)
              {
                dofs[k * dim + a] = space.particle_dofs[e.nodes[k]][a];
                u[k][a]           = du[dofs[k * dim + a]];
              }
          const ContactResponse<dim> r =
            Contact<dim>::evaluate(e, u, with_matrix, kind.initial ? 0. : dt);
          const std::uint8_t state =
            r.pressure > 0. ? r.status : ContactStatus::open;
          if (state != contact_state[c])
            ++contact_changes;
          contact_state[c] = state;
          if (r.pressure <= 0.)
            continue;
          contact_energy += r.energy;
          for (unsigned int i = 0; i < dim * (dim + 1); ++i)
            {
              const auto row = dofs[i];
              if (!space.locally_owned_dofs.is_element(row))
                continue;
              const double R = r.force[i / dim][i % dim];
              // a constrained particle's contact force is part of what its
              // constraint exerts (the reaction), not of the system
              full_residual[row] += R;
              if (s.prescribed[row])
                continue;
              s.rhs[row] -= R;
              // (the initial state solves with the mass matrix alone)
              if (with_matrix && !kind.initial)
                for (unsigned int j = 0; j < dim * (dim + 1); ++j)
                  if (!s.prescribed[dofs[j]] && r.tangent[i][j] != 0.)
                    s.matrix.add(row, dofs[j], r.tangent[i][j]);
            }
        }
    }

    // pressure facets (follower loads): every rank evaluates all of them at
    // the iterate and adds the rows it owns; R = -f_p, so the tangent is
    // dR/du = (p / dim) dA/du (not symmetric)
    template <int dim>
    void
      StepSystem<dim>::assemble_pressure(const bool with_matrix)
    {
      follower = 0.;
      std::array<types::global_dof_index, dim * dim> dofs;
      std::array<Tensor<2, dim>, dim>                dA;
      for (unsigned int k = 0; k < pressure_faces.size(); ++k)
        {
          const Tensor<1, dim> force =
            pressure_facet_force(k, t_new, &du, dofs, dA);
          // dR/du = -df/du = (p t / dim) dA/du
          const double stiffness =
            conditions[pressure_condition[k]].pressure_at(t_new) * thickness /
            dim;
          for (unsigned int i = 0; i < dim * dim; ++i)
            {
              const auto row = dofs[i];
              follower[row] += force[i % dim];
              if (!space.locally_owned_dofs.is_element(row))
                continue;
              full_residual[row] -= force[i % dim];
              if (s.prescribed[row])
                continue;
              s.rhs[row] += force[i % dim];
              if (with_matrix && !kind.initial)
                for (unsigned int j = 0; j < dim * dim; ++j)
                  if (!s.prescribed[dofs[j]])
                    s.matrix.add(row,
                                 dofs[j],
                                 stiffness * dA[j / dim][i % dim][j % dim]);
            }
        }
    }

    /// The linear solve of one Newton iteration. A failure may be reported
    /// on some ranks only (the distributed direct solver): every rank
    /// leaves the iteration together.
    template <int dim>
    bool
      StepSystem<dim>::solve_linear(std::string &why)
    {
      ScopedPhase phase(result.timings.solve);
      std::string solver_failure;
      try
        {
          result.linear_iterations +=
            solve_linear_system(newton,
                                result.linear_fallbacks,
                                space,
                                cloud,
                                direct,
                                amg,
                                s.matrix,
                                s.solution,
                                s.rhs);
        }
      catch (const std::exception &e)
        {
          solver_failure = short_message(e.what());
        }
      if (Utilities::MPI::max(solver_failure.empty() ? 0 : 1, comm) != 0)
        {
          why = "the linear solver failed (" +
                (solver_failure.empty() ? std::string("on another rank") :
                                          solver_failure) +
                "); a singular tangent, e.g. of a fully softened "
                "element, is one cause";
          return false;
        }
      return true;
    }

    /// du += the solution of the linear system, replicated on every rank.
    template <int dim>
    void
      StepSystem<dim>::update_iterate()
    {
      if (use_lifting)
        lifting.distribute(s.solution);
      else
        s.constraints.distribute(s.solution);
      Vector<double> delta(n_dofs);
      for (const auto dof : space.locally_owned_dofs)
        delta[dof] = s.solution[dof];
      Utilities::MPI::sum(delta, comm, delta);
      for (types::global_dof_index i = 0; i < n_dofs; ++i)
        if (s.prescribed[i])
          delta[i] = use_lifting ? s.prescribed_value[i] : 0.;
      use_lifting = false;
      correction  = delta.l2_norm();
      du += delta;
      last_delta.swap(delta);
    }

    template <int dim>
    bool
      StepSystem<dim>::newton_iterations(
        const unsigned int active_set_iterations)
    {
      // Reference for the relative residual: the external forces (gravity
      // + loads on the free DoFs; gravity is in the residual at du = 0 for
      // a body at rest, so the first residual covers it too).
      double local = 0.;
      for (const auto dof : space.locally_owned_dofs)
        if (!s.prescribed[dof])
          local += (s.loads[dof] + follower_start[dof]) *
                   (s.loads[dof] + follower_start[dof]);
      const double external_norm = std::sqrt(Utilities::MPI::sum(local, comm));

      std::string  why;
      double       reference = 0., floor = 0.;
      bool         converged = false;
      unsigned int it        = 0;
      unsigned int halvings  = 0;
      auto         log       = [&](const std::string &line) {
        if (newton.log_iterations && !kind.initial)
          result.newton_log.push_back("  newton " + std::to_string(it) + ": " +
                                      line);
      };
      for (; it <= newton.max_iterations; ++it)
        {
          if (!kind.initial && stop_check && stop_check())
            {
              result.abandoned = true;
              why              = "abandoned at a stop signal";
              break;
            }
          if (!assemble(/*with_matrix=*/true, why))
            {
              // An overshoot: the correction took an element through det
              // F = 0. Halve it (the free DoFs: the prescribed motion stays)
              // and assemble the iterate again.
              if (inverted && it > 0 && halvings < newton.max_halvings)
                {
                  for (types::global_dof_index i = 0; i < n_dofs; ++i)
                    if (!s.prescribed[i])
                      {
                        last_delta[i] *= 0.5;
                        du[i] -= last_delta[i];
                      }
                  correction = last_delta.l2_norm();
                  ++halvings;
                  ++result.newton_halvings;
                  log(why + "; the correction halved");
                  why.clear();
                  --it; // the same iteration, at the halved iterate
                  continue;
                }
              log(why);
              break;
            }
          const double residual = s.rhs.l2_norm();
          if (!std::isfinite(residual))
            {
              why = "the residual is not finite";
              break;
            }
          if (it == 0)
            reference = std::max(residual, external_norm);
          const double tol = newton.residual_tolerance * reference;
          if (newton.log_iterations)
            {
              std::ostringstream line;
              line << std::setprecision(3) << "residual " << residual
                   << " (tolerance " << tol << ")";
              if (it > 0)
                line << ", last correction "
                     << correction / std::max(du.l2_norm(), 1e-300)
                     << " of the step's displacement";
              line << ", " << contact_changes << " contact changes, "
                   << result.linear_iterations << " Krylov iterations so far";
              line << largest_residual();
              log(line.str());
            }
          // The residual cannot fall below the round-off of summing the
          // element forces: about eps times their magnitude (times a
          // margin for the sum over the elements of a node and the linear
          // solve). A body at rest, a stiff body under a small load or a
          // fine mesh reach it before the relative tolerance.
          floor = round_off_margin * std::numeric_limits<double>::epsilon() *
                  std::sqrt(Utilities::MPI::sum(force_scale, comm));
          if (contact_changes > 0 && it > 0)
            ++result.active_set_iterations;
          // Box 4 step 5h: the contact active set must be stable, unless
          // it has kept changing for the allowed number of iterations.
          const bool active_set_ok =
            contact_changes == 0 || it == 0 ||
            result.active_set_iterations >= active_set_iterations;
          // a correction at machine precision: nothing left to gain
          const bool correction_at_round_off =
            it > 0 && correction <= round_off_margin *
                                      std::numeric_limits<double>::epsilon() *
                                      du.l2_norm();
          if (!kind.initial &&
              (residual <= std::max(tol, floor) || correction_at_round_off) &&
              active_set_ok)
            {
              result.active_set_changes  = (it == 0) ? 0 : contact_changes;
              result.active_set_unstable = (it > 0 && contact_changes > 0);
              if (it == 0 || residual <= std::max(1e-3 * tol, floor) ||
                  correction_at_round_off ||
                  correction <= newton.displacement_tolerance * du.l2_norm())
                {
                  converged = true;
                  break;
                }
            }
          if (it == newton.max_iterations)
            {
              std::ostringstream message;
              message << std::setprecision(3) << "Newton did not converge in "
                      << newton.max_iterations << " iterations: the residual "
                      << residual << " is "
                      << residual / std::max(std::max(tol, floor), 1e-300)
                      << " times its tolerance " << std::max(tol, floor) << " ("
                      << (floor > tol ? "the round-off floor; relative "
                                        "tolerance " :
                                        "relative tolerance x reference; "
                                        "round-off floor ")
                      << (floor > tol ? tol : floor)
                      << "), the last correction "
                      << correction / std::max(du.l2_norm(), 1e-300)
                      << " of the step's displacement (tolerance "
                      << newton.displacement_tolerance << ")";
              why = message.str();
              break;
            }
          if (it > 0 && residual > 1e6 * reference)
            {
              why = "Newton diverged";
              break;
            }
          if (!solve_linear(why))
            break;
          update_iterate();
          if (kind.initial)
            {
              // one linear solve with the mass matrix: du now holds a0
              converged = true;
              break;
            }
        }
      result.converged         = converged;
      result.failure           = why;
      result.newton_iterations = kind.initial ? 1 : it;
      return converged;
    }

    // ---- results on every rank ----
    template <int dim>
    void
      StepSystem<dim>::results()
    {
      Utilities::MPI::sum(full_residual, comm, full_residual);
      result.delta_u.assign(cloud.size(), Tensor<1, dim>());
      result.velocity.assign(cloud.size(), Tensor<1, dim>());
      result.acceleration.assign(cloud.size(), Tensor<1, dim>());
      // energies of the last assembly: the state at t + dt (at t for the
      // initial state, assembled at du = 0)
      result.kinetic_energy = Utilities::MPI::sum(kinetic, comm);
      result.strain_energy  = Utilities::MPI::sum(strain, comm);
      result.gravity_energy = Utilities::MPI::sum(pe, comm);
      result.mass           = Utilities::MPI::sum(mass, comm);
      result.contact_energy = contact_energy; // the same on every rank
      auto in_mesh          = [&](const unsigned int p) {
        return space.particle_dofs[p][0] != numbers::invalid_dof_index;
      };
      if (kind.initial)
        {
          // the linear solve gave M a0 = rhs: du holds a0
          for (unsigned int p = 0; p < cloud.size(); ++p)
            if (in_mesh(p))
              for (unsigned int d = 0; d < dim; ++d)
                result.acceleration[p][d] = du[space.particle_dofs[p][d]];
          return;
        }
      const Newmark &nm = kind.newmark;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (in_mesh(p))
          {
            Tensor<1, dim> u;
            for (unsigned int d = 0; d < dim; ++d)
              u[d] = du[space.particle_dofs[p][d]];
            result.delta_u[p] = u;
            if (kind.quasi_static)
              {
                result.velocity[p]     = u / dt;
                result.acceleration[p] = Tensor<1, dim>();
              }
            else
              {
                result.acceleration[p] =
                  nm.acceleration(u, cloud.velocity[p], cloud.acceleration[p]);
                result.velocity[p] = nm.velocity(cloud.velocity[p],
                                                 cloud.acceleration[p],
                                                 result.acceleration[p]);
              }
          }
      // each constrained DoF counted once, for the condition that owns it:
      // the total force the constraints exert (contact included)
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (in_mesh(p))
          for (unsigned int d = 0; d < dim; ++d)
            {
              const auto dof = space.particle_dofs[p][d];
              if (reaction_owner[dof] >= 0)
                result.reactions[reaction_owner[dof]][d] += full_residual[dof];
            }
      double power = 0., work = 0.;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (in_mesh(p))
          for (unsigned int d = 0; d < dim; ++d)
            {
              const auto   dof = space.particle_dofs[p][d];
              const double f   = s.loads[dof] + follower[dof];
              power += f * result.velocity[p][d];
              work += 0.5 * (loads_old[dof] + f) * result.delta_u[p][d];
            }
      result.external_power          = power;
      result.external_work_increment = work;

      // per-cell data for the transfer
      result.old_states       = old_states;
      result.new_states       = std::move(new_states);
      result.strain_increment = std::move(strain_increment);
      result.cell_volume.assign(n_cells, 0.);
      for (unsigned int c = 0; c < n_cells; ++c)
        if (s.owned[c])
          result.cell_volume[c] = s.geometry[c].volume;
    }
  } // namespace

  template <int dim>
  StepResult<dim>
    MechanicsSolver<dim>::do_solve(
      const ParticleCloud<dim>                   &cloud,
      const MeshTopology<dim>                    &topology,
      const FESpace<dim>                         &space,
      const std::vector<MaterialPointState<dim>> &old_states,
      const double                                time,
      const double                                dt,
      const bool                                  initial,
      const std::vector<ContactElement<dim>>     &contact,
      const unsigned int                          active_set_iterations) const
  {
    if (direct_solver)
      direct_solver->new_step();
    StepKind kind;
    kind.initial      = initial;
    kind.quasi_static = time_parameters.quasi_static && !initial;
    kind.newmark = Newmark{time_parameters.beta, time_parameters.gamma, dt};
    kind.bossak_alpha = time_parameters.bossak_alpha;
    StepSystem<dim> system(comm,
                           materials,
                           conditions,
                           cell_terms,
                           newton,
                           cloud,
                           topology,
                           space,
                           old_states,
                           contact,
                           time,
                           dt,
                           kind,
                           dim == 2 ? thickness : 1.,
                           stop_check,
                           direct_solver.get());
    system.setup_geometry();
    system.setup_conditions();
    system.setup_constraints();
    system.setup_matrix();
    system.setup_cells();
    if (system.newton_iterations(active_set_iterations))
      system.results();
    return std::move(system.result);
  }

  template class MechanicsSolver<2>;
  template class MechanicsSolver<3>;
} // namespace pfem
