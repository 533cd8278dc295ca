// The excavation room's step module "excavation" (wear_excavation.cc:
// parameters, set-up, checkpoint; wear_excavation_step.cc: the hooks of a
// step; wear_excavation_report.cc: statistics and the report). A private
// header of the room: the class and the types of its entries.
#pragma once

#include <pfem/bodies/body.h>
#include <pfem/bodies/drives.h>
#include <pfem/contact/contact.h>
#include <pfem/core/format.h>
#include <pfem/core/input.h>
#include <pfem/core/step_module.h>
#include <pfem/excavation/damage_release.h>
#include <pfem/excavation/elastic_layer.h>
#include <pfem/excavation/excavation_summary.h>
#include <pfem/excavation/release_marks.h>
#include <pfem/excavation/wear_laws.h>
#include <pfem/meshing/mesh_topology.h>
#include <pfem/meshing/simplex_geometry.h>
#include <pfem/system/fe_space.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <optional>
#include <ostream>
#include <sstream>

namespace pfem
{
  namespace excavation_internal
  {
    inline const char *const subsection = "Wear and excavation";

    inline std::string
      body_path(const unsigned int b, const std::string &entry)
    {
      return "Body " + std::to_string(b + 1) + "/" + subsection + "/" + entry;
    }
  } // namespace excavation_internal
  using excavation_internal::body_path;
  using excavation_internal::subsection;

  /// Relative round-off of a body's volume summed over its elements: two
  /// meshes of the same particles (e.g. before and after a resume) give
  /// sums that differ in their last bits; a change below this is none.
  constexpr double volume_round_off = 1e-12;

  /// How a tool picks its particles: a region of their initial positions,
  /// or a physical group of the body's Gmsh mesh (the particle's
  /// physical_group field, written by the bodies room).
  template <int dim>
  struct ToolSelector
  {
    std::string text;
    bool        by_group = false;
    int         group    = 0;
    Region<dim> region;

    bool
      holds(const ParticleCloud<dim> &cloud, const unsigned int p) const
    {
      if (!by_group)
        return region.contains(cloud.initial_position[p]);
      return cloud.fields.has("physical_group") &&
             std::lround(
               cloud.fields.template get<double>("physical_group")[p]) == group;
    }
  };

  /// The entries of one body's "Wear and excavation" subsection.
  template <int dim>
  struct BodyExcavation
  {
    /// The tool's excavation law acting on the bodies it touches (null:
    /// none).
    std::unique_ptr<VolumeLossLaw> law;
    /// With one Excavation coefficient per tool: the law of each of the
    /// body's tools (the same law and strength, its own K); empty: `law`
    /// for all.
    std::vector<std::unique_ptr<VolumeLossLaw>> tool_laws;
    /// The acceleration factor of the Archard wear of this body's
    /// materials.
    double wear_acceleration = 1.;
    /// d of Eq. (28) is capped here.
    double damage_cap = 0.99;
    /// auto / true / false
    std::string elastic_layer = "auto";
    bool        shaping       = false;
    /// Removed particles: deleted (false) or kept as free debris (true).
    bool   debris        = false;
    double shaping_limit = 0.1; ///< times h per step
    /// Tool-change prediction: the worn volume at the physical rate at
    /// which a tool of this body must be changed (0: no prediction), and
    /// the advance of the drive to plan for (0: none), m.
    double admissible_wear = 0., planned_advance = 0.;
    /// The tools of the body: a particle belongs to the first tool whose
    /// selector holds it.
    std::vector<ToolSelector<dim>> tools;
  };

  template <int dim>
  class WearExcavation : public StepModule<dim>, public ExcavationVolumes
  {
  public:
    static void
      declare_parameters(ParameterHandler &prm, const InputLayout &layout)
    {
      for (unsigned int b = 0; b < layout.n_bodies; ++b)
        {
          prm.enter_subsection("Body " + std::to_string(b + 1));
          prm.enter_subsection(subsection);
          declare_body_entries(prm);
          prm.leave_subsection();
          prm.leave_subsection();
        }
    }

    void
      parse_parameters(ParameterHandler            &prm,
                       const ModelDescription<dim> &model) override
    {
      const unsigned int n_bodies = model.n_bodies;
      bodies.clear();
      bodies.resize(n_bodies);
      archard.clear();
      for (unsigned int m = 0; m < model.materials.size(); ++m)
        archard.emplace_back();
      for (unsigned int b = 0; b < n_bodies; ++b)
        {
          prm.enter_subsection("Body " + std::to_string(b + 1));
          prm.enter_subsection(subsection);
          try
            {
              parse_body(prm, b, bodies[b]);
            }
          catch (...)
            {
              prm.leave_subsection();
              prm.leave_subsection();
              throw;
            }
          prm.leave_subsection();
          prm.leave_subsection();
          // the Archard law of the body's material(s)
          for (const unsigned int m : {2 * b, 2 * b + 1})
            {
              if (m == 2 * b + 1 && !model.bodies[b].has_material_region)
                continue;
              const MaterialProperties &p = model.materials[m]->properties();
              if (p.wear_coefficient > 0.)
                archard[m] = create_archard_law(p.wear_coefficient,
                                                p.hardness,
                                                bodies[b].wear_acceleration);
            }
        }
      // which bodies a law acts on: every body other than a tool with a
      // law of its own
      any_law = false;
      for (const auto &e : bodies)
        any_law = any_law || e.law != nullptr;
      followed.assign(n_bodies, false);
      layer.assign(n_bodies, false);
      for (unsigned int b = 0; b < n_bodies; ++b)
        {
          const bool excavated = any_law && bodies[b].law == nullptr;
          followed[b]          = bodies[b].law != nullptr || excavated ||
                        archard[2 * b] || archard[2 * b + 1];
          const bool damage = model.materials[2 * b]->has_damage() ||
                              (model.bodies[b].has_material_region &&
                               model.materials[2 * b + 1]->has_damage());
          layer[b] = bodies[b].elastic_layer == "true" ||
                     (bodies[b].elastic_layer == "auto" && excavated && damage);
        }
      on = std::find(followed.begin(), followed.end(), true) != followed.end();
      // the books count volumes of particles per unit thickness
      if (on && model.thickness != 1.)
        throw InputError("Thickness",
                         "the wear and excavation laws (excavation) work "
                         "per metre of thickness: with them the thickness "
                         "must be 1 (scale the results afterwards)");
      accelerated.assign(n_bodies, false);
      for (unsigned int b = 0; b < n_bodies; ++b)
        {
          for (const unsigned int m : {2 * b, 2 * b + 1})
            if (m < archard.size() && archard[m] &&
                archard[m]->acceleration() != 1.)
              accelerated[b] = true;
          for (unsigned int q = 0; q < n_bodies; ++q)
            if (q != b && bodies[q].law && bodies[b].law == nullptr &&
                bodies[q].law->acceleration() != 1.)
              accelerated[b] = true;
        }
    }
    bool
      enabled() const override
    {
      return on;
    }

    void
      initialize(StepContext<dim> &ctx) override;
    void
      write_header(const StepContext<dim> &ctx,
                   std::ostream           &out) const override;
    void
      at_start(const StepContext<dim> &ctx) override
    {
      for (unsigned int b = 0; b < initial_volume.size(); ++b)
        initial_volume[b] = body_volume[b] = volume_before[b] =
          ctx.topology->volume(ctx.cloud, b);
    }
    void
      before_mesh(StepContext<dim> &ctx) override;
    /// §4.3: the elastic contact layer of the bodies that have one.
    void
      add_contributions(const StepContext<dim>                 &ctx,
                        std::vector<SystemContribution<dim> *> &list) override
    {
      if (std::find(layer.begin(), layer.end(), true) == layer.end())
        return;
      elastic_layer.set_elements(step_contact_elements(ctx));
      list.push_back(&elastic_layer);
    }
    void
      after_solve(StepContext<dim> &ctx) override;
    void
      after_update(StepContext<dim> &ctx) override;
    void
      add_statistics(const StepContext<dim> &ctx,
                     Statistics             &row) const override;
    void
      write_summary(const StepContext<dim> &ctx,
                    std::ostream           &out) const override;
    void
      fill_summary(const StepContext<dim> &, RunSummary<dim> &s) const override
    {
      ExcavationSummary e;
      e.wear_volume      = wear_total;
      e.excavated_volume = excavated_total;
      e.removed_volume   = removed_volume;
      e.removed_mass     = removed_mass;
      e.shaped_volume    = shaped_total;
      for (const auto &t : tools)
        e.tool_wear_volume.push_back(t.wear_volume);
      s.parts.put(std::move(e));
    }
    void
      lend(TypedParts &parts) const override
    {
      parts.lend(static_cast<const ExcavationVolumes &>(*this));
    }
    double
      removed_volume_physical() const override
    {
      double volume = 0.;
      for (unsigned int b = 0; b < bodies.size(); ++b)
        if (followed[b] && excavated_total[b] > 0.)
          volume +=
            removed_volume[b] * excavated_physical[b] / excavated_total[b];
      return volume;
    }
    void
      declare_checkpoint(CheckpointItems &items) override;

  private:
    static void
      declare_body_entries(ParameterHandler &prm);
    static void
      parse_body(ParameterHandler    &prm,
                 const unsigned int   b,
                 BodyExcavation<dim> &e);

    /// The report's tool-change prediction (Admissible wear volume).
    void
      write_tool_changes(const StepContext<dim> &ctx, std::ostream &out) const;
    /// after_solve, first: the volume the new mesh no longer covers, booked
    /// to the particles that left at the end of the last step (or to the
    /// mesher's change of the body's volume).
    void
      book_leaving_particles(const StepContext<dim> &ctx);
    /// after_solve: the body each particle touches (the other side of its
    /// contact elements, by carried area) and the tool (1-based, 0: none)
    /// of that element's node on the other side with the largest share.
    void
      find_contact_partners(const StepContext<dim>    &ctx,
                            std::vector<unsigned int> &partner,
                            std::vector<std::uint8_t> &partner_tool) const;
    /// after_solve, last: the step's volumes into the totals, each tool's
    /// path, peaks and impulses.
    void
      book_step_totals(const double               dt,
                       const std::vector<double> &speed_weighted,
                       const std::vector<double> &force_sum);

    /// tool[p] for every particle from its initial position
    void
      assign_tools(ParticleCloud<dim> &cloud) const;

    /// One tool: a region of a body, or the whole body.
    struct Tool
    {
      unsigned int body = 0;
      std::string  region; ///< its description ("whole body")
      // this step
      Tensor<1, dim> normal_force, tangential_force;
      double         wear_rate = 0.;
      // accumulated
      double wear_volume = 0., wear_physical = 0., sliding_distance = 0.;
      double peak_normal = 0., normal_impulse = 0.; ///< max |F_N|, int |F_N|
      double peak_tangential = 0., tangential_impulse = 0.;
      double contact_time = 0.; ///< time with |F_N| > 0, s
      /// int sum_p |F_N| |v_t| dt over the tool's particles: the F_N g_T of
      /// Eqs. (22)-(25) from the tool's side, N m (N m/m in 2D)
      double force_path = 0.;
      /// The volume this tool excavated from the bodies it touched (by its
      /// body's law), and the F_N g_T of those particles, from the ground's
      /// side: its Eqs. (23)/(25) are excavated = K/S x this (x 1/(1-d)).
      double excavated_volume = 0., excavation_force_path = 0.;
    };

    bool                             on = false, any_law = false;
    std::vector<BodyExcavation<dim>> bodies;
    /// Archard law of each material (null: it does not wear).
    std::vector<std::unique_ptr<VolumeLossLaw>> archard;
    std::vector<bool>                           followed, layer;
    ElasticLayer<dim>                           elastic_layer;
    /// Some law acting on the body runs at a factor other than 1.
    std::vector<bool> accelerated;
    std::vector<Tool> tools;
    /// The first rigid-motion condition that moves particles of each body
    /// (-1: none): the drive whose advance the tool-change prediction uses.
    std::vector<int> drive_condition;
    /// First tool of each body (tools of body b: [first, first + n)).
    std::vector<unsigned int> first_tool, n_tools;

    // per body, accumulated (checkpointed)
    std::vector<double> wear_total, excavated_total, wear_physical,
      excavated_physical, removed_volume, removed_mass, shaped_total,
      removed_particles, initial_volume, removed_share;
    /// The particles flagged at the end of the last step, per body: their
    /// number, tributary volume and mass, and the body's volume then (their
    /// volume is booked when they have left, as the drop of the mesh).
    std::vector<double> leaving_count, leaving_share, leaving_mass,
      volume_before;
    /// The tributary volume of the particles the damage module releases at
    /// the same time (their share of the drop is the damage module's).
    std::vector<double> leaving_damaged;
    /// The volume that left with the particles the damage module released
    /// (the drop of the mesh), and the change of the body's volume by the
    /// mesher in steps where no particle left, m^dim.
    std::vector<double> damage_removed, mesh_change;
    /// int sum |F_N| |v_t| dt over the particles of the body a tool
    /// excavated: Eq. (23)/(25) without K, S and 1 / (1 - d), N m.
    std::vector<double> excavation_force_path;
    // per body, this step
    std::vector<double> wear_step, excavated_step, body_volume;
    double              elapsed = 0.; ///< simulated time so far, s

    // the fields, taken at initialize (a resume reads a checkpoint into the
    // same field objects: read_checkpoint)
    std::vector<double> *wear_field = nullptr, *excavated_field = nullptr,
                        *shaped_field       = nullptr;
    std::vector<std::uint8_t>   *tool_field = nullptr, *removal_field = nullptr;
    std::vector<Tensor<1, dim>> *origin_field = nullptr;
    /// The room's marks of the particles about to leave.
    std::optional<ReleaseMarks<dim>> marks;
    /// Debris particles of each body (out of its mesh) now.
    std::vector<double> debris_count;
  };
} // namespace pfem
