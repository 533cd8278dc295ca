// What the plane-strain module (source/postprocess/plane_strain_stress.cc)
// lends for the output: the out-of-plane stress of plane strain, per
// particle, as a type (ModelDescription::parts), so that io reads no field
// by its name.
#pragma once

#include <pfem/core/particle_cloud.h>

#include <vector>

namespace pfem
{
  template <int dim>
  class OutOfPlaneStress
  {
  public:
    virtual ~OutOfPlaneStress() = default;
    /// sigma_zz of every particle of the cloud, Pa (2D plane strain; 0 in
    /// plane stress).
    virtual const std::vector<double> &
      stress_zz(const ParticleCloud<dim> &cloud) const = 0;
  };
} // namespace pfem
