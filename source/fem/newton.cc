#include <pfem/fem/newton.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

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
    constexpr double eps              = std::numeric_limits<double>::epsilon();
    /// Armijo's sufficient decrease of the residual norm in the line
    /// search: |R(u + a du)| <= (1 - armijo a) |R(u)|.
    constexpr double armijo = 1e-4;
  } // namespace

  NewtonDriver::NewtonDriver(const NewtonParameters &parameters,
                             const double            external_norm,
                             const unsigned int      active_set_iterations)
      : parameters(parameters)
      , external_norm(external_norm)
      , active_set_iterations(active_set_iterations)
  {
  }

  NewtonOutcome
    NewtonDriver::solve_linear(NewtonProblem &problem) const
  {
    NewtonOutcome outcome;
    outcome.iterations            = 1;
    const NewtonAssembly assembly = problem.assemble();
    if (!assembly.ok)
      {
        outcome.failure = assembly.why;
        return outcome;
      }
    if (!std::isfinite(assembly.residual_norm))
      {
        outcome.failure = "the residual is not finite";
        return outcome;
      }
    const NewtonCorrection correction = problem.solve_and_correct();
    outcome.converged                 = correction.ok;
    outcome.failure                   = correction.why;
    return outcome;
  }

  std::string
    NewtonDriver::not_converged(const double residual,
                                const double tol,
                                const double floor,
                                const double relative_correction) const
  {
    std::ostringstream message;
    message << std::setprecision(3) << "Newton did not converge in "
            << parameters.max_iterations << " iterations: the residual "
            << residual << " is "
            << residual / std::max(std::max(tol, floor), 1e-300)
            << " times its tolerance " << std::max(tol, floor) << " ("
            << (floor > tol ? "the round-off floor; relative "
                              "tolerance " :
                              "relative tolerance x reference; "
                              "round-off floor ")
            << (floor > tol ? tol : floor) << "), the last correction "
            << relative_correction << " of the step's displacement (tolerance "
            << parameters.displacement_tolerance << ")";
    return message.str();
  }

  NewtonOutcome
    NewtonDriver::solve(NewtonProblem &problem) const
  {
    NewtonOutcome outcome;
    std::string  &why       = outcome.failure;
    double        reference = 0., floor = 0.;
    unsigned int  it  = 0;
    const auto    log = [&](const std::string &line) {
      if (parameters.log_iterations)
        outcome.log.push_back("  newton " + std::to_string(it) + ": " + line);
    };
    NewtonCorrection last; // of the previous iteration
    // the line search: the residual of the last iterate taken, the
    // length of the current correction (1: whole) and its halvings
    double       accepted_residual   = std::numeric_limits<double>::infinity();
    double       step                = 1.;
    unsigned int searches            = 0;
    const auto   relative_correction = [&]() {
      return last.correction_norm / std::max(last.iterate_norm, 1e-300);
    };
    for (; it <= parameters.max_iterations; ++it)
      {
        if (problem.stop_requested())
          {
            outcome.abandoned = true;
            why               = "abandoned at a stop signal";
            break;
          }
        const NewtonAssembly assembly = problem.assemble();
        if (!assembly.ok)
          {
            why = assembly.why;
            // An overshoot: the correction took an element through det F
            // = 0. Halve it (the free DoFs: the prescribed motion stays)
            // and assemble the iterate again.
            if (assembly.inverted && it > 0 &&
                outcome.halvings < parameters.max_halvings)
              {
                last = problem.halve_correction();
                ++outcome.halvings;
                step *= 0.5;
                log(why + "; the correction halved");
                why.clear();
                --it; // the same iteration, at the halved iterate
                continue;
              }
            log(why);
            break;
          }
        const double residual = assembly.residual_norm;
        // The backtracking line search: the Newton direction du solves
        // J du = -R, so d|R(u + a du)|^2/da = -2 |R|^2 < 0 at a = 0 whatever
        // J's definiteness; halve a until |R| falls by Armijo's margin
        // (a non-finite residual is an overshoot too).
        if (it > 0 && searches < parameters.line_search_halvings &&
            !(residual <= (1. - armijo * step) * accepted_residual))
          {
            std::ostringstream line;
            line << std::setprecision(3) << "residual " << residual << " above "
                 << accepted_residual << " at the step length " << step
                 << "; the correction halved (line search)";
            log(line.str());
            last = problem.halve_correction();
            ++searches;
            ++outcome.line_search_halvings;
            step *= 0.5;
            --it;
            continue;
          }
        if (!std::isfinite(residual))
          {
            why = "the residual is not finite";
            break;
          }
        accepted_residual = residual;
        searches          = 0;
        step              = 1.;
        if (it == 0)
          reference = std::max(residual, external_norm);
        const double       tol     = parameters.residual_tolerance * reference;
        const unsigned int changes = assembly.state_changes;
        if (parameters.log_iterations)
          {
            std::ostringstream line;
            line << std::setprecision(3) << "residual " << residual
                 << " (tolerance " << tol << ")";
            if (it > 0)
              line << ", last correction " << relative_correction()
                   << " of the step's displacement";
            line << ", " << changes << " contact changes, "
                 << problem.linear_iterations() << " Krylov iterations so far";
            line << problem.describe_residual();
            log(line.str());
            if (parameters.check_tangent)
              log(problem.check_tangent());
          }
        // The residual cannot fall below the round-off of summing the
        // element forces: about eps times their magnitude (times a margin
        // for the sum over the elements of a node and the linear solve). A
        // body at rest, a stiff body under a small load or a fine mesh
        // reach it before the relative tolerance.
        floor = round_off_margin * eps * assembly.force_scale;
        if (changes > 0 && it > 0)
          ++outcome.active_set_iterations;
        // Box 4 step 5h: the contact active set must be stable, unless it
        // has kept changing for the allowed number of iterations.
        const bool active_set_ok =
          changes == 0 || it == 0 ||
          outcome.active_set_iterations >= active_set_iterations;
        // a correction at machine precision: nothing left to gain
        const bool correction_at_round_off =
          it > 0 &&
          last.correction_norm <= round_off_margin * eps * last.iterate_norm;
        if ((residual <= std::max(tol, floor) || correction_at_round_off) &&
            active_set_ok)
          {
            outcome.active_set_changes  = (it == 0) ? 0 : changes;
            outcome.active_set_unstable = (it > 0 && changes > 0);
            if (it == 0 || residual <= std::max(1e-3 * tol, floor) ||
                correction_at_round_off ||
                last.correction_norm <=
                  parameters.displacement_tolerance * last.iterate_norm)
              {
                outcome.converged = true;
                break;
              }
          }
        if (it == parameters.max_iterations)
          {
            why = not_converged(residual, tol, floor, relative_correction());
            break;
          }
        if (it > 0 && residual > 1e6 * reference)
          {
            why = "Newton diverged";
            break;
          }
        last = problem.solve_and_correct();
        if (!last.ok)
          {
            why = last.why;
            break;
          }
      }
    outcome.iterations = it;
    return outcome;
  }
} // namespace pfem
