// step-2: a roadheader cutting rock, and what an engineer reads from it.
//
// step-1 wrote the PFEM loop out by hand. This program does the opposite:
// it runs a whole tunnelling case, the 2D roadheader of the paper's §5.1,
// through pfem's Simulator from its parameter file (cases/roadheader_2d.prm
// and the head's Gmsh geometry cases/roadheader_2d_head.geo), and then reads
// the machine-level results a run produces: the thrust, torque and power
// of the drive, the forces and the wear of each pick, the rock removed and
// the specific energy, the vibration of the ground.
//
// ctest runs it for 0.4 s of cutting (80 steps, about 15 s); with the
// argument "full" it runs the 32 s of the paper (doc/cases.md has that run).
// Two laws of the method are checked on the result, and the program returns
// 1 when either fails: Archard's law per pick (Eq. 22) and the conservation
// of the rock's volume (Fig. 15). The introduction and the discussion of
// the results are in doc/intro.md and doc/results.md.

// @sect3{Include files}
//
// The Simulator runs the step loop of Box 4 with every step module of the
// library (contact, damage, wear and excavation, the machine results); the
// input room reads and checks the parameter file the same way ./pfem does.
#include <pfem/core/input.h>
#include <pfem/simulator/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace step2
{
  using namespace dealii;
  using namespace pfem;

  // @sect3{Reading the statistics}
  //
  // Every step writes one row of <Output/Directory>/<Base name>.csv: the
  // columns are named where they are computed (doc/architecture.md), e.g.
  // thrust_2 by the machine module for body 2, tool_3_wear_volume by the
  // excavation module for the third pick. This reads the last row into a
  // map from column name to value.
  std::map<std::string, double>
    last_row(const std::string &csv_file)
  {
    std::ifstream            in(csv_file);
    std::string              line, last;
    std::vector<std::string> names;
    if (std::getline(in, line))
      names = Utilities::split_string_list(line, ',');
    while (std::getline(in, line))
      if (!line.empty())
        last = line;
    std::map<std::string, double> row;
    const auto values = Utilities::split_string_list(last, ',');
    for (unsigned int i = 0; i < names.size() && i < values.size(); ++i)
      row[names[i]] = std::stod(values[i]);
    return row;
  }

  // @sect3{The run}
  //
  // The parameter file is read as ./pfem reads it: its layout first (how
  // many bodies and conditions, which decides which subsections exist),
  // then every entry is declared and the file parsed. A program can then
  // change entries before the run, as a user edits the file: here the end
  // time and where the output goes. Relative file names in the input (the
  // head's .geo) are taken from the input's directory.
  RunSummary<2>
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
    prm.set("Directory", "results/step-2");
    prm.set("Write VTU", end_time > 1. ? "true" : "false");
    prm.set("Progress", "false");
    prm.set("Print timings", "false");
    prm.leave_subsection();

    Simulator<2> simulator(MPI_COMM_WORLD,
                           prm,
                           layout,
                           std::filesystem::path(input).parent_path().string(),
                           std::cout);
    simulator.setup();
    return simulator.run();
  }
} // namespace step2

// @sect3{The main function}
//
// After the run, the program prints what a planning engineer looks at and
// checks two laws on the numbers:
//
// - Archard (Eq. 22): every pick's worn volume is k / H times its own
//   integral of |F_N| |v_t| dt over its surface particles (the column
//   tool_<k>_force_path). k = 0.1 and H = 1e10 Pa are the head's (Table 2).
//   Both sides are sums of the same products, so they agree to round-off:
//   tolerance 1e-9 relative.
// - The rock's volume: what the mesh of the rock holds, plus what left it
//   (excavated particles, particles released by damage), plus what the
//   mesher changed, is the initial 4.5 m^2 but for the elastic change of
//   volume under the head's load (a few 1e-6 of it in this run: the
//   contact stresses are a few 10 MPa against a bulk modulus of 10 GPa
//   over a small region): tolerance 1e-5 relative.
int
  main(int argc, char **argv)
{
  using namespace step2;
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool        full     = argc > 1 && std::string(argv[1]) == "full";
  const double      end_time = full ? 32. : 0.4;
  const std::string input =
    std::string(PFEM_SOURCE_DIR) + "/cases/roadheader_2d.prm";
  try
    {
      run(input, end_time);
    }
  catch (const std::exception &e)
    {
      std::cerr << "FAILED: the run stopped: " << e.what() << "\n";
      return 1;
    }
  auto row = last_row("results/step-2/roadheader_2d.csv");

  // 8 digits, as the run's report (its stream is its own)
  std::cout << std::setprecision(8) << "\nstep-2 after " << row["time"]
            << " s:\n"
            << "  thrust " << row["thrust_2"] << " N (moving average "
            << row["thrust_avg_2"] << " N), drive torque "
            << row["drive_torque_2"] << " N m (average "
            << row["drive_torque_avg_2"] << "), drive power "
            << row["drive_power_avg_2"] << " W (average)\n"
            << "  advance " << row["advance_2"] << " m, rock removed "
            << row["removed_volume_1"] << " m^2, specific energy "
            << row["specific_energy"] * 1e-6 << " MJ/m^3\n"
            << "  ground: peak particle velocity " << row["monitor_1_ppv"]
            << " m/s under the cut, " << row["monitor_2_ppv"]
            << " m/s at the surface 1 m aside\n";

  bool pass = true;
  // Archard, per pick
  const double k = 0.1, H = 1e10;
  for (unsigned int t = 1;
       row.count("tool_" + std::to_string(t) + "_wear_volume") > 0;
       ++t)
    {
      const std::string s        = "tool_" + std::to_string(t) + "_";
      const double      worn     = row[s + "wear_volume"];
      const double      expected = k / H * row[s + "force_path"];
      if (std::abs(worn - expected) > 1e-9 * std::abs(expected))
        {
          std::cout << "FAILED: pick " << t << " wore " << worn
                    << " m^2, Archard gives " << expected << " m^2\n";
          pass = false;
        }
    }
  // the rock's volume
  const double initial = 3.0 * 1.5;
  const double balance = row["body_volume_1"] + row["removed_volume_1"] +
                         row["damage_removed_volume_1"] -
                         row["mesh_volume_change_1"];
  std::cout << "  rock volume: in the mesh " << row["body_volume_1"]
            << " + removed " << row["removed_volume_1"]
            << " + released by damage " << row["damage_removed_volume_1"]
            << " - changed by the mesher " << row["mesh_volume_change_1"]
            << " = " << balance << " m^2 of " << initial << " m^2\n";
  if (std::abs(balance - initial) > 1e-5 * initial)
    {
      std::cout << "FAILED: the rock's volume is not conserved\n";
      pass = false;
    }
  if (row["removed_volume_1"] <= 0.)
    {
      std::cout << "FAILED: the head removed no rock\n";
      pass = false;
    }
  std::cout << (pass ? "step-2: both checks passed\n" : "");
  return pass ? 0 : 1;
}
