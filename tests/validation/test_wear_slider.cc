// Validation: Archard wear (Eq. 22 in the incremental form of Eq. 27) of a
// slider pressed on a plate and driven along it, and the conservation of
// volume when the worn material leaves the bodies (Fig. 15).
//
// Model: prm/slider_wear_2d.prm. A 0.1 m x 0.05 m slider (E = 1e8 Pa,
// spacing 0.01 m) is pressed on a fixed 0.6 m x 0.05 m plate by F_N =
// 1000 N/m and its top row is driven at v = 1 m/s; Coulomb mu = 0.3.
//
// (a) Reference: the worn volume of the slider after a path s is
//   V = k F_N s / H,
// here with k = 0.01, H = 1e5 Pa, s = 0.2 m: 2e-5 m^2 per m. Measured
// (quasi-static, 20 steps of 0.01 s): 1.99993e-5 m^2 (-3.4e-6); the sum of
// the particles' normal forces is the load to 5e-7 and their sliding speed
// lags the drive by 3.4e-5 (the slider's shear). With dt = 0.005 s:
// the same to 1e-7. Tolerance 1e-3: the elastic lag of the slip, a few
// 1e-5, is the only departure from the reference the model has.
// Pure indentation (the drive at rest) wears only by the lateral slip of
// the slider's Poisson spreading under the load: measured 1.5e-11 m^2
// (8e-7 of the driven case), bound 1e-5 of it.
//
// (b) Both bodies worn (plate k = 0.02, slider k = 0.05), dynamic (Bossak
// alpha = -0.3; the slider starts with the drive's velocity), a soft contact
// (Penalty factor 0.01, so that the surface shaped away in a step, 5e-5 m,
// is less than the contact's penetration, 7e-5 m), Surface shaping on,
// 0.3 s: body volume + shaped + removed must stay the initial volume.
// Measured: slider within 9.3e-5 of 0.005 m^2, plate within 1.9e-6 of
// 0.03 m^2 (the elastic volume change under the contact pressure).
// Tolerances 2e-4 and 1e-5.
//
// (c) The same without shaping and with k = 1 (slider) and 0.5 (plate):
// surface particles are released when their loss reaches their tributary
// volume (21 of the slider, 12 of the plate in 0.3 s; 22 and 13 before
// the wear laws took F_N v_t element by element). The removed volume
// is the drop of the mesh when they leave (their tributary share is about
// 40 % of it: the alpha shape trims the elements around the gap they
// leave). Plate: within 1.2e-5 of 0.03 m^2 (elastic compression where
// the slider hits it), tolerance 1e-4. The slider loses its lower row
// within a few steps and bounces on the plate: within 1.3e-3 (2.1e-3
// before F_N v_t element by element) of 0.005 m^2
// (its elastic volume swings), tolerance 1e-2 (one forgotten particle,
// with the elements trimmed around it, is 2 %).
#include <pfem/core/input.h>
#include <pfem/excavation/excavation_summary.h>
#include <pfem/simulator/simulator.h>

#include "validation_run.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

using namespace pfem;
using namespace pfem_test;

namespace
{
  const std::string input_file =
    std::string(PFEM_SOURCE_DIR) + "/prm/slider_wear_2d.prm";

  using SliderRun = InputRun<2>;

  SliderRun
    run(const std::string                        &name,
        const std::map<std::string, std::string> &overrides)
  {
    return run_input<2>(input_file,
                        "wear_slider_" + name,
                        "slider_wear_2d.csv",
                        overrides);
  }

  /// Largest |body volume + shaped + removed - V0| / V0 over the run.
  double
    volume_error(const Csv &csv, const unsigned int body, const double V0)
  {
    const std::string b = std::to_string(body);
    double            e = 0.;
    for (const auto &row : csv.rows)
      e = std::max(e,
                   std::abs(row[csv.column("body_volume_" + b)] +
                            row[csv.column("shaped_volume_" + b)] +
                            row[csv.column("removed_volume_" + b)] - V0) /
                     V0);
    return e;
  }

  // the dynamic runs of (b) and (c)
  const std::map<std::string, std::string> dynamic = {
    {"Time integration/Quasi-static", "false"},
    {"Time integration/Bossak alpha", "-0.3"},
    {"Time/End time", "0.3"},
    {"Contact/Penalty factor", "0.01"},
    // the equilibrium gap of the softer contact under 1e4 Pa
    {"Body 1/Corner 1", "0.1, 0.0056221"},
    {"Body 1/Corner 2", "0.2, 0.0556221"},
    {"Body 1/Initial velocity", "1, 0"},
    {"Body 2/Material/Hardness", "1e5"}};
} // namespace

TEST(WearSlider, ArchardVolumeIsKFsOverH)
{
  const double    k = 0.01, F = 1000., s = 0.2, H = 1e5;
  const double    reference = k * F * s / H;
  const SliderRun a         = run("a", {});
  const double    V         = last(a.csv, "wear_volume_1");
  EXPECT_NEAR(V / reference, 1., 1e-3) << V;
  EXPECT_NEAR(a.summary.parts.get<ExcavationSummary>().wear_volume[0] /
                reference,
              1.,
              1e-3);
  // the tool's own books: the same volume, the drive's path
  EXPECT_NEAR(last(a.csv, "tool_1_wear_volume") / V, 1., 1e-12);
  EXPECT_NEAR(last(a.csv, "tool_1_sliding_distance") / s, 1., 1e-3);
  EXPECT_NEAR(last(a.csv, "tool_1_normal_force") / F, 1., 1e-3);
  // the plate does not wear (k = 0) and nothing is released
  EXPECT_EQ(a.summary.parts.get<ExcavationSummary>().wear_volume[1], 0.);
  EXPECT_EQ(last(a.csv, "removed_particles_1"), 0.);

  // independent of the time step
  const SliderRun half = run("a_half", {{"Time/Time step", "0.005"}});
  EXPECT_NEAR(last(half.csv, "wear_volume_1") / V, 1., 1e-4);
}

TEST(WearSlider, PureIndentationDoesNotWear)
{
  const SliderRun r = run("indent", {{"Boundary condition 2/Value", "0, 0"}});
  EXPECT_GT(last(r.csv, "tool_1_normal_force"), 990.);
  // only the Poisson spreading of the pressed slider slips (8e-7 of the
  // driven case's volume measured)
  EXPECT_LT(last(r.csv, "wear_volume_1"), 1e-5 * 2e-5);
}

TEST(WearSlider, ShapingConservesVolume)
{
  auto o                                          = dynamic;
  o["Body 1/Material/Wear coefficient"]           = "0.05";
  o["Body 2/Material/Wear coefficient"]           = "0.02";
  o["Body 1/Wear and excavation/Surface shaping"] = "true";
  o["Body 2/Wear and excavation/Surface shaping"] = "true";
  const SliderRun r                               = run("b", o);
  // both bodies wore and the loss was shaped away
  EXPECT_GT(last(r.csv, "wear_volume_1"), 1e-4);
  EXPECT_GT(last(r.csv, "wear_volume_2"), 3e-5);
  EXPECT_NEAR(last(r.csv, "shaped_volume_1") / last(r.csv, "wear_volume_1"),
              1.,
              1e-12);
  EXPECT_LT(volume_error(r.csv, 1, 0.005), 2e-4);
  EXPECT_LT(volume_error(r.csv, 2, 0.03), 1e-5);
}

TEST(WearSlider, ReleaseConservesVolume)
{
  auto o                                = dynamic;
  o["Body 1/Material/Wear coefficient"] = "1";
  o["Body 2/Material/Wear coefficient"] = "0.5";
  const SliderRun r                     = run("c", o);
  EXPECT_GE(last(r.csv, "removed_particles_1"), 10.);
  EXPECT_GE(last(r.csv, "removed_particles_2"), 4.);
  EXPECT_GT(last(r.csv, "removed_mass_2"), 0.);
  EXPECT_LT(volume_error(r.csv, 2, 0.03), 1e-4);
  EXPECT_LT(volume_error(r.csv, 1, 0.005), 1e-2);
}

// (d) Action and reaction: both bodies worn by Archard, the slider with
// k/H = 0.01/1e5 and the plate with 0.04/2e5 (twice the slider's rate).
// Each contact element's F_N v_t goes whole to each of its two sides
// (ContactFields::slip_power), so the worn volumes are in the ratio of k/H
// to round-off: plate / slider measured 2 to the CSV's 10 digits
// (quasi-static) and to 3e-10 (dynamic, dt halved); tolerance 1e-6
// relative, the CSV's digits with a margin (the issue
// asked 1 %; before, with each particle's |F_N| |v_t|, 1.1 % apart at
// dt = 0.005 s and 2.2 % apart in the dynamic run with dt = 0.005 s: the
// particles at the edge of the zone split an element differently).
// Convergence of the worn volume: quasi-static, dt halved -4e-7 and the
// penalty x4 / /4 +2e-6 and -8e-6 (the load and the drive set F_N and
// v_t); tolerances 1e-4. Dynamic, dt halved: 0.12 % (bound 2 %, the
// issue's; the worn volume of the run, not its steady rate). Dynamic,
// penalty x4 and /4: the slider starts at the rest gap
// of penalty 0.01, so with another penalty it first falls or is pushed
// off, and the wear of the first 0.1 s differs by -5.6 % and +1.3 %; the
// steady wear rate from 0.15 s to 0.3 s differs by +0.03 % and -0.19 %
// (bound 5 %, the issue's).
namespace
{
  auto
    both_worn(std::map<std::string, std::string> o)
  {
    o["Body 2/Material/Wear coefficient"] = "0.04";
    o["Body 2/Material/Hardness"]         = "2e5";
    return o;
  }

  /// The worn volume's rate of body b from t0 to the end.
  double
    wear_rate(const Csv &csv, const unsigned int b, const double t0)
  {
    const std::size_t time = csv.column("time");
    const std::size_t wear = csv.column("wear_volume_" + std::to_string(b));
    for (const auto &row : csv.rows)
      if (row[time] >= t0 - 1e-9)
        return (csv.rows.back()[wear] - row[wear]) /
               (csv.rows.back()[time] - row[time]);
    return 0.;
  }
} // namespace

TEST(WearSlider, BothSidesWearInTheRatioOfKOverH)
{
  for (const bool dynamic_run : {false, true})
    {
      SCOPED_TRACE(dynamic_run ? "dynamic" : "quasi-static");
      auto o =
        both_worn(dynamic_run ? dynamic : std::map<std::string, std::string>());
      const std::string name   = dynamic_run ? "d_dyn" : "d_qs";
      const SliderRun   r      = run(name, o);
      const double      slider = last(r.csv, "wear_volume_1");
      const double      plate  = last(r.csv, "wear_volume_2");
      EXPECT_GT(slider, 1e-5);
      EXPECT_NEAR(plate / slider, 2., 2e-6);

      auto half              = o;
      half["Time/Time step"] = "0.005";
      const SliderRun h      = run(name + "_half", half);
      EXPECT_NEAR(last(h.csv, "wear_volume_2") / last(h.csv, "wear_volume_1"),
                  2.,
                  2e-6);
      EXPECT_NEAR(last(h.csv, "wear_volume_1") / slider,
                  1.,
                  dynamic_run ? 2e-2 : 1e-4);

      const double penalty = dynamic_run ? 0.01 : 1.;
      for (const double factor : {4., 0.25})
        {
          auto stiff                      = o;
          stiff["Contact/Penalty factor"] = std::to_string(penalty * factor);
          const SliderRun k =
            run(name + "_penalty_" + std::to_string(factor), stiff);
          if (dynamic_run)
            EXPECT_NEAR(wear_rate(k.csv, 1, 0.15) / wear_rate(r.csv, 1, 0.15),
                        1.,
                        5e-2);
          else
            EXPECT_NEAR(last(k.csv, "wear_volume_1") / slider, 1., 1e-4);
        }
    }
}

// Tools by Gmsh physical group: the slider read from a mesh of two
// physical surfaces (its left and right halves, tests/data), split into
// the two tools 'physical group(1) | physical group(2)', against the
// lattice slider split into the same halves by regions. Their worn
// volumes add up to the slider's (to the 10 digits of the CSV), and the
// rear half carries the same share in both: measured 35.10 % (groups) and
// 35.08 % (regions), bound 1 %. Not half: the drive at the top and the
// friction at the bottom tip the slider forward, so the leading half
// presses harder (for a rigid slider with a linear pressure, 27.5 %).
TEST(WearSlider, ToolsByPhysicalGroup)
{
  const SliderRun r =
    run("groups",
        {{"Body 1/Geometry", "gmsh"},
         {"Body 1/Mesh file",
          std::string(PFEM_SOURCE_DIR) + "/tests/data/slider_two_tools.msh"},
         // the equilibrium gap under 1e4 Pa of this mesh's prior gap,
         // 0.00474864 m (its median alpha size is the smaller)
         {"Body 1/Translation", "0.1, 0.00474807"},
         {"Boundary condition 2/Region", "box(0, 0.054; 1, 1)"},
         {"Boundary condition 3/Region", "box(0, 0.054; 1, 1)"},
         {"Body 1/Wear and excavation/Tools",
          "physical group(1) | physical group(2)"}});
  const double V  = last(r.csv, "wear_volume_1");
  const double V1 = last(r.csv, "tool_1_wear_volume");
  const double V2 = last(r.csv, "tool_2_wear_volume");
  EXPECT_NEAR((V1 + V2) / V, 1., 1e-9);
  EXPECT_NEAR(V / 2e-5, 1., 1e-3);

  const SliderRun regions =
    run("regions",
        {{"Body 1/Wear and excavation/Tools",
          "box(0, -1; 0.15, 1) | box(0.15, -1; 1, 1)"}});
  const double share = last(regions.csv, "tool_1_wear_volume") /
                       last(regions.csv, "wear_volume_1");
  EXPECT_NEAR(V1 / V, share, 0.01);
  EXPECT_LT(share, 0.45);
}

// One excavation coefficient per tool (the paper's "K_d assigned for each
// disc", §5.3): the slider made a drag-pick tool of two halves, K_dp =
// 0.01 (rear) and 0.03 (front), H_dp = 1e5 Pa, excavating the plate (no
// damage), quasi-static as (a). Each tool's excavated volume is its own
// K / H_dp times the F_N g_T of the plate particles it touched, to 1e-9
// (with the first K for both the front would be off by 3); the tools'
// volumes add up to the plate's excavated volume (1e-9: every plate
// particle in contact touches a tool). The load splits between the
// halves as the worn volumes of ToolsByPhysicalGroup do: the rear half's
// share of the F_N g_T, measured 35.09 %, within 1 % of that test's 35.08 %
// (regions); and the plate loses (0.01 share + 0.03 (1 - share)) F_N s /
// H_dp: measured 2e-6 off, tolerance 1e-3 (the slip's elastic lag of (a)).
TEST(WearSlider, ExcavationCoefficientPerTool)
{
  const double    F = 1000., s = 0.2, H = 1e5;
  const SliderRun r =
    run("per_tool",
        {{"Body 1/Material/Wear coefficient", "0"},
         {"Body 1/Wear and excavation/Tools",
          "box(0, -1; 0.15, 1) | box(0.15, -1; 1, 1)"},
         {"Body 1/Wear and excavation/Excavation law", "drag pick"},
         {"Body 1/Wear and excavation/Excavation coefficient", "0.01 | 0.03"},
         {"Body 1/Wear and excavation/Rock hardness", "1e5"}});
  const double K[2] = {0.01, 0.03};
  double       sum = 0., path = 0.;
  for (unsigned int t = 0; t < 2; ++t)
    {
      const std::string c = "tool_" + std::to_string(t + 1) + "_";
      const double      V = last(r.csv, c + "excavated_volume");
      const double      P = last(r.csv, c + "excavation_force_path");
      EXPECT_GT(V, 0.) << t;
      EXPECT_NEAR(V / (K[t] / H * P), 1., 1e-9) << t;
      sum += V;
      path += P;
    }
  const double plate = last(r.csv, "excavated_volume_2");
  EXPECT_NEAR(sum / plate, 1., 1e-9);
  const double share = last(r.csv, "tool_1_excavation_force_path") / path;
  std::cout << "rear share of F_N g_T " << share << ", plate excavated "
            << plate << " m^2 against "
            << (K[0] * share + K[1] * (1. - share)) * F * s / H << std::endl;
  EXPECT_NEAR(share, 0.3508, 0.01);
  EXPECT_NEAR(plate / ((K[0] * share + K[1] * (1. - share)) * F * s / H),
              1.,
              1e-3);
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
