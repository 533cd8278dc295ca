// The wear and excavation step module (§4, Eqs. 22-29, Box 4 steps 5, 6b
// and 7a).
//
// After each converged step (end of Box 4 step 5) every surface particle in
// contact loses the volume of Eq. (27) over the step: by the excavation law
// of the body it touches when that body is a tool (drag pick, disc cutter;
// divided by 1 - d on damaged rock, Eq. 28), else by its own material's
// Archard law (Eq. 22). Prescribed particles never lose volume.
//
// After the particle update (step 6b) the loss becomes geometry (Fig. 15):
// optionally the particle moves inward along its normal by the loss over its
// share of the boundary (Surface shaping); when the rest of its loss reaches
// its share of the body's volume it is flagged, its volume and mass are
// booked as removed, and it leaves before the next mesh (step 7a).
//
// Per body and per tool the module books the forces, the sliding distance
// and the volumes; the elastic contact layer (§4.3) is the flag it sets on
// the particles of excavated bodies that touch the contact surface.
#include <pfem/bodies/body.h>
#include <pfem/bodies/drives.h>
#include <pfem/contact/contact.h>
#include <pfem/core/format.h>
#include <pfem/core/input.h>
#include <pfem/core/step_module.h>
#include <pfem/excavation/damage_release.h>
#include <pfem/excavation/elastic_layer.h>
#include <pfem/excavation/excavation_summary.h>
#include <pfem/excavation/wear_laws.h>
#include <pfem/fem/fe_space.h>
#include <pfem/meshing/mesh_topology.h>
#include <pfem/meshing/simplex_geometry.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <ostream>
#include <sstream>

namespace pfem
{
  namespace
  {
    const char *const subsection = "Wear and excavation";

    std::string
      body_path(const unsigned int b, const std::string &entry)
    {
      return "Body " + std::to_string(b + 1) + "/" + subsection + "/" + entry;
    }
  } // namespace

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
    /// Debris particles of each body (out of its mesh) now.
    std::vector<double> debris_count;
  };

  // -------------------------------------------------------------------
  // parameters
  // -------------------------------------------------------------------

  template <int dim>
  void
    WearExcavation<dim>::declare_body_entries(ParameterHandler &prm)
  {
    prm.declare_entry("Excavation law",
                      "none",
                      Patterns::Selection("none|drag pick|disc cutter"),
                      "The law by which this body, a tool, excavates the "
                      "bodies it touches (§4.2): 'drag pick' (Eqs. 23-24: "
                      "K_dp |F_N| g_T / H_dp) or 'disc cutter' (Eqs. 25-26: "
                      "K_d |F_N| g_T / UCS), both divided by 1 - d on "
                      "damaged ground (Eq. 28). Where it applies it "
                      "replaces the ground's own Archard wear. 'none': the "
                      "body is not a tool.");
    prm.declare_entry("Excavation coefficient",
                      "",
                      Patterns::Anything(),
                      "K_dp (drag pick) or K_d (disc cutter), -: one "
                      "value for the whole body, or one per tool "
                      "separated by | in the order of Tools (the paper's "
                      "K_d assigned for each disc; a particle of the body "
                      "outside every tool excavates with the first). "
                      "Empty: from the geometry, K_dp = tan(beta + alpha) "
                      "/ pi (Eq. 24, Clearance angle + Rake angle) or K_d "
                      "= k_p (w + s) / 10^3 (Eq. 26, Penetration "
                      "coefficient, Edge width, Cutter spacing). > 0.");
    prm.declare_entry("Clearance angle",
                      "10",
                      Patterns::Double(),
                      "Drag pick: mean clearance angle beta of the bits "
                      "(Eq. 24), degrees.");
    prm.declare_entry("Rake angle",
                      "0",
                      Patterns::Double(),
                      "Drag pick: mean rake angle alpha of the bits (Eq. "
                      "24), degrees; beta + alpha in [0, 90).");
    prm.declare_entry("Rock hardness",
                      "0",
                      Patterns::Double(),
                      "Drag pick: hardness H_dp of the excavated ground "
                      "(Eq. 23), Pa. Required (> 0) with 'drag pick'.");
    prm.declare_entry("Rock compressive strength",
                      "0",
                      Patterns::Double(),
                      "Disc cutter: uniaxial compressive strength UCS of "
                      "the excavated ground (Eq. 25), Pa. Required (> 0) "
                      "with 'disc cutter'.");
    prm.declare_entry("Penetration coefficient",
                      "3940",
                      Patterns::Double(),
                      "Disc cutter: k_p of Eq. (26), - (3940 for hard "
                      "rock).");
    prm.declare_entry("Edge width",
                      "0.02",
                      Patterns::Double(),
                      "Disc cutter: mean disc edge width w of Eq. (26), m.");
    prm.declare_entry("Cutter spacing",
                      "0.08",
                      Patterns::Double(),
                      "Disc cutter: mean spacing s of the discs (Eq. 26), "
                      "m.");
    prm.declare_entry("Excavation acceleration factor",
                      "1",
                      Patterns::Double(),
                      "The excavation rate of this tool's law is multiplied "
                      "by this factor (> 0) to reach a given excavated "
                      "volume in less simulated time; the run reports the "
                      "simulated volume and the physical estimate, volume / "
                      "factor (doc/theory.md §4.5).");
    prm.declare_entry("Wear acceleration factor",
                      "1",
                      Patterns::Double(),
                      "The Archard wear rate of this body's materials "
                      "(Material/Wear coefficient) is multiplied by this "
                      "factor (> 0); reported as for the excavation factor.");
    prm.declare_entry("Damage cap",
                      "0.99",
                      Patterns::Double(),
                      "Eq. (28) divides the excavation rate of a ground "
                      "particle by 1 - d with d capped at this value, in "
                      "[0, 1) (at d = 1 the rate is infinite; a surface "
                      "particle at its Release damage is released by the "
                      "damage module).");
    prm.declare_entry("Elastic contact layer",
                      "auto",
                      Patterns::Selection("auto|true|false"),
                      "§4.3: the elements of this body touching the active "
                      "contact surface keep the damage they have (elastic "
                      "with frozen damage); it enters Eq. (28) when the "
                      "front reaches it. auto: on for a body with a damage "
                      "law that an excavation law acts on.");
    prm.declare_entry("Surface shaping",
                      "false",
                      Patterns::Bool(),
                      "Fig. 15: move a surface particle inward along its "
                      "normal by its lost volume over its share of the "
                      "boundary, at most Shaping limit times h per step; "
                      "the volume shaped away is booked as removed and not "
                      "counted again for the release.");
    prm.declare_entry("Shaping limit",
                      "0.1",
                      Patterns::Double(),
                      "The largest inward move of a particle by Surface "
                      "shaping in one step, times its alpha size h; in (0, "
                      "0.5].");
    prm.declare_entry("Removed particles",
                      "delete",
                      Patterns::Selection("delete|debris"),
                      "What becomes of a particle of this body whose lost "
                      "volume reached its share of the body: 'delete' "
                      "(it leaves the domain), or 'debris' (§2.1: it stays "
                      "as a free particle out of the body's mesh, flying "
                      "under gravity with its velocity; once it is farther "
                      "than its alpha size h from where it left, the mesher "
                      "may take it back into its body, never into another "
                      "body). Its volume and mass are booked as removed "
                      "either way.");
    prm.declare_entry(
      "Admissible wear volume",
      "0",
      Patterns::Double(0.),
      "Tool-change prediction (Fig. 28): the worn volume of one tool of "
      "this body (m^3; m^2 in 2D, as the worn volumes) at which it must be "
      "changed, at the physical rate (worn volume / Wear acceleration "
      "factor). The report at the end gives, for every tool of the body, "
      "the time and the advance of the body's drive (its first rigid-motion "
      "condition) at which it reaches this volume at the mean wear rate of "
      "the run; the CSV gets tool_<k>_life_used, the share of it worn so "
      "far. 0: no prediction.");
    prm.declare_entry("Planned advance",
                      "0",
                      Patterns::Double(0.),
                      "With Admissible wear volume: the length of drive "
                      "(tunnel) to plan for, m; the report adds how many "
                      "times each tool must be changed over it. 0: none.");
    prm.declare_entry("Tools",
                      "",
                      Patterns::Anything(),
                      "Split the body into tools (each pick, each disc) for "
                      "the per-tool forces and wear, separated by '|': "
                      "regions of the initial positions (box(...), "
                      "ball(...), half-space(...), see Boundary "
                      "condition/Region) or 'physical group(N)', the "
                      "particles of physical group N of the body's Gmsh "
                      "mesh (a vertex shared by two groups belongs to the "
                      "lower number). A particle belongs to the first tool "
                      "that holds it. Empty: a body with an excavation law "
                      "is one tool.");
  }

  template <int dim>
  void
    WearExcavation<dim>::parse_body(ParameterHandler    &prm,
                                    const unsigned int   b,
                                    BodyExcavation<dim> &e)
  {
    const auto positive = [&](const std::string &entry) {
      const double v = prm.get_double(entry);
      if (!(v > 0.))
        throw InputError(body_path(b, entry),
                         "must be > 0, got " + prm.get(entry));
      return v;
    };
    e.wear_acceleration = positive("Wear acceleration factor");
    const double factor = positive("Excavation acceleration factor");
    e.damage_cap        = prm.get_double("Damage cap");
    if (!(e.damage_cap >= 0. && e.damage_cap < 1.))
      throw InputError(body_path(b, "Damage cap"),
                       "must lie in [0, 1), got " + prm.get("Damage cap"));
    e.elastic_layer   = prm.get("Elastic contact layer");
    e.shaping         = prm.get_bool("Surface shaping");
    e.debris          = prm.get("Removed particles") == "debris";
    e.shaping_limit   = prm.get_double("Shaping limit");
    e.admissible_wear = prm.get_double("Admissible wear volume");
    e.planned_advance = prm.get_double("Planned advance");
    if (e.planned_advance > 0. && e.admissible_wear == 0.)
      throw InputError(body_path(b, "Planned advance"),
                       "needs an Admissible wear volume (> 0) of the body");
    if (!(e.shaping_limit > 0. && e.shaping_limit <= 0.5))
      throw InputError(body_path(b, "Shaping limit"),
                       "must lie in (0, 0.5], got " + prm.get("Shaping limit"));
    const std::string tools_text = Utilities::trim(prm.get("Tools"));
    e.tools.clear();
    if (!tools_text.empty())
      for (const std::string &r : Utilities::split_string_list(tools_text, '|'))
        {
          try
            {
              ToolSelector<dim> t;
              t.text                    = Utilities::trim(r);
              const std::string keyword = "physical group(";
              if (t.text.rfind(keyword, 0) == 0 && t.text.back() == ')')
                {
                  t.by_group = true;
                  const std::string number =
                    t.text.substr(keyword.size(),
                                  t.text.size() - keyword.size() - 1);
                  std::size_t used = 0;
                  t.group          = std::stoi(number, &used);
                  if (used != Utilities::trim(number).size() &&
                      used != number.size())
                    throw std::invalid_argument("");
                }
              else
                t.region = Region<dim>::parse(r);
              e.tools.push_back(t);
            }
          catch (const std::logic_error &x)
            {
              throw InputError(body_path(b, "Tools"),
                               "'" + Utilities::trim(r) +
                                 "' is neither a region nor 'physical "
                                 "group(N)'" +
                                 (std::string(x.what()).empty() ?
                                    std::string() :
                                    std::string(": ") + x.what()));
            }
        }

    const std::string law = prm.get("Excavation law");
    e.law.reset();
    e.tool_laws.clear();
    if (law == "none")
      return;
    const std::string coefficient_text =
      Utilities::trim(prm.get("Excavation coefficient"));
    // one value, or one per tool ("300 | 300 | 210")
    std::vector<double> per_tool;
    double              K = 0.;
    try
      {
        if (!coefficient_text.empty())
          {
            const auto values =
              Utilities::split_string_list(coefficient_text, '|');
            for (const std::string &v : values)
              {
                const std::string value = Utilities::trim(v);
                std::size_t       used  = 0;
                double            x     = 0.;
                try
                  {
                    x = std::stod(value, &used);
                  }
                catch (const std::logic_error &)
                  {
                    used = std::string::npos;
                  }
                if (used != value.size())
                  throw InputError(body_path(b, "Excavation coefficient"),
                                   "'" + value + "' is not a number");
                if (!(x > 0.))
                  throw InputError(body_path(b, "Excavation coefficient"),
                                   "must be > 0, got " + value);
                per_tool.push_back(x);
              }
            if (per_tool.size() > 1 && per_tool.size() != e.tools.size())
              throw InputError(
                body_path(b, "Excavation coefficient"),
                "lists " + std::to_string(per_tool.size()) +
                  " values; give one, or one per tool (Tools lists " +
                  std::to_string(e.tools.size()) + ")");
            K = per_tool[0];
          }
        else if (law == "drag pick")
          K = drag_pick_coefficient(prm.get_double("Clearance angle"),
                                    prm.get_double("Rake angle"));
        else
          K = disc_cutter_coefficient(prm.get_double("Penetration coefficient"),
                                      prm.get_double("Edge width"),
                                      prm.get_double("Cutter spacing"));
      }
    catch (const std::invalid_argument &x)
      {
        if (!coefficient_text.empty())
          throw InputError(body_path(b, "Excavation coefficient"),
                           "'" + coefficient_text + "' is not a number");
        throw InputError(
          body_path(b, law == "drag pick" ? "Clearance angle" : "Edge width"),
          x.what());
      }
    if (!(K > 0.))
      throw InputError(
        body_path(b, law == "drag pick" ? "Clearance angle" : "Edge width"),
        "gives an excavation coefficient of 0; the law would "
        "excavate nothing");
    const std::string strength_entry =
      law == "drag pick" ? "Rock hardness" : "Rock compressive strength";
    const double S = prm.get_double(strength_entry);
    if (!(S > 0.))
      throw InputError(body_path(b, strength_entry),
                       "must be > 0 (Pa) for the " + law + " law, got " +
                         prm.get(strength_entry));
    e.law = create_excavation_law(law, K, S, factor);
    if (per_tool.size() > 1)
      for (const double k : per_tool)
        e.tool_laws.push_back(create_excavation_law(law, k, S, factor));
  }

  // -------------------------------------------------------------------
  // set-up
  // -------------------------------------------------------------------

  template <int dim>
  void
    WearExcavation<dim>::assign_tools(ParticleCloud<dim> &cloud) const
  {
    std::vector<std::uint8_t> &tool = *tool_field;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      {
        const unsigned int b = cloud.body[p];
        tool[p]              = 0;
        if (n_tools[b] == 0)
          continue;
        if (bodies[b].tools.empty())
          tool[p] = first_tool[b] + 1;
        else
          for (unsigned int k = 0; k < bodies[b].tools.size(); ++k)
            if (bodies[b].tools[k].holds(cloud, p))
              {
                tool[p] = first_tool[b] + k + 1;
                break;
              }
      }
  }

  template <int dim>
  void
    WearExcavation<dim>::initialize(StepContext<dim> &ctx)
  {
    const unsigned int n_bodies = ctx.model.n_bodies;
    // a law needs something to touch
    for (unsigned int b = 0; b < n_bodies; ++b)
      if (bodies[b].law != nullptr)
        {
          if (!run_contact(ctx.model).get_parameters().enabled)
            throw InputError(body_path(b, "Excavation law"),
                             "acts through contact, but Contact/Enabled is "
                             "false: the tool would never touch the ground");
          if (n_bodies < 2)
            throw InputError(body_path(b, "Excavation law"),
                             "acts on the other bodies the tool touches, "
                             "but the input has only one body");
        }
    // the tools
    tools.clear();
    first_tool.assign(n_bodies, 0);
    n_tools.assign(n_bodies, 0);
    for (unsigned int b = 0; b < n_bodies; ++b)
      {
        first_tool[b] = tools.size();
        if (!bodies[b].tools.empty())
          n_tools[b] = bodies[b].tools.size();
        else if (bodies[b].law != nullptr)
          n_tools[b] = 1;
        if (tools.size() + n_tools[b] > 255)
          throw InputError(body_path(b, "Tools"), "more than 255 tools");
        for (unsigned int k = 0; k < n_tools[b]; ++k)
          {
            Tool t;
            t.body   = b;
            t.region = bodies[b].tools.empty() ? std::string("whole body") :
                                                 bodies[b].tools[k].text;
            tools.push_back(t);
          }
      }

    // the fields (doc/theory.md §4.4)
    ParticleCloud<dim> &cloud = ctx.cloud;
    ContactFields<dim>  contact(cloud); // declared by contact; here for order
    (void)contact;
    ParticleFieldDescription d;
    d.owner         = "excavation";
    d.on_insertion  = OnInsertion::zero;
    d.name          = "wear_volume";
    wear_field      = &cloud.template declare_field<double>(d);
    d.name          = "excavated_volume";
    excavated_field = &cloud.template declare_field<double>(d);
    shaped_field    = nullptr;
    for (const auto &e : bodies)
      if (e.shaping && shaped_field == nullptr)
        {
          d.name       = "shaped_volume";
          shaped_field = &cloud.template declare_field<double>(d);
        }
    origin_field = nullptr;
    for (const auto &e : bodies)
      if (e.debris && origin_field == nullptr)
        {
          ParticleFieldDescription o = d;
          o.name                     = "debris_origin";
          o.output                   = false;
          origin_field = &cloud.template declare_field<Tensor<1, dim>>(o);
        }
    d.checkpoint  = false; // recomputed from the initial positions
    d.name        = "tool";
    tool_field    = &cloud.template declare_field<std::uint8_t>(d);
    d.name        = "excavation_removal";
    removal_field = &cloud.template declare_field<std::uint8_t>(d);
    assign_tools(cloud);
    for (unsigned int p = 0; p < cloud.size(); ++p)
      cloud.set_flag(p, ParticleFlags::elastic_layer, layer[cloud.body[p]]);
    drive_condition =
      drive_conditions(ctx.model.conditions, cloud, bodies.size());
    // a tool region that selects nothing is a mistake of the input
    std::vector<unsigned int> count(tools.size(), 0);
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if ((*tool_field)[p] > 0)
        ++count[(*tool_field)[p] - 1];
    for (unsigned int k = 0; k < tools.size(); ++k)
      if (count[k] == 0)
        throw InputError(body_path(tools[k].body, "Tools"),
                         "the tool region '" + tools[k].region +
                           "' holds no particle of the body");

    for (auto *v :
         {&wear_total,         &excavated_total,   &wear_physical,
          &excavated_physical, &removed_volume,    &removed_mass,
          &shaped_total,       &removed_particles, &initial_volume,
          &removed_share,      &leaving_count,     &leaving_share,
          &leaving_mass,       &volume_before,     &leaving_damaged,
          &damage_removed,     &mesh_change,       &wear_step,
          &excavated_step,     &body_volume,       &excavation_force_path,
          &debris_count})
      v->assign(n_bodies, 0.);
    elapsed = 0.;
  }

  template <int dim>
  void
    WearExcavation<dim>::write_header(const StepContext<dim> &,
                                      std::ostream &out) const
  {
    for (unsigned int b = 0; b < bodies.size(); ++b)
      {
        const auto &e = bodies[b];
        if (e.law)
          out << "  body " << b + 1 << " excavates by the " << e.law->name()
              << " law (" << e.law->equation() << "): K = " <<
            [&] {
              if (e.tool_laws.empty())
                return Utilities::to_string(e.law->coefficient());
              std::string list;
              for (const auto &l : e.tool_laws)
                list += (list.empty() ? "" : " | ") +
                        Utilities::to_string(l->coefficient());
              return list + " (per tool)";
            }()
              << ", strength = " << e.law->strength() << " Pa"
              << (e.law->acceleration() != 1. ?
                    ", acceleration factor " +
                      Utilities::to_string(e.law->acceleration()) :
                    std::string())
              << "\n";
        for (const unsigned int m : {2 * b, 2 * b + 1})
          if (m < archard.size() && archard[m])
            out << "  body " << b + 1 << (m % 2 ? " (region material)" : "")
                << " wears by Archard (Eq. 22): k = "
                << archard[m]->coefficient()
                << ", H = " << archard[m]->strength() << " Pa"
                << (archard[m]->acceleration() != 1. ?
                      ", acceleration factor " +
                        Utilities::to_string(archard[m]->acceleration()) :
                      std::string())
                << "\n";
        if (layer[b])
          out << "  body " << b + 1 << ": elastic contact layer (§4.3)\n";
      }
  }

  // -------------------------------------------------------------------
  // the step
  // -------------------------------------------------------------------

  template <int dim>
  void
    WearExcavation<dim>::before_mesh(StepContext<dim> &ctx)
  {
    ParticleCloud<dim> &cloud = ctx.cloud;
    // debris that is farther than h from where it left may rejoin its body
    if (origin_field != nullptr)
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (cloud.has_flag(p, ParticleFlags::debris) &&
            (cloud.position[p] - Point<dim>((*origin_field)[p])).norm() >
              cloud.alpha_size[p])
          cloud.set_flag(p, ParticleFlags::debris, false);
    // Box 4 step 7a: the excavated particles leave (deleted, or as debris)
    std::vector<bool> remove(cloud.size(), false);
    bool              some = false;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if (cloud.has_flag(p, ParticleFlags::excavated))
        {
          if (!bodies[cloud.body[p]].debris)
            {
              remove[p] = some = true;
              continue;
            }
          cloud.set_flag(p, ParticleFlags::excavated, false);
          cloud.set_flag(p, ParticleFlags::debris, true);
          (*origin_field)[p]    = cloud.position[p];
          (*wear_field)[p]      = 0.;
          (*excavated_field)[p] = 0.;
          if (shaped_field != nullptr)
            (*shaped_field)[p] = 0.;
        }
    if (some)
      cloud.remove_particles(remove);
    std::fill(debris_count.begin(), debris_count.end(), 0.);
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if (cloud.has_flag(p, ParticleFlags::debris))
        debris_count[cloud.body[p]] += 1.;
    // inserted particles get their tool; the removal marks are old
    assign_tools(cloud);
    std::fill(removal_field->begin(), removal_field->end(), 0);
    // §4.3: the bodies with an elastic contact layer (the mechanics
    // freezes the damage of their elements at the step's contact surface)
    for (unsigned int p = 0; p < cloud.size(); ++p)
      cloud.set_flag(p, ParticleFlags::elastic_layer, layer[cloud.body[p]]);
  }

  template <int dim>
  void
    WearExcavation<dim>::after_solve(StepContext<dim> &ctx)
  {
    ParticleCloud<dim>          &cloud = ctx.cloud;
    const unsigned int           n     = cloud.size();
    const ContactFieldsView<dim> contact(cloud);
    // What the new mesh (built on the same positions as the last step's
    // end) no longer covers. When particles left (flagged at the end of the
    // last step, by this module or the damage module), the drop is theirs:
    // their share and what the alpha shape trimmed around the gap they
    // left, split between the two by their tributary volumes. Otherwise it
    // is the mesher's own change of the body's volume (alpha shape, Box 2).
    for (unsigned int b = 0; b < leaving_count.size(); ++b)
      {
        const double drop = volume_before[b] - ctx.topology->volume(cloud, b);
        const double leaving = leaving_share[b] + leaving_damaged[b];
        if (leaving > 0.)
          {
            const double mine = leaving_damaged[b] > 0. ?
                                  drop * leaving_share[b] / leaving :
                                  drop;
            removed_volume[b] += mine;
            if (leaving_share[b] > 0.)
              removed_mass[b] += leaving_mass[b] * mine / leaving_share[b];
            damage_removed[b] += drop - mine;
            removed_particles[b] += leaving_count[b];
            removed_share[b] += leaving_share[b];
          }
        else if (std::abs(drop) > volume_round_off * volume_before[b])
          mesh_change[b] -= drop;
        leaving_count[b] = leaving_share[b] = leaving_mass[b] = 0.;
        leaving_damaged[b]                                    = 0.;
      }
    // the body each particle touches: the other side of its contact
    // elements, by carried area
    // and the tool (1-based, 0: none) of that element's node on the other
    // side that carries the largest share
    std::vector<unsigned int> partner(n, numbers::invalid_unsigned_int);
    std::vector<std::uint8_t> partner_tool(n, 0);
    std::vector<double>       weight(n, 0.);
    for (const auto &e : step_contact_elements(ctx))
      for (unsigned int k = 0; k <= dim; ++k)
        {
          const unsigned int p = e.nodes[k];
          const double       w = e.area * std::abs(e.share[k]);
          if (w > weight[p])
            {
              weight[p]      = w;
              partner[p]     = e.on_side_b[k] ? e.body_a : e.body_b;
              double largest = -1.;
              for (unsigned int j = 0; j <= dim; ++j)
                if (e.on_side_b[j] != e.on_side_b[k] &&
                    std::abs(e.share[j]) > largest)
                  {
                    largest         = std::abs(e.share[j]);
                    partner_tool[p] = (*tool_field)[e.nodes[j]];
                  }
            }
        }

    std::fill(wear_step.begin(), wear_step.end(), 0.);
    std::fill(excavated_step.begin(), excavated_step.end(), 0.);
    for (auto &t : tools)
      {
        t.normal_force     = Tensor<1, dim>();
        t.tangential_force = Tensor<1, dim>();
        t.wear_rate        = 0.;
      }
    std::vector<double> speed_weighted(tools.size(), 0.),
      force_sum(tools.size(), 0.);
    const double dt = ctx.dt;
    for (unsigned int p = 0; p < n; ++p)
      {
        // F_N: the particle's assembled normal contact force, when it
        // presses the particle into its body. At the edge of a contact
        // zone a gap share of the other sign can pull a particle outwards
        // (the projection of the opposite node falls beyond the facet,
        // Eq. 12): that is no load on the surface and wears nothing.
        const double F_N = (contact.normal_force[p] * cloud.normal[p] <= 0.) ?
                             contact.normal_force[p].norm() :
                             0.;
        const double v_t = contact.sliding_velocity[p].norm();
        const unsigned int b    = cloud.body[p];
        const unsigned int tool = (*tool_field)[p];
        if (tool > 0)
          {
            Tool &t = tools[tool - 1];
            t.normal_force += contact.normal_force[p];
            t.tangential_force += contact.tangential_force[p];
            speed_weighted[tool - 1] += F_N * v_t;
            force_sum[tool - 1] += F_N;
          }
        if (F_N == 0. || v_t == 0. ||
            cloud.has_flag(p, ParticleFlags::prescribed))
          continue;
        const unsigned int q = partner[p];
        const bool         by_tool =
          q < bodies.size() && q != b && bodies[q].law && !bodies[b].law;
        if (by_tool)
          {
            // Eqs. (23)/(25) with (27)-(29), by the law of the tool that
            // touches p
            // (tool_laws: none, or one per tool of q)
            const unsigned int   by        = partner_tool[p];
            const bool           by_q_tool = by > 0 && tools[by - 1].body == q;
            const VolumeLossLaw &law =
              by_q_tool && !bodies[q].tool_laws.empty() ?
                *bodies[q].tool_laws[by - 1 - first_tool[q]] :
                *bodies[q].law;
            const bool damage =
              ctx.model.materials[cloud.material[p]]->has_damage();
            const double dV =
              law.volume_loss(F_N,
                              v_t,
                              dt,
                              damage ?
                                cloud.internal[p][InternalVariable::damage] :
                                0.,
                              bodies[b].damage_cap);
            (*excavated_field)[p] += dV;
            excavation_force_path[b] += F_N * v_t * dt;
            excavated_step[b] += dV;
            excavated_physical[b] += law.physical_volume_loss(dV);
            if (by_q_tool)
              {
                tools[by - 1].excavated_volume += dV;
                tools[by - 1].excavation_force_path += F_N * v_t * dt;
              }
          }
        else if (archard[cloud.material[p]])
          {
            // Eq. (22) with (27)
            const VolumeLossLaw &law = *archard[cloud.material[p]];
            const double         dV  = law.volume_loss(F_N, v_t, dt);
            (*wear_field)[p] += dV;
            wear_step[b] += dV;
            wear_physical[b] += law.physical_volume_loss(dV);
            if (tool > 0)
              {
                tools[tool - 1].wear_rate += dV / dt;
                tools[tool - 1].wear_volume += dV;
                tools[tool - 1].wear_physical += law.physical_volume_loss(dV);
              }
          }
      }
    for (unsigned int b = 0; b < bodies.size(); ++b)
      {
        wear_total[b] += wear_step[b];
        excavated_total[b] += excavated_step[b];
      }
    for (unsigned int k = 0; k < tools.size(); ++k)
      {
        Tool &t = tools[k];
        // the tool's path: the force-weighted mean sliding speed of its
        // particles, so that k |F_N| g_T / H is the tool's Eq. (22)
        if (force_sum[k] > 0.)
          {
            t.sliding_distance += speed_weighted[k] / force_sum[k] * dt;
            t.force_path += speed_weighted[k] * dt;
            t.contact_time += dt;
          }
        const double fn = t.normal_force.norm(), ft = t.tangential_force.norm();
        t.peak_normal     = std::max(t.peak_normal, fn);
        t.peak_tangential = std::max(t.peak_tangential, ft);
        t.normal_impulse += fn * dt;
        t.tangential_impulse += ft * dt;
      }
    elapsed += dt;
  }

  template <int dim>
  void
    WearExcavation<dim>::after_update(StepContext<dim> &ctx)
  {
    ParticleCloud<dim> &cloud = ctx.cloud;
    const unsigned int  n     = cloud.size();
    // shaping (Fig. 15): the share of the boundary of each surface particle
    bool any_shaping = false;
    for (const auto &e : bodies)
      any_shaping = any_shaping || e.shaping;
    if (any_shaping)
      {
        // A_patch: the particle's share of its boundary facets projected on
        // its normal, so that moving it by -delta n sweeps delta A_patch (to
        // first order in delta; the facet's area vector A_f is n_f times its
        // measure, the swept volume sum_f (delta n . A_f) / dim)
        std::vector<double> patch(n, 0.);
        for (const auto &face : ctx.topology->boundary_faces)
          {
            std::array<Point<dim>, dim> y;
            for (unsigned int m = 0; m < dim; ++m)
              y[m] = cloud.position[face[m]];
            const Tensor<1, dim> area =
              simplex::facet_normal<dim>(y) * (dim == 3 ? 0.5 : 1.);
            for (const unsigned int p : face)
              patch[p] += std::max(area * cloud.normal[p], 0.) / dim;
          }
        for (unsigned int p = 0; p < n; ++p)
          {
            const unsigned int b = cloud.body[p];
            if (!bodies[b].shaping || patch[p] <= 0. ||
                cloud.has_flag(p, ParticleFlags::prescribed))
              continue;
            const double pending =
              (*wear_field)[p] + (*excavated_field)[p] - (*shaped_field)[p];
            if (pending <= 0.)
              continue;
            const double depth =
              std::min(pending / patch[p],
                       bodies[b].shaping_limit * cloud.alpha_size[p]);
            const Tensor<1, dim> move = -depth * cloud.normal[p];
            cloud.position[p] += move;
            cloud.initial_position[p] += move;
            (*shaped_field)[p] += depth * patch[p];
            shaped_total[b] += depth * patch[p];
          }
      }

    // release (Fig. 15): the loss reached the particle's share of the body
    const std::vector<double> tributary = tributary_volumes(cloud, *ctx.space);
    std::fill(body_volume.begin(), body_volume.end(), 0.);
    for (unsigned int p = 0; p < n; ++p)
      body_volume[cloud.body[p]] += tributary[p];
    std::vector<double> loss(n);
    for (unsigned int p = 0; p < n; ++p)
      loss[p] = (*wear_field)[p] + (*excavated_field)[p] -
                (shaped_field ? (*shaped_field)[p] : 0.);
    for (const unsigned int p :
         volume_released_particles(cloud, tributary, loss))
      {
        const unsigned int b = cloud.body[p];
        cloud.set_flag(p, ParticleFlags::excavated, true);
        (*removal_field)[p] = 1;
        leaving_count[b] += 1.;
        leaving_share[b] += tributary[p];
        leaving_mass[b] += released_mass(
          cloud,
          p,
          ctx.model.materials[cloud.material[p]]->properties().density,
          tributary[p]);
      }
    volume_before = body_volume;
    std::fill(leaving_damaged.begin(), leaving_damaged.end(), 0.);
    for (unsigned int p = 0; p < n; ++p)
      if (cloud.has_flag(p, ParticleFlags::damage_released))
        leaving_damaged[cloud.body[p]] += tributary[p];
  }

  // -------------------------------------------------------------------
  // reports
  // -------------------------------------------------------------------

  template <int dim>
  void
    WearExcavation<dim>::add_statistics(const StepContext<dim> &ctx,
                                        Statistics             &row) const
  {
    const double dt = ctx.dt > 0. ? ctx.dt : 1.;
    for (unsigned int b = 0; b < bodies.size(); ++b)
      if (followed[b])
        {
          const std::string s = "_" + std::to_string(b + 1);
          row.add("wear_volume" + s, wear_total[b]);
          row.add("wear_rate" + s, wear_step[b] / dt);
          row.add("wear_volume_physical" + s, wear_physical[b]);
          row.add("excavated_volume" + s, excavated_total[b]);
          row.add("excavation_rate" + s, excavated_step[b] / dt);
          row.add("excavated_volume_physical" + s, excavated_physical[b]);
          row.add("removed_volume" + s, removed_volume[b]);
          row.add("removed_mass" + s, removed_mass[b]);
          row.add("removed_particles" + s, removed_particles[b]);
          if (bodies[b].debris)
            row.add("debris_particles" + s, debris_count[b]);
          row.add("removed_share_volume" + s, removed_share[b]);
          row.add("damage_removed_volume" + s, damage_removed[b]);
          row.add("mesh_volume_change" + s, mesh_change[b]);
          row.add("excavation_force_path" + s, excavation_force_path[b]);
          row.add("shaped_volume" + s, shaped_total[b]);
          row.add("body_volume" + s, body_volume[b]);
        }
    for (unsigned int k = 0; k < tools.size(); ++k)
      {
        const Tool       &t = tools[k];
        const std::string s = "tool_" + std::to_string(k + 1) + "_";
        row.add(s + "normal_force", t.normal_force.norm());
        row.add(s + "tangential_force", t.tangential_force.norm());
        // the tool's whole contact force in the global axes: for a disc
        // cutter its normal (thrust), rolling and side forces
        const Tensor<1, dim> total = t.normal_force + t.tangential_force;
        for (unsigned int d = 0; d < dim; ++d)
          row.add(s + "force_" + axis_name(d), total[d]);
        row.add(s + "sliding_distance", t.sliding_distance);
        row.add(s + "force_path", t.force_path);
        row.add(s + "wear_volume", t.wear_volume);
        row.add(s + "wear_rate", t.wear_rate);
        if (bodies[t.body].law)
          {
            row.add(s + "excavated_volume", t.excavated_volume);
            row.add(s + "excavation_force_path", t.excavation_force_path);
          }
        if (bodies[t.body].admissible_wear > 0.)
          row.add(s + "life_used",
                  t.wear_physical / bodies[t.body].admissible_wear);
      }
  }

  template <int dim>
  void
    WearExcavation<dim>::write_summary(const StepContext<dim> &ctx,
                                       std::ostream           &out) const
  {
    const std::string unit = " m^" + std::to_string(dim);
    for (unsigned int b = 0; b < bodies.size(); ++b)
      if (followed[b])
        {
          out << "wear and excavation of body " << b + 1 << ": worn "
              << wear_total[b] << unit << ", excavated " << excavated_total[b]
              << unit << ", removed " << removed_volume[b] << unit << " ("
              << removed_particles[b] << " particles of tributary volume "
              << removed_share[b] << unit << ", " << removed_mass[b]
              << (dim == 2 ? " kg/m" : " kg") << ")";
          if (shaped_total[b] > 0.)
            out << ", shaped " << shaped_total[b] << unit;
          out << "\n  volume " << body_volume[b] << unit << " of "
              << initial_volume[b] << unit;
          if (damage_removed[b] != 0.)
            out << ", left with damage-released particles " << damage_removed[b]
                << unit;
          out << ", changed by the mesher " << mesh_change[b] << unit << "\n";
          if (accelerated[b])
            out << "  at the physical rate (/ acceleration factor): worn "
                << wear_physical[b] << unit << ", excavated "
                << excavated_physical[b] << unit << "\n";
        }
    if (tools.empty())
      return;
    // the tools, most worn first
    std::vector<unsigned int> order(tools.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](unsigned a, unsigned c) {
      return tools[a].wear_volume > tools[c].wear_volume;
    });
    const double      T     = elapsed > 0. ? elapsed : 1.;
    const std::string force = dim == 2 ? " N/m" : " N";
    out << "tools, most worn first (forces: mean over the run and peak" << force
        << "; worn volume" << unit << "):\n";
    for (const unsigned int k : order)
      {
        const Tool &t = tools[k];
        out << "  tool " << k + 1 << " (body " << t.body + 1 << ", " << t.region
            << "): normal " << t.normal_impulse / T << " / " << t.peak_normal
            << ", tangential " << t.tangential_impulse / T << " / "
            << t.peak_tangential << ", sliding distance " << t.sliding_distance
            << " m, worn " << t.wear_volume << " (physical " << t.wear_physical
            << "), rate " << t.wear_volume / T << unit << "/s";
        if (bodies[t.body].law)
          out << ", excavated " << t.excavated_volume << unit;
        out << "\n";
      }
    write_tool_changes(ctx, out);
  }

  template <int dim>
  void
    WearExcavation<dim>::write_tool_changes(const StepContext<dim> &ctx,
                                            std::ostream           &out) const
  {
    // the tools of bodies with an admissible volume, soonest change first
    std::vector<unsigned int> order;
    for (unsigned int k = 0; k < tools.size(); ++k)
      if (bodies[tools[k].body].admissible_wear > 0.)
        order.push_back(k);
    if (order.empty())
      return;
    const double T    = elapsed > 0. ? elapsed : 1.;
    const auto   life = [&](const unsigned int k) {
      const double rate = tools[k].wear_physical / T;
      return rate > 0. ? bodies[tools[k].body].admissible_wear / rate :
                           std::numeric_limits<double>::infinity();
    };
    std::stable_sort(order.begin(), order.end(), [&](unsigned a, unsigned c) {
      return life(a) < life(c);
    });
    const std::string unit = " m^" + std::to_string(dim);
    out << "tool changes, soonest first (at the mean physical wear rate of the "
           "run; advance of the body's drive at its mean rate):\n";
    for (const unsigned int k : order)
      {
        const Tool                &t = tools[k];
        const BodyExcavation<dim> &e = bodies[t.body];
        out << "  tool " << k + 1 << " (body " << t.body + 1
            << "): " << 100. * t.wear_physical / e.admissible_wear << " % of "
            << e.admissible_wear << unit << " worn";
        const double L = life(k);
        if (!std::isfinite(L))
          {
            out << ", no wear: no change\n";
            continue;
          }
        out << ", reaches it after " << L << " s (" << L / 3600. << " h)";
        const int c = drive_condition[t.body];
        if (c < 0)
          {
            out << " (no drive: no advance)\n";
            continue;
          }
        const double advance =
          ctx.model.conditions[c].rigid_motion_advance(ctx.time);
        const double rate = ctx.time > 0. ? advance / ctx.time : 0.;
        out << ", at an advance of " << L * rate << " m";
        if (e.planned_advance > 0. && rate > 0.)
          out << "; " << std::floor(e.planned_advance / (L * rate))
              << " changes over the planned " << e.planned_advance << " m";
        out << "\n";
      }
  }

  // -------------------------------------------------------------------
  // checkpoint
  // -------------------------------------------------------------------

  template <int dim>
  void
    WearExcavation<dim>::declare_checkpoint(CheckpointItems &items)
  {
    // per body
    items.add("wear_volume", wear_total);
    items.add("excavated_volume", excavated_total);
    items.add("wear_volume_physical", wear_physical);
    items.add("excavated_volume_physical", excavated_physical);
    items.add("removed_volume", removed_volume);
    items.add("removed_mass", removed_mass);
    items.add("removed_particles", removed_particles);
    items.add("shaped_volume", shaped_total);
    items.add("initial_volume", initial_volume);
    items.add("removed_share", removed_share);
    items.add("damage_removed", damage_removed);
    items.add("mesh_change", mesh_change);
    items.add("excavation_force_path", excavation_force_path);
    items.add("leaving_count", leaving_count);
    items.add("leaving_share", leaving_share);
    items.add("leaving_mass", leaving_mass);
    items.add("volume_before", volume_before);
    items.add("leaving_damaged", leaving_damaged);
    items.add("body_volume", body_volume);
    items.add("wear_step", wear_step);
    items.add("excavated_step", excavated_step);
    items.add("elapsed", elapsed);
    // per tool
    items.add("tool_normal_force", tools, &Tool::normal_force);
    items.add("tool_tangential_force", tools, &Tool::tangential_force);
    items.add("tool_wear_rate", tools, &Tool::wear_rate);
    items.add("tool_wear_volume", tools, &Tool::wear_volume);
    items.add("tool_wear_physical", tools, &Tool::wear_physical);
    items.add("tool_sliding_distance", tools, &Tool::sliding_distance);
    items.add("tool_peak_normal", tools, &Tool::peak_normal);
    items.add("tool_normal_impulse", tools, &Tool::normal_impulse);
    items.add("tool_peak_tangential", tools, &Tool::peak_tangential);
    items.add("tool_tangential_impulse", tools, &Tool::tangential_impulse);
    items.add("tool_contact_time", tools, &Tool::contact_time);
    items.add("tool_force_path", tools, &Tool::force_path);
    items.add("tool_excavated_volume", tools, &Tool::excavated_volume);
    items.add("tool_excavation_force_path",
              tools,
              &Tool::excavation_force_path);
  }

  PFEM_REGISTER_STEP_MODULE(WearExcavation,
                            "excavation",
                            35,
                            35,
                            "tool wear and rock excavation (§4, Eqs. 22-29): "
                            "volume loss, release, surface shaping, per-tool "
                            "forces and wear")
} // namespace pfem
