#include <pfem/io/checkpoint.h>
#include <pfem/io/collective.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/mpi.templates.h>

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace pfem
{
  namespace
  {
    // One HDF5 dataset per field, each a 2D array [rows, columns] of one
    // type, at the root of the file with dotted names ("cloud.position").
    // Every dataset is chunked with the Fletcher-32 checksum filter, so a
    // flipped byte is refused at read time like a truncated file; a chunk
    // holds at most this many rows (a few MB). The metadata is checksummed
    // too (checkpoint_image), so that overwritten bytes anywhere in the file
    // are refused.
    constexpr hsize_t chunk_rows = 65536;

    // The links to the datasets are kept in the root group's object header
    // (checksummed) rather than in a fractal heap, whose unused space is
    // not; above the number of datasets of a checkpoint.
    constexpr unsigned int max_compact_links = 1000;

    /// Closes an HDF5 handle on scope exit (the C API has no RAII).
    struct Handle
    {
      hid_t id;
      herr_t (*close)(hid_t);
      Handle(const hid_t id, herr_t (*close)(hid_t))
          : id(id)
          , close(close)
      {
      }
      ~Handle()
      {
        if (id >= 0)
          close(id);
      }
      Handle(const Handle &) = delete;
      Handle &
        operator=(const Handle &) = delete;
    };

    template <typename T>
    hid_t
      memory_type();
    template <>
    hid_t
      memory_type<double>()
    {
      return H5T_NATIVE_DOUBLE;
    }
    template <>
    hid_t
      memory_type<std::uint64_t>()
    {
      return H5T_NATIVE_UINT64;
    }
    template <>
    hid_t
      memory_type<std::uint32_t>()
    {
      return H5T_NATIVE_UINT32;
    }
    template <>
    hid_t
      memory_type<std::uint8_t>()
    {
      return H5T_NATIVE_UINT8;
    }

    // Files are little-endian whatever the machine, so that a checkpoint
    // moves between machines.
    template <typename T>
    hid_t
      file_type();
    template <>
    hid_t
      file_type<double>()
    {
      return H5T_IEEE_F64LE;
    }
    template <>
    hid_t
      file_type<std::uint64_t>()
    {
      return H5T_STD_U64LE;
    }
    template <>
    hid_t
      file_type<std::uint32_t>()
    {
      return H5T_STD_U32LE;
    }
    template <>
    hid_t
      file_type<std::uint8_t>()
    {
      return H5T_STD_U8LE;
    }

    template <typename T>
    void
      put(const hid_t           file,
          const std::string    &name,
          const std::vector<T> &data,
          const hsize_t         columns)
    {
      if (columns == 0 || data.size() % columns != 0)
        throw std::logic_error("checkpoint dataset " + name +
                               " has a ragged size");
      const hsize_t dims[2] = {data.size() / columns, columns};
      Handle        space(H5Screate_simple(2, dims, nullptr), H5Sclose);
      Handle        dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
      // No modification times: two runs that reach the same state write
      // byte-identical files (the restart test compares them).
      H5Pset_obj_track_times(dcpl.id, false);
      if (dims[0] > 0)
        {
          const hsize_t chunk[2] = {std::min(dims[0], chunk_rows), columns};
          H5Pset_chunk(dcpl.id, 2, chunk);
          H5Pset_fletcher32(dcpl.id);
        }
      Handle set(H5Dcreate2(file,
                            name.c_str(),
                            file_type<T>(),
                            space.id,
                            H5P_DEFAULT,
                            dcpl.id,
                            H5P_DEFAULT),
                 H5Dclose);
      // HDF5 wants a buffer even for zero elements
      const T dummy{};
      if (set.id < 0 || H5Dwrite(set.id,
                                 memory_type<T>(),
                                 H5S_ALL,
                                 H5S_ALL,
                                 H5P_DEFAULT,
                                 data.empty() ? &dummy : data.data()) < 0)
        throw std::runtime_error("cannot write dataset " + name);
    }

    /// Read a dataset with the given number of columns; throws a plain
    /// message that read_checkpoint prefixes with the file name.
    template <typename T>
    std::vector<T>
      get(const hid_t file, const std::string &name, const hsize_t columns)
    {
      if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0)
        throw std::runtime_error("dataset " + name + " is missing");
      Handle set(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
      if (set.id < 0)
        throw std::runtime_error("dataset " + name + " cannot be opened");
      Handle  space(H5Dget_space(set.id), H5Sclose);
      hsize_t dims[2] = {0, 0};
      if (H5Sget_simple_extent_ndims(space.id) != 2 ||
          H5Sget_simple_extent_dims(space.id, dims, nullptr) != 2 ||
          dims[1] != columns)
        throw std::runtime_error("dataset " + name + " has the wrong shape");
      std::vector<T> data(dims[0] * dims[1]);
      if (!data.empty() && H5Dread(set.id,
                                   memory_type<T>(),
                                   H5S_ALL,
                                   H5S_ALL,
                                   H5P_DEFAULT,
                                   data.data()) < 0)
        throw std::runtime_error("dataset " + name +
                                 " is corrupt (read or checksum error)");
      return data;
    }

    template <typename T>
    std::vector<T>
      get_rows(const hid_t        file,
               const std::string &name,
               const hsize_t      columns,
               const std::size_t  rows)
    {
      std::vector<T> data = get<T>(file, name, columns);
      if (data.size() != rows * columns)
        throw std::runtime_error("dataset " + name + " has " +
                                 std::to_string(data.size() / columns) +
                                 " rows, expected " + std::to_string(rows));
      return data;
    }

    // ---- flattening of the tensor fields ----
    template <int dim>
    void
      flatten(const Tensor<1, dim> &t, std::vector<double> &out)
    {
      for (unsigned int d = 0; d < dim; ++d)
        out.push_back(t[d]);
    }
    template <int dim>
    void
      flatten(const Tensor<2, dim> &t, std::vector<double> &out)
    {
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          out.push_back(t[i][j]);
    }
    template <int dim>
    void
      flatten(const SymmetricTensor<2, dim> &t, std::vector<double> &out)
    {
      for (unsigned int k = 0;
           k < SymmetricTensor<2, dim>::n_independent_components;
           ++k)
        out.push_back(t.access_raw_entry(k));
    }
    void
      flatten(const std::array<double, n_internal_variables> &t,
              std::vector<double>                            &out)
    {
      out.insert(out.end(), t.begin(), t.end());
    }

    template <int dim>
    void
      unflatten(const double *x, Tensor<1, dim> &t)
    {
      for (unsigned int d = 0; d < dim; ++d)
        t[d] = x[d];
    }
    template <int dim>
    void
      unflatten(const double *x, Point<dim> &t)
    {
      for (unsigned int d = 0; d < dim; ++d)
        t[d] = x[d];
    }
    template <int dim>
    void
      unflatten(const double *x, Tensor<2, dim> &t)
    {
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          t[i][j] = x[i * dim + j];
    }
    template <int dim>
    void
      unflatten(const double *x, SymmetricTensor<2, dim> &t)
    {
      for (unsigned int k = 0;
           k < SymmetricTensor<2, dim>::n_independent_components;
           ++k)
        t.access_raw_entry(k) = x[k];
    }
    void
      unflatten(const double *x, std::array<double, n_internal_variables> &t)
    {
      std::copy(x, x + n_internal_variables, t.begin());
    }

    template <typename T>
    constexpr unsigned int
      n_components()
    {
      if constexpr (std::is_same_v<T, std::array<double, n_internal_variables>>)
        return n_internal_variables;
      else if constexpr (T::rank == 1)
        return T::dimension;
      else if constexpr (std::is_same_v<T, SymmetricTensor<2, T::dimension>>)
        return SymmetricTensor<2, T::dimension>::n_independent_components;
      else
        return T::dimension * T::dimension;
    }

    template <typename T>
    void
      put_field(const hid_t           file,
                const std::string    &name,
                const std::vector<T> &field)
    {
      std::vector<double> flat;
      flat.reserve(field.size() * n_components<T>());
      for (const T &t : field)
        flatten(t, flat);
      put(file, name, flat, n_components<T>());
    }

    template <typename T>
    std::vector<T>
      get_field(const hid_t file, const std::string &name, const std::size_t n)
    {
      constexpr unsigned int    c    = n_components<T>();
      const std::vector<double> flat = get_rows<double>(file, name, c, n);
      std::vector<T>            field(n);
      for (std::size_t i = 0; i < n; ++i)
        unflatten(&flat[i * c], field[i]);
      return field;
    }

    template <std::size_t k>
    std::vector<std::uint32_t>
      flatten_cells(const std::vector<std::array<unsigned int, k>> &cells)
    {
      std::vector<std::uint32_t> flat;
      flat.reserve(cells.size() * k);
      for (const auto &c : cells)
        flat.insert(flat.end(), c.begin(), c.end());
      return flat;
    }

    /// Cells whose vertices must be particle indices < n_particles.
    template <std::size_t k>
    std::vector<std::array<unsigned int, k>>
      get_cells(const hid_t        file,
                const std::string &name,
                const std::size_t  n_particles)
    {
      const auto flat = get<std::uint32_t>(file, name, k);
      std::vector<std::array<unsigned int, k>> cells(flat.size() / k);
      for (std::size_t c = 0; c < cells.size(); ++c)
        for (std::size_t v = 0; v < k; ++v)
          {
            if (flat[c * k + v] >= n_particles)
              throw std::runtime_error("dataset " + name +
                                       " names a particle that does not "
                                       "exist");
            cells[c][v] = flat[c * k + v];
          }
      return cells;
    }

    std::vector<std::uint8_t>
      to_bytes(const std::string &s)
    {
      return std::vector<std::uint8_t>(s.begin(), s.end());
    }

    std::string
      from_bytes(const std::vector<std::uint8_t> &b)
    {
      return std::string(b.begin(), b.end());
    }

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

    /// Step number of a checkpoint file name, or -1.
    long long
      checkpoint_step(const std::string &filename)
    {
      static const std::regex pattern("^checkpoint-([0-9]+)\\.h5$");
      std::smatch             match;
      if (!std::regex_match(filename, match, pattern))
        return -1;
      if (match[1].length() > 18)
        throw std::runtime_error("the checkpoint file name '" + filename +
                                 "' has a step number beyond 18 digits "
                                 "(not written by pfem); rename or remove "
                                 "it");
      return std::stoll(match[1]);
    }

    /// step -> path of every checkpoint-<step>.h5 in a directory.
    std::map<long long, std::filesystem::path>
      list_checkpoints(const std::string &directory)
    {
      std::map<long long, std::filesystem::path> found;
      std::error_code                            error;
      for (const auto &entry :
           std::filesystem::directory_iterator(directory, error))
        {
          const long long s = checkpoint_step(entry.path().filename().string());
          if (s >= 0 && entry.is_regular_file())
            found[s] = entry.path();
        }
      return found;
    }

    void
      fsync_path(const std::string &path)
    {
      const int fd = ::open(path.c_str(), O_RDONLY);
      if (fd >= 0)
        {
          ::fsync(fd);
          ::close(fd);
        }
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

    /// Keeps the buffer of an in-memory (core driver) HDF5 file when the
    /// file is closed: the callbacks allocate it as HDF5 asks, and the free
    /// at the file's close copies it into `image`.
    struct ImageCapture
    {
      std::map<void *, std::size_t> sizes;
      std::vector<char>             image;
      H5FD_file_image_callbacks_t   callbacks;

      ImageCapture()
      {
        callbacks.image_malloc =
          [](size_t size, H5FD_file_image_op_t, void *udata) -> void * {
          void *p = std::malloc(size);
          if (p)
            static_cast<ImageCapture *>(udata)->sizes[p] = size;
          return p;
        };
        callbacks.image_memcpy = [](void       *dest,
                                    const void *src,
                                    size_t      size,
                                    H5FD_file_image_op_t,
                                    void *) -> void * {
          return std::memcpy(dest, src, size);
        };
        callbacks.image_realloc = [](void  *ptr,
                                     size_t size,
                                     H5FD_file_image_op_t,
                                     void *udata) -> void * {
          auto      &sizes = static_cast<ImageCapture *>(udata)->sizes;
          const auto it    = sizes.find(ptr);
          const auto old   = it != sizes.end() ? it->second : std::size_t(0);
          if (it != sizes.end())
            sizes.erase(it);
          void *p = std::realloc(ptr, size);
          if (p)
            sizes[p] = size;
          else if (ptr != nullptr)
            sizes[ptr] = old; // realloc failed: the old buffer stays
          return p;
        };
        callbacks.image_free =
          [](void *ptr, H5FD_file_image_op_t op, void *udata) -> herr_t {
          auto      *capture = static_cast<ImageCapture *>(udata);
          const auto it      = capture->sizes.find(ptr);
          if (op == H5FD_FILE_IMAGE_OP_FILE_CLOSE && it != capture->sizes.end())
            capture->image.assign(static_cast<char *>(ptr),
                                  static_cast<char *>(ptr) + it->second);
          if (it != capture->sizes.end())
            capture->sizes.erase(it);
          std::free(ptr);
          return 0;
        };
        callbacks.udata_copy = [](void *udata) -> void * { return udata; };
        callbacks.udata_free = [](void *) -> herr_t { return 0; };
        callbacks.udata      = this;
      }
      ImageCapture(const ImageCapture &) = delete;
      ImageCapture &
        operator=(const ImageCapture &) = delete;
    };

    template <int dim>
    std::vector<char>
      checkpoint_image(const std::string        &filename,
                       const CheckpointLayout   &layout,
                       const ParticleCloud<dim> &cloud,
                       const RunState<dim>      &state)
    {
      Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
      H5Pset_obj_track_times(fcpl.id, false);
      H5Pset_link_phase_change(fcpl.id,
                               max_compact_links,
                               max_compact_links - 1);
      // The HDF5 1.10 file format checksums all metadata (superblock,
      // object headers) and stores a one-chunk dataset without a B-tree.
      // The default, oldest format has unchecksummed object headers and
      // B-tree nodes with unused space, in which overwritten bytes went
      // unnoticed. No metadata aggregation either: its blocks' slack is
      // never read, so it could not be checked.
      Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
      H5Pset_libver_bounds(fapl.id, H5F_LIBVER_V110, H5F_LIBVER_V110);
      H5Pset_meta_block_size(fapl.id, 0);
      H5Pset_small_data_block_size(fapl.id, 0);
      // The file is built in memory (the core driver, no backing store)
      // and written by write_bytes: an HDF5 file that fails to flush to a
      // full disk cannot be closed, and HDF5 then crashes at MPI_Finalize
      // trying again.
      H5Pset_fapl_core(fapl.id, 1 << 20, false);
      ImageCapture captured;
      H5Pset_file_image_callbacks(fapl.id, &captured.callbacks);
      Handle file(H5Fcreate(filename.c_str(), H5F_ACC_TRUNC, fcpl.id, fapl.id),
                  H5Fclose);
      if (file.id < 0)
        throw std::runtime_error("cannot create " + filename);
      const hid_t f = file.id;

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

      // each step module's own group, and the list of them ("<module>
      // <array> <columns>" per line; a module without state has a line of
      // its name alone)
      std::string module_list;
      for (const auto &[module, group] : state.modules)
        {
          if (group.all().empty())
            module_list += module + '\n';
          for (const auto &[name, array] : group.all())
            {
              put(f,
                  "module." + module + "." + name,
                  array.values,
                  array.columns);
              module_list += module + ' ' + name + ' ' +
                             std::to_string(array.columns) + '\n';
            }
        }
      put(f, "modules", to_bytes(module_list), 1);

      std::vector<double> pvd_times;
      std::string         pvd_files;
      for (const auto &r : state.vtu_records)
        {
          pvd_times.push_back(r.first);
          pvd_files += r.second + '\n';
        }
      put(f, "output.pvd_times", pvd_times, 1);
      put(f, "output.pvd_files", to_bytes(pvd_files), 1);

      // the cloud: every per-particle field
      put_field(f, "cloud.position", cloud.position);
      put_field(f, "cloud.displacement", cloud.displacement);
      put_field(f, "cloud.velocity", cloud.velocity);
      put_field(f, "cloud.acceleration", cloud.acceleration);
      put_field(f, "cloud.initial_position", cloud.initial_position);
      put_field(f, "cloud.stress", cloud.stress);
      put_field(f, "cloud.strain", cloud.strain);
      put_field(f, "cloud.deformation_gradient", cloud.deformation_gradient);
      put_field(f, "cloud.internal", cloud.internal);
      put(f,
          "cloud.body",
          std::vector<std::uint32_t>(cloud.body.begin(), cloud.body.end()),
          1);
      put(f,
          "cloud.material",
          std::vector<std::uint32_t>(cloud.material.begin(),
                                     cloud.material.end()),
          1);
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

      // the previous mesh
      const MeshTopology<dim> &t = state.previous_topology;
      put(f, "topology.cells", flatten_cells(t.cells), dim + 1);
      put(f,
          "topology.cell_body",
          std::vector<std::uint32_t>(t.cell_body.begin(), t.cell_body.end()),
          1);
      put(f,
          "topology.interface_cells",
          flatten_cells(t.interface_cells),
          dim + 1);
      put(f, "topology.boundary_faces", flatten_cells(t.boundary_faces), dim);
      put(f,
          "topology.boundary_face_cell",
          std::vector<std::uint32_t>(t.boundary_face_cell.begin(),
                                     t.boundary_face_cell.end()),
          1);
      put(f,
          "topology.particle_in_mesh",
          std::vector<std::uint8_t>(t.particle_in_mesh.begin(),
                                    t.particle_in_mesh.end()),
          1);
      {
        std::vector<std::uint64_t> ids;
        ids.reserve(t.tessellation.size() * (dim + 1));
        for (const auto &cell : t.tessellation)
          ids.insert(ids.end(), cell.begin(), cell.end());
        put(f, "topology.tessellation", ids, dim + 1);
        put(f,
            "topology.tessellation_body",
            std::vector<std::uint32_t>(t.tessellation_body.begin(),
                                       t.tessellation_body.end()),
            1);
      }
      put<std::uint32_t>(
        f,
        "topology.statistics",
        {t.n_delaunay_cells, t.n_removed_alpha, t.n_removed_box2, t.n_slivers},
        4);

      // plain FEM (Remesh = false)
      put(f, "fem.initial_cells", flatten_cells(state.initial_cells), dim + 1);
      constexpr unsigned int n_state =
        SymmetricTensor<2, dim>::n_independent_components + dim * dim +
        n_internal_variables;
      std::vector<double> states;
      states.reserve(state.fem_state_cache.size() * n_state);
      for (const auto &s : state.fem_state_cache)
        {
          flatten(s.stress, states);
          flatten(s.deformation_gradient, states);
          flatten(s.internal, states);
        }
      put(f, "fem.state_cache", states, n_state);

      if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0)
        throw std::runtime_error("cannot flush " + filename);
      // the closed file's bytes (status flags cleared, checksummed) reach
      // `captured` as the core driver frees its buffer
      if (H5Fclose(file.id) < 0)
        throw std::runtime_error("cannot close " + filename);
      file.id                 = -1;
      std::vector<char> image = std::move(captured.image);
      // the file ends at the superblock's end-of-file address (format
      // versions 2 and 3: 8 bytes at offset 28; the buffer is longer)
      if (image.size() < 36 || image[8] < 2)
        throw std::runtime_error("cannot build the image of " + filename);
      std::uint64_t end = 0;
      for (int k = 7; k >= 0; --k)
        end = (end << 8) | static_cast<unsigned char>(image[28 + k]);
      if (end > image.size())
        throw std::runtime_error("cannot build the image of " + filename);
      image.resize(end);
      return image;
    }

    /// Writes `bytes` to `filename` (created or truncated) and syncs it to
    /// disk; throws with the system's reason (e.g. "No space left on
    /// device") and removes the partial file when any call fails.
    void
      write_bytes(const std::string &filename, const std::vector<char> &bytes)
    {
      const int fd =
        ::open(filename.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0)
        throw std::runtime_error("cannot create " + filename + ": " +
                                 std::strerror(errno));
      std::size_t done = 0;
      while (done < bytes.size())
        {
          const ssize_t n =
            ::write(fd, bytes.data() + done, bytes.size() - done);
          if (n < 0 && errno == EINTR)
            continue;
          if (n <= 0)
            {
              const std::string why = std::strerror(errno);
              ::close(fd);
              ::unlink(filename.c_str());
              throw std::runtime_error("cannot write " + filename + ": " + why);
            }
          done += n;
        }
      if (::fsync(fd) != 0 || ::close(fd) != 0)
        {
          const std::string why = std::strerror(errno);
          ::unlink(filename.c_str());
          throw std::runtime_error("cannot write " + filename + ": " + why);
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
    const std::string tmp = directory + "/checkpoint.tmp.h5";
    const std::string name =
      directory + "/checkpoint-" + std::to_string(state.step) + ".h5";
    // every rank stops when rank 0 could not write
    run_on_root(comm, [&]() {
      try
        {
          H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
          // on disk (synced) before the rename makes it the newest
          write_bytes(tmp, checkpoint_image(tmp, layout, cloud, state));
          std::filesystem::rename(tmp, name);
          fsync_path(directory);
          // keep this one and the newest older one; a checkpoint of a
          // later step belongs to an abandoned run and goes too
          const auto all  = list_checkpoints(directory);
          long long  keep = -1;
          for (const auto &c : all)
            if (c.first < (long long)state.step)
              keep = c.first;
          for (const auto &c : all)
            if (c.first != (long long)state.step && c.first != keep)
              std::filesystem::remove(c.second);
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
    ParticleCloud<dim> cloud;
    RunState<dim>      state;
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
        const std::string written =
          from_bytes(get<std::uint8_t>(f, "layout", 1));
        if (written != describe<dim>(layout))
          throw std::invalid_argument("it was written for " + written +
                                      "; the input describes " +
                                      describe<dim>(layout));
        state.inputs = from_bytes(get<std::uint8_t>(f, "inputs", 1));

        const auto doubles =
          get_rows<double>(f, "run.doubles", n_run_doubles, 1);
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

        // the step modules: the same as this run's, in the same order
        {
          std::vector<std::string>               written_modules;
          std::map<std::string, CheckpointGroup> groups;
          std::istringstream                     lines(
            from_bytes(get<std::uint8_t>(f, "modules", 1)));
          std::string line;
          while (std::getline(lines, line))
            {
              std::istringstream words(line);
              std::string        module, name;
              unsigned int       columns = 0;
              words >> module;
              if (module.empty())
                throw std::runtime_error("the module list is corrupt");
              if (written_modules.empty() || written_modules.back() != module)
                written_modules.push_back(module);
              groups[module];
              if (!(words >> name))
                continue;
              if (!(words >> columns) || columns == 0)
                throw std::runtime_error("the module list is corrupt");
              groups[module].put(name,
                                 get<double>(f,
                                             "module." + module + "." + name,
                                             columns),
                                 columns);
            }
          std::vector<std::string> run_modules;
          for (const auto &m : state_out.modules)
            run_modules.push_back(m.first);
          auto join = [](const std::vector<std::string> &v) {
            std::string s;
            for (const auto &x : v)
              s += (s.empty() ? "" : ", ") + x;
            return s.empty() ? std::string("none") : s;
          };
          for (const auto &m : written_modules)
            if (std::find(run_modules.begin(), run_modules.end(), m) ==
                run_modules.end())
              throw std::invalid_argument(
                "it was written by a run with the step module '" + m +
                "', which this input does not enable (modules of the "
                "checkpoint: " +
                join(written_modules) + "; of this run: " + join(run_modules) +
                ")");
          if (written_modules != run_modules)
            throw std::invalid_argument(
              "it was written by a run with the step modules " +
              join(written_modules) + "; this input enables " +
              join(run_modules));
          for (const auto &m : written_modules)
            state.modules.emplace_back(m, groups[m]);
        }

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

        // the cloud; its size is that of the positions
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
        const auto material =
          get_rows<std::uint32_t>(f, "cloud.material", 1, n);
        cloud.material.assign(material.begin(), material.end());
        cloud.boundary_mask =
          get_rows<std::uint32_t>(f, "cloud.boundary_mask", 1, n);
        cloud.id         = get_rows<std::uint64_t>(f, "cloud.id", 1, n);
        cloud.alpha_size = get_rows<double>(f, "cloud.alpha_size", 1, n);
        cloud.normal     = get_field<Tensor<1, dim>>(f, "cloud.normal", n);
        cloud.flags      = get_rows<std::uint8_t>(f, "cloud.flags", 1, n);
        // the fields this run declares; those that are checkpointed must
        // be the file's
        cloud.fields = cloud_out.fields.empty_copy();
        {
          std::istringstream lines(
            from_bytes(get<std::uint8_t>(f, "fields", 1)));
          std::vector<std::string> written;
          for (std::string name; std::getline(lines, name);)
            written.push_back(name);
          for (const auto &name : written)
            {
              const ParticleFieldBase *declared = cloud.fields.find(name);
              if (declared == nullptr || !declared->description.checkpoint)
                throw std::invalid_argument(
                  "it carries the particle field '" + name +
                  "', which no room or step module of this input declares");
            }
          for (unsigned int i = 0; i < cloud.fields.size(); ++i)
            {
              ParticleFieldBase &field = cloud.fields[i];
              const std::string &name  = field.description.name;
              if (!field.description.checkpoint)
                {
                  field.assign(
                    std::vector<double>(n * field.n_components(), 0.));
                  continue;
                }
              if (std::find(written.begin(), written.end(), name) ==
                  written.end())
                throw std::invalid_argument(
                  "it has no particle field '" + name + "' (declared by " +
                  field.description.owner +
                  "): it was written by a run without " +
                  field.description.owner);
              field.assign(
                get_rows<double>(f, "field." + name, field.n_components(), n));
            }
        }
        const std::uint64_t next_id = integers[i_next_particle_id];
        for (const auto id : cloud.id)
          if (id >= next_id)
            throw std::runtime_error("a particle id exceeds the id counter");
        cloud.set_next_particle_id(next_id);

        MeshTopology<dim> &t = state.previous_topology;
        t.cells              = get_cells<dim + 1>(f, "topology.cells", n);
        const auto cell_body =
          get_rows<std::uint32_t>(f, "topology.cell_body", 1, t.cells.size());
        t.cell_body.assign(cell_body.begin(), cell_body.end());
        t.interface_cells =
          get_cells<dim + 1>(f, "topology.interface_cells", n);
        t.boundary_faces     = get_cells<dim>(f, "topology.boundary_faces", n);
        const auto face_cell = get_rows<std::uint32_t>(
          f, "topology.boundary_face_cell", 1, t.boundary_faces.size());
        t.boundary_face_cell.assign(face_cell.begin(), face_cell.end());
        const auto in_mesh =
          get_rows<std::uint8_t>(f, "topology.particle_in_mesh", 1, n);
        t.particle_in_mesh.assign(in_mesh.begin(), in_mesh.end());
        {
          const auto ids =
            get<std::uint64_t>(f, "topology.tessellation", dim + 1);
          t.tessellation.resize(ids.size() / (dim + 1));
          for (std::size_t c = 0; c < t.tessellation.size(); ++c)
            for (unsigned int k = 0; k <= dim; ++k)
              t.tessellation[c][k] = ids[c * (dim + 1) + k];
          const auto body = get_rows<std::uint32_t>(
            f, "topology.tessellation_body", 1, t.tessellation.size());
          t.tessellation_body.assign(body.begin(), body.end());
        }
        const auto statistics =
          get_rows<std::uint32_t>(f, "topology.statistics", 4, 1);
        t.n_delaunay_cells = statistics[0];
        t.n_removed_alpha  = statistics[1];
        t.n_removed_box2   = statistics[2];
        t.n_slivers        = statistics[3];

        state.initial_cells = get_cells<dim + 1>(f, "fem.initial_cells", n);
        constexpr unsigned int n_sym =
          SymmetricTensor<2, dim>::n_independent_components;
        constexpr unsigned int n_state =
          n_sym + dim * dim + n_internal_variables;
        const auto states = get<double>(f, "fem.state_cache", n_state);
        state.fem_state_cache.resize(states.size() / n_state);
        for (std::size_t c = 0; c < state.fem_state_cache.size(); ++c)
          {
            const double *x = &states[c * n_state];
            auto         &s = state.fem_state_cache[c];
            unflatten(x, s.stress);
            unflatten(x + n_sym, s.deformation_gradient);
            unflatten(x + n_sym + dim * dim, s.internal);
          }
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
    // only now, with everything read and checked, replace the state
    cloud_out = std::move(cloud); // with the fields declared before
    state_out = std::move(state);
  }

  std::string
    newest_checkpoint(const std::string &directory)
  {
    const auto all = list_checkpoints(directory);
    return all.empty() ? std::string() : all.rbegin()->second.string();
  }

  namespace
  {
    // A signal handler can only set a flag of this type (C++ [support.signal]).
    volatile std::sig_atomic_t stop_signal = 0;

    extern "C" void
      on_stop_signal(int signal)
    {
      stop_signal = signal;
    }
  } // namespace

  void
    install_stop_signal_handlers()
  {
    struct sigaction action = {};
    action.sa_handler       = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART; // let interrupted I/O calls continue
    sigaction(SIGTERM, &action, nullptr);
    sigaction(SIGINT, &action, nullptr);
    // mpirun forwards SIGUSR1 / SIGUSR2 to the ranks and then exits with
    // their status (3); SIGTERM it answers by killing the job (status 1)
    sigaction(SIGUSR1, &action, nullptr);
    sigaction(SIGUSR2, &action, nullptr);
  }

  int
    stop_signal_received()
  {
    return stop_signal;
  }

  template std::string
    write_checkpoint(const MPI_Comm,
                     const std::string &,
                     const CheckpointLayout &,
                     const ParticleCloud<2> &,
                     const RunState<2> &);
  template std::string
    write_checkpoint(const MPI_Comm,
                     const std::string &,
                     const CheckpointLayout &,
                     const ParticleCloud<3> &,
                     const RunState<3> &);
  template void
    read_checkpoint(const std::string &,
                    const CheckpointLayout &,
                    ParticleCloud<2> &,
                    RunState<2> &);
  template void
    read_checkpoint(const std::string &,
                    const CheckpointLayout &,
                    ParticleCloud<3> &,
                    RunState<3> &);
} // namespace pfem
