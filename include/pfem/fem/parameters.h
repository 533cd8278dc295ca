// The parameters of the solver: time integration (subsection Time
// integration) and Newton with its linear solver (subsection Newton).
#pragma once

#include <pfem/core/parameter_table.h>

#include <deal.II/base/parameter_handler.h>

#include <any>
#include <string>

namespace pfem
{
  using namespace dealii;

  /// Newmark / Bossak-alpha parameters and the quasi-static switch.
  struct TimeIntegrationParameters
  {
    bool   quasi_static = false;
    double beta         = 0.25;
    double gamma        = 0.5;
    double bossak_alpha = 0.;

    static void
      declare_parameters(ParameterHandler &prm);
    void
      parse_parameters(ParameterHandler &prm);
    /// Its entries, declared and read from one table.
    static const ParameterTable<TimeIntegrationParameters> &
      table();
  };

  struct NewtonParameters
  {
    unsigned int max_iterations         = 25;
    double       residual_tolerance     = 1e-8;
    double       displacement_tolerance = 1e-8;
    /// A name of the linear-solver registry (linear_solver.h).
    std::string linear_solver = "direct";
    /// What the chosen solver's own entries say (its parse_parameters).
    std::any     linear_solver_settings;
    double       linear_tolerance      = 1e-6;
    unsigned int linear_max_iterations = 2000;
    /// AMG setup = every iteration (else once per step)
    bool amg_every_iteration = false;
    /// Linear solver fallback = direct: a Krylov solve that does not
    /// converge is done again by the direct solver
    bool fallback_to_direct = true;
    /// Maximum correction halvings: a Newton correction whose iterate
    /// inverts an element is halved, at most this many times in a step
    unsigned int max_halvings = 4;
    /// Line search halvings: a Newton correction whose iterate has a
    /// larger residual than the iterate before it (Armijo's test on |R|)
    /// is halved, at most this many times in an iteration; 0: off
    unsigned int line_search_halvings = 0;
    /// Log iterations = true: each Newton iteration's residual, correction
    /// and Krylov iterations go to the run's log (StepResult::newton_log)
    bool log_iterations = false;
    /// Check tangent = true (with Log iterations): each iteration's tangent
    /// against differences of the residual (step_diagnostics.h)
    bool check_tangent = false;

    /// In subsection Newton (the caller enters it).
    static void
      declare_parameters(ParameterHandler &prm);
    void
      parse_parameters(ParameterHandler &prm);
    /// Its entries but Linear solver (made from the registry), declared and
    /// read from one table.
    static const ParameterTable<NewtonParameters> &
      table();
  };
} // namespace pfem
