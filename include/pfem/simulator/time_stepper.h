// The clock of a run: the time, the time step with its cuts and growth,
// the end-time clipping, the output schedule and the tolerance with which
// times are compared (the shape of ASPECT's TimeStepping::Manager and of
// step-44's Time).
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace pfem
{
  using namespace dealii;

  class TimeStepper
  {
  public:
    /// The entries of subsection "Time" (enter it first).
    static void
      declare_parameters(ParameterHandler &prm);
    /// Read subsection "Time" (entered) and check it; throws InputError.
    void
      parse_parameters(ParameterHandler &prm);
    /// The VTU schedule: every `interval` steps, or, if time_interval > 0,
    /// every time_interval of simulated time; and at the end.
    void
      set_output_schedule(const unsigned int interval,
                          const double       time_interval);

    double
      time() const
    {
      return t;
    }
    unsigned int
      step() const
    {
      return n_steps;
    }
    double
      end_time() const
    {
      return t_end;
    }
    /// True once the end time is reached (within the time tolerance).
    bool
      done() const
    {
      return t >= t_end - tolerance();
    }

    /// The time step to try first for the next step: the current one,
    /// clipped so that the run ends at End time exactly.
    double
      trial_time_step() const;
    /// Halve a failed time step; false when half of it is below the
    /// minimum time step (the run must stop).
    bool
      cut(double &dt_try) const;
    /// A step of dt_used (after `cuts` halvings) converged: advance the
    /// clock; after a step without cuts the time step grows back towards
    /// the nominal one (doubling), after cuts it stays at dt_used.
    void
      advance(const double dt_used, const unsigned int cuts);
    /// Whether the step just taken writes output (call once per step,
    /// after advance): it moves the next output time on.
    bool
      output_due();

    double
      minimum_time_step() const
    {
      return dt_min;
    }

    /// Continue from a checkpoint's loop state.
    void
      restore(const unsigned int step,
              const double       time,
              const double       dt,
              const double       next_output_time);
    double
      current_time_step() const
    {
      return dt;
    }
    double
      next_output() const
    {
      return next_output_time;
    }

  private:
    /// Two times closer than this are the same time, s.
    double
      tolerance() const
    {
      return 1e-12 * t_end;
    }

    double       t_end = 1., dt_nominal = 0.01, dt_min = 1e-9;
    unsigned int output_interval      = 1;
    double       output_time_interval = 0.;

    double       t = 0., dt = 0.01, next_output_time = 0.;
    unsigned int n_steps = 0;
  };
} // namespace pfem
