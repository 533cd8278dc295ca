// The damage laws at one material point: the consistent tangent against
// central finite differences, the energy a uniaxial tension test dissipates
// (G_f / l, the crack-band calibration), the onset of the Drucker-Prager
// surface against its closed form, and the tension-only norm.
#include <pfem/core/step_error.h>
#include <pfem/materials/damage.h>
#include <pfem/materials/material.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

using namespace pfem;

namespace
{
  constexpr double young = 24.8e9, nu = 0.18, ft = 2.8e6, Gf = 100.;
  constexpr double element = 0.01; // l, m

  MaterialProperties
    properties(const std::string &model, const bool tension_only = true)
  {
    MaterialProperties p;
    p.model            = model;
    p.youngs_modulus   = young;
    p.poisson_ratio    = nu;
    p.tensile_strength = ft;
    p.fracture_energy  = Gf;
    p.cohesion         = 2.e6;
    p.friction_angle   = 30.;
    p.tension_only     = tension_only;
    return p;
  }

  /// f with Green-Lagrange strain diag(e0, e1[, e2]) (F_t = I).
  template <int dim>
  Tensor<2, dim>
    stretch(const std::array<double, 3> &e)
  {
    Tensor<2, dim> f;
    for (unsigned int i = 0; i < dim; ++i)
      f[i][i] = std::sqrt(1. + 2. * e[i]);
    return f;
  }

  // Central differences with h = 1e-7 on f: the truncation error of the
  // exponential softening is h^2 |P'''| ~ 1e-14 E / kappa_0^2 ~ 1e-6 |A|
  // at kappa ~ kappa_0 (kappa_0 = 1.1e-4), round-off 1e-16 |P| / h ~ 1e-9
  // |A|; 1e-4 relative separates a right tangent from a wrong one (leaving
  // out the softening term changes A by more than 10 %).
  constexpr double fd_h = 1e-7, fd_tolerance = 1e-4;

  template <int dim>
  double
    tangent_error(const Material<dim>           &law,
                  const Tensor<2, dim>          &f,
                  const MaterialPointState<dim> &state,
                  double                        &damage)
  {
    Tensor<2, dim>          P, Pp, Pm;
    Tensor<4, dim>          A, dummy;
    MaterialPointState<dim> out;
    law.evaluate(f, state, P, A, out);
    damage       = out.internal[InternalVariable::damage];
    double error = 0., scale = 0.;
    for (unsigned int k = 0; k < dim; ++k)
      for (unsigned int L = 0; L < dim; ++L)
        {
          Tensor<2, dim> fp = f, fm = f;
          fp[k][L] += fd_h;
          fm[k][L] -= fd_h;
          law.evaluate(fp, state, Pp, dummy, out);
          law.evaluate(fm, state, Pm, dummy, out);
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int J = 0; J < dim; ++J)
              {
                const double fd = (Pp[i][J] - Pm[i][J]) / (2. * fd_h);
                error           = std::max(error, std::abs(A[i][J][k][L] - fd));
                scale           = std::max(scale, std::abs(A[i][J][k][L]));
              }
        }
    return error / scale;
  }

  template <int dim>
  void
    check_tangent(const std::string &model,
                  const bool         tension_only,
                  const bool         plane_stress = false)
  {
    MaterialProperties props = properties(model, tension_only);
    props.plane_stress       = plane_stress;
    const auto                             law = create_material<dim>(props);
    std::mt19937                           rng(7);
    std::uniform_real_distribution<double> u(-1., 1.);
    for (unsigned int trial = 0; trial < 6; ++trial)
      {
        // a loading step from a damaged, rotated state: strain of 1.5-3
        // kappa_0, mostly tensile along x
        MaterialPointState<dim> state;
        state.element_size = element;
        Tensor<2, dim> R;
        const double   a = 0.3 * u(rng);
        R                = unit_symmetric_tensor<dim>();
        R[0][0] = R[1][1]                                = std::cos(a);
        R[0][1]                                          = -std::sin(a);
        R[1][0]                                          = std::sin(a);
        state.deformation_gradient                       = R;
        state.internal[InternalVariable::damage_history] = 1.2e-4;
        state.internal[InternalVariable::damage]         = 0.05;
        Tensor<2, dim> f = unit_symmetric_tensor<dim>();
        f[0][0] += (2.5 + 0.5 * u(rng)) * 1e-4;
        f[1][1] += 0.3e-4 * u(rng);
        f[0][1] += 0.4e-4 * u(rng);
        f[1][0] += 0.4e-4 * u(rng);
        if (dim == 3)
          {
            f[2][2] += 0.3e-4 * u(rng);
            f[0][2] += 0.2e-4 * u(rng);
          }
        double       d     = 0.;
        const double error = tangent_error(*law, f, state, d);
        EXPECT_LT(error, fd_tolerance) << model << " trial " << trial;
        EXPECT_GT(d, 0.05) << "the step must load the damage";
        std::cout << model << (tension_only ? " (tension only) " : " ") << dim
                  << "D trial " << trial << ": d = " << d
                  << ", relative tangent error " << error << std::endl;
      }
  }

  /// Dissipated energy per unit volume of a uniaxial-stress tension test to
  /// d ~ 1: the integral of S_xx dE_xx with E = diag(e, -nu e, -nu e) (the
  /// lateral contraction of zero lateral stress), by the trapezoidal rule.
  /// What the law books as dissipated (dissipated_energy_density summed
  /// over the steps) and the energy S E_xx / 2 still stored at the end.
  struct Booked
  {
    double dissipated = 0., stored = 0.;
  };

  double
    uniaxial_dissipation(const std::string &model,
                         double            &peak,
                         const double       softening_length = 0.,
                         Booked            *booked           = nullptr,
                         const double       element_size     = element)
  {
    MaterialProperties props  = properties(model);
    props.softening_length    = softening_length;
    const auto            law = create_material<3>(props);
    MaterialPointState<3> state;
    state.element_size = element_size;
    double work = 0., S_old = 0., e_old = 0.;
    peak                     = 0.;
    const unsigned int n     = 200000;
    const double       e_max = 80. * ft / young;
    for (unsigned int k = 1; k <= n; ++k)
      {
        const double e = e_max * k / n;
        // total stretch from the reference: pass F_t = I each time and the
        // history of the previous step
        Tensor<2, 3>          P;
        Tensor<4, 3>          A;
        MaterialPointState<3> out;
        law->evaluate(stretch<3>({{e, -nu * e, -nu * e}}), state, P, A, out);
        if (booked != nullptr)
          booked->dissipated += law->dissipated_energy_density(state, out);
        state.internal = out.internal;
        const double S =
          P[0][0] / std::sqrt(1. + 2. * e); // S = f^-1 P for diagonal f
        peak = std::max(peak, S);
        work += 0.5 * (S + S_old) * (e - e_old);
        S_old = S;
        e_old = e;
      }
    if (booked != nullptr)
      booked->stored = 0.5 * S_old * e_old;
    return work;
  }
} // namespace

TEST(MaterialsDamage, TangentSimoJuTension2D)
{
  check_tangent<2>("Simo-Ju damage", true);
}
TEST(MaterialsDamage, TangentSimoJuTension3D)
{
  check_tangent<3>("Simo-Ju damage", true);
}
TEST(MaterialsDamage, TangentSimoJuEnergy2D)
{
  check_tangent<2>("Simo-Ju damage", false);
}
TEST(MaterialsDamage, TangentSimoJuEnergy3D)
{
  check_tangent<3>("Simo-Ju damage", false);
}
TEST(MaterialsDamage, TangentDruckerPrager2D)
{
  check_tangent<2>("Drucker-Prager damage", false);
}
// Plane stress (sigma_zz = 0, lambda*): the damage laws' tangents with
// their plane-stress equivalent strains.
TEST(MaterialsDamage, TangentSimoJuPlaneStress)
{
  check_tangent<2>("Simo-Ju damage", false, true);
}
TEST(MaterialsDamage, TangentDruckerPragerPlaneStress)
{
  check_tangent<2>("Drucker-Prager damage", false, true);
}
TEST(MaterialsDamage, TangentDruckerPrager3D)
{
  check_tangent<3>("Drucker-Prager damage", false);
}

// Crack band: a uniaxial tension test dissipates G_f / l per unit volume,
// and the law books that energy as dissipated (dissipated_energy_density,
// the damage_dissipation column).
// The integral is taken to 80 kappa_0, where the exponential tail left out
// is f_t kappa_0 exp(-79 A) / A (A = 2 / (2 E G_f / (l f_t^2) - 1) = 0.032
// for l = 1 cm: 8 % of the total); so the exponential law is checked on the
// closed form of the part up to 80 kappa_0, to 0.1 % (the trapezoidal rule
// with 200000 steps is exact to 1e-6 there), and that part plus the tail
// is G_f / l. The linear law reaches d = 1 at kappa_u = 2 E G_f / (l f_t^2)
// kappa_0 = 56 kappa_0 of its own f_t: its whole triangle is checked
// against G_f / l.
TEST(MaterialsDamage, UniaxialDissipation)
{
  const double k0    = ft / young;
  const double ratio = 2. * young * Gf / (element * ft * ft);
  {
    double       peak = 0.;
    Booked       booked;
    const double W = uniaxial_dissipation("Simo-Ju damage", peak, 0., &booked);
    const double A = 2. / (ratio - 1.);
    // int_0^k0 E e de + int_k0^60k0 f_t exp(A (1 - e/k0)) de
    const double exact =
      0.5 * ft * k0 + ft * k0 / A * (1. - std::exp(-A * 79.));
    EXPECT_NEAR(W, exact, 1e-3 * exact);
    // with the tail, the crack band's G_f / l
    EXPECT_NEAR(W + ft * k0 / A * std::exp(-A * 79.),
                Gf / element,
                1e-3 * Gf / element);
    EXPECT_NEAR(peak, ft, 1e-3 * ft);
    // the booked dissipation D(kappa) is the work less the energy still
    // stored (the stress at 80 kappa_0 is 8 % of f_t), to the rule's 1e-3
    EXPECT_NEAR(booked.dissipated, W - booked.stored, 1e-3 * W);
    std::cout << "Simo-Ju: booked " << booked.dissipated << " J/m^3, work " << W
              << " less stored " << booked.stored << std::endl;
    std::cout << "Simo-Ju: dissipated to 80 kappa_0 " << W << " J/m^3, closed "
              << "form " << exact << ", G_f / l = " << Gf / element << ", peak "
              << peak << " Pa" << std::endl;
  }
  {
    // Drucker-Prager: its tensile strength is 6 c cos phi / (3 + sin phi)
    MaterialProperties p   = properties("Drucker-Prager damage");
    const double       phi = p.friction_angle * M_PI / 180.;
    const double ft_dp = 6. * p.cohesion * std::cos(phi) / (3. + std::sin(phi));
    const double k0_dp = ft_dp / young;
    const double r_dp  = 2. * young * Gf / (element * ft_dp * ft_dp);
    double       peak  = 0.;
    Booked       booked;
    const double W =
      uniaxial_dissipation("Drucker-Prager damage", peak, 0., &booked);
    // d = 1 at kappa_u = r_dp k0_dp: the triangle f_t kappa_u / 2 = G_f / l
    // if kappa_u lies in the test's strain range, 80 f_t / E
    const double e_end = 80. * ft / young;
    ASSERT_LT(r_dp * k0_dp, e_end);
    EXPECT_NEAR(W, Gf / element, 1e-3 * Gf / element);
    EXPECT_NEAR(peak, ft_dp, 1e-3 * ft_dp);
    // d = 1 at the end: all of the work is booked as dissipated
    EXPECT_NEAR(booked.dissipated, W, 1e-3 * W);
    std::cout << "Drucker-Prager: dissipated " << W
              << " J/m^3, G_f / l = " << Gf / element << ", peak " << peak
              << " Pa (closed form " << ft_dp << ")" << std::endl;
  }
}

// Softening length L: an element of size l dissipates G_f / max(l, L).
// The Drucker-Prager triangle of the test above with L = 3 l dissipates
// G_f / (3 l) (the same 0.1 % as there: the triangle ends inside the
// strain range, and the trapezoidal rule is exact to 1e-6 on it), and
// L = l / 2 leaves the crack band's G_f / l. A different length, by the
// law's shape, moves the result by 50 % or more.
TEST(MaterialsDamage, SofteningLength)
{
  double       peak = 0.;
  const double W3 =
    uniaxial_dissipation("Drucker-Prager damage", peak, 3. * element);
  EXPECT_NEAR(W3, Gf / (3. * element), 1e-3 * Gf / (3. * element));
  const double W_half =
    uniaxial_dissipation("Drucker-Prager damage", peak, 0.5 * element);
  EXPECT_NEAR(W_half, Gf / element, 1e-3 * Gf / element);
  std::cout << "Drucker-Prager, L = 3 l: dissipated " << W3
            << " J/m^3, G_f / L = " << Gf / (3. * element)
            << "; L = l / 2: " << W_half << " J/m^3, G_f / l = " << Gf / element
            << std::endl;

  // a length at or beyond 2 E G_f / f_t^2 would snap back: refused
  MaterialProperties props  = properties("Simo-Ju damage");
  props.softening_length    = 1.; // > 0.63 m
  const auto            law = create_material<2>(props);
  MaterialPointState<2> state, out;
  state.element_size = element;
  Tensor<2, 2> P;
  Tensor<4, 2> A;
  EXPECT_THROW(law->evaluate(unit_symmetric_tensor<2>(), state, P, A, out),
               UnrecoverableStepError);
}

// An element larger than the crack-band limit 2 E G_f / f_t^2 (one crushed
// under a tool during a run: its size is that of its reference volume)
// softens at the steepest the law allows, over the limit / 1.05, instead
// of failing the run: the Drucker-Prager triangle then dissipates
// 1.05 G_f / limit. The booked D(kappa), the closed form, is that to
// round-off (1e-9); the test's trapezoidal stress work, on a triangle only
// 5 % of the onset strain wide, is 0.54 % more (measured; 1 % allowed).
// Without the cap the element snapped back and the run stopped (the chisel
// at d = 10 mm with Prior gap 0.1, doc/validation.md 9.6).
TEST(MaterialsDamage, CrushedElementSoftensBrittle)
{
  MaterialProperties p   = properties("Drucker-Prager damage");
  const double       phi = p.friction_angle * M_PI / 180.;
  const double ft_dp = 6. * p.cohesion * std::cos(phi) / (3. + std::sin(phi));
  const double limit = 2. * young * Gf / (ft_dp * ft_dp);
  double       peak  = 0.;
  Booked       booked;
  const double W = uniaxial_dissipation(
    "Drucker-Prager damage", peak, 0., &booked, 3. * limit);
  const double expected = IsotropicDamage<3>::brittle_margin * Gf / limit;
  EXPECT_NEAR(booked.dissipated, expected, 1e-9 * expected);
  EXPECT_NEAR(W, expected, 1e-2 * expected);
  EXPECT_NEAR(peak, ft_dp, 1e-3 * ft_dp);
  std::cout << "Drucker-Prager, element 3 x the limit " << limit
            << " m: dissipated " << W << " J/m^3, 1.05 G_f / limit " << expected
            << std::endl;
}

// Drucker-Prager onset against the closed forms: uniaxial compression in
// 3D starts damage at f_c = 2 c cos phi / (1 - sin phi) (the Mohr-Coulomb
// value the cone is matched to), and in 2D plane strain, where the
// effective stress has S_zz = nu S_xx, at s with
//   s (sqrt((1 - nu + nu^2) / 3) - alpha (1 + nu)) = k.
// Checked as d = 0 at 0.999 of the onset strain and d > 0 at 1.001.
TEST(MaterialsDamage, DruckerPragerOnset)
{
  const MaterialProperties p   = properties("Drucker-Prager damage");
  const double             phi = p.friction_angle * M_PI / 180.;
  const double fc = 2. * p.cohesion * std::cos(phi) / (1. - std::sin(phi));
  const double alpha =
    2. * std::sin(phi) / (std::sqrt(3.) * (3. - std::sin(phi)));
  const double k =
    6. * p.cohesion * std::cos(phi) / (std::sqrt(3.) * (3. - std::sin(phi)));
  {
    const auto law = create_material<3>(p);
    for (const double factor : {0.999, 1.001})
      {
        const double          e = -factor * fc / young;
        MaterialPointState<3> state, out;
        state.element_size = element;
        Tensor<2, 3> P;
        Tensor<4, 3> A;
        law->evaluate(stretch<3>({{e, -nu * e, -nu * e}}), state, P, A, out);
        if (factor < 1.)
          EXPECT_EQ(out.internal[InternalVariable::damage], 0.);
        else
          EXPECT_GT(out.internal[InternalVariable::damage], 0.);
      }
    std::cout << "3D uniaxial compression onset f_c = " << fc << " Pa\n";
  }
  {
    const double s =
      k / (std::sqrt((1. - nu + nu * nu) / 3.) - alpha * (1. + nu));
    // plane strain, S_yy = 0: E_yy = -nu / (1 - nu) E_xx, S_xx = E E_xx /
    // (1 - nu^2)
    const auto law = create_material<2>(p);
    for (const double factor : {0.999, 1.001})
      {
        const double          e = -factor * s * (1. - nu * nu) / young;
        MaterialPointState<2> state, out;
        state.element_size = element;
        Tensor<2, 2> P;
        Tensor<4, 2> A;
        law->evaluate(
          stretch<2>({{e, -nu / (1. - nu) * e, 0.}}), state, P, A, out);
        if (factor < 1.)
          EXPECT_EQ(out.internal[InternalVariable::damage], 0.);
        else
          EXPECT_GT(out.internal[InternalVariable::damage], 0.);
      }
    std::cout << "2D plane-strain uniaxial compression onset " << s << " Pa\n";
  }
}

// Tension only: a compressive state that the energy norm damages leaves the
// tension-only norm undamaged; in uniaxial tension the two agree.
TEST(MaterialsDamage, TensionOnly)
{
  const auto tension = create_material<3>(properties("Simo-Ju damage", true));
  const auto energy  = create_material<3>(properties("Simo-Ju damage", false));
  MaterialPointState<3> state, out_t, out_e;
  state.element_size = element;
  Tensor<2, 3> P;
  Tensor<4, 3> A;
  // hydrostatic compression at 3 times the onset strain
  const double e = -3. * ft / young;
  tension->evaluate(stretch<3>({{e, e, e}}), state, P, A, out_t);
  energy->evaluate(stretch<3>({{e, e, e}}), state, P, A, out_e);
  EXPECT_EQ(out_t.internal[InternalVariable::damage], 0.);
  EXPECT_GT(out_e.internal[InternalVariable::damage], 0.);
  // uniaxial tension
  const double t = 2. * ft / young;
  tension->evaluate(stretch<3>({{t, -nu * t, -nu * t}}), state, P, A, out_t);
  energy->evaluate(stretch<3>({{t, -nu * t, -nu * t}}), state, P, A, out_e);
  EXPECT_NEAR(out_t.internal[InternalVariable::damage],
              out_e.internal[InternalVariable::damage],
              1e-12);
  EXPECT_NEAR(out_t.internal[InternalVariable::equivalent_strain], t, 1e-9 * t);
}

// An element too large for the crack band (during a run: the set-up
// refuses such a mesh) is brittle, Simo-Ju's exponential at A = 40: at
// twice the onset strain it is broken (d = 1 - exp(-40) / 2). A Softening
// length that large is refused with a message that says what to do.
TEST(MaterialsDamage, ElementTooLarge)
{
  MaterialProperties    props = properties("Simo-Ju damage");
  const auto            law   = create_material<2>(props);
  MaterialPointState<2> state, out;
  state.element_size = 1.; // > 2 E G_f / f_t^2 = 0.63 m
  Tensor<2, 2> P;
  Tensor<4, 2> A;
  const double e = 2. * ft / young;
  law->evaluate(stretch<2>({{e, -nu * e, 0.}}), state, P, A, out);
  EXPECT_NEAR(out.internal[InternalVariable::damage], 1., 1e-12);
  props.softening_length = 1.;
  const auto too_long    = create_material<2>(props);
  try
    {
      too_long->evaluate(unit_symmetric_tensor<2>(), state, P, A, out);
      FAIL() << "no error";
    }
  catch (const std::runtime_error &e)
    {
      EXPECT_NE(std::string(e.what()).find("shorten it or raise Fracture "
                                           "energy"),
                std::string::npos)
        << e.what();
    }
}

// ---------------------------------------------------------------------
// Crushed stiffness = bulk: a damaged element keeps the sound bulk modulus
// K = lambda + 2 mu / 3 against compression (S_c = K ln J C^-1, J < 1).
// ---------------------------------------------------------------------
namespace
{
  MaterialProperties
    crushed(const std::string &model)
  {
    MaterialProperties p = properties(model, false);
    p.crushed_bulk       = true;
    return p;
  }

  double
    bulk_modulus()
  {
    return young / (3. * (1. - 2. * nu));
  }

  /// A point broken at t (d = 1, kappa far past the onset).
  template <int dim>
  MaterialPointState<dim>
    broken()
  {
    MaterialPointState<dim> state;
    state.element_size                               = element;
    state.internal[InternalVariable::damage_history] = 1.;
    state.internal[InternalVariable::damage]         = 1.;
    return state;
  }

  /// max |sigma_ij - p delta_ij| over the Cauchy stress of f from `state`.
  template <int dim>
  double
    deviation_from(const Material<dim>           &law,
                   const Tensor<2, dim>          &f,
                   const MaterialPointState<dim> &state,
                   const double                   p)
  {
    Tensor<2, dim>          P;
    Tensor<4, dim>          A;
    MaterialPointState<dim> out;
    law.evaluate(f, state, P, A, out);
    double worst = 0.;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        worst = std::max(worst, std::abs(out.stress[i][j] - (i == j ? p : 0.)));
    return worst;
  }

  // The consistent tangent of a loading step in compression (J < 1) from a
  // damaged state: compression of 0.5-0.7 % with a lateral expansion of
  // up to 0.1 % (J about 0.995; d rises from 0.3), so that both the
  // crushed bulk's tangent and the damage term -d' (S_bar - S_c) (x)
  // d eps/dE are exercised. Tolerance as for the other tangents.
  template <int dim>
  void
    check_crushed_tangent(const std::string &model)
  {
    const auto   law  = create_material<dim>(crushed(model));
    const auto   none = create_material<dim>(properties(model, false));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1., 1.);
    for (unsigned int trial = 0; trial < 4; ++trial)
      {
        MaterialPointState<dim> state;
        state.element_size                               = element;
        state.internal[InternalVariable::damage_history] = 2.e-4;
        state.internal[InternalVariable::damage]         = 0.3;
        Tensor<2, dim> f = unit_symmetric_tensor<dim>();
        f[0][0] -= (6. + u(rng)) * 1e-3;
        f[1][1] += 0.5e-3 * (1. + u(rng));
        f[0][1] += 0.4e-3 * u(rng);
        f[1][0] += 0.4e-3 * u(rng);
        if (dim == 3)
          f[2][2] += 0.5e-3 * (1. + u(rng));
        ASSERT_LT(determinant(f), 1.);
        double       d     = 0.;
        const double error = tangent_error(*law, f, state, d);
        EXPECT_LT(error, fd_tolerance) << model << " trial " << trial;
        EXPECT_GT(d, 0.3) << "the step must load the damage";
        // and the crushed part must be there to be tested: the stress
        // differs from that of Crushed stiffness = none by > 10 %
        Tensor<2, dim>          P_bulk, P_none;
        Tensor<4, dim>          A;
        MaterialPointState<dim> out;
        law->evaluate(f, state, P_bulk, A, out);
        none->evaluate(f, state, P_none, A, out);
        EXPECT_GT((P_bulk - P_none).norm(), 0.1 * P_none.norm());
        std::cout << model << " crushed bulk " << dim << "D trial " << trial
                  << ": d = " << d << ", relative tangent error " << error
                  << std::endl;
      }
  }
} // namespace

TEST(MaterialsDamage, CrushedBulkTangentDruckerPrager2D)
{
  check_crushed_tangent<2>("Drucker-Prager damage");
}
TEST(MaterialsDamage, CrushedBulkTangentDruckerPrager3D)
{
  check_crushed_tangent<3>("Drucker-Prager damage");
}
TEST(MaterialsDamage, CrushedBulkTangentSimoJu3D)
{
  check_crushed_tangent<3>("Simo-Ju damage");
}

// A broken point (d = 1) with the crushed bulk: under hydrostatic
// compression to J = 0.9 it carries the pressure of the sound bulk,
// sigma = K ln J / J I (-2.37 GPa here: the (1 - d) part is the Residual
// stiffness 1e-6 of it, so 1e-5 relative); in an isochoric shear of 0.1
// and in a tension of 1 % it carries only the residual stiffness (below
// 1e-5 of K times the strain). Without it (none) the compression is
// carried by the residual stiffness alone. Its energy density is
// K (ln J)^2 / 2 per reference volume.
TEST(MaterialsDamage, CrushedBulkCarriesPressureOnly)
{
  const double K = bulk_modulus();
  for (const std::string model : {"Drucker-Prager damage", "Simo-Ju damage"})
    {
      const auto         law  = create_material<3>(crushed(model));
      const auto         none = create_material<3>(properties(model, false));
      const double       s    = std::cbrt(0.9);
      const Tensor<2, 3> f    = s * Tensor<2, 3>(unit_symmetric_tensor<3>());
      const double       p    = K * std::log(0.9) / 0.9;
      EXPECT_LT(deviation_from(*law, f, broken<3>(), p), 1e-5 * std::abs(p))
        << model;
      EXPECT_GT(deviation_from(*none, f, broken<3>(), p), 0.99 * std::abs(p))
        << model;

      Tensor<2, 3> shear = unit_symmetric_tensor<3>();
      shear[0][1]        = 0.1;
      EXPECT_LT(deviation_from(*law, shear, broken<3>(), 0.), 1e-5 * K * 0.1)
        << model;
      const Tensor<2, 3> tension =
        1.01 * Tensor<2, 3>(unit_symmetric_tensor<3>());
      EXPECT_LT(deviation_from(*law, tension, broken<3>(), 0.), 1e-5 * K * 0.01)
        << model;

      Tensor<2, 3>          P;
      Tensor<4, 3>          A;
      MaterialPointState<3> out;
      law->evaluate(f, broken<3>(), P, A, out);
      const double W = law->strain_energy_density(out) * 0.9;
      EXPECT_NEAR(W,
                  0.5 * K * std::log(0.9) * std::log(0.9),
                  1e-5 * 0.5 * K * std::log(0.9) * std::log(0.9))
        << model;
    }
}

// Plane strain sigma_zz of a half-damaged point with the crushed bulk in
// compression (d = 0.5 kept: the near-hydrostatic state does not load the
// Drucker-Prager cone): the 2D law's out_of_plane_stress against the zz
// stress of the 3D law under the same in-plane gradient with F_zz = 1. The
// (1 - d) part is nu tr sigma_bar, exact to first order in the strain (the
// strain is 1.5 %: tolerance 3 times that of the stress, as the linear
// law's test); the crushed pressure is isotropic, so it enters whole. The
// plain nu (sigma_xx + sigma_yy), which takes the pressure for an elastic
// stress, misses by more than that.
TEST(MaterialsDamage, CrushedBulkOutOfPlaneStress)
{
  const auto law_2d = create_material<2>(crushed("Drucker-Prager damage"));
  const auto law_3d = create_material<3>(crushed("Drucker-Prager damage"));
  MaterialPointState<2> old_2d, new_2d;
  MaterialPointState<3> old_3d, new_3d;
  old_2d.element_size = old_3d.element_size = element;
  old_2d.internal[InternalVariable::damage] =
    old_3d.internal[InternalVariable::damage] = 0.5;
  Tensor<2, 2> g                              = unit_symmetric_tensor<2>();
  g[0][0]                                     = 0.985;
  g[1][1]                                     = 0.99;
  g[0][1]                                     = 0.001;
  Tensor<2, 3> g3                             = unit_symmetric_tensor<3>();
  for (unsigned int i = 0; i < 2; ++i)
    for (unsigned int j = 0; j < 2; ++j)
      g3[i][j] = g[i][j];
  Tensor<2, 2> P2;
  Tensor<4, 2> A2;
  Tensor<2, 3> P3;
  Tensor<4, 3> A3;
  law_2d->evaluate(g, old_2d, P2, A2, new_2d);
  law_3d->evaluate(g3, old_3d, P3, A3, new_3d);
  ASSERT_EQ(new_2d.internal[InternalVariable::damage], 0.5);
  ASSERT_EQ(new_3d.internal[InternalVariable::damage], 0.5);
  const double szz   = law_2d->out_of_plane_stress(new_2d.stress,
                                                 new_2d.deformation_gradient,
                                                 new_2d.internal);
  const double scale = new_3d.stress.norm();
  EXPECT_NEAR(szz, new_3d.stress[2][2], 3. * 0.015 * scale);
  const double plain = nu * (new_2d.stress[0][0] + new_2d.stress[1][1]);
  EXPECT_GT(std::abs(plain - new_3d.stress[2][2]), 3. * 0.015 * scale);
  std::cout << "crushed bulk sigma_zz: 2D " << szz << ", 3D "
            << new_3d.stress[2][2] << ", nu tr " << plain << " Pa\n";
}

// Damage viscosity (Duvaut-Lions, `Damage viscosity`): under a strain held
// at 3 kappa_0 from a sound state, backward Euler relaxes d towards the
// law's d_inf = d(3 kappa_0) as d_n = d_inf (1 - (1 + r)^-n), r = dt / eta
// (closed form of the recursion d_n = (d_{n-1} + r d_inf) / (1 + r)); the
// booked dissipation is Y (d_n - d_0) with Y = psi_0 = 1/2 S_bar : E at the
// held strain (computed here from lambda, mu), to round-off; a viscosity
// of 1e-12 s gives the rate-independent d in one step.
TEST(MaterialsDamage, ViscousDamageRelaxesByBackwardEuler)
{
  const double       kappa_0 = ft / young, e = 3. * kappa_0;
  MaterialProperties props      = properties("Simo-Ju damage", false);
  const auto         sound      = create_material<3>(props);
  props.damage_viscosity        = 1e-3;
  const auto            viscous = create_material<3>(props);
  const Tensor<2, 3>    f       = stretch<3>({{e, -nu * e, -nu * e}});
  Tensor<2, 3>          P;
  Tensor<4, 3>          A;
  MaterialPointState<3> state, out;
  state.element_size = element;
  sound->evaluate(f, state, P, A, out);
  const double d_inf = out.internal[InternalVariable::damage];
  ASSERT_GT(d_inf, 0.1);
  ASSERT_LT(d_inf, 0.9);

  const double lambda = young * nu / ((1. + nu) * (1. - 2. * nu)),
               mu     = young / (2. * (1. + nu));
  const double tr = e * (1. - 2. * nu), EE = e * e * (1. + 2. * nu * nu);
  const double psi0 = 0.5 * (lambda * tr * tr + 2. * mu * EE);

  const double dt = 2.5e-4, r = dt / props.damage_viscosity;
  state.time_step = dt;
  double booked   = 0.;
  for (unsigned int n = 1; n <= 20; ++n)
    {
      viscous->evaluate(f, state, P, A, out);
      booked += viscous->dissipated_energy_density(state, out);
      const double d = out.internal[InternalVariable::damage];
      EXPECT_NEAR(d, d_inf * (1. - std::pow(1. + r, -double(n))), 1e-12)
        << "step " << n;
      state.internal = out.internal;
    }
  const double d_20 = state.internal[InternalVariable::damage];
  EXPECT_NEAR(booked, psi0 * d_20, 1e-9 * psi0);

  props.damage_viscosity     = 1e-12;
  const auto            fast = create_material<3>(props);
  MaterialPointState<3> fresh;
  fresh.element_size = element;
  fresh.time_step    = dt;
  fast->evaluate(f, fresh, P, A, out);
  EXPECT_NEAR(out.internal[InternalVariable::damage], d_inf, 1e-8);
}

// The consistent tangent with a damage viscosity: its softening term
// scaled by r / (1 + r), against central differences (the tolerance of the
// other tangents); the damage lies between d_t and the rate-independent d.
TEST(MaterialsDamage, ViscousDamageTangent3D)
{
  for (const std::string model : {"Simo-Ju damage", "Drucker-Prager damage"})
    {
      MaterialProperties props  = properties(model, false);
      const auto         sound  = create_material<3>(props);
      props.damage_viscosity    = 1e-3;
      const auto            law = create_material<3>(props);
      MaterialPointState<3> state;
      state.element_size                               = element;
      state.time_step                                  = 2.5e-4;
      state.internal[InternalVariable::damage_history] = 1.2e-4;
      state.internal[InternalVariable::damage]         = 0.05;
      Tensor<2, 3> f = unit_symmetric_tensor<3>();
      f[0][0] += 2.8e-4;
      f[1][1] += 0.2e-4;
      f[0][1] += 0.3e-4;
      f[1][0] += 0.1e-4;
      f[2][2] -= 0.2e-4;
      double       d     = 0.;
      const double error = tangent_error(*law, f, state, d);
      EXPECT_LT(error, fd_tolerance) << model;
      Tensor<2, 3>          P;
      Tensor<4, 3>          A;
      MaterialPointState<3> out;
      sound->evaluate(f, state, P, A, out);
      const double d_rate_independent = out.internal[InternalVariable::damage];
      EXPECT_GT(d, 0.05) << model;
      EXPECT_LT(d, d_rate_independent) << model;
      // backward Euler with r = 0.25
      EXPECT_NEAR(d, (0.05 + 0.25 * d_rate_independent) / 1.25, 1e-12) << model;
      std::cout << model << " viscous: d = " << d << " (rate-independent "
                << d_rate_independent << "), relative tangent error " << error
                << std::endl;
    }
}
