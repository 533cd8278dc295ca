// The elastic contact layer of §4.3 as a term of the step's equations: an
// element of a body with the layer that touches the step's contact surface
// keeps its damage for the step (the excavation law, not the damage law,
// takes the material away there). It adds no force: it changes the states
// at t the element terms read (SystemContribution::prepare_cell_states).
#pragma once

#include <pfem/contact/contact.h>
#include <pfem/system/contribution.h>

#include <vector>

namespace pfem
{
  template <int dim>
  class ElasticLayer : public SystemContribution<dim>
  {
  public:
    /// The contact elements of the step's mesh (they outlive the solve):
    /// their nodes are the contact surface.
    void
      set_elements(const std::vector<ContactElement<dim>> &elements)
    {
      this->elements = &elements;
    }
    /// Which bodies have the layer (by body index).
    void
      set_bodies(const std::vector<bool> &layer)
    {
      this->layer = layer;
    }
    void
      prepare_cell_states(
        const StepView<dim>                  &view,
        const std::vector<bool>              &owned,
        std::vector<MaterialPointState<dim>> &states) const override;
    void
      assemble(const StepView<dim> &,
               const Vector<double> &,
               const bool,
               LinearSystem<dim> &,
               ExternalForces &) override
    {
    }

  private:
    const std::vector<ContactElement<dim>> *elements = nullptr;
    std::vector<bool>                       layer;
  };
} // namespace pfem
