// The damage step module (§2.4, §4.3): statistics of the damage laws, and
// the release of damaged surface particles. A surface particle whose
// elements all reached its law's Release damage carries no load any more:
// it is flagged at the end of the step, its share of the mesh volume (at
// t + dt) is booked as released volume of its body, and it leaves the
// domain before the next mesh. Not with Remesh = false: the fixed
// connectivity needs every particle.
#include <pfem/bodies/body.h>
#include <pfem/core/step_module.h>
#include <pfem/excavation/damage_release.h>
#include <pfem/excavation/release_marks.h>
#include <pfem/meshing/simplex_geometry.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <ostream>

namespace pfem
{
  template <int dim>
  std::vector<double>
    tributary_volumes(const ParticleCloud<dim> &cloud,
                      const FESpace<dim>       &space)
  {
    std::vector<double> tributary(cloud.size(), 0.);
    for (const auto &nodes : space.cell_particles)
      {
        std::array<Point<dim>, dim + 1> x;
        for (unsigned int k = 0; k <= dim; ++k)
          x[k] = cloud.position[nodes[k]];
        const double V = std::abs(simplex::signed_volume<dim>(x));
        for (const unsigned int p : nodes)
          tributary[p] += V / (dim + 1.);
      }
    return tributary;
  }

  template <int dim>
  std::vector<unsigned int>
    damage_released_particles(
      const StepResult<dim>                             &result,
      const FESpace<dim>                                &space,
      const ParticleCloud<dim>                          &cloud,
      const std::vector<std::unique_ptr<Material<dim>>> &materials)
  {
    // the least damage of the elements around each particle (2 = in no
    // element); each rank sees its own elements
    std::vector<double> least(cloud.size(), 2.);
    for (unsigned int c = 0; c < space.cell_particles.size(); ++c)
      if (result.cell_owned[c])
        for (const unsigned int p : space.cell_particles[c])
          least[p] =
            std::min(least[p],
                     result.new_states[c].internal[InternalVariable::damage]);
    Utilities::MPI::min(least, space.comm, least);
    const auto &marked =
      ReleaseMarks<dim>::get(cloud, ReleaseMarks<dim>::damage_released_name);
    std::vector<unsigned int> released;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      {
        const Material<dim> &law = *materials[cloud.material[p]];
        if (law.has_damage() && least[p] <= 1. &&
            least[p] >= law.properties().release_damage &&
            cloud.has_flag(p, ParticleFlags::free_surface) &&
            !cloud.has_flag(p, ParticleFlags::prescribed) && marked[p] == 0)
          released.push_back(p);
      }
    return released;
  }

#define PFEM_INSTANTIATE(d)                                                      \
  template std::vector<double>       tributary_volumes(const ParticleCloud<d> &, \
                                                       const FESpace<d> &);      \
  template std::vector<unsigned int> damage_released_particles(                  \
    const StepResult<d> &,                                                       \
    const FESpace<d> &,                                                          \
    const ParticleCloud<d> &,                                                    \
    const std::vector<std::unique_ptr<Material<d>>> &);
  PFEM_INSTANTIATE(2)
  PFEM_INSTANTIATE(3)
#undef PFEM_INSTANTIATE

  template <int dim>
  class DamageRelease : public StepModule<dim>
  {
  public:
    void
      read_model(const ModelDescription<dim> &model) override
    {
      materials                   = &model.materials;
      remesh                      = model.remesh;
      const unsigned int n_bodies = model.bodies.size();
      damage_body.assign(n_bodies, false);
      for (unsigned int b = 0; b < n_bodies; ++b)
        damage_body[b] = model.materials[2 * b]->has_damage() ||
                         (model.bodies[b].has_material_region &&
                          model.materials[2 * b + 1]->has_damage());
      released_volume.assign(n_bodies, 0.);
      max_damage = max_equivalent_strain = damaged_volume = released_volume;
    }
    bool
      enabled() const override
    {
      return std::find(damage_body.begin(), damage_body.end(), true) !=
             damage_body.end();
    }

    void
      initialize(StepContext<dim> &ctx) override
    {
      marks.emplace(ctx.cloud);
    }

    void
      before_mesh(StepContext<dim> &ctx) override
    {
      // the particles released at the end of the last step leave (after the
      // particle refinement, which reads the previous mesh by index)
      ParticleCloud<dim> &cloud = ctx.cloud;
      std::vector<bool>   remove(cloud.size(), false);
      bool                some = false;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (marks->damage_released[p] != 0)
          remove[p] = some = true;
      if (some)
        cloud.remove_particles(remove);
    }

    void
      after_update(StepContext<dim> &ctx) override
    {
      ParticleCloud<dim> &cloud = ctx.cloud;
      std::fill(max_damage.begin(), max_damage.end(), 0.);
      std::fill(max_equivalent_strain.begin(), max_equivalent_strain.end(), 0.);
      std::fill(damaged_volume.begin(), damaged_volume.end(), 0.);
      n_released = 0;
      // each particle's share of this step's elements, at t + dt (the
      // particles have moved)
      const std::vector<double> tributary =
        tributary_volumes(cloud, *ctx.space);
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          const unsigned int b = cloud.body[p];
          if (!(*materials)[cloud.material[p]]->has_damage())
            continue;
          const double d = cloud.internal[p][InternalVariable::damage];
          max_damage[b]  = std::max(max_damage[b], d);
          max_equivalent_strain[b] =
            std::max(max_equivalent_strain[b],
                     cloud.internal[p][InternalVariable::equivalent_strain]);
          if (d > 0.)
            damaged_volume[b] += tributary[p];
        }
      if (remesh)
        for (const unsigned int p : damage_released_particles(
               *ctx.result, *ctx.space, cloud, *materials))
          {
            marks->damage_released[p] = 1;
            released_volume[cloud.body[p]] += tributary[p];
            ++n_released;
          }
    }

    void
      add_statistics(const StepContext<dim> &, Statistics &row) const override
    {
      row.add("damage_released", n_released);
      for (unsigned int b = 0; b < damage_body.size(); ++b)
        if (damage_body[b])
          {
            const std::string n = std::to_string(b + 1);
            row.add("max_damage_" + n, max_damage[b]);
            row.add("max_equivalent_strain_" + n, max_equivalent_strain[b]);
            row.add("damaged_volume_" + n, damaged_volume[b]);
            row.add("released_volume_" + n, released_volume[b]);
          }
    }

    void
      write_summary(const StepContext<dim> &ctx,
                    std::ostream           &out) const override
    {
      // largest d of a particle, particles with d > 0, volume released
      const ParticleCloud<dim> &cloud = ctx.cloud;
      for (unsigned int b = 0; b < damage_body.size(); ++b)
        if (damage_body[b])
          {
            double       d_max = 0.;
            unsigned int n     = 0;
            for (unsigned int p = 0; p < cloud.size(); ++p)
              if (cloud.body[p] == b)
                {
                  const double d = cloud.internal[p][InternalVariable::damage];
                  d_max          = std::max(d_max, d);
                  n += (d > 0.);
                }
            // in 2D the volume of the slab of Thickness, as the report's
            // forces and energies are
            out << "damage in body " << b + 1 << ": largest " << d_max << ", "
                << n << " damaged particles, released volume "
                << released_volume[b] * (dim == 2 ? ctx.model.thickness : 1.)
                << " m^3\n";
          }
    }

    void
      declare_checkpoint(CheckpointItems &items) override
    {
      items.add("released_volume", released_volume);
    }

  private:
    const std::vector<std::unique_ptr<Material<dim>>> *materials = nullptr;
    bool                                               remesh    = true;
    std::vector<bool>                                  damage_body;
    /// Volume each body has released so far, m^dim.
    std::vector<double> released_volume;
    // the last step's statistics
    std::vector<double> max_damage, max_equivalent_strain, damaged_volume;
    unsigned int        n_released = 0;
    /// The room's marks of the particles about to leave.
    std::optional<ReleaseMarks<dim>> marks;
  };

  PFEM_REGISTER_STEP_MODULE(DamageRelease,
                            "damage",
                            30,
                            30,
                            "damage statistics and the release of broken "
                            "surface particles (§2.4, §4.3)")
} // namespace pfem
