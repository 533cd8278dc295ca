#include <pfem/system/fe_space.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/grid/tria_description.h>

#include <algorithm>
#include <stdexcept>

namespace pfem
{
  template <int dim>
  FESpace<dim>::FESpace(const MPI_Comm comm)
      : comm(comm)
      , triangulation(comm,
                      Triangulation<dim>::none,
                      /*allow_artificial_cells=*/false,
                      parallel::shared::Triangulation<dim>::partition_metis)
      , fe(FE_SimplexP<dim>(1), dim)
      , mapping(FE_SimplexP<dim>(1))
      , quadrature(1)
  {
  }

  template <int dim>
  FESpace<dim>::~FESpace()
  {
    dof_handler.clear();
  }

  template <int dim>
  void
    FESpace<dim>::reinit(const ParticleCloud<dim> &cloud,
                         const MeshTopology<dim>  &topology)
  {
    if (topology.cells.empty())
      throw std::runtime_error("the mesh has no body element: every "
                               "particle flies free");
    // Only particles that are nodes of body elements become vertices.
    std::vector<unsigned int> particle_to_vertex(cloud.size(),
                                                 numbers::invalid_unsigned_int);
    vertex_to_particle.clear();
    for (const auto &cell : topology.cells)
      for (const unsigned int p : cell)
        if (particle_to_vertex[p] == numbers::invalid_unsigned_int)
          {
            particle_to_vertex[p] = vertex_to_particle.size();
            vertex_to_particle.push_back(p);
          }
    // Deterministic vertex order: by particle index.
    std::sort(vertex_to_particle.begin(), vertex_to_particle.end());
    for (unsigned int v = 0; v < vertex_to_particle.size(); ++v)
      particle_to_vertex[vertex_to_particle[v]] = v;

    std::vector<Point<dim>> vertices(vertex_to_particle.size());
    for (unsigned int v = 0; v < vertices.size(); ++v)
      vertices[v] = cloud.position[vertex_to_particle[v]];

    // Cells in the topology's order: the mesher made it spatially coherent
    // (sort_cells_spatially) when the elements were made, and keeps it
    // while it keeps them, so that a kept mesh is numbered as a rebuilt
    // one would be.
    const unsigned int         n_cells = topology.cells.size();
    std::vector<CellData<dim>> cells(n_cells, CellData<dim>(dim + 1));
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        for (unsigned int v = 0; v < dim + 1; ++v)
          cells[c].vertices[v] = particle_to_vertex[topology.cells[c][v]];
        cells[c].material_id = topology.cell_body[c];
      }
    dof_handler.clear();
    triangulation.clear();
    triangulation.create_triangulation(vertices, cells, SubCellData());

    // Cells keep the order in which they were given (checked).
    cell_to_topology.resize(triangulation.n_active_cells());
    cell_particles.resize(triangulation.n_active_cells());
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        const unsigned int c = cell->active_cell_index();
        cell_to_topology[c]  = c;
        std::array<unsigned int, dim + 1> mine, given = topology.cells[c];
        for (unsigned int v = 0; v < dim + 1; ++v)
          mine[v] = vertex_to_particle[cell->vertex_index(v)];
        cell_particles[c] = mine;
        std::sort(mine.begin(), mine.end());
        std::sort(given.begin(), given.end());
        if (mine != given)
          throw std::logic_error("deal.II reordered the cells of the mesh");
      }

    built_from_cells    = topology.cells;
    built_from_bodies   = topology.cell_body;
    built_for_particles = cloud.size();
    vertex_ids.resize(vertex_to_particle.size());
    for (unsigned int v = 0; v < vertex_to_particle.size(); ++v)
      vertex_ids[v] = cloud.id[vertex_to_particle[v]];

    dof_handler.reinit(triangulation);
    dof_handler.distribute_dofs(fe);
    locally_owned_dofs = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, locally_relevant_dofs);

    particle_dofs.assign(cloud.size(), {});
    for (auto &d : particle_dofs)
      d.fill(numbers::invalid_dof_index);
    dof_to_particle.assign(dof_handler.n_dofs(),
                           {numbers::invalid_unsigned_int, 0u});
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        cell->get_dof_indices(dofs);
        const auto &particles = cell_particles[cell->active_cell_index()];
        for (unsigned int i = 0; i < dofs.size(); ++i)
          {
            const auto         ci      = fe.system_to_component_index(i);
            const unsigned int p       = particles[ci.second];
            particle_dofs[p][ci.first] = dofs[i];
            dof_to_particle[dofs[i]]   = {p, ci.first};
          }
      }
  }

  template <int dim>
  bool
    FESpace<dim>::move_to(const ParticleCloud<dim> &cloud,
                          const MeshTopology<dim>  &topology)
  {
    if (cloud.size() != built_for_particles ||
        topology.cells != built_from_cells ||
        topology.cell_body != built_from_bodies)
      return false;
    for (unsigned int v = 0; v < vertex_to_particle.size(); ++v)
      if (cloud.id[vertex_to_particle[v]] != vertex_ids[v])
        return false;
    // the same elements of the same particles: only the vertices move
    std::vector<bool> moved(triangulation.n_vertices(), false);
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        {
          const unsigned int i = cell->vertex_index(v);
          if (moved[i])
            continue;
          cell->vertex(v) = cloud.position[vertex_to_particle[i]];
          moved[i]        = true;
        }
    triangulation.signals.mesh_movement();
    return true;
  }

  template class FESpace<2>;
  template class FESpace<3>;
} // namespace pfem
