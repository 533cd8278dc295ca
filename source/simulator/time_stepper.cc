#include <pfem/core/input.h>
#include <pfem/simulator/time_stepper.h>

#include <algorithm>

namespace pfem
{
  void
    TimeStepper::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("End time",
                      "1",
                      Patterns::Double(0.),
                      "Simulated time at which the run stops, s.");
    prm.declare_entry("Time step",
                      "0.01",
                      Patterns::Double(0.),
                      "Time step, s. A step whose Newton iteration fails "
                      "is retried with half of it, down to 'Minimum time "
                      "step'; after a success it grows back.");
    prm.declare_entry("Minimum time step",
                      "1e-9",
                      Patterns::Double(0.),
                      "Smallest retried time step, s; below it the run "
                      "stops with an error.");
  }

  void
    TimeStepper::parse_parameters(ParameterHandler &prm)
  {
    t_end      = prm.get_double("End time");
    dt_nominal = prm.get_double("Time step");
    dt_min     = prm.get_double("Minimum time step");
    if (!(dt_nominal > 0.))
      throw InputError("Time/Time step", "the time step must be > 0");
    if (!(t_end > 0.))
      throw InputError("Time/End time", "the end time must be > 0");
    if (dt_min > dt_nominal)
      throw InputError("Time/Minimum time step",
                       "the minimum time step exceeds the time step");
    t       = 0.;
    dt      = dt_nominal;
    n_steps = 0;
  }

  void
    TimeStepper::set_output_schedule(const unsigned int interval,
                                     const double       time_interval)
  {
    output_interval      = interval;
    output_time_interval = time_interval;
    next_output_time     = time_interval;
  }

  double
    TimeStepper::trial_time_step() const
  {
    return std::min(dt, t_end - t);
  }

  bool
    TimeStepper::cut(double &dt_try) const
  {
    if (dt_try * 0.5 < dt_min)
      return false;
    dt_try *= 0.5;
    return true;
  }

  void
    TimeStepper::advance(const double dt_used, const unsigned int cuts)
  {
    t += dt_used;
    ++n_steps;
    if (cuts == 0 && dt < dt_nominal)
      dt = std::min(dt_nominal, 2. * dt);
    else if (cuts > 0)
      dt = dt_used;
  }

  bool
    TimeStepper::output_due()
  {
    const bool last = done();
    if (output_time_interval > 0.)
      {
        if (t >= next_output_time - tolerance() || last)
          {
            while (next_output_time <= t + tolerance())
              next_output_time += output_time_interval;
            return true;
          }
        return false;
      }
    return n_steps % output_interval == 0 || last;
  }

  void
    TimeStepper::restore(const unsigned int step,
                         const double       time,
                         const double       time_step,
                         const double       next_output)
  {
    // End time may differ from the interrupted run's: the loop reads this
    // input's.
    n_steps = step;
    t       = time;
    // the checkpoint's step, or this input's Time step when smaller (a
    // run resumed to get past a hard stretch with a smaller step)
    dt               = std::min(time_step, dt_nominal);
    next_output_time = next_output;
  }

} // namespace pfem
