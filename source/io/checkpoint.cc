// What goes where in a checkpoint file (doc/checkpoint.md), written and
// read one part at a time: the format and the loop's state, the step
// modules' groups, the cloud and its declared fields, the previous mesh,
// the plain FEM state. The HDF5 and the files on disk are in
// checkpoint_hdf5.cc, checkpoint_modules.cc and checkpoint_files.cc.
#include <pfem/io/checkpoint.h>
#include <pfem/io/collective.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/mpi.templates.h>

#include "checkpoint_internal.h"

#include <hdf5.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace pfem
{
  namespace
  {
    using namespace checkpoint_internal;

    template <int dim>
    std::string
      describe(const CheckpointLayout &layout)
    {
      std::ostringstream s;
      s << "dimension " << dim << ", " << layout.body_names.size() << " bod"
        << (layout.body_names.size() == 1 ? "y" : "ies") << " (";
      for (std::size_t b = 0; b < layout.body_names.size(); ++b)
        s << (b ? ", " : "") << "'" << layout.body_names[b] << "'";
      s << "), " << layout.n_conditions << " boundary condition"
        << (layout.n_conditions == 1 ? "" : "s")
        << ", Remesh = " << (layout.remesh ? "true" : "false");
      return s.str();
    }

    // The order of the scalars in run.doubles and run.integers.
    enum RunDouble
    {
      d_time,
      d_dt,
      d_next_output_time,
      n_run_doubles
    };
    enum RunInteger
    {
      i_step,
      i_step_cuts,
      i_total_newton_iterations,
      i_vtu_counter,
      i_next_particle_id,
      n_run_integers
    };

    /// The values of one integration-point state of plain FEM
    /// (fem.state_cache): stress, F, internal variables.
    template <int dim>
    constexpr unsigned int                                     n_state_values =
      SymmetricTensor<2, dim>::n_independent_components + dim *dim +
      n_internal_variables;

    // ---- writing

    /// A one-column dataset of values stored as the integer type T (the
    /// checkpoint's width for them, whatever the container holds).
    template <typename T, typename V>
    void
      put_column(const hid_t f, const std::string &name, const V &values)
    {
      put(f, name, std::vector<T>(values.begin(), values.end()), 1);
    }

    /// format, layout, inputs, the loop's state (run.*) and the PVD
    /// records (output.*).
    template <int dim>
    void
      put_run(const hid_t               f,
              const CheckpointLayout   &layout,
              const ParticleCloud<dim> &cloud,
              const RunState<dim>      &state)
    {
      put<std::uint64_t>(f,
                         "format",
                         {std::uint64_t(checkpoint_format_version),
                          std::uint64_t(dim),
                          std::uint64_t(n_internal_variables)},
                         3);
      put(f, "layout", to_bytes(describe<dim>(layout)), 1);
      put(f, "inputs", to_bytes(layout.inputs), 1);

      std::vector<double> doubles(n_run_doubles);
      doubles[d_time]             = state.time;
      doubles[d_dt]               = state.dt;
      doubles[d_next_output_time] = state.next_output_time;
      put(f, "run.doubles", doubles, n_run_doubles);
      std::vector<std::uint64_t> integers(n_run_integers);
      integers[i_step]                    = state.step;
      integers[i_step_cuts]               = state.step_cuts;
      integers[i_total_newton_iterations] = state.total_newton_iterations;
      integers[i_vtu_counter]             = state.vtu_counter;
      integers[i_next_particle_id]        = cloud.next_particle_id();
      put(f, "run.integers", integers, n_run_integers);
      put(f, "run.damage_memory", state.damage_memory, dim + 3);
      put(f, "run.contact_rest_distances", state.contact_rest_distances, 3);
    }

    template <int dim>
    void
      put_output(const hid_t f, const RunState<dim> &state)
    {
      std::vector<double> pvd_times;
      std::string         pvd_files;
      for (const auto &r : state.vtu_records)
        {
          pvd_times.push_back(r.first);
          pvd_files += r.second + '\n';
        }
      put(f, "output.pvd_times", pvd_times, 1);
      put(f, "output.pvd_files", to_bytes(pvd_files), 1);
    }

    /// Every per-particle field: the kinematic core (cloud.*) and the
    /// declared fields (field.<name>, listed in "fields").
    template <int dim>
    void
      put_cloud(const hid_t f, const ParticleCloud<dim> &cloud)
    {
      put_field(f, "cloud.position", cloud.position);
      put_field(f, "cloud.displacement", cloud.displacement);
      put_field(f, "cloud.velocity", cloud.velocity);
      put_field(f, "cloud.acceleration", cloud.acceleration);
      put_field(f, "cloud.initial_position", cloud.initial_position);
      put_field(f, "cloud.stress", cloud.stress);
      put_field(f, "cloud.strain", cloud.strain);
      put_field(f, "cloud.deformation_gradient", cloud.deformation_gradient);
      put_field(f, "cloud.internal", cloud.internal);
      put_column<std::uint32_t>(f, "cloud.body", cloud.body);
      put_column<std::uint32_t>(f, "cloud.material", cloud.material);
      put(f, "cloud.boundary_mask", cloud.boundary_mask, 1);
      put(f, "cloud.id", cloud.id, 1);
      put(f, "cloud.alpha_size", cloud.alpha_size, 1);
      put_field(f, "cloud.normal", cloud.normal);
      put(f, "cloud.flags", cloud.flags, 1);
      // the declared fields (ParticleFields), as doubles (exact for the
      // integer ones), and their list
      std::string field_list;
      for (unsigned int i = 0; i < cloud.fields.size(); ++i)
        {
          const ParticleFieldBase &field = cloud.fields[i];
          if (!field.description.checkpoint)
            continue;
          const unsigned int  c = field.n_components();
          std::vector<double> flat(field.size() * c);
          for (std::size_t p = 0; p < field.size(); ++p)
            for (unsigned int k = 0; k < c; ++k)
              flat[p * c + k] = field.component(p, k);
          put(f, "field." + field.description.name, flat, c);
          field_list += field.description.name + '\n';
        }
      put(f, "fields", to_bytes(field_list), 1);
    }

    /// The previous mesh (topology.*).
    template <int dim>
    void
      put_topology(const hid_t f, const MeshTopology<dim> &t)
    {
      put(f, "topology.cells", flatten_cells(t.cells), dim + 1);
      put_column<std::uint32_t>(f, "topology.cell_body", t.cell_body);
      put(f,
          "topology.interface_cells",
          flatten_cells(t.interface_cells),
          dim + 1);
      put(f, "topology.boundary_faces", flatten_cells(t.boundary_faces), dim);
      put_column<std::uint32_t>(f,
                                "topology.boundary_face_cell",
                                t.boundary_face_cell);
      put_column<std::uint8_t>(f,
                               "topology.particle_in_mesh",
                               t.particle_in_mesh);
      std::vector<std::uint64_t> ids;
      ids.reserve(t.tessellation.size() * (dim + 1));
      for (const auto &cell : t.tessellation)
        ids.insert(ids.end(), cell.begin(), cell.end());
      put(f, "topology.tessellation", ids, dim + 1);
      put_column<std::uint32_t>(f,
                                "topology.tessellation_body",
                                t.tessellation_body);
      put<std::uint32_t>(
        f,
        "topology.statistics",
        {t.n_delaunay_cells, t.n_removed_alpha, t.n_removed_box2, t.n_slivers},
        4);
    }

    /// Plain FEM (Remesh = false): fem.*.
    template <int dim>
    void
      put_fem(const hid_t f, const RunState<dim> &state)
    {
      put(f, "fem.initial_cells", flatten_cells(state.initial_cells), dim + 1);
      std::vector<double> states;
      states.reserve(state.fem_state_cache.size() * n_state_values<dim>);
      for (const auto &s : state.fem_state_cache)
        {
          flatten(s.stress, states);
          flatten(s.deformation_gradient, states);
          flatten(s.internal, states);
        }
      put(f, "fem.state_cache", states, n_state_values<dim>);
    }

    template <int dim>
    std::vector<char>
      checkpoint_image(const std::string        &filename,
                       const CheckpointLayout   &layout,
                       const ParticleCloud<dim> &cloud,
                       const RunState<dim>      &state)
    {
      return file_image(filename, [&](const hid_t f) {
        put_run(f, layout, cloud, state);
        put_modules(f, state.modules);
        put_output(f, state);
        put_cloud(f, cloud);
        put_topology(f, state.previous_topology);
        put_fem(f, state);
      });
    }

    // ---- reading: each part throws std::invalid_argument when the file
    // is of another model (incompatible), std::runtime_error when it is
    // broken (unreadable)

    /// The format version, the dimension, the internal variables and the
    /// layout must be this run's.
    template <int dim>
    void
      check_format(const hid_t f, const CheckpointLayout &layout)
    {
      const auto format = get_rows<std::uint64_t>(f, "format", 3, 1);
      if (format[0] != std::uint64_t(checkpoint_format_version))
        throw std::invalid_argument(
          "format version " + std::to_string(format[0]) + ", this pfem " +
          "reads version " + std::to_string(checkpoint_format_version));
      if (format[1] != std::uint64_t(dim))
        throw std::invalid_argument(
          "it was written by a " + std::to_string(format[1]) +
          "D run, the input is " + std::to_string(dim) + "D");
      if (format[2] != std::uint64_t(n_internal_variables))
        throw std::invalid_argument(
          "it has " + std::to_string(format[2]) +
          " internal variables per particle, this pfem " +
          std::to_string(n_internal_variables));
      const std::string written = from_bytes(get<std::uint8_t>(f, "layout", 1));
      if (written != describe<dim>(layout))
        throw std::invalid_argument("it was written for " + written +
                                    "; the input describes " +
                                    describe<dim>(layout));
    }

    /// inputs, run.* and output.*; returns the next particle id.
    template <int dim>
    std::uint64_t
      get_run(const hid_t f, RunState<dim> &state)
    {
      state.inputs       = from_bytes(get<std::uint8_t>(f, "inputs", 1));
      const auto doubles = get_rows<double>(f, "run.doubles", n_run_doubles, 1);
      const auto integers =
        get_rows<std::uint64_t>(f, "run.integers", n_run_integers, 1);
      state.time                    = doubles[d_time];
      state.dt                      = doubles[d_dt];
      state.next_output_time        = doubles[d_next_output_time];
      state.step                    = integers[i_step];
      state.step_cuts               = integers[i_step_cuts];
      state.total_newton_iterations = integers[i_total_newton_iterations];
      state.vtu_counter             = integers[i_vtu_counter];
      state.damage_memory = get<double>(f, "run.damage_memory", dim + 3);
      // absent from the checkpoints of versions before it: no rest distance
      if (H5Lexists(f, "run.contact_rest_distances", H5P_DEFAULT) > 0)
        state.contact_rest_distances =
          get<double>(f, "run.contact_rest_distances", 3);

      const auto         pvd_times = get<double>(f, "output.pvd_times", 1);
      std::istringstream pvd_files(
        from_bytes(get<std::uint8_t>(f, "output.pvd_files", 1)));
      for (const double t : pvd_times)
        {
          std::string file_name;
          if (!std::getline(pvd_files, file_name))
            throw std::runtime_error("the PVD records are incomplete");
          state.vtu_records.emplace_back(t, file_name);
        }
      return integers[i_next_particle_id];
    }

    /// The kinematic core (cloud.*); its size is that of the positions.
    template <int dim>
    void
      get_cloud(const hid_t             f,
                const CheckpointLayout &layout,
                const std::uint64_t     next_id,
                ParticleCloud<dim>     &cloud)
    {
      cloud.position =
        get_field<Point<dim>>(f,
                              "cloud.position",
                              get<double>(f, "cloud.position", dim).size() /
                                dim);
      const std::size_t n = cloud.position.size();
      cloud.displacement =
        get_field<Tensor<1, dim>>(f, "cloud.displacement", n);
      cloud.velocity = get_field<Tensor<1, dim>>(f, "cloud.velocity", n);
      cloud.acceleration =
        get_field<Tensor<1, dim>>(f, "cloud.acceleration", n);
      cloud.initial_position =
        get_field<Point<dim>>(f, "cloud.initial_position", n);
      cloud.stress = get_field<SymmetricTensor<2, dim>>(f, "cloud.stress", n);
      cloud.strain = get_field<SymmetricTensor<2, dim>>(f, "cloud.strain", n);
      cloud.deformation_gradient =
        get_field<Tensor<2, dim>>(f, "cloud.deformation_gradient", n);
      cloud.internal =
        get_field<typename ParticleCloud<dim>::InternalVariables>(
          f, "cloud.internal", n);
      const auto body = get_rows<std::uint32_t>(f, "cloud.body", 1, n);
      for (const auto b : body)
        if (b >= layout.body_names.size())
          throw std::runtime_error("a particle belongs to no body");
      cloud.body.assign(body.begin(), body.end());
      const auto material = get_rows<std::uint32_t>(f, "cloud.material", 1, n);
      cloud.material.assign(material.begin(), material.end());
      cloud.boundary_mask =
        get_rows<std::uint32_t>(f, "cloud.boundary_mask", 1, n);
      cloud.id         = get_rows<std::uint64_t>(f, "cloud.id", 1, n);
      cloud.alpha_size = get_rows<double>(f, "cloud.alpha_size", 1, n);
      cloud.normal     = get_field<Tensor<1, dim>>(f, "cloud.normal", n);
      cloud.flags      = get_rows<std::uint8_t>(f, "cloud.flags", 1, n);
      for (const auto id : cloud.id)
        if (id >= next_id)
          throw std::runtime_error("a particle id exceeds the id counter");
      cloud.set_next_particle_id(next_id);
    }

    /// The values of the fields this run declares (in their order): those
    /// that are checkpointed must be the file's ("fields", field.<name>),
    /// the others are zero.
    std::vector<std::vector<double>>
      get_fields(const hid_t           f,
                 const ParticleFields &declared,
                 const std::size_t     n)
    {
      std::istringstream lines(from_bytes(get<std::uint8_t>(f, "fields", 1)));
      std::vector<std::string> written;
      for (std::string name; std::getline(lines, name);)
        written.push_back(name);
      for (const auto &name : written)
        {
          const ParticleFieldBase *field = declared.find(name);
          if (field == nullptr || !field->description.checkpoint)
            throw std::invalid_argument(
              "it carries the particle field '" + name +
              "', which no room or step module of this input declares");
        }
      std::vector<std::vector<double>> values;
      for (unsigned int i = 0; i < declared.size(); ++i)
        {
          const ParticleFieldBase &field = declared[i];
          const std::string       &name  = field.description.name;
          if (!field.description.checkpoint)
            {
              values.emplace_back(n * field.n_components(), 0.);
              continue;
            }
          if (std::find(written.begin(), written.end(), name) == written.end())
            throw std::invalid_argument(
              "it has no particle field '" + name + "' (declared by " +
              field.description.owner + "): it was written by a run without " +
              field.description.owner);
          values.push_back(
            get_rows<double>(f, "field." + name, field.n_components(), n));
        }
      return values;
    }

    /// The previous mesh of a cloud of n particles (topology.*).
    template <int dim>
    void
      get_topology(const hid_t f, const std::size_t n, MeshTopology<dim> &t)
    {
      t.cells = get_cells<dim + 1>(f, "topology.cells", n);
      const auto cell_body =
        get_rows<std::uint32_t>(f, "topology.cell_body", 1, t.cells.size());
      t.cell_body.assign(cell_body.begin(), cell_body.end());
      t.interface_cells = get_cells<dim + 1>(f, "topology.interface_cells", n);
      t.boundary_faces  = get_cells<dim>(f, "topology.boundary_faces", n);
      const auto face_cell = get_rows<std::uint32_t>(
        f, "topology.boundary_face_cell", 1, t.boundary_faces.size());
      t.boundary_face_cell.assign(face_cell.begin(), face_cell.end());
      const auto in_mesh =
        get_rows<std::uint8_t>(f, "topology.particle_in_mesh", 1, n);
      t.particle_in_mesh.assign(in_mesh.begin(), in_mesh.end());
      const auto ids = get<std::uint64_t>(f, "topology.tessellation", dim + 1);
      t.tessellation.resize(ids.size() / (dim + 1));
      for (std::size_t c = 0; c < t.tessellation.size(); ++c)
        for (unsigned int k = 0; k <= dim; ++k)
          t.tessellation[c][k] = ids[c * (dim + 1) + k];
      const auto body = get_rows<std::uint32_t>(f,
                                                "topology.tessellation_body",
                                                1,
                                                t.tessellation.size());
      t.tessellation_body.assign(body.begin(), body.end());
      const auto statistics =
        get_rows<std::uint32_t>(f, "topology.statistics", 4, 1);
      t.n_delaunay_cells = statistics[0];
      t.n_removed_alpha  = statistics[1];
      t.n_removed_box2   = statistics[2];
      t.n_slivers        = statistics[3];
    }

    /// Plain FEM of a cloud of n particles (fem.*).
    template <int dim>
    void
      get_fem(const hid_t f, const std::size_t n, RunState<dim> &state)
    {
      constexpr unsigned int n_sym =
        SymmetricTensor<2, dim>::n_independent_components;
      constexpr unsigned int n_state = n_state_values<dim>;
      state.initial_cells = get_cells<dim + 1>(f, "fem.initial_cells", n);
      const auto states   = get<double>(f, "fem.state_cache", n_state);
      state.fem_state_cache.resize(states.size() / n_state);
      for (std::size_t c = 0; c < state.fem_state_cache.size(); ++c)
        {
          const double *x = &states[c * n_state];
          auto         &s = state.fem_state_cache[c];
          unflatten(x, s.stress);
          unflatten(x + n_sym, s.deformation_gradient);
          unflatten(x + n_sym + dim * dim, s.internal);
        }
    }
  } // namespace

  template <int dim>
  std::string
    write_checkpoint(const MPI_Comm            comm,
                     const std::string        &directory,
                     const CheckpointLayout   &layout,
                     const ParticleCloud<dim> &cloud,
                     const RunState<dim>      &state)
  {
    const std::string name = checkpoint_file(directory, state.step);
    // every rank stops when rank 0 could not write
    run_on_root(comm, [&]() {
      try
        {
          H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
          store_checkpoint(directory, state.step, [&](const std::string &tmp) {
            return checkpoint_image(tmp, layout, cloud, state);
          });
        }
      catch (const std::exception &e)
        {
          throw std::runtime_error("cannot write the checkpoint " + name +
                                   ": " + e.what());
        }
    });
    return name;
  }

  template <int dim>
  void
    read_checkpoint(const std::string      &filename,
                    const CheckpointLayout &layout,
                    ParticleCloud<dim>     &cloud_out,
                    RunState<dim>          &state_out)
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    ParticleCloud<dim>               cloud;
    RunState<dim>                    state;
    std::vector<std::vector<double>> field_values;
    try
      {
        // H5Fopen itself checks the superblock and that the file is as
        // long as its end-of-allocation address: a truncated file fails
        // here.
        Handle file(H5Fopen(filename.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT),
                    H5Fclose);
        if (file.id < 0)
          throw std::runtime_error("not an HDF5 file, or truncated");
        const hid_t f = file.id;
        // first the version: a file of another format is refused by it
        check_format<dim>(f, layout);
        const std::uint64_t      next_id = get_run(f, state);
        std::vector<std::string> run_modules;
        for (const auto &m : state_out.modules)
          run_modules.push_back(m.first);
        state.modules = get_modules(f, run_modules);
        get_cloud(f, layout, next_id, cloud);
        const std::size_t n = cloud.size();
        field_values        = get_fields(f, cloud_out.fields, n);
        get_topology(f, n, state.previous_topology);
        get_fem(f, n, state);
        if (!cloud.is_consistent())
          throw std::runtime_error("the particle fields differ in length");
      }
    catch (const std::invalid_argument &e)
      {
        throw std::runtime_error("checkpoint " + filename +
                                 " is incompatible: " + e.what());
      }
    catch (const std::exception &e)
      {
        throw std::runtime_error("checkpoint " + filename +
                                 " is unreadable: " + e.what());
      }
    // Only now, with everything read and checked, replace the state. The
    // cloud keeps its field objects and only their values change, so that
    // what a room or module holds of them (since initialize) stays valid.
    ParticleFields fields = std::move(cloud_out.fields);
    cloud_out             = std::move(cloud);
    cloud_out.fields      = std::move(fields);
    for (unsigned int i = 0; i < cloud_out.fields.size(); ++i)
      cloud_out.fields[i].assign(field_values[i]);
    state_out = std::move(state);
  }

#define PFEM_INSTANTIATE(d)                                       \
  template std::string write_checkpoint(const MPI_Comm,           \
                                        const std::string &,      \
                                        const CheckpointLayout &, \
                                        const ParticleCloud<d> &, \
                                        const RunState<d> &);     \
  template void        read_checkpoint(const std::string &,       \
                                       const CheckpointLayout &,  \
                                       ParticleCloud<d> &,        \
                                       RunState<d> &);
  PFEM_INSTANTIATE(2)
  PFEM_INSTANTIATE(3)
#undef PFEM_INSTANTIATE
} // namespace pfem
