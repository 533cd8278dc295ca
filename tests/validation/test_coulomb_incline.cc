// Validation: Coulomb friction of the contact (Eqs. 9, 15-17), a block on
// an incline.
//
// Reference (rigid block on a slope of angle theta, Coulomb friction with
// mu_s, mu_d): the block stays at rest when tan theta <= mu_s; above it
// it slides down the slope with the uniform acceleration
//   a = g (sin theta - mu_d cos theta),
// the normal force is m g cos theta and the friction force mu_d m g cos
// theta.
//
// Model: tests/validation/coulomb_incline.prm, a 0.2 m x 0.1 m elastic
// block (E = 1e7 Pa, nu = 0.3, rho = 1000 kg/m^3, spacing 0.01 m: 231
// particles) on a horizontal plane (1.1 m x 0.05 m, E = 1e10 Pa, all 666
// particles fixed), mu_s = 0.4, mu_d = 0.3, g = 9.81 m/s^2. Instead of
// tilting the geometry, gravity is tilted: Gravity = g (sin theta,
// -cos theta) on the horizontal interface, so x is "down the slope".
// The block starts at the equilibrium gap of the contact law for its
// weight, g^ (1 - p / K) with p = rho g cos theta H (g^ the prior gap the
// run prints, measured from the setup's alpha sizes: 0.00569036 m).
//
// Two phases, with a checkpoint between them: (1) one quasi-static step
// with mu_s = mu_d = 1 (the block glued) settles the block into the
// static equilibrium of the tilted gravity (elastic deformation, contact
// pressure and stick tractions); (2) from there a dynamic run (Bossak
// alpha = -0.3, dt = 0.005 s) of 0.3 s with the friction of the test.
// Why not start the dynamic run at once: at t = 0 the block is stress
// free and carries no stick traction (the contact pressure enters the
// initial acceleration, the friction does not: it grows with the slip),
// so the block starts accelerating down the slope at g sin theta and the
// unresolved response of its contact (the penalty stiffnesses are
// K / g^ = 1.5e9 Pa/m, about 600 Hz for the block against dt = 5 ms)
// swings the forces by tens of percent in the first steps. Measured,
// started dynamically with this input: tan theta = 0.24 slips in the
// first step (36 of 42 elements), Newton then needs 9 time-step cuts at
// step 3 (normal force 845 N against 191 N) and the block stops after
// 2e-5 m; tan theta = 0.32 = 0.8 mu_s slides on at
// g (sin - mu_d cos) theta = 0.187 m/s^2.
// Why Bossak: with the trapezoidal rule the unresolved normal oscillation of
// the block on the contact (about 600 Hz against dt = 5 ms) is not damped
// and grows from the small imbalance of each remesh; at tan theta = 0.6
// the block then hops (1.6 mm off the plane at the end) and its
// acceleration is 1.5 % low. A uniform acceleration is integrated exactly
// by both.
//
// Measured (this mesh, 60 steps; s = mean x-displacement of the block's
// corners and centre since the release, from the CSV's monitor columns;
// a = 2 c2 of the least-squares parabola s = c0 + c1 t + c2 t^2 over
// t = 0.05 - 0.3 s):
//   tan theta = 0.24 (0.6 mu_s): sticks: |s| <= 4.5e-7 m over the 0.3 s,
//     all 42 contact elements stick in every step.
//   tan theta = 0.44 (1.1 mu_s): a = 1.25710 m/s^2 vs 1.25709 (+5e-6).
//   tan theta = 0.60 (1.5 mu_s): a = 2.52361 m/s^2 vs 2.52360 (+2e-6);
//     contact force on the block (-50.458, 168.193) N, m g cos theta =
//     168.240 N and mu_d times the normal force exactly.
// The plain mean of the block's particle velocities at the end is 0.6 %
// (1.1 mu_s) and 0.7 % (1.5 mu_s) below a t, a lag of about 2 ms (0.4 dt)
// from the start of the integration at the release (a = 0 in the settled
// state; Bossak's gamma = 0.8 weights the new acceleration). The
// energy the dynamic phase loses is the work of friction mu_d N s:
// 3.01095 J vs 3.01057 J (1.1 mu_s), 5.65568 J vs 5.65437 J (1.5 mu_s).
//
// Tolerances: the 5 % on the sliding acceleration (and on the
// final mean velocity and the friction work). The stick bound is 1e-3 of
// the particle spacing, 1e-5 m; without friction the block moves
// g sin theta t^2 / 2 = 0.103 m (measured 0.1015 m with
// INCLINE_SET='Contact/Static friction coefficient=0|Contact/Dynamic
// friction coefficient=0', which fails all three tests). All block
// particles with a contact force must be in the state of the reference
// (stick / slip) at the end, and no element may slip in the last step
// (stick case) or stick (sliding cases). Run time: about 3 s in all.
//
// Between mu_d and mu_s (tan theta = 0.8 mu_s = 0.32 > mu_d), Coulomb's
// jump from mu_s to mu_d (the default) is fragile: the block sticks with
// dt = 0.005 s but slides with dt = 0.002 s: the stick tractions of an
// elastic block peak at its downhill corner (particle ratios t / p up to
// 0.39 at the settled state), one element there that reaches mu_s drops
// to mu_d, and since mu_d < tan theta the slip spreads over the whole
// interface within the step (a rupture that a rigid block would not
// have). The test of that range therefore uses Contact/Friction decay
// velocity (see SticksBetweenDynamicAndStaticFriction below).
#include <pfem/contact/contact.h>
#include <pfem/core/input.h>
#include <pfem/core/particle_cloud.h>
#include <pfem/simulator/simulator.h>

#include "validation_common.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace pfem;
using namespace pfem_test;

namespace
{
  const std::string input_file =
    std::string(PFEM_SOURCE_DIR) + "/tests/validation/coulomb_incline.prm";

  // the data of the input file
  constexpr double       g          = 9.81;
  constexpr double       mu_s       = 0.4;
  constexpr double       mu_d       = 0.3;
  constexpr double       spacing    = 0.01;
  constexpr double       width      = 0.2;
  constexpr double       height     = 0.1;
  constexpr double       density    = 1000.;
  constexpr double       young      = 1e7;
  constexpr double       poisson    = 0.3;
  constexpr double       dt         = 0.005;
  constexpr double       duration   = 0.3; // of the dynamic phase
  constexpr unsigned int n_monitors = 5;

  std::string
    pair_string(const double x, const double y)
  {
    std::ostringstream s;
    s.precision(17);
    s << x << ", " << y;
    return s.str();
  }

  /// Least-squares parabola s = c0 + c1 t + c2 t^2; returns c.
  std::array<double, 3>
    fit_parabola(const std::vector<double> &t, const std::vector<double> &s)
  {
    double A[3][4] = {};
    for (unsigned int i = 0; i < t.size(); ++i)
      for (unsigned int r = 0; r < 3; ++r)
        {
          for (unsigned int c = 0; c < 3; ++c)
            A[r][c] += std::pow(t[i], r + c);
          A[r][3] += std::pow(t[i], r) * s[i];
        }
    for (unsigned int k = 0; k < 3; ++k) // Gauss, no pivoting needed (SPD)
      for (unsigned int r = k + 1; r < 3; ++r)
        {
          const double f = A[r][k] / A[k][k];
          for (unsigned int c = k; c < 4; ++c)
            A[r][c] -= f * A[k][c];
        }
    std::array<double, 3> c;
    for (int k = 2; k >= 0; --k)
      {
        double v = A[k][3];
        for (unsigned int j = k + 1; j < 3; ++j)
          v -= A[k][j] * c[j];
        c[k] = v / A[k][k];
      }
    return c;
  }

  /// What one incline run measured.
  struct Incline
  {
    double prior_gap   = 0.; ///< from the setup's alpha sizes, m
    double printed_gap = 0.; ///< "contact prior gap" of the log, m
    double release     = 0.; ///< time of the release (end of phase 1), s
    /// Dynamic phase: time since the release, s, and the mean x-displacement
    /// of the monitored particles since the release, m.
    std::vector<double> t, s;
    unsigned int        max_slip_elements = 0; ///< over the dynamic steps
    unsigned int        final_active = 0, final_stick = 0, final_slip = 0;
    /// At the end, the block's particles that carry a contact force.
    unsigned int active = 0, stick = 0, slip = 0;
    double       mean_velocity = 0.; ///< plain mean of the block's v_x
    Tensor<1, 2> contact_force;      ///< on the block at the end, N
    double       energy_change = 0.; ///< of the dynamic phase, J
    /// the CSV's friction_work over the dynamic phase, J
    double friction_work = 0.;
    double seconds       = 0.;
  };

  Incline
    run_incline(const double       tan_theta,
                const std::string &name,
                const std::string &overrides = "",
                const double       time_step = dt)
  {
    const auto        start     = std::chrono::steady_clock::now();
    const double      theta     = std::atan(tan_theta);
    const InputLayout layout    = read_input_layout(input_file);
    const std::string directory = "coulomb_incline_" + name;
    std::filesystem::remove_all(directory);

    auto make_prm = [&](ParameterHandler &prm) {
      declare_all_parameters(prm, layout);
      prm.parse_input(input_file);
      prm.set("Gravity",
              pair_string(g * std::sin(theta), -g * std::cos(theta)));
      set_entry(prm, "Output/Directory", directory);
      set_entry(prm, "Time/Time step", std::to_string(time_step));
    };

    Incline m;
    m.release = time_step;

    // The prior gap as Contact::setup_bodies measures it: the factor times
    // the smaller of the bodies' median alpha sizes at setup.
    {
      ParameterHandler prm;
      make_prm(prm);
      std::ostringstream log;
      Simulator<2>       simulator(MPI_COMM_WORLD, prm, layout, ".", log);
      simulator.setup();
      const auto         &cloud = simulator.particles();
      std::vector<double> h[2];
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (cloud.alpha_size[p] > 0.)
          h[cloud.body[p]].push_back(cloud.alpha_size[p]);
      double median[2];
      for (unsigned int b = 0; b < 2; ++b)
        {
          auto mid = h[b].begin() + h[b].size() / 2;
          std::nth_element(h[b].begin(), mid, h[b].end());
          median[b] = *mid;
        }
      prm.enter_subsection("Contact");
      m.prior_gap =
        prm.get_double("Prior gap") * std::min(median[0], median[1]);
      prm.leave_subsection();
    }
    // the equilibrium gap of sigma = K ln J / J under the block's weight
    const double bulk        = young / (3. * (1. - 2. * poisson));
    const double pressure    = density * g * std::cos(theta) * height;
    const double y0          = m.prior_gap * (1. - pressure / bulk);
    auto         place_block = [&](ParameterHandler &prm) {
      set_entry(prm, "Body 1/Corner 1", pair_string(0., y0));
      set_entry(prm, "Body 1/Corner 2", pair_string(width, y0 + height));
    };

    // Phase 1: one quasi-static step, the block glued (mu = 1 > tan theta)
    {
      ParameterHandler prm;
      make_prm(prm);
      place_block(prm);
      set_entry(prm, "Time integration/Quasi-static", "true");
      set_entry(prm, "Contact/Static friction coefficient", "1");
      set_entry(prm, "Contact/Dynamic friction coefficient", "1");
      set_entry(prm, "Time/End time", std::to_string(m.release));
      set_entry(prm, "Checkpoint/Interval", "1");
      std::ostringstream log;
      Simulator<2>       simulator(MPI_COMM_WORLD, prm, layout, ".", log);
      simulator.setup();
      simulator.run();
      const std::string text = log.str();
      const std::string key  = "contact prior gap: bodies 1-2 ";
      const auto        at   = text.find(key);
      if (at != std::string::npos)
        m.printed_gap = std::stod(text.substr(at + key.size()));
    }

    // Phase 2: dynamic, with the friction of the test, from the checkpoint
    std::filesystem::path csv_file;
    {
      ParameterHandler prm;
      make_prm(prm);
      place_block(prm);
      set_entry(prm, "Time/End time", std::to_string(m.release + duration));
      // a staged analysis: phase 1 glued the block and ran quasi-static
      set_entry(prm, "Checkpoint/Resume with changed input", "true");
      // INCLINE_SET='Entry/path=value|...' overrides entries of this phase
      // (to see the test fail, e.g. 'Contact/Static friction coefficient=0|
      // Contact/Dynamic friction coefficient=0')
      const char       *env = std::getenv("INCLINE_SET");
      const std::string extra =
        overrides + ((env != nullptr) ? "|" + std::string(env) : "");
      if (!extra.empty())
        {
          std::stringstream s(extra);
          std::string       item;
          while (std::getline(s, item, '|'))
            {
              const auto eq = item.find('=');
              if (eq == std::string::npos)
                continue;
              set_entry(prm, item.substr(0, eq), item.substr(eq + 1));
            }
        }
      std::ostringstream log;
      Simulator<2>       simulator(MPI_COMM_WORLD, prm, layout, ".", log);
      simulator.setup();
      simulator.resume_from_newest_checkpoint();
      const RunSummary<2> summary = simulator.run();
      EXPECT_EQ(summary.steps, 1u + std::lround(duration / time_step));
      m.contact_force = summary.parts.get<ContactSummary<2>>().body_force.at(0);
      prm.enter_subsection("Output");
      csv_file = directory + "/" + prm.get("Base name") + ".csv";
      prm.leave_subsection();

      const auto  &cloud = simulator.particles();
      unsigned int n     = 0;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (cloud.body[p] == 0)
          {
            m.mean_velocity += cloud.velocity[p][0];
            ++n;
            if (contact_fields(cloud).normal_force[p].norm() > 0.)
              {
                ++m.active;
                m.stick +=
                  contact_fields(cloud).status[p] == ContactStatus::stick;
                m.slip +=
                  contact_fields(cloud).status[p] == ContactStatus::slip;
              }
          }
      m.mean_velocity /= n;
    }

    const Csv                 csv  = read_csv(csv_file.string());
    const unsigned int        time = csv.column("time");
    std::vector<unsigned int> ux;
    for (unsigned int k = 1; k <= n_monitors; ++k)
      ux.push_back(csv.column("monitor_" + std::to_string(k) + "_ux"));
    auto mean_ux = [&](const std::vector<double> &row) {
      double s = 0.;
      for (const unsigned int c : ux)
        s += row[c] / ux.size();
      return s;
    };
    // row 0 is the settling step
    const double s0 = mean_ux(csv.rows.at(0));
    const double e0 = csv.rows.at(0)[csv.column("total_energy")];
    for (unsigned int r = 1; r < csv.rows.size(); ++r)
      {
        const auto &row = csv.rows[r];
        m.t.push_back(row[time] - m.release);
        m.s.push_back(mean_ux(row) - s0);
        m.max_slip_elements =
          std::max<unsigned int>(m.max_slip_elements,
                                 row[csv.column("contact_slip")]);
      }
    const auto &last = csv.rows.back();
    m.final_active   = last[csv.column("contact_active")];
    m.final_stick    = last[csv.column("contact_stick")];
    m.final_slip     = last[csv.column("contact_slip")];
    m.energy_change  = last[csv.column("total_energy")] - e0;
    m.friction_work  = last[csv.column("friction_work")] -
                      csv.rows.at(0)[csv.column("friction_work")];
    m.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();

    std::cout.precision(6);
    std::cout << name << ": tan theta " << tan_theta << " (" << tan_theta / mu_s
              << " mu_s), prior gap " << m.prior_gap << " m (printed "
              << m.printed_gap << "), block at y = " << y0 << " m, "
              << m.seconds << " s\n"
              << "  s(" << m.t.back() << " s) = " << m.s.back()
              << " m, mean v_x " << m.mean_velocity << " m/s, contact force ("
              << m.contact_force[0] << ", " << m.contact_force[1]
              << ") N\n  block particles in contact " << m.active << ": stick "
              << m.stick << ", slip " << m.slip
              << "; elements at the end: " << m.final_active << " active, "
              << m.final_stick << " stick, " << m.final_slip
              << " slip; most slipping in a step " << m.max_slip_elements
              << "\n  energy change of the dynamic "
              << "phase " << m.energy_change << " J\n";
    return m;
  }

  /// tan theta <= mu_s: the block must not move.
  void
    check_stick(const double       tan_theta,
                const std::string &name,
                const std::string &overrides    = "",
                const double       time_step    = dt,
                const bool         partial_slip = false)
  {
    ASSERT_LT(tan_theta, mu_s);
    const Incline m = run_incline(tan_theta, name, overrides, time_step);
    EXPECT_NEAR(m.printed_gap, m.prior_gap, 1e-6 * m.prior_gap);
    double largest = 0.;
    for (const double s : m.s)
      largest = std::max(largest, std::abs(s));
    std::cout << "  largest |s| " << largest << " m (bound " << 1e-3 * spacing
              << " m; frictionless it would be "
              << 0.5 * g * std::sin(std::atan(tan_theta)) * duration * duration
              << " m)\n";
    EXPECT_LT(largest, 1e-3 * spacing);
    EXPECT_GT(m.active, 0u);
    EXPECT_GT(m.final_active, 0u);
    // Partial slip: elements at the downhill corner of the elastic block may
    // creep at the static limit while the block as a whole sticks.
    if (!partial_slip)
      {
        EXPECT_EQ(m.stick, m.active);
        EXPECT_EQ(m.final_slip, 0u);
      }
    else
      EXPECT_LT(m.final_slip, m.final_active / 2);
  }

  /// tan theta > mu_s: the block must slide at g (sin - mu_d cos) theta.
  void
    check_slide(const double tan_theta, const std::string &name)
  {
    ASSERT_GT(tan_theta, mu_s);
    const Incline m     = run_incline(tan_theta, name);
    const double  theta = std::atan(tan_theta);
    const double  a_ref = g * (std::sin(theta) - mu_d * std::cos(theta));
    EXPECT_NEAR(m.printed_gap, m.prior_gap, 1e-6 * m.prior_gap);
    // after a transient of 0.05 s (10 steps)
    std::vector<double> t, s;
    for (unsigned int k = 0; k < m.t.size(); ++k)
      if (m.t[k] >= 0.05 - 1e-12)
        {
          t.push_back(m.t[k]);
          s.push_back(m.s[k]);
        }
    const double a     = 2. * fit_parabola(t, s)[2];
    const double v_ref = a_ref * m.t.back();
    const double mass  = density * width * height;
    std::cout << "  acceleration " << a << " m/s^2, reference " << a_ref << " ("
              << 100. * (a / a_ref - 1.) << " %); mean velocity "
              << m.mean_velocity << " m/s, a t = " << v_ref << " ("
              << 100. * (m.mean_velocity / v_ref - 1.)
              << " %)\n  friction work mu_d m g cos theta s = "
              << mu_d * mass * g * std::cos(theta) * m.s.back() << " J\n";
    EXPECT_NEAR(a / a_ref, 1., 0.05);
    // the energy the dynamic phase loses is the work of friction
    EXPECT_NEAR(-m.energy_change /
                  (mu_d * mass * g * std::cos(theta) * m.s.back()),
                1.,
                0.05);
    // and the contact books it as the tangential tractions' work (the
    // CSV's friction_work), to the same 5 %
    std::cout << "  friction_work " << m.friction_work << " J\n";
    EXPECT_NEAR(m.friction_work /
                  (mu_d * mass * g * std::cos(theta) * m.s.back()),
                1.,
                0.05);
    EXPECT_NEAR(m.mean_velocity / v_ref, 1., 0.05);
    EXPECT_GT(m.active, 0u);
    EXPECT_EQ(m.slip, m.active);
    EXPECT_GT(m.final_active, 0u);
    EXPECT_EQ(m.final_stick, 0u);
  }
} // namespace

TEST(ValidationCoulombIncline, SticksBelowStaticFriction)
{
  check_stick(0.6 * mu_s, "stick");
}

// Between mu_d and mu_s the block must stick too. With Coulomb's jump
// from mu_s to mu_d this is fragile (see the header); with the
// static-to-dynamic transition of Contact/Friction decay velocity
// (v_c = 1e-3 m/s) a creeping corner keeps mu_s, and the block sticks at
// both time steps, 5 ms and 2 ms. With the jump (INCLINE_SET='Contact/
// Friction decay velocity=0') the 2 ms case slides: all 42 elements slip
// from the second step on and the block moves 1.0 mm in 0.1 s, 0.134 m
// frictionless; with v_c a few elements at the downhill corner creep at the
// static limit (partial slip, allowed in fewer than half of the active
// elements at the end) and the block moves 3.6e-6 m in 0.3 s (bound
// 1e-3 h = 1e-5 m; with the jump 8.8e-3 m).
TEST(ValidationCoulombIncline, SticksBetweenDynamicAndStaticFriction)
{
  check_stick(0.8 * mu_s, "stick_0.8", "Contact/Friction decay velocity=1e-3");
  check_stick(0.8 * mu_s,
              "stick_0.8_dt2",
              "Contact/Friction decay velocity=1e-3",
              0.002,
              /*partial_slip=*/true);
}

TEST(ValidationCoulombIncline, SlidesJustAboveStaticFriction)
{
  check_slide(1.1 * mu_s, "slide_1.1");
}

TEST(ValidationCoulombIncline, SlidesAboveStaticFriction)
{
  check_slide(1.5 * mu_s, "slide_1.5");
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
