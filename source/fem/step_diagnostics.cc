#include <pfem/fem/step_diagnostics.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace pfem
{
  template <int dim>
  std::string
    largest_residual(const LinearSystem<dim>  &system,
                     const ParticleCloud<dim> &cloud,
                     const FESpace<dim>       &space)
  {
    double       largest = 0.;
    unsigned int where   = numbers::invalid_unsigned_int;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      {
        if (space.particle_dofs[p][0] == numbers::invalid_dof_index)
          continue;
        double r2 = 0.;
        for (const auto i : space.particle_dofs[p])
          if (system.owns(i) && !system.prescribed(i))
            r2 += system.rhs()[i] * system.rhs()[i];
        if (r2 > largest)
          {
            largest = r2;
            where   = p;
          }
      }
    if (where == numbers::invalid_unsigned_int)
      return "";
    std::ostringstream text;
    text << std::setprecision(3) << "; largest at a particle of body "
         << cloud.body[where] + 1 << " at " << cloud.position[where] << ": "
         << std::sqrt(largest) << " N";
    return text.str();
  }

  template <int dim>
  std::function<void(std::vector<Point<3>> &, std::vector<unsigned int> &)>
    owned_dof_geometry(const FESpace<dim>       &space,
                       const ParticleCloud<dim> &cloud)
  {
    return [&space, &cloud](std::vector<Point<3>>     &x,
                            std::vector<unsigned int> &component) {
      x.clear();
      component.clear();
      for (const auto dof : space.locally_owned_dofs)
        {
          const auto pc = space.dof_to_particle[dof];
          Point<3>   y;
          for (unsigned int d = 0; d < dim; ++d)
            y[d] = cloud.position[pc.first][d];
          x.push_back(y);
          component.push_back(pc.second);
        }
    };
  }

  template std::string
    largest_residual(const LinearSystem<2> &,
                     const ParticleCloud<2> &,
                     const FESpace<2> &);
  template std::string
    largest_residual(const LinearSystem<3> &,
                     const ParticleCloud<3> &,
                     const FESpace<3> &);
  template std::function<void(std::vector<Point<3>> &,
                              std::vector<unsigned int> &)>
    owned_dof_geometry(const FESpace<2> &, const ParticleCloud<2> &);
  template std::function<void(std::vector<Point<3>> &,
                              std::vector<unsigned int> &)>
    owned_dof_geometry(const FESpace<3> &, const ParticleCloud<3> &);
} // namespace pfem
