// The contact elements' term of the step's equations (§3.2, Eqs. 9-13):
// the contact room's SystemContribution, handed to each solve by the
// contact step module (contact_report.cc). It reads the interface of the
// room system (system/contribution.h), as fem does; neither contact nor fem
// includes the other.
#pragma once

#include <pfem/contact/contact.h>
#include <pfem/system/contribution.h>

#include <cstdint>
#include <vector>

namespace pfem
{
  template <int dim>
  class ContactContribution : public SystemContribution<dim>
  {
  public:
    /// The contact elements of the step's mesh (they outlive the solve).
    void
      set_elements(const std::vector<ContactElement<dim>> &elements);

    /// A contact element couples particles that share no body element.
    void
      add_couplings(const StepView<dim> &, Couplings &couplings) const override;

    /// Every rank evaluates all elements (the increments are replicated)
    /// and adds the rows it owns. A constrained particle's contact force
    /// is part of what its constraint exerts (the reaction), not of the
    /// system; the initial state solves with the mass matrix alone (no
    /// tangent).
    void
      assemble(const StepView<dim>  &view,
               const Vector<double> &du,
               const bool            with_matrix,
               LinearSystem<dim>    &system,
               ExternalForces       &forces) override;

    /// Elements whose state (open / stick / slip) changed in the last
    /// assembly (all of them at the first).
    unsigned int
      state_changes() const override
    {
      return changes;
    }
    /// Energy of the penetrated prior gaps at the last assembly (Eq. 11).
    double
      energy() const override
    {
      return stored_energy;
    }

  private:
    const std::vector<ContactElement<dim>> *elements = nullptr;
    /// each element's state at the last assembly (255: none yet)
    std::vector<std::uint8_t> state;
    unsigned int              changes       = 0;
    double                    stored_energy = 0.;
  };
} // namespace pfem
