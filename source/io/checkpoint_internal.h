// The parts of the checkpoint (checkpoint.cc, which decides what goes
// where in the file): plain HDF5 (handles, typed 2D datasets, groups, the
// in-memory image of a file; checkpoint_hdf5.cc), the step modules' groups
// (checkpoint_modules.cc), the files on disk (checkpoint_files.cc) and the
// flattening of the tensor fields. Private to the io room.
//
// One HDF5 dataset per array, each a 2D array [rows, columns] of one type
// (little-endian whatever the machine, so that a checkpoint moves between
// machines). Every dataset is chunked with the Fletcher-32 checksum filter,
// so a flipped byte is refused at read time like a truncated file; the
// metadata is checksummed too (file_image), so that overwritten bytes
// anywhere in the file are refused.
#pragma once

#include <pfem/core/checkpoint_group.h>
#include <pfem/core/particle_cloud.h>

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <hdf5.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace pfem
{
  namespace checkpoint_internal
  {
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

    // ---- datasets (T: double, std::uint64_t, std::uint32_t, std::uint8_t)

    /// Write data as the dataset `name` of loc (a file or a group; name may
    /// be a path of existing groups) of rows of `columns` values.
    template <typename T>
    void
      put(const hid_t           loc,
          const std::string    &name,
          const std::vector<T> &data,
          const hsize_t         columns);

    /// Read a dataset with the given number of columns; throws a plain
    /// message that read_checkpoint prefixes with the file name.
    template <typename T>
    std::vector<T>
      get(const hid_t loc, const std::string &name, const hsize_t columns);

    /// get, and the dataset must have `rows` rows.
    template <typename T>
    std::vector<T>
      get_rows(const hid_t        loc,
               const std::string &name,
               const hsize_t      columns,
               const std::size_t  rows);

    /// The shape of a dataset of loc, and whether it holds integers
    /// (else floating-point numbers); throws when it is not a 2D dataset.
    struct DatasetShape
    {
      hsize_t rows = 0, columns = 0;
      bool    integer = false;
    };
    DatasetShape
      shape(const hid_t loc, const std::string &name);

    std::vector<std::uint8_t>
      to_bytes(const std::string &s);
    std::string
      from_bytes(const std::vector<std::uint8_t> &b);

    // ---- groups

    /// A new group `name` of loc: its links kept in its object header
    /// (checksummed, like the root's) and without modification times; with
    /// `ordered` its links are listed in the order they were made.
    hid_t
      create_group(const hid_t        loc,
                   const std::string &name,
                   const bool         ordered);

    /// The names of the links of a group, in the order they were made
    /// (`ordered`, a group made so) or by name.
    std::vector<std::string>
      link_names(const hid_t group, const bool ordered);

    // ---- the file

    /// The bytes of a new HDF5 file that `fill` writes into (given the
    /// file's id): built in memory, the metadata checksummed (the HDF5 1.10
    /// format) and without unchecked slack. filename only names it in the
    /// errors and HDF5's records.
    std::vector<char>
      file_image(const std::string                &filename,
                 const std::function<void(hid_t)> &fill);

    // ---- the files on disk (checkpoint_files.cc)

    /// step -> path of every checkpoint-<step>.h5 in a directory.
    std::map<long long, std::filesystem::path>
      list_checkpoints(const std::string &directory);

    /// <directory>/checkpoint-<step>.h5
    std::string
      checkpoint_file(const std::string &directory, const unsigned int step);

    /// Write `image(tmp)`, the bytes of a checkpoint, to
    /// <directory>/checkpoint.tmp.h5, sync it to disk and rename it to
    /// <directory>/checkpoint-<step>.h5 (a crash while writing leaves the
    /// previous checkpoint intact); then delete every checkpoint but this
    /// one and the newest older one.
    void
      store_checkpoint(
        const std::string                                           &directory,
        const unsigned int                                           step,
        const std::function<std::vector<char>(const std::string &)> &image);

    // ---- the step modules' groups (checkpoint_modules.cc)

    /// The group "modules": one group per step module, in the run's
    /// order, holding one dataset per name of its CheckpointGroup.
    void
      put_modules(
        const hid_t                                                 file,
        const std::vector<std::pair<std::string, CheckpointGroup>> &modules);

    /// The groups of the step modules of the file, which must be
    /// `run_modules` in the same order (else std::invalid_argument, with
    /// the modules named); each with every dataset the file has for it.
    std::vector<std::pair<std::string, CheckpointGroup>>
      get_modules(const hid_t                     file,
                  const std::vector<std::string> &run_modules);

    // ---- flattening of the tensor fields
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
    inline void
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
    inline void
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
  } // namespace checkpoint_internal
} // namespace pfem
