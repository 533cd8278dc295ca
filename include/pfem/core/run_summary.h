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
    unsigned int steps                   = 0;
    unsigned int step_cuts               = 0;
    double       final_time              = 0.;
    unsigned int total_newton_iterations = 0;
    /// What the step modules report, by type (a part is there when its
    /// module ran): the contact module's ContactSummary<dim>
    /// (contact/contact.h: the resultant contact force on each body at the
    /// end), the excavation module's ExcavationSummary
    /// (excavation/excavation_summary.h: wear, excavated and removed
    /// volumes), and postprocess/summaries.h: the energy module's
    /// EnergySummary, the reactions module's ReactionSummary<dim>, the
    /// monitors' MonitorSummary<dim>.
    OwnedParts parts;
    /// The signal (SIGTERM, SIGINT) that stopped the run before its end
    /// after writing a checkpoint; 0 when it ran to the end.
    int interrupted = 0;
  };

} // namespace pfem
