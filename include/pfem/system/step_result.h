// What one converged (or failed) step of the mechanics solver delivers
// (end of Box 4 step 5). Its own header, so that transfer, contact and the
// step modules read it without the solver.
#pragma once

#include <pfem/core/particle_cloud.h>
#include <pfem/core/progress.h>
#include <pfem/materials/material.h>

#include <string>
#include <vector>

namespace pfem
{
  /// What a step computed (all on every rank).
  template <int dim>
  struct StepResult
  {
    bool        converged = false;
    std::string failure; ///< why not
    /// Newton stopped at a stop signal (MechanicsSolver::set_stop_check):
    /// not a failure, the step is to be abandoned, not cut.
    bool abandoned = false;
    /// The failure does not depend on the time step
    /// (UnrecoverableStepError): the run stops instead of cutting it.
    bool         cut_cannot_help   = false;
    unsigned int newton_iterations = 0;
    /// Iterations of the Krylov solver summed over the step's Newton
    /// iterations (cg-amg, gmres-amg; 0 for the direct solvers).
    unsigned int linear_iterations = 0;
    /// Krylov solves of the step that did not converge and were done
    /// again by the direct solver (Newton/Linear solver fallback).
    unsigned int linear_fallbacks = 0;
    /// Newton corrections halved because the iterate inverted an element
    /// (Newton/Maximum correction halvings).
    unsigned int newton_halvings = 0;
    /// Corrections halved by the line search (Newton/Line search halvings).
    unsigned int newton_line_searches = 0;
    /// With Newton/Log iterations: one line per Newton iteration of the
    /// step (of a failed try too), for the run's log.
    std::vector<std::string> newton_log;
    /// Per particle (zero for particles not in the mesh).
    std::vector<Tensor<1, dim>> delta_u, velocity, acceleration;
    /// Per active cell: state at t (interpolated) and at t + dt.
    std::vector<MaterialPointState<dim>> old_states, new_states;
    /// Per active cell: volume at t, m^dim.
    std::vector<double> cell_volume;
    /// Per active cell: whether this rank owns it.
    std::vector<bool> cell_owned;
    /// Per active cell: sym grad of the step's displacement increment.
    std::vector<SymmetricTensor<2, dim>> strain_increment;
    /// Reaction force on the particles of each boundary condition, N.
    std::vector<Tensor<1, dim>> reactions;
    double                      kinetic_energy = 0.; ///< at t + dt, J
    double                      strain_energy  = 0.; ///< at t + dt, J
    /// Strain energy of the state at t on the step's mesh (the first
    /// assembly, at du = 0 in a step), J: against the last step's
    /// strain_energy, what remeshing and the transfer changed.
    double start_strain_energy = 0.;
    /// Dissipated by the material laws over the step (damage growth), J.
    double dissipated_energy = 0.;
    double mass              = 0.; ///< of the meshed bodies, kg
    double external_power    = 0.; ///< loads . velocity at t + dt, W
    /// Work of the loads over the step, (F(t) + F(t + dt)) / 2 . du, J:
    /// exact for loads linear in time on a linear response (the
    /// quasi-static energy balance).
    double external_work_increment = 0.;
    /// Per particle at t + dt, the reaction at its constrained DoFs (the
    /// force its fixed, displacement, velocity or rigid-motion condition
    /// exerts on it; zero elsewhere), N: with delta_u, the work of the
    /// prescribed motions.
    std::vector<Tensor<1, dim>> particle_reaction;
    /// Gravity potential -int rho g.x dV at t + dt, J.
    double gravity_energy = 0.;
    /// Energy stored in the normal contact law (Eq. 11) at t + dt, J.
    double contact_energy = 0.;
    /// Contact elements whose state (open / stick / slip) changed in the
    /// last Newton iteration (0 when the active set was stable).
    unsigned int active_set_changes = 0;
    /// Newton iterations in which the contact active set changed.
    unsigned int active_set_iterations = 0;
    /// True when the step was accepted on the residual with the active set
    /// still changing (Contact/Active set iterations reached).
    bool        active_set_unstable = false;
    StepTimings timings;
  };
} // namespace pfem
