#include <pfem/core/progress.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pfem
{
  Progress::Progress(const double start, const double end)
      : start_time(start)
      , end_time(end)
      , wall_start(std::chrono::steady_clock::now())
  {
  }

  std::string
    Progress::format_duration(const double seconds)
  {
    const long s = std::lround(std::max(0., seconds));
    char       buffer[32];
    std::snprintf(buffer,
                  sizeof(buffer),
                  "%ld:%02ld:%02ld",
                  s / 3600,
                  (s / 60) % 60,
                  s % 60);
    return buffer;
  }

  std::string
    Progress::line(const unsigned int step,
                   const double       time,
                   const double       dt,
                   const unsigned int newton_iterations,
                   const StepTimings &t,
                   const bool         with_timings) const
  {
    // the share of the whole run (from t = 0) for the display; the rate
    // for the ETA from the simulated time done since this line started
    // (the start of the run, or the time a resumed run started from)
    const double done =
      end_time > 0. ? std::min(1., std::max(0., time / end_time)) : 1.;
    char buffer[256];
    std::snprintf(buffer,
                  sizeof(buffer),
                  "step %5u  t = %.6g s  (%5.1f %%)  dt = %.4g s  newton %2u",
                  step,
                  time,
                  100. * done,
                  dt,
                  newton_iterations);
    std::string out = buffer;
    if (with_timings)
      {
        const double elapsed = std::chrono::duration<double>(
                                 std::chrono::steady_clock::now() - wall_start)
                                 .count();
        const double since = time - start_time;
        const double eta =
          since > 0. ? elapsed * std::max(0., end_time - time) / since : 0.;
        std::snprintf(buffer,
                      sizeof(buffer),
                      "  | mesh %.3f build %.3f solve %.3f total %.3f s"
                      "  | ETA %s",
                      t.mesh,
                      t.build,
                      t.solve,
                      t.total,
                      format_duration(eta).c_str());
        out += buffer;
      }
    return out;
  }
} // namespace pfem
