// The state of a Simulator (its Impl), shared by the files of the
// simulator room: setup.cc (input, particles, t = 0, resume) and
// simulator.cc (the loop). Not installed: no other room reads it.
#pragma once

#include <pfem/contact/contact.h>
#include <pfem/core/input.h>
#include <pfem/core/progress.h>
#include <pfem/core/step_module.h>
#include <pfem/fem/mechanics.h>
#include <pfem/io/checkpoint.h>
#include <pfem/io/columns.h>
#include <pfem/io/output.h>
#include <pfem/io/run_files.h>
#include <pfem/postprocess/plane_strain_stress.h>
#include <pfem/simulator/meshing_strategy.h>
#include <pfem/simulator/simulator.h>
#include <pfem/simulator/time_stepper.h>
#include <pfem/system/fe_space.h>
#include <pfem/transfer/transfer.h>

#include "log_tee.h"
#include "run_settings.h"

#include <deal.II/base/utilities.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace pfem
{
  template <int dim>
  struct Simulator<dim>::Impl
  {
    using Clock = std::chrono::steady_clock;

    Impl(const MPI_Comm comm, std::ostream &screen, ParticleCloud<dim> &cloud)
        : comm(comm)
        , tee(screen.rdbuf())
        , out(&tee)
        , root(Utilities::MPI::this_mpi_process(comm) == 0)
        , cloud(cloud)
        , model{bodies, 0, materials, conditions, {}, {}, false, true}
    {
      if (!root)
        tee.hold_nothing();
      // the contact room's Contact, for the modules (run_contact)
      model.parts.lend(contact);
    }

    MPI_Comm comm;
    /// The screen and, from start_run on, <base>.log (rank 0).
    LogTee tee;
    /// mutable: the const hooks print too
    mutable std::ostream out;
    bool                 root;
    ParticleCloud<dim>  &cloud;

    // ---- the model, read from the input ----
    std::vector<BodyDescription<dim>>           bodies;
    std::vector<std::unique_ptr<Material<dim>>> materials;
    std::vector<BoundaryCondition<dim>>         conditions;
    BoundaryTagRegistry                         registry;
    TimeIntegrationParameters                   time_parameters;
    NewtonParameters                            newton;
    MeshingSettings<dim>                        meshing_settings;
    ContactParameters                           contact_parameters;
    Contact<dim>                                contact;
    ModelDescription<dim>                       model;
    /// The step modules the input enables, by their order.
    std::vector<std::pair<StepModuleInfo, std::unique_ptr<StepModule<dim>>>>
      modules;

    // ---- output and checkpoints ----
    OutputSettings     output;
    CheckpointSettings checkpoints;
    bool               resume  = false;
    bool               restart = false;
    /// The state the step in progress started from (stop_at_once): what
    /// a signal during the step checkpoints.
    std::unique_ptr<ParticleCloud<dim>> snapshot_cloud;
    RunState<dim>                       snapshot_state;
    /// Quasi-static with contact between bodies: per body, the rigid-body
    /// motion its constraints leave free ("" when they hold it), which only
    /// contact can hold; empty otherwise.
    std::vector<std::string> free_motion;
    CheckpointLayout         checkpoint_layout;
    /// The run's complete input (<base>.input.prm of a fresh run).
    std::string input_copy;
    /// The output directory, held while the run writes there.
    std::unique_ptr<OutputDirectoryLock> lock;

    /// The initial connectivity (cloud indices), for Remesh = false.
    std::vector<std::array<unsigned int, dim + 1>> initial_cells;
    MeshTopology<dim>                              initial_topology;

    // ---- the run ----
    TimeStepper                           stepper;
    std::unique_ptr<MeshingStrategy<dim>> meshing;
    std::unique_ptr<MechanicsSolver<dim>> solver;
    std::unique_ptr<VtuWriter<dim>>       vtu;
    std::unique_ptr<CsvWriter>            csv;
    std::vector<std::string>              csv_columns;
    long long                             csv_continue_after = -1;
    std::unique_ptr<Progress>             progress_line;
    Statistics                            row;
    unsigned int                          step_cuts = 0, newton_iterations = 0;
    Clock::time_point                     last_checkpoint_wall;

    /// Meshing/Reuse FE space: a cache (doc/architecture.md), the last step's
    /// FE space, moved to the next step when the remesh gives the same body
    /// elements; dropped otherwise, and not checkpointed: a run that
    /// rebuilds the space at every step gives the same digits
    /// (tests/app/*_rebuilt_2d).
    std::unique_ptr<FESpace<dim>> space_cache;

    // ---- the step being taken (lives for one step) ----
    struct Step
    {
      Clock::time_point                    start;
      StepTimings                          timings;
      double                               dt   = 0.;
      unsigned int                         cuts = 0;
      RefinementStatistics                 refined;
      MeshTopology<dim>                    topology;
      std::unique_ptr<FESpace<dim>>        space;
      bool                                 space_reused = false;
      std::vector<MaterialPointState<dim>> states;
      StepResult<dim>                      result;
      std::vector<ContactElement<dim>>     contact_elements;
      ContactStatistics                    contact_statistics;
      bool                                 solved = false;
    } step;

    /// The run state between two steps, as a checkpoint stores it (with
    /// the modules' and the meshing strategy's own state).
    RunState<dim>
      run_state()
    {
      RunState<dim> state;
      state.step                    = stepper.step();
      state.time                    = stepper.time();
      state.dt                      = stepper.current_time_step();
      state.next_output_time        = stepper.next_output();
      state.step_cuts               = step_cuts;
      state.total_newton_iterations = newton_iterations;
      state.vtu_counter             = vtu->next_number();
      state.vtu_records             = vtu->pvd_records();
      state.contact_rest_distances  = contact.rest_distance_rows();
      meshing->save(state);
      for (const auto &module : modules)
        {
          state.modules.emplace_back(module.first.name,
                                     CheckpointGroup(module.first.name));
          module.second->save(state.modules.back().second);
        }
      return state;
    }

    /// A stop signal on any rank (the same on all; collective): its number,
    /// 0 for none.
    int
      stop_requested() const
    {
      int signal = stop_signal_received();
      MPI_Allreduce(MPI_IN_PLACE, &signal, 1, MPI_INT, MPI_MAX, comm);
      return signal;
    }

    /// What the hooks see now.
    StepContext<dim>
      context()
    {
      StepContext<dim> c{comm, root, out, model, cloud};
      c.step = advanced ? stepper.step() : stepper.step() + 1;
      c.time = stepper.time();
      c.dt   = step.dt;
      if (step.space)
        {
          c.topology = &step.topology;
          c.space    = step.space.get();
          c.parts.lend(step.contact_elements);
          c.parts.lend(step.contact_statistics);
        }
      if (step.solved)
        c.result = &step.result;
      return c;
    }
    /// What the solve of the step in `step` reads: its mesh, the states
    /// at t, the time and the modules' contributions (add_contributions).
    StepInput<dim>
      step_input(const std::vector<MaterialPointState<dim>> &states)
    {
      StepInput<dim> input;
      input.cloud                 = &cloud;
      input.topology              = &step.topology;
      input.space                 = step.space.get();
      input.old_states            = &states;
      input.time                  = stepper.time();
      input.dt                    = step.dt;
      input.active_set_iterations = contact_parameters.active_set_iterations;
      input.cuts                  = step.cuts;
      call([&](StepModule<dim> &module, StepContext<dim> &c) {
        module.add_contributions(c, input.contributions);
      });
      return input;
    }
    /// The clock has moved past the step in `step` (true between steps).
    bool advanced = true;

    template <typename Hook>
    void
      call(const Hook &hook)
    {
      StepContext<dim> c = context();
      for (auto &m : modules)
        hook(*m.second, c);
    }
    /// Call one hook of every module in the run's order (the hooks that
    /// see the step's context and nothing else: initialize, before_mesh,
    /// after_solve, after_update).
    void
      call(void (StepModule<dim>::*hook)(StepContext<dim> &))
    {
      call([hook](StepModule<dim> &module, StepContext<dim> &c) {
        (module.*hook)(c);
      });
    }

    /// 2D plane strain: sigma_zz of the particles for the VTU (what the
    /// plane_strain module lends), else null.
    const std::vector<double> *
      out_of_plane_stress() const
    {
      const auto *source = model.parts.template find<OutOfPlaneStress<dim>>();
      return source != nullptr ? &source->stress_zz(cloud) : nullptr;
    }

    /// The MPI rank that owns each element of the topology.
    std::vector<unsigned int>
      owners(const FESpace<dim> &space) const
    {
      std::vector<unsigned int> owner(space.triangulation.n_active_cells());
      for (const auto &cell : space.triangulation.active_cell_iterators())
        owner[space.cell_to_topology[cell->active_cell_index()]] =
          cell->subdomain_id();
      return owner;
    }

    void
      print_header(const MeshTopology<dim> &topology,
                   const FESpace<dim>      &space) const;
    /// Quasi-static with free_motion: throws when a body whose constraints
    /// leave a rigid-body motion free is touched by no contact element in
    /// compression at the start of the step (the singular tangent does not
    /// depend on the time step: no cut can help).
    void
      check_bodies_held(const std::vector<ContactElement<dim>> &elements) const;
    /// t = 0, the contact elements of the first mesh: bodies closer than
    /// their prior gap (overlapping ones throw, Contact::check_initial_gaps).
    /// In a dynamic run with Contact/Initial closure = rest they rest there
    /// (`elements` detected again; `at_rest`: the header lines); otherwise a
    /// dynamic run gets the `warning`. Quasi-static: neither.
    struct InitialClosureNotes
    {
      std::string at_rest, warning;
    };
    InitialClosureNotes
      settle_initial_closure(const MeshTopology<dim>          &topology,
                             std::vector<ContactElement<dim>> &elements,
                             ContactStatistics                &statistics);
    /// Writes the checkpoint of (cloud, state) and prints its line, with
    /// `note` after the file name; returns the file.
    std::string
      write_and_report_checkpoint(const ParticleCloud<dim> &cloud,
                                  const RunState<dim>      &state,
                                  const std::string        &note = "");
    void
      resume_from_checkpoint();
    /// The contact room's per-body data (moduli, spacing) of the cloud.
    void
      setup_contact();
    void
      start_at_zero();
    /// The subsections Output and Checkpoint (Simulator's constructor).
    void
      parse_output_and_checkpoint(ParameterHandler &prm);
    /// The bodies (their materials) and the boundary conditions; returns
    /// the bodies' names.
    std::vector<std::string>
      parse_bodies_and_conditions(ParameterHandler  &prm,
                                  const InputLayout &layout,
                                  const std::string &input_directory,
                                  const bool         plane_stress);
    /// The step modules the input enables, in their order.
    void
      create_modules(ParameterHandler &prm);
    /// The run's meshing strategy (start_run, check).
    void
      make_meshing();

    // ---- the set-up checks (model_checks.cc) ----
    /// At the end of setup(): the warnings (setup_warnings) of a Young's
    /// modulus below any solid's (a unit slip, or a gel) and of loads (own
    /// weight, pressure, traction) of more than half the modulus.
    std::vector<std::string>
                             check_model_at_setup() const;
    std::vector<std::string> setup_warnings;
    /// On the first mesh (start_at_zero, check): an element at or above a
    /// damage law's crack-band limit 2 E G_f / f_t^2 throws InputError
    /// (entry Fracture energy) with the spacing and the G_f to use, a
    /// Softening length at or above it throws too; a Softening length the
    /// finest elements do not resolve adds to setup_warnings.
    void
      check_crack_band(const MeshTopology<dim> &topology);
    /// After setup_contact: setup_warnings and a prescribed motion that
    /// moves a body by more than another body's particle spacing within
    /// one time step (the lines a run prints as "warning:").
    std::vector<std::string>
      model_warnings() const;
    /// The body other than `body` with the finest median spacing: (h, b).
    std::pair<double, unsigned int>
      finest_other_body(const unsigned int body) const;
    /// --check: ", closure <m> m (<f> of the rest distance) under the
    /// compressive strength <p> Pa of '<body>' ...": how far the contact
    /// of bodies a, b closes below its rest distance when it presses with
    /// the softer body's compressive strength (Eq. 11 at the pair's K);
    /// "" when neither its Material nor its Region material is a
    /// Drucker-Prager damage law (no strength to press with).
    std::string
      contact_closure_line(const unsigned int a, const unsigned int b) const;
    /// --check: the numbers the checks are derived from, one line each.
    void
      write_derived_numbers(
        std::ostream                           &os,
        const std::vector<ContactElement<dim>> &contact_elements) const;
  };

} // namespace pfem
