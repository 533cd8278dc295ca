#include <pfem/fem/linear_solver.h>

#include <deal.II/lac/solver_control.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

namespace pfem
{
  namespace
  {
    std::map<std::string, LinearSolverInfo> &
      registry()
    {
      static std::map<std::string, LinearSolverInfo> solvers;
      return solvers;
    }
    std::mutex registry_mutex;
  } // namespace

  bool
    register_linear_solver(const LinearSolverInfo &info)
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    if (info.name.empty() || info.name.find_first_of("|,") != std::string::npos)
      throw std::logic_error("a linear solver's name must be non-empty and "
                             "hold no '|' or ',': '" +
                             info.name + "'");
    if (!info.create)
      throw std::logic_error("linear solver '" + info.name +
                             "' registered without create()");
    if (!registry().emplace(info.name, info).second)
      throw std::logic_error("linear solver '" + info.name +
                             "' registered twice");
    return true;
  }

  std::vector<LinearSolverInfo>
    registered_linear_solvers()
  {
    std::lock_guard<std::mutex>   lock(registry_mutex);
    std::vector<LinearSolverInfo> list;
    for (const auto &[name, info] : registry())
      list.push_back(info);
    std::stable_sort(list.begin(),
                     list.end(),
                     [](const LinearSolverInfo &a, const LinearSolverInfo &b) {
                       return a.order < b.order;
                     });
    return list;
  }

  const LinearSolverInfo &
    linear_solver_info(const std::string &name)
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    const auto                  it = registry().find(name);
    if (it == registry().end())
      throw std::invalid_argument("no linear solver is registered as '" + name +
                                  "'");
    return it->second;
  }

  LinearSolverChain::LinearSolverChain(const MPI_Comm     comm,
                                       const std::string &name,
                                       const std::any    &settings,
                                       const bool         fallback_to_direct)
  {
    const LinearSolverInfo &info = linear_solver_info(name);
    chosen                       = info.create(comm, settings);
    if (info.iterative && fallback_to_direct)
      fallback = linear_solver_info("direct").create(comm, std::any());
  }

  unsigned int
    LinearSolverChain::solve(const LinearSolveContext             &context,
                             const TrilinosWrappers::SparseMatrix &A,
                             TrilinosWrappers::MPI::Vector        &x,
                             const TrilinosWrappers::MPI::Vector  &b,
                             unsigned int                         &fallbacks)
  {
    try
      {
        return chosen->solve(context, A, x, b);
      }
    catch (const SolverControl::NoConvergence &e)
      {
        // Every rank's Krylov solve ends at the same iteration: the ranks
        // fall back together.
        if (!fallback)
          throw;
        ++fallbacks;
        fallback->solve(context, A, x, b);
        return e.last_step;
      }
  }

  void
    LinearSolverChain::new_step()
  {
    chosen->new_step();
    if (fallback)
      fallback->new_step();
  }

  void
    LinearSolverChain::end_step()
  {
    chosen->end_step();
    if (fallback)
      fallback->end_step();
  }
} // namespace pfem
