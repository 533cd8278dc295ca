// The excavation module's statistics columns and its report at the end of
// a run, with the tool-change prediction (wear_excavation_module.h).
#include "wear_excavation_module.h"

namespace pfem
{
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
    // In 2D the books are per metre of thickness and the laws need
    // Thickness = 1 (setup refuses another): their numbers are those of
    // the 1 m slab, the slab the report's forces, energies and masses are
    // of, so they are written in the slab's units (m^3, kg, N) as in 3D.
    const std::string unit = " m^3";
    for (unsigned int b = 0; b < bodies.size(); ++b)
      if (followed[b])
        {
          out << "wear and excavation of body " << b + 1 << ": worn "
              << wear_total[b] << unit << ", excavated " << excavated_total[b]
              << unit << ", removed " << removed_volume[b] << unit << " ("
              << removed_particles[b] << " particles of tributary volume "
              << removed_share[b] << unit << ", " << removed_mass[b] << " kg)";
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
    const std::string force = " N";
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

  // the hooks the module's vtable names (wear_excavation.cc makes it)
#define PFEM_INSTANTIATE(d)                                               \
  template void WearExcavation<d>::add_statistics(const StepContext<d> &, \
                                                  Statistics &) const;    \
  template void WearExcavation<d>::write_summary(const StepContext<d> &,  \
                                                 std::ostream &) const;
  PFEM_INSTANTIATE(2)
  PFEM_INSTANTIATE(3)
#undef PFEM_INSTANTIATE
} // namespace pfem
