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
// its share of the body's volume it is marked (ReleaseMarks), its volume and
// mass are booked as removed, and it leaves before the next mesh (step 7a).
//
// Per body and per tool the module books the forces, the sliding distance
// and the volumes; the elastic contact layer (§4.3) is the term it adds to
// the step's equations for the bodies it holds (ElasticLayer).
#include "wear_excavation_module.h"

namespace pfem
{
  // -------------------------------------------------------------------
  // parameters
  // -------------------------------------------------------------------

  namespace
  {
    /// Damage cap's default: Eq. (28)'s 1 / (1 - d) at most 100
    constexpr double default_damage_cap = 0.99;
  } // namespace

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
                      Patterns::Tools::to_string(default_damage_cap),
                      Patterns::Double(),
                      "Eq. (28) divides the excavation rate of a ground "
                      "particle by 1 - d with d capped at this value, in "
                      "[0, 1) (at d = 1 the rate is infinite; a surface "
                      "particle at its Release damage is released by the "
                      "damage module). An entry of the excavated (ground) "
                      "body: on a tool, a body with an Excavation law, any "
                      "other value than the default is an error.");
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
    // Eq. (28) caps the damage of the ground a tool excavates; a body with
    // a law is a tool and is never excavated by one, so a cap set here
    // would be read nowhere (a setting meant for the ground)
    if (e.damage_cap != default_damage_cap)
      throw InputError(body_path(b, "Damage cap"),
                       "acts on the ground a tool excavates (Eq. 28), but "
                       "this body is a tool (Excavation law = " +
                         law +
                         ") and is never excavated by one: set it in the "
                         "Wear and excavation section of the excavated "
                         "body");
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
    marks.emplace(cloud);
    elastic_layer.set_bodies(layer);
    assign_tools(cloud);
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
