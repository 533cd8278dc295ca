// What a finished run reports to its caller (main, the validation tests):
// the loop fills the counters, each step module the values it owns
// (StepModule::fill_summary).
#pragma once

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
    /// Resultant contact force on each body at the end, N (empty when
    /// contact is off).
    std::vector<Tensor<1, dim>> contact_force;
    unsigned int                total_newton_iterations = 0;
    /// Wear and excavation (§4), per body, m^dim: volume lost by Archard
    /// wear, by the excavation laws of the tools it touched, volume of the
    /// particles removed, volume taken off by surface shaping; removed mass,
    /// kg (kg/m in 2D). Empty when the excavation module is off.
    std::vector<double> wear_volume, excavated_volume, removed_volume,
      shaped_volume, removed_mass;
    /// Worn volume of each tool, m^dim.
    std::vector<double> tool_wear_volume;
    /// The signal (SIGTERM, SIGINT) that stopped the run before its end
    /// after writing a checkpoint; 0 when it ran to the end.
    int interrupted = 0;
  };

} // namespace pfem
