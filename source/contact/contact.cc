// Contact (§3): the CCM law with Coulomb friction and the per-particle
// results; the detection is in contact_detection.cc, the entries in
// contact_parameters.cc. The formulation is summarised in
// include/pfem/contact/contact.h.
#include <pfem/contact/contact.h>
#include <pfem/core/input.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace pfem
{
  // ---------------------------------------------------------------------
  // setup

  template <int dim>
  void
    Contact<dim>::setup_bodies(const ParticleCloud<dim>  &cloud,
                               const std::vector<double> &moduli)
  {
    bulk_moduli = moduli;
    spacing.assign(moduli.size(), 0.);
    std::vector<std::vector<double>> h(moduli.size());
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if (cloud.body[p] < h.size() && cloud.alpha_size[p] > 0.)
        h[cloud.body[p]].push_back(cloud.alpha_size[p]);
    for (unsigned int b = 0; b < h.size(); ++b)
      if (!h[b].empty())
        {
          auto mid = h[b].begin() + h[b].size() / 2;
          std::nth_element(h[b].begin(), mid, h[b].end());
          spacing[b] = *mid;
        }
  }

  namespace
  {
    /// A body as the initial-gap messages name it: 'name' (and
    /// "(body N)").
    std::string
      body_label(const std::vector<std::string> &names,
                 const unsigned int              b,
                 const bool                      with_number)
    {
      return "'" + (b < names.size() ? names[b] : std::to_string(b + 1)) + "'" +
             (with_number ? " (body " + std::to_string(b + 1) + ")" : "");
    }
  } // namespace

  template <int dim>
  double
    Contact<dim>::prior_gap(const unsigned int body_a,
                            const unsigned int body_b) const
  {
    if (const auto it = rest_distance.find(
          {std::min(body_a, body_b), std::max(body_a, body_b)});
        it != rest_distance.end())
      return it->second;
    return parameters.prior_gap * std::min(spacing[body_a], spacing[body_b]);
  }

  template <int dim>
  std::string
    Contact<dim>::rest_at_initial_gaps(
      const std::vector<ContactElement<dim>> &elements,
      const std::vector<std::string>         &names)
  {
    std::ostringstream lines;
    for (const auto &[pair, c] : initial_closures(elements))
      if (c.gap > 0.) // overlap: check_initial_gaps refuses it
        {
          lines << "  bodies " << body_label(names, pair.first, false)
                << " and " << body_label(names, pair.second, false) << " start "
                << c.gap << " m apart, closer than their prior gap "
                << c.prior_gap
                << " m: that distance is their rest distance "
                   "(Contact/Initial closure = rest)\n";
          rest_distance[pair] = c.gap;
        }
    return lines.str();
  }

  template <int dim>
  std::vector<double>
    Contact<dim>::rest_distance_rows() const
  {
    std::vector<double> rows;
    for (const auto &[pair, gap] : rest_distance)
      rows.insert(rows.end(), {double(pair.first), double(pair.second), gap});
    return rows;
  }

  template <int dim>
  void
    Contact<dim>::restore_rest_distances(const std::vector<double> &rows)
  {
    rest_distance.clear();
    for (std::size_t i = 0; i + 2 < rows.size(); i += 3)
      rest_distance[{static_cast<unsigned int>(rows[i]),
                     static_cast<unsigned int>(rows[i + 1])}] = rows[i + 2];
  }

  // ---------------------------------------------------------------------
  // law

  namespace
  {
    /// The volumetric Hencky energy of Eq. (11) and its derivatives,
    /// psi = K/2 (ln J)^2 for J < 1, zero above. Below J_min the stress
    /// continues linearly (a closed or crossed gap must still push back
    /// with a finite, growing force for Newton to recover).
    constexpr double minimum_jacobian = 0.05;

    void
      contact_law(const double K, const double J, double &sigma, double &dsigma)
    {
      if (J >= 1.)
        {
          sigma = dsigma = 0.;
          return;
        }
      const double j  = std::max(J, minimum_jacobian);
      const double s  = K * std::log(j) / j;              // Cauchy, Eq. (11)
      const double ds = K * (1. - std::log(j)) / (j * j); // d sigma / d J
      sigma           = (J < minimum_jacobian) ? s + ds * (J - j) : s;
      dsigma          = ds;
    }
  } // namespace

  template <int dim>
  ContactResponse<dim>
    Contact<dim>::evaluate(const ContactElement<dim>                 &e,
                           const std::array<Tensor<1, dim>, dim + 1> &du,
                           const bool   with_tangent,
                           const double dt)
  {
    ContactResponse<dim>   r;
    constexpr unsigned int n = dim * (dim + 1);
    if (with_tangent)
      for (auto &row : r.tangent)
        row.fill(0.);

    const Tensor<1, dim> &nn = e.normal;
    // relative motion of side B with respect to side A
    Tensor<1, dim> rel;
    for (unsigned int k = 0; k <= dim; ++k)
      rel += e.share[k] * du[k];
    const double gap = e.gap0 + rel * nn;
    const double J   = gap / e.prior_gap; // Eq. (12): J^n
    r.jacobian       = J;
    r.slip           = rel - (rel * nn) * nn;

    double sigma = 0., dsigma = 0.;
    contact_law(e.bulk_modulus, J, sigma, dsigma);
    if (J >= 1.)
      return r; // Eq. (8): no penetration of the prior gap, no stress

    r.pressure = -sigma;
    // Eq. (11): psi = K/2 (ln J)^2 on the volume a g^ of the element (within
    // the range of the logarithm; beyond it the energy is not reported)
    {
      const double j = std::max(J, minimum_jacobian);
      r.energy =
        e.area * e.prior_gap * 0.5 * e.bulk_modulus * std::log(j) * std::log(j);
    }
    // Eq. (14): f_I = a w_I sigma_c n; tangent a w_I w_J / g^ sigma' n n
    for (unsigned int k = 0; k <= dim; ++k)
      r.force[k] = (e.area * e.share[k] * sigma) * nn;
    const double kn = e.area * dsigma / e.prior_gap;

    // Coulomb friction (Eqs. 15-17) by return mapping: the trial traction
    // adds k_T times the tangential motion of the step to the stick memory;
    // beyond mu p the contact slips and carries mu_d p.
    Tensor<2, dim> Q = unit_symmetric_tensor<dim>();
    Q -= outer_product(nn, nn);
    const Tensor<1, dim> trial =
      e.traction_old + e.tangential_stiffness * r.slip;
    // The slip coefficient: mu_d, or with a decay velocity v_c the
    // transition mu_d + (mu_s - mu_d) exp(-|s| / (v_c dt)) (|s| / dt the
    // sliding speed of the step).
    const double slip_norm = r.slip.norm();
    double       mu_slip = e.dynamic_friction, dmu_dslip = 0.;
    if (e.friction_decay_velocity > 0. && dt > 0.)
      {
        const double scale = e.friction_decay_velocity * dt;
        const double decay = std::exp(-slip_norm / scale);
        mu_slip += (e.static_friction - e.dynamic_friction) * decay;
        dmu_dslip = -(e.static_friction - e.dynamic_friction) * decay / scale;
      }
    const double limit =
      (e.was_slipping ? mu_slip : e.static_friction) * r.pressure;
    const double trial_norm = trial.norm();
    // traction t acts on side B as -t; internal force on node I: a w_I t
    Tensor<1, dim> t;
    Tensor<2, dim> dt_drel; // d t / d rel (rel = sum w_J du_J)
    Tensor<1, dim> dt_dgap; // d t / d gap
    if (trial_norm <= limit || e.tangential_stiffness == 0.)
      {
        t        = (e.tangential_stiffness == 0.) ? Tensor<1, dim>() : trial;
        r.status = ContactStatus::stick;
        dt_drel  = e.tangential_stiffness * Q;
      }
    else
      {
        const Tensor<1, dim> dir = trial / trial_norm;
        const double         mu  = mu_slip;
        t                        = (mu * r.pressure) * dir;
        r.status                 = ContactStatus::slip;
        // d(mu p dir): p = -sigma(J), J = gap / g^
        dt_dgap          = (-mu * dsigma / e.prior_gap) * dir;
        Tensor<2, dim> P = unit_symmetric_tensor<dim>();
        P -= outer_product(dir, dir);
        dt_drel =
          (mu * r.pressure / trial_norm * e.tangential_stiffness) * (P * Q);
        // d mu / d rel = dmu/d|s| s^T Q / |s| (s = Q rel)
        if (dmu_dslip != 0. && slip_norm > 0.)
          dt_drel +=
            outer_product((r.pressure * dmu_dslip) * dir, r.slip / slip_norm);
      }
    if (e.tangential_stiffness == 0. ||
        (e.static_friction == 0. && e.dynamic_friction == 0.))
      {
        // frictionless: no tangential force at all
        t        = Tensor<1, dim>();
        dt_drel  = Tensor<2, dim>();
        dt_dgap  = Tensor<1, dim>();
        r.status = ContactStatus::slip;
      }
    r.traction = t;
    for (unsigned int k = 0; k <= dim; ++k)
      r.force[k] += (e.area * e.share[k]) * t;

    if (with_tangent)
      for (unsigned int I = 0; I <= dim; ++I)
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int K = 0; K <= dim; ++K)
            for (unsigned int b = 0; b < dim; ++b)
              {
                const double wIK = e.share[I] * e.share[K];
                double       v   = kn * wIK * nn[a] * nn[b];
                // tangential: a w_I (dt/drel w_K + dt/dgap w_K n)
                v += e.area * wIK * (dt_drel[a][b] + dt_dgap[a] * nn[b]);
                r.tangent[I * dim + a][K * dim + b] = v;
              }
    (void)n;
    return r;
  }

  template <int dim>
  std::map<std::pair<unsigned int, unsigned int>,
           typename Contact<dim>::InitialClosure>
    Contact<dim>::initial_closures(
      const std::vector<ContactElement<dim>> &elements)
  {
    std::map<std::pair<unsigned int, unsigned int>, InitialClosure> pairs;
    const std::array<Tensor<1, dim>, dim + 1>                       at_rest{};
    for (const auto &e : elements)
      {
        if (e.self ||
            !(e.gap0 < (1. - initial_closure_tolerance) * e.prior_gap))
          continue;
        const std::pair<unsigned int, unsigned int> key{
          std::min(e.body_a, e.body_b), std::max(e.body_a, e.body_b)};
        const bool      first = pairs.find(key) == pairs.end();
        InitialClosure &c     = pairs[key];
        if (first || e.gap0 < c.gap)
          {
            c.gap       = e.gap0;
            c.prior_gap = e.prior_gap;
          }
        c.force += e.area * evaluate(e, at_rest, false).pressure;
      }
    return pairs;
  }

  template <int dim>
  std::string
    Contact<dim>::check_initial_gaps(
      const std::vector<ContactElement<dim>> &elements,
      const std::vector<std::string>         &names) const
  {
    const auto pairs = initial_closures(elements);
    if (pairs.empty())
      return "";
    // an overlapping pair first (refused), else the first pair
    auto closest = pairs.begin();
    for (auto it = pairs.begin(); it != pairs.end(); ++it)
      if (it->second.gap <= 0.)
        {
          closest = it;
          break;
        }
    const auto &[bodies, c] = *closest;
    std::ostringstream why;
    why << "bodies " << body_label(names, bodies.first, true) << " and "
        << body_label(names, bodies.second, true);
    if (c.gap > 0.)
      why << " are " << c.gap << " m apart at t = 0 where they are closest, "
          << "closer than their contact's rest distance, the prior gap "
          << c.prior_gap << " m (" << parameters.prior_gap
          << " times the finer body's median particle size): the contact "
             "would push them apart at once with "
          << c.force << " N. Place them at least " << c.prior_gap
          << " m apart, set Contact/Prior gap below "
          << parameters.prior_gap * c.gap / c.prior_gap
          << ", or set Contact/Initial closure = rest (they then rest "
             "where they start)";
    else
      {
        why << " overlap at t = 0 (a gap of " << c.gap
            << " m where they are closest): move them apart, at least the "
               "prior gap "
            << c.prior_gap << " m";
        throw InputError("Contact/Prior gap", why.str());
      }
    if (pairs.size() > 1)
      why << " (and " << pairs.size() - 1 << " other pairs of bodies)";
    return why.str();
  }

  // ---------------------------------------------------------------------
  // results

  template <int dim>
  ContactSummary<dim>
    Contact<dim>::update_particles(
      const std::vector<ContactElement<dim>> &elements,
      const std::vector<Tensor<1, dim>>      &delta_u,
      const double                            dt,
      ParticleCloud<dim>                     &cloud) const
  {
    ContactSummary<dim> summary;
    summary.body_force.assign(bulk_moduli.size(), Tensor<1, dim>());
    const unsigned int          n = cloud.size();
    std::vector<double>         weight(n, 0.);
    std::vector<Tensor<1, dim>> traction(n), velocity(n);
    std::vector<std::uint8_t>   status(n, ContactStatus::open);
    ContactFields<dim>          fields(cloud);
    std::vector<double>         power(n, 0.);
    double                      gap_weight = 0.;
    for (unsigned int p = 0; p < n; ++p)
      {
        fields.normal_force[p]     = Tensor<1, dim>();
        fields.tangential_force[p] = Tensor<1, dim>();
      }
    for (const auto &e : elements)
      {
        std::array<Tensor<1, dim>, dim + 1> du;
        for (unsigned int k = 0; k <= dim; ++k)
          du[k] = delta_u[e.nodes[k]];
        const ContactResponse<dim> r = evaluate(e, du, false, dt);
        if (r.pressure <= 0.)
          continue;
        ++summary.active;
        (r.status == ContactStatus::stick ? summary.stick : summary.slip)++;
        // the traction on A along B's motion relative to A: B drags A
        summary.tangential_work += e.area * (r.traction * r.slip);
        if (!e.self)
          {
            gap_weight += e.area * r.pressure;
            summary.contact_gap +=
              e.area * r.pressure * r.jacobian * e.prior_gap;
          }
        // The element's F_N v_t goes whole to each side (action and
        // reaction), among its nodes by their gap shares; a share of the
        // other sign (a projection beyond the facet at the edge of a
        // contact zone) takes none, the others are scaled to sum to 1.
        const double element_power =
          dt > 0. ? e.area * r.pressure * r.slip.norm() / dt : 0.;
        std::array<double, dim + 1> power_share;
        double                      side_sum[2] = {0., 0.};
        for (unsigned int k = 0; k <= dim; ++k)
          {
            power_share[k] =
              std::max(e.on_side_b[k] ? e.share[k] : -e.share[k], 0.);
            side_sum[e.on_side_b[k]] += power_share[k];
          }
        for (unsigned int k = 0; k <= dim; ++k)
          {
            const unsigned int p = e.nodes[k];
            // the force acting on the particle is minus the internal force
            const Tensor<1, dim> normal_part =
              (-e.area * e.share[k] * -r.pressure) * e.normal;
            fields.normal_force[p] += normal_part;
            fields.tangential_force[p] -= (e.area * e.share[k]) * r.traction;
            summary.body_force[cloud.body[p]] -= r.force[k];
            const double w = e.area * std::abs(e.share[k]);
            weight[p] += w;
            traction[p] += w * (e.on_side_b[k] ? -r.traction : r.traction);
            velocity[p] += w * (e.on_side_b[k] ? r.slip / dt : -r.slip / dt);
            status[p] = std::max(status[p], r.status);
            if (power_share[k] > 0.)
              power[p] +=
                power_share[k] / side_sum[e.on_side_b[k]] * element_power;
          }
      }
    for (unsigned int p = 0; p < n; ++p)
      {
        fields.status[p]     = status[p];
        fields.slip_power[p] = power[p];
        if (weight[p] > 0.)
          {
            fields.traction[p]         = traction[p] / weight[p];
            fields.sliding_velocity[p] = velocity[p] / weight[p];
            // Eq. (9): the length of the relative tangential path
            fields.sliding_distance[p] +=
              fields.sliding_velocity[p].norm() * dt;
          }
        else
          {
            fields.traction[p]         = Tensor<1, dim>();
            fields.sliding_velocity[p] = Tensor<1, dim>();
          }
      }
    if (gap_weight > 0.)
      summary.contact_gap /= gap_weight;
    return summary;
  }

  namespace
  {
    ParticleFieldDescription
      contact_field(const char       *name,
                    const OnInsertion on_insertion,
                    const bool        output    = true,
                    const bool        magnitude = false)
    {
      ParticleFieldDescription d;
      d.name             = name;
      d.owner            = "contact";
      d.on_insertion     = on_insertion;
      d.output           = output;
      d.output_magnitude = magnitude;
      return d;
    }
  } // namespace

  // The declaration order is the order of the VTU arrays.
  template <int dim>
  ContactFields<dim>::ContactFields(ParticleCloud<dim> &cloud)
      : normal_force(cloud.template declare_field<Tensor<1, dim>>(
          contact_field(normal_force_name, OnInsertion::zero, true, true)))
      , tangential_force(cloud.template declare_field<Tensor<1, dim>>(
          contact_field(tangential_force_name, OnInsertion::zero)))
      , sliding_velocity(cloud.template declare_field<Tensor<1, dim>>(
          contact_field(sliding_velocity_name, OnInsertion::zero)))
      // an inserted particle continues its parents' stick memory and path
      , traction(cloud.template declare_field<Tensor<1, dim>>(
          contact_field(traction_name, OnInsertion::interpolate, false)))
      , sliding_distance(cloud.template declare_field<double>(
          contact_field(sliding_distance_name, OnInsertion::interpolate)))
      , status(cloud.template declare_field<std::uint8_t>(
          contact_field(status_name, OnInsertion::zero)))
      , slip_power(cloud.template declare_field<double>(
          contact_field(slip_power_name, OnInsertion::zero)))
  {
  }

  template <int dim>
  ContactFieldsView<dim>::ContactFieldsView(const ParticleCloud<dim> &cloud)
      : normal_force(cloud.fields.template get<Tensor<1, dim>>(
          ContactFields<dim>::normal_force_name))
      , tangential_force(cloud.fields.template get<Tensor<1, dim>>(
          ContactFields<dim>::tangential_force_name))
      , sliding_velocity(cloud.fields.template get<Tensor<1, dim>>(
          ContactFields<dim>::sliding_velocity_name))
      , traction(cloud.fields.template get<Tensor<1, dim>>(
          ContactFields<dim>::traction_name))
      , sliding_distance(cloud.fields.template get<double>(
          ContactFields<dim>::sliding_distance_name))
      , status(cloud.fields.template get<std::uint8_t>(
          ContactFields<dim>::status_name))
      , slip_power(cloud.fields.template get<double>(
          ContactFields<dim>::slip_power_name))
  {
  }

  template struct ContactFieldsView<2>;
  template struct ContactFieldsView<3>;
  template struct ContactFields<2>;
  template struct ContactFields<3>;
  template class Contact<2>;
  template class Contact<3>;
  template struct ContactElement<2>;
  template struct ContactElement<3>;
} // namespace pfem
