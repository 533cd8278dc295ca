// Validation: the energy balance of quasi-static runs (the step module
// `energy`, source/postprocess/energy_balance.cc).
//
// Reference: in a quasi-static run of an elastic body the work of the loads
// equals the strain energy (no kinetic energy, no dissipation), whatever
// the time steps. The work of a step is (F(t) + F(t + dt)) / 2 . du, exact
// for loads that vary linearly over the step; summing the trapezoidal rule
// on the "power" F . du / dt instead (what pfem did before) mixes the
// increments of two steps and fails on a nonlinear path and on uneven
// steps.
//
// Inputs (plain FEM, Meshing/Remesh = false, so that the transfer of Box 1
// loses no energy):
// - prm/arch_fem.prm: a shallow arch under a point load, 20 steps of a
//   strongly nonlinear (softening) path. Measured: strain 20.459254 J, work
//   20.497151 J, gap 0.19 %; with the trapezoidal rule on the power the
//   work was 19.737532 J, a gap of 3.5 %.
// - prm/cantilever_2d.prm with Remesh = false at dt = 0.1 s (10 even steps)
//   and dt = 0.3 s (0.3, 0.3, 0.3, 0.1: an uneven last step). Measured
//   totals 3.1e-6 J and 2.9e-6 J (1.6e-6 of the work 1.908 J: the geometric
//   nonlinearity of a 4 mm deflection of a 1 m beam); the rule before gave
//   -1.6e-6 J and -6.3e-6 J, a difference of 4.7e-6 J between the two
//   step sequences.
//
// Tolerances: the arch's gap below 0.5 % of the work (2.6 times the
// measured; the old rule fails it 7 times over); each cantilever total below
// 3e-6 of the work, and the two totals within 1e-6 of the work of each
// other (measured 1.1e-7; the old rule: 2.4e-6).
#include <pfem/core/input.h>
#include <pfem/postprocess/summaries.h>
#include <pfem/simulator/simulator.h>

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include "validation_common.h"

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace pfem;
using namespace pfem_test;

namespace
{
  RunSummary<2>
    run(const std::string                                      &name,
        const std::string                                      &time_step = "",
        const std::vector<std::pair<std::string, std::string>> &entries   = {})
  {
    const std::string input  = std::string(PFEM_SOURCE_DIR) + "/prm/" + name;
    const InputLayout layout = read_input_layout(input);
    ParameterHandler  prm;
    declare_all_parameters(prm, layout);
    prm.parse_input(input);
    set_entry(prm, "Meshing/Remesh", "false");
    if (!time_step.empty())
      set_entry(prm, "Time/Time step", time_step);
    set_entry(prm, "Output/Directory", "energy_balance_results");
    set_entry(prm, "Output/Write VTU", "false");
    set_entry(prm, "Output/Progress", "false");
    for (const auto &[entry, value] : entries)
      set_entry(prm, entry, value);
    std::ostringstream log;
    Simulator<2>       simulator(
      MPI_COMM_WORLD, prm, layout, std::string(PFEM_SOURCE_DIR) + "/prm", log);
    simulator.setup();
    return simulator.run();
  }

  double
    total(const RunSummary<2> &summary)
  {
    const EnergySummary &s = summary_energy(summary);
    return s.kinetic_energy + s.strain_energy + s.contact_energy +
           s.gravity_energy - s.external_work - s.prescribed_work;
  }

  double
    work(const RunSummary<2> &summary)
  {
    return summary_energy(summary).external_work;
  }
} // namespace

TEST(EnergyBalance, NonlinearArch)
{
  const RunSummary<2> s = run("arch_fem.prm");
  std::cout << "arch: strain " << summary_energy(s).strain_energy << " J, work "
            << work(s) << " J, gap " << 100. * total(s) / work(s) << " %\n";
  EXPECT_EQ(s.steps, 20u);
  EXPECT_LT(std::abs(total(s)), 0.005 * work(s));
  // Without a remesh each step starts from the state the last one ended
  // in: the CSV's remesh_strain_change (the strain energy a step starts
  // with less the last one's at its end, summed) is round-off, measured
  // 1.2e-14 J of 20 J; bound 1e-12 of the work. A step that did not start
  // at du = 0, or a transfer that changed the states, would show here.
  const Csv    csv    = read_csv("energy_balance_results/arch_fem.csv");
  const double change = csv.rows.back()[csv.column("remesh_strain_change")];
  std::cout << "arch: remesh_strain_change " << change << " J\n";
  EXPECT_LT(std::abs(change), 1e-12 * work(s));
}

TEST(EnergyBalance, CantileverUnevenSteps)
{
  const RunSummary<2> even   = run("cantilever_2d.prm", "0.1");
  const RunSummary<2> uneven = run("cantilever_2d.prm", "0.3");
  std::cout << "cantilever: total " << total(even) << " J (dt = 0.1 s), "
            << total(uneven) << " J (dt = 0.3 s), work " << work(even)
            << " J\n";
  EXPECT_EQ(even.steps, 10u);
  EXPECT_EQ(uneven.steps, 4u);
  const double W = work(even);
  EXPECT_LT(std::abs(total(even)), 3e-6 * W);
  EXPECT_LT(std::abs(total(uneven)), 3e-6 * W);
  EXPECT_LT(std::abs(total(even) - total(uneven)), 1e-6 * W);
}

// The cantilever's tip moved down 4 mm by a displacement condition (ramped
// over 1 s, as its load was): no load works, the support that moves does.
// Its work, the reaction times the velocity of the prescribed DoFs summed
// by the trapezoidal rule, is exact for a linear response at a constant
// rate, so it must equal the strain energy as the load's work did above
// on even steps and on the uneven 0.3, 0.3, 0.3, 0.1 s. Measured: strain
// 2.09681 J, work of prescribed motions 2.09681 J, total 1.6e-6 J (7.6e-7
// of the work) at dt = 0.1 s and -1.17e-5 J (5.6e-6) at dt = 0.3 s, the
// geometric nonlinearity of the 4 mm tip as in the load's run. Tolerance
// 1e-5 of the work (1.8 times the uneven run's).
TEST(EnergyBalance, WorkOfAPrescribedDisplacement)
{
  for (const char *dt : {"0.1", "0.3"})
    {
      const RunSummary<2> s =
        run("cantilever_2d.prm",
            dt,
            {{"Boundary condition 2/Type", "displacement"},
             {"Boundary condition 2/Components", "y"},
             {"Boundary condition 2/Value", "0, -0.004"}});
      const EnergySummary &e = summary_energy(s);
      std::cout << "prescribed tip, dt = " << dt << " s: strain "
                << e.strain_energy << " J, work of prescribed motions "
                << e.prescribed_work << " J, work of loads " << e.external_work
                << " J, total " << total(s) << " J\n";
      EXPECT_EQ(s.steps, std::string(dt) == "0.1" ? 10u : 4u);
      EXPECT_EQ(e.external_work, 0.);
      // about P d / 2 = 1 kN x 4 mm / 2 (the load's run: 1.9 J at 4.1 mm)
      EXPECT_GT(e.prescribed_work, 1.5);
      EXPECT_LT(e.prescribed_work, 2.5);
      EXPECT_LT(std::abs(total(s)), 1e-5 * e.prescribed_work);
    }
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
