// The rigid-motion boundary condition (issue 3, section 5: a tool turning
// about an axis through a moving centre): parsing of its entries, the
// closed-form centre, angle and positions, and the input errors.
#include <pfem/bodies/body.h>
#include <pfem/core/input.h>

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

using namespace pfem;

namespace
{
  const std::string path = "Boundary condition 1";

  /// A rigid-motion condition parsed from the given entries (Type is set).
  template <int dim>
  BoundaryCondition<dim>
    parse(const std::map<std::string, std::string> &entries)
  {
    ParameterHandler prm;
    prm.enter_subsection(path);
    BoundaryCondition<dim>::declare_parameters(prm);
    prm.set("Type", "rigid motion");
    for (const auto &[entry, value] : entries)
      prm.set(entry, value);
    BoundaryCondition<dim> bc;
    BoundaryTagRegistry    registry;
    try
      {
        bc.parse_parameters(prm, path, {"tool"}, registry);
      }
    catch (...)
      {
        prm.leave_subsection();
        throw;
      }
    prm.leave_subsection();
    return bc;
  }

  /// Parsing must throw InputError naming `entry` of the condition.
  template <int dim>
  void
    expect_rejected(const std::string &entry, const std::string &value)
  {
    try
      {
        parse<dim>({{entry, value}});
        ADD_FAILURE() << entry << " = '" << value << "' was accepted";
      }
    catch (const InputError &e)
      {
        EXPECT_EQ(e.entry, path + "/" + entry) << e.what();
        EXPECT_FALSE(std::string(e.what()).empty());
      }
  }

  /// R(phi) y about the unit axis n, from the matrix form
  /// I + sin(phi) K + (1 - cos(phi)) K^2 with K y = n x y: written out
  /// independently of BoundaryCondition::rotate.
  Tensor<1, 3>
    rotate_by_matrix(const Tensor<1, 3> &n,
                     const double        phi,
                     const Tensor<1, 3> &y)
  {
    const double K[3][3] = {{0., -n[2], n[1]},
                            {n[2], 0., -n[0]},
                            {-n[1], n[0], 0.}};
    double       K2[3][3]{};
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        for (unsigned int k = 0; k < 3; ++k)
          K2[i][j] += K[i][k] * K[k][j];
    Tensor<1, 3> r;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        r[i] += ((i == j ? 1. : 0.) + std::sin(phi) * K[i][j] +
                 (1. - std::cos(phi)) * K2[i][j]) *
                y[j];
    return r;
  }

  template <int dim>
  void
    expect_near(const Tensor<1, dim> &a,
                const Tensor<1, dim> &b,
                const double          tol)
  {
    for (unsigned int d = 0; d < dim; ++d)
      EXPECT_NEAR(a[d], b[d], tol) << "component " << d;
  }
} // namespace

TEST(RigidMotion, IsAConstraintOnAllComponents)
{
  // Components = x alone is ignored: a partial rigid motion is not rigid.
  const auto bc = parse<2>({{"Components", "x"}, {"Angular velocity", "15"}});
  EXPECT_EQ(bc.type, ConditionType::rigid_motion);
  EXPECT_TRUE(bc.is_constraint());
  EXPECT_TRUE(bc.components[0]);
  EXPECT_TRUE(bc.components[1]);
  // rpm to rad/s at parse: 15 rpm = pi / 2 rad/s.
  EXPECT_NEAR(bc.angular_velocity, 0.5 * numbers::PI, 1e-15);
  EXPECT_NEAR(bc.rigid_motion_angular_velocity(0.3), 0.5 * numbers::PI, 1e-15);
}

TEST(RigidMotion, QuarterTurn2D)
{
  const auto     bc = parse<2>({{"Angular velocity", "15"}});
  const Point<2> x  = bc.rigid_motion_position(Point<2>(1., 0.), 0., 1.);
  expect_near<2>(x, Point<2>(0., 1.), 1e-12);
  // About another centre, and clockwise with the axis along -z.
  const auto cw = parse<2>({{"Angular velocity", "15"},
                            {"Rotation center", "1, 1"},
                            {"Rotation axis", "0, 0, -2"}});
  expect_near<2>(cw.rigid_motion_position(Point<2>(2., 1.), 0., 1.),
                 Point<2>(1., 0.),
                 1e-12);
}

TEST(RigidMotion, ObliqueAxis3D)
{
  const Point<3>     c0(0.5, -1., 2.);
  const auto         bc = parse<3>({{"Angular velocity", "7"},
                                    {"Rotation axis", "1, 2, 2"},
                                    {"Rotation center", "0.5, -1, 2"}});
  const Tensor<1, 3> n({1. / 3., 2. / 3., 2. / 3.});
  expect_near<3>(bc.rotation_axis, n, 1e-15);

  const Point<3> x(1.3, 0.2, -0.7);
  const double   t0 = 0.4, t1 = 2.9;
  const Point<3> y   = bc.rigid_motion_position(x, t0, t1);
  const double   phi = 7. * 2. * numbers::PI / 60. * (t1 - t0);
  expect_near<3>(y, c0 + rotate_by_matrix(n, phi, x - c0), 1e-12);

  // The axial coordinate and the distance to the axis do not change.
  const auto axial  = [&](const Point<3> &p) { return (p - c0) * n; };
  const auto radial = [&](const Point<3> &p) {
    return ((p - c0) - axial(p) * n).norm();
  };
  EXPECT_NEAR(axial(y), axial(x), 1e-12);
  EXPECT_NEAR(radial(y), radial(x), 1e-12);
  // ... and the point did move (a quarter of a turn is not a no-op).
  EXPECT_GT((y - x).norm(), 0.1);
}

TEST(RigidMotion, StepsCompose)
{
  // With a ramp, a rotation and a schedule change inside the interval.
  const auto bc =
    parse<3>({{"Angular velocity", "40"},
              {"Rotation axis", "0.3, -1, 0.5"},
              {"Rotation center", "1, 2, 3"},
              {"Ramp time", "0.5"},
              {"Velocity schedule", "0: 0, 0, -0.2; 0.6: 0.5, 0.1, 0"}});
  const Point<3> x(0.2, 2.5, 3.1);
  const Point<3> once    = bc.rigid_motion_position(x, 0., 1.);
  const Point<3> halfway = bc.rigid_motion_position(x, 0., 0.3);
  const Point<3> twice   = bc.rigid_motion_position(halfway, 0.3, 1.);
  expect_near<3>(twice, once, 1e-12);
  // Many small steps, as the time loop takes them, land on the same point.
  Point<3> stepped = x;
  for (unsigned int k = 0; k < 100; ++k)
    stepped = bc.rigid_motion_position(stepped, 0.01 * k, 0.01 * (k + 1));
  expect_near<3>(stepped, once, 1e-11);
  // The centre moves by the translation alone.
  expect_near<3>(bc.rigid_motion_position(bc.rigid_motion_center(0.), 0., 1.),
                 bc.rigid_motion_center(1.),
                 1e-12);
}

TEST(RigidMotion, VelocitySchedule)
{
  // Penetrate, then move sideways (the roadheader).
  const auto bc = parse<2>(
    {{"Rotation center", "1, 1"}, {"Velocity schedule", "0: 0, -1; 2: 2, 0"}});
  ASSERT_EQ(bc.velocity_schedule.size(), 2u);
  expect_near<2>(bc.rigid_motion_center(3.), Point<2>(3., -1.), 1e-14);
  expect_near<2>(bc.rigid_motion_center(1.), Point<2>(1., 0.), 1e-14);
  expect_near<2>(bc.rigid_motion_translation_velocity(1.9),
                 Tensor<1, 2>({0., -1.}),
                 0.);
  expect_near<2>(bc.rigid_motion_translation_velocity(2.5),
                 Tensor<1, 2>({2., 0.}),
                 0.);
  // Without rotation every point translates with the centre.
  // (c(3) - c(1) = (2, -1)).
  expect_near<2>(bc.rigid_motion_position(Point<2>(0., 0.), 1., 3.),
                 Point<2>(2., -1.),
                 1e-14);

  // At rest before the first time.
  const auto late = parse<2>({{"Velocity schedule", "1: 1, 0"}});
  expect_near<2>(late.rigid_motion_center(0.5), Point<2>(), 0.);
  expect_near<2>(late.rigid_motion_center(1.5), Point<2>(0.5, 0.), 1e-15);
  expect_near<2>(late.rigid_motion_translation_velocity(0.5),
                 Tensor<1, 2>(),
                 0.);
}

TEST(RigidMotion, Ramp)
{
  const auto   bc    = parse<3>({{"Angular velocity", "60"},
                                 {"Ramp time", "1"},
                                 {"Velocity schedule", "0: 1, 0, 0"}});
  const double omega = 2. * numbers::PI;
  EXPECT_NEAR(bc.rigid_motion_angle(0.5), omega * 0.5 * 0.5 / 2., 1e-14);
  EXPECT_NEAR(bc.rigid_motion_angle(2.), omega * (2. - 0.5), 1e-14);
  EXPECT_NEAR(bc.rigid_motion_angular_velocity(0.5), 0.5 * omega, 1e-14);
  EXPECT_NEAR(bc.rigid_motion_angular_velocity(3.), omega, 1e-14);
  EXPECT_EQ(bc.rigid_motion_angular_velocity(0.), 0.);
  // The translation is ramped the same way.
  EXPECT_NEAR(bc.rigid_motion_center(0.5)[0], 0.125, 1e-15);
  EXPECT_NEAR(bc.rigid_motion_center(2.)[0], 1.5, 1e-15);
  EXPECT_NEAR(bc.rigid_motion_translation_velocity(0.25)[0], 0.25, 1e-15);
}

TEST(RigidMotion, VelocityIsTheRateOfThePosition)
{
  const auto     bc = parse<3>({{"Angular velocity", "25"},
                                {"Rotation axis", "1, 1, 0"},
                                {"Rotation center", "0, 1, 0"},
                                {"Ramp time", "0.2"},
                                {"Velocity schedule", "0: 0.1, 0, -0.3"}});
  const Point<3> x(0.4, -0.3, 0.8);
  const double   t = 0.7, h = 1e-5;
  // The point at x at time t, a little before and after.
  const Tensor<1, 3> fd = (bc.rigid_motion_position(x, t, t + h) -
                           bc.rigid_motion_position(x, t, t - h)) /
                          (2. * h);
  expect_near<3>(bc.rigid_motion_velocity(x, t), fd, 1e-7);
}

TEST(RigidMotion, InputErrors)
{
  expect_rejected<2>("Velocity schedule", "0: 1, 0; 1: 0, 1; 1: 1, 1");
  expect_rejected<2>("Velocity schedule", "2: 1, 0; 1: 0, 1");
  expect_rejected<2>("Velocity schedule", "-1: 1, 0");
  expect_rejected<2>("Velocity schedule", "0: 1, 0, 0");
  expect_rejected<3>("Velocity schedule", "0: 1, 0");
  expect_rejected<2>("Velocity schedule", "0 1, 0");
  expect_rejected<2>("Velocity schedule", "soon: 1, 0");
  expect_rejected<2>("Velocity schedule", "0: 1, fast");
  expect_rejected<3>("Rotation axis", "0, 0, 0");
  expect_rejected<3>("Rotation axis", "1, 0");
  expect_rejected<2>("Rotation axis", "1, 0, 0");
  expect_rejected<2>("Rotation center", "0, 0, 0");
}

TEST(RigidMotion, OtherTypesIgnoreTheMotionEntries)
{
  // A leftover schedule in a displacement condition is not read.
  ParameterHandler prm;
  prm.enter_subsection(path);
  BoundaryCondition<2>::declare_parameters(prm);
  prm.set("Type", "displacement");
  prm.set("Velocity schedule", "garbage");
  BoundaryCondition<2> bc;
  BoundaryTagRegistry  registry;
  EXPECT_NO_THROW(bc.parse_parameters(prm, path, {"tool"}, registry));
  prm.leave_subsection();
  EXPECT_FALSE(bc.type == ConditionType::rigid_motion);
  EXPECT_TRUE(bc.velocity_schedule.empty());
}
