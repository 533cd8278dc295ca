// Isotropic damage laws (see damage.h for the equations).
#include <pfem/core/step_error.h>
#include <pfem/materials/damage.h>

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <deal.II/physics/elasticity/standard_tensors.h>

#include "materials_internal.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pfem
{
  using materials_internal::positive_determinant;

  double
    characteristic_length(const int dim, const double volume)
  {
    return dim == 2 ? std::sqrt(2. * volume) : std::cbrt(6. * volume);
  }

  // ---------------------------------------------------------------------
  // IsotropicDamage
  // ---------------------------------------------------------------------

  template <int dim>
  double
    IsotropicDamage<dim>::energy_ratio(const double l) const
  {
    return maximum_element_size() / l;
  }

  template <int dim>
  double
    IsotropicDamage<dim>::damage(const double kappa,
                                 const double l,
                                 double      &derivative) const
  {
    const double kappa_0 = onset();
    derivative           = 0.;
    if (kappa <= kappa_0)
      return 0.;
    return softening(kappa, kappa_0, l, derivative);
  }

  template <int dim>
  double
    IsotropicDamage<dim>::maximum_element_size() const
  {
    const double ft = tensile_strength();
    return 2. * this->props.youngs_modulus * this->props.fracture_energy /
           (ft * ft);
  }

  template <int dim>
  void
    IsotropicDamage<dim>::evaluate(const Tensor<2, dim>          &f,
                                   const MaterialPointState<dim> &old_state,
                                   Tensor<2, dim>                &P,
                                   Tensor<4, dim>                &A,
                                   MaterialPointState<dim> &new_state) const
  {
    const Tensor<2, dim> &F_t = old_state.deformation_gradient;
    const auto [F, J, det_F_t] =
      materials_internal::total_deformation(f, F_t, *this);
    const double l = old_state.element_size;
    if (!(l > 0.))
      throw std::logic_error(this->name() +
                             ": the element size of the point is "
                             "not set (internal error)");
    if (!(this->props.softening_length < maximum_element_size()))
      {
        // (the set-up refuses it first: Simulator::check_crack_band)
        std::ostringstream message;
        message << this->name() << ": Softening length "
                << this->props.softening_length
                << " m is not below 2 E G_f / f_t^2 = "
                << maximum_element_size()
                << " m, so the softening cannot dissipate G_f (the law "
                   "would snap back); shorten it or raise Fracture energy";
        throw UnrecoverableStepError(message.str());
      }
    const double l_soft = softening_length(l);

    const SymmetricTensor<2, dim> I = unit_symmetric_tensor<dim>();
    const SymmetricTensor<2, dim> E = 0.5 * (symmetrize(transpose(F) * F) - I);
    const SymmetricTensor<2, dim> S_bar = lambda * trace(E) * I + 2. * mu * E;

    SymmetricTensor<2, dim> d_eps;
    const double            eps = equivalent_strain(E, d_eps);

    // History and damage. The transfer may hand the point a kappa below the
    // onset (an undamaged or newly meshed point) or a d above d(kappa)
    // (averaging of a convex d): both are taken as the stricter bound.
    const double kappa_t =
      std::max(old_state.internal[InternalVariable::damage_history], onset());
    const double d_t =
      std::clamp(old_state.internal[InternalVariable::damage], 0., 1.);
    // the elastic contact layer (§4.3) keeps the damage of t
    const bool   loading = eps > kappa_t && !old_state.freeze_damage;
    const double kappa   = loading ? eps : kappa_t;
    double       d_prime = 0.;
    const double d_kappa = damage(kappa, l_soft, d_prime);
    double       d       = std::max(d_t, d_kappa);
    if (!loading || d_t > d_kappa)
      d_prime = 0.;
    // Damage viscosity (Duvaut-Lions): d relaxes towards max(d_t, d(kappa))
    // over eta, backward Euler: d = (d_t + r d_inf) / (1 + r), r = dt / eta
    const double eta = this->props.damage_viscosity;
    if (eta > 0. && old_state.time_step > 0.)
      {
        const double r = old_state.time_step / eta;
        d              = (d_t + r * d) / (1. + r);
        d_prime *= r / (1. + r);
      }
    // the damage the stress sees: a broken element keeps a floor of
    // stiffness (Residual stiffness), else its particles can float
    const double d_max = 1. - this->props.residual_stiffness;
    const double d_s   = std::min(d, d_max);
    if (d >= d_max)
      d_prime = 0.;

    // dS/dE = (1 - d) C - d'(kappa) S_bar (x) d eps/dE (on loading)
    const SymmetricTensor<4, dim> C =
      lambda * outer_product(I, I) + 2. * mu * identity_tensor<dim>();
    SymmetricTensor<4, dim> D = (1. - d_s) * C;
    SymmetricTensor<2, dim> S = (1. - d_s) * S_bar;
    // Crushed stiffness = bulk: d S_c, S_c = K ln J C^-1 in compression
    SymmetricTensor<2, dim> S_c;
    if (this->props.crushed_bulk && d_s > 0. && J < 1.)
      {
        const double                  K    = crushed_bulk_modulus();
        const double                  ln_J = std::log(J);
        const SymmetricTensor<2, dim> C_inv =
          invert(symmetrize(transpose(F) * F));
        S_c = K * ln_J * C_inv;
        S += d_s * S_c;
        // dC^-1/dE = -2 C^-1 (.) C^-1 = 2 dC_inv_dC
        D +=
          d_s * K *
          (outer_product(C_inv, C_inv) +
           2. * ln_J * Physics::Elasticity::StandardTensors<dim>::dC_inv_dC(F));
      }
    if (this->props.consistent_tangent && !old_state.secant_tangent &&
        d_prime > 0.)
      D -= d_prime * outer_product(S_bar - S_c, d_eps);
    // Relative to the configuration at t: P = f Sigma with the PK2 stress
    // pushed to t, Sigma = F_t S F_t^T / det F_t (then P = det f sigma
    // f^{-T}). A_iJkL = d_ik Sigma_LJ + F_iA D_ABCD (F_t)_JB (F_t)_LC F_kD
    // / det F_t, from dE_CD/df_kL = (F_t)_LC F_kD (symmetrised).
    const Tensor<2, dim> S_full = S;
    const Tensor<2, dim> Sigma  = F_t * S_full * transpose(F_t) / det_F_t;
    P                           = f * Sigma;

    // G_ABkL = D_ABCD (F_t)_LC F_kD, then A = d Sigma + F G F_t^T.
    Tensor<4, dim> G;
    for (unsigned int a = 0; a < dim; ++a)
      for (unsigned int b = 0; b < dim; ++b)
        for (unsigned int k = 0; k < dim; ++k)
          for (unsigned int L = 0; L < dim; ++L)
            {
              double g = 0.;
              for (unsigned int c = 0; c < dim; ++c)
                for (unsigned int e = 0; e < dim; ++e)
                  g += D[a][b][c][e] * F_t[L][c] * F[k][e];
              G[a][b][k][L] = g;
            }
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int J_ = 0; J_ < dim; ++J_)
        for (unsigned int k = 0; k < dim; ++k)
          for (unsigned int L = 0; L < dim; ++L)
            {
              double material = 0.;
              for (unsigned int a = 0; a < dim; ++a)
                for (unsigned int b = 0; b < dim; ++b)
                  material += F[i][a] * G[a][b][k][L] * F_t[J_][b];
              A[i][J_][k][L] =
                ((i == k) ? Sigma[L][J_] : 0.) + material / det_F_t;
            }

    new_state.stress               = symmetrize(F * S_full * transpose(F)) / J;
    new_state.deformation_gradient = F;
    new_state.internal             = old_state.internal;
    // kappa is stored only once it passes the onset: a stored 0 means
    // "sound", so an elastic step does not change it (the transfer carries
    // increments, and kappa_0 - 0 would accumulate on the particles).
    new_state.internal[InternalVariable::damage_history] =
      kappa > onset() ? kappa :
                        old_state.internal[InternalVariable::damage_history];
    new_state.internal[InternalVariable::damage]            = d;
    new_state.internal[InternalVariable::equivalent_strain] = eps;
    new_state.element_size                                  = l;
  }

  template <int dim>
  double
    IsotropicDamage<dim>::dissipated_energy_density(
      const MaterialPointState<dim> &old_state,
      const MaterialPointState<dim> &new_state) const
  {
    if (this->props.damage_viscosity > 0.)
      {
        // d lags d(kappa): the dissipation is the energy release rate
        // times the growth of d, Y dd with Y = psi_0 - psi_c the energy
        // (1 - d) psi_0 + d psi_c loses per unit of d (at the end of the
        // step: first order in the step, as the trapezoid of the other
        // branch is second)
        const double d_old =
          std::clamp(old_state.internal[InternalVariable::damage], 0., 1.);
        const double d_new =
          std::clamp(new_state.internal[InternalVariable::damage], 0., 1.);
        if (!(d_new > d_old))
          return 0.;
        // per unit volume at t, as the caller multiplies by it
        const double J_t = positive_determinant(old_state.deformation_gradient,
                                                *this,
                                                "det F_t");
        return energy_release_rate(new_state.deformation_gradient) *
               (d_new - d_old) / J_t;
      }
    const double kappa_0 = onset();
    const double kappa_old =
      std::max(old_state.internal[InternalVariable::damage_history], kappa_0);
    const double kappa_new =
      new_state.internal[InternalVariable::damage_history];
    if (!(kappa_new > kappa_old))
      return 0.;
    const double l = softening_length(new_state.element_size);
    return softening_dissipation(kappa_new, kappa_0, l) -
           (kappa_old > kappa_0 ? softening_dissipation(kappa_old, kappa_0, l) :
                                  0.);
  }

  template <int dim>
  typename IsotropicDamage<dim>::EnergyParts
    IsotropicDamage<dim>::energy_parts(const Tensor<2, dim> &F) const
  {
    EnergyParts e;
    e.J                             = positive_determinant(F, *this, "det F");
    const SymmetricTensor<2, dim> I = unit_symmetric_tensor<dim>();
    const SymmetricTensor<2, dim> E = 0.5 * (symmetrize(transpose(F) * F) - I);
    e.sound = 0.5 * (lambda * trace(E) * trace(E) + 2. * mu * (E * E));
    if (this->props.crushed_bulk && e.J < 1.)
      e.crushed = 0.5 * crushed_bulk_modulus() * std::log(e.J) * std::log(e.J);
    return e;
  }

  template <int dim>
  double
    IsotropicDamage<dim>::energy_release_rate(const Tensor<2, dim> &F) const
  {
    const EnergyParts e = energy_parts(F);
    return e.sound - e.crushed;
  }

  template <int dim>
  double
    IsotropicDamage<dim>::strain_energy_density(
      const MaterialPointState<dim> &state) const
  {
    const EnergyParts e = energy_parts(state.deformation_gradient);
    const double      d = std::clamp(state.internal[InternalVariable::damage],
                                0.,
                                1. - this->props.residual_stiffness);
    return ((1. - d) * e.sound + d * e.crushed) / e.J;
  }

  template <int dim>
  double
    IsotropicDamage<dim>::out_of_plane_stress(
      const SymmetricTensor<2, dim>                  &stress,
      const Tensor<2, dim>                           &F,
      const std::array<double, n_internal_variables> &internal) const
  {
    const double in_plane =
      Material<dim>::out_of_plane_stress(stress, F, internal);
    if (!this->props.crushed_bulk || this->props.plane_stress)
      return in_plane;
    const double J = determinant(F);
    if (!(J > 0.) || J >= 1.)
      return in_plane;
    // sigma = (1 - d) sigma_bar + d p I, p = K ln J / J; the in-plane trace
    // holds 2 d p, of which only the (1 - d) part has sigma_zz = nu tr
    const double d = std::clamp(internal[InternalVariable::damage],
                                0.,
                                1. - this->props.residual_stiffness);
    const double p = crushed_bulk_modulus() * std::log(J) / J;
    return this->props.poisson_ratio *
             (stress[0][0] + stress[1][1] - 2. * d * p) +
           d * p;
  }

  // ---------------------------------------------------------------------
  // Simo-Ju
  // ---------------------------------------------------------------------

  template <int dim>
  SimoJuDamage<dim>::SimoJuDamage(const MaterialProperties &properties)
      : IsotropicDamage<dim>(properties)
  {
  }

  template <int dim>
  double
    SimoJuDamage<dim>::tensile_strength() const
  {
    return this->props.tensile_strength;
  }

  template <int dim>
  double
    SimoJuDamage<dim>::equivalent_strain(
      const SymmetricTensor<2, dim> &E,
      SymmetricTensor<2, dim>       &derivative) const
  {
    const double young = this->props.youngs_modulus;
    const double lam = this->lambda, m = this->mu;
    derivative = SymmetricTensor<2, dim>();
    if (!this->props.tension_only)
      {
        // eps^2 = E : C : E / E_young; 2D: E_zz = 0 adds nothing
        const SymmetricTensor<2, dim> S_bar =
          lam * trace(E) * unit_symmetric_tensor<dim>() + 2. * m * E;
        const double phi = std::max(S_bar * E, 0.);
        const double eps = std::sqrt(phi / young);
        if (eps > 0.)
          derivative = S_bar / (young * eps);
        return eps;
      }

    // phi = sum_i <S_bar_i> e_i over the principal values e_i of E (S_bar
    // is coaxial, S_bar_i = lambda tr E + 2 mu e_i; in 2D the out-of-plane
    // direction has e = 0 and adds nothing). phi is a symmetric function
    // of the e_i, so d phi/dE = sum_j (d phi/d e_j) n_j (x) n_j also for
    // repeated eigenvalues, with
    //   d phi/d e_j = <S_bar_j> + lambda sum_i H(S_bar_i) e_i
    //                 + 2 mu H(S_bar_j) e_j.
    const auto eig = eigenvectors(E, SymmetricTensorEigenvectorMethod::jacobi);
    const double            trE = trace(E);
    double                  phi = 0., sum_He = 0.;
    std::array<double, dim> s;
    for (unsigned int i = 0; i < dim; ++i)
      {
        s[i] = lam * trE + 2. * m * eig[i].first;
        if (s[i] > 0.)
          {
            phi += s[i] * eig[i].first;
            sum_He += eig[i].first;
          }
      }
    phi              = std::max(phi, 0.);
    const double eps = std::sqrt(phi / young);
    if (!(eps > 0.))
      return 0.;
    for (unsigned int j = 0; j < dim; ++j)
      {
        const double H = s[j] > 0. ? 1. : 0.;
        const double dphi_j =
          std::max(s[j], 0.) + lam * sum_He + 2. * m * H * eig[j].first;
        derivative += (dphi_j / (2. * young * eps)) *
                      symmetrize(outer_product(eig[j].second, eig[j].second));
      }
    return eps;
  }

  template <int dim>
  double
    SimoJuDamage<dim>::softening(const double kappa,
                                 const double kappa_0,
                                 const double l,
                                 double      &derivative) const
  {
    // 1/A = E G_f / (l f_t^2) - 1/2 = (ratio - 1) / 2: the area under the
    // uniaxial curve, f_t kappa_0 (1/2 + 1/A), is G_f / l.
    const double A = 2. / (this->energy_ratio(l) - 1.);
    const double g = (kappa_0 / kappa) * std::exp(A * (1. - kappa / kappa_0));
    derivative     = g * (1. / kappa + A / kappa_0);
    return 1. - g;
  }

  template <int dim>
  double
    SimoJuDamage<dim>::softening_dissipation(const double kappa,
                                             const double kappa_0,
                                             const double l) const
  {
    // sigma = E kappa_0 exp(A (1 - kappa / kappa_0)) on the softening:
    // work E kappa_0^2 (1/2 + (1 - exp(A (1 - kappa/kappa_0))) / A) less
    // the stored sigma kappa / 2; G_f / l as kappa grows without bound
    const double A     = 2. / (this->energy_ratio(l) - 1.);
    const double E     = this->props.youngs_modulus;
    const double g     = std::exp(A * (1. - kappa / kappa_0));
    const double work  = E * kappa_0 * kappa_0 * (0.5 + (1. - g) / A);
    const double store = 0.5 * E * kappa_0 * g * kappa;
    return std::max(work - store, 0.);
  }

  template <int dim>
  std::string
    SimoJuDamage<dim>::name() const
  {
    return model_name;
  }

  // ---------------------------------------------------------------------
  // Drucker-Prager
  // ---------------------------------------------------------------------

  namespace
  {
    double
      dp_alpha(const MaterialProperties &p)
    {
      const double s = std::sin(p.friction_angle * M_PI / 180.);
      return 2. * s / (std::sqrt(3.) * (3. - s));
    }
    double
      dp_k(const MaterialProperties &p)
    {
      const double phi = p.friction_angle * M_PI / 180.;
      return 6. * p.cohesion * std::cos(phi) /
             (std::sqrt(3.) * (3. - std::sin(phi)));
    }
  } // namespace

  template <int dim>
  DruckerPragerDamage<dim>::DruckerPragerDamage(
    const MaterialProperties &properties)
      : IsotropicDamage<dim>(properties)
      , alpha(dp_alpha(properties))
      , k(dp_k(properties))
  {
  }

  template <int dim>
  double
    DruckerPragerDamage<dim>::tensile_strength() const
  {
    return k / (alpha + 1. / std::sqrt(3.));
  }

  template <int dim>
  double
    DruckerPragerDamage<dim>::compressive_strength() const
  {
    return k / (1. / std::sqrt(3.) - alpha);
  }

  template <int dim>
  double
    DruckerPragerDamage<dim>::equivalent_strain(
      const SymmetricTensor<2, dim> &E,
      SymmetricTensor<2, dim>       &derivative) const
  {
    // Effective stress in 3D: in 2D plane strain S_bar_zz = lambda tr E,
    // in plane stress S_bar_zz = 0 (and lambda is lambda*).
    const bool            plane_stress = dim == 2 && this->props.plane_stress;
    const double          lam = this->lambda, m = this->mu;
    const double          trE = trace(E);
    SymmetricTensor<2, 3> S3;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        S3[i][j] = 2. * m * E[i][j] + (i == j ? lam * trE : 0.);
    if (dim == 2 && !plane_stress)
      S3[2][2] = lam * trE;
    const double                I1   = trace(S3);
    const SymmetricTensor<2, 3> s    = deviator(S3);
    const double                J2   = 0.5 * (s * s);
    const double                sqJ2 = std::sqrt(J2);
    const double                tau  = alpha * I1 + sqJ2;
    const double                scale =
      (alpha + 1. / std::sqrt(3.)) * this->props.youngs_modulus;

    // d tau/dE = C : d tau/dS_bar = 3 K alpha I + mu s / sqrt(J2), taken on
    // the in-plane components in 2D (the zz row of C : X is what the
    // out-of-plane S_bar_zz contributes through lambda tr E).
    // Plane stress: C : X on the plane with lambda* and no zz row, X =
    // alpha I + s / (2 sqrt(J2)), whose in-plane trace is 2 alpha - s_zz /
    // (2 sqrt(J2)).
    const bool   has_s    = sqJ2 > 1e-14 * (std::abs(I1) + 1.);
    const double K        = lam + 2. * m / 3.;
    const double diagonal = plane_stress ?
                              (2. * m + 2. * lam) * alpha -
                                (has_s ? lam * s[2][2] / (2. * sqJ2) : 0.) :
                              3. * K * alpha;
    derivative            = SymmetricTensor<2, dim>();
    for (unsigned int i = 0; i < dim; ++i)
      {
        derivative[i][i] += diagonal / scale;
        if (has_s)
          for (unsigned int j = i; j < dim; ++j)
            derivative[i][j] += m * s[i][j] / (sqJ2 * scale);
      }
    return tau / scale;
  }

  template <int dim>
  double
    DruckerPragerDamage<dim>::softening(const double kappa,
                                        const double kappa_0,
                                        const double l,
                                        double      &derivative) const
  {
    // q / E = kappa_0 (1 - H (kappa/kappa_0 - 1)), d = 1 - q / (E kappa)
    //       = 1 + H - kappa_0 (1 + H) / kappa, until q = 0 at
    // kappa_u = kappa_0 (1 + 1/H); 1/H = ratio - 1 makes the triangle
    // f_t kappa_u / 2 equal to G_f / l.
    const double H       = 1. / (this->energy_ratio(l) - 1.);
    const double kappa_u = kappa_0 * (1. + 1. / H);
    if (kappa >= kappa_u)
      return 1.;
    derivative = kappa_0 * (1. + H) / (kappa * kappa);
    return 1. + H - kappa_0 * (1. + H) / kappa;
  }

  template <int dim>
  double
    DruckerPragerDamage<dim>::softening_dissipation(const double kappa,
                                                    const double kappa_0,
                                                    const double l) const
  {
    // q = f_t (1 - H (kappa / kappa_0 - 1)): work less stored energy is
    // E kappa_0 (1 + H) (kappa - kappa_0) / 2, G_f / l at kappa_u
    const double H       = 1. / (this->energy_ratio(l) - 1.);
    const double kappa_u = kappa_0 * (1. + 1. / H);
    return 0.5 * this->props.youngs_modulus * kappa_0 * (1. + H) *
           (std::min(kappa, kappa_u) - kappa_0);
  }

  template <int dim>
  std::string
    DruckerPragerDamage<dim>::name() const
  {
    return model_name;
  }

  template class IsotropicDamage<2>;
  template class IsotropicDamage<3>;
  template class SimoJuDamage<2>;
  template class SimoJuDamage<3>;
  template class DruckerPragerDamage<2>;
  template class DruckerPragerDamage<3>;
} // namespace pfem
