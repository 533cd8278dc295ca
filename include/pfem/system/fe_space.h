// The finite element space of one step: a deal.II simplex triangulation
// built from the mesher's body elements, vector FE_SimplexP(1), MappingFE,
// QGaussSimplex, DoFs, and the particle <-> vertex <-> DoF maps.
#pragma once

#include <pfem/core/particle_cloud.h>
#include <pfem/meshing/alpha_shape_mesher.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/shared_tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_fe.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace pfem
{
  /**
   * Lives for one step (doc/architecture.md), or longer as the simulator's
   * cache of the last step's space (move_to). Under MPI every rank builds the
   * same triangulation (parallel::shared::Triangulation) from the same
   * topology; the cells are partitioned for the assembly and the solve.
   */
  template <int dim>
  class FESpace
  {
  public:
    FESpace(const MPI_Comm comm);
    ~FESpace();

    /// Build everything from the body elements of the topology, in their
    /// order.
    void
      reinit(const ParticleCloud<dim> &cloud,
             const MeshTopology<dim>  &topology);

    /// When the topology has the body elements this space was built from
    /// (the same particles, in the same order): move the vertices to the
    /// particles' positions and return true; the space is then what reinit
    /// would build (the same cells, vertices, DoFs and maps). Otherwise
    /// change nothing and return false.
    bool
      move_to(const ParticleCloud<dim> &cloud,
              const MeshTopology<dim>  &topology);

    MPI_Comm                             comm;
    parallel::shared::Triangulation<dim> triangulation;
    FESystem<dim>                        fe;
    MappingFE<dim>                       mapping;
    /// One point: P1 strains are constant in each element.
    QGaussSimplex<dim> quadrature;
    DoFHandler<dim>    dof_handler;
    IndexSet           locally_owned_dofs;
    IndexSet           locally_relevant_dofs;

    /// Particle index of each triangulation vertex.
    std::vector<unsigned int> vertex_to_particle;
    /// DoF indices of each particle (invalid when not in the mesh).
    std::vector<std::array<types::global_dof_index, dim>> particle_dofs;
    /// For each active cell (by active_cell_index): the topology element.
    std::vector<unsigned int> cell_to_topology;
    /// For each active cell: the particle of each local vertex.
    std::vector<std::array<unsigned int, dim + 1>> cell_particles;
    /// Per DoF: the particle and component it belongs to.
    std::vector<std::pair<unsigned int, unsigned int>> dof_to_particle;

  private:
    // what reinit built from (move_to compares)
    std::vector<std::array<unsigned int, dim + 1>> built_from_cells;
    std::vector<unsigned int>                      built_from_bodies;
    std::size_t                                    built_for_particles = 0;
    std::vector<std::uint64_t>                     vertex_ids;

  public:
    types::global_dof_index
      n_dofs() const
    {
      return dof_handler.n_dofs();
    }
  };
} // namespace pfem
