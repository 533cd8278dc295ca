#include <pfem/io/collective.h>
#include <pfem/io/output.h>
#include <pfem/io/vtk_xml.h>
#include <pfem/materials/material.h>

#include <deal.II/base/utilities.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace pfem
{
  template <int dim>
  double
    von_mises(const SymmetricTensor<2, dim> &s, const double s_zz)
  {
    if constexpr (dim == 2)
      {
        const double a = s[0][0] - s[1][1], b = s[1][1] - s_zz,
                     c = s_zz - s[0][0];
        return std::sqrt(0.5 * (a * a + b * b + c * c) +
                         3. * s[0][1] * s[0][1]);
      }
    else
      {
        (void)s_zz;
        const SymmetricTensor<2, dim> d = deviator(s);
        return std::sqrt(1.5 * (d * d));
      }
  }

  template <int dim>
  VtuWriter<dim>::VtuWriter(const MPI_Comm          comm,
                            const std::string      &directory,
                            const std::string      &base,
                            const vtk_xml::Encoding encoding)
      : comm(comm)
      , directory(directory)
      , base(base)
      , encoding(encoding)
  {
  }

  namespace
  {
    std::string
      numbered(const std::string &base, const unsigned int n)
    {
      char buffer[16];
      std::snprintf(buffer, sizeof(buffer), "_%05u", n);
      return base + buffer;
    }

    /// One point-data array of the output: its name, VTK type, number of
    /// components, and one particle's values (n_components of them).
    struct PointArray
    {
      std::string                                 name;
      vtk_xml::Type                               type;
      unsigned int                                n_components;
      std::function<void(unsigned int, double *)> values;

      /// The attributes "type=.. Name=..[ NumberOfComponents=..]", for the
      /// pieces (DataArray) and the PVTU (PDataArray) alike.
      std::string
        attributes() const
      {
        std::string t = std::string("type=\"") + vtk_xml::type_name(type) +
                        "\" Name=\"" + name + "\"";
        if (n_components > 1)
          t += " NumberOfComponents=\"" + std::to_string(n_components) + "\"";
        return t;
      }
    };

    /// Every point-data array, in file order: the kinematic core of the
    /// cloud, then the declared fields (ParticleFields) that go to the
    /// output. The pieces and the PVTU header both read this one list.
    template <int dim>
    std::vector<PointArray>
      point_arrays(const ParticleCloud<dim>  &cloud,
                   const std::vector<double> *szz)
    {
      using vtk_xml::Type;
      std::vector<PointArray> arrays;
      // vectors have three components, as VTK expects
      auto vector = [&](const char                        *name,
                        const std::vector<Tensor<1, dim>> &v) {
        arrays.push_back(
          {name, Type::Float64, 3, [&v](const unsigned int p, double *out) {
             for (unsigned int d = 0; d < 3; ++d)
               out[d] = d < dim ? v[p][d] : 0.;
           }});
      };
      auto scalar = [&](const char *name, const Type type, auto value) {
        arrays.push_back(
          {name, type, 1, [value](const unsigned int p, double *out) {
             out[0] = value(p);
           }});
      };
      vector("displacement", cloud.displacement);
      vector("velocity", cloud.velocity);
      vector("acceleration", cloud.acceleration);
      vector("normal", cloud.normal);
      // plane strain: sigma_zz (what the "plane_strain" module lends)
      if (dim != 2)
        szz = nullptr;
      const auto zz = [szz](const unsigned int p) {
        return szz != nullptr ? (*szz)[p] : 0.;
      };
      arrays.push_back({"stress",
                        Type::Float64,
                        9,
                        [&cloud, zz](const unsigned int p, double *out) {
                          for (unsigned int i = 0; i < 3; ++i)
                            for (unsigned int j = 0; j < 3; ++j)
                              out[3 * i + j] = (i < dim && j < dim) ?
                                                 cloud.stress[p][i][j] :
                                               (i == 2 && j == 2) ? zz(p) :
                                                                    0.;
                        }});
      scalar("von_mises", Type::Float64, [&cloud, zz](unsigned int p) {
        return von_mises(cloud.stress[p], zz(p));
      });
      scalar("pressure", Type::Float64, [&cloud, zz](unsigned int p) {
        return -(trace(cloud.stress[p]) + zz(p)) / 3.;
      });
      scalar("body", Type::Int32, [&cloud](unsigned int p) {
        return cloud.body[p];
      });
      scalar("material", Type::Int32, [&cloud](unsigned int p) {
        return cloud.material[p];
      });
      scalar("free_surface", Type::Int32, [&cloud](unsigned int p) {
        return cloud.has_flag(p, ParticleFlags::free_surface) ? 1 : 0;
      });
      scalar("free_flying", Type::Int32, [&cloud](unsigned int p) {
        return cloud.has_flag(p, ParticleFlags::free_flying) ? 1 : 0;
      });
      // damage laws (§2.4): zero for the elastic ones
      scalar("damage", Type::Float64, [&cloud](unsigned int p) {
        return cloud.internal[p][InternalVariable::damage];
      });
      scalar("equivalent_strain", Type::Float64, [&cloud](unsigned int p) {
        return cloud.internal[p][InternalVariable::equivalent_strain];
      });
      scalar("damage_history", Type::Float64, [&cloud](unsigned int p) {
        return cloud.internal[p][InternalVariable::damage_history];
      });
      scalar("alpha_size", Type::Float64, [&cloud](unsigned int p) {
        return cloud.alpha_size[p];
      });
      scalar("id", Type::Int64, [&cloud](unsigned int p) {
        return static_cast<double>(cloud.id[p]);
      });
      for (unsigned int i = 0; i < cloud.fields.size(); ++i)
        {
          const ParticleFieldBase &f = cloud.fields[i];
          if (!f.description.output)
            continue;
          const unsigned int n = f.n_components();
          arrays.push_back({f.description.name,
                            f.integer() ? Type::Int32 : Type::Float64,
                            n == 1 ? 1u : 3u,
                            [&f, n](const unsigned int p, double *out) {
                              for (unsigned int c = 0; c < (n == 1 ? 1u : 3u);
                                   ++c)
                                out[c] = c < n ? f.component(p, c) : 0.;
                            }});
          if (f.description.output_magnitude)
            arrays.push_back({f.description.name + "_magnitude",
                              Type::Float64,
                              1,
                              [&f](const unsigned int p, double *out) {
                                out[0] = f.magnitude(p);
                              }});
        }
      return arrays;
    }

    /// Writes a file through `write(std::ostream &)` into file + ".tmp" and
    /// renames it over `file`, so that no reader (ParaView, a PVD) ever sees
    /// a partial file; throws with the path and the system's reason when
    /// any write, the close or the rename fails (a full disk).
    template <typename Writer>
    void
      write_atomically(const std::string &file, const Writer &write)
    {
      const std::string tmp = file + ".tmp";
      errno                 = 0;
      {
        std::ofstream out(tmp);
        if (out)
          {
            write(out);
            out.close();
          }
        if (!out)
          {
            const std::string why =
              errno != 0 ? std::strerror(errno) : "write error";
            std::error_code ignored;
            std::filesystem::remove(tmp, ignored);
            throw std::runtime_error("cannot write the output file '" + file +
                                     "': " + why);
          }
      }
      std::error_code error;
      std::filesystem::rename(tmp, file, error);
      if (error)
        throw std::runtime_error("cannot write the output file '" + file +
                                 "': " + error.message());
    }

    template <int dim>
    void
      write_piece(std::ostream                                 &out,
                  const ParticleCloud<dim>                     &cloud,
                  const std::vector<unsigned int>              &points,
                  const std::vector<std::vector<unsigned int>> &cells,
                  const std::vector<unsigned int>              &bodies,
                  const std::vector<std::uint8_t>              &types,
                  const std::vector<double>                    *stress_zz,
                  const vtk_xml::Encoding                       encoding)
    {
      using vtk_xml::Type;
      const auto array = [&](const std::string         &attributes,
                             const Type                 type,
                             const std::vector<double> &values,
                             const unsigned int         n_components) {
        vtk_xml::write_data_array(
          out, attributes, type, values, n_components, encoding);
      };
      out << std::setprecision(9);
      std::vector<unsigned int> local(cloud.size(),
                                      numbers::invalid_unsigned_int);
      for (unsigned int i = 0; i < points.size(); ++i)
        local[points[i]] = i;
      out << "<?xml version=\"1.0\"?>\n"
          << "<VTKFile type=\"UnstructuredGrid\" "
          << vtk_xml::vtk_file_attributes(encoding) << ">\n<UnstructuredGrid>\n"
          << "<Piece NumberOfPoints=\"" << points.size()
          << "\" NumberOfCells=\"" << cells.size() << "\">\n<Points>\n";
      std::vector<double> values;
      values.reserve(3 * points.size());
      for (const unsigned int p : points)
        for (unsigned int d = 0; d < 3; ++d)
          values.push_back(d < dim ? cloud.position[p][d] : 0.);
      array("type=\"Float64\" NumberOfComponents=\"3\"",
            Type::Float64,
            values,
            3);
      out << "</Points>\n<Cells>\n";
      // connectivity: a cell a line in ascii
      values.clear();
      std::vector<double> offsets;
      for (const auto &c : cells)
        {
          for (const unsigned int p : c)
            values.push_back(local[p]);
          offsets.push_back(values.size());
        }
      array("type=\"Int64\" Name=\"connectivity\"",
            Type::Int64,
            values,
            cells.empty() ? 1 : cells[0].size());
      array("type=\"Int64\" Name=\"offsets\"", Type::Int64, offsets, 1);
      array("type=\"UInt8\" Name=\"types\"",
            Type::UInt8,
            std::vector<double>(types.begin(), types.end()),
            1);
      out << "</Cells>\n<CellData Scalars=\"body\">\n";
      array("type=\"Int32\" Name=\"body\"",
            Type::Int32,
            std::vector<double>(bodies.begin(), bodies.end()),
            1);
      out << "</CellData>\n<PointData Vectors=\"displacement\">\n";
      for (const auto &a : point_arrays(cloud, stress_zz))
        {
          values.resize(a.n_components * points.size());
          for (unsigned int i = 0; i < points.size(); ++i)
            a.values(points[i], values.data() + a.n_components * i);
          array(a.attributes(), a.type, values, a.n_components);
        }
      out << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    }
  } // namespace

  template <int dim>
  std::string
    VtuWriter<dim>::write(
      const double                                          time,
      const ParticleCloud<dim>                             &cloud,
      const std::vector<std::array<unsigned int, dim + 1>> &cells,
      const std::vector<unsigned int>                      &cell_body,
      const std::vector<unsigned int>                      &cell_owner,
      const std::vector<double>                            *stress_zz)
  {
    const unsigned int     rank    = Utilities::MPI::this_mpi_process(comm);
    const unsigned int     n_ranks = Utilities::MPI::n_mpi_processes(comm);
    const std::string      name    = numbered(base, counter++);
    constexpr std::uint8_t simplex_type = dim == 2 ? 5 : 10; // VTK ids
    constexpr std::uint8_t vertex_type  = 1;

    std::vector<std::vector<unsigned int>> my_cells;
    std::vector<unsigned int>              my_bodies;
    std::vector<std::uint8_t>              my_types;
    std::vector<bool>                      used(cloud.size(), false);
    for (unsigned int c = 0; c < cells.size(); ++c)
      if (cell_owner[c] == rank)
        {
          my_cells.emplace_back(cells[c].begin(), cells[c].end());
          my_bodies.push_back(cell_body[c]);
          my_types.push_back(simplex_type);
          for (const unsigned int p : cells[c])
            used[p] = true;
        }
    if (rank == 0)
      {
        std::vector<bool> in_cell(cloud.size(), false);
        for (const auto &c : cells)
          for (const unsigned int p : c)
            in_cell[p] = true;
        for (unsigned int p = 0; p < cloud.size(); ++p)
          if (!in_cell[p])
            {
              my_cells.push_back({p});
              my_bodies.push_back(cloud.body[p]);
              my_types.push_back(vertex_type);
              used[p] = true;
            }
      }
    std::vector<unsigned int> points;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if (used[p])
        points.push_back(p);

    // Every file goes through a temporary and a rename; a failure on any
    // rank stops every rank (collectively, below) with the path, and the
    // PVD lists a step only once all its files are complete.
    std::string error;
    const auto  attempt = [&error](const auto &write) {
      if (!error.empty())
        return;
      try
        {
          write();
        }
      catch (const std::exception &e)
        {
          error = e.what();
        }
    };
    const auto piece = [&](std::ostream &out) {
      write_piece(
        out, cloud, points, my_cells, my_bodies, my_types, stress_zz, encoding);
    };
    const std::string opened = name + (n_ranks == 1 ? ".vtu" : ".pvtu");
    attempt([&]() {
      write_atomically(directory + "/" + name +
                         (n_ranks == 1 ?
                            std::string(".vtu") :
                            "." + Utilities::int_to_string(rank, 4) + ".vtu"),
                       piece);
    });
    // the collection files once every piece is there
    const auto first_error = [this](const std::string &mine) {
      for (const auto &e : Utilities::MPI::all_gather(comm, mine))
        if (!e.empty())
          return e;
      return std::string();
    };
    error = first_error(error);
    if (rank == 0 && n_ranks > 1)
      attempt([&]() {
        write_atomically(directory + "/" + opened, [&](std::ostream &out) {
          out << "<?xml version=\"1.0\"?>\n<VTKFile "
                 "type=\"PUnstructuredGrid\" "
              << vtk_xml::vtk_file_attributes(encoding) << ">\n"
              << "<PUnstructuredGrid GhostLevel=\"0\">\n"
              << "<PPoints><PDataArray type=\"Float64\" "
                 "NumberOfComponents=\"3\"/></PPoints>\n"
              << "<PCellData Scalars=\"body\"><PDataArray type=\"Int32\" "
                 "Name=\"body\"/></PCellData>\n<PPointData>\n";
          for (const auto &array : point_arrays(cloud, stress_zz))
            out << "<PDataArray " << array.attributes() << "/>\n";
          out << "</PPointData>\n";
          for (unsigned int r = 0; r < n_ranks; ++r)
            out << "<Piece Source=\"" << name << "."
                << Utilities::int_to_string(r, 4) << ".vtu\"/>\n";
          out << "</PUnstructuredGrid>\n</VTKFile>\n";
        });
      });
    if (rank == 0 && error.empty())
      {
        records.emplace_back(time, opened);
        attempt([&]() {
          write_atomically(directory + "/" + base + ".pvd",
                           [&](std::ostream &pvd) {
                             pvd << std::setprecision(12)
                                 << "<?xml version=\"1.0\"?>\n<VTKFile "
                                    "type=\"Collection\" version=\"0.1\" "
                                    "byte_order=\"LittleEndian\">\n"
                                    "<Collection>\n";
                             for (const auto &r : records)
                               pvd << "<DataSet timestep=\"" << r.first
                                   << "\" group=\"\" part=\"0\" file=\""
                                   << r.second << "\"/>\n";
                             pvd << "</Collection>\n</VTKFile>\n";
                           });
        });
        if (!error.empty())
          records.pop_back();
      }
    error = first_error(error);
    if (!error.empty())
      throw std::runtime_error(error);
    return opened;
  }

  CsvWriter::CsvWriter(const MPI_Comm                  comm,
                       const std::string              &filename,
                       const std::vector<std::string> &columns,
                       const long long                 continue_after_step)
      : comm(comm)
      , filename(filename)
      , n_columns(columns.size())
  {
    // every rank stops when rank 0 could not write
    run_on_root(comm, [&]() { open(columns, continue_after_step); });
  }

  void
    CsvWriter::open(const std::vector<std::string> &columns,
                    const long long                 continue_after_step)
  {
    std::string header;
    for (std::size_t i = 0; i < columns.size(); ++i)
      header += (i ? "," : "") + columns[i];
    if (continue_after_step >= 0 && std::filesystem::exists(filename))
      {
        // Keep the header and the rows up to the checkpoint's step (the
        // first column); write them to a new file and rename it over the
        // old one, so that a crash here loses nothing.
        std::ifstream in(filename);
        std::string   line;
        if (!std::getline(in, line) || line != header)
          throw std::runtime_error("cannot continue the time series '" +
                                   filename +
                                   "': its columns are not those of this run");
        write_atomically(filename, [&](std::ostream &kept) {
          kept << header << '\n';
          while (std::getline(in, line))
            {
              const long long step = std::atoll(line.c_str());
              if (step > continue_after_step)
                break;
              kept << line << '\n';
            }
        });
        out.open(filename, std::ios::app);
      }
    else
      {
        out.open(filename);
        if (out)
          out << header << '\n' << std::flush;
      }
    if (!out)
      throw std::runtime_error("cannot write the time series '" + filename +
                               "': " + std::strerror(errno));
    out << std::setprecision(10);
  }

  void
    CsvWriter::write_row(const std::vector<double> &values)
  {
    if (values.size() != n_columns)
      throw std::logic_error("CSV row has the wrong number of columns");
    run_on_root(comm, [&]() {
      errno = 0;
      for (std::size_t i = 0; i < values.size(); ++i)
        out << (i ? "," : "") << values[i];
      out << '\n' << std::flush;
      if (!out)
        throw std::runtime_error(
          "cannot write the time series '" + filename +
          "': " + (errno != 0 ? std::strerror(errno) : "write error"));
    });
  }

  template class VtuWriter<2>;
  template class VtuWriter<3>;
  template double
    von_mises(const SymmetricTensor<2, 2> &, const double);
  template double
    von_mises(const SymmetricTensor<2, 3> &, const double);
} // namespace pfem
