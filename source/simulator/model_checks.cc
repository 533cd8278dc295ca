// The set-up checks of a model (doc/errors.md, "Set-up checks"): what an
// input can say that no entry's pattern catches -- a modulus in the wrong
// unit, loads no solid of that stiffness carries, elements too large for
// a damage law's crack band, a time step in which a tool passes a
// particle spacing -- found before the first step, with the value to use
// (errors for what cannot work, warnings for what is only implausible). `pfem
// --check` runs them without stepping and prints the numbers they are derived
// from.
#include "simulator_impl.h"

#include <pfem/core/format.h>
#include <pfem/materials/damage.h>
#include <pfem/meshing/simplex_geometry.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace pfem
{
  namespace
  {
    /// Below this Young's modulus no solid pfem models (rock, steel,
    /// concrete, rubber) lies; a modulus written in GPa or MPa does.
    constexpr double softest_modulus = 1e5; // Pa

    /// The strain a load may cause estimated from its value over E: above
    /// it a small-strain body inverts in the first step (a hyperelastic
    /// one may not: a warning).
    constexpr double largest_load_strain = 0.5;

    std::string
      body_entry(const unsigned int b, const bool region, const char *entry)
    {
      return "Body " + std::to_string(b + 1) +
             (region ? "/Region material/" : "/Material/") + entry;
    }

    /// The median alpha size (Eq. 1) of a body's particles, m.
    template <int dim>
    double
      median_spacing(const ParticleCloud<dim> &cloud, const unsigned int b)
    {
      std::vector<double> h;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (cloud.body[p] == b && cloud.alpha_size[p] > 0.)
          h.push_back(cloud.alpha_size[p]);
      if (h.empty())
        return 0.;
      std::nth_element(h.begin(), h.begin() + h.size() / 2, h.end());
      return h[h.size() / 2];
    }

    /// The fastest a condition moves its particles, m/s, and the body of
    /// the fastest of them.
    template <int dim>
    std::pair<double, unsigned int>
      prescribed_speed(const BoundaryCondition<dim> &bc,
                       const ParticleCloud<dim>     &cloud,
                       const double                  dt)
    {
      double       speed = 0.;
      unsigned int body  = numbers::invalid_unsigned_int;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          if (!bc.selects(cloud, p))
            continue;
          double v = 0.;
          if (bc.type == ConditionType::velocity ||
              bc.type == ConditionType::displacement)
            {
              double sum = 0.;
              for (unsigned int d = 0; d < dim; ++d)
                if (bc.components[d])
                  sum += bc.value[d] * bc.value[d];
              // a displacement reached over the ramp (at once without one)
              v = std::sqrt(sum) / (bc.type == ConditionType::velocity ?
                                      1. :
                                      std::max(bc.ramp_time, dt));
            }
          else if (bc.type == ConditionType::rigid_motion)
            {
              double translation = 0.;
              for (const auto &[start, velocity] : bc.velocity_schedule)
                translation = std::max(translation, velocity.norm());
              v =
                translation + std::abs(bc.angular_velocity) *
                                cloud.position[p].distance(bc.rotation_center);
            }
          if (v > speed)
            speed = v, body = cloud.body[p];
        }
      return {speed, body};
    }
  } // namespace

  template <int dim>
  std::vector<std::string>
    Simulator<dim>::Impl::check_model_at_setup() const
  {
    std::vector<std::string> warnings;
    // the stiffness, against the unit and against the loads
    for (unsigned int b = 0; b < bodies.size(); ++b)
      for (const bool region : {false, true})
        {
          if (region && !bodies[b].has_material_region)
            continue;
          const MaterialProperties &props =
            materials[2 * b + (region ? 1 : 0)]->properties();
          const double E = props.youngs_modulus;
          if (E < softest_modulus)
            {
              // a warning: a soft gel, or a study of scale, is a model
              std::ostringstream why;
              why << body_entry(b, region, "Young's modulus") << " = " << E
                  << " Pa is below " << softest_modulus
                  << " Pa, softer than rock, metal, concrete or rubber; "
                     "the entry is in Pa (rock: 1e9 ... 1e11 Pa; "
                  << E << " GPa is " << E * 1e9 << " Pa, " << E << " MPa is "
                  << E * 1e6 << " Pa)";
              warnings.push_back(why.str());
            }
          // the body's own weight over its height
          Point<dim> low, high;
          bool       found = false;
          for (unsigned int p = 0; p < cloud.size(); ++p)
            if (cloud.body[p] == b)
              {
                if (!found)
                  low = high = cloud.position[p];
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    low[d]  = std::min(low[d], cloud.position[p][d]);
                    high[d] = std::max(high[d], cloud.position[p][d]);
                  }
                found = true;
              }
          double height = 0.;
          if (model.gravity.norm() > 0.)
            for (unsigned int d = 0; d < dim; ++d)
              height += std::abs(model.gravity[d]) / model.gravity.norm() *
                        (high[d] - low[d]);
          const double weight_strain =
            props.density * model.gravity.norm() * height / E;
          if (weight_strain > largest_load_strain)
            {
              std::ostringstream why;
              why << "body '" << bodies[b].name
                  << "': its own weight, rho g H = " << props.density << " * "
                  << model.gravity.norm() << " * " << height << " Pa, is "
                  << weight_strain << " times E = " << E
                  << " Pa: no solid of that stiffness carries it (it would "
                     "invert in the first step); check the unit of E (Pa) "
                     "and of the density (kg/m^3)";
              warnings.push_back(why.str());
            }
          for (unsigned int c = 0; c < conditions.size(); ++c)
            {
              const auto &bc = conditions[c];
              if (bc.body != numbers::invalid_unsigned_int && bc.body != b)
                continue;
              const double load =
                bc.type == ConditionType::pressure ? std::abs(bc.pressure) :
                bc.type == ConditionType::traction ? bc.value.norm() :
                                                     0.;
              if (load / E > largest_load_strain)
                {
                  std::ostringstream why;
                  why << "the load of Boundary condition " << c + 1 << " ('"
                      << bc.name << "'), " << load << " Pa, is " << load / E
                      << " times the E = " << E << " Pa of body '"
                      << bodies[b].name
                      << "': a small-strain body would invert in the "
                         "first step; check the units (both are in Pa)";
                  warnings.push_back(why.str());
                }
            }
        }

    return warnings;
  }

  template <int dim>
  void
    Simulator<dim>::Impl::check_crack_band(const MeshTopology<dim> &topology)
  {
    // the crack band of each damage law (Bazant: 2 E G_f / f_t^2)
    // of the elements the first step solves on, each of the material of
    // most of its nodes, as the mechanics gives it (step_problem.h)
    std::vector<double> largest(materials.size(), 0.);
    std::vector<double> finest(materials.size(),
                               std::numeric_limits<double>::infinity());
    for (const auto &cell : topology.cells)
      {
        const double l = characteristic_length(
          dim,
          std::abs(simplex::signed_volume<dim>(cell_vertices(cloud, cell))));
        const unsigned int best = cell_material(cloud, cell);
        largest[best]           = std::max(largest[best], l);
        finest[best]            = std::min(finest[best], l);
      }
    // a softening length the finest elements do not resolve: the chisel's
    // cutting force converged from a spacing of L / 2.8 on (validation.md
    // 9.6), with elements of l = 0.93 times the spacing
    constexpr double resolved = 1. / 2.8;
    for (unsigned int m = 0; m < materials.size(); ++m)
      {
        const auto *law =
          dynamic_cast<const IsotropicDamage<dim> *>(materials[m].get());
        if (law == nullptr)
          continue;
        const unsigned int b      = m / 2;
        const bool         region = m % 2 == 1;
        const double       limit  = law->maximum_element_size();
        const double       L      = law->properties().softening_length;
        if (!(L < limit))
          {
            std::ostringstream why;
            why << "L = " << L << " m is not below the crack-band limit "
                << "2 E G_f / f_t^2 = " << limit << " m of " << law->name()
                << " in body '" << bodies[b].name
                << "': the softening could not dissipate G_f (the law "
                   "would snap back). Use a shorter length or a larger "
                   "Fracture energy";
            throw InputError(body_entry(b, region, "Softening length"),
                             why.str());
          }
        if (largest[m] > 0. && !(largest[m] < limit))
          {
            std::ostringstream why;
            why << "the largest element of body '" << bodies[b].name << "' ("
                << law->name() << "), l = " << largest[m]
                << " m, is not below the crack-band limit 2 E G_f / f_t^2 = "
                << limit
                << " m: its elements could not dissipate G_f (the law would "
                   "snap back). Use a spacing below "
                << limit / 2. << " m or a Fracture energy of at least "
                << law->properties().fracture_energy * largest[m] / limit * 2.
                << " J/m^2 (each with a margin of 2)";
            throw InputError(body_entry(b, region, "Fracture energy"),
                             why.str());
          }
        // (a material with no element: a region that holds none)
        if (!(L > 0.) || !std::isfinite(finest[m]) ||
            !(finest[m] > resolved * L))
          continue;
        std::ostringstream why;
        why << body_entry(b, region, "Softening length") << " = " << L
            << " m, but the finest elements of body '" << bodies[b].name
            << "' are l = " << finest[m] << " m, "
            << (finest[m] >= L ? "not below L: the length changes nothing "
                                 "(each element softens over its own l)" :
                                 "coarser than L / 2.8")
            << ". A crushed volume is resolved from a spacing of about L / "
               "2.8 = "
            << resolved * L
            << " m on (the chisel of doc/validation.md 9.6 converged "
               "there): refine where the tool cuts";
        setup_warnings.push_back(why.str());
      }
  }

  template <int dim>
  std::pair<double, unsigned int>
    Simulator<dim>::Impl::finest_other_body(const unsigned int body) const
  {
    double       h     = std::numeric_limits<double>::infinity();
    unsigned int other = 0;
    for (unsigned int b = 0; b < bodies.size(); ++b)
      if (b != body && median_spacing(cloud, b) < h)
        h = median_spacing(cloud, b), other = b;
    return {h, other};
  }

  template <int dim>
  std::vector<std::string>
    Simulator<dim>::Impl::model_warnings() const
  {
    std::vector<std::string> warnings = setup_warnings;
    if (!contact_parameters.enabled || bodies.size() < 2)
      return warnings;
    // a tool that crosses a particle row of the body it cuts within one
    // step: the mesh and its contact elements are built once per step
    const double dt = stepper.trial_time_step();
    for (unsigned int c = 0; c < conditions.size(); ++c)
      {
        const auto [speed, body] = prescribed_speed(conditions[c], cloud, dt);
        if (!(speed > 0.))
          continue;
        const auto [h, other] = finest_other_body(body);
        if (speed * dt > h)
          {
            std::ostringstream why;
            why << "Boundary condition " << c + 1 << " ('" << conditions[c].name
                << "') moves body '" << bodies[body].name << "' by up to "
                << speed * dt << " m in a time step of " << dt
                << " s, more than the particle spacing of body '"
                << bodies[other].name << "' (median " << h
                << " m): the mesh and the contact are built once per step, "
                   "so the tool passes a row of particles unseen. Use "
                   "Time/Time step <= "
                << 0.5 * h / speed << " s (half a spacing per step)";
            warnings.push_back(why.str());
          }
      }
    return warnings;
  }

  template <int dim>
  std::string
    Simulator<dim>::Impl::contact_closure_line(const unsigned int a,
                                               const unsigned int b) const
  {
    // the law's K of the pair: the penalty factor times the smaller bulk
    // modulus (contact_detection.cc); the strength of that softer body
    const unsigned int soft =
      bodies[a].material.bulk_modulus() <= bodies[b].material.bulk_modulus() ?
        a :
        b;
    // the body's Material, else its Region material (the law where a
    // tool cuts, in the machine cases)
    const DruckerPragerDamage<dim> *law = nullptr;
    for (unsigned int m = 2 * soft; m < 2 * soft + 2 && law == nullptr; ++m)
      law = dynamic_cast<const DruckerPragerDamage<dim> *>(materials[m].get());
    if (law == nullptr)
      return "";
    const double K =
      contact_parameters.penalty_factor * bodies[soft].material.bulk_modulus();
    const double p = law->compressive_strength();
    // the gap ratio J at which sigma_c = K ln J / J is -p (Eq. 11): Newton
    // on K ln J + p J = 0 from J = 1, monotone for J in (0, 1]
    double J = 1.;
    for (unsigned int k = 0; k < 50; ++k)
      {
        const double f  = K * std::log(J) + p * J;
        const double df = K / J + p;
        J               = std::max(J - f / df, 1e-3);
        if (std::abs(f) < 1e-14 * K)
          break;
      }
    const double       g = contact.prior_gap(a, b);
    std::ostringstream line;
    line << ", closure " << g * (1. - J) << " m (" << 1. - J
         << " of the rest distance) under the compressive strength " << p
         << " Pa of '" << bodies[soft].name << "' at Penalty factor "
         << contact_parameters.penalty_factor;
    return line.str();
  }

  template <int dim>
  void
    Simulator<dim>::Impl::write_derived_numbers(
      std::ostream                           &os,
      const std::vector<ContactElement<dim>> &contact_elements) const
  {
    const double dt = stepper.trial_time_step();
    os << "check: the numbers the checks use\n";
    for (unsigned int b = 0; b < bodies.size(); ++b)
      {
        const Material<dim>      &law   = *materials[2 * b];
        const MaterialProperties &props = law.properties();
        const double              h     = median_spacing(cloud, b);
        const double              c =
          std::sqrt((props.lambda() + 2. * props.mu()) / props.density);
        os << "  body " << b + 1 << " '" << bodies[b].name
           << "': " << law.name() << ", E " << props.youngs_modulus
           << " Pa, median spacing " << h << " m, P-wave speed " << c << " m/s";
        // implicit Newmark is stable at any c dt / h; waves (the vibrations
        // sent into the ground) are resolved only below 1
        if (!time_parameters.quasi_static && h > 0.)
          os << ", c dt / h = " << c * dt / h
             << " (waves resolved for Time/Time step <= h / c = " << h / c
             << " s)";
        os << "\n";
        for (const bool region : {false, true})
          if (const auto *damage = dynamic_cast<const IsotropicDamage<dim> *>(
                materials[2 * b + (region ? 1 : 0)].get());
              damage != nullptr && (!region || bodies[b].has_material_region))
            {
              const MaterialProperties &props = damage->properties();
              os << "    " << (region ? "region material " : "")
                 << damage->name() << ": f_t " << damage->tensile_strength()
                 << " Pa, crack-band limit 2 E G_f / f_t^2 = "
                 << damage->maximum_element_size() << " m";
              if (props.softening_length > 0.)
                os << "; Softening length " << props.softening_length
                   << " m: a crushed volume dissipates at least G_f / L = "
                   << props.fracture_energy / props.softening_length
                   << " J/m^3";
              os << "\n";
            }
      }
    if (contact_parameters.enabled && bodies.size() > 1)
      for (unsigned int a = 0; a < bodies.size(); ++a)
        for (unsigned int b = a + 1; b < bodies.size(); ++b)
          {
            double closest = std::numeric_limits<double>::infinity();
            for (const auto &e : contact_elements)
              if (!e.self && std::min(e.body_a, e.body_b) == a &&
                  std::max(e.body_a, e.body_b) == b)
                closest = std::min(closest, e.gap0);
            os << "  contact '" << bodies[a].name << "' - '" << bodies[b].name
               << "': rest distance (prior gap) " << contact.prior_gap(a, b)
               << " m, ";
            if (std::isfinite(closest))
              os << "closest at t = 0 " << closest << " m";
            else
              os << "not within the detection distance at t = 0";
            os << contact_closure_line(a, b)
               << "; a tool of this pair cuts about the rest distance less "
                  "deep than placed: keep it below a tenth of the depth of "
                  "cut (Contact/Prior gap; the CSV's contact_gap is the "
                  "distance the surfaces push at)\n";
          }
    os << "  time step " << dt << " s"
       << (time_parameters.quasi_static ? " (quasi-static)" : "") << "\n";
    for (unsigned int c = 0; c < conditions.size(); ++c)
      {
        const auto [speed, body] = prescribed_speed(conditions[c], cloud, dt);
        if (!(speed > 0.))
          continue;
        os << "  boundary condition " << c + 1 << " '" << conditions[c].name
           << "': moves body '" << bodies[body].name << "' at up to " << speed
           << " m/s, " << speed * dt << " m per time step";
        if (contact_parameters.enabled && bodies.size() > 1)
          {
            const auto [h, other] = finest_other_body(body);
            os << " (" << speed * dt / h << " of the spacing of body '"
               << bodies[other].name << "', "
               << speed * dt / contact.prior_gap(body, other)
               << " of the rest distance; the run warns above one spacing "
                  "per step, at time steps > "
               << h / speed << " s)";
          }
        os << "\n";
      }
  }

  template <int dim>
  unsigned int
    Simulator<dim>::check()
  {
    Impl &m = *impl;
    if (cloud.size() == 0)
      setup();
    m.make_meshing();
    m.setup_contact();
    m.call(&StepModule<dim>::initialize);
    for (auto &module : m.modules)
      module.second->lend(m.model.parts);
    const MeshTopology<dim> topology = m.meshing->build(cloud);
    m.check_crack_band(topology);
    FESpace<dim> space(m.comm);
    space.reinit(cloud, topology);
    ContactStatistics statistics;
    auto              contact_elements = m.contact_parameters.enabled ?
                                           m.contact.detect(cloud, topology, statistics) :
                                           std::vector<ContactElement<dim>>();
    // as the run does (start_at_zero): rest there, or a warning
    const auto closure =
      m.settle_initial_closure(topology, contact_elements, statistics);
    std::vector<std::string> warnings;
    if (!closure.warning.empty())
      warnings.push_back(closure.warning);
    for (const auto &line : m.model_warnings())
      warnings.push_back(line);
    if (m.root)
      {
        m.print_header(topology, space);
        m.out << closure.at_rest;
        m.write_derived_numbers(m.out, contact_elements);
        for (const auto &line : warnings)
          m.out << "warning: " << line << "\n";
        m.out << "check: no error; the run would start\n";
      }
    return warnings.size();
  }

  template <int dim>
  typename Simulator<dim>::Impl::InitialClosureNotes
    Simulator<dim>::Impl::settle_initial_closure(
      const MeshTopology<dim>          &topology,
      std::vector<ContactElement<dim>> &elements,
      ContactStatistics                &statistics)
  {
    std::vector<std::string> names;
    for (const auto &body : bodies)
      names.push_back(body.name);
    InitialClosureNotes notes;
    const std::string   closer = contact.check_initial_gaps(elements, names);
    if (closer.empty() || time_parameters.quasi_static)
      return notes;
    if (!contact_parameters.initial_closure_rest)
      {
        notes.warning = closer;
        return notes;
      }
    notes.at_rest = contact.rest_at_initial_gaps(elements, names);
    statistics    = ContactStatistics();
    elements      = contact.detect(cloud, topology, statistics);
    return notes;
  }

#define PFEM_INSTANTIATE(d)                                                    \
  template unsigned int             Simulator<d>::check();                     \
  template std::vector<std::string> Simulator<d>::Impl::check_model_at_setup() \
    const;                                                                     \
  template void Simulator<d>::Impl::check_crack_band(const MeshTopology<d> &); \
  template std::pair<double, unsigned int>                                     \
    Simulator<d>::Impl::finest_other_body(const unsigned int) const;           \
  template std::vector<std::string> Simulator<d>::Impl::model_warnings()       \
    const;                                                                     \
  template std::string Simulator<d>::Impl::contact_closure_line(               \
    const unsigned int, const unsigned int) const;                             \
  template void Simulator<d>::Impl::write_derived_numbers(                     \
    std::ostream &, const std::vector<ContactElement<d>> &) const;
  PFEM_INSTANTIATE(2)
  PFEM_INSTANTIATE(3)
#undef PFEM_INSTANTIATE
} // namespace pfem
