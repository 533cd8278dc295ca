// Energy balance of the run: kinetic, strain, contact and gravity energy,
// the work of the loads and of the prescribed motions (the reactions of
// displacement, velocity and rigid-motion conditions: what drives put in),
// and their total, which a conservative run keeps at its initial value (a
// drop is what friction, damage and removed particles dissipated).
#include <pfem/core/step_module.h>
#include <pfem/materials/material.h>
#include <pfem/postprocess/summaries.h>
#include <pfem/system/step_result.h>

#include <cstdint>
#include <ostream>
#include <unordered_map>
#include <vector>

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
      with_damage  = false;
      for (const auto &law : model.materials)
        with_damage = with_damage || (law != nullptr && law->has_damage());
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
      // the work of the prescribed motions, (R(t) + R(t + dt)) / 2 . du at
      // every constrained particle (R(t) of the particle's id from the
      // last step): exact for reactions linear over the step, as the
      // loads' work is, on any sequence of steps
      {
        std::unordered_map<std::uint64_t, unsigned int> last;
        for (unsigned int k = 0; k < reaction_ids.size(); ++k)
          last.emplace(reaction_ids[k], k);
        std::vector<std::uint64_t>  ids;
        std::vector<Tensor<1, dim>> reactions;
        const ParticleCloud<dim>   &cloud = ctx.cloud;
        for (unsigned int p = 0; p < r.particle_reaction.size(); ++p)
          {
            const auto     it = last.find(cloud.id[p]);
            Tensor<1, dim> R0;
            if (it != last.end())
              R0 = last_reactions[it->second];
            const Tensor<1, dim> &R = r.particle_reaction[p];
            prescribed_work += 0.5 * (R0 + R) * r.delta_u[p];
            if (R.norm_square() > 0.)
              {
                ids.push_back(cloud.id[p]);
                reactions.push_back(R);
              }
          }
        reaction_ids   = std::move(ids);
        last_reactions = std::move(reactions);
      }
      dissipated += r.dissipated_energy;
      // between the last step's end and this one's start on its new mesh
      if (steps > 0)
        remesh_change += r.start_strain_energy - strain;
      ++steps;
      kinetic = r.kinetic_energy;
      strain  = r.strain_energy;
      contact = r.contact_energy;
      gravity = r.gravity_energy;
      mass    = r.mass;
    }

    void
      add_statistics(const StepContext<dim> &, Statistics &row) const override
    {
      row.add("kinetic_energy", kinetic);
      row.add("strain_energy", strain);
      row.add("gravity_energy", gravity);
      row.add("external_work", external_work);
      row.add("prescribed_work", prescribed_work);
      row.add("total_energy", total());
      if (with_damage)
        row.add("damage_dissipation", dissipated);
      row.add("remesh_strain_change", remesh_change);
      row.add("mass", mass);
    }

    void
      write_summary(const StepContext<dim> &, std::ostream &out) const override
    {
      out << "energy: kinetic " << kinetic << " J, strain " << strain << " J, ";
      if (contact != 0.)
        out << "contact " << contact << " J, ";
      out << "gravity potential " << gravity << " J, work of loads "
          << external_work << " J, ";
      // fixed supports do no work: the term is there where something moves
      if (prescribed_work != 0.)
        out << "work of prescribed motions " << prescribed_work << " J, ";
      out << "total " << total() << " J\n";
      if (!quasi_static)
        out << "energy balance: total at t = 0 " << initial_total
            << " J, at the end " << total() << " J, change "
            << total() - initial_total << " J\n";
    }

    void
      fill_summary(const StepContext<dim> &, RunSummary<dim> &s) const override
    {
      s.parts.put(EnergySummary{kinetic,
                                strain,
                                gravity,
                                contact,
                                external_work,
                                initial_total,
                                prescribed_work});
    }

    void
      declare_checkpoint(CheckpointItems &items) override
    {
      items.add("external_work", external_work);
      items.add("last_power", last_power);
      items.add("prescribed_work", prescribed_work);
      items.add_resizable("reaction_ids", reaction_ids);
      items.add_resizable("last_reactions", last_reactions);
      items.add("initial_total_energy", initial_total);
      items.add("damage_dissipation", dissipated);
      items.add("remesh_strain_change", remesh_change);
      items.add("energy_steps", steps);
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
      return kinetic + strain + contact + gravity - external_work -
             prescribed_work;
    }

    bool quasi_static = false;
    /// a material of the model has a damage law (the dissipation column)
    bool with_damage = false;
    /// what the damage laws dissipated since t = 0, J
    double dissipated = 0.;
    /// the strain energy the meshes gained from one step's end to the
    /// next one's start since t = 0, J, and the steps booked
    double       remesh_change = 0.;
    unsigned int steps         = 0;
    double       external_work = 0., last_power = 0., initial_total = 0.;
    double       prescribed_work = 0.;
    /// The reactions of the last step at the particles that had one.
    std::vector<std::uint64_t>  reaction_ids;
    std::vector<Tensor<1, dim>> last_reactions;
    double kinetic = 0., strain = 0., contact = 0., gravity = 0., mass = 0.;
  };

  PFEM_REGISTER_STEP_MODULE(EnergyBalance,
                            "energy",
                            10,
                            10,
                            "kinetic, strain, contact and gravity energy, "
                            "work of the loads, total (CSV and report)")
} // namespace pfem
