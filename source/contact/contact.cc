// Contact (§3): detection, the CCM law with Coulomb friction, results.
// The formulation is summarised in include/pfem/contact/contact.h.
#include <pfem/contact/contact.h>
#include <pfem/contact/simplex_distance.h>
#include <pfem/core/input.h>
#include <pfem/meshing/simplex_geometry.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pfem
{
  // ---------------------------------------------------------------------
  // parameters

  void
    ContactParameters::declare_parameters(ParameterHandler &prm)
  {
    const ContactParameters d;
    prm.enter_subsection("Contact");
    prm.declare_entry(
      "Enabled",
      d.enabled ? "true" : "false",
      Patterns::Bool(),
      "Contact between bodies (and between the surfaces of one body, see "
      "Self contact). Without it bodies pass through each other.");
    prm.declare_entry(
      "Self contact",
      d.self_contact ? "true" : "false",
      Patterns::Bool(),
      "Detect contact between two surfaces of the same body (Box 3): "
      "Delaunay elements outside the body whose nodes all lie on its "
      "surface, split into a surface facet (or edge) and nodes not connected "
      "to it along the surface, with every node's outward normal pointing "
      "into the element. Also makes fragments of one body touch.");
    prm.declare_entry(
      "Detection distance",
      Patterns::Tools::to_string(d.detection_distance),
      Patterns::Double(0.),
      "How far ahead contact is anticipated, dimensionless, times h_e (the "
      "mean alpha size of the element's nodes): a Delaunay element between "
      "two surfaces becomes a contact element when the gap across it, "
      "measured along the contact normal, is below this. It must exceed "
      "Prior gap plus the approach of the surfaces in one time step; the "
      "contact force starts only at the prior gap.");
    prm.declare_entry(
      "Prior gap",
      Patterns::Tools::to_string(d.prior_gap),
      Patterns::Double(0.),
      "The prior gap g^_N of Eq. (7), dimensionless, times the spacing of "
      "the finer of the two bodies (the median alpha size of its "
      "particles): the contact stress of Eq. (11) acts when the gap is "
      "below it (J^n = gap / g^_N < 1), so bodies at rest in contact sit "
      "about this far apart. The run prints g^_N of each body pair; place "
      "touching bodies with a gap of about g^_N (coincident particles of "
      "two bodies are refused).");
    prm.declare_entry(
      "Penalty factor",
      Patterns::Tools::to_string(d.penalty_factor),
      Patterns::Double(0.),
      "Scaling of the bulk modulus K in the contact law of Eq. (11), "
      "dimensionless; K is the smaller of the two bodies' bulk moduli "
      "E / (3 (1 - 2 nu)). The normal stiffness of the contact is "
      "K / g^_N per unit area for small penetrations and grows without "
      "bound as the gap closes (ln J^n).");
    prm.declare_entry(
      "Tangential penalty factor",
      Patterns::Tools::to_string(d.tangential_factor),
      Patterns::Double(0.),
      "Stiffness of the stick state, dimensionless: the tangential traction "
      "grows by k_T = factor * K / g^_N (Pa/m) per metre of relative "
      "tangential motion until it reaches the Coulomb limit.");
    prm.declare_entry(
      "Static friction coefficient",
      Patterns::Tools::to_string(d.static_friction),
      Patterns::Double(0.),
      "Coulomb mu_s, dimensionless, of every body pair not in Friction "
      "pairs: a sticking contact starts to slip when its tangential traction "
      "exceeds mu_s times the contact pressure.");
    prm.declare_entry(
      "Dynamic friction coefficient",
      Patterns::Tools::to_string(d.dynamic_friction),
      Patterns::Double(0.),
      "Coulomb mu_d, dimensionless, of every body pair not in Friction "
      "pairs: a slipping contact carries mu_d times the contact pressure "
      "against its sliding direction (Eqs. 15-17).");
    prm.declare_entry(
      "Friction decay velocity",
      Patterns::Tools::to_string(d.friction_decay_velocity),
      Patterns::Double(0.),
      "Sliding speed v_c of the static-to-dynamic transition, m/s: while a "
      "contact slips its friction coefficient is mu_d + (mu_s - mu_d) "
      "exp(-|v_t| / v_c), so it drops to mu_d only at speeds well above v_c. "
      "0: Coulomb's jump from mu_s to mu_d as soon as a contact slips. A "
      "small v_c (say 1e-3 m/s against the sliding speeds of interest) keeps "
      "a creeping corner of an elastic body near mu_s, so that a body on a "
      "slope between mu_d and mu_s sticks; with the jump, one corner element "
      "reaching mu_s drops to mu_d and the slip can run across the whole "
      "contact within a step.");
    prm.declare_entry(
      "Friction pairs",
      "",
      Patterns::Anything(),
      "Friction of given body pairs, a list 'a b: mu_s mu_d; ...' with body "
      "numbers a, b as in 'Body N' (a = b: self-contact of that body), for "
      "example '1 2: 0.3 0.2'.");
    prm.declare_entry(
      "Active set iterations",
      Patterns::Tools::to_string(d.active_set_iterations),
      Patterns::Integer(1),
      "Newton accepts a step only when the contact state of every element "
      "(open / stick / slip) is the same in two consecutive iterations. "
      "After this many iterations with changes the step is accepted on the "
      "residual alone and the run says so.");
    prm.leave_subsection();
  }

  void
    ContactParameters::parse_parameters(ParameterHandler  &prm,
                                        const unsigned int n_bodies)
  {
    prm.enter_subsection("Contact");
    enabled                 = prm.get_bool("Enabled");
    self_contact            = prm.get_bool("Self contact");
    detection_distance      = prm.get_double("Detection distance");
    prior_gap               = prm.get_double("Prior gap");
    penalty_factor          = prm.get_double("Penalty factor");
    tangential_factor       = prm.get_double("Tangential penalty factor");
    static_friction         = prm.get_double("Static friction coefficient");
    dynamic_friction        = prm.get_double("Dynamic friction coefficient");
    friction_decay_velocity = prm.get_double("Friction decay velocity");
    active_set_iterations   = prm.get_integer("Active set iterations");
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

  // ---------------------------------------------------------------------
  // geometry helpers

  namespace
  {
    /// P1 shape-function gradients of a simplex; false when degenerate.
    template <int dim>
    bool
      shape_gradients(const std::array<Point<dim>, dim + 1> &x,
                      std::array<Tensor<1, dim>, dim + 1>   &grad,
                      double                                &volume)
    {
      Tensor<2, dim> jac; // columns x_k - x_0
      for (unsigned int k = 1; k <= dim; ++k)
        for (unsigned int d = 0; d < dim; ++d)
          jac[d][k - 1] = x[k][d] - x[0][d];
      const double det = determinant(jac);
      volume           = std::abs(det) / (dim == 2 ? 2. : 6.);
      double scale     = 0.;
      for (unsigned int k = 1; k <= dim; ++k)
        scale = std::max(scale, x[k].distance(x[0]));
      if (!(std::abs(det) > 1e-12 * std::pow(scale, dim)))
        return false;
      const Tensor<2, dim> inv = invert(jac);
      grad[0]                  = Tensor<1, dim>();
      for (unsigned int k = 1; k <= dim; ++k)
        {
          for (unsigned int d = 0; d < dim; ++d)
            grad[k][d] = inv[k - 1][d];
          grad[0] -= grad[k];
        }
      return true;
    }

    /// Unit normal of the sub-simplex of side A (a facet: its normal; in
    /// 3D two edges: their common normal), sign not fixed; zero when
    /// degenerate.
    template <int dim>
    Tensor<1, dim>
      side_normal(const std::vector<Point<dim>> &a,
                  const std::vector<Point<dim>> &b)
    {
      Tensor<1, dim> n;
      if constexpr (dim == 2)
        {
          // a is an edge (two nodes)
          const Tensor<1, 2> e = a[1] - a[0];
          n[0]                 = -e[1];
          n[1]                 = e[0];
        }
      else
        {
          if (a.size() == 3)
            n = cross_product_3d(a[1] - a[0], a[2] - a[0]);
          else
            n = cross_product_3d(a[1] - a[0], b[1] - b[0]);
        }
      const double norm = n.norm();
      return norm > 0. ? n / norm : Tensor<1, dim>();
    }

    /// Unit right-hand normal of a free-surface facet (MeshTopology::
    /// boundary_faces: out of its body); zero when degenerate.
    template <int dim>
    Tensor<1, dim>
      face_normal(const std::vector<Point<dim>> &f)
    {
      Tensor<1, dim> n;
      if constexpr (dim == 2)
        {
          const Tensor<1, 2> e = f[1] - f[0];
          n[0]                 = e[1];
          n[1]                 = -e[0];
        }
      else
        n = cross_product_3d(f[1] - f[0], f[2] - f[0]);
      const double norm = n.norm();
      return norm > 0. ? n / norm : Tensor<1, dim>();
    }

    /// The volumetric Hencky energy of Eq. (11) and its derivatives,
    /// psi = K/2 (ln J)^2 for J < 1, zero above. Below J_min the stress
    /// continues linearly (a closed or crossed gap must still push back
    /// with a finite, growing force for Newton to recover).
    constexpr double minimum_jacobian = 0.05;

    /// How far the foot of the contact normal may lie outside a side's
    /// facet or edge, in barycentric units (see Contact::detect).
    constexpr double maximum_foot_offset = 2.;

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

    /// Unit vector along v, zero for v = 0.
    template <int dim>
    Tensor<1, dim>
      unit(const Tensor<1, dim> &v)
    {
      const double n = v.norm();
      return n > 0. ? v / n : Tensor<1, dim>();
    }
  } // namespace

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

  template <int dim>
  double
    Contact<dim>::prior_gap(const unsigned int body_a,
                            const unsigned int body_b) const
  {
    return parameters.prior_gap * std::min(spacing[body_a], spacing[body_b]);
  }

  // ---------------------------------------------------------------------
  // detection

  template <int dim>
  std::vector<ContactElement<dim>>
    Contact<dim>::detect(const ParticleCloud<dim> &cloud,
                         const MeshTopology<dim>  &topology,
                         ContactStatistics        &statistics) const
  {
    statistics = ContactStatistics();
    std::vector<ContactElement<dim>> result;
    if (!parameters.enabled)
      return result;
    // the stick memory of the last step (none before the first update)
    const std::vector<std::uint8_t>   *memory_status   = nullptr;
    const std::vector<Tensor<1, dim>> *memory_traction = nullptr;
    if (cloud.fields.has(ContactFields<dim>::status_name))
      {
        memory_status = &cloud.fields.template get<std::uint8_t>(
          ContactFields<dim>::status_name);
        memory_traction = &cloud.fields.template get<Tensor<1, dim>>(
          ContactFields<dim>::traction_name);
      }

    // Surface connectivity for Box 3 step 2: pairs of particles joined by
    // an edge of a free-surface facet of this mesh.
    std::vector<std::pair<unsigned int, unsigned int>> surface_edges;
    if (parameters.self_contact)
      {
        for (const auto &face : topology.boundary_faces)
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = a + 1; b < dim; ++b)
              surface_edges.emplace_back(std::min(face[a], face[b]),
                                         std::max(face[a], face[b]));
        std::sort(surface_edges.begin(), surface_edges.end());
        surface_edges.erase(std::unique(surface_edges.begin(),
                                        surface_edges.end()),
                            surface_edges.end());
      }
    auto connected = [&](const unsigned int i, const unsigned int j) {
      return std::binary_search(surface_edges.begin(),
                                surface_edges.end(),
                                std::make_pair(std::min(i, j), std::max(i, j)));
    };

    // For the gap of a node beside a facet (form): the node's signed
    // distance from the surface of body A around it, over the free-surface
    // facets at its neighbours in A across the interface elements; built
    // on the first such node of the detection, computed once per node.
    const unsigned int                     n_particles = cloud.size();
    std::vector<unsigned int>              faces_at_start, faces_at;
    std::vector<std::vector<unsigned int>> across;
    std::vector<double>                    surface_gap_of;
    std::vector<unsigned int>              surface_gap_body;
    auto surface_gap = [&](const unsigned int p, const unsigned int body_a) {
      if (across.empty())
        {
          // the free-surface facets at each particle (CSR)
          faces_at_start.assign(n_particles + 1, 0);
          for (const auto &face : topology.boundary_faces)
            for (const unsigned int q : face)
              ++faces_at_start[q + 1];
          for (unsigned int q = 0; q < n_particles; ++q)
            faces_at_start[q + 1] += faces_at_start[q];
          faces_at.resize(faces_at_start.back());
          std::vector<unsigned int> fill(faces_at_start.begin(),
                                         faces_at_start.end() - 1);
          for (unsigned int f = 0; f < topology.boundary_faces.size(); ++f)
            for (const unsigned int q : topology.boundary_faces[f])
              faces_at[fill[q]++] = f;
          // each particle's neighbours in other bodies
          across.resize(n_particles);
          for (const auto &c : topology.interface_cells)
            for (const unsigned int a : c)
              for (const unsigned int b : c)
                if (cloud.body[a] != cloud.body[b])
                  across[a].push_back(b);
          for (auto &v : across)
            {
              std::sort(v.begin(), v.end());
              v.erase(std::unique(v.begin(), v.end()), v.end());
            }
          surface_gap_of.assign(n_particles, 0.);
          surface_gap_body.assign(n_particles, numbers::invalid_unsigned_int);
        }
      if (surface_gap_body[p] == body_a)
        return surface_gap_of[p];
      const Point<dim>       &y       = cloud.position[p];
      double                  surface = -std::numeric_limits<double>::max();
      bool                    found   = false;
      std::vector<Point<dim>> fx(dim);
      for (const unsigned int q : across[p])
        if (cloud.body[q] == body_a)
          for (unsigned int f = faces_at_start[q]; f < faces_at_start[q + 1];
               ++f)
            {
              const auto &face = topology.boundary_faces[faces_at[f]];
              for (unsigned int k = 0; k < dim; ++k)
                fx[k] = cloud.position[face[k]];
              double       distance = simplex::hull_distance<dim>({y}, fx);
              const double height   = (y - fx[0]) * face_normal<dim>(fx);
              if (height < 0. && distance <= -height * (1. + 1e-9))
                distance = height; // behind the facet, over it
              if (!found || distance < surface)
                surface = distance;
              found = true;
            }
      surface_gap_of[p]   = surface;
      surface_gap_body[p] = body_a;
      return surface;
    };

    // Forms the element from a cell whose nodes are split into sides;
    // false when it fails the gap tests.
    auto form = [&](const std::array<unsigned int, dim + 1> &cell,
                    const std::array<bool, dim + 1>         &side_b,
                    const bool                               self,
                    ContactElement<dim>                     &e) -> bool {
      std::array<Point<dim>, dim + 1> x;
      std::vector<Point<dim>>         xa, xb;
      Tensor<1, dim>                  na, nb;
      double                          h   = 0.;
      unsigned int                    n_a = 0, n_b = 0;
      for (unsigned int k = 0; k <= dim; ++k)
        {
          const unsigned int p = cell[k];
          x[k]                 = cloud.position[p];
          h += cloud.alpha_size[p] / (dim + 1);
          if (side_b[k])
            {
              xb.push_back(x[k]);
              nb += cloud.normal[p];
              ++n_b;
            }
          else
            {
              xa.push_back(x[k]);
              na += cloud.normal[p];
              ++n_a;
            }
        }
      std::array<Tensor<1, dim>, dim + 1> grad;
      double                              volume = 0.;
      if (!shape_gradients<dim>(x, grad, volume))
        return false;

      // The contact normal: the geometric normal of side A, pointing the
      // way the particle normals say A faces B (outward of A, inward of B);
      // when they say nothing, towards side B's centroid.
      Tensor<1, dim> n = side_normal<dim>(xa, xb);
      if (n.norm_square() == 0.)
        return false;
      const Tensor<1, dim> facing = na / double(n_a) - nb / double(n_b);
      double               orient = n * facing;
      if (std::abs(orient) < 0.1)
        {
          Point<dim> ca, cb;
          for (const auto &y : xa)
            ca += y / double(n_a);
          for (const auto &y : xb)
            cb += y / double(n_b);
          orient = n * (cb - ca);
        }
      if (orient < 0.)
        n = -n;
      // The two sides must face each other along n (a Delaunay element at
      // the corner of a contact zone can rest on a lateral facet, across
      // which there is no gap to close).
      if (parameters.minimum_facing > -1. &&
          ((n_a > 0 && na.norm() > 0. &&
            n * na / na.norm() < parameters.minimum_facing) ||
           (n_b > 0 && nb.norm() > 0. &&
            -(n * nb) / nb.norm() < parameters.minimum_facing)))
        return false;

      // Gap along n: 1 / (n . grad phi), phi = sum of the B shape functions.
      double d = 0.;
      for (unsigned int k = 0; k <= dim; ++k)
        if (side_b[k])
          d += n * grad[k];
      if (!(std::abs(d) * h > 1e-8))
        return false;
      // The gap along n: the height of side B over the plane of side A.
      // For a node over a facet (3 + 1, 2D 2 + 1) whose foot lies outside
      // the facet, that height may not be the node's distance from body A:
      // a pick's tip in its groove beside the untouched face, level with
      // the face's plane, is not in contact with the face, though its
      // height over the plane is zero. There the gap is the node's signed
      // distance from A's surface around it (surface_gap), when that is
      // larger. Where A's
      // surface is plane under the node (two non-matching flat blocks) the
      // two are the same and the elements tile the gap exactly.
      const double g_normal = 1. / d;
      double       g0       = g_normal;
      if (n_b == 1 && !self)
        {
          unsigned int b_node = 0, body_a = 0;
          bool         foot_inside = true;
          for (unsigned int k = 0; k <= dim; ++k)
            if (side_b[k])
              b_node = k;
            else
              {
                body_a      = cloud.body[cell[k]];
                foot_inside = foot_inside && g_normal * (n * grad[k]) <= 1e-12;
              }
          if (!foot_inside)
            g0 = std::max(g0, surface_gap(cell[b_node], body_a));
        }
      if (!(g0 < parameters.detection_distance * h) || g0 < -0.5 * h)
        return false;

      e.nodes     = cell;
      e.on_side_b = side_b;
      e.normal    = n;
      e.gap0      = g0;
      e.area      = volume * std::abs(d) * parameters.thickness;
      // The shares are the barycentric coordinates of the foot of the
      // normal, which may lie outside a side's facet or edge (a 2 + 2
      // tetrahedron whose edges do not cross as seen along n): such an
      // element still belongs to the tessellation of the gap, and leaving
      // it out would break the exact tiling the patch test needs (there the
      // coordinates reach -1.5). Far outside (beyond -2 or 3) the element
      // joins edges that do not face each other: a spurious element of two
      // edge lines that pass close to each other far from the edges
      // (measured in 3D: coordinates -1.83 and -3.11, forces outside the
      // contact zone).
      for (unsigned int k = 0; k <= dim; ++k)
        {
          e.share[k]          = g_normal * (n * grad[k]);
          const double lambda = side_b[k] ? e.share[k] : -e.share[k];
          if (lambda < -maximum_foot_offset ||
              lambda > 1. + maximum_foot_offset)
            return false;
        }
      unsigned int pa = cloud.body[cell[0]], pb = pa;
      for (unsigned int k = 0; k <= dim; ++k)
        (side_b[k] ? pb : pa) = cloud.body[cell[k]];
      e.body_a    = pa;
      e.body_b    = pb;
      e.self      = self;
      e.prior_gap = prior_gap(pa, pb);
      e.bulk_modulus =
        parameters.penalty_factor * std::min(bulk_moduli[pa], bulk_moduli[pb]);
      e.tangential_stiffness =
        parameters.tangential_factor * e.bulk_modulus / e.prior_gap;
      const auto mu             = parameters.friction(pa, pb);
      e.static_friction         = mu[0];
      e.dynamic_friction        = mu[1];
      e.friction_decay_velocity = parameters.friction_decay_velocity;

      // The stick memory: the tangential traction the nodes carried at the
      // end of the last step (stored as acting on each node's own body;
      // side A's view here), and whether they were slipping.
      Tensor<1, dim> t;
      unsigned int   n_memory = 0, n_slip = 0;
      for (unsigned int k = 0; k <= dim && memory_status != nullptr; ++k)
        {
          const unsigned int p = cell[k];
          if ((*memory_status)[p] == ContactStatus::open)
            continue;
          t += side_b[k] ? -(*memory_traction)[p] : (*memory_traction)[p];
          ++n_memory;
          if ((*memory_status)[p] == ContactStatus::slip)
            ++n_slip;
        }
      if (n_memory > 0)
        {
          t /= double(n_memory);
          e.traction_old = t - (t * n) * n;
          e.was_slipping = 2 * n_slip >= n_memory;
        }
      return true;
    };

    // Interface elements (Fig. 8): nodes of exactly two bodies. Side A is
    // the body with more nodes in the element (its facet); in a 2 + 2
    // tetrahedron (edge to edge) the lower body number.
    for (const auto &cell : topology.interface_cells)
      {
        bool in_mesh = true;
        for (const unsigned int p : cell)
          in_mesh = in_mesh && topology.particle_in_mesh[p];
        if (!in_mesh)
          {
            continue;
          }
        std::vector<unsigned int> bodies;
        for (const unsigned int p : cell)
          bodies.push_back(cloud.body[p]);
        std::sort(bodies.begin(), bodies.end());
        bodies.erase(std::unique(bodies.begin(), bodies.end()), bodies.end());
        if (bodies.size() != 2)
          {
            ++statistics.multi_body;
            continue;
          }
        unsigned int count0 = 0;
        for (const unsigned int p : cell)
          count0 += (cloud.body[p] == bodies[0]);
        const unsigned int body_a =
          (count0 >= dim + 1 - count0) ? bodies[0] : bodies[1];
        std::array<bool, dim + 1> side_b;
        for (unsigned int k = 0; k <= dim; ++k)
          side_b[k] = cloud.body[cell[k]] != body_a;
        ContactElement<dim> e;
        if (form(cell, side_b, false, e))
          result.push_back(e);
        else
          ++statistics.rejected;
      }

    // Self-contact elements (Box 3) among the elements left out of the
    // bodies: (1) all nodes on the surface of one body; (2) the nodes split
    // into groups connected along the surface: 2 + 1 in 2D, 3 + 1 (node to
    // face) or 2 + 2 (edge to edge) in 3D; (3) every node's outward normal
    // points into the element (the element lies outside the body as seen
    // from each of its nodes).
    if (parameters.self_contact)
      for (const auto &cell : topology.open_cells)
        {
          bool ok = true;
          for (const unsigned int p : cell)
            ok = ok && topology.particle_in_mesh[p] &&
                 cloud.has_flag(p, ParticleFlags::free_surface) &&
                 cloud.normal[p].norm_square() > 0.;
          if (!ok)
            continue;
          Point<dim> c;
          for (const unsigned int p : cell)
            c += cloud.position[p] / double(dim + 1);
          for (const unsigned int p : cell)
            ok = ok && (c - cloud.position[p]) * cloud.normal[p] > 0.;
          if (!ok)
            continue;

          // connected groups among the element's nodes
          std::array<unsigned int, dim + 1> group;
          for (unsigned int k = 0; k <= dim; ++k)
            group[k] = k;
          for (unsigned int pass = 0; pass < dim; ++pass)
            for (unsigned int a = 0; a <= dim; ++a)
              for (unsigned int b = a + 1; b <= dim; ++b)
                if (connected(cell[a], cell[b]))
                  group[a] = group[b] = std::min(group[a], group[b]);
          std::array<unsigned int, dim + 1> size{};
          for (unsigned int k = 0; k <= dim; ++k)
            ++size[group[k]];
          unsigned int n_groups = 0, largest = 0, largest_group = 0;
          for (unsigned int k = 0; k <= dim; ++k)
            if (size[k] > 0)
              {
                ++n_groups;
                if (size[k] > largest)
                  {
                    largest       = size[k];
                    largest_group = k;
                  }
              }
          if (n_groups != 2)
            continue;
          // 2D: 2 + 1; 3D: 3 + 1 or 2 + 2 (then the group of the lowest
          // local node is side A)
          if (dim == 2 && largest != 2)
            continue;
          if (dim == 3 && largest == 2)
            largest_group = group[0];
          std::array<bool, dim + 1> side_b;
          for (unsigned int k = 0; k <= dim; ++k)
            side_b[k] = group[k] != largest_group;
          ContactElement<dim> e;
          if (form(cell, side_b, true, e))
            {
              result.push_back(e);
              ++statistics.self_contact;
            }
          else
            ++statistics.rejected;
        }

    statistics.elements = result.size();
    return result;
  }

  // ---------------------------------------------------------------------
  // law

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
          }
      }
    for (unsigned int p = 0; p < n; ++p)
      {
        fields.status[p] = status[p];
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
