// Energy balance of the run: kinetic, strain, contact and gravity energy,
// the work of the loads, and their total, which a conservative dynamic run
// keeps at its initial value.
#include <pfem/core/step_module.h>
#include <pfem/postprocess/summaries.h>
#include <pfem/system/step_result.h>

#include <ostream>

namespace pfem
{
  template <int dim>
  class EnergyBalance : public StepModule<dim>
  {
  public:
    void
      read_model(const ModelDescription<dim> &model) override
    {
      quasi_static = model.quasi_static;
    }

    void
      at_start(const StepContext<dim> &ctx) override
    {
      if (ctx.result != nullptr)
        {
          const StepResult<dim> &r = *ctx.result;
          initial_total            = r.kinetic_energy + r.strain_energy +
                          r.contact_energy + r.gravity_energy;
        }
    }

    void
      after_solve(StepContext<dim> &ctx) override
    {
      const StepResult<dim> &r = *ctx.result;
      // the work of the loads: in a dynamic run the trapezoidal rule on
      // their power; quasi-statically the exact work of loads that vary
      // linearly over the step, (F(t) + F(t + dt)) / 2 . du (the velocity
      // of a quasi-static step, du / dt, is no rate of the previous step)
      if (quasi_static)
        external_work += r.external_work_increment;
      else
        external_work += 0.5 * ctx.dt * (last_power + r.external_power);
      last_power = r.external_power;
      kinetic    = r.kinetic_energy;
      strain     = r.strain_energy;
      contact    = r.contact_energy;
      gravity    = r.gravity_energy;
      mass       = r.mass;
    }

    void
      add_statistics(const StepContext<dim> &, Statistics &row) const override
    {
      row.add("kinetic_energy", kinetic);
      row.add("strain_energy", strain);
      row.add("gravity_energy", gravity);
      row.add("external_work", external_work);
      row.add("total_energy", total());
      row.add("mass", mass);
    }

    void
      write_summary(const StepContext<dim> &, std::ostream &out) const override
    {
      out << "energy: kinetic " << kinetic << " J, strain " << strain << " J, ";
      if (contact != 0.)
        out << "contact " << contact << " J, ";
      out << "gravity potential " << gravity << " J, work of loads "
          << external_work << " J, total " << total() << " J\n";
      if (!quasi_static)
        out << "energy balance: total at t = 0 " << initial_total
            << " J, at the end " << total() << " J, change "
            << total() - initial_total << " J\n";
    }

    void
      fill_summary(const StepContext<dim> &, RunSummary<dim> &s) const override
    {
      s.parts.put(EnergySummary{
        kinetic, strain, gravity, contact, external_work, initial_total});
    }

    void
      declare_checkpoint(CheckpointItems &items) override
    {
      items.add("external_work", external_work);
      items.add("last_power", last_power);
      items.add("initial_total_energy", initial_total);
      items.add("kinetic_energy", kinetic);
      items.add("strain_energy", strain);
      items.add("contact_energy", contact);
      items.add("gravity_energy", gravity);
      items.add("mass", mass);
    }

  private:
    double
      total() const
    {
      return kinetic + strain + contact + gravity - external_work;
    }

    bool   quasi_static  = false;
    double external_work = 0., last_power = 0., initial_total = 0.;
    double kinetic = 0., strain = 0., contact = 0., gravity = 0., mass = 0.;
  };

  PFEM_REGISTER_STEP_MODULE(EnergyBalance,
                            "energy",
                            10,
                            10,
                            "kinetic, strain, contact and gravity energy, "
                            "work of the loads, total (CSV and report)")
} // namespace pfem
