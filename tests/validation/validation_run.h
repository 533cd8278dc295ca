// Whole runs of an input with entries overridden, for the validation tests:
// the run's CSV, its particles at the end and its summary.
#pragma once

#include <pfem/postprocess/summaries.h>
#include <pfem/simulator/simulator.h>

#include "validation_common.h"

#include <deal.II/base/mpi.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>

namespace pfem_test
{
  template <int dim>
  struct InputRun
  {
    Csv                      csv;
    pfem::ParticleCloud<dim> cloud;
    pfem::RunSummary<dim>    summary;
    std::string              log;
  };

  /// Runs input_file on MPI_COMM_WORLD into (a fresh) directory, without
  /// VTU, progress or timings (relative mesh files beside the input), with
  /// the entries of overrides ("A/B/Entry"
  /// -> value) set; reads <directory>/<csv_name>.
  template <int dim>
  InputRun<dim>
    run_input(const std::string                        &input_file,
              const std::string                        &directory,
              const std::string                        &csv_name,
              const std::map<std::string, std::string> &overrides)
  {
    const pfem::InputLayout layout = pfem::read_input_layout(input_file);
    std::filesystem::remove_all(directory);
    dealii::ParameterHandler prm;
    pfem::declare_all_parameters(prm, layout);
    prm.parse_input(input_file);
    set_entry(prm, "Output/Directory", directory);
    set_entry(prm, "Output/Write VTU", "false");
    set_entry(prm, "Output/Progress", "false");
    set_entry(prm, "Output/Print timings", "false");
    for (const auto &[path, value] : overrides)
      set_entry(prm, path, value);
    std::ostringstream log;
    // relative mesh files are found beside the input, as ./pfem does
    const std::string input_directory =
      std::filesystem::path(input_file).parent_path().string();
    pfem::Simulator<dim> simulator(MPI_COMM_WORLD,
                                   prm,
                                   layout,
                                   input_directory.empty() ? "." :
                                                             input_directory,
                                   log);
    simulator.setup();
    InputRun<dim> r;
    r.summary = simulator.run();
    r.log     = log.str();
    r.csv     = read_csv(directory + "/" + csv_name);
    r.cloud   = simulator.particles();
    return r;
  }

  /// The last row's value of a CSV column.
  inline double
    last(const Csv &csv, const std::string &column)
  {
    return csv.rows.back()[csv.column(column)];
  }
} // namespace pfem_test
