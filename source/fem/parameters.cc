#include <pfem/core/input.h>
#include <pfem/fem/linear_solver.h>
#include <pfem/fem/parameters.h>

#include <utility>

namespace pfem
{
  const ParameterTable<TimeIntegrationParameters> &
    TimeIntegrationParameters::table()
  {
    static const ParameterTable<TimeIntegrationParameters> rows =
      ParameterTable<TimeIntegrationParameters>()
        .add("Quasi-static",
             "false",
             Patterns::Bool(),
             "Drop inertia and damping: each step is a static "
             "equilibrium under the loads at its end time "
             "(use Ramp time on the loads).",
             &TimeIntegrationParameters::quasi_static)
        .add("Bossak alpha",
             "0",
             Patterns::Double(-1. / 3., 0.),
             "Bossak-alpha parameter in [-1/3, 0]. When it is not "
             "zero, Newmark beta and gamma are taken as "
             "beta = (1 - alpha)^2 / 4, gamma = 1/2 - alpha "
             "(numerical damping of high frequencies).",
             &TimeIntegrationParameters::bossak_alpha)
        .add("Newmark beta",
             "0.25",
             Patterns::Double(0., 0.5),
             "Newmark beta (0.25: trapezoidal rule, energy "
             "conserving for linear problems).",
             &TimeIntegrationParameters::beta)
        .add("Newmark gamma",
             "0.5",
             Patterns::Double(0., 1.),
             "Newmark gamma (0.5: no numerical damping).",
             &TimeIntegrationParameters::gamma);
    return rows;
  }

  void
    TimeIntegrationParameters::declare_parameters(ParameterHandler &prm)
  {
    table().declare(prm);
  }

  void
    TimeIntegrationParameters::parse_parameters(ParameterHandler &prm)
  {
    table().parse(prm, *this);
    if (bossak_alpha != 0.)
      {
        beta  = 0.25 * (1. - bossak_alpha) * (1. - bossak_alpha);
        gamma = 0.5 - bossak_alpha;
      }
    if (beta <= 0.)
      throw InputError("Time integration/Newmark beta", "beta must be > 0");
  }

  const ParameterTable<NewtonParameters> &
    NewtonParameters::table()
  {
    static const ParameterTable<NewtonParameters> rows =
      ParameterTable<NewtonParameters>()
        .add("Maximum iterations",
             "25",
             Patterns::Integer(1),
             "Newton iterations before the step is declared "
             "failed and retried with half the time step.",
             &NewtonParameters::max_iterations)
        .add("Residual tolerance",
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
             "holds at any scale of E and the loads.",
             &NewtonParameters::residual_tolerance)
        .add("Displacement tolerance",
             "1e-8",
             Patterns::Double(0.),
             "... and |correction| <= this * |displacement "
             "increment of the step|. A residual 1000 times below "
             "its tolerance is accepted without this test.",
             &NewtonParameters::displacement_tolerance)
        .add("AMG setup",
             "once per step",
             Patterns::Selection("once per step|every iteration"),
             "cg-amg, gmres-amg, cg-hypre, gmres-hypre: build the "
             "multigrid hierarchy "
             "at the first Newton iteration of a step and keep it "
             "for the step's other iterations (the tangent "
             "changes little within a step, and the Krylov solver "
             "still converges to the Linear tolerance: 3D 162k "
             "DoFs, the solves of a step 1.7 times faster), or "
             "build it at every iteration.",
             &NewtonParameters::amg_every_iteration,
             "every iteration")
        .add("Linear tolerance",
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
             "with half the Krylov iterations (doc/performance.md).",
             &NewtonParameters::linear_tolerance)
        .add("Linear maximum iterations",
             "2000",
             Patterns::Integer(1),
             "Iterations of the iterative solver.",
             &NewtonParameters::linear_max_iterations)
        .add("Maximum correction halvings",
             "4",
             Patterns::Integer(0),
             "A Newton correction that takes an element to det F "
             "<= 0 (an overshoot: the tangent of the iterate "
             "before it promised less) is halved and the iterate "
             "assembled again, at most this many times in a step; "
             "then the step fails and is retried with half the "
             "time step. The CSV counts them (newton_halvings). 0: "
             "the step fails at the first such correction.",
             &NewtonParameters::max_halvings)
        .add("Line search halvings",
             "0",
             Patterns::Integer(0),
             "A backtracking line search on the residual: a Newton "
             "correction whose iterate does not lower the residual "
             "norm (Armijo's test, |R(u + a du)| <= (1 - 1e-4 a) "
             "|R(u)|) is halved and the iterate assembled again, at "
             "most this many times in an iteration; then the last "
             "halved iterate is taken. The Newton direction lowers "
             "|R| for a small enough step even where the tangent is "
             "indefinite (a softening damage law), so the search keeps "
             "the consistent tangent from running away where a full "
             "correction would invert elements far from the softening "
             "zone. 0: off (every correction is taken whole, unless "
             "it inverts an element: Maximum correction halvings).",
             &NewtonParameters::line_search_halvings)
        .add("Log iterations",
             "false",
             Patterns::Bool(),
             "true: each Newton iteration goes to the run's log "
             "(residual against its tolerance, the correction "
             "against the step's displacement, Krylov "
             "iterations, halvings), failed tries included: to "
             "see why a step does not converge.",
             &NewtonParameters::log_iterations)
        .add("Check tangent",
             "false",
             Patterns::Bool(),
             "true, with Log iterations = true, on one rank: at each "
             "Newton iteration (from the first correction on) the "
             "columns of the assembled tangent for the DoFs of the "
             "particle where the residual is largest are compared with "
             "differences of the residual (its DoFs moved by 1e-8 of "
             "the mean element size; the nearest of the central, "
             "forward and backward differences counts, so that a "
             "switch of a law's state on one side does not show), for the "
             "whole assembly, the element terms and the "
             "contributions (contact, loads) apart; the log gives the "
             "largest difference relative to the column's largest "
             "entry and the particle of its row. A tangent that misses "
             "a term shows far above 1e-4. 6 dim + 3 extra assemblies "
             "an iteration: for diagnosis only.",
             &NewtonParameters::check_tangent)
        .add("Linear solver fallback",
             "direct",
             Patterns::Selection("direct|none"),
             "The iterative solvers: when the Krylov solver does "
             "not reach the Linear tolerance in Linear maximum "
             "iterations (a pick striking the rock in the 3D "
             "roadheader), direct: solve that Newton iteration's "
             "system with the direct solver instead, and say so "
             "(the run's log, CSV linear_fallbacks); none: the "
             "step fails and is retried with half the time step, "
             "which rarely helps the iterative solver.",
             &NewtonParameters::fallback_to_direct,
             "direct");
    return rows;
  }

  void
    NewtonParameters::declare_parameters(ParameterHandler &prm)
  {
    table().declare(prm);
    // the registry's solvers (linear_solver.h): their names, their
    // documentation and their own entries
    std::string names, documentation;
    for (const LinearSolverInfo &info : registered_linear_solvers())
      {
        names += (names.empty() ? "" : "|") + info.name;
        documentation += info.name + ": " + info.description + "; ";
        if (info.declare_parameters)
          info.declare_parameters(prm);
      }
    prm.declare_entry("Linear solver",
                      "direct",
                      Patterns::Selection(names),
                      documentation +
                        "doc/performance.md compares them. A solver is one "
                        "file that registers itself "
                        "(doc/architecture.md).");
  }

  void
    NewtonParameters::parse_parameters(ParameterHandler &prm)
  {
    table().parse(prm, *this);
    linear_solver                  = prm.get("Linear solver");
    const LinearSolverInfo &solver = linear_solver_info(linear_solver);
    linear_solver_settings =
      solver.parse_parameters ? solver.parse_parameters(prm) : std::any();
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
} // namespace pfem
