// The mechanics of one step (§2.4, Box 4 step 5): updated-Lagrangian
// implicit Newmark (Bossak-alpha) with full Newton-Raphson on the consistent
// tangent A = M/(beta dt^2) + K_mat + K_geo, Rayleigh damping, quasi-static
// mode, loads and prescribed motions, Trilinos linear solvers.
#pragma once

#include <pfem/bodies/body.h>
#include <pfem/contact/contact.h>
#include <pfem/core/particle_cloud.h>
#include <pfem/core/progress.h>
#include <pfem/fem/assembly.h>
#include <pfem/fem/direct_solver.h>
#include <pfem/fem/fe_space.h>
#include <pfem/fem/step_result.h>
#include <pfem/materials/material.h>
#include <pfem/meshing/alpha_shape_mesher.h>

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pfem
{
  /// Newmark / Bossak-alpha parameters and the quasi-static switch.
  struct TimeIntegrationParameters
  {
    bool   quasi_static = false;
    double beta         = 0.25;
    double gamma        = 0.5;
    double bossak_alpha = 0.;

    static void
      declare_parameters(ParameterHandler &prm);
    void
      parse_parameters(ParameterHandler &prm);
  };

  struct NewtonParameters
  {
    unsigned int max_iterations         = 25;
    double       residual_tolerance     = 1e-8;
    double       displacement_tolerance = 1e-8;
    std::string  linear_solver          = "direct";
    double       linear_tolerance       = 1e-6;
    unsigned int linear_max_iterations  = 2000;
    /// AMG setup = every iteration (else once per step)
    bool amg_every_iteration = false;
    /// Linear solver fallback = direct: a Krylov solve that does not
    /// converge is done again by the direct solver
    bool fallback_to_direct = true;
    /// Maximum correction halvings: a Newton correction whose iterate
    /// inverts an element is halved, at most this many times in a step
    unsigned int max_halvings = 4;
    /// Log iterations = true: each Newton iteration's residual, correction
    /// and Krylov iterations go to the run's log (StepResult::newton_log)
    bool log_iterations = false;

    static void
      declare_parameters(ParameterHandler &prm);
    void
      parse_parameters(ParameterHandler &prm);
  };

  /**
   * Solves one step on a given FE space. Holds no mesh state between steps.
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

    /// Solve the step t -> t + dt from the integration-point states at t
    /// (one per active cell, from the transfer room). The cloud is not
    /// modified.
    StepResult<dim>
      solve_step(const ParticleCloud<dim>                   &cloud,
                 const MeshTopology<dim>                    &topology,
                 const FESpace<dim>                         &space,
                 const std::vector<MaterialPointState<dim>> &old_states,
                 const double                                time,
                 const double                                dt,
                 const std::vector<ContactElement<dim>>     &contact = {},
                 const unsigned int active_set_iterations            = 8) const;

    /// Acceleration at t = 0 from M a0 = f_ext - f_int - C v0 (prescribed
    /// components get zero), in result.acceleration; the energies of the
    /// initial state in the energy fields.
    StepResult<dim>
      initial_state(const ParticleCloud<dim>                   &cloud,
                    const MeshTopology<dim>                    &topology,
                    const FESpace<dim>                         &space,
                    const std::vector<MaterialPointState<dim>> &states,
                    const double                                time,
                    const std::vector<ContactElement<dim>> &contact = {}) const;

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
    double                thickness = 1.;
    std::function<bool()> stop_check;
    StepResult<dim>
      do_solve(const ParticleCloud<dim>                   &cloud,
               const MeshTopology<dim>                    &topology,
               const FESpace<dim>                         &space,
               const std::vector<MaterialPointState<dim>> &old_states,
               const double                                time,
               const double                                dt,
               const bool                                  initial,
               const std::vector<ContactElement<dim>>     &contact,
               const unsigned int active_set_iterations) const;

    MPI_Comm                                           comm;
    const std::vector<std::unique_ptr<Material<dim>>> &materials;
    const std::vector<BoundaryCondition<dim>>         &conditions;
    TimeIntegrationParameters                          time_parameters;
    NewtonParameters                                   newton;
    Tensor<1, dim>                                     gravity;
    /// The element contributions chosen for the run (assembly.h): the
    /// internal force, inertia unless quasi-static, gravity if nonzero.
    std::vector<std::unique_ptr<CellContribution<dim>>> cell_terms;
    /// Linear solver = direct: the factorization's ordering, kept from
    /// solve to solve while the sparsity pattern is the same.
    mutable std::unique_ptr<SparseDirectSolver> direct_solver;
  };
} // namespace pfem
