// The mechanics of one step (§2.4, Box 4 step 5): updated-Lagrangian
// implicit Newmark (Bossak-alpha) with full Newton-Raphson on the consistent
// tangent A = M/(beta dt^2) + K_mat + K_geo, Rayleigh damping, quasi-static
// mode, loads and prescribed motions. Its parts (doc/architecture.md, "The
// solver's parts"): the element terms (assembly.h), the contributions of
// the rooms above fem (contribution.h) and fem's loads (loads.h), summed
// into a LinearSystem (linear_system.h), iterated by the NewtonDriver
// (newton.h), solved by a registered linear solver (linear_solver.h).
#pragma once

#include <pfem/bodies/body.h>
#include <pfem/core/particle_cloud.h>
#include <pfem/fem/assembly.h>
#include <pfem/fem/linear_solver.h>
#include <pfem/fem/parameters.h>
#include <pfem/materials/material.h>
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/system/contribution.h>
#include <pfem/system/fe_space.h>
#include <pfem/system/step_input.h>
#include <pfem/system/step_result.h>

#include <functional>
#include <memory>
#include <vector>

namespace pfem
{
  /**
   * Solves one step on a given FE space. Holds no mesh state between steps
   * (the linear solver's caches aside: a direct solver's ordering).
   */
  template <int dim>
  class MechanicsSolver
  {
  public:
    MechanicsSolver(
      const MPI_Comm                                     comm,
      const std::vector<std::unique_ptr<Material<dim>>> &materials,
      const std::vector<BoundaryCondition<dim>>         &conditions,
      const TimeIntegrationParameters                   &time,
      const NewtonParameters                            &newton,
      const Tensor<1, dim>                              &gravity);
    ~MechanicsSolver();

    /// Solve the step t -> t + dt from the integration-point states at t.
    /// The cloud is not modified.
    StepResult<dim>
      solve_step(const StepInput<dim> &input) const;

    /// Acceleration at t = 0 from M a0 = f_ext - f_int - C v0 (prescribed
    /// components get zero), in result.acceleration; the energies of the
    /// initial state in the energy fields. input.dt is not read.
    StepResult<dim>
      initial_state(const StepInput<dim> &input) const;

    /// 2D: the thickness of the slab, m (default 1): element masses and
    /// forces and the surface loads are those of the whole thickness.
    void
      set_thickness(const double t)
    {
      thickness = t;
    }

    /// Called (on every rank together) before each Newton iteration of a
    /// step; when it returns true the step stops with result.abandoned.
    /// It must return the same on every rank.
    void
      set_stop_check(std::function<bool()> check)
    {
      stop_check = std::move(check);
    }

  private:
    /// A step (or the initial state) solved once; `secant`: the damage
    /// laws' secant tangent.
    StepResult<dim>
      do_solve(const StepInput<dim> &input,
               const bool            initial,
               const bool            secant = false) const;

    MPI_Comm                                           comm;
    const std::vector<std::unique_ptr<Material<dim>>> &materials;
    const std::vector<BoundaryCondition<dim>>         &conditions;
    TimeIntegrationParameters                          time_parameters;
    NewtonParameters                                   newton;
    double                                             thickness = 1.;
    std::function<bool()>                              stop_check;
    /// The element contributions chosen for the run (assembly.h): the
    /// internal force, inertia unless quasi-static, gravity if nonzero.
    std::vector<std::unique_ptr<CellContribution<dim>>> cell_terms;
    /// Newton/Linear solver and its fallback, kept from solve to solve.
    std::unique_ptr<LinearSolverChain> linear_solver;
  };
} // namespace pfem
