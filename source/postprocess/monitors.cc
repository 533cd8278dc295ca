// Monitor points: the displacement of the particle initially nearest to
// each point of 'Monitor/Points', every step and at the end.
#include <pfem/core/format.h>
#include <pfem/core/input.h>
#include <pfem/core/step_module.h>

#include <deal.II/base/utilities.h>

#include <ostream>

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
      prm.leave_subsection();
    }

    void
      parse_parameters(ParameterHandler &prm,
                       const ModelDescription<dim> &) override
    {
      prm.enter_subsection("Monitor");
      const std::string text = Utilities::trim(prm.get("Points"));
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
          ids.push_back(cloud.id[best]);
        }
    }

    void
      add_statistics(const StepContext<dim> &ctx,
                     Statistics             &row) const override
    {
      const auto u = displacements(ctx.cloud);
      for (unsigned int k = 0; k < u.size(); ++k)
        for (unsigned int d = 0; d < dim; ++d)
          row.add("monitor_" + std::to_string(k + 1) + "_u" + axis_name(d),
                  u[k][d]);
    }

    void
      write_summary(const StepContext<dim> &ctx,
                    std::ostream           &out) const override
    {
      const auto u = displacements(ctx.cloud);
      for (unsigned int k = 0; k < points.size(); ++k)
        out << "monitor " << k + 1 << " at "
            << format_vector<dim>(Tensor<1, dim>(points[k]))
            << ": displacement " << format_vector<dim>(u[k]) << " m\n";
    }

    void
      fill_summary(const StepContext<dim> &ctx,
                   RunSummary<dim>        &s) const override
    {
      s.monitor_displacement = displacements(ctx.cloud);
    }

  private:
    /// The displacement of each monitored particle (zero if it has left).
    std::vector<Tensor<1, dim>>
      displacements(const ParticleCloud<dim> &cloud) const
    {
      std::vector<Tensor<1, dim>> u(ids.size());
      for (unsigned int k = 0; k < ids.size(); ++k)
        for (unsigned int p = 0; p < cloud.size(); ++p)
          if (cloud.id[p] == ids[k])
            u[k] = cloud.displacement[p];
      return u;
    }

    std::vector<Point<dim>>    points;
    std::vector<std::uint64_t> ids;
  };

  PFEM_REGISTER_STEP_MODULE(Monitors,
                            "monitors",
                            50,
                            50,
                            "displacement of the particles nearest to "
                            "Monitor/Points")
} // namespace pfem
