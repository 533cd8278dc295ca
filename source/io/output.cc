#include <pfem/io/output.h>
#include <pfem/materials/material.h>

#include <deal.II/base/utilities.h>

#include <cmath>
#include <cstdio>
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
    von_mises(const SymmetricTensor<2, dim> &s)
  {
    if constexpr (dim == 2)
      return std::sqrt(s[0][0] * s[0][0] - s[0][0] * s[1][1] +
                       s[1][1] * s[1][1] + 3. * s[0][1] * s[0][1]);
    else
      {
        const SymmetricTensor<2, dim> d = deviator(s);
        return std::sqrt(1.5 * (d * d));
      }
  }

  template <int dim>
  VtuWriter<dim>::VtuWriter(const MPI_Comm     comm,
                            const std::string &directory,
                            const std::string &base)
      : comm(comm)
      , directory(directory)
      , base(base)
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

    template <int dim>
    void
      write_vector(std::ostream &out, const Tensor<1, dim> &v)
    {
      for (unsigned int d = 0; d < 3; ++d)
        out << (d < dim ? v[d] : 0.) << (d < 2 ? ' ' : '\n');
    }

    /// One point-data array of the output: its name, VTK type, number of
    /// components, and how to write one particle's value (one line).
    struct PointArray
    {
      std::string                                       name, type;
      unsigned int                                      n_components;
      std::function<void(std::ostream &, unsigned int)> write;

      /// The opening tag's start, "<element type=.. Name=..[ Number..]",
      /// for the pieces (DataArray) and the PVTU (PDataArray) alike.
      std::string
        tag(const char *element) const
      {
        std::string t = std::string("<") + element + " type=\"" + type +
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
      point_arrays(const ParticleCloud<dim> &cloud)
    {
      std::vector<PointArray> arrays;
      auto                    vector = [&](const char                        *name,
                        const std::vector<Tensor<1, dim>> &v) {
        arrays.push_back(
          {name, "Float64", 3, [&v](std::ostream &out, const unsigned int p) {
             write_vector<dim>(out, v[p]);
           }});
      };
      auto scalar = [&](const char *name, const char *type, auto value) {
        arrays.push_back(
          {name, type, 1, [value](std::ostream &out, const unsigned int p) {
             out << value(p) << '\n';
           }});
      };
      vector("displacement", cloud.displacement);
      vector("velocity", cloud.velocity);
      vector("acceleration", cloud.acceleration);
      vector("normal", cloud.normal);
      arrays.push_back(
        {"stress",
         "Float64",
         9,
         [&cloud](std::ostream &out, const unsigned int p) {
           for (unsigned int i = 0; i < 3; ++i)
             for (unsigned int j = 0; j < 3; ++j)
               out << ((i < dim && j < dim) ? cloud.stress[p][i][j] : 0.)
                   << ' ';
           out << '\n';
         }});
      scalar("von_mises", "Float64", [&cloud](unsigned int p) {
        return von_mises(cloud.stress[p]);
      });
      scalar("pressure", "Float64", [&cloud](unsigned int p) {
        return -trace(cloud.stress[p]) / dim;
      });
      scalar("body", "Int32", [&cloud](unsigned int p) {
        return cloud.body[p];
      });
      scalar("material", "Int32", [&cloud](unsigned int p) {
        return cloud.material[p];
      });
      scalar("free_surface", "Int32", [&cloud](unsigned int p) {
        return cloud.has_flag(p, ParticleFlags::free_surface) ? 1 : 0;
      });
      scalar("free_flying", "Int32", [&cloud](unsigned int p) {
        return cloud.has_flag(p, ParticleFlags::free_flying) ? 1 : 0;
      });
      // damage laws (§2.4): zero for the elastic ones
      scalar("damage", "Float64", [&cloud](unsigned int p) {
        return cloud.internal[p][InternalVariable::damage];
      });
      scalar("equivalent_strain", "Float64", [&cloud](unsigned int p) {
        return cloud.internal[p][InternalVariable::equivalent_strain];
      });
      scalar("damage_history", "Float64", [&cloud](unsigned int p) {
        return cloud.internal[p][InternalVariable::damage_history];
      });
      scalar("alpha_size", "Float64", [&cloud](unsigned int p) {
        return cloud.alpha_size[p];
      });
      scalar("id", "Int64", [&cloud](unsigned int p) { return cloud.id[p]; });
      for (unsigned int i = 0; i < cloud.fields.size(); ++i)
        {
          const ParticleFieldBase &f = cloud.fields[i];
          if (!f.description.output)
            continue;
          const unsigned int n = f.n_components();
          // vectors are written with three components, as VTK expects
          arrays.push_back(
            {f.description.name,
             f.integer() ? "Int32" : "Float64",
             n == 1 ? 1u : 3u,
             [&f, n](std::ostream &out, const unsigned int p) {
               if (n == 1)
                 {
                   // an int, or the stream writes a character
                   if (f.integer())
                     out << static_cast<long long>(f.component(p, 0)) << '\n';
                   else
                     out << f.component(p, 0) << '\n';
                   return;
                 }
               for (unsigned int c = 0; c < 3; ++c)
                 out << (c < n ? f.component(p, c) : 0.)
                     << (c < 2 ? ' ' : '\n');
             }});
          if (f.description.output_magnitude)
            arrays.push_back({f.description.name + "_magnitude",
                              "Float64",
                              1,
                              [&f](std::ostream &out, const unsigned int p) {
                                out << f.magnitude(p) << '\n';
                              }});
        }
      return arrays;
    }

    template <int dim>
    void
      write_piece(const std::string                            &file,
                  const ParticleCloud<dim>                     &cloud,
                  const std::vector<unsigned int>              &points,
                  const std::vector<std::vector<unsigned int>> &cells,
                  const std::vector<unsigned int>              &bodies,
                  const std::vector<std::uint8_t>              &types)
    {
      std::ofstream out(file);
      if (!out)
        throw std::runtime_error("cannot write output file '" + file + "'");
      out << std::setprecision(9);
      std::vector<unsigned int> local(cloud.size(),
                                      numbers::invalid_unsigned_int);
      for (unsigned int i = 0; i < points.size(); ++i)
        local[points[i]] = i;
      out << "<?xml version=\"1.0\"?>\n"
          << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
             "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
          << "<Piece NumberOfPoints=\"" << points.size()
          << "\" NumberOfCells=\"" << cells.size() << "\">\n";
      out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
             "format=\"ascii\">\n";
      for (const unsigned int p : points)
        write_vector<dim>(out, Tensor<1, dim>(cloud.position[p]));
      out << "</DataArray>\n</Points>\n<Cells>\n"
          << "<DataArray type=\"Int64\" Name=\"connectivity\" "
             "format=\"ascii\">\n";
      for (const auto &c : cells)
        {
          for (const unsigned int p : c)
            out << local[p] << ' ';
          out << '\n';
        }
      out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
             "format=\"ascii\">\n";
      std::size_t offset = 0;
      for (const auto &c : cells)
        out << (offset += c.size()) << '\n';
      out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
             "format=\"ascii\">\n";
      for (const auto t : types)
        out << static_cast<unsigned int>(t) << '\n';
      out << "</DataArray>\n</Cells>\n<CellData Scalars=\"body\">\n"
          << "<DataArray type=\"Int32\" Name=\"body\" format=\"ascii\">\n";
      for (const auto b : bodies)
        out << b << '\n';
      out
        << "</DataArray>\n</CellData>\n<PointData Vectors=\"displacement\">\n";
      for (const auto &array : point_arrays(cloud))
        {
          out << array.tag("DataArray") << " format=\"ascii\">\n";
          for (const unsigned int p : points)
            array.write(out, p);
          out << "</DataArray>\n";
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
      const std::vector<unsigned int>                      &cell_owner)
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

    std::string opened;
    if (n_ranks == 1)
      {
        write_piece(directory + "/" + name + ".vtu",
                    cloud,
                    points,
                    my_cells,
                    my_bodies,
                    my_types);
        opened = name + ".vtu";
      }
    else
      {
        const std::string piece =
          name + "." + Utilities::int_to_string(rank, 4) + ".vtu";
        write_piece(directory + "/" + piece,
                    cloud,
                    points,
                    my_cells,
                    my_bodies,
                    my_types);
        opened = name + ".pvtu";
        if (rank == 0)
          {
            std::ofstream out(directory + "/" + opened);
            out
              << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" "
                 "version=\"0.1\" byte_order=\"LittleEndian\">\n"
              << "<PUnstructuredGrid GhostLevel=\"0\">\n"
              << "<PPoints><PDataArray type=\"Float64\" "
                 "NumberOfComponents=\"3\"/></PPoints>\n"
              << "<PCellData Scalars=\"body\"><PDataArray type=\"Int32\" "
                 "Name=\"body\"/></PCellData>\n<PPointData>\n";
            for (const auto &array : point_arrays(cloud))
              out << array.tag("PDataArray") << "/>\n";
            out << "</PPointData>\n";
            for (unsigned int r = 0; r < n_ranks; ++r)
              out << "<Piece Source=\"" << name << "."
                  << Utilities::int_to_string(r, 4) << ".vtu\"/>\n";
            out << "</PUnstructuredGrid>\n</VTKFile>\n";
          }
      }
    if (rank == 0)
      {
        records.emplace_back(time, opened);
        std::ofstream pvd(directory + "/" + base + ".pvd");
        pvd << std::setprecision(12)
            << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" "
               "version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
        for (const auto &r : records)
          pvd << "<DataSet timestep=\"" << r.first
              << "\" group=\"\" part=\"0\" file=\"" << r.second << "\"/>\n";
        pvd << "</Collection>\n</VTKFile>\n";
      }
    return opened;
  }

  CsvWriter::CsvWriter(const MPI_Comm                  comm,
                       const std::string              &filename,
                       const std::vector<std::string> &columns,
                       const long long                 continue_after_step)
      : active(Utilities::MPI::this_mpi_process(comm) == 0)
      , n_columns(columns.size())
  {
    if (!active)
      return;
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
        const std::string tmp = filename + ".tmp";
        {
          std::ofstream kept(tmp);
          kept << header << '\n';
          while (std::getline(in, line))
            {
              const long long step = std::atoll(line.c_str());
              if (step > continue_after_step)
                break;
              kept << line << '\n';
            }
          if (!kept)
            throw std::runtime_error("cannot write '" + tmp + "'");
        }
        in.close();
        std::filesystem::rename(tmp, filename);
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
                               "'");
    out << std::setprecision(10);
  }

  void
    CsvWriter::write_row(const std::vector<double> &values)
  {
    if (!active)
      return;
    if (values.size() != n_columns)
      throw std::logic_error("CSV row has the wrong number of columns");
    for (std::size_t i = 0; i < values.size(); ++i)
      out << (i ? "," : "") << values[i];
    out << '\n' << std::flush;
  }

  template class VtuWriter<2>;
  template class VtuWriter<3>;
  template double
    von_mises(const SymmetricTensor<2, 2> &);
  template double
    von_mises(const SymmetricTensor<2, 3> &);
} // namespace pfem
