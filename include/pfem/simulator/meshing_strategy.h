// How a step gets its mesh, chosen once per run (Meshing/Remesh):
//   Delaunay:            PFEM -- the particle refinement of Box 2, a new
//                        Delaunay / alpha-shape mesh every step, and the
//                        particle -> integration point transfer of Box 1
//                        (with the element damage memory of §2.2);
//   fixed connectivity:  plain updated-Lagrangian FEM on the initial
//                        elements, whose integration-point states are
//                        carried from step to step (no transfer).
// The loop calls the same four functions whichever it is.
#pragma once

#include <pfem/core/particle_cloud.h>
#include <pfem/io/checkpoint.h>
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/system/fe_space.h>
#include <pfem/system/step_result.h>
#include <pfem/transfer/transfer.h>

#include <memory>
#include <vector>

namespace pfem
{
  template <int dim>
  class MeshingStrategy
  {
  public:
    virtual ~MeshingStrategy() = default;

    /// Box 4 step 4: insert and release particles on the previous mesh.
    virtual RefinementStatistics
      refine(ParticleCloud<dim> &)
    {
      return RefinementStatistics();
    }
    /// Box 4 step 7: the mesh of the particles.
    virtual MeshTopology<dim>
      build(ParticleCloud<dim> &cloud) const = 0;
    /// The states at the integration points of the step's mesh.
    virtual std::vector<MaterialPointState<dim>>
      integration_point_states(const ParticleCloud<dim> &cloud,
                               const FESpace<dim>       &space) const = 0;
    /// After the converged step and the transfer to the particles: keep
    /// what the next step reads (its mesh included).
    virtual void
      finish_step(const StepResult<dim>    &result,
                  const FESpace<dim>       &space,
                  const ParticleCloud<dim> &cloud,
                  MeshTopology<dim>       &&topology) = 0;

    /// What a checkpoint keeps of it (RunState's mesh part) and back.
    virtual void
      save(RunState<dim> &state) const = 0;
    virtual void
      load(RunState<dim> &state) = 0;

    /// t = 0: the initial mesh is the previous one of the first step.
    void
      start(MeshTopology<dim> &&initial_mesh)
    {
      previous = std::move(initial_mesh);
    }

    /// The mesh of the last step (or the initial one).
    const MeshTopology<dim> &
      previous_topology() const
    {
      return previous;
    }

  protected:
    MeshTopology<dim> previous;
  };

  /// Meshing/Remesh = true or false, with the rooms it drives.
  template <int dim>
  std::unique_ptr<MeshingStrategy<dim>>
    create_meshing_strategy(
      const bool                                            remesh,
      const AlphaShapeMesher<dim>                          &mesher,
      const ParticleRefinement<dim>                        &refinement,
      const TransferParameters                             &transfer,
      const bool                                            track_damage,
      const std::vector<std::array<unsigned int, dim + 1>> &initial_cells,
      const MeshTopology<dim>                              &initial_topology);
} // namespace pfem
