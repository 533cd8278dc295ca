#include <pfem/simulator/meshing_strategy.h>

#include <deal.II/base/mpi.h>

namespace pfem
{
  namespace
  {
    /// The integration-point states of the last step, per topology
    /// element, on every rank.
    template <int dim>
    class StateCache
    {
    public:
      /// Each rank has the states of its own cells: sum a dense copy so
      /// that every rank holds all of them (the partition of the next step
      /// may differ).
      void
        record(const StepResult<dim> &result, const FESpace<dim> &space)
      {
        constexpr unsigned int n_sym =
          SymmetricTensor<2, dim>::n_independent_components;
        constexpr unsigned int n_per = n_sym + dim * dim + n_internal_variables;
        const unsigned int     n_cells = result.new_states.size();
        std::vector<double>    packed(std::size_t(n_cells) * n_per, 0.);
        for (unsigned int c = 0; c < n_cells; ++c)
          if (result.cell_owned[c])
            {
              const auto &st = result.new_states[c];
              double     *x =
                &packed[std::size_t(space.cell_to_topology[c]) * n_per];
              for (unsigned int k = 0; k < n_sym; ++k)
                x[k] = st.stress.access_raw_entry(k);
              for (unsigned int i = 0; i < dim; ++i)
                for (unsigned int j = 0; j < dim; ++j)
                  x[n_sym + i * dim + j] = st.deformation_gradient[i][j];
              for (unsigned int q = 0; q < n_internal_variables; ++q)
                x[n_sym + dim * dim + q] = st.internal[q];
            }
        Utilities::MPI::sum(packed, space.comm, packed);
        states.resize(n_cells);
        for (unsigned int t = 0; t < n_cells; ++t)
          {
            auto         &st = states[t];
            const double *x  = &packed[std::size_t(t) * n_per];
            for (unsigned int k = 0; k < n_sym; ++k)
              st.stress.access_raw_entry(k) = x[k];
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = 0; j < dim; ++j)
                st.deformation_gradient[i][j] = x[n_sym + i * dim + j];
            for (unsigned int q = 0; q < n_internal_variables; ++q)
              st.internal[q] = x[n_sym + dim * dim + q];
          }
      }

      /// In the space's cell order (the space orders cells its own way).
      std::vector<MaterialPointState<dim>>
        for_space(const FESpace<dim> &space) const
      {
        std::vector<MaterialPointState<dim>> result(
          space.cell_to_topology.size());
        for (unsigned int c = 0; c < result.size(); ++c)
          result[c] = states[space.cell_to_topology[c]];
        return result;
      }

      std::vector<MaterialPointState<dim>> states;
    };

    template <int dim>
    class DelaunayMeshing : public MeshingStrategy<dim>
    {
    public:
      DelaunayMeshing(const AlphaShapeMesher<dim>   &mesher,
                      const ParticleRefinement<dim> &refinement,
                      const TransferParameters      &transfer,
                      const bool                     track_damage,
                      const MeshTopology<dim>       &initial)
          : mesher(mesher)
          , refinement(refinement)
          , transfer(transfer)
          , track_damage(track_damage)
      {
        this->previous = initial;
      }

      RefinementStatistics
        refine(ParticleCloud<dim> &cloud) override
      {
        if (!refinement.enabled)
          return RefinementStatistics();
        return refinement.refine(cloud, this->previous);
      }

      MeshTopology<dim>
        build(ParticleCloud<dim> &cloud) const override
      {
        MeshTopology<dim> topology = mesher.build(cloud, &this->previous);
        // The last step's elements of the same particles: every body's
        // tessellation was kept (each body has the particles, by id, it
        // had), the cloud has as many particles (so none moved to another
        // index), and the alpha test, Box 2 and the sliver test kept the
        // same elements. Decided from what a checkpoint holds (the last
        // topology, the cache), so that a resumed run decides the same.
        unchanged = transfer.carry_unchanged && !cache.states.empty() &&
                    topology.n_bodies_tessellated == 0 &&
                    cloud.size() == this->previous.particle_in_mesh.size() &&
                    topology.cells == this->previous.cells &&
                    topology.cell_body == this->previous.cell_body &&
                    cache.states.size() == topology.cells.size();
        return topology;
      }

      std::vector<MaterialPointState<dim>>
        integration_point_states(const ParticleCloud<dim> &cloud,
                                 const FESpace<dim>       &space) const override
      {
        if (unchanged)
          return cache.for_space(space);
        return particles_to_integration_points(
          cloud,
          space,
          transfer.deformation_gradient_from_reference,
          &damage_memory,
          transfer.reference_tolerance);
      }

      void
        finish_step(const StepResult<dim>    &result,
                    const FESpace<dim>       &space,
                    const ParticleCloud<dim> &cloud,
                    MeshTopology<dim>       &&topology) override
      {
        // §2.2: the damage of this mesh's elements, kept by an element of
        // the next mesh made of the same particles
        if (track_damage)
          damage_memory.record(result, space, cloud);
        if (transfer.carry_unchanged)
          cache.record(result, space);
        this->previous = std::move(topology);
      }

      void
        save(RunState<dim> &state) const override
      {
        state.previous_topology = this->previous;
        state.damage_memory     = damage_memory.flatten();
        state.fem_state_cache   = cache.states;
      }
      void
        load(RunState<dim> &state) override
      {
        this->previous = std::move(state.previous_topology);
        damage_memory.unflatten(state.damage_memory);
        cache.states = std::move(state.fem_state_cache);
      }

    private:
      const AlphaShapeMesher<dim>   &mesher;
      const ParticleRefinement<dim> &refinement;
      const TransferParameters      &transfer;
      const bool                     track_damage;
      ElementDamageMemory<dim>       damage_memory;
      /// the last step's integration-point states (Carry states of an
      /// unchanged mesh)
      StateCache<dim> cache;
      /// set by build: the step's elements are the last step's
      mutable bool unchanged = false;
    };

    template <int dim>
    class FixedConnectivity : public MeshingStrategy<dim>
    {
    public:
      FixedConnectivity(
        const AlphaShapeMesher<dim>                          &mesher,
        const TransferParameters                             &transfer,
        const std::vector<std::array<unsigned int, dim + 1>> &cells,
        const MeshTopology<dim>                              &initial)
          : mesher(mesher)
          , transfer(transfer)
          , cells(cells)
      {
        this->previous = initial;
      }

      MeshTopology<dim>
        build(ParticleCloud<dim> &cloud) const override
      {
        return mesher.from_cells(cloud, cells);
      }

      std::vector<MaterialPointState<dim>>
        integration_point_states(const ParticleCloud<dim> &cloud,
                                 const FESpace<dim>       &space) const override
      {
        if (cache.states.empty()) // the first step: from the particles
          return particles_to_integration_points(
            cloud,
            space,
            transfer.deformation_gradient_from_reference,
            static_cast<const ElementDamageMemory<dim> *>(nullptr),
            transfer.reference_tolerance);
        return cache.for_space(space);
      }

      void
        finish_step(const StepResult<dim> &result,
                    const FESpace<dim>    &space,
                    const ParticleCloud<dim> &,
                    MeshTopology<dim> &&topology) override
      {
        cache.record(result, space);
        this->previous = std::move(topology);
      }

      void
        save(RunState<dim> &state) const override
      {
        state.previous_topology = this->previous;
        state.initial_cells     = cells;
        state.fem_state_cache   = cache.states;
      }
      void
        load(RunState<dim> &state) override
      {
        this->previous = std::move(state.previous_topology);
        cells          = std::move(state.initial_cells);
        cache.states   = std::move(state.fem_state_cache);
      }

    private:
      const AlphaShapeMesher<dim>                   &mesher;
      const TransferParameters                      &transfer;
      std::vector<std::array<unsigned int, dim + 1>> cells;
      /// The integration-point states of the last step, per topology
      /// element.
      StateCache<dim> cache;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<MeshingStrategy<dim>>
    create_meshing_strategy(
      const bool                                            remesh,
      const AlphaShapeMesher<dim>                          &mesher,
      const ParticleRefinement<dim>                        &refinement,
      const TransferParameters                             &transfer,
      const bool                                            track_damage,
      const std::vector<std::array<unsigned int, dim + 1>> &initial_cells,
      const MeshTopology<dim>                              &initial_topology)
  {
    if (remesh)
      return std::make_unique<DelaunayMeshing<dim>>(
        mesher, refinement, transfer, track_damage, initial_topology);
    return std::make_unique<FixedConnectivity<dim>>(mesher,
                                                    transfer,
                                                    initial_cells,
                                                    initial_topology);
  }

#define PFEM_INSTANTIATE(d)                                             \
  template std::unique_ptr<MeshingStrategy<d>> create_meshing_strategy( \
    const bool,                                                         \
    const AlphaShapeMesher<d> &,                                        \
    const ParticleRefinement<d> &,                                      \
    const TransferParameters &,                                         \
    const bool,                                                         \
    const std::vector<std::array<unsigned int, d + 1>> &,               \
    const MeshTopology<d> &);
  PFEM_INSTANTIATE(2)
  PFEM_INSTANTIATE(3)
#undef PFEM_INSTANTIATE
} // namespace pfem
