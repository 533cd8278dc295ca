// Per-step phase timings (the paper's Table 1 columns) and the progress
// line printed on every step.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace pfem
{
  /// Wall-clock time of the phases of one step, s.
  struct StepTimings
  {
    double mesh     = 0.; ///< Delaunay + alpha test + refinement + FE space
    double build    = 0.; ///< assembly of residual and tangent (all Newton)
    double solve    = 0.; ///< linear solves (all Newton iterations)
    double transfer = 0.; ///< particle <-> integration point transfer
    double output   = 0.; ///< VTU / CSV writing
    double total    = 0.; ///< whole step
  };

  /// Measures one phase: adds the elapsed wall time to `target` when it goes
  /// out of scope.
  class ScopedPhase
  {
  public:
    explicit ScopedPhase(double &target)
        : target(target)
        , start(std::chrono::steady_clock::now())
    {
    }
    ~ScopedPhase()
    {
      target +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
    }

  private:
    double                               &target;
    std::chrono::steady_clock::time_point start;
  };

  /**
   * The progress line: simulated time, % done, ETA and phase times. With
   * timings off (tests) only the deterministic part is printed.
   */
  class Progress
  {
  public:
    Progress(const double start_time, const double end_time);

    /// One line for a finished step.
    std::string
      line(const unsigned int step,
           const double       time,
           const double       dt,
           const unsigned int newton_iterations,
           const StepTimings &timings,
           const bool         with_timings) const;

    /// Format seconds as h:mm:ss.
    static std::string
      format_duration(const double seconds);

  private:
    double                                start_time, end_time;
    std::chrono::steady_clock::time_point wall_start;
  };
} // namespace pfem
