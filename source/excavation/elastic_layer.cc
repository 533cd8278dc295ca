#include <pfem/excavation/elastic_layer.h>
#include <pfem/system/fe_space.h>

namespace pfem
{
  template <int dim>
  void
    ElasticLayer<dim>::prepare_cell_states(
      const StepView<dim>                  &view,
      const std::vector<bool>              &owned,
      std::vector<MaterialPointState<dim>> &states) const
  {
    const ParticleCloud<dim> &cloud = *view.input.cloud;
    const FESpace<dim>       &space = *view.input.space;
    // the nodes of this step's contact elements (the contact surface)
    std::vector<bool> in_contact(cloud.size(), false);
    for (const auto &e : *elements)
      for (const unsigned int p : e.nodes)
        in_contact[p] = true;
    for (unsigned int c = 0; c < states.size(); ++c)
      if (owned[c])
        for (const unsigned int p : space.cell_particles[c])
          if (in_contact[p] && layer[cloud.body[p]])
            states[c].freeze_damage = true;
  }

  template class ElasticLayer<2>;
  template class ElasticLayer<3>;
} // namespace pfem
