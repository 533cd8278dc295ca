// A row of a Trilinos (Epetra) matrix with global column indices: what the
// direct solvers (direct_solver.cc) and the copy into PETSc for hypre
// (hypre_solver.cc) read from the assembled matrix.
#pragma once

#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>

#include <vector>

namespace pfem
{
  namespace fem_internal
  {
    /// Row i (local) of M: its entries (returned, M's storage) and their
    /// global column indices (in `columns`, resized to the row's length).
    template <typename Index>
    const double *
      global_row(const Epetra_CrsMatrix &M,
                 const int               i,
                 std::vector<Index>     &columns)
    {
      int     length  = 0;
      double *entries = nullptr;
      int    *local   = nullptr;
      M.ExtractMyRowView(i, length, entries, local);
      columns.resize(length);
      for (int k = 0; k < length; ++k)
        columns[k] = M.ColMap().GID(local[k]);
      return entries;
    }
  } // namespace fem_internal
} // namespace pfem
