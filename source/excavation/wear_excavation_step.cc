// The excavation module's hooks of a step (wear_excavation_module.h):
// removal and debris before the mesh, the volumes of Eqs. (22)-(29) after
// the solve, the shaping and the books after the update.
#include "wear_excavation_module.h"

namespace pfem
{
  template <int dim>
  void
    WearExcavation<dim>::before_mesh(StepContext<dim> &ctx)
  {
    ParticleCloud<dim> &cloud = ctx.cloud;
    // debris that is farther than h from where it left may rejoin its body
    if (origin_field != nullptr)
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (cloud.has_flag(p, ParticleFlags::detached) &&
            (cloud.position[p] - Point<dim>((*origin_field)[p])).norm() >
              cloud.alpha_size[p])
          cloud.set_flag(p, ParticleFlags::detached, false);
    // Box 4 step 7a: the excavated particles leave (deleted, or as debris)
    std::vector<bool> remove(cloud.size(), false);
    bool              some = false;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if (marks->excavated[p] != 0)
        {
          if (!bodies[cloud.body[p]].debris)
            {
              remove[p] = some = true;
              continue;
            }
          marks->excavated[p] = 0;
          cloud.set_flag(p, ParticleFlags::detached, true);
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
      if (cloud.has_flag(p, ParticleFlags::detached))
        debris_count[cloud.body[p]] += 1.;
    // inserted particles get their tool; the removal marks are old
    assign_tools(cloud);
    std::fill(removal_field->begin(), removal_field->end(), 0);
  }

  template <int dim>
  void
    WearExcavation<dim>::book_leaving_particles(const StepContext<dim> &ctx)
  {
    const ParticleCloud<dim> &cloud = ctx.cloud;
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
  }

  template <int dim>
  void
    WearExcavation<dim>::find_contact_partners(
      const StepContext<dim>    &ctx,
      std::vector<unsigned int> &partner,
      std::vector<std::uint8_t> &partner_tool) const
  {
    const unsigned int n = ctx.cloud.size();
    // the body each particle touches: the other side of its contact
    // elements, by carried area
    // and the tool (1-based, 0: none) of that element's node on the other
    // side that carries the largest share
    partner.assign(n, numbers::invalid_unsigned_int);
    partner_tool.assign(n, 0);
    std::vector<double> weight(n, 0.);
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
  }

  template <int dim>
  void
    WearExcavation<dim>::book_step_totals(
      const double               dt,
      const std::vector<double> &speed_weighted,
      const std::vector<double> &force_sum)
  {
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
  }

  template <int dim>
  void
    WearExcavation<dim>::after_solve(StepContext<dim> &ctx)
  {
    ParticleCloud<dim>          &cloud = ctx.cloud;
    const unsigned int           n     = cloud.size();
    const ContactFieldsView<dim> contact(cloud);
    book_leaving_particles(ctx);
    std::vector<unsigned int> partner;
    std::vector<std::uint8_t> partner_tool;
    find_contact_partners(ctx, partner, partner_tool);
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
        // presses the particle into its body (for the tool's mean sliding
        // speed). At the edge of a contact zone a gap share of the other
        // sign can pull a particle outwards (the projection of the opposite
        // node falls beyond the facet, Eq. 12): that is no load.
        const double F_N = (contact.normal_force[p] * cloud.normal[p] <= 0.) ?
                             contact.normal_force[p].norm() :
                             0.;
        // F_N v_t of Eq. (27), element by element: both sides of a
        // contact receive the same (ContactFields::slip_power)
        const double       power = contact.slip_power[p];
        const unsigned int b     = cloud.body[p];
        const unsigned int tool  = (*tool_field)[p];
        if (tool > 0)
          {
            Tool &t = tools[tool - 1];
            t.normal_force += contact.normal_force[p];
            t.tangential_force += contact.tangential_force[p];
            speed_weighted[tool - 1] += power;
            force_sum[tool - 1] += F_N;
          }
        if (power == 0. || cloud.has_flag(p, ParticleFlags::prescribed))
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
            const double dV = law.volume_loss_at_power(
              power,
              dt,
              damage ? cloud.internal[p][InternalVariable::damage] : 0.,
              bodies[b].damage_cap);
            (*excavated_field)[p] += dV;
            excavation_force_path[b] += power * dt;
            excavated_step[b] += dV;
            excavated_physical[b] += law.physical_volume_loss(dV);
            if (by_q_tool)
              {
                tools[by - 1].excavated_volume += dV;
                tools[by - 1].excavation_force_path += power * dt;
              }
          }
        else if (archard[cloud.material[p]])
          {
            // Eq. (22) with (27)
            const VolumeLossLaw &law = *archard[cloud.material[p]];
            const double         dV  = law.volume_loss_at_power(power, dt);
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
    book_step_totals(dt, speed_weighted, force_sum);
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
        marks->excavated[p]  = 1;
        (*removal_field)[p]  = 1;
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
      if (marks->damage_released[p] != 0)
        leaving_damaged[cloud.body[p]] += tributary[p];
  }

  // -------------------------------------------------------------------
  // reports
  // -------------------------------------------------------------------

  // the hooks the module's vtable names (wear_excavation.cc makes it)
#define PFEM_INSTANTIATE(d)                                       \
  template void WearExcavation<d>::before_mesh(StepContext<d> &); \
  template void WearExcavation<d>::after_solve(StepContext<d> &); \
  template void WearExcavation<d>::after_update(StepContext<d> &);
  PFEM_INSTANTIATE(2)
  PFEM_INSTANTIATE(3)
#undef PFEM_INSTANTIATE
} // namespace pfem
