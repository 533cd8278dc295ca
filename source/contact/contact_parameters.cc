// The entries of subsection "Contact" (ContactParameters): their
// declaration, their reading and checks, and the friction of a body pair.
#include <pfem/contact/contact.h>
#include <pfem/core/input.h>
#include <pfem/core/parameter_table.h>

#include <algorithm>
#include <sstream>

namespace pfem
{
  namespace
  {
    /// The entries of subsection "Contact".
    const auto &
      contact_entries()
    {
      static const ContactParameters d; // the defaults

      static const ParameterEntry<ContactParameters> entries[] = {
        {"Enabled",
         d.enabled ? "true" : "false",
         Patterns::Bool().clone(),
         "Contact between bodies (and between the surfaces of one body, see "
         "Self contact). Without it bodies pass through each other.",
         nullptr},
        {"Self contact",
         d.self_contact ? "true" : "false",
         Patterns::Bool().clone(),
         "Detect contact between two surfaces of the same body (Box 3): "
         "Delaunay elements outside the body whose nodes all lie on its "
         "surface, split into a surface facet (or edge) and nodes not "
         "connected to it along the surface, with every node's outward normal "
         "pointing into the element. Also makes fragments of one body touch.",
         nullptr},
        {"Detection distance",
         Patterns::Tools::to_string(d.detection_distance),
         Patterns::Double(0.).clone(),
         "How far ahead contact is anticipated, dimensionless, times h_e (the "
         "mean alpha size of the element's nodes): a Delaunay element between "
         "two surfaces becomes a contact element when the gap across it, "
         "measured along the contact normal, is below this. It must exceed "
         "Prior gap plus the approach of the surfaces in one time step; the "
         "contact force starts only at the prior gap.",
         &ContactParameters::detection_distance},
        {"Prior gap",
         Patterns::Tools::to_string(d.prior_gap),
         Patterns::Double(0.).clone(),
         "The prior gap g^_N of Eq. (7), dimensionless, times the spacing of "
         "the finer of the two bodies (the median alpha size of its "
         "particles): the contact stress of Eq. (11) acts when the gap is "
         "below it (J^n = gap / g^_N < 1), so bodies at rest in contact sit "
         "about this far apart. The run prints g^_N of each body pair; place "
         "touching bodies with a gap of about g^_N (coincident particles of "
         "two bodies are refused). A tool cuts about g^_N less deep than "
         "placed: keep g^_N below a tenth of its depth of cut (--check "
         "prints it with the closure under the rock's strength; the CSV's "
         "contact_gap is the gap the bodies push at).",
         &ContactParameters::prior_gap},
        {"Penalty factor",
         Patterns::Tools::to_string(d.penalty_factor),
         Patterns::Double(0.).clone(),
         "Scaling of the bulk modulus K in the contact law of Eq. (11), "
         "dimensionless; K is the smaller of the two bodies' bulk moduli E / "
         "(3 (1 - 2 nu)). The normal stiffness of the contact is K / g^_N per "
         "unit area for small penetrations and grows without bound as the gap "
         "closes (ln J^n).",
         &ContactParameters::penalty_factor},
        {"Tangential penalty factor",
         Patterns::Tools::to_string(d.tangential_factor),
         Patterns::Double(0.).clone(),
         "Stiffness of the stick state, dimensionless: the tangential traction "
         "grows by k_T = factor * K / g^_N (Pa/m) per metre of relative "
         "tangential motion until it reaches the Coulomb limit.",
         &ContactParameters::tangential_factor},
        {"Static friction coefficient",
         Patterns::Tools::to_string(d.static_friction),
         Patterns::Double(0.).clone(),
         "Coulomb mu_s, dimensionless, of every body pair not in Friction "
         "pairs: a sticking contact starts to slip when its tangential "
         "traction exceeds mu_s times the contact pressure.",
         &ContactParameters::static_friction},
        {"Dynamic friction coefficient",
         Patterns::Tools::to_string(d.dynamic_friction),
         Patterns::Double(0.).clone(),
         "Coulomb mu_d, dimensionless, of every body pair not in Friction "
         "pairs: a slipping contact carries mu_d times the contact pressure "
         "against its sliding direction (Eqs. 15-17).",
         &ContactParameters::dynamic_friction},
        {"Friction decay velocity",
         Patterns::Tools::to_string(d.friction_decay_velocity),
         Patterns::Double(0.).clone(),
         "Sliding speed v_c of the static-to-dynamic transition, m/s: while a "
         "contact slips its friction coefficient is mu_d + (mu_s - mu_d) "
         "exp(-|v_t| / v_c), so it drops to mu_d only at speeds well above "
         "v_c. 0: Coulomb's jump from mu_s to mu_d as soon as a contact slips. "
         "A small v_c (say 1e-3 m/s against the sliding speeds of interest) "
         "keeps a creeping corner of an elastic body near mu_s, so that a body "
         "on a slope between mu_d and mu_s sticks; with the jump, one corner "
         "element reaching mu_s drops to mu_d and the slip can run across the "
         "whole contact within a step.",
         &ContactParameters::friction_decay_velocity},
        {"Friction pairs",
         "",
         Patterns::Anything().clone(),
         "Friction of given body pairs, a list 'a b: mu_s mu_d; ...' with body "
         "numbers a, b as in 'Body N' (a = b: self-contact of that body), for "
         "example '1 2: 0.3 0.2'.",
         nullptr},
        {"Initial closure",
         d.initial_closure_rest ? "rest" : "push",
         Patterns::Selection("rest|push").clone(),
         "Two bodies that start closer than their prior gap g^_N in a "
         "dynamic run (by more than 0.1 % of it; overlapping bodies are "
         "refused). push: g^_N stays, and the contact pushes them apart at "
         "once with the force the run's warning gives: what a body placed "
         "at the closure of its load wants (it carries the load from t = "
         "0), and what launches a tool placed well inside g^_N. rest: the "
         "pair's closest distance at t = 0 becomes its rest distance (its "
         "g^_N for the whole run, kept by the checkpoint), so nothing "
         "pushes at t = 0; the header says so. A tool then does not cut "
         "deeper for starting closer: place it at its depth of cut. "
         "Quasi-static runs keep g^_N: their first step finds the "
         "equilibrium.",
         nullptr},
        {"Active set iterations",
         Patterns::Tools::to_string(d.active_set_iterations),
         Patterns::Integer(1).clone(),
         "Newton accepts a step only when the contact state of every element "
         "(open / stick / slip) is the same in two consecutive iterations. "
         "After this many iterations with changes the step is accepted on the "
         "residual alone and the run says so.",
         nullptr},
      };
      return entries;
    }
  } // namespace

  void
    ContactParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Contact");
    declare_entries(prm, contact_entries());
    prm.leave_subsection();
  }

  void
    ContactParameters::parse_parameters(ParameterHandler  &prm,
                                        const unsigned int n_bodies)
  {
    prm.enter_subsection("Contact");
    read_numbers(prm, contact_entries(), *this);
    enabled                 = prm.get_bool("Enabled");
    self_contact            = prm.get_bool("Self contact");
    active_set_iterations   = prm.get_integer("Active set iterations");
    initial_closure_rest    = prm.get("Initial closure") == "rest";
    const std::string pairs = prm.get("Friction pairs");
    prm.leave_subsection();

    if (enabled && !(prior_gap > 0.))
      throw InputError("Contact/Prior gap", "must be > 0");
    if (enabled && !(detection_distance > prior_gap))
      throw InputError("Contact/Detection distance",
                       "must exceed Contact/Prior gap (" +
                         std::to_string(prior_gap) +
                         "), or contact is detected only after it has "
                         "started");
    if (enabled && !(penalty_factor > 0.))
      throw InputError("Contact/Penalty factor", "must be > 0");
    if (dynamic_friction > static_friction)
      throw InputError("Contact/Dynamic friction coefficient",
                       "mu_d must not exceed mu_s");

    friction_pairs.clear();
    friction_values.clear();
    std::stringstream list(pairs);
    std::string       item;
    while (std::getline(list, item, ';'))
      {
        if (item.find_first_not_of(" \t") == std::string::npos)
          continue;
        const auto colon = item.find(':');
        if (colon == std::string::npos)
          throw InputError("Contact/Friction pairs",
                           "'" + item + "' is not 'a b: mu_s mu_d'");
        std::istringstream lhs(item.substr(0, colon)),
          rhs(item.substr(colon + 1));
        long        a = 0, b = 0;
        double      ms = 0., md = 0.;
        std::string rest;
        if (!(lhs >> a >> b) || (lhs >> rest) || !(rhs >> ms >> md) ||
            (rhs >> rest))
          throw InputError("Contact/Friction pairs",
                           "'" + item + "' is not 'a b: mu_s mu_d'");
        if (a < 1 || b < 1 || a > long(n_bodies) || b > long(n_bodies))
          throw InputError("Contact/Friction pairs",
                           "'" + item + "': bodies are numbered 1 to " +
                             std::to_string(n_bodies));
        if (ms < 0. || md < 0. || md > ms)
          throw InputError("Contact/Friction pairs",
                           "'" + item + "': need 0 <= mu_d <= mu_s");
        friction_pairs.push_back(
          {{static_cast<unsigned int>(std::min(a, b) - 1),
            static_cast<unsigned int>(std::max(a, b) - 1)}});
        friction_values.push_back({{ms, md}});
      }
  }

  std::array<double, 2>
    ContactParameters::friction(const unsigned int body_a,
                                const unsigned int body_b) const
  {
    const std::array<unsigned int, 2> key{
      {std::min(body_a, body_b), std::max(body_a, body_b)}};
    for (unsigned int k = 0; k < friction_pairs.size(); ++k)
      if (friction_pairs[k] == key)
        return friction_values[k];
    return {{static_friction, dynamic_friction}};
  }
} // namespace pfem
