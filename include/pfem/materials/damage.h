// Isotropic damage of rock (§2.4 Eq. 5, §2.2, §5.1): the Simo-Ju model with
// exponential softening and a Drucker-Prager damage surface with linear
// softening, both regularised by the fracture energy and the element size
// (crack band), so that the energy a crack dissipates does not depend on
// the mesh.
#pragma once

#include <pfem/materials/material.h>

#include <algorithm>

namespace pfem
{
  /**
   * Scalar isotropic damage on a St. Venant-Kirchhoff effective response:
   *
   *   E = 1/2 (F^T F - I),   S_bar = C : E,   S = (1 - d) S_bar,
   *   sigma = F S F^T / det F,
   *
   * with F = f F_t the total deformation gradient and C the isotropic
   * tensor of (E, nu) (2D: plane strain). For small strains E is the
   * linear part of the Green-Lagrange strain and this is Eq. (5) of the
   * paper; written on E it stays objective under the large rotations of a
   * PFEM body.
   *
   * Damage follows the equivalent strain eps_eq(E) (a norm of the strain
   * scaled so that it equals the axial strain in 3D uniaxial stress), through
   * the history kappa = max over the past of eps_eq, never below the onset
   * kappa_0 = f_t / E:
   *
   *   d = d(kappa),   nondecreasing, 0 at kappa_0, -> 1.
   *
   * The softening branch is regularised with the crack band: the energy
   * dissipated per unit volume up to d = 1 in uniaxial tension is G_f / l,
   * l the element's characteristic length (MaterialPointState::element
   * _size), so that a crack one element wide dissipates G_f per unit area
   * whatever the mesh. A law needs l < 2 E G_f / f_t^2 (the element's
   * elastic energy at the peak must not exceed G_f); a larger element
   * throws (the step fails and the run says why: refine the mesh).
   *
   * Internal variables (indices in InternalVariable): kappa, d, and the
   * current eps_eq (output only). d at the point is max(d_t, d(kappa)) so
   * that it never decreases, also when the particle transfer hands the
   * point a d_t above d(kappa_t).
   *
   * Tangent: consistent (dS/dE = (1 - d) C - d'(kappa) S_bar (x)
   * d eps_eq/dE on loading), or secant ((1 - d) C, symmetric positive
   * definite but Newton converges linearly once damage grows), selected by
   * `Damage tangent`.
   *
   * Crushed stiffness = bulk adds what a damaged element keeps against
   * compression: S = (1 - d) S_bar + d S_c, S_c = K min(ln J, 0) C^-1 with
   * the sound bulk modulus K = lambda + 2 mu / 3 (energy K (ln J)^2 / 2 for
   * J < 1, zero in expansion), so that crushed rock carries pressure, no
   * tension and no shear, and cannot be pressed to zero volume. Its tangent
   * is d K (C^-1 (x) C^-1 - 2 ln J C^-1 (.) C^-1), and the consistent
   * tangent's damage term becomes -d' (S_bar - S_c) (x) d eps_eq/dE.
   */
  template <int dim>
  class IsotropicDamage : public Material<dim>
  {
  public:
    using Material<dim>::Material;

    void
      evaluate(const Tensor<2, dim>          &f,
               const MaterialPointState<dim> &old_state,
               Tensor<2, dim>                &P,
               Tensor<4, dim>                &A,
               MaterialPointState<dim>       &new_state) const override;

    /// (1 - d) 1/2 S_bar : E (+ d K (ln J)^2 / 2 for a crushed bulk in
    /// compression) per unit current volume.
    double
      strain_energy_density(
        const MaterialPointState<dim> &state) const override;

    /// What the energy loses per unit of d at F, per unit reference volume:
    /// 1/2 S_bar : E (- K (ln J)^2 / 2 for a crushed bulk in compression);
    /// the dissipation of a viscous damage step is this times its dd.
    double
      energy_release_rate(const Tensor<2, dim> &F) const;

    /// nu (sigma_xx + sigma_yy) for the (1 - d) part; the crushed bulk's
    /// pressure is isotropic, so its sigma_zz is its in-plane stress.
    double
      out_of_plane_stress(const SymmetricTensor<2, dim> &stress,
                          const Tensor<2, dim>          &F,
                          const std::array<double, n_internal_variables>
                            &internal) const override;

    /// The equivalent strain of a Green-Lagrange strain E and its
    /// derivative d eps_eq / dE (symmetric).
    virtual double
      equivalent_strain(const SymmetricTensor<2, dim> &E,
                        SymmetricTensor<2, dim>       &derivative) const = 0;

    /// The uniaxial tensile strength of the law, Pa: the onset of damage is
    /// kappa_0 = tensile_strength() / E.
    virtual double
      tensile_strength() const = 0;

    /// Damage d(kappa) for an element of size l and its derivative
    /// d'(kappa): 0 up to the onset kappa_0, the law's softening above.
    double
      damage(const double kappa, const double l, double &derivative) const;

    /// The law's d(kappa) and d'(kappa) above the onset, kappa > kappa_0.
    virtual double
      softening(const double kappa,
                const double kappa_0,
                const double l,
                double      &derivative) const = 0;

    /// The energy per unit volume the softening has dissipated at history
    /// kappa > kappa_0 on the uniaxial path it is calibrated on (the work
    /// of the stress less the energy still stored), J/m^3: G_f / l at
    /// d = 1.
    virtual double
      softening_dissipation(const double kappa,
                            const double kappa_0,
                            const double l) const = 0;

    /// D(kappa_new) - D(kappa_old) of softening_dissipation with the
    /// element's softening length: what the step's growth of the damage
    /// history dissipated, bounded by G_f / l per element unless the
    /// history of a point is lowered (a new element after a remesh taking
    /// less than its predecessor had).
    double
      dissipated_energy_density(
        const MaterialPointState<dim> &old_state,
        const MaterialPointState<dim> &new_state) const override;

    /// The length the softening of an element of size l spreads G_f
    /// over: max(l, Softening length), m, but below the crack-band limit
    /// 2 E G_f / f_t^2 by brittle_margin. The set-up refuses a mesh and a
    /// Softening length that reach the limit; during a run an element can
    /// still reach it, crushed under a tool (its size is that of its
    /// reference volume, which grows as 1/det F while it is compressed:
    /// an element of a 1.77 mm chisel band at 84 mm). Such an element
    /// softens as steeply as the law allows without snapping back
    /// (brittle) instead of failing the run.
    double
      softening_length(const double l) const
    {
      return std::min(std::max(l, this->props.softening_length),
                      maximum_element_size() / brittle_margin);
    }

    /// The steepest softening: at a length of the crack-band limit / 1.05
    /// the Drucker-Prager damage law's stress falls to zero within 5 % of
    /// its peak strain (H = 20), Simo-Ju's exponential at A = 40.
    static constexpr double brittle_margin = 1.05;

    /// Largest element size the regularisation accepts, 2 E G_f / f_t^2, m.
    double
      maximum_element_size() const;

  protected:
    using Material<dim>::lambda;
    using Material<dim>::mu;
    /// The energies per unit reference volume at F of the sound rock,
    /// 1/2 S_bar : E, and of the crushed bulk, K (ln J)^2 / 2 for J < 1
    /// with Crushed stiffness = bulk (else 0), and J: the energy of a point
    /// at damage d is (1 - d) sound + d crushed.
    struct EnergyParts
    {
      double sound = 0., crushed = 0., J = 1.;
    };
    EnergyParts
      energy_parts(const Tensor<2, dim> &F) const;
    /// The sound bulk modulus K = lambda + 2 mu / 3 that Crushed stiffness
    /// = bulk keeps against compression, Pa.
    double
      crushed_bulk_modulus() const
    {
      return lambda + 2. * mu / 3.;
    }
    /// kappa_0 = f_t / E.
    double
      onset() const
    {
      return tensile_strength() / this->props.youngs_modulus;
    }
    /// Volume dissipation G_f / l of an element of size l divided by the
    /// elastic energy density at the peak f_t^2 / (2 E): the softening law
    /// is shaped so that its dissipation equals this ratio (> 1).
    double
      energy_ratio(const double l) const;
  };

  /**
   * "Simo-Ju damage": Simo & Ju's strain-energy norm, exponential softening
   * (Oliver et al.'s regularisation):
   *
   *   energy norm:   eps_eq = sqrt(S_bar : E / E_young),
   *   tension only:  eps_eq = sqrt(sum_i <S_bar_i> E_i / E_young)
   *                  (principal values; only tensile effective stresses
   *                  drive damage, as in the paper),
   *   d = 1 - (kappa_0 / kappa) exp(A (1 - kappa / kappa_0)),
   *   1/A = E G_f / (l f_t^2) - 1/2.
   *
   * Both norms equal the axial strain in uniaxial stress (in 2D plane
   * strain eps_xx / sqrt(1 - nu^2)), and in uniaxial tension (plane strain
   * too) the dissipated energy density is G_f / l exactly.
   */
  template <int dim>
  class SimoJuDamage : public IsotropicDamage<dim>
  {
  public:
    static constexpr const char *model_name = "Simo-Ju damage";
    explicit SimoJuDamage(const MaterialProperties &properties);

    double
      equivalent_strain(const SymmetricTensor<2, dim> &E,
                        SymmetricTensor<2, dim> &derivative) const override;
    double
      tensile_strength() const override;
    double
      softening(const double kappa,
                const double kappa_0,
                const double l,
                double      &derivative) const override;
    double
      softening_dissipation(const double kappa,
                            const double kappa_0,
                            const double l) const override;
    std::string
      name() const override;
    bool
      has_damage() const override
    {
      return true;
    }
  };

  /**
   * "Drucker-Prager damage" (§5.1): the damage surface is a Drucker-Prager
   * cone in effective stress matched to the compressive meridian of
   * Mohr-Coulomb with cohesion c and friction angle phi,
   *
   *   tau = alpha I1(S_bar) + sqrt(J2(S_bar)),
   *   alpha = 2 sin phi / (sqrt3 (3 - sin phi)),
   *   k     = 6 c cos phi / (sqrt3 (3 - sin phi)),
   *
   * (2D: S_bar_zz = lambda tr E of plane strain is included), so that
   * damage starts at tau = k: in uniaxial compression at
   * f_c = 2 c cos phi / (1 - sin phi), in uniaxial tension at
   * f_t = k / (alpha + 1/sqrt3) = 6 c cos phi / (3 + sin phi).
   * eps_eq = tau / ((alpha + 1/sqrt3) E), linear softening in kappa:
   *
   *   q = f_t (1 - H (kappa / kappa_0 - 1)) >= 0,  d = 1 - q / (E kappa),
   *   1/H = 2 E G_f / (l f_t^2) - 1,
   *
   * so that d = 1 at kappa_u = kappa_0 (1 + 1/H) and uniaxial tension
   * dissipates G_f / l.
   */
  template <int dim>
  class DruckerPragerDamage : public IsotropicDamage<dim>
  {
  public:
    static constexpr const char *model_name = "Drucker-Prager damage";
    explicit DruckerPragerDamage(const MaterialProperties &properties);

    double
      equivalent_strain(const SymmetricTensor<2, dim> &E,
                        SymmetricTensor<2, dim> &derivative) const override;
    double
      tensile_strength() const override;
    double
      softening(const double kappa,
                const double kappa_0,
                const double l,
                double      &derivative) const override;
    double
      softening_dissipation(const double kappa,
                            const double kappa_0,
                            const double l) const override;
    std::string
      name() const override;

    bool
      has_damage() const override
    {
      return true;
    }

    /// Uniaxial compressive strength 2 c cos phi / (1 - sin phi), Pa.
    double
      compressive_strength() const;

  private:
    const double alpha;
    const double k;
  };
} // namespace pfem
