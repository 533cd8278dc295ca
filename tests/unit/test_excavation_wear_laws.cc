// §4: the wear and excavation laws (Eqs. 22-29) in closed form, and the
// release of a particle whose lost volume reached its share of the body.
#include <pfem/excavation/damage_release.h>
#include <pfem/excavation/release_marks.h>
#include <pfem/excavation/wear_laws.h>
#include <pfem/system/fe_space.h>

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include "test_mpi_environment.h"

#include "test_meshing_common.h"

#include <cmath>
#include <set>

using namespace pfem;
using namespace pfem::test;

// Relative tolerance of the closed forms: the code evaluates the same
// products in another order (a few ulps).
constexpr double closed_form = 1e-14;

// Eq. (27) at constant F_N and v_t integrates to V = f K F_N v_t t / S:
// linear in time, the same for any split of t into steps.
TEST(WearLaws, ConstantContactIsLinearInTimeAndIndependentOfDt)
{
  const auto   law = create_archard_law(1e-3, 2e9, 1.);
  const double F = 2500., v = 0.8, T = 3.;
  const double exact = 1e-3 * F * v * T / 2e9;
  for (const unsigned int n : {1u, 7u, 100u, 1000u})
    {
      double V = 0., V_half = 0.;
      for (unsigned int k = 0; k < n; ++k)
        {
          V += law->volume_loss(F, v, T / n);
          if (k < n / 2)
            V_half += law->volume_loss(F, v, T / n);
        }
      EXPECT_NEAR(V / exact, 1., 1e3 * closed_form) << n << " steps";
      if (n % 2 == 0)
        {
          EXPECT_NEAR(V_half / exact, 0.5, 1e3 * closed_form);
        }
    }
  // the signs of F_N and v_t do not matter (|F_N| |v_t|)
  EXPECT_DOUBLE_EQ(law->volume_loss(-F, -v, T), law->volume_loss(F, v, T));
}

// Pure indentation (v_t = 0) and an open contact (F_N = 0) lose nothing.
TEST(WearLaws, NoSlidingOrNoForceNoLoss)
{
  const auto pick = create_excavation_law("drag pick", 100., 0.5e7, 1.);
  EXPECT_EQ(pick->volume_loss(1e5, 0., 0.01), 0.);
  EXPECT_EQ(pick->volume_loss(0., 2., 0.01), 0.);
  const auto wear = create_archard_law(1e-4, 1e9, 1.);
  EXPECT_EQ(wear->volume_loss(1e5, 0., 0.01, 0.5), 0.);
}

// Eq. (28): d = 0.5 doubles the excavation rate; d is capped; the
// Archard law does not couple to damage; the acceleration factor
// multiplies the rate and is divided out of the physical estimate.
TEST(WearLaws, DamageCouplingAndAcceleration)
{
  const auto   disc = create_excavation_law("disc cutter", 0.394, 1.88e8, 1.);
  const double V0   = disc->volume_loss(2.5e5, 1., 0.1, 0.);
  EXPECT_NEAR(disc->volume_loss(2.5e5, 1., 0.1, 0.5) / V0, 2., closed_form);
  EXPECT_NEAR(disc->volume_loss(2.5e5, 1., 0.1, 0.9) / V0, 10., 1e-12);
  // capped at 0.99: 100 times, also at d = 1
  EXPECT_NEAR(disc->volume_loss(2.5e5, 1., 0.1, 1., 0.99) / V0, 100., 1e-10);
  EXPECT_NEAR(damage_amplification(0.75, 0.99), 4., closed_form);
  const auto wear = create_archard_law(1e-4, 1e9, 1.);
  EXPECT_EQ(wear->volume_loss(1., 1., 1., 0.5), wear->volume_loss(1., 1., 1.));

  const auto   fast = create_excavation_law("disc cutter", 0.394, 1.88e8, 50.);
  const double V    = fast->volume_loss(2.5e5, 1., 0.1, 0.);
  EXPECT_NEAR(V / V0, 50., closed_form);
  EXPECT_NEAR(fast->physical_volume_loss(V) / V0, 1., closed_form);
}

// Eq. (24): K_dp = tan(beta + alpha) / pi.
TEST(WearLaws, DragPickCoefficientEq24)
{
  EXPECT_NEAR(drag_pick_coefficient(45., 0.), 1. / M_PI, closed_form);
  EXPECT_NEAR(drag_pick_coefficient(10., 5.),
              std::tan(15. * M_PI / 180.) / M_PI,
              closed_form);
  EXPECT_EQ(drag_pick_coefficient(0., 0.), 0.);
  EXPECT_THROW(drag_pick_coefficient(60., 30.), std::invalid_argument);
  EXPECT_THROW(drag_pick_coefficient(-10., 0.), std::invalid_argument);
}

// Eq. (26) with w and s in m. The 17-inch check (doc/theory.md §4.2): a
// disc of edge width 20 mm at 80 mm spacing in hard rock (k_p = 3940,
// UCS = 188 MPa) under its rated 250 kN cuts, per metre rolled, V / g_T =
// K_d F_N / UCS = 5.2e-4 m^2: an 80 mm wide groove 6.5 mm deep, the
// penetration of such a disc (a few mm per revolution). With w and s in
// mm the same formula would give 0.52 m^2, a groove half a metre deep.
TEST(WearLaws, DiscCutterCoefficientEq26)
{
  const double K_d = disc_cutter_coefficient(3940., 0.020, 0.080);
  EXPECT_NEAR(K_d, 0.394, closed_form);
  const double section = K_d * 2.5e5 / 1.88e8; // m^3 per m rolled
  EXPECT_NEAR(section, 5.2394e-4, 1e-7);
  const double depth = section / 0.080;
  EXPECT_GT(depth, 1e-3);
  EXPECT_LT(depth, 2e-2);
  EXPECT_THROW(disc_cutter_coefficient(3940., -0.02, 0.08),
               std::invalid_argument);
}

TEST(WearLaws, BadCoefficientsThrow)
{
  EXPECT_THROW(create_excavation_law("drag pick", 0., 1e7, 1.),
               std::invalid_argument);
  EXPECT_THROW(create_excavation_law("drag pick", 1., -1e7, 1.),
               std::invalid_argument);
  EXPECT_THROW(create_excavation_law("disc cutter", 1., 1e8, 0.),
               std::invalid_argument);
  EXPECT_THROW(create_excavation_law("chisel", 1., 1e8, 1.),
               std::invalid_argument);
  EXPECT_THROW(create_archard_law(1e-3, 0., 1.), std::invalid_argument);
  EXPECT_THROW(create_archard_law(-1e-3, 1e9, 1.), std::invalid_argument);
}

// Fig. 15: a surface particle leaves in exactly the step its accumulated
// loss reaches its tributary volume, and only once; its mass is rho_0
// times its reference volume.
TEST(WearLaws, ReleaseAtTheTributaryVolumeOnce)
{
  AlphaShapeMesher<2> mesher;
  ParticleCloud<2>    cloud;
  Cells<2>            cells;
  add_body(generators::rectangle(Point<2>(0, 0), Point<2>(0.3, 0.1), 0.05),
           0,
           cloud,
           cells);
  initial_topology(mesher, cloud, cells);
  const MeshTopology<2> topology = mesher.build(cloud);
  FESpace<2>            space(MPI_COMM_WORLD);
  space.reinit(cloud, topology);
  const std::vector<double> tributary = tributary_volumes(cloud, space);

  // the middle particle of the top face: (0.15, 0.1)
  unsigned int top = numbers::invalid_unsigned_int;
  for (unsigned int p = 0; p < cloud.size(); ++p)
    if (cloud.position[p].distance(Point<2>(0.15, 0.1)) < 1e-9)
      top = p;
  ASSERT_NE(top, numbers::invalid_unsigned_int);
  ASSERT_TRUE(cloud.has_flag(top, ParticleFlags::free_surface));
  ASSERT_GT(tributary[top], 0.);

  ReleaseMarks<2> marks(cloud);
  // a constant loss rate: 10 steps of a tenth of the volume minus a bit;
  // it must be released in step 11 (when the sum first reaches it)
  const double              dV = tributary[top] / 10.5;
  std::vector<double>       loss(cloud.size(), 0.);
  std::vector<unsigned int> released_in;
  for (unsigned int step = 1; step <= 15; ++step)
    {
      loss[top] += dV;
      for (const unsigned int p :
           volume_released_particles(cloud, tributary, loss))
        {
          EXPECT_EQ(p, top);
          released_in.push_back(step);
          marks.excavated[p] = 1;
        }
    }
  ASSERT_EQ(released_in.size(), 1u);
  EXPECT_EQ(released_in[0], 11u);

  // an interior particle and a prescribed one never leave
  std::fill(loss.begin(), loss.end(), 1.);
  const unsigned int prescribed = top == 0 ? 1 : 0; // a corner, on the surface
  cloud.set_flag(prescribed, ParticleFlags::prescribed, true);
  for (const unsigned int p : volume_released_particles(cloud, tributary, loss))
    {
      EXPECT_TRUE(cloud.has_flag(p, ParticleFlags::free_surface));
      EXPECT_NE(p, prescribed);
      EXPECT_NE(p, top);
    }

  // mass: rho_0 V / det F; stretched by 1.25 in x the reference volume is
  // V / 1.25
  cloud.deformation_gradient[top][0][0] = 1.25;
  EXPECT_NEAR(released_mass(cloud, top, 2600., tributary[top]),
              2600. * tributary[top] / 1.25,
              closed_form * 2600. * tributary[top]);
}
