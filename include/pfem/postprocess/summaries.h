// The postprocess modules' parts of a run's summary (RunSummary::parts):
// what the energy balance, the reactions and the monitors report to the
// caller of a run (main, the validation tests) at its end. Header-only, so
// that a caller reads them without linking the room (the modules register
// themselves from their library: CMakeLists.txt).
#pragma once

#include <pfem/core/run_summary.h>

#include <deal.II/base/tensor.h>

#include <vector>

namespace pfem
{
  using namespace dealii;

  /// The energy module's values at the end of the run, J (J/m in 2D):
  /// doc/theory.md, "Energy balance".
  struct EnergySummary
  {
    double kinetic_energy = 0., strain_energy = 0., gravity_energy = 0.,
           contact_energy = 0., external_work = 0., initial_total_energy = 0.;
    /// The work of the prescribed motions (reaction times velocity), J.
    double prescribed_work = 0.;
  };

  /// The reaction force on the particles of each boundary condition at the
  /// end of the run, N (N/m in 2D), by condition index.
  template <int dim>
  struct ReactionSummary
  {
    std::vector<Tensor<1, dim>> reactions;
  };

  /// The displacement of each monitor point at the end of the run, m.
  template <int dim>
  struct MonitorSummary
  {
    std::vector<Tensor<1, dim>> displacement;
  };

  // The parts of a summary, read by type (each throws std::logic_error
  // naming the type when its module did not run).
  template <int dim>
  const EnergySummary &
    summary_energy(const RunSummary<dim> &s)
  {
    return s.parts.template get<EnergySummary>();
  }
  template <int dim>
  const std::vector<Tensor<1, dim>> &
    summary_reactions(const RunSummary<dim> &s)
  {
    return s.parts.template get<ReactionSummary<dim>>().reactions;
  }
  template <int dim>
  const std::vector<Tensor<1, dim>> &
    summary_monitor_displacement(const RunSummary<dim> &s)
  {
    return s.parts.template get<MonitorSummary<dim>>().displacement;
  }
} // namespace pfem
