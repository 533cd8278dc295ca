// What a solve tells about itself and asks of the mesh, apart from the
// mechanics: where the residual is largest (Newton/Log iterations), the
// assembled tangent against differences of the residual (Newton/Check
// tangent) and the positions of the DoFs (a multigrid's near-null space).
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

  /// The parts of an assembly the tangent check differentiates one at a
  /// time: everything, the element terms alone, the contributions alone.
  enum class AssemblyPart
  {
    all,
    elements,
    contributions
  };

  /**
   * Newton/Check tangent: the columns of the assembled tangent for the free
   * DoFs of the particle where the residual of the last assembly is
   * largest, against differences of the residual (du of that DoF moved by
   * +-h, `assemble(part)` called at each, for the whole assembly, the
   * element terms and the contributions in turn). Per entry the nearest of
   * the central, forward and backward differences counts: a switch of
   * state (damage loading, stick/slip) within h on one side leaves the
   * other on the tangent's branch, while a term the tangent misses differs
   * from all three. The text says, for
   * each part, the largest |K e_j - dR/du_j| over the free rows relative to
   * the largest entry of the whole tangent's column, and the particle of
   * that row. du is
   * left as it was; the caller assembles again at it. One rank only (on
   * more it says so and checks nothing).
   */
  template <int dim>
  std::string
    tangent_check(LinearSystem<dim>                       &system,
                  const ParticleCloud<dim>                &cloud,
                  const FESpace<dim>                      &space,
                  Vector<double>                          &du,
                  const double                             h,
                  const std::function<bool(AssemblyPart)> &assemble,
                  const MPI_Comm                           comm);

  /// LinearSolveContext::dof_geometry of the space's owned DoFs: the
  /// position of each one's particle (z = 0 in 2D) and its component.
  template <int dim>
  std::function<void(std::vector<Point<3>> &, std::vector<unsigned int> &)>
    owned_dof_geometry(const FESpace<dim>       &space,
                       const ParticleCloud<dim> &cloud);
} // namespace pfem
