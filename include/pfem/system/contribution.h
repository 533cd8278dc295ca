// The seam of the solver (doc/architecture.md, "The solver's parts"): a
// term of the step's equations that is not an element term -- contact,
// loads, a step module's term -- adds its residual and tangent to the
// LinearSystem through this interface. fem sums the element terms
// (assembly.h), then the contributions of StepInput::contributions (the
// rooms above fem: contact, step modules), then its own loads (pressure,
// point loads, tractions), in that order, without knowing what they are.
//
// A room above fem writes a class derived from SystemContribution and hands
// it to the solve of each step: a step module through its
// add_contributions hook (core/step_module.h).
#pragma once

#include <pfem/materials/material.h>
#include <pfem/system/linear_system.h>
#include <pfem/system/step_input.h>
#include <pfem/system/step_kind.h>

#include <deal.II/lac/vector.h>

#include <vector>

namespace pfem
{
  /// What every hook of a contribution sees: the solve's input and the
  /// kind of solve.
  template <int dim>
  struct StepView
  {
    const StepInput<dim> &input;
    const StepKind       &kind;
    /// The time the iterate is at (t + dt; t for the initial state), s.
    double t_new = 0.;
    /// 2D: the slab's thickness (1 in 3D), m: forces and energies are
    /// those of the whole thickness.
    double thickness = 1.;
  };

  /// The external forces of a step on every DoF (replicated), for the
  /// residual's reference, the power and the work of the step.
  struct ExternalForces
  {
    /// F(t) on the configuration at t (the work of the step).
    Vector<double> at_start;
    /// F(t + dt) that does not depend on the iterate (point loads,
    /// tractions): added to the residual by whoever puts it here.
    Vector<double> fixed;
    /// F(t + dt) at the last assembly's iterate (follower loads); reset to
    /// zero before every assembly.
    Vector<double> follower;
    /// F(t + dt) at the start of the iterate (du = 0): the scale of the
    /// external forces.
    Vector<double> follower_start;

    void
      reinit(const types::global_dof_index n_dofs)
    {
      at_start.reinit(n_dofs);
      fixed.reinit(n_dofs);
      follower.reinit(n_dofs);
      follower_start.reinit(n_dofs);
    }
  };

  /**
   * One term of the step's residual R(du) = f_int + f_inertia + f_damping
   * - f_ext and its tangent dR/d(du). The hooks are called on every rank
   * together; a contribution adds the rows this rank owns
   * (LinearSystem::owns) and throws std::runtime_error when it cannot be
   * evaluated (the step then fails and is retried with a smaller time
   * step).
   */
  template <int dim>
  class SystemContribution
  {
  public:
    virtual ~SystemContribution() = default;

    /// Once per solve, first: the forces that do not depend on the
    /// iterate (at t and t + dt).
    virtual void
      setup(const StepView<dim> &, ExternalForces &)
    {
    }

    /// Once per solve, before the matrix is made: the groups of particles
    /// whose DoFs the term couples (each with each), beyond those of the
    /// body elements.
    virtual void
      add_couplings(const StepView<dim> &, Couplings &) const
    {
    }

    /// Once per solve: change the integration-point states at t that the
    /// element terms read (per active cell; `owned` says which cells this
    /// rank evaluates).
    virtual void
      prepare_cell_states(const StepView<dim> &,
                          const std::vector<bool> &,
                          std::vector<MaterialPointState<dim>> &) const
    {
    }

    /// At every assembly: add the residual at the iterate du (all DoFs,
    /// replicated) and, with_matrix, the tangent.
    virtual void
      assemble(const StepView<dim>  &view,
               const Vector<double> &du,
               const bool            with_matrix,
               LinearSystem<dim>    &system,
               ExternalForces       &forces) = 0;

    /// Elements whose state (open / stick / slip) changed in the last
    /// assembly: Newton does not accept a step while this is nonzero
    /// (Box 4 step 5h), up to StepInput::active_set_iterations.
    virtual unsigned int
      state_changes() const
    {
      return 0;
    }

    /// Energy stored in the term's law at the last assembly, J (the same
    /// on every rank): StepResult::contact_energy sums them.
    virtual double
      energy() const
    {
      return 0.;
    }
  };
} // namespace pfem
