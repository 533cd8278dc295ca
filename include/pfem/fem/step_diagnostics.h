// What a solve tells about itself and asks of the mesh, apart from the
// mechanics: where the residual is largest (Newton/Log iterations) and the
// positions of the DoFs (a multigrid's near-null space).
#pragma once

#include <pfem/core/particle_cloud.h>
#include <pfem/system/fe_space.h>
#include <pfem/system/linear_system.h>

#include <deal.II/base/point.h>

#include <functional>
#include <string>
#include <vector>

namespace pfem
{
  /// "; largest at a particle of body B at x: R N": where the residual of
  /// the last assembly is largest on this rank's free DoFs (empty when no
  /// particle has a free DoF here).
  template <int dim>
  std::string
    largest_residual(const LinearSystem<dim>  &system,
                     const ParticleCloud<dim> &cloud,
                     const FESpace<dim>       &space);

  /// LinearSolveContext::dof_geometry of the space's owned DoFs: the
  /// position of each one's particle (z = 0 in 2D) and its component.
  template <int dim>
  std::function<void(std::vector<Point<3>> &, std::vector<unsigned int> &)>
    owned_dof_geometry(const FESpace<dim>       &space,
                       const ParticleCloud<dim> &cloud);
} // namespace pfem
