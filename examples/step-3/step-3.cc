// step-3: two disc cutters rolling over hard rock, the building block of a
// TBM head.
//
// A TBM's cutting head carries tens of disc cutters, each rolling in its
// own circular track on the tunnel face at a penetration p per revolution
// and a spacing s from the next track. This program runs the unit of that
// pattern, two discs on one axle at spacing s rolling across a rock block
// at penetration p, through pfem's Simulator (examples/step-3/
// disc_cutter.prm, the discs' Gmsh geometry disc_pair.geo), and reads what
// a cutter head is designed with: the normal (thrust), rolling and side
// force of each disc, the groove, the discs' wear and the specific energy
// of the cut.
//
// ctest runs 0.085 s (the discs enter the rock and the first rock leaves;
// about a minute); with the
// argument "full" the program runs the input's 0.22 s, the discs crossing
// the block (doc/results.md has that run). The program checks three laws on
// the result and returns 1 when one fails: Archard's law per disc (Eq. 22),
// the bounds of the disc law (Eqs. 25-28) on the rock, and the specific
// energy as the drive's work over the removed volume. doc/intro.md is the
// introduction, doc/results.md the discussion.

// @sect3{Include files}
//
// As in step-2: the input room reads the parameter file as ./pfem does, the
// Simulator runs the step loop with every step module of the library.
#include <pfem/core/input.h>
#include <pfem/simulator/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace step3
{
  using namespace dealii;
  using namespace pfem;

  // @sect3{Reading the statistics}
  //
  // The run writes one row per step to <Output/Directory>/<Base name>.csv,
  // each column named where it is computed (doc/architecture.md). Here the
  // whole table is read: the forces of a disc are read as histories, the
  // books (worn and excavated volumes, energy) from the last row.
  using CsvTable = std::vector<std::map<std::string, double>>;

  CsvTable
    read_csv(const std::string &csv_file)
  {
    std::ifstream            in(csv_file);
    std::string              line;
    std::vector<std::string> names;
    if (std::getline(in, line))
      names = Utilities::split_string_list(line, ',');
    CsvTable table;
    while (std::getline(in, line))
      if (!line.empty())
        {
          const auto values = Utilities::split_string_list(line, ',');
          std::map<std::string, double> row;
          for (unsigned int i = 0; i < names.size() && i < values.size(); ++i)
            row[names[i]] = std::stod(values[i]);
          table.push_back(row);
        }
    return table;
  }

  // @sect3{The run}
  //
  // The parameter file is read as ./pfem reads it (its layout, then every
  // entry), and the program changes what a user would edit for a short
  // run: the end time and the output. Relative file names in the input
  // (disc_pair.geo) are taken from the input's directory.
  void
    run(const std::string &input, const double end_time)
  {
    const InputLayout layout = read_input_layout(input);
    ParameterHandler  prm;
    declare_all_parameters(prm, layout);
    prm.parse_input(input);
    prm.enter_subsection("Time");
    prm.set("End time", end_time);
    prm.leave_subsection();
    prm.enter_subsection("Output");
    prm.set("Directory", "results/step-3");
    prm.set("Write VTU", end_time > 0.1 ? "true" : "false");
    prm.set("Progress", "false");
    prm.set("Print timings", "false");
    prm.leave_subsection();

    Simulator<3> simulator(MPI_COMM_WORLD,
                           prm,
                           layout,
                           std::filesystem::path(input).parent_path().string(),
                           std::cout);
    simulator.setup();
    simulator.run();
  }

  // @sect3{The forces on a disc}
  //
  // The excavation module writes, for every tool, the global components of
  // its contact force (tool_<k>_force_x, _y, _z): the force the rock exerts
  // on the disc. The discs roll along x over the rock's top y = 0 with
  // their axle along z, so the normal force F_N (what the thrust cylinders
  // of a TBM provide) is its y component, the rolling force F_R (what the
  // torque of the head provides) is minus its x component and the side
  // force F_S is its z component. The means are over the steps in which the
  // disc touches the rock.
  struct DiscForces
  {
    double       normal = 0., rolling = 0., side = 0., peak_normal = 0.;
    unsigned int steps = 0;
  };

  DiscForces
    disc_forces(const CsvTable    &table,
                const unsigned int tool,
                const double       from)
  {
    const std::string s = "tool_" + std::to_string(tool) + "_force_";
    DiscForces        f;
    for (const auto &row : table)
      if (row.at("time") > from && row.at(s + "y") > 0.)
        {
          f.normal += row.at(s + "y");
          f.rolling -= row.at(s + "x");
          f.side += row.at(s + "z");
          f.peak_normal = std::max(f.peak_normal, row.at(s + "y"));
          ++f.steps;
        }
    if (f.steps > 0)
      {
        f.normal /= f.steps;
        f.rolling /= f.steps;
        f.side /= f.steps;
      }
    return f;
  }
} // namespace step3

// @sect3{The main function}
//
// After the run the program prints, per disc, the mean normal, rolling and
// side forces and the cutting coefficient F_R / F_N; then the drive's
// results (thrust, torque, power), the groove (the volume removed from the
// rock), the wear and the specific energy. It checks:
//
// - Archard (Eq. 22) per disc: the worn volume is k / H times the disc's
//   own integral of |F_N| |v_t| dt over its surface particles
//   (tool_<k>_force_path); k = 0.5 and H = 1e10 Pa are the discs' (CsvTable 3's
//   cutting head). Both sides are sums of the same products: tolerance 1e-9
//   relative.
// - The disc law (Eqs. 25-28) on the rock: every increment of excavated
//   volume is K_d |F_N| |v_t| dt / UCS divided by 1 - d, with the damage d
//   between 0 and the Damage cap 0.99, so the rock's excavated volume lies
//   between K_d / UCS and 100 K_d / UCS times its integral of |F_N| |v_t|
//   dt (excavation_force_path_1); K_d = k_p (w + s) / 10^3 = 0.394 (Eq. 26).
//   Tolerance 1e-9 relative on either bound.
// - The specific energy is the cutting energy (the integral of the drive
//   power) over the volume removed from the rock: tolerance 1e-9 relative.
int
  main(int argc, char **argv)
{
  using namespace step3;
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool        full     = argc > 1 && std::string(argv[1]) == "full";
  const double      end_time = full ? 0.22 : 0.085;
  const std::string input =
    std::string(PFEM_SOURCE_DIR) + "/examples/step-3/disc_cutter.prm";
  try
    {
      run(input, end_time);
    }
  catch (const std::exception &e)
    {
      std::cerr << "FAILED: the run stopped: " << e.what() << "\n";
      return 1;
    }
  const CsvTable table = read_csv("results/step-3/disc_cutter.csv");
  if (table.empty())
    {
      std::cout << "FAILED: the run wrote no statistics\n";
      return 1;
    }
  auto row = table.back();

  // the forces per disc, over the second half of the run (the discs are in
  // the rock then; the first contact is with the block's end face)
  // 8 digits, as the run's report (its stream is its own)
  std::cout << std::setprecision(8) << "\nstep-3 after " << row["time"]
            << " s, the discs " << row["advance_2"] << " m along:\n";
  for (unsigned int k = 1; k <= 2; ++k)
    {
      const DiscForces f = disc_forces(table, k, 0.5 * row["time"]);
      std::cout << "  disc " << k << ": normal force " << f.normal
                << " N (peak " << f.peak_normal << " N), rolling force "
                << f.rolling << " N, side force " << f.side
                << " N, cutting coefficient F_R / F_N "
                << (f.normal > 0. ? f.rolling / f.normal : 0.) << " ("
                << f.steps << " steps in contact)\n";
    }
  std::cout << "  drive (0.02 s averages): force along the travel "
            << row["thrust_avg_2"] << " N, torque " << row["drive_torque_avg_2"]
            << " N m, power " << row["drive_power_avg_2"]
            << " W; cutting energy " << row["cutting_energy_2"] << " J\n"
            << "  groove: removed " << row["removed_volume_1"]
            << " m^3 by the disc law, " << row["damage_removed_volume_1"]
            << " m^3 released by damage; specific energy "
            << row["specific_energy"] * 1e-6 << " MJ/m^3\n"
            << "  wear: disc 1 " << row["tool_1_wear_volume"] << " m^3, disc 2 "
            << row["tool_2_wear_volume"] << " m^3\n";

  bool pass = true;
  // Archard, per disc
  const double k = 0.5, H = 1e10;
  for (unsigned int t = 1; t <= 2; ++t)
    {
      const std::string s        = "tool_" + std::to_string(t) + "_";
      const double      worn     = row[s + "wear_volume"];
      const double      expected = k / H * row[s + "force_path"];
      if (!(expected > 0.) ||
          std::abs(worn - expected) > 1e-9 * std::abs(expected))
        {
          std::cout << "FAILED: disc " << t << " wore " << worn
                    << " m^3, Archard gives " << expected << " m^3\n";
          pass = false;
        }
    }
  // the disc law's bounds on the rock
  const double K_d = 3940. * (0.02 + 0.08) / 1e3, UCS = 1.88e8;
  const double lower     = K_d / UCS * row["excavation_force_path_1"];
  const double excavated = row["excavated_volume_1"];
  std::cout << "  disc law: the rock's excavated volume " << excavated
            << " m^3 is " << (lower > 0. ? excavated / lower : 0.)
            << " times K_d / UCS int |F_N| |v_t| dt (between 1 and 100)\n";
  if (!(lower > 0.) || excavated < lower * (1. - 1e-9) ||
      excavated > 100. * lower * (1. + 1e-9))
    {
      std::cout << "FAILED: the excavated volume is out of the disc law's "
                   "bounds\n";
      pass = false;
    }
  // the specific energy
  if (row["removed_volume_1"] > 0.)
    {
      const double se = row["cutting_energy_2"] / row["removed_volume_1"];
      if (std::abs(row["specific_energy"] - se) > 1e-9 * se)
        {
          std::cout << "FAILED: specific energy " << row["specific_energy"]
                    << " J/m^3, energy over volume gives " << se << "\n";
          pass = false;
        }
    }
  else
    {
      std::cout << "FAILED: the discs removed no rock\n";
      pass = false;
    }
  std::cout << (pass ? "step-3: all checks passed\n" : "");
  return pass ? 0 : 1;
}
