// The Newton driver of a step (Box 4 step 5), with the shape of deal.II's
// nonlinear-solver callbacks (sundials/kinsol.h): the problem assembles the
// residual and the Jacobian at its iterate, solves with the Jacobian and
// applies the correction; the driver owns the iteration, the convergence
// test (relative residual, its round-off floor, the correction, a stable
// active set), the halving of a correction whose iterate inverted an
// element, the backtracking line search on the residual, and the log of
// each iteration.
#pragma once

#include <pfem/fem/parameters.h>

#include <string>
#include <vector>

namespace pfem
{
  /// What the driver reads of an assembly (the same on every rank).
  struct NewtonAssembly
  {
    /// False when the iterate cannot be evaluated (why says why).
    bool        ok = false;
    std::string why;
    /// Not ok because an element is at det F <= 0 (the driver halves the
    /// correction that took it there).
    bool inverted = false;
    /// |rhs| on the free DoFs.
    double residual_norm = 0.;
    /// |the element forces before they cancel| (all ranks): the round-off
    /// floor of the residual is 1e3 eps of it.
    double force_scale = 0.;
    /// State changes of the contributions (the contact active set).
    unsigned int state_changes = 0;
  };

  /// What the driver reads of a correction (the same on every rank).
  struct NewtonCorrection
  {
    /// False when the linear solve failed (why says why).
    bool        ok = false;
    std::string why;
    /// |the correction| and |the iterate| (the step's increment) after it.
    double correction_norm = 0.;
    double iterate_norm    = 0.;
  };

  /// What the driver asks of the problem. Every call is collective.
  class NewtonProblem
  {
  public:
    virtual ~NewtonProblem() = default;
    /// Residual and Jacobian at the iterate.
    virtual NewtonAssembly
      assemble() = 0;
    /// Solve with the Jacobian and apply the correction.
    virtual NewtonCorrection
      solve_and_correct() = 0;
    /// Take back half of the last correction (its iterate inverted an
    /// element); the correction as it is then.
    virtual NewtonCorrection
      halve_correction() = 0;
    /// Stop the step at once (a signal); the same on every rank.
    virtual bool
      stop_requested()
    {
      return false;
    }
    /// For the log: where the residual is largest ("" if unknown), and
    /// the Krylov iterations of the step so far.
    virtual std::string
      describe_residual() const
    {
      return "";
    }
    virtual unsigned int
      linear_iterations() const
    {
      return 0;
    }
    /// For the log (Newton/Check tangent): the Jacobian of the last
    /// assembly against differences of the residual; the problem is
    /// assembled again at its iterate afterwards. "" if it cannot say.
    virtual std::string
      check_tangent()
    {
      return "";
    }
  };

  /// What the driver found.
  struct NewtonOutcome
  {
    bool         converged = false;
    bool         abandoned = false; ///< at a stop signal
    std::string  failure;           ///< why not converged
    unsigned int iterations = 0;
    unsigned int halvings   = 0;
    /// Corrections halved by the line search (Line search halvings).
    unsigned int line_search_halvings = 0;
    /// Iterations in which the contributions' state changed.
    unsigned int active_set_iterations = 0;
    /// State changes of the accepted iterate's last iteration.
    unsigned int active_set_changes = 0;
    /// Accepted on the residual with the state still changing.
    bool                     active_set_unstable = false;
    std::vector<std::string> log;
  };

  class NewtonDriver
  {
  public:
    /// `external_norm`: |the external forces on the free DoFs| (the
    /// residual's reference at least); `active_set_iterations`: how many
    /// iterations with a changing state a step may take before it is
    /// accepted on its residual alone.
    NewtonDriver(const NewtonParameters &parameters,
                 const double            external_norm,
                 const unsigned int      active_set_iterations);

    /// Newton's iteration on the problem.
    NewtonOutcome
      solve(NewtonProblem &problem) const;

    /// One assembly and one linear solve (a linear problem, e.g. the
    /// initial acceleration with the mass matrix); converged unless either
    /// fails.
    NewtonOutcome
      solve_linear(NewtonProblem &problem) const;

  private:
    /// The message of a step that did not converge in the iterations.
    std::string
      not_converged(const double residual,
                    const double tol,
                    const double floor,
                    const double relative_correction) const;

    NewtonParameters parameters;
    double           external_norm;
    unsigned int     active_set_iterations;
  };
} // namespace pfem
