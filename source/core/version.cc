#include <pfem/core/version.h>

#include <deal.II/base/config.h>

#include <CGAL/version.h>
#include <H5public.h>
#include <Trilinos_version.h>
#include <mpi.h>
#include <petscversion.h>

#include <sstream>

namespace pfem
{
  namespace version_internal
  {
    // build/pfem_commit.cc (cmake/pfem_version.cmake)
    extern const char *const version;
    extern const char *const commit;
  } // namespace version_internal

  namespace
  {
#define PFEM_STRING_OF(x) #x
#define PFEM_STRING(x) PFEM_STRING_OF(x)

    /// The first line of the MPI library's own version text.
    std::string
      mpi_library()
    {
      char text[MPI_MAX_LIBRARY_VERSION_STRING] = {};
      int  length                               = 0;
      if (MPI_Get_library_version(text, &length) != MPI_SUCCESS)
        return "unknown";
      std::string s(text, length);
      const auto  end = s.find_first_of("\n,");
      return s.substr(0, end);
    }
  } // namespace

  std::string
    version_line()
  {
    return std::string("pfem ") + version_internal::version + " (git " +
           version_internal::commit + ")";
  }

  std::string
    library_versions()
  {
    std::ostringstream out;
    out << "deal.II " << DEAL_II_PACKAGE_VERSION << "\n"
        << "Trilinos " << TRILINOS_VERSION_STRING << "\n"
        << "CGAL " << PFEM_STRING(CGAL_VERSION) << "\n"
        << "PETSc " << PETSC_VERSION_MAJOR << "." << PETSC_VERSION_MINOR << "."
        << PETSC_VERSION_SUBMINOR << "\n"
        << "HDF5 " << H5_VERS_MAJOR << "." << H5_VERS_MINOR << "."
        << H5_VERS_RELEASE << "\n"
        << "MPI " << mpi_library() << "\n";
    return out.str();
  }
#undef PFEM_STRING
#undef PFEM_STRING_OF
} // namespace pfem
