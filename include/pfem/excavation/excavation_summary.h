// What the excavation module (source/excavation/wear_excavation.cc) tells
// the other modules and the caller of a run, as types: no CSV column is
// read by name.
#pragma once

#include <vector>

namespace pfem
{
  /// The excavation module's part of RunSummary (RunSummary::parts).
  struct ExcavationSummary
  {
    /// Wear and excavation (§4), per body, m^dim: volume lost by Archard
    /// wear, by the excavation laws of the tools it touched, volume of the
    /// particles removed, volume taken off by surface shaping; removed
    /// mass, kg (kg/m in 2D).
    std::vector<double> wear_volume, excavated_volume, removed_volume,
      shaped_volume, removed_mass;
    /// Worn volume of each tool, m^dim.
    std::vector<double> tool_wear_volume;
  };

  /// What the excavation module lends the other modules for the run
  /// (ModelDescription::parts): the machine's specific energy reads it.
  class ExcavationVolumes
  {
  public:
    virtual ~ExcavationVolumes() = default;
    /// The volume that has left the excavated bodies up to the last
    /// statistics row, at the physical rate: per body the removed volume
    /// times (physical / law's excavated volume), summed over the bodies
    /// a law acts on, m^dim (per unit thickness in 2D).
    virtual double
      removed_volume_physical() const = 0;
  };
} // namespace pfem
