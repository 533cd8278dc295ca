// The seam (doc/architecture.md): a step module written here, in the test,
// without touching core, io or simulator, gets its particle field through
// insertion and removal, into the VTU (and, on 2 ranks, into the PVTU
// header and the pieces alike), through a checkpoint and a resume, and its
// statistics column into the CSV; its own state (a step counter, declared
// by name) through a checkpoint too; a checkpoint of a run with the module
// does not resume a run without it, nor one that lacks the module's
// dataset (the error names both).
//
// The toy module ages every particle by dt per step (field "toy_age",
// interpolated on insertion) and writes the sum of the ages as the column
// "toy_total_age". After a run to t = 1 every particle is 1 s old (no
// particle is inserted on this coarse, undistorted block), so the column is
// the number of particles times t; a resumed run whose field were not
// restored would have ages of 1 - t_checkpoint instead. Tolerance: 1e-12
// relative (sums of four binary fractions of 0.25 s).
//
// Run serially by ctest (unit_simulator_toy_module) and on 2 ranks
// (unit_simulator_toy_module_mpi2), where the VTU is a PVTU with pieces.
#include <pfem/core/step_module.h>
#include <pfem/io/columns.h>
#include <pfem/simulator/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <gtest/gtest.h>

#include "test_mpi_environment.h"

#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <numeric>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pfem
{
  template <int dim>
  class ToyModule : public StepModule<dim>
  {
  public:
    static void
      declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Toy");
      prm.declare_entry("Enabled",
                        "false",
                        Patterns::Bool(),
                        "Age every particle (test module).");
      prm.leave_subsection();
    }
    void
      parse_parameters(ParameterHandler &prm,
                       const ModelDescription<dim> &) override
    {
      prm.enter_subsection("Toy");
      on = prm.get_bool("Enabled");
      prm.leave_subsection();
      // the CSV's <base>.columns.json describes every column
      describe_columns("toy_total_age",
                       "s",
                       "s",
                       "sum of the particles' ages at the end of the step");
      describe_columns("toy_steps", "1", "1", "steps the toy module has seen");
    }
    bool
      enabled() const override
    {
      return on;
    }

    /// The module's one field (declared, or found when declared before).
    static std::vector<double> &
      age(ParticleCloud<dim> &cloud)
    {
      ParticleFieldDescription d;
      d.name         = "toy_age";
      d.owner        = "toy";
      d.on_insertion = OnInsertion::interpolate;
      return cloud.template declare_field<double>(d);
    }

    void
      initialize(StepContext<dim> &c) override
    {
      age(c.cloud);
    }
    void
      after_update(StepContext<dim> &c) override
    {
      for (double &a : age(c.cloud))
        a += c.dt;
      ++steps;
    }
    void
      add_statistics(const StepContext<dim> &c, Statistics &row) const override
    {
      const auto &a = age(c.cloud);
      row.add("toy_total_age", std::accumulate(a.begin(), a.end(), 0.));
      row.add("toy_steps", steps);
    }
    /// Its own state, by name (modules/toy/steps in a checkpoint).
    void
      declare_checkpoint(CheckpointItems &items) override
    {
      items.add("steps", steps);
    }

  private:
    bool         on    = false;
    unsigned int steps = 0; ///< steps this module has seen
  };

  PFEM_REGISTER_STEP_MODULE(ToyModule,
                            "toy",
                            60,
                            60,
                            "ages the particles (unit test of the seam)")
} // namespace pfem

using namespace pfem;

namespace
{
  /// The same scratch directory on every rank.
  std::string
    scratch(const std::string &name)
  {
    std::string dir;
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        dir = (std::filesystem::temp_directory_path() /
               ("pfem_toy_" + name + "_" + std::to_string(::getpid())))
                .string();
        std::filesystem::remove_all(dir);
      }
    return Utilities::MPI::broadcast(MPI_COMM_WORLD, dir, 0);
  }

  const char *input = R"(
set Dimension = 2
set Number of bodies = 1
set Number of boundary conditions = 2
subsection Time
  set End time  = 1
  set Time step = 0.25
end
subsection Time integration
  set Quasi-static = true
end
subsection Body 1
  set Geometry = rectangle
  set Corner 1 = 0, 0
  set Corner 2 = 0.4, 0.1
  set Spacing  = 0.05
  subsection Material
    set Young's modulus = 1e9
    set Poisson's ratio = 0.2
  end
end
subsection Boundary condition 1
  set Type   = fixed
  set Body   = 1
  set Region = boundary id(1)
end
subsection Boundary condition 2
  set Type      = point load
  set Body      = 1
  set Region    = boundary id(2)
  set Value     = 0, -1000
  set Ramp time = 1
end
subsection Output
  set Base name     = toy
  set Print timings = false
  set Progress      = false
end
)";

  struct ToyRun
  {
    RunSummary<2>       summary;
    std::vector<double> age;
    unsigned int        n_particles = 0;
  };

  ToyRun
    run(const std::string &directory,
        const double       end_time,
        const bool         toy,
        const bool         resume,
        const unsigned int checkpoint_interval = 0)
  {
    InputLayout layout;
    layout.n_conditions = 2;
    ParameterHandler prm;
    declare_all_parameters(prm, layout);
    prm.parse_input_from_string(input);
    prm.enter_subsection("Time");
    prm.set("End time", end_time);
    prm.leave_subsection();
    prm.enter_subsection("Toy");
    prm.set("Enabled", toy);
    prm.leave_subsection();
    prm.enter_subsection("Output");
    prm.set("Directory", directory);
    prm.leave_subsection();
    prm.enter_subsection("Checkpoint");
    prm.set("Interval", std::to_string(checkpoint_interval));
    prm.leave_subsection();
    std::ostringstream log;
    Simulator<2>       simulator(MPI_COMM_WORLD, prm, layout, ".", log);
    simulator.setup();
    if (resume)
      simulator.resume_from_newest_checkpoint();
    ToyRun r;
    r.summary     = simulator.run();
    r.n_particles = simulator.particles().size();
    if (toy)
      r.age = simulator.particles().fields.get<double>("toy_age");
    return r;
  }

  /// The column of a CSV file.
  std::vector<double>
    csv_column(const std::string &file, const std::string &name)
  {
    std::ifstream in(file);
    std::string   line;
    std::getline(in, line);
    std::vector<std::string> header = Utilities::split_string_list(line, ',');
    const auto               at = std::find(header.begin(), header.end(), name);
    if (at == header.end())
      return {};
    std::vector<double> values;
    while (std::getline(in, line))
      values.push_back(std::stod(
        Utilities::split_string_list(line, ',')[at - header.begin()]));
    return values;
  }

  /// The names of the point-data arrays of a VTU piece (DataArray) or a
  /// PVTU header (PDataArray), in file order.
  std::vector<std::string>
    point_arrays(const std::string &file)
  {
    std::ifstream      in(file);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string        s     = text.str();
    const auto               begin = s.find("PointData");
    const auto               end   = s.find("PointData>", begin + 10);
    const std::string        part  = s.substr(begin, end - begin);
    static const std::regex  name("DataArray[^>]*Name=\"([^\"]+)\"");
    std::vector<std::string> names;
    for (auto it = std::sregex_iterator(part.begin(), part.end(), name);
         it != std::sregex_iterator();
         ++it)
      names.push_back((*it)[1]);
    return names;
  }
} // namespace

TEST(ToyModule, FieldFollowsInsertionAndRemoval)
{
  ParticleCloud<2> cloud;
  for (unsigned int p = 0; p < 3; ++p)
    cloud.add_particle(Point<2>(p, 0.), 0, 0, 1.);
  auto &age = ToyModule<2>::age(cloud);
  age       = {1., 2., 4.};
  cloud.add_interpolated_particle({0, 2}, {0.25, 0.75});
  cloud.add_particle(Point<2>(5., 0.), 0, 0, 1.);
  EXPECT_EQ(ToyModule<2>::age(cloud),
            (std::vector<double>{1., 2., 4., 3.25, 0.}));
  cloud.remove_particles({false, true, false, false, true});
  EXPECT_EQ(ToyModule<2>::age(cloud), (std::vector<double>{1., 4., 3.25}));
  EXPECT_TRUE(cloud.is_consistent());
}

TEST(ToyModule, FieldInVtuColumnInCsv)
{
  const std::string dir = scratch("output");
  const ToyRun      r   = run(dir, 1., true, false);
  ASSERT_EQ(r.summary.steps, 4u);
  for (const double a : r.age)
    EXPECT_NEAR(a, 1., 1e-12);
  const auto total = csv_column(dir + "/toy.csv", "toy_total_age");
  ASSERT_EQ(total.size(), 4u);
  for (unsigned int k = 0; k < 4; ++k)
    EXPECT_NEAR(total[k],
                r.n_particles * 0.25 * (k + 1),
                1e-12 * r.n_particles);
  // the column stands with the others, after the modules' before it
  EXPECT_FALSE(csv_column(dir + "/toy.csv", "total_energy").empty());

  const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const std::string  last    = dir + "/toy_00004";
  std::vector<std::string> arrays;
  if (n_ranks == 1)
    arrays = point_arrays(last + ".vtu");
  else
    {
      // the PVTU declares exactly the arrays its pieces carry
      arrays = point_arrays(last + ".pvtu");
      for (unsigned int rank = 0; rank < n_ranks; ++rank)
        EXPECT_EQ(point_arrays(last + "." + Utilities::int_to_string(rank, 4) +
                               ".vtu"),
                  arrays)
          << "piece " << rank;
    }
  EXPECT_NE(std::find(arrays.begin(), arrays.end(), "toy_age"), arrays.end());
  // the damage fields of the core and the contact fields of the contact
  // room are there too (the PVTU of pfem before this change missed the
  // former)
  for (const char *a : {"damage",
                        "equivalent_strain",
                        "damage_history",
                        "contact_normal_force",
                        "contact_status"})
    EXPECT_NE(std::find(arrays.begin(), arrays.end(), a), arrays.end()) << a;
  MPI_Barrier(MPI_COMM_WORLD);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::filesystem::remove_all(dir);
}

TEST(ToyModule, CheckpointRoundTripAndRefusal)
{
  const std::string dir = scratch("checkpoint");
  // to t = 0.5 with a checkpoint, then resumed to t = 1
  run(dir, 0.5, true, false, 1);
  const ToyRun resumed = run(dir, 1., true, true, 1);
  EXPECT_EQ(resumed.summary.steps, 4u);
  for (const double a : resumed.age)
    EXPECT_NEAR(a, 1., 1e-12); // 0.5 if the field were not restored
  const auto total = csv_column(dir + "/toy.csv", "toy_total_age");
  ASSERT_EQ(total.size(), 4u);
  EXPECT_NEAR(total.back(), resumed.n_particles * 1., 1e-12 * total.back());
  // the module's own state: 2 if it were not restored
  EXPECT_EQ(csv_column(dir + "/toy.csv", "toy_steps"),
            (std::vector<double>{1., 2., 3., 4.}));

  // the newest checkpoint (t = 1) was written with the toy module: a run
  // without it is refused, naming the module
  try
    {
      run(dir, 2., false, true);
      ADD_FAILURE() << "a run without the toy module resumed its checkpoint";
    }
  catch (const std::runtime_error &e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("is incompatible"), std::string::npos) << what;
      EXPECT_NE(what.find("'toy'"), std::string::npos) << what;
    }

  // a checkpoint that lacks a dataset of the module is refused, naming
  // the module and the dataset
  MPI_Barrier(MPI_COMM_WORLD);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      const std::string file = dir + "/checkpoint-4.h5";
      const hid_t       f    = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
      ASSERT_GE(f, 0);
      EXPECT_GE(H5Ldelete(f, "modules/toy/steps", H5P_DEFAULT), 0);
      H5Fclose(f);
    }
  MPI_Barrier(MPI_COMM_WORLD);
  try
    {
      run(dir, 2., true, true);
      ADD_FAILURE() << "a checkpoint without modules/toy/steps resumed";
    }
  catch (const std::runtime_error &e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("is incompatible: step module 'toy': the "
                          "checkpoint has no dataset modules/toy/steps"),
                std::string::npos)
        << what;
    }
  MPI_Barrier(MPI_COMM_WORLD);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::filesystem::remove_all(dir);
}
