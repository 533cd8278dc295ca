// The run's mechanics solver (fem/mechanics.h): its element terms, the
// tries of a step (the consistent damage tangent, then the secant) and the
// initial state; one try is a StepProblem (step_problem.h).
#include <pfem/fem/mechanics.h>

#include "step_problem.h"

#include <algorithm>

namespace pfem
{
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
  {
    // the contributions of an element, in the order they are summed
    cell_terms.push_back(create_internal_force<dim>());
    if (!time.quasi_static)
      cell_terms.push_back(create_inertia<dim>());
    if (gravity.norm() > 0.)
      cell_terms.push_back(create_gravity<dim>(gravity));
    linear_solver =
      std::make_unique<LinearSolverChain>(comm,
                                          newton.linear_solver,
                                          newton.linear_solver_settings,
                                          newton.fallback_to_direct);
  }

  template <int dim>
  MechanicsSolver<dim>::~MechanicsSolver() = default;

  template <int dim>
  StepResult<dim>
    MechanicsSolver<dim>::solve_step(const StepInput<dim> &input) const
  {
    StepResult<dim> r = do_solve(input, false);
    // A damage law's consistent tangent is indefinite where it softens,
    // and its Newton corrections can invert elements far from the
    // softening zone: before the loop cuts dt, the same dt again with
    // the secant tangent (1 - d) C, symmetric positive definite
    // (prm/pick_groove_2d.prm: 37 cuts in 118 steps with the consistent
    // tangent alone; with this fallback 84 steps, 9 of them retried, 5
    // saved by the secant and 4 cut; the secant alone: 5 cuts in 86).
    const bool consistent_damage =
      std::any_of(materials.begin(), materials.end(), [](const auto &m) {
        return m->has_damage() && m->properties().consistent_tangent;
      });
    if (r.converged || r.abandoned || r.cut_cannot_help || !consistent_damage ||
        input.cuts > 0)
      return r;
    StepResult<dim> secant = do_solve(input, false, true);
    secant.timings.build += r.timings.build;
    secant.timings.solve += r.timings.solve;
    secant.newton_log.insert(secant.newton_log.begin(),
                             r.newton_log.begin(),
                             r.newton_log.end());
    secant.newton_log.push_back(
      ": " + r.failure +
      "; retried at the same dt with the secant damage tangent (" +
      (secant.converged ? "converged" : "failed too") + ")");
    return secant;
  }

  template <int dim>
  StepResult<dim>
    MechanicsSolver<dim>::initial_state(const StepInput<dim> &input) const
  {
    // Bodies that start inside each other's prior gap are pushed apart
    // from t = 0: the contact forces of the initial state enter f_int.
    StepInput<dim> at_start        = input;
    at_start.dt                    = 1.;
    at_start.active_set_iterations = 1;
    StepResult<dim> r              = do_solve(at_start, true);
    if (!r.converged)
      throw std::runtime_error("the initial acceleration could not be "
                               "computed: " +
                               r.failure);
    return r;
  }

  namespace
  {
    using fem_internal::RunData;
    using fem_internal::StepProblem;

    /// Releases what the linear solver holds of a step's matrices before
    /// they go (declared after the problem: destroyed first).
    struct EndOfStep
    {
      LinearSolverChain &solver;
      ~EndOfStep()
      {
        solver.end_step();
      }
    };
  } // namespace

  template <int dim>
  StepResult<dim>
    MechanicsSolver<dim>::do_solve(const StepInput<dim> &input,
                                   const bool            initial,
                                   const bool            secant) const
  {
    linear_solver->new_step();
    StepKind kind;
    kind.initial        = initial;
    kind.secant_tangent = secant;
    kind.quasi_static   = time_parameters.quasi_static && !initial;
    kind.newmark =
      Newmark{time_parameters.beta, time_parameters.gamma, input.dt};
    kind.bossak_alpha = time_parameters.bossak_alpha;
    const RunData<dim>  run{comm,
                           materials,
                           conditions,
                           cell_terms,
                           newton,
                           stop_check,
                           *linear_solver};
    StepProblem<dim>    problem(run, input, kind, dim == 2 ? thickness : 1.);
    EndOfStep           release{*linear_solver};
    const double        external_norm = problem.setup();
    const NewtonDriver  driver(newton,
                              external_norm,
                              input.active_set_iterations);
    const NewtonOutcome outcome =
      initial ? driver.solve_linear(problem) : driver.solve(problem);
    StepResult<dim> &r      = problem.result;
    r.converged             = outcome.converged;
    r.failure               = outcome.failure;
    r.abandoned             = outcome.abandoned;
    r.cut_cannot_help       = problem.fatal;
    r.newton_iterations     = outcome.iterations;
    r.newton_halvings       = outcome.halvings;
    r.newton_line_searches  = outcome.line_search_halvings;
    r.newton_log            = outcome.log;
    r.active_set_iterations = outcome.active_set_iterations;
    r.active_set_changes    = outcome.active_set_changes;
    r.active_set_unstable   = outcome.active_set_unstable;
    if (outcome.converged)
      problem.results();
    return std::move(problem.result);
  }

  template class MechanicsSolver<2>;
  template class MechanicsSolver<3>;
} // namespace pfem
