// §4.3, Eqs. (28)-(29) at d = 1: the release of surface particles whose
// elements are all broken. The first resident of the excavation room; the
// wear and excavation laws (Eqs. 22-27) join it.
#pragma once

#include <pfem/core/particle_cloud.h>
#include <pfem/materials/material.h>
#include <pfem/system/fe_space.h>
#include <pfem/system/step_result.h>

#include <memory>
#include <vector>

namespace pfem
{
  /// Each particle's share of the mesh volume: sum of V_e / (dim + 1) over
  /// the elements around it, in the particles' current positions, m^dim.
  /// Sums to the volume of the mesh.
  template <int dim>
  std::vector<double>
    tributary_volumes(const ParticleCloud<dim> &cloud,
                      const FESpace<dim>       &space);

  /// §4.3: the particles a solved step releases. A particle is released
  /// when its law has damage, it lies on the free surface, it is not
  /// prescribed, not released already (ReleaseMarks, which must be
  /// declared on the cloud), and every element around it ends
  /// the step with d >= its law's Release damage: it then carries no load
  /// (its own d, the largest of its elements', says less). The same list
  /// on every rank.
  template <int dim>
  std::vector<unsigned int>
    damage_released_particles(
      const StepResult<dim>                             &result,
      const FESpace<dim>                                &space,
      const ParticleCloud<dim>                          &cloud,
      const std::vector<std::unique_ptr<Material<dim>>> &materials);

} // namespace pfem
