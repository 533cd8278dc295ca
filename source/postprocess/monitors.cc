// Monitor points: the displacement of the particle initially nearest to
// each point of 'Monitor/Points', every step and at the end.
#include <pfem/core/checkpoint_group.h>
#include <pfem/core/format.h>
#include <pfem/core/input.h>
#include <pfem/core/step_module.h>
#include <pfem/postprocess/summaries.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <ostream>
#include <sstream>

namespace pfem
{
  template <int dim>
  class Monitors : public StepModule<dim>
  {
  public:
    static void
      declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Monitor");
      prm.declare_entry("Points",
                        "",
                        Patterns::Anything(),
                        "Semicolon-separated points 'x, y[, z]; ...': the "
                        "displacement of the particle initially nearest to "
                        "each is written to the CSV and printed at the end.");
      prm.declare_entry(
        "Vibration",
        "false",
        Patterns::Bool(),
        "Also write each monitored particle's velocity and acceleration "
        "(columns monitor_<k>_v<x>, monitor_<k>_a<x>) and their peaks "
        "over the run: the peak particle velocity (PPV, the largest "
        "magnitude of the velocity vector, monitor_<k>_ppv, m/s) and the "
        "peak acceleration (monitor_<k>_peak_acceleration, m/s^2), the "
        "figures of ground vibration (Fig. 22). The peaks are taken at "
        "the ends of the steps and are checkpointed.");
      prm.leave_subsection();
    }

    void
      parse_parameters(ParameterHandler &prm,
                       const ModelDescription<dim> &) override
    {
      prm.enter_subsection("Monitor");
      const std::string text = Utilities::trim(prm.get("Points"));
      vibration              = prm.get_bool("Vibration");
      prm.leave_subsection();
      if (!text.empty())
        for (const std::string &p : Utilities::split_string_list(text, ';'))
          points.push_back(parse_point<dim>(p, "Monitor/Points"));
    }
    bool
      enabled() const override
    {
      return !points.empty();
    }

    void
      initialize(StepContext<dim> &ctx) override
    {
      const ParticleCloud<dim> &cloud = ctx.cloud;
      ids.clear();
      for (const auto &x : points)
        {
          unsigned int best = 0;
          for (unsigned int p = 1; p < cloud.size(); ++p)
            if (cloud.initial_position[p].distance_square(x) <
                cloud.initial_position[best].distance_square(x))
              best = p;
          // a point off the bodies would follow whichever particle is
          // nearest, silently
          const double distance = cloud.initial_position[best].distance(x);
          if (distance > 2. * cloud.alpha_size[best])
            {
              std::ostringstream why;
              why << "point " << ids.size() + 1 << " "
                  << format_vector<dim>(Tensor<1, dim>(x)) << " is " << distance
                  << " m from the nearest particle, at "
                  << format_vector<dim>(
                       Tensor<1, dim>(cloud.initial_position[best]))
                  << ", more than two of its spacings (2 h = "
                  << 2. * cloud.alpha_size[best]
                  << " m): place the point on a body";
              throw InputError("Monitor/Points", why.str());
            }
          ids.push_back(cloud.id[best]);
        }
      peak_velocity.assign(ids.size(), 0.);
      peak_acceleration.assign(ids.size(), 0.);
    }

    void
      after_update(StepContext<dim> &ctx) override
    {
      if (!vibration)
        return;
      const auto where = locate(ctx.cloud);
      const auto v     = of_monitored(ctx.cloud.velocity, where);
      const auto a     = of_monitored(ctx.cloud.acceleration, where);
      for (unsigned int k = 0; k < ids.size(); ++k)
        {
          peak_velocity[k]     = std::max(peak_velocity[k], v[k].norm());
          peak_acceleration[k] = std::max(peak_acceleration[k], a[k].norm());
        }
    }

    void
      add_statistics(const StepContext<dim> &ctx,
                     Statistics             &row) const override
    {
      const auto where = locate(ctx.cloud);
      const auto u     = of_monitored(ctx.cloud.displacement, where);
      for (unsigned int k = 0; k < u.size(); ++k)
        for (unsigned int d = 0; d < dim; ++d)
          row.add("monitor_" + std::to_string(k + 1) + "_u" + axis_name(d),
                  u[k][d]);
      if (!vibration)
        return;
      const auto v = of_monitored(ctx.cloud.velocity, where);
      const auto a = of_monitored(ctx.cloud.acceleration, where);
      for (unsigned int k = 0; k < ids.size(); ++k)
        {
          const std::string s = "monitor_" + std::to_string(k + 1) + "_";
          for (unsigned int d = 0; d < dim; ++d)
            row.add(s + "v" + axis_name(d), v[k][d]);
          for (unsigned int d = 0; d < dim; ++d)
            row.add(s + "a" + axis_name(d), a[k][d]);
          row.add(s + "ppv", peak_velocity[k]);
          row.add(s + "peak_acceleration", peak_acceleration[k]);
        }
    }

    void
      write_summary(const StepContext<dim> &ctx,
                    std::ostream           &out) const override
    {
      const auto u = of_monitored(ctx.cloud.displacement, locate(ctx.cloud));
      for (unsigned int k = 0; k < points.size(); ++k)
        {
          out << "monitor " << k + 1 << " at "
              << format_vector<dim>(Tensor<1, dim>(points[k]))
              << ": displacement " << format_vector<dim>(u[k]) << " m";
          if (vibration)
            out << ", peak particle velocity " << peak_velocity[k]
                << " m/s, peak acceleration " << peak_acceleration[k]
                << " m/s^2";
          out << "\n";
        }
    }

    void
      fill_summary(const StepContext<dim> &ctx,
                   RunSummary<dim>        &s) const override
    {
      s.parts.put(MonitorSummary<dim>{
        of_monitored(ctx.cloud.displacement, locate(ctx.cloud))});
    }

    void
      declare_checkpoint(CheckpointItems &items) override
    {
      if (vibration)
        {
          items.add("peak_velocity", peak_velocity);
          items.add("peak_acceleration", peak_acceleration);
        }
    }

  private:
    /// Where each monitored particle is in the cloud now (-1: it has left).
    std::vector<int>
      locate(const ParticleCloud<dim> &cloud) const
    {
      std::vector<int> where(ids.size(), -1);
      for (unsigned int p = 0; p < cloud.size(); ++p)
        for (unsigned int k = 0; k < ids.size(); ++k)
          if (cloud.id[p] == ids[k])
            where[k] = p;
      return where;
    }

    /// A per-particle field at each monitored particle (zero if it has
    /// left).
    static std::vector<Tensor<1, dim>>
      of_monitored(const std::vector<Tensor<1, dim>> &field,
                   const std::vector<int>            &where)
    {
      std::vector<Tensor<1, dim>> v(where.size());
      for (unsigned int k = 0; k < where.size(); ++k)
        if (where[k] >= 0)
          v[k] = field[where[k]];
      return v;
    }

    std::vector<Point<dim>>    points;
    std::vector<std::uint64_t> ids;
    bool                       vibration = false;
    std::vector<double>        peak_velocity, peak_acceleration;
  };

  PFEM_REGISTER_STEP_MODULE(Monitors,
                            "monitors",
                            50,
                            50,
                            "displacement (and, with Vibration, velocity, "
                            "acceleration and their peaks) of the particles "
                            "nearest to Monitor/Points")
} // namespace pfem
