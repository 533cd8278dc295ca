// What a finished run reports to its caller (main, the validation tests):
// the loop fills the counters, each step module the values it owns
// (StepModule::fill_summary).
#pragma once

#include <pfem/core/typed_parts.h>

#include <deal.II/base/tensor.h>

#include <vector>

namespace pfem
{
  using namespace dealii;

  /// What a finished run reports (same on every rank).
  template <int dim>
  struct RunSummary
  {
    unsigned int steps          = 0;
    unsigned int step_cuts      = 0;
    double       final_time     = 0.;
    double       kinetic_energy = 0., strain_energy = 0., gravity_energy = 0.,
           contact_energy = 0., external_work = 0., initial_total_energy = 0.;
    std::vector<Tensor<1, dim>> monitor_displacement;
    std::vector<Tensor<1, dim>> reactions;
    unsigned int                total_newton_iterations = 0;
    /// The parts of the modules of the rooms above fem, by type: the
    /// contact module's ContactSummary<dim> (contact/contact.h: the
    /// resultant contact force on each body at the end), the excavation
    /// module's ExcavationSummary (excavation/excavation_summary.h: wear,
    /// excavated and removed volumes). A part is there when its module ran.
    OwnedParts parts;
    /// The signal (SIGTERM, SIGINT) that stopped the run before its end
    /// after writing a checkpoint; 0 when it ran to the end.
    int interrupted = 0;
  };

} // namespace pfem
