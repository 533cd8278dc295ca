// The per-particle contact fields travel through a checkpoint: a cloud with
// distinct non-zero contact normal and tangential forces, sliding
// velocities, tractions, sliding distances and contact statuses is written
// and read back bit for bit, in 2D and 3D, into the field objects the
// reading cloud declared before. A checkpoint of the previous format
// (version 1, without these fields) is refused as incompatible, and one
// that lacks a contact dataset as unreadable; a checkpoint with the
// contact fields does not resume a run without them, nor one without them a
// run with them (the fields are declared by the contact room, ParticleFields);
// in every case the cloud read into is left unchanged.
#include <pfem/contact/contact.h>
#include <pfem/io/checkpoint.h>

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include "test_mpi_environment.h"

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <unistd.h>

using namespace pfem;

namespace
{
  /// Particles of the test cloud: a few, so that every field has rows that
  /// differ from each other.
  constexpr unsigned int n_particles = 5;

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

  /// A vector with components that differ per particle, per field and per
  /// direction, none of them zero and none exactly representable in
  /// decimal, so that only a bitwise round trip compares equal.
  template <int dim>
  Tensor<1, dim>
    distinct_vector(const unsigned int p, const unsigned int field)
  {
    Tensor<1, dim> v;
    for (unsigned int d = 0; d < dim; ++d)
      v[d] = (1. + p + 0.1 * field) / 3. * (d % 2 == 0 ? 1. : -1.) +
             0.0137 * (d + 1);
    return v;
  }

  template <int dim>
  ParticleCloud<dim>
    make_cloud()
  {
    ParticleCloud<dim> cloud;
    for (unsigned int p = 0; p < n_particles; ++p)
      {
        Point<dim> x;
        for (unsigned int d = 0; d < dim; ++d)
          x[d] = 0.1 * p + 0.01 * d;
        cloud.add_particle(x, 0, 0, 0.05);
      }
    ContactFields<dim> contact(cloud);
    for (unsigned int p = 0; p < n_particles; ++p)
      {
        contact.normal_force[p]     = distinct_vector<dim>(p, 1);
        contact.tangential_force[p] = distinct_vector<dim>(p, 2);
        contact.sliding_velocity[p] = distinct_vector<dim>(p, 3);
        contact.traction[p]         = distinct_vector<dim>(p, 4);
        contact.sliding_distance[p] = (2. + p) / 7.;
        // open, stick and slip all occur
        contact.status[p] = static_cast<std::uint8_t>(p % 3);
      }
    return cloud;
  }

  template <int dim>
  CheckpointLayout
    make_layout()
  {
    CheckpointLayout layout;
    layout.body_names = {"block"};
    return layout;
  }

  template <int dim>
  RunState<dim>
    make_state()
  {
    RunState<dim> state;
    state.step = 3;
    // the checkpoint stores one row per particle of the previous mesh
    state.previous_topology.particle_in_mesh.assign(n_particles, true);
    return state;
  }

  template <int dim>
  void
    expect_same_contact_fields(const ParticleCloud<dim> &a,
                               const ParticleCloud<dim> &b)
  {
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.fields.has(ContactFields<dim>::status_name),
              b.fields.has(ContactFields<dim>::status_name));
    for (unsigned int p = 0; p < a.size(); ++p)
      EXPECT_EQ(a.id[p], b.id[p]);
    if (!a.fields.has(ContactFields<dim>::status_name))
      return;
    const ContactFieldsView<dim> fa(a), fb(b);
    for (unsigned int p = 0; p < a.size(); ++p)
      {
        for (unsigned int d = 0; d < dim; ++d)
          {
            EXPECT_EQ(fa.normal_force[p][d], fb.normal_force[p][d]);
            EXPECT_EQ(fa.tangential_force[p][d], fb.tangential_force[p][d]);
            EXPECT_EQ(fa.sliding_velocity[p][d], fb.sliding_velocity[p][d]);
            EXPECT_EQ(fa.traction[p][d], fb.traction[p][d]);
          }
        EXPECT_EQ(fa.sliding_distance[p], fb.sliding_distance[p]);
        EXPECT_EQ(fa.status[p], fb.status[p]);
      }
  }

  template <int dim>
  void
    check_round_trip()
  {
    const ScratchDirectory scratch("checkpoint_contact_" + std::to_string(dim) +
                                   "d");
    const auto             layout  = make_layout<dim>();
    const ParticleCloud<dim> cloud = make_cloud<dim>();
    const std::string        file  = write_checkpoint(
      MPI_COMM_WORLD, scratch.path.string(), layout, cloud, make_state<dim>());

    ParticleCloud<dim> read;
    ContactFields<dim> declared(read); // the fields this "run" declares
    RunState<dim>      state;
    read_checkpoint(file, layout, read, state);
    EXPECT_TRUE(read.is_consistent());
    EXPECT_EQ(state.step, 3u);
    expect_same_contact_fields(cloud, read);
    // into the same field objects: what a module took of them before the
    // read (as at initialize) sees the values read
    EXPECT_EQ(&declared.status,
              &read.fields.template get<std::uint8_t>(
                ContactFields<dim>::status_name));
    EXPECT_EQ(declared.sliding_distance.size(), n_particles);
  }

  /// The cloud is untouched by a refused checkpoint.
  template <int dim>
  void
    expect_refused(const std::string &file,
                   const std::string &message,
                   const bool         with_contact = true)
  {
    // one particle more than in the file, so that a replaced cloud shows
    ParticleCloud<dim> before =
      with_contact ? make_cloud<dim>() : ParticleCloud<dim>();
    if (!with_contact)
      for (unsigned int p = 0; p < n_particles; ++p)
        before.add_particle(Point<dim>(), 0, 0, 0.05);
    before.add_particle(Point<dim>(), 0, 0, 0.05);
    ParticleCloud<dim> cloud = before;
    RunState<dim>      state;
    try
      {
        read_checkpoint(file, make_layout<dim>(), cloud, state);
        ADD_FAILURE() << "the checkpoint " << file << " was accepted";
      }
    catch (const std::runtime_error &e)
      {
        EXPECT_NE(std::string(e.what()).find(message), std::string::npos)
          << "got: " << e.what();
      }
    expect_same_contact_fields(before, cloud);
  }
} // namespace

TEST(CheckpointContactFields, RoundTrip2D)
{
  check_round_trip<2>();
}

TEST(CheckpointContactFields, RoundTrip3D)
{
  check_round_trip<3>();
}

TEST(CheckpointContactFields, FormatVersion1IsRefused)
{
  const ScratchDirectory scratch("checkpoint_contact_version");
  const std::string      file = write_checkpoint(MPI_COMM_WORLD,
                                            scratch.path.string(),
                                            make_layout<2>(),
                                            make_cloud<2>(),
                                            make_state<2>());
  {
    // what the previous pfem wrote in its 'format' dataset
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t         set       = H5Dopen2(f, "format", H5P_DEFAULT);
    const std::uint64_t format[3] = {1, 2, n_internal_variables};
    EXPECT_GE(
      H5Dwrite(set, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, format),
      0);
    H5Dclose(set);
    H5Fclose(f);
  }
  expect_refused<2>(file,
                    "is incompatible: format version 1, this pfem reads "
                    "version " +
                      std::to_string(checkpoint_format_version));
}

TEST(CheckpointContactFields, MissingDatasetIsRefused)
{
  const ScratchDirectory scratch("checkpoint_contact_missing");
  const std::string      file = write_checkpoint(MPI_COMM_WORLD,
                                            scratch.path.string(),
                                            make_layout<2>(),
                                            make_cloud<2>(),
                                            make_state<2>());
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    EXPECT_GE(H5Ldelete(f, "field.contact_status", H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  expect_refused<2>(file,
                    "is unreadable: dataset field.contact_status is missing");
}

TEST(CheckpointContactFields, RunWithoutContactIsRefused)
{
  const ScratchDirectory scratch("checkpoint_contact_without");
  const std::string      file = write_checkpoint(MPI_COMM_WORLD,
                                            scratch.path.string(),
                                            make_layout<2>(),
                                            make_cloud<2>(),
                                            make_state<2>());
  expect_refused<2>(file,
                    "is incompatible: it carries the particle field "
                    "'contact_normal_force', which no room or step module "
                    "of this input declares",
                    false);
}

TEST(CheckpointContactFields, CheckpointWithoutContactIsRefused)
{
  const ScratchDirectory scratch("checkpoint_contact_lacking");
  ParticleCloud<2>       cloud;
  for (unsigned int p = 0; p < n_particles; ++p)
    cloud.add_particle(Point<2>(0.1 * p, 0.), 0, 0, 0.05);
  const std::string file = write_checkpoint(MPI_COMM_WORLD,
                                            scratch.path.string(),
                                            make_layout<2>(),
                                            cloud,
                                            make_state<2>());
  expect_refused<2>(file,
                    "is incompatible: it has no particle field "
                    "'contact_normal_force' (declared by contact): it was "
                    "written by a run without contact");
}

TEST(CheckpointModules, ModuleGroupsRoundTripAndMustMatch)
{
  const ScratchDirectory             scratch("checkpoint_modules");
  RunState<2>                        state  = make_state<2>();
  std::vector<double>                values = {1. / 3., -2. / 7.};
  std::vector<std::array<double, 3>> table  = {{{1., 2., 3.}}, {{4., 5., 6.}}};
  CheckpointGroup                    energy("energy");
  {
    CheckpointItems items;
    items.add("values", values);
    items.add("table", table);
    items.save(energy);
  }
  state.modules           = {{"energy", energy},
                             {"monitors", CheckpointGroup("monitors")}};
  ParticleCloud<2>  cloud = make_cloud<2>();
  const std::string file  = write_checkpoint(
    MPI_COMM_WORLD, scratch.path.string(), make_layout<2>(), cloud, state);

  // the same modules: the groups come back bit for bit
  {
    ParticleCloud<2> read;
    ContactFields<2> declared(read);
    RunState<2>      back;
    back.modules = {{"energy", {}}, {"monitors", {}}};
    read_checkpoint(file, make_layout<2>(), read, back);
    ASSERT_EQ(back.modules.size(), 2u);
    EXPECT_EQ(back.modules[0].second.get("values").values,
              (std::vector<double>{1. / 3., -2. / 7.}));
    EXPECT_EQ(back.modules[0].second.get("table").columns, 3u);
    EXPECT_EQ(back.modules[0].second.get("table").values[5], 6.);
    EXPECT_TRUE(back.modules[1].second.datasets().empty());
  }
  // a run without the module 'monitors' is refused, with the module named
  for (const auto &modules :
       {std::vector<std::string>{"energy"},
        std::vector<std::string>{"energy", "monitors", "damage"}})
    {
      ParticleCloud<2> read;
      ContactFields<2> declared(read);
      RunState<2>      back;
      for (const auto &m : modules)
        back.modules.emplace_back(m, CheckpointGroup());
      try
        {
          read_checkpoint(file, make_layout<2>(), read, back);
          ADD_FAILURE() << "a run with other modules resumed";
        }
      catch (const std::runtime_error &e)
        {
          const std::string what = e.what();
          EXPECT_NE(what.find("is incompatible"), std::string::npos) << what;
          EXPECT_NE(what.find(modules.size() == 1 ? "'monitors'" : "damage"),
                    std::string::npos)
            << what;
        }
      EXPECT_EQ(read.size(), 0u);
    }
}
