#include <pfem/fem/loads.h>
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/meshing/simplex_geometry.h>
#include <pfem/system/fe_space.h>

#include <algorithm>

namespace pfem
{
  namespace
  {
    /// Volume of a simplex facet from its vertices.
    template <int dim>
    double
      face_measure(const std::array<Point<dim>, dim> &x)
    {
      if constexpr (dim == 2)
        return (x[1] - x[0]).norm();
      else
        return 0.5 * cross_product_3d(x[1] - x[0], x[2] - x[0]).norm();
    }

    template <int dim>
    class ConditionLoads : public SystemContribution<dim>
    {
    public:
      explicit ConditionLoads(
        const std::vector<BoundaryCondition<dim>> &conditions)
          : conditions(conditions)
      {
      }

      void
        setup(const StepView<dim> &view, ExternalForces &forces) override;
      void
        add_couplings(const StepView<dim> &,
                      Couplings &couplings) const override
      {
        for (const auto &face : pressure_faces)
          couplings.add(face.begin(), face.end());
      }
      void
        assemble(const StepView<dim>  &view,
                 const Vector<double> &du,
                 const bool            with_matrix,
                 LinearSystem<dim>    &system,
                 ExternalForces       &forces) override;

    private:
      /// The nodal force -p t A / dim of pressure facet k at the
      /// configuration x_t + u (u per DoF; none: at t) under its pressure
      /// at time t_eval; its DoFs (node-major) and the derivative dA of the
      /// facet's area vector.
      Tensor<1, dim>
        pressure_facet_force(
          const StepView<dim>                            &view,
          const unsigned int                              k,
          const double                                    t_eval,
          const Vector<double>                           *u,
          std::array<types::global_dof_index, dim * dim> &dofs,
          std::array<Tensor<2, dim>, dim>                &dA) const;
      void
        add_pressure_forces(const StepView<dim> &view,
                            const double         t_eval,
                            Vector<double>      &f) const;

      const std::vector<BoundaryCondition<dim>> &conditions;
      /// The free-surface facets a pressure condition acts on this step,
      /// and the condition of each.
      std::vector<std::array<unsigned int, dim>> pressure_faces;
      std::vector<unsigned int>                  pressure_condition;
    };

    template <int dim>
    void
      ConditionLoads<dim>::setup(const StepView<dim> &view,
                                 ExternalForces      &forces)
    {
      const ParticleCloud<dim> &cloud = *view.input.cloud;
      const FESpace<dim>       &space = *view.input.space;
      const double              time  = view.input.time;
      const double              t_new = view.t_new;
      pressure_faces.clear();
      pressure_condition.clear();
      const auto in_mesh = [&](const unsigned int p) {
        return space.particle_dofs[p][0] != numbers::invalid_dof_index;
      };
      std::vector<bool> in_set(cloud.size());
      for (unsigned int b = 0; b < conditions.size(); ++b)
        {
          const auto &bc = conditions[b];
          if (bc.type != ConditionType::point_load &&
              bc.type != ConditionType::pressure &&
              bc.type != ConditionType::traction)
            continue;
          for (unsigned int p = 0; p < cloud.size(); ++p)
            in_set[p] = bc.selects(cloud, p);
          if (bc.type == ConditionType::point_load)
            {
              std::vector<unsigned int> selected;
              for (unsigned int p = 0; p < cloud.size(); ++p)
                if (in_mesh(p) && in_set[p])
                  selected.push_back(p);
              if (selected.empty())
                continue;
              const double         n     = selected.size();
              const Tensor<1, dim> f     = bc.value_at(t_new) / n;
              const Tensor<1, dim> f_old = bc.value_at(time) / n;
              for (const unsigned int p : selected)
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    forces.fixed[space.particle_dofs[p][d]] += f[d];
                    forces.at_start[space.particle_dofs[p][d]] += f_old[d];
                  }
            }
          else if (bc.type == ConditionType::pressure)
            {
              for (const auto &face : view.input.topology->boundary_faces)
                if (std::all_of(face.begin(),
                                face.end(),
                                [&](const unsigned int p) {
                                  return in_set[p];
                                }))
                  {
                    pressure_faces.push_back(face);
                    pressure_condition.push_back(b);
                  }
            }
          else
            {
              const Tensor<1, dim> t     = bc.value_at(t_new);
              const Tensor<1, dim> t_old = bc.value_at(time);
              for (const auto &face : view.input.topology->boundary_faces)
                {
                  bool                        all = true;
                  std::array<Point<dim>, dim> x;
                  for (unsigned int k = 0; k < dim; ++k)
                    {
                      all  = all && in_set[face[k]];
                      x[k] = cloud.position[face[k]];
                    }
                  if (!all)
                    continue;
                  // P1: a constant traction gives each node 1/dim of it.
                  const double share =
                    view.thickness * face_measure<dim>(x) / dim;
                  for (unsigned int k = 0; k < dim; ++k)
                    for (unsigned int d = 0; d < dim; ++d)
                      {
                        const auto dof = space.particle_dofs[face[k]][d];
                        forces.fixed[dof] += share * t[d];
                        forces.at_start[dof] += share * t_old[d];
                      }
                }
            }
        }
      // the pressures at t on the configuration at t (the work of the
      // step), and at t + dt on it (the scale of the external forces)
      add_pressure_forces(view, time, forces.at_start);
      add_pressure_forces(view, t_new, forces.follower_start);
    }

    template <int dim>
    void
      ConditionLoads<dim>::add_pressure_forces(const StepView<dim> &view,
                                               const double         t_eval,
                                               Vector<double>      &f) const
    {
      std::array<types::global_dof_index, dim * dim> dofs;
      std::array<Tensor<2, dim>, dim>                dA;
      for (unsigned int k = 0; k < pressure_faces.size(); ++k)
        {
          const Tensor<1, dim> force =
            pressure_facet_force(view, k, t_eval, nullptr, dofs, dA);
          for (unsigned int i = 0; i < dim * dim; ++i)
            f[dofs[i]] += force[i % dim];
        }
    }

    template <int dim>
    Tensor<1, dim>
      ConditionLoads<dim>::pressure_facet_force(
        const StepView<dim>                            &view,
        const unsigned int                              k,
        const double                                    t_eval,
        const Vector<double>                           *u,
        std::array<types::global_dof_index, dim * dim> &dofs,
        std::array<Tensor<2, dim>, dim>                &dA) const
    {
      const auto                 &face = pressure_faces[k];
      std::array<Point<dim>, dim> y;
      for (unsigned int m = 0; m < dim; ++m)
        {
          y[m] = view.input.cloud->position[face[m]];
          for (unsigned int a = 0; a < dim; ++a)
            {
              dofs[m * dim + a] = view.input.space->particle_dofs[face[m]][a];
              if (u != nullptr)
                y[m][a] += (*u)[dofs[m * dim + a]];
            }
        }
      const double p = conditions[pressure_condition[k]].pressure_at(t_eval);
      return (-p * view.thickness / dim) *
             simplex::facet_area_vector<dim>(y, dA);
    }

    template <int dim>
    void
      ConditionLoads<dim>::assemble(const StepView<dim>  &view,
                                    const Vector<double> &du,
                                    const bool            with_matrix,
                                    LinearSystem<dim>    &system,
                                    ExternalForces       &forces)
    {
      // pressure facets (follower loads): every rank evaluates all of them
      // at the iterate and adds the rows it owns; R = -f_p, so the tangent
      // is dR/du = (p / dim) dA/du (not symmetric)
      std::array<types::global_dof_index, dim * dim> dofs;
      std::array<Tensor<2, dim>, dim>                dA;
      for (unsigned int k = 0; k < pressure_faces.size(); ++k)
        {
          const Tensor<1, dim> force =
            pressure_facet_force(view, k, view.t_new, &du, dofs, dA);
          // dR/du = -df/du = (p t / dim) dA/du
          const double stiffness =
            conditions[pressure_condition[k]].pressure_at(view.t_new) *
            view.thickness / dim;
          for (unsigned int i = 0; i < dim * dim; ++i)
            {
              const auto row = dofs[i];
              forces.follower[row] += force[i % dim];
              system.add_residual(row, -force[i % dim]);
              if (!with_matrix || view.kind.initial || !system.owns(row) ||
                  system.prescribed(row))
                continue;
              for (unsigned int j = 0; j < dim * dim; ++j)
                system.add_matrix_entry(
                  row, dofs[j], stiffness * dA[j / dim][i % dim][j % dim]);
            }
        }
      // point loads and tractions, added once (by the owner of the DoF)
      for (const auto dof : system.owned_dofs())
        if (forces.fixed[dof] != 0.)
          system.add_residual(dof, -forces.fixed[dof]);
    }
  } // namespace

  template <int dim>
  std::unique_ptr<SystemContribution<dim>>
    create_condition_loads(
      const std::vector<BoundaryCondition<dim>> &conditions)
  {
    return std::make_unique<ConditionLoads<dim>>(conditions);
  }

  template std::unique_ptr<SystemContribution<2>>
    create_condition_loads(const std::vector<BoundaryCondition<2>> &);
  template std::unique_ptr<SystemContribution<3>>
    create_condition_loads(const std::vector<BoundaryCondition<3>> &);
} // namespace pfem
