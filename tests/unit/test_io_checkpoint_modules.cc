// A step module's state travels through a checkpoint by name: a module
// declares its items once (CheckpointItems), its state is saved into its
// group, written to HDF5 as modules/<module>/<item>, read back and loaded
// into a fresh module bit for bit, in 2D and 3D, for every kind of item
// (a value, a counter, a list per body, tensors, a member of each record,
// a list whose length is state). A checkpoint that lacks one of the
// module's datasets, or whose dataset has another number of rows or
// another type, is refused with a std::runtime_error that names the module
// and the dataset; so is a checkpoint of the previous format version (by
// position, version 6), by its version.
#include <pfem/io/checkpoint.h>

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include "test_mpi_environment.h"

#include <hdf5.h>

#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <unistd.h>

using namespace pfem;

namespace
{
  /// A fresh scratch directory per test, removed at the end.
  class ScratchDirectory
  {
  public:
    explicit ScratchDirectory(const std::string &name)
        : path(std::filesystem::temp_directory_path() /
               ("pfem_" + name + "_" + std::to_string(::getpid())))
    {
      std::filesystem::remove_all(path);
      std::filesystem::create_directories(path);
    }
    ~ScratchDirectory()
    {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
    const std::filesystem::path path;
  };

  /// The state of a module of two bodies and three tools, each item of
  /// another kind; sized as a run's initialize would size it.
  template <int dim>
  struct ToyState
  {
    struct Tool
    {
      Tensor<1, dim> force;
      double         worn = 0.;
    };

    double                            elapsed  = 0.;
    std::uint64_t                     ids      = 0;
    unsigned int                      changes  = 0;
    std::vector<double>               volume   = std::vector<double>(2);
    std::vector<Tensor<1, dim>>       force    = std::vector<Tensor<1, dim>>(2);
    std::vector<Tensor<2, dim>>       gradient = std::vector<Tensor<2, dim>>(2);
    std::vector<Tool>                 tools    = std::vector<Tool>(3);
    std::deque<std::array<double, 3>> history;
    std::vector<unsigned int>         counts = std::vector<unsigned int>(2);

    /// What the module's declare_checkpoint would say.
    void
      declare(CheckpointItems &items)
    {
      items.add("elapsed", elapsed);
      items.add("ids", ids);
      items.add("changes", changes);
      items.add("volume", volume);
      items.add("force", force);
      items.add("gradient", gradient);
      items.add("tool_force", tools, &Tool::force);
      items.add("tool_worn", tools, &Tool::worn);
      items.add_resizable("history", history);
      items.add("counts", counts);
    }

    /// Distinct values, none representable in decimal, so that only a
    /// bitwise round trip compares equal; integers beyond 2^53.
    void
      fill()
    {
      elapsed = 1. / 3.;
      ids     = (std::uint64_t(1) << 60) + 7;
      changes = 4000000001u;
      for (unsigned int b = 0; b < 2; ++b)
        {
          volume[b] = (b + 1) / 7.;
          counts[b] = 11 * b + 3;
          for (unsigned int i = 0; i < dim; ++i)
            {
              force[b][i] = -(b + i + 1) / 9.;
              for (unsigned int j = 0; j < dim; ++j)
                gradient[b][i][j] = (1. + b + i * dim + j) / 13.;
            }
        }
      for (unsigned int k = 0; k < 3; ++k)
        {
          for (unsigned int i = 0; i < dim; ++i)
            tools[k].force[i] = (k + 0.5 * i) / 11.;
          tools[k].worn = (k + 2) / 17.;
        }
      history = {{{0.1, 0.2, 1. / 3.}}, {{0.4, 0.5, 2. / 3.}}};
    }

    bool
      operator==(const ToyState &o) const
    {
      if (tools.size() != o.tools.size())
        return false;
      for (unsigned int k = 0; k < tools.size(); ++k)
        if (tools[k].force != o.tools[k].force ||
            tools[k].worn != o.tools[k].worn)
          return false;
      return elapsed == o.elapsed && ids == o.ids && changes == o.changes &&
             volume == o.volume && force == o.force && gradient == o.gradient &&
             history == o.history && counts == o.counts;
    }
  };

  template <int dim>
  CheckpointLayout
    make_layout()
  {
    CheckpointLayout layout;
    layout.body_names = {"block", "tool"};
    return layout;
  }

  /// A checkpoint of a run with the modules "toy" (the state) and "empty"
  /// (none) on a cloud of one particle.
  template <int dim>
  std::string
    write(const ScratchDirectory &scratch, ToyState<dim> &toy)
  {
    RunState<dim> state;
    state.previous_topology.particle_in_mesh.assign(1, true);
    state.modules = {{"toy", CheckpointGroup("toy")},
                     {"empty", CheckpointGroup("empty")}};
    CheckpointItems items;
    toy.declare(items);
    items.save(state.modules[0].second);
    ParticleCloud<dim> cloud;
    cloud.add_particle(Point<dim>(), 0, 0, 0.05);
    return write_checkpoint(
      MPI_COMM_WORLD, scratch.path.string(), make_layout<dim>(), cloud, state);
  }

  /// Read the checkpoint and load its toy group into a fresh state.
  template <int dim>
  ToyState<dim>
    read_and_load(const std::string &file)
  {
    ParticleCloud<dim> cloud;
    RunState<dim>      state;
    state.modules = {{"toy", {}}, {"empty", {}}};
    read_checkpoint(file, make_layout<dim>(), cloud, state);
    EXPECT_EQ(state.modules[0].second.module(), "toy");
    ToyState<dim>   toy;
    CheckpointItems items;
    toy.declare(items);
    items.load(state.modules[0].second);
    return toy;
  }

  template <int dim>
  void
    check_round_trip()
  {
    const ScratchDirectory scratch("checkpoint_modules_" + std::to_string(dim) +
                                   "d");
    ToyState<dim>          toy;
    toy.fill();
    const std::string   file = write(scratch, toy);
    const ToyState<dim> back = read_and_load<dim>(file);
    EXPECT_TRUE(back == toy);
    EXPECT_EQ(back.history.size(), 2u);
    EXPECT_EQ(back.ids, (std::uint64_t(1) << 60) + 7);
  }

  /// Change the file with HDF5 (delete or replace a dataset).
  void
    edit(const std::string &file, const std::function<void(hid_t)> &change)
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    change(f);
    H5Fclose(f);
  }

  /// Loading fails with a message that has every one of `parts`.
  template <int dim>
  void
    expect_load_refused(const std::string              &file,
                        const std::vector<std::string> &parts)
  {
    try
      {
        read_and_load<dim>(file);
        ADD_FAILURE() << "the toy state was loaded";
      }
    catch (const std::runtime_error &e)
      {
        for (const auto &part : parts)
          EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
            << "got: " << e.what();
      }
  }
} // namespace

TEST(CheckpointModuleItems, RoundTrip2D)
{
  check_round_trip<2>();
}

TEST(CheckpointModuleItems, RoundTrip3D)
{
  check_round_trip<3>();
}

TEST(CheckpointModuleItems, OneDatasetPerItemUnderTheModule)
{
  const ScratchDirectory scratch("checkpoint_modules_paths");
  ToyState<2>            toy;
  toy.fill();
  const std::string file = write(scratch, toy);
  const hid_t       f    = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char *path : {"modules/toy/elapsed",
                           "modules/toy/ids",
                           "modules/toy/volume",
                           "modules/toy/tool_worn",
                           "modules/toy/history",
                           "modules/empty"})
    EXPECT_GT(H5Lexists(f, path, H5P_DEFAULT), 0) << path;
  // the old layout is gone
  EXPECT_EQ(H5Lexists(f, "module.toy.elapsed", H5P_DEFAULT), 0);
  H5Fclose(f);
}

TEST(CheckpointModuleItems, MissingDatasetNamesModuleAndDataset)
{
  const ScratchDirectory scratch("checkpoint_modules_missing");
  ToyState<2>            toy;
  toy.fill();
  const std::string file = write(scratch, toy);
  edit(file, [](const hid_t f) {
    EXPECT_GE(H5Ldelete(f, "modules/toy/tool_worn", H5P_DEFAULT), 0);
  });
  expect_load_refused<2>(file,
                         {"step module 'toy'",
                          "the checkpoint has no dataset "
                          "modules/toy/tool_worn"});
}

TEST(CheckpointModuleItems, OtherRowsOrTypeAreRefused)
{
  const ScratchDirectory scratch("checkpoint_modules_shape");
  // three bodies where the run has two
  {
    ToyState<2> toy;
    toy.fill();
    toy.volume.push_back(1.);
    expect_load_refused<2>(write(scratch, toy),
                           {"step module 'toy'",
                            "dataset modules/toy/volume has 3 rows, this run "
                            "has 2"});
  }
  // doubles where the run keeps a counter
  {
    ToyState<2> toy;
    toy.fill();
    const std::string file = write(scratch, toy);
    edit(file, [](const hid_t f) {
      EXPECT_GE(H5Ldelete(f, "modules/toy/changes", H5P_DEFAULT), 0);
      const hsize_t dims[2] = {1, 1};
      const hid_t   space   = H5Screate_simple(2, dims, nullptr);
      const hid_t   set     = H5Dcreate2(f,
                                   "modules/toy/changes",
                                   H5T_IEEE_F64LE,
                                   space,
                                   H5P_DEFAULT,
                                   H5P_DEFAULT,
                                   H5P_DEFAULT);
      const double  x       = 2.5;
      EXPECT_GE(
        H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &x), 0);
      H5Dclose(set);
      H5Sclose(space);
    });
    expect_load_refused<2>(file,
                           {"step module 'toy'",
                            "dataset modules/toy/changes holds doubles, "
                            "expected integers"});
  }
}

TEST(CheckpointModuleItems, PreviousFormatIsRefusedByItsVersion)
{
  const ScratchDirectory scratch("checkpoint_modules_version");
  ToyState<2>            toy;
  const std::string      file = write(scratch, toy);
  // what pfem wrote before the modules' state was by name: version 6, the
  // list of the modules' arrays as the text dataset "modules" and the
  // arrays as "module.<module>.<array>"
  edit(file, [](const hid_t f) {
    const hid_t         set       = H5Dopen2(f, "format", H5P_DEFAULT);
    const std::uint64_t format[3] = {6, 2, n_internal_variables};
    EXPECT_GE(
      H5Dwrite(set, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, format),
      0);
    H5Dclose(set);
    EXPECT_GE(H5Ldelete(f, "modules", H5P_DEFAULT), 0);
    const auto put = [f](const char   *name,
                         const hid_t   type,
                         const void   *data,
                         const hsize_t rows) {
      const hsize_t dims[2] = {rows, 1};
      const hid_t   space   = H5Screate_simple(2, dims, nullptr);
      const hid_t   d =
        H5Dcreate2(f, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      EXPECT_GE(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), 0);
      H5Dclose(d);
      H5Sclose(space);
    };
    const std::string list = "toy elapsed 1\nempty\n";
    put("modules", H5T_NATIVE_UINT8, list.data(), list.size());
    const double elapsed = 0.5;
    put("module.toy.elapsed", H5T_NATIVE_DOUBLE, &elapsed, 1);
  });
  expect_load_refused<2>(file,
                         {"checkpoint " + file,
                          "is incompatible: format version 6, this pfem "
                          "reads version " +
                            std::to_string(checkpoint_format_version)});
}

TEST(CheckpointModuleItems, DeclarationMistakesAreLogicErrors)
{
  double          x = 0.;
  CheckpointItems items;
  items.add("x", x);
  EXPECT_THROW(items.add("x", x), std::logic_error);
  EXPECT_THROW(items.add("a.b", x), std::logic_error);
  EXPECT_THROW(items.add("a/b", x), std::logic_error);
  EXPECT_THROW(items.add("", x), std::logic_error);
}
