// Bodies that overlap at the start: a particle of one body inside the
// initial mesh of another. The bodies would pass through each other (the
// contact detection sees surfaces, not volumes), so setup refuses them.
#pragma once

#include <pfem/core/particle_cloud.h>

#include <array>
#include <string>
#include <vector>

namespace pfem
{
  template <int dim>
  struct Interpenetration
  {
    unsigned int n_inside    = 0; ///< particles inside another body; 0: none
    unsigned int inside_body = 0, host_body = 0; ///< of the deepest one
    Point<dim>   point;                          ///< the deepest particle
    double       depth = 0.; ///< its distance to the host's nearest surface
                             ///< particle, m
  };

  /**
   * Every particle of one body that lies strictly inside an element of
   * another body's initial mesh (`cells`: cloud indices; barycentric
   * coordinates all above 1e-6, so that a particle on the other's surface,
   * a body resting on another, is not inside). Returns the count and the
   * deepest such particle.
   */
  template <int dim>
  Interpenetration<dim>
    find_interpenetration(
      const ParticleCloud<dim>                             &cloud,
      const std::vector<std::array<unsigned int, dim + 1>> &cells);
} // namespace pfem

namespace pfem
{
  template <int dim>
  struct BoundaryCondition;

  /**
   * A rigid-body motion of `body` that its constraints leave free: the
   * displacement modes (dim translations, dim (dim - 1) / 2 rotations about
   * its centroid) are evaluated at every constrained component of its
   * particles; a mode with a zero there (a zero eigenvalue of their Gram
   * matrix, relative 1e-10 of the largest) is free, and a quasi-static
   * system with it is singular. Returns its description ("a translation
   * along (1, 0)", "a rotation about z") or an empty string when the body
   * is held.
   */
  template <int dim>
  std::string
    free_rigid_motion(const ParticleCloud<dim>                  &cloud,
                      const std::vector<BoundaryCondition<dim>> &conditions,
                      const unsigned int                         body);
} // namespace pfem
