// Which boundary condition drives each body: the first rigid-motion
// condition that selects particles of it (a cutting head, a pick, a disc).
// Shared by the step modules that report per driven body (machine) and per
// tool (excavation's tool-change prediction).
#pragma once
#include <pfem/bodies/body.h>
#include <pfem/core/particle_cloud.h>

#include <vector>

namespace pfem
{
  /// For each of n_bodies bodies the index of its drive in conditions, -1
  /// for a body no rigid motion moves.
  template <int dim>
  std::vector<int>
    drive_conditions(const std::vector<BoundaryCondition<dim>> &conditions,
                     const ParticleCloud<dim>                  &cloud,
                     const unsigned int                         n_bodies)
  {
    std::vector<int> drive(n_bodies, -1);
    for (unsigned int c = 0; c < conditions.size(); ++c)
      if (conditions[c].type == ConditionType::rigid_motion)
        for (unsigned int p = 0; p < cloud.size(); ++p)
          if (drive[cloud.body[p]] < 0 && conditions[c].selects(cloud, p))
            drive[cloud.body[p]] = c;
    return drive;
  }
} // namespace pfem
