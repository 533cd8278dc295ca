#include <pfem/contact/contact_contribution.h>
#include <pfem/system/fe_space.h>

namespace pfem
{
  template <int dim>
  void
    ContactContribution<dim>::set_elements(
      const std::vector<ContactElement<dim>> &list)
  {
    elements = &list;
    state.assign(list.size(), 255u);
    changes       = 0;
    stored_energy = 0.;
  }

  template <int dim>
  void
    ContactContribution<dim>::add_couplings(const StepView<dim> &,
                                            Couplings &couplings) const
  {
    for (const auto &e : *elements)
      couplings.add(e.nodes.begin(), e.nodes.end());
  }

  template <int dim>
  void
    ContactContribution<dim>::assemble(const StepView<dim>  &view,
                                       const Vector<double> &du,
                                       const bool            with_matrix,
                                       LinearSystem<dim>    &system,
                                       ExternalForces &)
  {
    const FESpace<dim> &space = *view.input.space;
    changes                   = 0;
    stored_energy             = 0.;
    for (unsigned int c = 0; c < elements->size(); ++c)
      {
        const ContactElement<dim>                          &e = (*elements)[c];
        std::array<Tensor<1, dim>, dim + 1>                 u;
        std::array<types::global_dof_index, dim *(dim + 1)> dofs;
        for (unsigned int k = 0; k <= dim; ++k)
          for (unsigned int a = 0; a < dim; ++a)
            {
              dofs[k * dim + a] = space.particle_dofs[e.nodes[k]][a];
              u[k][a]           = du[dofs[k * dim + a]];
            }
        const ContactResponse<dim> r = Contact<dim>::evaluate(
          e, u, with_matrix, view.kind.initial ? 0. : view.input.dt);
        const std::uint8_t status =
          r.pressure > 0. ? r.status : ContactStatus::open;
        if (status != state[c])
          ++changes;
        state[c] = status;
        if (r.pressure <= 0.)
          continue;
        stored_energy += r.energy;
        for (unsigned int i = 0; i < dim * (dim + 1); ++i)
          {
            const auto row = dofs[i];
            if (!system.owns(row))
              continue;
            system.add_residual(row, r.force[i / dim][i % dim]);
            if (system.prescribed(row) || !with_matrix || view.kind.initial)
              continue;
            for (unsigned int j = 0; j < dim * (dim + 1); ++j)
              if (r.tangent[i][j] != 0.)
                system.add_matrix_entry(row, dofs[j], r.tangent[i][j]);
          }
      }
  }

  template class ContactContribution<2>;
  template class ContactContribution<3>;
} // namespace pfem
