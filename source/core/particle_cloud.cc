#include <pfem/core/particle_cloud.h>

#include <deal.II/base/exceptions.h>

namespace pfem
{
  template <int dim>
  unsigned int
    ParticleCloud<dim>::add_core_particle(const Point<dim>  &x,
                                          const unsigned int body_id,
                                          const unsigned int material_id,
                                          const double       h)
  {
    position.push_back(x);
    initial_position.push_back(x);
    displacement.emplace_back();
    velocity.emplace_back();
    acceleration.emplace_back();
    stress.emplace_back();
    strain.emplace_back();
    deformation_gradient.push_back(unit_symmetric_tensor<dim>());
    internal.push_back(InternalVariables{});
    body.push_back(body_id);
    material.push_back(material_id);
    boundary_mask.push_back(0u);
    id.push_back(next_id++);
    alpha_size.push_back(h);
    normal.emplace_back();
    flags.push_back(0u);
    return size() - 1;
  }

  template <int dim>
  unsigned int
    ParticleCloud<dim>::add_interpolated_particle(
      const std::vector<unsigned int> &parents,
      const std::vector<double>       &weights)
  {
    Assert(!parents.empty() && parents.size() == weights.size(),
           ExcMessage("interpolation needs one weight per parent"));
    const unsigned int p0 = parents[0];
    Point<dim>         x;
    for (unsigned int k = 0; k < parents.size(); ++k)
      x += weights[k] * position[parents[k]];
    const unsigned int i = add_core_particle(x, body[p0], material[p0], 0.);
    fields.push_combination(parents, weights);
    // push_back above may have reallocated: index only from here on.
    initial_position[i]     = Point<dim>();
    deformation_gradient[i] = Tensor<2, dim>();
    for (unsigned int k = 0; k < parents.size(); ++k)
      {
        const unsigned int p = parents[k];
        const double       w = weights[k];
        initial_position[i] += w * initial_position[p];
        displacement[i] += w * displacement[p];
        velocity[i] += w * velocity[p];
        acceleration[i] += w * acceleration[p];
        stress[i] += w * stress[p];
        strain[i] += w * strain[p];
        deformation_gradient[i] += w * deformation_gradient[p];
        for (unsigned int q = 0; q < n_internal_variables; ++q)
          internal[i][q] += w * internal[p][q];
        alpha_size[i] += w * alpha_size[p];
      }
    boundary_mask[i] = 0u;
    flags[i]         = ParticleFlags::inserted;
    return i;
  }

  namespace
  {
    template <typename T>
    void
      compact(std::vector<T> &v, const std::vector<bool> &remove)
    {
      std::size_t j = 0;
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!remove[i])
          {
            if (i != j)
              v[j] = std::move(v[i]);
            ++j;
          }
      v.resize(j);
    }
  } // namespace

  template <int dim>
  void
    ParticleCloud<dim>::remove_particles(const std::vector<bool> &remove)
  {
    AssertDimension(remove.size(), size());
    compact(position, remove);
    compact(initial_position, remove);
    compact(displacement, remove);
    compact(velocity, remove);
    compact(acceleration, remove);
    compact(stress, remove);
    compact(strain, remove);
    compact(deformation_gradient, remove);
    compact(internal, remove);
    compact(body, remove);
    compact(material, remove);
    compact(boundary_mask, remove);
    compact(id, remove);
    compact(alpha_size, remove);
    compact(normal, remove);
    compact(flags, remove);
    fields.compact(remove);
  }

  template <int dim>
  void
    ParticleCloud<dim>::reserve(const unsigned int n)
  {
    position.reserve(n);
    initial_position.reserve(n);
    displacement.reserve(n);
    velocity.reserve(n);
    acceleration.reserve(n);
    stress.reserve(n);
    strain.reserve(n);
    deformation_gradient.reserve(n);
    internal.reserve(n);
    body.reserve(n);
    material.reserve(n);
    boundary_mask.reserve(n);
    id.reserve(n);
    alpha_size.reserve(n);
    normal.reserve(n);
    flags.reserve(n);
    fields.reserve(n);
  }

  template <int dim>
  void
    ParticleCloud<dim>::clear()
  {
    *this = ParticleCloud<dim>();
  }

  template <int dim>
  bool
    ParticleCloud<dim>::is_consistent() const
  {
    const std::size_t n = position.size();
    return initial_position.size() == n && displacement.size() == n &&
           velocity.size() == n && acceleration.size() == n &&
           stress.size() == n && strain.size() == n &&
           deformation_gradient.size() == n && internal.size() == n &&
           body.size() == n && material.size() == n &&
           boundary_mask.size() == n && id.size() == n &&
           alpha_size.size() == n && normal.size() == n && flags.size() == n &&
           fields.all_of_size(n);
  }

  template class ParticleCloud<2>;
  template class ParticleCloud<3>;
} // namespace pfem
