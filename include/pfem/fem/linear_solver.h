// The linear solvers of the Newton system, as a registry (the way
// materials are selected by name): each solver is one file that registers
// its name, its documentation, whether it is iterative, its own parameters
// (if any) and how to make it, with
//
//   PFEM_REGISTER_LINEAR_SOLVER(info)
//
// Newton/Linear solver selects one by name; the entry's pattern and
// documentation are made from the registry. The fallback is one rule
// (LinearSolverChain): an iterative solve that does not converge
// (SolverControl::NoConvergence) is done again by the solver named
// "direct" when Newton/Linear solver fallback = direct.
#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <any>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pfem
{
  using namespace dealii;

  /// What a solver may read besides the matrix: the settings of
  /// Newton's iterative solves and the geometry of the DoFs (the
  /// near-null space of a multigrid).
  struct LinearSolveContext
  {
    /// Relative residual reduction of an iterative solve.
    double tolerance = 1e-6;
    /// Iterations of an iterative solve.
    unsigned int max_iterations = 2000;
    /// Rebuild a preconditioner at every solve (else once per step).
    bool setup_every_solve = false;
    /// The unknowns per node (dim); a node's DoFs are consecutive.
    unsigned int block_size = 1;
    /// The first solve of a step (a new matrix pattern may come).
    bool first_of_step = true;
    /// Per owned DoF (in the order of the owned IndexSet): the position
    /// of its node (x, y[, z]) and its component. Filled on demand by
    /// dof_geometry (the rigid-body modes of ML).
    std::function<void(std::vector<Point<3>> &, std::vector<unsigned int> &)>
      dof_geometry;
  };

  class LinearSolver
  {
  public:
    virtual ~LinearSolver() = default;
    /// x = A^-1 b (collective). Returns the iterations of an iterative
    /// solver (0 for a direct one). An iterative solve that does not
    /// converge throws SolverControl::NoConvergence (with its last
    /// iteration); any other failure another exception.
    virtual unsigned int
      solve(const LinearSolveContext             &context,
            const TrilinosWrappers::SparseMatrix &A,
            TrilinosWrappers::MPI::Vector        &x,
            const TrilinosWrappers::MPI::Vector  &b) = 0;
    /// A new time step begins: forget what belongs to the last step's
    /// matrices (a preconditioner), keep what survives (an ordering).
    virtual void
      new_step()
    {
    }
    /// The step's matrices are about to go: release what references them.
    virtual void
      end_step()
    {
    }
  };

  /// A registered solver.
  struct LinearSolverInfo
  {
    /// The value of Newton/Linear solver (no '|' or ',').
    std::string name;
    /// Its part of the entry's documentation.
    std::string description;
    /// Iterative: the fallback rule applies to it.
    bool iterative = false;
    /// Place in the entry's list of names (then by name).
    int order = 100;
    /// Its own entries, in subsection Newton (may be empty).
    std::function<void(ParameterHandler &)> declare_parameters;
    /// Read them (in subsection Newton) into what create() gets (may be
    /// empty: no entries of its own).
    std::function<std::any(ParameterHandler &)> parse_parameters;
    /// Make one, with what parse_parameters read.
    std::function<std::unique_ptr<LinearSolver>(const MPI_Comm,
                                                const std::any &)>
      create;
  };

  /// The LinearSolverInfo of a solver without entries of its own:
  /// `make(comm)` makes one.
  template <typename Make>
  LinearSolverInfo
    solver_without_entries(const std::string &name,
                           const int          order,
                           const bool         iterative,
                           const std::string &description,
                           const Make        &make)
  {
    LinearSolverInfo info;
    info.name        = name;
    info.order       = order;
    info.iterative   = iterative;
    info.description = description;
    info.create      = [make](const MPI_Comm comm, const std::any &) {
      return std::unique_ptr<LinearSolver>(make(comm));
    };
    return info;
  }

  /// Adds a solver to the registry (the macro calls it); throws
  /// std::logic_error on a duplicate name. Returns true.
  bool
    register_linear_solver(const LinearSolverInfo &info);
  /// Every registered solver, by order and name (the entry's pattern).
  std::vector<LinearSolverInfo>
    registered_linear_solvers();
  /// The solver of that name; throws std::invalid_argument when none.
  const LinearSolverInfo &
    linear_solver_info(const std::string &name);

  /**
   * The solver of a run and its fallback, as one: solve() calls the
   * chosen solver and, when it is iterative and did not converge, the
   * direct one (counted in fallbacks).
   */
  class LinearSolverChain
  {
  public:
    /// `settings`: what the solver's parse_parameters read.
    LinearSolverChain(const MPI_Comm     comm,
                      const std::string &name,
                      const std::any    &settings,
                      const bool         fallback_to_direct);
    unsigned int
      solve(const LinearSolveContext             &context,
            const TrilinosWrappers::SparseMatrix &A,
            TrilinosWrappers::MPI::Vector        &x,
            const TrilinosWrappers::MPI::Vector  &b,
            unsigned int                         &fallbacks);
    void
      new_step();
    void
      end_step();

  private:
    std::unique_ptr<LinearSolver> chosen, fallback;
  };
} // namespace pfem

#define PFEM_LINEAR_SOLVER_CONCAT_(a, b) a##b
#define PFEM_LINEAR_SOLVER_CONCAT(a, b) PFEM_LINEAR_SOLVER_CONCAT_(a, b)
/// Registers a LinearSolverInfo when the library is loaded (one per line).
#define PFEM_REGISTER_LINEAR_SOLVER(info)                                 \
  namespace                                                               \
  {                                                                       \
    const bool PFEM_LINEAR_SOLVER_CONCAT(pfem_linear_solver_, __LINE__) = \
      ::pfem::register_linear_solver(info);                               \
  }
