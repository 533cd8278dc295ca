// The subsections the loop reads itself, one table each (parameters.cc):
// Meshing (the loop's entries and those of the transfer, the mesher and the
// refinement), Output and Checkpoint. Private to source/simulator.
#pragma once

#include <pfem/core/parameter_table.h>
#include <pfem/io/vtk_xml.h>
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/transfer/transfer.h>

#include <string>

namespace pfem
{
  /// Subsection "Meshing".
  template <int dim>
  struct MeshingSettings
  {
    /// Remesh: false, plain updated-Lagrangian FEM on the initial mesh.
    bool remesh = true;
    /// Reuse FE space: keep the last step's FE space (a cache, see
    /// Simulator::Impl::space_cache).
    bool                    reuse_space = true;
    TransferParameters      transfer;
    AlphaShapeMesher<dim>   mesher;
    ParticleRefinement<dim> refinement;

    static const ParameterTable<MeshingSettings> &
      table();
  };

  /// Subsection "Output".
  struct OutputSettings
  {
    std::string  directory, base_name;
    bool         write_vtu     = true;
    std::string  vtu_format    = "binary"; ///< "binary" | "ascii"
    unsigned int interval      = 1;        ///< steps between VTU files
    double       time_interval = 0.;       ///< s; 0: every `interval` steps
    bool         print_timings = true, progress = true;

    /// VTU format as the writer takes it.
    vtk_xml::Encoding
      vtu_encoding() const
    {
      return vtu_format == "ascii" ? vtk_xml::Encoding::ascii :
                                     vtk_xml::Encoding::binary;
    }

    static const ParameterTable<OutputSettings> &
      table();
  };

  /// Subsection "Checkpoint".
  struct CheckpointSettings
  {
    unsigned int interval  = 0;  ///< steps; 0: off
    double       wall_time = 0.; ///< s; 0: off
    /// Stop at a signal = at once: abandon a step at a signal.
    bool stop_at_once              = true;
    bool resume_with_changed_input = false;

    static const ParameterTable<CheckpointSettings> &
      table();
  };
} // namespace pfem
