// The closed-form cutting models of one tool (Evans, Nishimatsu, CSM)
// against values computed independently: by hand where the model has a
// closed value, else by a separate Python evaluation of the published
// formula (the numbers below, 6 to 7 digits), and their scaling laws.
#include <pfem/excavation/cutting_models.h>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace pfem;

namespace
{
  constexpr double deg = M_PI / 180.;
}

// The uniaxial Mohr circles of UCS (compression) and sigma_t (tension)
// touch the envelope tau = c + sigma tan(phi): the distance from each
// centre to the line is the circle's radius.
TEST(CuttingModels, MohrCoulombStrengthsTouchTheEnvelope)
{
  const double c = 10e6, phi = 30. * deg;
  const auto   s = mohr_coulomb_strengths(c, phi);
  // compression positive along sigma: centre UCS/2, radius UCS/2
  EXPECT_NEAR((c + 0.5 * s.compressive * std::tan(phi)) * std::cos(phi),
              0.5 * s.compressive,
              1e-9 * c);
  // tension: centre -sigma_t/2, radius sigma_t/2
  EXPECT_NEAR((c - 0.5 * s.tensile * std::tan(phi)) * std::cos(phi),
              0.5 * s.tensile,
              1e-9 * c);
  // phi = 30 deg: UCS = 2 sqrt(3) c, sigma_t = (2 / sqrt(3)) c
  EXPECT_NEAR(s.compressive / c, 2. * std::sqrt(3.), 1e-12);
  EXPECT_NEAR(s.tensile / c, 2. / std::sqrt(3.), 1e-12);
  EXPECT_THROW(mohr_coulomb_strengths(0., phi), std::invalid_argument);
}

// Evans at rake 0: theta = 45 deg, F_c / (sigma_t d) = 2 + 2 sqrt(2)
// exactly; at rake 20 deg 2.690172 (Python). Linear in d, falling with
// the rake angle.
TEST(CuttingModels, EvansChisel)
{
  const double st = 5e6, d = 0.01;
  EXPECT_NEAR(evans_cutting_force(st, d, 0.) / (st * d),
              2. + 2. * std::sqrt(2.),
              1e-12);
  EXPECT_NEAR(evans_cutting_force(st, d, 20. * deg) / (st * d), 2.690172, 1e-6);
  EXPECT_NEAR(evans_cutting_force(st, 2. * d, 20. * deg) /
                evans_cutting_force(st, d, 20. * deg),
              2.,
              1e-12);
  EXPECT_LT(evans_cutting_force(st, d, 20. * deg),
            evans_cutting_force(st, d, 0.));
  EXPECT_THROW(evans_cutting_force(st, 0., 0.), std::invalid_argument);
  EXPECT_THROW(evans_cutting_force(st, d, M_PI / 2.), std::invalid_argument);
}

// Nishimatsu, phi = 30 deg, tool friction 0.3 (i = 16.70 deg): rake 0
// (n = 11.3) 0.4954459 c d, rake 20 deg (n = 7.7) 0.3609200 c d (Python).
// Linear in d.
TEST(CuttingModels, NishimatsuChisel)
{
  const double c = 10e6, d = 0.01, phi = 30. * deg, i = std::atan(0.3);
  EXPECT_NEAR(nishimatsu_cutting_force(c, d, 0., phi, i) / (c * d),
              0.4954459,
              1e-7);
  EXPECT_NEAR(nishimatsu_cutting_force(c, d, 20. * deg, phi, i) / (c * d),
              0.3609200,
              1e-7);
  EXPECT_NEAR(nishimatsu_cutting_force(c, 2. * d, 0., phi, i) /
                nishimatsu_cutting_force(c, d, 0., phi, i),
              2.,
              1e-12);
  // For this rock the two models bracket a band of a factor 11: Evans
  // with the Mohr-Coulomb tensile strength of the same c and phi is the
  // upper bound.
  const double st = mohr_coulomb_strengths(c, phi).tensile;
  EXPECT_GT(evans_cutting_force(st, d, 0.),
            10. * nishimatsu_cutting_force(c, d, 0., phi, i));
  EXPECT_THROW(nishimatsu_cutting_force(c, d, 0., M_PI / 2., i),
               std::invalid_argument);
}

// The 17-inch disc of issue 30: R = 216 mm, T = 20 mm, s = 80 mm,
// UCS 150 MPa, BTS 10 MPa, psi = 0. Python: p = 5 / 7.5 / 10 mm gives
// F_N 212.5910 / 242.8002 / 266.6221 kN and F_R 23.00467 / 32.27312 /
// 41.04308 kN. F_R / F_N = tan(phi / 2); F scales with 1 / (1 + psi).
TEST(CuttingModels, CsmDiscCutter)
{
  const double R = 0.216, T = 0.02, s = 0.08, ucs = 150e6, bts = 10e6;
  const double p[]  = {0.005, 0.0075, 0.01};
  const double FN[] = {212.5910e3, 242.8002e3, 266.6221e3};
  const double FR[] = {23.00467e3, 32.27312e3, 41.04308e3};
  double       last = 0.;
  for (unsigned int k = 0; k < 3; ++k)
    {
      const DiscCutterForces f = csm_disc_forces(R, T, s, p[k], ucs, bts);
      EXPECT_NEAR(f.normal / FN[k], 1., 1e-6) << p[k];
      EXPECT_NEAR(f.rolling / FR[k], 1., 1e-6) << p[k];
      EXPECT_NEAR(f.rolling / f.normal,
                  std::tan(0.5 * std::acos((R - p[k]) / R)),
                  1e-12);
      EXPECT_NEAR(f.specific_energy, f.rolling / (s * p[k]), 1e-6);
      EXPECT_GT(f.normal, last);
      last = f.normal;
    }
  EXPECT_NEAR(csm_disc_forces(R, T, s, 0.005, ucs, bts, 0.1).total * 1.1,
              csm_disc_forces(R, T, s, 0.005, ucs, bts).total,
              1e-6);
  EXPECT_THROW(csm_disc_forces(R, T, s, R, ucs, bts), std::invalid_argument);
}
