// Gmsh geometry files (.geo) meshed by pfem itself through the Gmsh API
// (Debian's libgmsh-dev), so that a paper-size 3D body is a few lines of
// .geo in the repository and its mesh size an input entry. The mesh goes
// through a temporary ASCII file in format 4.1 and read_gmsh, so that a
// meshed .geo and the .msh that `gmsh -3 file.geo` writes are read by the
// same code and give the same particles.
#include <pfem/geometry/initial_mesh.h>

#include <gmsh.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pfem
{
  namespace
  {
    /// The Gmsh library holds one global model: one mesh at a time.
    std::mutex gmsh_mutex;

    /// A temporary file (created empty) in the system's temporary
    /// directory, removed on scope exit.
    class TemporaryFile
    {
    public:
      explicit TemporaryFile(const std::string &extension = ".msh")
      {
        std::string name = (std::filesystem::temp_directory_path() /
                            ("pfem-geo-XXXXXX" + extension))
                             .string();
        std::vector<char> buffer(name.begin(), name.end());
        buffer.push_back('\0');
        const int fd = mkstemps(buffer.data(), extension.size());
        if (fd < 0)
          throw std::runtime_error(
            "cannot create a temporary file for Gmsh in " +
            std::filesystem::temp_directory_path().string());
        close(fd);
        path = buffer.data();
      }
      ~TemporaryFile()
      {
        std::error_code ignored;
        std::filesystem::remove(path, ignored);
      }
      std::string path;
    };
  } // namespace

  template <int dim>
  InitialMesh<dim>
    mesh_gmsh_geometry(const std::string         &filename,
                       const GmshGeometryOptions &options)
  {
    const std::lock_guard<std::mutex> lock(gmsh_mutex);
    TemporaryFile                     msh;
    // The parameters: a wrapper .geo that defines them and includes the
    // file (its DefineConstant keeps a value defined before). Gmsh's own
    // -setnumber would do the same but keeps the numbers after
    // gmsh::finalize(), for the next body's .geo too.
    TemporaryFile wrapper(".geo");
    std::string   file = filename;
    if (!options.parameters.empty())
      {
        std::ofstream out(wrapper.path);
        out << std::setprecision(17);
        for (const auto &[name, value] : options.parameters)
          out << name << " = " << value << ";\n";
        out << "Include \"" << std::filesystem::absolute(filename).string()
            << "\";\n";
        if (!out)
          throw std::runtime_error("cannot write " + wrapper.path);
        file = wrapper.path;
      }
    gmsh::initialize(0, nullptr, false);
    std::string error;
    try
      {
        gmsh::option::setNumber("General.Terminal", 0);
        gmsh::option::setNumber("General.NumThreads", 1);
        gmsh::option::setNumber("Mesh.MaxNumThreads1D", 1);
        gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
        gmsh::option::setNumber("Mesh.MaxNumThreads3D", 1);
        gmsh::open(file);
        if (options.mesh_size > 0.)
          gmsh::option::setNumber("Mesh.MeshSizeMax", options.mesh_size);
        gmsh::option::setNumber("Mesh.MeshSizeFactor", options.size_factor);
        gmsh::model::mesh::generate(dim);
        gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
        gmsh::option::setNumber("Mesh.Binary", 0);
        gmsh::write(msh.path);
      }
    catch (const std::string &message)
      {
        error = message;
      }
    catch (const std::exception &e)
      {
        error = e.what();
      }
    catch (...)
      {
        gmsh::logger::getLastError(error);
        if (error.empty())
          error = "unknown Gmsh error";
      }
    gmsh::finalize();
    if (!error.empty())
      throw std::runtime_error("Gmsh could not mesh " + filename + ": " +
                               error);
    try
      {
        return read_gmsh<dim>(msh.path);
      }
    catch (const std::runtime_error &e)
      {
        throw std::runtime_error("the mesh Gmsh made of " + filename +
                                 " is not usable: " + e.what());
      }
  }

  template InitialMesh<2>
    mesh_gmsh_geometry<2>(const std::string &, const GmshGeometryOptions &);
  template InitialMesh<3>
    mesh_gmsh_geometry<3>(const std::string &, const GmshGeometryOptions &);
} // namespace pfem
