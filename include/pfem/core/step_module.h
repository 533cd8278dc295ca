// The seam of the time loop: step modules (doc/architecture.md).
//
// A step module is a piece of physics or postprocessing that the loop
// calls at fixed points of the paper's Box 4. It owns its parameters (its
// own subsection), the per-particle fields it needs (declared in the
// cloud's ParticleFields), its statistics columns, its lines of the run
// report and its checkpoint group. It registers itself with one macro in
// its own file:
//
//   PFEM_REGISTER_STEP_MODULE(MyModule, "my module", 50, 50,
//                             "what it does, one line")
//
// and the loop calls the hooks of the modules that the input enables, in
// the order of their registration number. This header lives in core so that
// every room can write modules; it names the types of the other rooms by
// forward declaration only, and a module includes the headers of the rooms
// it reads.
#pragma once

#include <pfem/core/checkpoint_group.h>
#include <pfem/core/particle_cloud.h>
#include <pfem/core/run_summary.h>
#include <pfem/core/statistics.h>
#include <pfem/core/typed_parts.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace pfem
{
  template <int dim>
  struct BodyDescription;
  template <int dim>
  struct BoundaryCondition;
  template <int dim>
  class Material;
  template <int dim>
  struct MeshTopology;
  template <int dim>
  class FESpace;
  template <int dim>
  struct StepResult;
  template <int dim>
  class SystemContribution;

  /// Counts that decide which subsections an input has (read in a first
  /// pass): a module whose entries repeat per body declares them with it.
  struct InputLayout
  {
    unsigned int dimension    = 2;
    unsigned int n_bodies     = 1;
    unsigned int n_conditions = 1;
  };

  /// What the input describes, fixed for the whole run.
  template <int dim>
  struct ModelDescription
  {
    const std::vector<BodyDescription<dim>> &bodies;
    /// bodies.size(), for the rooms that do not read the bodies room
    unsigned int n_bodies = 0;
    /// Material 2 b is body b's, 2 b + 1 that of its Material region.
    const std::vector<std::unique_ptr<Material<dim>>> &materials;
    const std::vector<BoundaryCondition<dim>>         &conditions;
    /// What the rooms above fem lend for the whole run, by type: the
    /// contact room's Contact (its parameters and per-body data; Contact/
    /// Enabled may be false). contact.h has the typed accessor.
    TypedParts     parts;
    Tensor<1, dim> gravity;
    bool           quasi_static = false;
    /// Meshing/Remesh: false for plain FEM on the initial connectivity.
    bool remesh = true;
    /// 2D: plane stress (Plane model) instead of plane strain.
    bool plane_stress = false;
    /// 2D: the thickness of the slab the model stands for, m (1 in 3D):
    /// the body forces, loads, contact forces, masses and energies of the
    /// mechanics are those of the whole thickness.
    double thickness = 1.;
  };

  /**
   * What a hook sees. The pointers are set where the loop has the object:
   * the mesh of the step (topology, space, and in `parts` the contact
   * elements and their detection's counts) from remesh() on, the converged
   * result from after_solve on; they are null (not lent) elsewhere.
   */
  template <int dim>
  struct StepContext
  {
    MPI_Comm                     comm;
    bool                         root; ///< rank 0 (prints, writes)
    std::ostream                &out;  ///< the run's screen output
    const ModelDescription<dim> &model;
    ParticleCloud<dim>          &cloud;

    /// The step being taken (1 for the first; 0 at t = 0).
    unsigned int step = 0;
    /// The time the cloud is at: the start of the step up to after_solve,
    /// its end (t + dt) from after_update on, s.
    double time = 0.;
    /// The accepted time step (after any cuts), s.
    double dt = 0.;

    const MeshTopology<dim> *topology = nullptr;
    const FESpace<dim>      *space    = nullptr;
    const StepResult<dim>   *result   = nullptr;
    /// What the rooms above fem lend for this step, by type (the contact
    /// elements of the step's mesh: contact.h has the typed accessors).
    TypedParts parts = TypedParts();
  };

  /**
   * The interface. Every hook has an empty default; a module overrides the
   * ones it needs. Order of the calls in a run (doc/architecture.md):
   *   parse_parameters, enabled  -- once, after the input is read
   *                                 (read_model for a module without entries)
   *   initialize, lend           -- once, after the particles are made
   *   write_header               -- fresh runs: with the run's header
   *   at_start                   -- fresh runs: t = 0, after the initial mesh
   *   load                       -- resumed runs, instead of at_start
   *   per step: before_mesh, add_contributions (each try of the solve),
   *             after_solve, after_update, add_statistics
   *   save                       -- at every checkpoint
   *   write_summary, fill_summary -- at the end
   */
  template <int dim>
  class StepModule
  {
  public:
    virtual ~StepModule() = default;

    /// Read the module's entries (the module enters its own subsection
    /// if it declared one) and decide whether the input enables it. The
    /// default hands the model to read_model: a module without entries of
    /// its own overrides that instead.
    virtual void
      parse_parameters(ParameterHandler &, const ModelDescription<dim> &model)
    {
      read_model(model);
    }
    /// What a module without entries of its own takes from the model, and
    /// whether it is enabled (called by the default parse_parameters).
    virtual void
      read_model(const ModelDescription<dim> &)
    {
    }
    /// Whether the input enables the module (after parse_parameters); the
    /// loop calls no other hook of a disabled module.
    virtual bool
      enabled() const
    {
      return true;
    }

    /// Once, after the particles are made: declare fields, find the
    /// particles or bodies the module follows. Throws InputError for a bad
    /// input.
    virtual void
      initialize(StepContext<dim> &)
    {
    }
    /// Once, after initialize: lend the other modules the module's typed
    /// data (ModelDescription::parts; it must live in the module), e.g.
    /// the volumes the machine's specific energy divides by.
    virtual void
      lend(TypedParts &) const
    {
    }
    /// Lines of the run's header (after the bodies), rank 0 only.
    virtual void
      write_header(const StepContext<dim> &, std::ostream &) const
    {
    }
    /// t = 0 of a fresh run, on the initial mesh: result is the initial
    /// state of a dynamic run (null when quasi-static).
    virtual void
      at_start(const StepContext<dim> &)
    {
    }

    /// Box 4 step 4 / 7a: before the step's mesh is built (after the
    /// particle refinement): insertion, release, removal of particles.
    virtual void
      before_mesh(StepContext<dim> &)
    {
    }
    /// Box 4 step 5: the terms the module adds to this step's equations
    /// (SystemContribution, system/contribution.h), owned by the module
    /// and valid until the solve returns. Called before every try of a
    /// step's solve (the step's mesh and contact elements in the context)
    /// and, in a dynamic run, for the initial state at t = 0.
    virtual void
      add_contributions(const StepContext<dim> &,
                        std::vector<SystemContribution<dim> *> &)
    {
    }

    /// End of Box 4 step 5: the step converged; the cloud is still at t.
    virtual void
      after_solve(StepContext<dim> &)
    {
    }
    /// Box 4 step 6b: the particles have been updated to t + dt.
    virtual void
      after_update(StepContext<dim> &)
    {
    }
    /// The module's columns of the step's statistics row.
    virtual void
      add_statistics(const StepContext<dim> &, Statistics &) const
    {
    }
    /// Lines of the report at the end of the run, rank 0 only.
    virtual void
      write_summary(const StepContext<dim> &, std::ostream &) const
    {
    }

    /// The module's part of what run() returns.
    virtual void
      fill_summary(const StepContext<dim> &, RunSummary<dim> &) const
    {
    }

    /// The module's state in a checkpoint, declared once: one named item
    /// per member that holds it (items.add("released_volume",
    /// released_volume), checkpoint_group.h). save and load walk this one
    /// list, so what a resume reads is what the checkpoint wrote, by
    /// name. Members sized by the input must have their size by then
    /// (initialize runs before a resume's load).
    virtual void
      declare_checkpoint(CheckpointItems &)
    {
    }

    /// The declared items into the module's group (every checkpoint).
    void
      save(CheckpointGroup &group)
    {
      CheckpointItems items;
      declare_checkpoint(items);
      items.save(group);
    }
    /// The declared items back from the module's group (a resume); throws
    /// std::runtime_error, naming the module and the dataset, when one is
    /// missing or has another shape.
    void
      load(const CheckpointGroup &group)
    {
      CheckpointItems items;
      declare_checkpoint(items);
      items.load(group);
    }
  };

  /// A registered module: how to declare its parameters and make it.
  struct StepModuleInfo
  {
    /// Unique; also the name of its checkpoint group (no blanks or dots).
    std::string name;
    /// One line for --help and the docs.
    std::string description;
    /// The hooks and the statistics columns of the modules are called in
    /// increasing order.
    int order = 0;
    /// The run report at the end lists the modules in this order.
    int summary_order = 0;
    std::function<void(ParameterHandler &, const InputLayout &)>
                                                    declare_parameters;
    std::function<std::unique_ptr<StepModule<2>>()> create_2d;
    std::function<std::unique_ptr<StepModule<3>>()> create_3d;
  };

  /// Add a module to the registry (the registration macro calls it);
  /// throws std::logic_error on a duplicate name. Returns true.
  bool
    register_step_module(const StepModuleInfo &info);

  /// Every registered module, by increasing order.
  std::vector<StepModuleInfo>
    registered_step_modules();

  /// A new instance of every registered module, by increasing order, with
  /// its registration.
  template <int dim>
  std::vector<std::pair<StepModuleInfo, std::unique_ptr<StepModule<dim>>>>
    create_step_modules();

  namespace internal
  {
    /// Whether M has a static declare_parameters(ParameterHandler &,
    /// const InputLayout &) (entries per body, e.g. "Body N/...").
    template <typename M, typename = void>
    struct has_layout_declare_parameters : std::false_type
    {
    };
    template <typename M>
    struct has_layout_declare_parameters<
      M,
      std::void_t<
        decltype(M::declare_parameters(std::declval<ParameterHandler &>(),
                                       std::declval<const InputLayout &>()))>>
        : std::true_type
    {
    };

    /// Whether M has a static declare_parameters(ParameterHandler &).
    template <typename M, typename = void>
    struct has_declare_parameters : std::false_type
    {
    };
    template <typename M>
    struct has_declare_parameters<M,
                                  std::void_t<decltype(M::declare_parameters(
                                    std::declval<ParameterHandler &>()))>>
        : std::true_type
    {
    };

    /// M::declare_parameters(prm[, layout]), if M has entries.
    template <typename M>
    void
      declare_parameters_of(ParameterHandler &prm, const InputLayout &layout)
    {
      if constexpr (has_layout_declare_parameters<M>::value)
        M::declare_parameters(prm, layout);
      else if constexpr (has_declare_parameters<M>::value)
        M::declare_parameters(prm);
      else
        (void)prm, (void)layout;
    }

    template <template <int> class M>
    StepModuleInfo
      make_step_module_info(const char *name,
                            const int   order,
                            const int   summary_order,
                            const char *description)
    {
      StepModuleInfo info;
      info.name               = name;
      info.description        = description;
      info.order              = order;
      info.summary_order      = summary_order;
      info.declare_parameters = [](ParameterHandler  &prm,
                                   const InputLayout &layout) {
        if (layout.dimension == 2)
          declare_parameters_of<M<2>>(prm, layout);
        else
          declare_parameters_of<M<3>>(prm, layout);
      };
      info.create_2d = []() { return std::make_unique<M<2>>(); };
      info.create_3d = []() { return std::make_unique<M<3>>(); };
      return info;
    }
  } // namespace internal
} // namespace pfem

/**
 * Register the class template Module (Module<dim> derives from
 * StepModule<dim>; a module with input entries has a static
 * declare_parameters(ParameterHandler &), or
 * declare_parameters(ParameterHandler &, const InputLayout &) when its
 * entries repeat per body, that declares them)
 * under a name, with its order of call and of the run report. Put it in the
 * module's .cc file, at namespace scope inside namespace pfem.
 */
#define PFEM_REGISTER_STEP_MODULE(                                     \
  Module, name, order, summary_order, description)                     \
  namespace                                                            \
  {                                                                    \
    const bool pfem_step_module_registered_##Module =                  \
      ::pfem::register_step_module(                                    \
        ::pfem::internal::make_step_module_info<Module>(name,          \
                                                        order,         \
                                                        summary_order, \
                                                        description)); \
  }
