// Constitutive laws behind one small interface (§2.4, Eq. 5). A law is
// evaluated at one integration point of the updated-Lagrangian step: the
// reference of the step is the configuration at time t, on which the mesh
// was built.
#pragma once

#include <pfem/core/particle_cloud.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <memory>
#include <string>
#include <vector>

namespace pfem
{
  /// Parameters of one material (SI units). 2D is plane strain, or plane
  /// stress when plane_stress is set (the model's Plane model).
  struct MaterialProperties
  {
    std::string model          = "linear elastic"; ///< registered law name
    double      youngs_modulus = 20.5e9;           ///< E, Pa (Table 2 rock)
    double      poisson_ratio  = 0.15;             ///< nu, -
    double      density        = 2500.;            ///< rho_0, kg/m^3
    double      rayleigh_a1    = 0.; ///< mass-proportional damping, 1/s
    double      rayleigh_a2    = 0.; ///< stiffness-proportional damping, s

    // ---- damage laws (§2.4, §5.1) ----
    double tensile_strength = 2.8e6; ///< f_t of Simo-Ju, Pa
    double fracture_energy  = 100.;  ///< G_f, J/m^2
    /// Softening length L of the damage laws, m: the softening dissipates
    /// G_f / max(l, L) per unit volume in an element of size l (0: l, the
    /// crack band).
    double softening_length = 0.;
    double cohesion         = 2.e6; ///< c of Drucker-Prager, Pa
    double friction_angle   = 30.;  ///< phi of Drucker-Prager, degrees
    /// Simo-Ju norm: only tensile effective stresses drive damage.
    bool tension_only = true;
    /// Consistent (true) or secant (false) tangent of the damage laws.
    bool consistent_tangent = true;
    /// Damage at which a surface particle is released (§4.3).
    double release_damage = 0.99;
    /// Fraction of the stiffness a fully damaged element keeps.
    double residual_stiffness = 1e-6;
    /// Crushed stiffness = bulk: a damaged element keeps the sound bulk
    /// modulus against compression (J < 1), d K min(ln J, 0) C^-1.
    bool crushed_bulk = false;
    /// Damage viscosity eta, s (Duvaut-Lions): d relaxes towards the law's
    /// d(kappa) over eta; 0: rate-independent.
    double damage_viscosity = 0.;

    // ---- abrasive wear (§4.1, Eq. 22) ----
    /// Archard wear coefficient k_abr, - (0: the material does not wear).
    double wear_coefficient = 0.;
    /// Penetration hardness H, Pa.
    double hardness = 0.;

    /// 2D plane stress (sigma_zz = 0) instead of plane strain: the in-plane
    /// laws see lambda* = 2 lambda mu / (lambda + 2 mu) = E nu / (1 - nu^2)
    /// (eps_zz = -lambda / (lambda + 2 mu) tr eps eliminated), exact for
    /// the small-strain laws. Set by the simulator from Plane model.
    bool plane_stress = false;

    /// Lame's first parameter of the in-plane law (plane strain and 3D:
    /// lambda; plane stress: lambda*), Pa.
    double
      lambda() const
    {
      if (plane_stress)
        return youngs_modulus * poisson_ratio /
               (1. - poisson_ratio * poisson_ratio);
      return youngs_modulus * poisson_ratio /
             ((1. + poisson_ratio) * (1. - 2. * poisson_ratio));
    }
    double
      mu() const
    {
      return youngs_modulus / (2. * (1. + poisson_ratio));
    }
    /// Bulk modulus K = lambda + 2 mu / 3 (as in the paper, Eq. 11).
    double
      bulk_modulus() const
    {
      return lambda() + 2. * mu() / 3.;
    }

    /// Entries of a "Material" subsection (the caller enters it).
    static void
      declare_parameters(ParameterHandler &prm);
    /// Reads and checks them; throws std::invalid_argument naming the entry
    /// (E <= 0, nu outside (-1, 0.5), rho <= 0, a1 or a2 < 0, unknown model).
    void
      parse_parameters(ParameterHandler &prm);
  };

  /// Meaning of the internal variables (ParticleCloud::internal) for the
  /// laws that use them; the elastic laws leave them zero.
  namespace InternalVariable
  {
    /// Damage history kappa: the largest equivalent strain so far, -.
    constexpr unsigned int damage_history = 0;
    /// Damage d in [0, 1] (Eq. 5).
    constexpr unsigned int damage = 1;
    /// Equivalent strain of the current state (output), -.
    constexpr unsigned int equivalent_strain = 2;
  } // namespace InternalVariable

  /// State of one integration point (or particle) between two steps.
  template <int dim>
  struct MaterialPointState
  {
    SymmetricTensor<2, dim> stress; ///< Cauchy stress, Pa
    Tensor<2, dim>          deformation_gradient = unit_symmetric_tensor<dim>();
    std::array<double, n_internal_variables> internal{};
    /// Characteristic length of the element the point belongs to, m (the
    /// crack band of the damage laws). Set by the mechanics from the
    /// element's volume before each evaluation; not stored on particles.
    double element_size = 0.;
    /// The point lies in the elastic contact layer (§4.3): a damage law
    /// keeps its damage of t (no growth). Set by the mechanics before each
    /// evaluation; not stored on particles.
    bool freeze_damage = false;
    /// The solve asks the damage laws for their secant tangent (1 - d) C
    /// whatever their Damage tangent says: the solver's fallback when a
    /// step failed with the consistent tangent. Set by the mechanics before
    /// each evaluation; not stored on particles.
    bool secant_tangent = false;
    /// The time step of the solve, s (0 for the initial state): the
    /// damage viscosity's relaxation. Set by the mechanics before each
    /// evaluation; not stored on particles.
    double time_step = 0.;
    /// The transfer gave this new element a rebuilt F (the polar mean of
    /// its particles' stretches and rotations) because their mean F was
    /// inverted (transfer.h). Read by the transfer's report; not stored on
    /// particles.
    bool rebuilt_deformation = false;
    /// grad_{x_t}(Delta u) of the step (f = I + it), when the mechanics has
    /// set it before the evaluation (has_step_gradient; not stored on
    /// particles). The incremental law forms the step's strain
    /// sym(H) + H^T H / 2 from it: f - I has lost the digits of a small
    /// strain (of a strain of 1e-12 it keeps 4 of 16), and the residual of a
    /// stiff body would stall there, far above the Newton tolerance.
    Tensor<2, dim> step_gradient;
    bool           has_step_gradient = false;
  };

  /// Characteristic length of a simplex of volume V: sqrt(2 V) in 2D,
  /// cbrt(6 V) in 3D, i.e. the side h of the square (cube) lattice cell
  /// that the element is one of the 2 (6) simplices of.
  double
    characteristic_length(const int dim, const double volume);

  /**
   * Interface of a constitutive law.
   */
  template <int dim>
  class Material
  {
  public:
    explicit Material(const MaterialProperties &properties)
        : props(properties)
        , lambda(properties.lambda())
        , mu(properties.mu())
    {
    }
    virtual ~Material() = default;

    /**
     * Given the relative deformation gradient f = I + grad_{x_t}(Delta u)
     * of the step and the state at time t, compute
     *  - P: the first Piola-Kirchhoff stress relative to the configuration
     *    at t, P = det(f) sigma_{t+dt} f^{-T};
     *  - A = dP/df, the consistent tangent (material and geometric parts);
     *  - the state at t + dt (sigma, F = f F_t, internal variables).
     */
    virtual void
      evaluate(const Tensor<2, dim>          &f,
               const MaterialPointState<dim> &old_state,
               Tensor<2, dim>                &P,
               Tensor<4, dim>                &A,
               MaterialPointState<dim>       &new_state) const = 0;

    /// Stored energy per unit current volume of a state, J/m^3.
    virtual double
      strain_energy_density(const MaterialPointState<dim> &state) const = 0;

    /// Name of the law.
    virtual std::string
      name() const = 0;

    /**
     * Plane strain (2D, eps_zz = 0): the out-of-plane stress sigma_zz of a
     * state with in-plane Cauchy stress `stress` and deformation gradient
     * F, Pa. This default, nu (sigma_xx + sigma_yy), is exact for isotropic
     * linear elasticity and for a scalar damage of it (both parts scale by
     * 1 - d), and holds to first order in the strain for the incremental
     * (updated-Lagrangian) linear law. The Neo-Hookean law and the damage
     * laws (for Crushed stiffness = bulk, which needs the point's damage
     * from `internal`) override it.
     */
    virtual double
      out_of_plane_stress(
        const SymmetricTensor<2, dim>                  &stress,
        const Tensor<2, dim>                           &F,
        const std::array<double, n_internal_variables> &internal) const
    {
      (void)F;
      (void)internal;
      if (props.plane_stress)
        return 0.;
      return props.poisson_ratio * (stress[0][0] + stress[1][1]);
    }

    /// Energy the law dissipated per unit volume from `old_state` to
    /// `new_state` (a converged step of one element), J/m^3; 0 for the
    /// elastic laws.
    virtual double
      dissipated_energy_density(const MaterialPointState<dim> &old_state,
                                const MaterialPointState<dim> &new_state) const
    {
      (void)old_state;
      (void)new_state;
      return 0.;
    }

    /// True for the laws that carry damage in the InternalVariable slots
    /// (their particles are released at Release damage, §4.3).
    virtual bool
      has_damage() const
    {
      return false;
    }

    const MaterialProperties &
      properties() const
    {
      return props;
    }

    /// Small-strain isotropic elasticity tensor of (E, nu): used for the
    /// stiffness-proportional Rayleigh damping stress a2 C : sym grad v.
    SymmetricTensor<4, dim>
      elasticity_tensor() const;

  protected:
    MaterialProperties props;
    /// The Lamé constants of props (MaterialProperties::lambda(), mu()),
    /// read once: every law of pfem is built on isotropic elasticity.
    const double lambda;
    const double mu;
  };

  /// Names of the registered laws: "linear elastic", "Neo-Hookean",
  /// "Simo-Ju damage", "Drucker-Prager damage".
  std::vector<std::string>
    material_model_names();

  /// Make the law named properties.model; throws std::invalid_argument for
  /// an unknown name (listing the known ones).
  template <int dim>
  std::unique_ptr<Material<dim>>
    create_material(const MaterialProperties &properties);
} // namespace pfem
