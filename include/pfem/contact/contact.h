// Contact between bodies with the PFEM (§3): detection from the mesh
// (interface elements, Fig. 8; self-contact elements, Box 3), the normal
// constraint of the continuum constraint method (Eqs. 7, 8, 11-14), Coulomb
// friction with stick and slip (Eqs. 9, 15-17), the consistent tangent
// (Eqs. 18-20) and the per-particle contact results.
//
// A contact element is a Delaunay simplex between two surfaces: its nodes
// split into side A (the facet or edge it rests on) and side B (the rest).
// Within one step its normal n (from A to B) and the P1 gradients of its
// shape functions in the configuration at t are frozen (the rate-independent
// n, t of Eq. 16). The normal-projected Jacobian (Eq. 12) is then linear in
// the displacement increment:
//   J^n = g / g^,  g = g0 + sum_I w_I (n . du_I),  w_I = g0 (n . grad N_I),
// g0 the gap along n at t and g^ the prior gap (Eq. 7). The contact stress
// of Eq. (11), sigma_c = (K / J^n) ln J^n, is the derivative of the
// volumetric Hencky energy psi = K/2 (ln J^n)^2, so the element is
// variational: its nodal forces f_I = a w_I sigma_c n are Eq. (14) with the
// projected B^n, and its tangent a/g^ psi''(J^n) w_I w_J n (x) n is
// P K^ P of Eq. (18), exactly, a = V0 / g0 being the contact area the
// element carries.
#pragma once

#include <pfem/core/particle_cloud.h>
#include <pfem/core/step_module.h>
#include <pfem/meshing/alpha_shape_mesher.h>

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace pfem
{
  /// Values of ParticleCloud::contact_status.
  namespace ContactStatus
  {
    constexpr std::uint8_t open  = 0;
    constexpr std::uint8_t stick = 1;
    constexpr std::uint8_t slip  = 2;
  } // namespace ContactStatus

  /**
   * The per-particle contact results of the last step (§3), fields of the
   * cloud (ParticleFields) that the contact room declares: written by
   * Contact::update_particles, read by the next detection (the stick
   * memory), by the contact report, the tool torque and the wear laws.
   * Constructing it declares the fields if they are not yet (all zero:
   * open, no force).
   */
  template <int dim>
  struct ContactFields
  {
    explicit ContactFields(ParticleCloud<dim> &cloud);

    /// Normal contact force on the particle, N (N/m in 2D).
    std::vector<Tensor<1, dim>> &normal_force;
    /// Tangential (friction) contact force on the particle, N (N/m in 2D).
    std::vector<Tensor<1, dim>> &tangential_force;
    /// Velocity of this particle relative to the surface it touches,
    /// tangential part v_t, m/s (Eq. 27).
    std::vector<Tensor<1, dim>> &sliding_velocity;
    /// Tangential traction the particle's contacts carried at the end of
    /// the last step (the memory of the stick law), Pa, acting on this
    /// particle's body.
    std::vector<Tensor<1, dim>> &traction;
    /// Accumulated sliding distance g_T (Eq. 9), m.
    std::vector<double> &sliding_distance;
    /// ContactStatus of the last step: 0 open, 1 stick, 2 slip.
    std::vector<std::uint8_t> &status;
    /// Normal contact force times sliding speed, taken element by element
    /// (each contact element's a p |slip| / dt, shared among the nodes of
    /// each side by their gap shares of that side's sign), W (W/m in 2D):
    /// the F_N v_t of the wear and excavation laws (Eq. 27). Each side of
    /// an element receives all of its power, so that the worn volumes of
    /// two bodies in contact are in the ratio of their k / H.
    std::vector<double> &slip_power;

    // the field names (VTU arrays, checkpoint datasets)
    static constexpr const char *normal_force_name = "contact_normal_force";
    static constexpr const char *tangential_force_name =
      "contact_tangential_force";
    static constexpr const char *sliding_velocity_name = "sliding_velocity";
    static constexpr const char *traction_name         = "contact_traction";
    static constexpr const char *sliding_distance_name = "sliding_distance";
    static constexpr const char *status_name           = "contact_status";
    static constexpr const char *slip_power_name       = "contact_slip_power";
  };

  /// Read-only view of the ContactFields of a cloud (throws
  /// std::logic_error when contact never declared them).
  template <int dim>
  struct ContactFieldsView
  {
    explicit ContactFieldsView(const ParticleCloud<dim> &cloud);

    const std::vector<Tensor<1, dim>> &normal_force, &tangential_force,
      &sliding_velocity, &traction;
    const std::vector<double>       &sliding_distance;
    const std::vector<std::uint8_t> &status;
    const std::vector<double>       &slip_power;
  };

  /// The view of a cloud's contact fields (deduces dim).
  template <int dim>
  ContactFieldsView<dim>
    contact_fields(const ParticleCloud<dim> &cloud)
  {
    return ContactFieldsView<dim>(cloud);
  }

  /// Entries of subsection "Contact".
  struct ContactParameters
  {
    bool   enabled            = true;
    bool   self_contact       = true;
    double detection_distance = 1.0; ///< times h_e
    double prior_gap          = 0.5; ///< times the finer body spacing
    double penalty_factor     = 1.;  ///< times the smaller bulk modulus
    double tangential_factor  = 1.;  ///< k_T = factor K_c / g^
    double static_friction    = 0.;  ///< mu_s of every pair not listed
    double dynamic_friction   = 0.;  ///< mu_d of every pair not listed
    /// v_c of the static-to-dynamic transition, m/s (0: Coulomb's jump)
    double friction_decay_velocity = 0.;
    /// 2D: the model's thickness (the top-level Thickness, not a Contact
    /// entry): the contact areas and forces are those of the slab, m.
    double thickness = 1.;
    /// Body pairs (0-based, first <= second) with their own mu_s, mu_d.
    std::vector<std::array<unsigned int, 2>> friction_pairs;
    std::vector<std::array<double, 2>>       friction_values;
    unsigned int                             active_set_iterations = 8;
    /// Initial closure = rest: a pair closer than g^ at t = 0 rests there
    /// (default push: the contact pushes it apart at once).
    bool initial_closure_rest = false;
    /// Each side's mean particle normal must make at least this cosine with
    /// the contact normal (towards the other side): cos 75 deg. Rejects an
    /// element resting on a lateral facet at the end of a contact zone
    /// (there the other side's normal points away: cosine about -0.7);
    /// keeps the elements at the corners of a flat contact (mean normals of
    /// corner particles, cosine 0.58 and above).
    double minimum_facing = 0.25;

    static void
      declare_parameters(ParameterHandler &prm);
    /// n_bodies checks the body numbers of Friction pairs.
    void
      parse_parameters(ParameterHandler &prm, const unsigned int n_bodies);

    /// mu_s and mu_d of a body pair.
    std::array<double, 2>
      friction(const unsigned int body_a, const unsigned int body_b) const;
  };

  /**
   * One contact element of the current step, with everything frozen at t.
   */
  template <int dim>
  struct ContactElement
  {
    std::array<unsigned int, dim + 1> nodes; ///< particle indices
    /// Gap shares w_I (see the file comment): positive on side B (sum 1),
    /// negative on side A (sum -1).
    std::array<double, dim + 1> share;
    std::array<bool, dim + 1>   on_side_b;
    Tensor<1, dim>              normal;        ///< n, unit, from A to B
    double                      gap0      = 0; ///< g0, m (negative: penetrated)
    double                      prior_gap = 0; ///< g^ (Eq. 7), m
    double                      area = 0; ///< contact area carried, m^(dim-1)
    double       bulk_modulus = 0; ///< K of Eq. (11) times the penalty factor
    double       tangential_stiffness    = 0; ///< k_T, Pa/m
    double       static_friction         = 0;
    double       dynamic_friction        = 0;
    double       friction_decay_velocity = 0; ///< v_c, m/s
    unsigned int body_a = 0, body_b = 0;
    bool         self = false; ///< self-contact element (Box 3)
    /// Tangential traction on side A at t (the stick memory), Pa.
    Tensor<1, dim> traction_old;
    bool           was_slipping = false;
  };

  /// The response of one contact element at a displacement increment.
  template <int dim>
  struct ContactResponse
  {
    /// Internal force of the element on each node (the residual part), N.
    std::array<Tensor<1, dim>, dim + 1> force;
    /// d force_I[a] / d du_J[b], row (I*dim + a), column (J*dim + b).
    std::array<std::array<double, dim *(dim + 1)>, dim *(dim + 1)> tangent;
    double pressure = 0.; ///< -sigma_c >= 0, Pa
    double jacobian = 1.; ///< J^n
    /// Elastic energy of the penetrated prior gap, J (J/m in 2D); zero
    /// when open.
    double         energy = 0.;
    Tensor<1, dim> traction; ///< tangential traction on side A, Pa
    Tensor<1, dim> slip;     ///< tangential motion of B relative to A, m
    std::uint8_t   status = ContactStatus::open;
  };

  /// Counts of one detection.
  struct ContactStatistics
  {
    unsigned int elements     = 0; ///< contact elements formed
    unsigned int self_contact = 0; ///< of which self-contact (Box 3)
    unsigned int multi_body   = 0; ///< candidates with 3+ bodies, skipped
    unsigned int rejected     = 0; ///< candidates failing the gap tests
  };

  /// What the converged step's contact did, for output and the CSV.
  template <int dim>
  struct ContactSummary
  {
    unsigned int active = 0, stick = 0, slip = 0;
    /// The step's work of the tangential tractions on the relative
    /// tangential motion, the sum over the active elements of a t_T .
    /// slip, J (J/m in 2D): what friction dissipated (in slip) plus the
    /// change of the stick springs' energy (in stick).
    double tangential_work = 0.;
    /// The gap g = J^n g^ at the end of the step of the active elements
    /// between two bodies (not self-contact), weighted by their normal
    /// force a p: how far apart the surfaces are where they push on each
    /// other, m (0 when none is active). A tool's depth of cut is short of
    /// its placed depth by about this much.
    double contact_gap = 0.;
    /// Per body: resultant contact force on it, N.
    std::vector<Tensor<1, dim>> body_force;
  };

  /**
   * Detection, law and results. Holds only parameters and per-body data
   * fixed at setup (no mesh state).
   */
  template <int dim>
  class Contact
  {
  public:
    void
      set_parameters(const ContactParameters &p)
    {
      parameters = p;
    }
    const ContactParameters &
      get_parameters() const
    {
      return parameters;
    }

    /// Per-body data: the bulk modulus of each body's material and the
    /// body's characteristic spacing (median alpha size of its particles,
    /// from the cloud after compute_alpha_sizes).
    void
      setup_bodies(const ParticleCloud<dim>  &cloud,
                   const std::vector<double> &bulk_moduli);

    /// The prior gap g^ of a body pair, m.
    double
      prior_gap(const unsigned int body_a, const unsigned int body_b) const;

    /// The contact elements of a new mesh: interface elements between
    /// bodies and, with Self contact, the Box 3 elements between surfaces
    /// of one body. Uses the cloud's surface flags and normals of this mesh
    /// and the contact memory of the particles.
    std::vector<ContactElement<dim>>
      detect(const ParticleCloud<dim> &cloud,
             const MeshTopology<dim>  &topology,
             ContactStatistics        &statistics) const;

    /// The element's forces, tangent and state at the nodal displacement
    /// increments du (local node order) of a step of length dt (dt is only
    /// used by the static-to-dynamic transition; 0: Coulomb's jump).
    static ContactResponse<dim>
      evaluate(const ContactElement<dim>                 &element,
               const std::array<Tensor<1, dim>, dim + 1> &du,
               const bool                                 with_tangent,
               const double                               dt = 0.);

    /// At t = 0, the contact elements of the first mesh: when two bodies
    /// are closer than their prior gap g^ (the contact's rest distance) by
    /// more than initial_closure_tolerance of it, the warning of a dynamic
    /// run (the contact pushes them apart at once): both bodies, their
    /// distance, the force and the two fixes; else "". Bodies that
    /// overlap (a negative gap) throw InputError (entry Contact/Prior
    /// gap). `names`: the bodies' names.
    std::string
      check_initial_gaps(const std::vector<ContactElement<dim>> &elements,
                         const std::vector<std::string>         &names) const;

    /// Initial closure = rest: every body pair that check_initial_gaps
    /// finds closer than its g^ takes its closest distance at t = 0 as its
    /// rest distance from now on (prior_gap returns it). Returns a line per
    /// pair for the run's header ("" when none); the caller detects the
    /// contact elements again.
    std::string
      rest_at_initial_gaps(const std::vector<ContactElement<dim>> &elements,
                           const std::vector<std::string>         &names);

    /// The rest distances taken at t = 0, as rows (body a, body b, g^), for
    /// the checkpoint, and their restoration at a resume.
    std::vector<double>
      rest_distance_rows() const;
    void
      restore_rest_distances(const std::vector<double> &rows);

    /// How much closer than g^ two bodies may start (the slider of
    /// prm/slider_wear_2d.prm starts at the closure of its load, 1e-5 g^;
    /// at 1e-3 g^ the contact pushes with 1e-3 K, above the strength of
    /// any rock).
    static constexpr double initial_closure_tolerance = 1e-3;

    /// After a converged step (du per particle, replicated): the contact
    /// forces, sliding velocity, status and stick memory of every particle,
    /// and the sliding distance accumulated over dt.
    ContactSummary<dim>
      update_particles(const std::vector<ContactElement<dim>> &elements,
                       const std::vector<Tensor<1, dim>>      &delta_u,
                       const double                            dt,
                       ParticleCloud<dim>                     &cloud) const;

  private:
    /// Per body pair closer than its g^ at t = 0 (by more than the
    /// tolerance): the closest element's gap and g^, and the force the
    /// pair's elements push with at rest.
    struct InitialClosure
    {
      double gap = 0., prior_gap = 0., force = 0.;
    };
    static std::map<std::pair<unsigned int, unsigned int>, InitialClosure>
      initial_closures(const std::vector<ContactElement<dim>> &elements);

    ContactParameters   parameters;
    std::vector<double> bulk_moduli;
    std::vector<double> spacing;
    /// Body pairs (a < b) whose rest distance is their distance at t = 0.
    std::map<std::pair<unsigned int, unsigned int>, double> rest_distance;
  };

  /// The run's Contact, lent by the loop to the step modules
  /// (ModelDescription::parts).
  template <int dim>
  const Contact<dim> &
    run_contact(const ModelDescription<dim> &model)
  {
    return model.parts.template get<Contact<dim>>();
  }

  /// The contact elements of the step's mesh, lent to the hooks from
  /// remesh() on (StepContext::parts).
  template <int dim>
  const std::vector<ContactElement<dim>> &
    step_contact_elements(const StepContext<dim> &ctx)
  {
    return ctx.parts.template get<std::vector<ContactElement<dim>>>();
  }

  /// The counts of the step's contact detection (StepContext::parts).
  template <int dim>
  const ContactStatistics &
    step_contact_detection(const StepContext<dim> &ctx)
  {
    return ctx.parts.template get<ContactStatistics>();
  }
} // namespace pfem
