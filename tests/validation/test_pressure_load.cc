// Validation of the pressure load (a follower load with its tangent, issue
// 12).
//
// (1) ThickCylinder: Lame's thick cylinder under internal pressure,
// prm/thick_cylinder_2d.prm: a quarter
// cross-section a = 0.1 m <= r <= b = 0.2 m (1199 particles, P1 triangles
// of 0.005 m), E = 210 GPa, nu = 0.3, symmetry on x = 0 and y = 0, an
// internal pressure ramped to p = 100 MPa in 4 quasi-static steps with a
// remesh at every step.
//
// References (small strain, A = p a^2 / (b^2 - a^2), B = p a^2 b^2 /
// (b^2 - a^2)):
//   plane strain  u_r = (1 + nu) / E ((1 - 2 nu) A r + B / r)
//   plane stress  u_r = ((1 - nu) A r + (1 + nu) B / r) / E
//   both          sigma_theta = A + B / r^2, sigma_r = A - B / r^2
// and, exactly for any discretisation by equilibrium, the force the
// symmetry plane x = 0 carries: the pressure's x-resultant on the inner
// facets, p times the y-extent of the deformed inner arc, p (a + u_y) with
// u_y the displacement of the inner arc's node on x = 0. A dead load on
// the undeformed facets would give p a: that differs by u_y / a = 9e-4,
// the follower load is checked to 1e-6 (the Newton tolerance).
//
// Measured (plane strain): u_r at the inner arc's 33 particles +0.03 % of
// the reference on the mean, 0.08 % at worst (P1 discretisation error); at
// the outer arc's 64 +0.01 %, 0.05 % at worst; sigma_theta at the 226
// particles at mid-wall (0.14 < r < 0.16 m) +0.05 % on the mean; the
// reaction p (a + u_y) to 1e-6. Tolerances: 0.3 % on u_r (about 4x the
// worst P1 error, which falls as h^2), 0.5 % on the mean sigma_theta (the
// particles' stresses are the elements' constant stresses recovered to the
// nodes, 10x the measured), 1e-6 on the reaction (Newton's tolerance).
//
// (2) PressureBlock: a Neo-Hookean block (tests/validation/
// pressure_block_2d.prm, _3d.prm: E = 1 MPa, nu = 0.3, symmetry on the
// planes x = 0, y = 0 (, z = 0)) under a pressure of 0.3 MPa ramped in 10
// quasi-static steps on its other sides: a large, homogeneous compression
// to the stretch s with sigma = (mu (b - I) + lambda ln J I) / J = -p I,
//   2D (plane strain, J = s^2): s = 0.880775 (u = -0.119225 m at (1, 1)),
//   3D (J = s^3):               s = 0.910978 (u = -0.0890219 m).
// P1 elements represent the homogeneous state exactly, so the corner's
// displacement is checked to 1e-6 of it (measured 1e-9), and the
// reaction on each symmetry plane is p times the deformed side, p s^(dim
// - 1) (a dead load of p on the undeformed sides gives s = 0.867 in
// 2D). The consistent tangent of the follower load keeps
// Newton at 3 iterations a step (2D and 3D): at most 5 are allowed.
// The 3D block runs without remeshing (FEM): the Delaunay mesh of its
// cubic lattice drops cospherical slivers at every remesh (issue 13) and
// the state is then not homogeneous (the corner moves -0.0978, -0.0867,
// -0.0879 m); 2D remeshes at every step.
#include <gtest/gtest.h>

#include "validation_run.h"

#include <cmath>

using namespace pfem_test;

namespace
{
  const std::string input =
    std::string(PFEM_SOURCE_DIR) + "/prm/thick_cylinder_2d.prm";
  constexpr double a = 0.1, b = 0.2, p = 1e8, E = 2.1e11, nu = 0.3;
  constexpr double A = p * a * a / (b * b - a * a);
  constexpr double B = p * a * a * b * b / (b * b - a * a);

  double
    u_r_plane_strain(const double r)
  {
    return (1. + nu) / E * ((1. - 2. * nu) * A * r + B / r);
  }

  double
    u_r_plane_stress(const double r)
  {
    return ((1. - nu) * A * r + (1. + nu) * B / r) / E;
  }

  struct Measured
  {
    double       inner = 0., outer = 0.;             ///< mean u_r / reference
    double       inner_worst = 0., outer_worst = 0.; ///< max |u_r / ref - 1|
    double       reaction_x = 0.;                    ///< of the plane x = 0, N
    double       top_uy     = 0.; ///< u_y of the inner arc's node on x = 0, m
    double       hoop_mid   = 0.; ///< mean sigma_theta / reference, mid-wall
    unsigned int n_inner = 0, n_outer = 0, n_mid = 0;
  };

  Measured
    run(const std::string &name,
        double (*reference)(double),
        const std::map<std::string, std::string> &overrides)
  {
    const auto r =
      run_input<2>(input, name, "thick_cylinder_2d.csv", overrides);
    EXPECT_EQ(r.summary.steps, 4u);
    EXPECT_EQ(r.summary.step_cuts, 0u);
    Measured    m;
    const auto &c         = r.cloud;
    double      sum_inner = 0., sum_outer = 0., sum_hoop = 0.;
    for (unsigned int i = 0; i < c.size(); ++i)
      {
        const auto  &X = c.initial_position[i];
        const double R = X.norm();
        const double u = (c.position[i].norm() - R);
        if (std::abs(R - a) < 1e-6)
          {
            const double q = u / reference(R);
            sum_inner += q;
            m.inner_worst = std::max(m.inner_worst, std::abs(q - 1.));
            ++m.n_inner;
            if (std::abs(X[0]) < 1e-9)
              m.top_uy = c.displacement[i][1];
          }
        else if (std::abs(R - b) < 1e-6)
          {
            const double q = u / reference(R);
            sum_outer += q;
            m.outer_worst = std::max(m.outer_worst, std::abs(q - 1.));
            ++m.n_outer;
          }
        else if (R > 0.14 && R < 0.16)
          {
            // sigma_theta = e_theta . sigma e_theta at the current position
            const auto           x = c.position[i] / c.position[i].norm();
            dealii::Tensor<1, 2> e;
            e[0]              = -x[1];
            e[1]              = x[0];
            const double hoop = e * (c.stress[i] * e);
            sum_hoop += hoop / (A + B / (R * R));
            ++m.n_mid;
          }
      }
    m.inner      = sum_inner / std::max(1u, m.n_inner);
    m.outer      = sum_outer / std::max(1u, m.n_outer);
    m.hoop_mid   = sum_hoop / std::max(1u, m.n_mid);
    m.reaction_x = summary_reactions(r.summary).at(1)[0];
    std::cout << name << ": inner " << m.inner << " (worst " << m.inner_worst
              << ", " << m.n_inner << " particles), outer " << m.outer
              << " (worst " << m.outer_worst << ", " << m.n_outer
              << "), hoop mid-wall " << m.hoop_mid << " (" << m.n_mid
              << "), reaction x " << m.reaction_x << " N, u_y(0, a) "
              << m.top_uy << " m" << std::endl;
    return m;
  }

  void
    check(const Measured &m, const double thickness = 1.)
  {
    EXPECT_GT(m.n_inner, 20u);
    EXPECT_GT(m.n_outer, 40u);
    EXPECT_NEAR(m.inner, 1., 3e-3);
    EXPECT_NEAR(m.outer, 1., 3e-3);
    EXPECT_LT(m.inner_worst, 3e-3);
    EXPECT_LT(m.outer_worst, 3e-3);
    EXPECT_NEAR(m.hoop_mid, 1., 5e-3);
    // the follower load: p times the deformed arc's y-extent
    EXPECT_NEAR(-m.reaction_x / (thickness * p * (a + m.top_uy)), 1., 1e-6);
    EXPECT_GT(std::abs(-m.reaction_x / (p * a) - 1.), 5e-4);
  }
} // namespace

TEST(ThickCylinder, PlaneStrainLame)
{
  check(run("thick_cylinder_plane_strain", u_r_plane_strain, {}));
}

// Plane model = plane stress: the same stresses, u_r of plane stress.
TEST(ThickCylinder, PlaneStressLame)
{
  check(run("thick_cylinder_plane_stress",
            u_r_plane_stress,
            {{"Plane model", "plane stress"}}));
}

// Thickness: the same displacements, the reaction of the whole slab (the
// pressure acts on thickness x facet length).
TEST(ThickCylinder, ThicknessScalesTheForcesOnly)
{
  const Measured unit = run("thick_cylinder_unit",
                            u_r_plane_stress,
                            {{"Plane model", "plane stress"}});
  const Measured thin =
    run("thick_cylinder_thin",
        u_r_plane_stress,
        {{"Plane model", "plane stress"}, {"Thickness", "0.01"}});
  EXPECT_NEAR(thin.inner / unit.inner, 1., 1e-9);
  EXPECT_NEAR(thin.outer / unit.outer, 1., 1e-9);
  EXPECT_NEAR(thin.reaction_x / (0.01 * unit.reaction_x), 1., 1e-9);
}

namespace
{
  /// The stretch s of the block under the pressure: (mu (s^2 - 1) + lambda
  /// ln s^dim) / s^dim = -p, by bisection.
  double
    block_stretch(const unsigned int dim, const double pressure)
  {
    const double E = 1e6, nu = 0.3;
    const double mu     = E / (2. * (1. + nu));
    const double lambda = E * nu / ((1. + nu) * (1. - 2. * nu));
    double       lo = 0.3, hi = 1.;
    for (unsigned int k = 0; k < 200; ++k)
      {
        const double s = 0.5 * (lo + hi);
        const double J = std::pow(s, dim);
        if ((mu * (s * s - 1.) + lambda * std::log(J)) / J + pressure < 0.)
          lo = s;
        else
          hi = s;
      }
    return 0.5 * (lo + hi);
  }

  template <int dim>
  void
    check_block(const std::map<std::string, std::string> &overrides)
  {
    const std::string file = std::string(PFEM_SOURCE_DIR) +
                             "/tests/validation/pressure_block_" +
                             std::to_string(dim) + "d.prm";
    const auto r = run_input<dim>(file,
                                  "pressure_block_" + std::to_string(dim) + "d",
                                  "solution.csv",
                                  overrides);
    EXPECT_EQ(r.summary.steps, 10u);
    EXPECT_EQ(r.summary.step_cuts, 0u);
    EXPECT_LE(r.summary.total_newton_iterations, 5u * r.summary.steps);
    const double p = 3e5, s = block_stretch(dim, p);
    for (unsigned int d = 0; d < dim; ++d)
      EXPECT_NEAR(summary_monitor_displacement(r.summary).at(0)[d] / (s - 1.),
                  1.,
                  1e-6)
        << "component " << d;
    // the symmetry planes are conditions 1, 2 (and 5 in 3D)
    const std::vector<unsigned int> planes =
      dim == 2 ? std::vector<unsigned int>{0, 1} :
                 std::vector<unsigned int>{0, 1, 4};
    for (unsigned int d = 0; d < dim; ++d)
      EXPECT_NEAR(summary_reactions(r.summary).at(planes[d])[d] /
                    (p * std::pow(s, dim - 1.)),
                  1.,
                  1e-6)
        << "plane " << d;
    std::cout << dim << "D: s = " << s << ", corner "
              << summary_monitor_displacement(r.summary).at(0) << ", "
              << r.summary.total_newton_iterations << " Newton iterations"
              << std::endl;
  }
} // namespace

TEST(PressureBlock, FollowsTheDeformedSurface2d)
{
  check_block<2>({});
}

TEST(PressureBlock, FollowsTheDeformedSurface3d)
{
  check_block<3>({{"Meshing/Remesh", "false"}});
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
