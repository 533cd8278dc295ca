// Work that rank 0 alone does (writing a file, taking a lock) but whose
// failure must stop every rank: no rank may wait at the next collective
// call for a peer that has left.
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/base/mpi.templates.h>

#include <stdexcept>
#include <string>

namespace pfem
{
  /// Runs work() on rank 0; its exception, if any, is thrown on every rank
  /// as std::runtime_error with the same message.
  template <typename Work>
  void
    run_on_root(const MPI_Comm comm, const Work &work)
  {
    std::string error;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      try
        {
          work();
        }
      catch (const std::exception &e)
        {
          error = e.what();
        }
    error = dealii::Utilities::MPI::broadcast(comm, error, 0);
    if (!error.empty())
      throw std::runtime_error(error);
  }

  /// The same for work that returns a string: every rank gets rank 0's.
  template <typename Work>
  std::string
    on_root_collectively(const MPI_Comm comm, const Work &work)
  {
    std::string result;
    run_on_root(comm, [&]() { result = work(); });
    return dealii::Utilities::MPI::broadcast(comm, result, 0);
  }
} // namespace pfem
