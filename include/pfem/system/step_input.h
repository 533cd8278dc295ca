// What one solve of the mechanics needs (Box 4 step 5): the step's mesh,
// the integration-point states at t, the time and the contributions the
// rooms above fem add for this step. Its own header, so that a room that
// writes a contribution reads it without the solver.
#pragma once

#include <pfem/core/particle_cloud.h>
#include <pfem/materials/material.h>

#include <vector>

namespace pfem
{
  template <int dim>
  struct MeshTopology;
  template <int dim>
  class FESpace;
  template <int dim>
  class SystemContribution;

  template <int dim>
  struct StepInput
  {
    const ParticleCloud<dim> *cloud    = nullptr;
    const MeshTopology<dim>  *topology = nullptr;
    const FESpace<dim>       *space    = nullptr;
    /// Integration-point state at t, one per active cell of the space
    /// (the transfer room's).
    const std::vector<MaterialPointState<dim>> *old_states = nullptr;
    double                                      time       = 0.; ///< t, s
    double                                      dt         = 0.; ///< s
    /// The terms of other rooms (contact, a step module's), summed after
    /// the element terms and before fem's loads, in this order. Owned by
    /// their rooms; they live until the solve returns.
    std::vector<SystemContribution<dim> *> contributions;
    /// Newton iterations in which a contribution's state (the contact
    /// active set) may still change before a step is accepted on its
    /// residual alone (Contact/Active set iterations).
    unsigned int active_set_iterations = 8;
    /// How many times this step was cut already (0: its first try). The
    /// solver falls back to the damage laws' secant tangent on a first try
    /// only, so that a step that fails with both costs one more solve, not
    /// one more at every cut.
    unsigned int cuts = 0;
  };
} // namespace pfem
