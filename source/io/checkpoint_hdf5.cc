// Plain HDF5 for the checkpoint (checkpoint_internal.h): typed datasets,
// groups and the in-memory image of a file.
#include "checkpoint_internal.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace pfem
{
  namespace checkpoint_internal
  {
    namespace
    {
      // A chunk holds at most this many rows (a few MB).
      constexpr hsize_t chunk_rows = 65536;

      // The links to the datasets are kept in their group's object header
      // (checksummed) rather than in a fractal heap, whose unused space is
      // not; above the number of datasets of a checkpoint.
      constexpr unsigned int max_compact_links = 1000;

      // The HDF5 types of T in memory (native) and in the file:
      // little-endian whatever the machine, so that a checkpoint moves
      // between machines.
      template <typename T>
      std::pair<hid_t, hid_t>
        memory_and_file_types()
      {
        if constexpr (std::is_same_v<T, double>)
          return {H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE};
        else if constexpr (std::is_same_v<T, std::uint64_t>)
          return {H5T_NATIVE_UINT64, H5T_STD_U64LE};
        else if constexpr (std::is_same_v<T, std::uint32_t>)
          return {H5T_NATIVE_UINT32, H5T_STD_U32LE};
        else
          {
            static_assert(std::is_same_v<T, std::uint8_t>);
            return {H5T_NATIVE_UINT8, H5T_STD_U8LE};
          }
      }
      // The dataset `name` of loc, opened (the caller closes it); throws
      // where it is missing or cannot be opened.
      hid_t
        open_dataset(const hid_t loc, const std::string &name)
      {
        if (H5Lexists(loc, name.c_str(), H5P_DEFAULT) <= 0)
          throw std::runtime_error("dataset " + name + " is missing");
        const hid_t set = H5Dopen2(loc, name.c_str(), H5P_DEFAULT);
        if (set < 0)
          throw std::runtime_error("dataset " + name + " cannot be opened");
        return set;
      }

      template <typename T>
      hid_t
        memory_type()
      {
        return memory_and_file_types<T>().first;
      }
      template <typename T>
      hid_t
        file_type()
      {
        return memory_and_file_types<T>().second;
      }

      /// Keeps the buffer of an in-memory (core driver) HDF5 file when the
      /// file is closed: the callbacks allocate it as HDF5 asks, and the
      /// free at the file's close copies it into `image`.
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
            if (op == H5FD_FILE_IMAGE_OP_FILE_CLOSE &&
                it != capture->sizes.end())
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
    } // namespace

    template <typename T>
    void
      put(const hid_t           loc,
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
      Handle set(H5Dcreate2(loc,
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

    DatasetShape
      shape(const hid_t loc, const std::string &name)
    {
      Handle       set(open_dataset(loc, name), H5Dclose);
      Handle       space(H5Dget_space(set.id), H5Sclose);
      Handle       type(H5Dget_type(set.id), H5Tclose);
      hsize_t      dims[2] = {0, 0};
      DatasetShape s;
      if (H5Sget_simple_extent_ndims(space.id) != 2 ||
          H5Sget_simple_extent_dims(space.id, dims, nullptr) != 2)
        throw std::runtime_error("dataset " + name + " has the wrong shape");
      s.rows    = dims[0];
      s.columns = dims[1];
      switch (H5Tget_class(type.id))
        {
          case H5T_INTEGER:
            s.integer = true;
            break;
          case H5T_FLOAT:
            s.integer = false;
            break;
          default:
            throw std::runtime_error("dataset " + name +
                                     " holds neither integers nor "
                                     "floating-point numbers");
        }
      return s;
    }

    template <typename T>
    std::vector<T>
      get(const hid_t loc, const std::string &name, const hsize_t columns)
    {
      Handle  set(open_dataset(loc, name), H5Dclose);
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
      get_rows(const hid_t        loc,
               const std::string &name,
               const hsize_t      columns,
               const std::size_t  rows)
    {
      std::vector<T> data = get<T>(loc, name, columns);
      if (data.size() != rows * columns)
        throw std::runtime_error("dataset " + name + " has " +
                                 std::to_string(data.size() / columns) +
                                 " rows, expected " + std::to_string(rows));
      return data;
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

    hid_t
      create_group(const hid_t loc, const std::string &name, const bool ordered)
    {
      Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
      H5Pset_obj_track_times(gcpl.id, false);
      H5Pset_link_phase_change(gcpl.id,
                               max_compact_links,
                               max_compact_links - 1);
      if (ordered)
        H5Pset_link_creation_order(gcpl.id,
                                   H5P_CRT_ORDER_TRACKED |
                                     H5P_CRT_ORDER_INDEXED);
      const hid_t group =
        H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, gcpl.id, H5P_DEFAULT);
      if (group < 0)
        throw std::runtime_error("cannot create group " + name);
      return group;
    }

    std::vector<std::string>
      link_names(const hid_t group, const bool ordered)
    {
      H5G_info_t info;
      if (H5Gget_info(group, &info) < 0)
        throw std::runtime_error("a group cannot be listed");
      const H5_index_t index = ordered ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
      std::vector<std::string> names;
      for (hsize_t i = 0; i < info.nlinks; ++i)
        {
          const ssize_t length = H5Lget_name_by_idx(
            group, ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
          if (length < 0)
            throw std::runtime_error("a group cannot be listed");
          std::string name(length + 1, '\0');
          H5Lget_name_by_idx(group,
                             ".",
                             index,
                             H5_ITER_INC,
                             i,
                             name.data(),
                             name.size(),
                             H5P_DEFAULT);
          name.resize(length);
          names.push_back(name);
        }
      return names;
    }

    std::vector<char>
      file_image(const std::string                &filename,
                 const std::function<void(hid_t)> &fill)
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
      // and written by the caller: an HDF5 file that fails to flush to a
      // full disk cannot be closed, and HDF5 then crashes at MPI_Finalize
      // trying again.
      H5Pset_fapl_core(fapl.id, 1 << 20, false);
      ImageCapture captured;
      H5Pset_file_image_callbacks(fapl.id, &captured.callbacks);
      Handle file(H5Fcreate(filename.c_str(), H5F_ACC_TRUNC, fcpl.id, fapl.id),
                  H5Fclose);
      if (file.id < 0)
        throw std::runtime_error("cannot create " + filename);
      fill(file.id);
      if (H5Fflush(file.id, H5F_SCOPE_GLOBAL) < 0)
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

#define PFEM_INSTANTIATE(T)                             \
  template void           put(const hid_t,              \
                              const std::string &,      \
                              const std::vector<T> &,   \
                              const hsize_t);           \
  template std::vector<T> get(const hid_t,              \
                              const std::string &,      \
                              const hsize_t);           \
  template std::vector<T> get_rows(const hid_t,         \
                                   const std::string &, \
                                   const hsize_t,       \
                                   const std::size_t);
    PFEM_INSTANTIATE(double)
    PFEM_INSTANTIATE(std::uint64_t)
    PFEM_INSTANTIATE(std::uint32_t)
    PFEM_INSTANTIATE(std::uint8_t)
#undef PFEM_INSTANTIATE
  } // namespace checkpoint_internal
} // namespace pfem
