// fem's own contributions: the loads of the boundary conditions (point
// loads, tractions, follower pressures), the last terms of the residual.
#pragma once

#include <pfem/bodies/body.h>
#include <pfem/system/contribution.h>

#include <memory>
#include <vector>

namespace pfem
{
  /// Point loads (shared by the selected particles) and tractions (1/dim
  /// of a facet's force on each of its nodes), both fixed during Newton,
  /// and pressures on the free-surface facets whose nodes a pressure
  /// condition selects, which follow the iterate (the tangent (p t / dim)
  /// dA/du is not symmetric). `conditions` outlives the contribution.
  template <int dim>
  std::unique_ptr<SystemContribution<dim>>
    create_condition_loads(
      const std::vector<BoundaryCondition<dim>> &conditions);
} // namespace pfem
