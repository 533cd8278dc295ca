// Plane strain sigma_zz (Material::out_of_plane_stress): the 2D laws'
// out-of-plane stress against the 3D law evaluated on the same deformation
// with F_zz = 1 (an independent computation: the 3D evaluate knows nothing
// of the 2D formula).
#include <pfem/materials/material.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pfem;

namespace
{
  MaterialProperties
    properties(const std::string &model)
  {
    MaterialProperties p;
    p.model            = model;
    p.youngs_modulus   = 20.5e9;
    p.poisson_ratio    = 0.15;
    p.tensile_strength = 2.8e6;
    p.fracture_energy  = 100.;
    return p;
  }

  /// One step from the unstressed state with the in-plane gradient g (2D)
  /// and g embedded with g_zz = 1 (3D); returns (sigma_zz of the 2D law's
  /// out_of_plane_stress, sigma_zz of the 3D law, the 3D stress scale).
  std::array<double, 3>
    compare(const std::string &model, const Tensor<2, 2> &g)
  {
    const auto            law_2d = create_material<2>(properties(model));
    const auto            law_3d = create_material<3>(properties(model));
    MaterialPointState<2> old_2d, new_2d;
    MaterialPointState<3> old_3d, new_3d;
    old_2d.element_size = old_3d.element_size = 0.01;
    Tensor<2, 2> P2;
    Tensor<4, 2> A2;
    law_2d->evaluate(g, old_2d, P2, A2, new_2d);
    Tensor<2, 3> g3;
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int j = 0; j < 2; ++j)
        g3[i][j] = g[i][j];
    g3[2][2] = 1.;
    Tensor<2, 3> P3;
    Tensor<4, 3> A3;
    law_3d->evaluate(g3, old_3d, P3, A3, new_3d);
    // the in-plane stresses of the two must be the same, or the
    // comparison of sigma_zz means nothing
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int j = 0; j < 2; ++j)
        EXPECT_NEAR(new_2d.stress[i][j],
                    new_3d.stress[i][j],
                    1e-12 * new_3d.stress.norm());
    return {law_2d->out_of_plane_stress(new_2d.stress,
                                        new_2d.deformation_gradient,
                                        new_2d.internal),
            new_3d.stress[2][2],
            new_3d.stress.norm()};
  }

  Tensor<2, 2>
    gradient(const double exx, const double eyy, const double gxy)
  {
    Tensor<2, 2> g;
    g[0][0] = 1. + exx;
    g[1][1] = 1. + eyy;
    g[0][1] = gxy;
    g[1][0] = 0.3 * gxy;
    return g;
  }
} // namespace

// Neo-Hookean: sigma_zz = lambda ln J / J is the zz part of the 3D stress
// exactly (round-off), at a finite strain of 10 %.
TEST(PlaneStrainStress, NeoHookeanEqualsThe3DLawAtFiniteStrain)
{
  const auto r = compare("Neo-Hookean", gradient(0.1, -0.07, 0.05));
  EXPECT_GT(std::abs(r[1]), 1e-3 * r[2]);
  EXPECT_NEAR(r[0], r[1], 1e-12 * r[2]);
}

// The incremental linear law: nu (sigma_xx + sigma_yy) is its zz stress to
// first order in the strain: at 1e-5 the difference is O(strain) = 1e-5 of
// the stress (tolerance 3e-5), at 1e-2 it is visible but below 3e-2.
TEST(PlaneStrainStress, LinearElasticToFirstOrderInTheStrain)
{
  for (const double e : {1e-5, 1e-2})
    {
      const auto r = compare("linear elastic", gradient(e, -0.6 * e, 0.4 * e));
      EXPECT_GT(std::abs(r[1]), 1e-3 * r[2]);
      EXPECT_NEAR(r[0], r[1], 3. * e * r[2]) << "strain " << e;
    }
}

// Simo-Ju damage in its elastic range (strain below the threshold
// f_t / E ~ 1.4e-4): the same as the linear law.
TEST(PlaneStrainStress, DamageLawInItsElasticRange)
{
  const auto r = compare("Simo-Ju damage", gradient(-2e-5, -1e-5, 1e-5));
  EXPECT_GT(std::abs(r[1]), 1e-3 * r[2]);
  EXPECT_NEAR(r[0], r[1], 1e-4 * r[2]);
}

// Plane stress (MaterialProperties::plane_stress, the model's Plane model):
// the 2D law under the strain of uniaxial stress, eps_xx = e, eps_yy =
// -nu e, gives sigma_xx = E e and sigma_yy = 0 (an independent statement:
// Hooke's law with sigma_zz = sigma_yy = 0); sigma_zz is 0. To first order
// in the strain for the incremental law: e = 1e-6, tolerance 1e-5 of E e.
// The same strain in plane strain gives sigma_xx = (lambda (1 - nu) + 2 mu)
// e, 2.8 % above E e at nu = 0.15: the plane-strain law fails the test.
TEST(PlaneStressLaw, UniaxialStressStateOfTheSmallStrainLaws)
{
  for (const std::string model : {"linear elastic", "Simo-Ju damage"})
    {
      MaterialProperties props  = properties(model);
      props.plane_stress        = true;
      const auto            law = create_material<2>(props);
      MaterialPointState<2> old_state, new_state;
      old_state.element_size = 0.01;
      const double e         = 1e-6; // below the damage threshold
      Tensor<2, 2> P;
      Tensor<4, 2> A;
      Tensor<2, 2> g;
      g[0][0] = 1. + e;
      g[1][1] = 1. - props.poisson_ratio * e;
      law->evaluate(g, old_state, P, A, new_state);
      const double E = props.youngs_modulus;
      EXPECT_NEAR(new_state.stress[0][0], E * e, 1e-5 * E * e) << model;
      EXPECT_NEAR(new_state.stress[1][1], 0., 1e-5 * E * e) << model;
      EXPECT_EQ(law->out_of_plane_stress(new_state.stress,
                                         new_state.deformation_gradient,
                                         new_state.internal),
                0.)
        << model;
      // plane strain: (lambda (1 - nu) + 2 mu) e, 2.8 % above E e
      props.plane_stress               = false;
      const auto            strain_law = create_material<2>(props);
      MaterialPointState<2> s2;
      strain_law->evaluate(g, old_state, P, A, s2);
      EXPECT_GT(std::abs(s2.stress[0][0] / (E * e) - 1.), 1e-2) << model;
    }
}
