// Validation: the machine-level results (source/postprocess/machine.cc) of
// a driven tool, on prm/rotating_disc_2d.prm: a steel disc of radius
// R = 0.15 m, its hub driven at omega = 30 rpm (pi rad/s) and v = (0,
// -0.05) m/s (ramped over 0.05 s), pressed into a soft block; Coulomb
// mu_d = 0.25. Run to t = 0.6 s (120 steps), the moving average over 0.1 s.
//
// What is checked, and against what:
// (a) advance: the centre's path, 0.05 (t - 0.025) m after the ramp, exact
//     (closed form of the ramped schedule): 1e-12 relative.
// (b) thrust = contact_force_2_y (2D: minus the resultant along the
//     advance direction (0, -1)); drive torque = -contact_torque_2; drive
//     power = |torque| omega - F . v = drive_torque pi + 0.05 F_y: the
//     reduction of the same particle forces, 1e-9 relative (round-off).
// (c) the moment arm of the friction: once the rim slips everywhere (t >=
//     0.5 s; contact starts at 0.28 s), the torque is that of the friction
//     force F_x at the rim, |torque| / |F_x| = the distance of the contact
//     from the centre, between R - delta (the disc indented by delta, 9 mm
//     at the end) and R; taken as R - delta / 2 within 5 % of R: the
//     normal forces act along the block's normal, not radially, over a
//     patch of half-width sqrt(2 R delta) = 0.05 m, and their moments do
//     not cancel exactly while the patch is asymmetric. Measured 0.1414 to
//     0.1498 m over t = 0.5 to 0.6 s, at most 3.3 % of R from R - delta /
//     2 (before 0.5 s, while the patch grows, 0.141 to 0.155). A torque
//     taken about the initial centre instead of the moving one misses it
//     (the arm would grow by the 0.029 m the centre has moved: 19 %).
// (d) cutting energy: the trapezoidal integral of the drive power column,
//     summed here from the CSV (independently of the module), 1e-9; and the
//     0.1 s moving averages recomputed from the CSV rows, 1e-9.
// (f) vibration monitors: at the disc's centre (a particle of the driven
//     hub) the velocity is the drive's, (0, -0.05) m/s after the ramp, and
//     its peak (PPV) 0.05 m/s: 1e-12. In the block, 0.2 m under the
//     surface, the PPV must be the largest |v| of the CSV rows (1e-9, the
//     CSV's 10 digits) and
//     the ground must move (measured 0.0244 m/s).
#include <pfem/core/input.h>
#include <pfem/simulator/simulator.h>

#include "validation_run.h"

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <string>

using namespace pfem;
using namespace pfem_test;

TEST(Machine, RotatingDiscThrustTorquePowerEnergy)
{
  const std::string input =
    std::string(PFEM_SOURCE_DIR) + "/prm/rotating_disc_2d.prm";
  const auto   run   = run_input<2>(input,
                                "machine_disc",
                                "rotating_disc_2d.csv",
                                {{"Machine/Averaging window", "0.1"},
                                     {"Monitor/Points", "0, 0.17; 0, -0.2"},
                                     {"Monitor/Vibration", "true"}});
  const Csv   &csv   = run.csv;
  const double omega = M_PI;
  const auto   col = [&](const std::string &name) { return csv.column(name); };
  double       energy = 0., previous_power = 0., previous_time = 0.;
  unsigned int in_contact = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i)
    {
      const auto  &r      = csv.rows[i];
      const double t      = r[col("time")];
      const double fx     = r[col("contact_force_2_x")];
      const double fy     = r[col("contact_force_2_y")];
      const double torque = r[col("contact_torque_2")];
      const double scale  = 1. + std::abs(fy);
      // (a)
      if (t > 0.05)
        {
          EXPECT_NEAR(r[col("advance_2")], 0.05 * (t - 0.025), 1e-12 * t);
        }
      // (b)
      EXPECT_NEAR(r[col("thrust_2")], fy, 1e-9 * scale);
      EXPECT_NEAR(r[col("drive_torque_2")], -torque, 1e-9 * scale);
      const double speed = t < 0.05 ? 0.05 * t / 0.05 : 0.05;
      const double w     = t < 0.05 ? omega * t / 0.05 : omega;
      EXPECT_NEAR(r[col("drive_power_2")],
                  -torque * w + speed * fy,
                  1e-9 * scale);
      // (c)
      if (t >= 0.5 - 1e-9)
        {
          ++in_contact;
          const double delta = 0.15 - (0.17 - 0.05 * (t - 0.025));
          const double arm   = std::abs(torque) / std::abs(fx);
          EXPECT_NEAR(arm, 0.15 - 0.5 * delta, 0.05 * 0.15) << "t = " << t;
        }
      // (d)
      const double power = r[col("drive_power_2")];
      energy += 0.5 * (t - previous_time) * (power + previous_power);
      previous_power = power;
      previous_time  = t;
      EXPECT_NEAR(r[col("cutting_energy_2")], energy, 1e-9 * (1. + energy));
      double sum = 0., T = 0.;
      for (std::size_t j = 0; j <= i; ++j)
        if (csv.rows[j][col("time")] > t - 0.1 * (1. + 1e-12))
          {
            const double dt = csv.rows[j][col("dt")];
            sum += dt * csv.rows[j][col("drive_power_2")];
            T += dt;
          }
      EXPECT_NEAR(r[col("drive_power_avg_2")], sum / T, 1e-9 * (1. + sum / T));
    }
  EXPECT_EQ(in_contact, 21u);
  // (f)
  double ppv = 0.;
  for (const auto &r : csv.rows)
    ppv =
      std::max(ppv, std::hypot(r[col("monitor_2_vx")], r[col("monitor_2_vy")]));
  EXPECT_NEAR(last(csv, "monitor_1_vx"), 0., 1e-12);
  EXPECT_NEAR(last(csv, "monitor_1_vy"), -0.05, 1e-12);
  EXPECT_NEAR(last(csv, "monitor_1_ppv"), 0.05, 1e-12);
  EXPECT_NEAR(last(csv, "monitor_2_ppv"),
              ppv,
              1e-9 * ppv); // the CSV has 10 digits
  EXPECT_GT(ppv, 0.01);
  const double t_end = csv.rows.back()[col("time")];
  EXPECT_NEAR(t_end, 0.6, 1e-12);
  EXPECT_NE(run.log.find("0.2875 revolutions"), std::string::npos) << run.log;
}

// (e) Tool-change prediction and specific energy, on the pick ploughing a
// groove (tests/app/excavation_pick_groove_2d.prm, 40 steps to t = 0.1 s;
// the pick's hub driven at (1, -0.02) m/s, no ramp; acceleration factors
// 1, so the physical volumes are the simulated ones). With an admissible
// worn volume V_a = 1e-6 m^2 and a planned advance of 100 m, the report
// must give the life L = V_a t / V(t) from the CSV's worn volume, the
// advance at the change L |v| and floor(100 / (L |v|)) changes; the CSV's
// tool_1_life_used = V / V_a, and specific_energy = cutting_energy_2 /
// removed_volume_1 (thickness 1 m, factor 1). The printed numbers have 8
// digits: 1e-7 relative.
TEST(Machine, ToolChangeAndSpecificEnergy)
{
  const std::string input =
    std::string(PFEM_SOURCE_DIR) + "/tests/app/excavation_pick_groove_2d.prm";
  const auto run =
    run_input<2>(input,
                 "machine_pick",
                 "solution.csv",
                 {{"Body 2/Wear and excavation/Admissible "
                   "wear volume",
                   "1e-6"},
                  {"Body 2/Wear and excavation/Planned advance", "100"}});
  const Csv   &csv = run.csv;
  const double t   = last(csv, "time");
  const double V   = last(csv, "tool_1_wear_volume");
  ASSERT_GT(V, 0.);
  EXPECT_NEAR(last(csv, "tool_1_life_used"), V / 1e-6, 1e-12);
  const double life    = 1e-6 * t / V;
  const double speed   = std::sqrt(1. + 0.02 * 0.02);
  const double advance = life * speed;
  EXPECT_NEAR(last(csv, "advance_2"), speed * t, 1e-12);
  const std::regex line(
    "tool 1 \\(body 2\\): ([0-9.e+-]+) % of 1e-06 m\\^2 worn, reaches it "
    "after ([0-9.e+-]+) s \\(([0-9.e+-]+) h\\), at an advance of "
    "([0-9.e+-]+) m; ([0-9]+) changes over the planned 100 m");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(run.log, m, line)) << run.log;
  EXPECT_NEAR(std::stod(m[1]), 100. * V / 1e-6, 1e-7 * 100. * V / 1e-6);
  EXPECT_NEAR(std::stod(m[2]), life, 1e-7 * life);
  EXPECT_NEAR(std::stod(m[3]), life / 3600., 1e-7 * life / 3600.);
  EXPECT_NEAR(std::stod(m[4]), advance, 1e-7 * advance);
  EXPECT_EQ(std::stoi(m[5]), static_cast<int>(std::floor(100. / advance)));
  const double removed = last(csv, "removed_volume_1");
  ASSERT_GT(removed, 0.);
  EXPECT_NEAR(last(csv, "specific_energy"),
              last(csv, "cutting_energy_2") / removed,
              1e-9 * last(csv, "specific_energy"));
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
