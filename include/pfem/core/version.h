// What a binary is: pfem's version, the git commit it was built from, and
// the versions of the libraries it was built with (pfem --version, the
// re-runnable copy of a run's input).
#pragma once

#include <string>

namespace pfem
{
  /// "pfem 0.1.0 (git 3dc8322a1b2c)"; "-dirty" after the commit when the
  /// tree had uncommitted changes, "unknown" outside a git checkout.
  std::string
    version_line();

  /// One line per library: deal.II, Trilinos, CGAL, PETSc and HDF5 as
  /// built with, the MPI library as it runs (MPI_Get_library_version).
  std::string
    library_versions();
} // namespace pfem
