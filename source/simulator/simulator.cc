// The time loop of Box 4 as named stages. The loop orders the stages and
// calls the step modules' hooks; the physics is in the rooms and modules
// (doc/architecture.md).
#include "simulator_impl.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace pfem
{
  template <int dim>
  void
    Simulator<dim>::resume_from_newest_checkpoint()
  {
    impl->resume = true;
  }

  template <int dim>
  void
    Simulator<dim>::restart_over_unfinished_run()
  {
    impl->restart = true;
  }

  template <int dim>
  Simulator<dim>::~Simulator() = default;

  template <int dim>
  RunSummary<dim>
    Simulator<dim>::run()
  {
    if (cloud.size() == 0)
      setup();
    start_run();
    int interrupted = 0;
    while (!impl->stepper.done())
      {
        if (impl->checkpoints.stop_at_once)
          {
            // what a signal during the step checkpoints
            *impl->snapshot_cloud = cloud;
            impl->snapshot_state  = impl->run_state();
          }
        start_step();
        remesh();
        if (!solve_with_cuts())
          {
            interrupted = checkpoint_abandoned_step();
            break;
          }
        update_particles();
        postprocess();
        interrupted = maybe_checkpoint();
        if (interrupted != 0)
          break;
      }
    return finish_run(interrupted);
  }

  // ---------------------------------------------------------------------
  // The stages
  // ---------------------------------------------------------------------
  template <int dim>
  void
    Simulator<dim>::start_run()
  {
    Impl &m = *impl;
    // the directory is this run's while it writes there; a fresh run
    // moves what an earlier one left out of the way (never mixes them)
    m.lock = std::make_unique<OutputDirectoryLock>(m.comm, m.output.directory);
    if (m.root && !m.lock->notice.empty())
      m.out << "pfem: " << m.lock->notice << "\n";
    if (!m.resume)
      {
        if (!m.restart)
          refuse_over_unfinished_run(m.comm,
                                     m.output.directory,
                                     m.output.base_name);
        const std::string moved =
          move_earlier_run_aside(m.comm,
                                 m.output.directory,
                                 m.output.base_name,
                                 m.checkpoint_layout.inputs,
                                 m.checkpoint_layout.default_inputs);
        if (m.root && !moved.empty())
          m.out << "pfem: " << moved << "\n";
        write_input_copy(m.comm,
                         m.output.directory,
                         m.output.base_name,
                         m.input_copy);
      }
    // what the run prints, beside its results (a resumed run's appended)
    if (m.root &&
        !m.tee.open(m.output.directory + "/" + m.output.base_name + ".log",
                    m.resume))
      m.out << "pfem: cannot write the log '" << m.output.directory << "/"
            << m.output.base_name << ".log'; the run goes on without it\n";
    m.solver = std::make_unique<MechanicsSolver<dim>>(m.comm,
                                                      m.materials,
                                                      m.conditions,
                                                      m.time_parameters,
                                                      m.newton,
                                                      m.model.gravity);
    m.solver->set_thickness(m.model.thickness);
    if (m.checkpoints.stop_at_once)
      {
        m.snapshot_cloud = std::make_unique<ParticleCloud<dim>>();
        m.solver->set_stop_check([&m]() { return m.stop_requested() != 0; });
      }
    m.vtu = std::make_unique<VtuWriter<dim>>(m.comm,
                                             m.output.directory,
                                             m.output.base_name,
                                             m.output.vtu_encoding());
    m.make_meshing();

    // the modules see the particles as made (they declare their fields
    // before a checkpoint is read into them)
    m.setup_contact();
    m.call(&StepModule<dim>::initialize);
    for (auto &module : m.modules)
      module.second->lend(m.model.parts);
    if (m.resume)
      {
        m.resume_from_checkpoint();
        if (m.root)
          mark_run_finished(m.output.directory, m.output.base_name, false);
      }
    else
      m.start_at_zero();
    // from the time the run starts at: a resumed run's ETA is from its own
    // pace, not from the wall time it has run as if it had started at 0
    m.progress_line =
      std::make_unique<Progress>(m.stepper.time(), m.stepper.end_time());
    m.last_checkpoint_wall = Impl::Clock::now();
  }

  template <int dim>
  void
    Simulator<dim>::start_step()
  {
    Impl &m = *impl;
    if (m.meshing_settings.reuse_space && m.step.space)
      m.space_cache = std::move(m.step.space);
    m.step       = typename Impl::Step();
    m.advanced   = false;
    m.step.start = Impl::Clock::now();
    m.step.dt    = m.stepper.trial_time_step();
    {
      ScopedPhase phase(m.step.timings.mesh);
      m.step.refined = m.meshing->refine(cloud);
    }
    m.call(&StepModule<dim>::before_mesh);
  }

  template <int dim>
  void
    Simulator<dim>::remesh()
  {
    Impl &m = *impl;
    auto &s = m.step;
    {
      ScopedPhase phase(s.timings.mesh);
      s.topology = m.meshing->build(cloud);
      // the last step's space, when its elements are the same
      if (m.space_cache && m.space_cache->move_to(cloud, s.topology))
        {
          s.space        = std::move(m.space_cache);
          s.space_reused = true;
        }
      else
        {
          m.space_cache.reset();
          s.space = std::make_unique<FESpace<dim>>(m.comm);
          s.space->reinit(cloud, s.topology);
        }
      // §3.1: the contact elements of this mesh
      if (m.contact_parameters.enabled)
        s.contact_elements =
          m.contact.detect(cloud, s.topology, s.contact_statistics);
    }
    ScopedPhase phase(s.timings.transfer);
    s.states = m.meshing->integration_point_states(cloud, *s.space);
  }

  template <int dim>
  bool
    Simulator<dim>::solve_with_cuts()
  {
    Impl &m = *impl;
    auto &s = m.step;
    // a signal during the remesh: before the first Newton iteration
    if (m.checkpoints.stop_at_once && m.stop_requested() != 0)
      return false;
    if (!m.free_motion.empty())
      m.check_bodies_held(s.contact_elements);
    while (true)
      {
        s.result = m.solver->solve_step(m.step_input(s.states));
        s.timings.build += s.result.timings.build;
        s.timings.solve += s.result.timings.solve;
        if (m.root)
          for (const auto &line : s.result.newton_log)
            m.out << "step " << m.stepper.step() + 1 << " (dt = " << s.dt
                  << " s)" << line << '\n';
        if (s.result.abandoned)
          return false;
        if (s.result.converged)
          break;
        // the run stops: the failure, the time step it failed with, and
        // why no smaller one is tried
        const auto stop = [&](const std::string &reason) {
          std::ostringstream why;
          why << "step " << m.stepper.step() + 1
              << " from t = " << m.stepper.time() << " s failed ("
              << s.result.failure << ") with dt = " << s.dt << " s; " << reason;
          throw std::runtime_error(why.str());
        };
        if (s.result.cut_cannot_help)
          stop("a smaller time step cannot help");
        // (cut leaves dt as it is when it refuses)
        if (!m.stepper.cut(s.dt))
          {
            std::ostringstream reason;
            reason << "half of it is below the minimum time step "
                   << m.stepper.minimum_time_step()
                   << " s (Time/Minimum time step)";
            stop(reason.str());
          }
        ++s.cuts;
        if (m.root)
          m.out << "step " << m.stepper.step() + 1 << ": " << s.result.failure
                << "; retrying with dt = " << s.dt << " s\n";
      }
    m.step_cuts += s.cuts;
    if (s.result.linear_fallbacks > 0 && m.root)
      m.out << "step " << m.stepper.step() + 1 << ": the iterative linear "
            << "solver did not converge in " << s.result.linear_fallbacks
            << " of the step's Newton iterations; the direct solver solved "
               "those systems (Newton/Linear solver fallback)\n";
    if (s.result.newton_halvings > 0 && m.root)
      m.out << "step " << m.stepper.step() + 1 << ": "
            << s.result.newton_halvings
            << " Newton corrections halved: their iterate inverted an "
               "element (Newton/Maximum correction halvings)\n";
    if (s.result.active_set_unstable && m.root)
      m.out << "step " << m.stepper.step() + 1
            << ": the contact active set still changed in "
            << s.result.active_set_changes << " elements after "
            << s.result.active_set_iterations
            << " iterations; accepted on the residual (Contact/Active set "
               "iterations)\n";
    s.solved = true;
    m.call(&StepModule<dim>::after_solve);
    return true;
  }

  template <int dim>
  void
    Simulator<dim>::update_particles()
  {
    Impl                  &m      = *impl;
    auto                  &s      = m.step;
    const StepResult<dim> &result = s.result;
    {
      ScopedPhase phase(s.timings.transfer);
      integration_points_to_particles(
        result, *s.space, cloud, m.meshing_settings.transfer.stress_transfer);
    }
    const double         dt = s.dt;
    const Tensor<1, dim> g  = m.model.gravity;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if (s.topology.particle_in_mesh[p])
        {
          cloud.position[p] += result.delta_u[p];
          cloud.displacement[p] += result.delta_u[p];
          cloud.velocity[p]     = result.velocity[p];
          cloud.acceleration[p] = result.acceleration[p];
        }
      else if (!m.model.quasi_static)
        {
          // §2.2: a particle in no element flies ballistically.
          const Tensor<1, dim> du = dt * cloud.velocity[p] + 0.5 * dt * dt * g;
          cloud.position[p] += du;
          cloud.displacement[p] += du;
          cloud.velocity[p] += dt * g;
          cloud.acceleration[p] = g;
        }
    m.stepper.advance(dt, s.cuts);
    m.advanced = true;
    m.newton_iterations += result.newton_iterations;
    m.call(&StepModule<dim>::after_update);
  }

  template <int dim>
  void
    Simulator<dim>::postprocess()
  {
    Impl &m = *impl;
    auto &s = m.step;
    if (m.stepper.output_due() && m.output.write_vtu)
      {
        ScopedPhase phase(s.timings.output);
        m.vtu->write(m.stepper.time(),
                     cloud,
                     s.topology.cells,
                     s.topology.cell_body,
                     m.owners(*s.space),
                     m.out_of_plane_stress());
      }
    s.timings.total =
      std::chrono::duration<double>(Impl::Clock::now() - s.start).count();

    Statistics &row = m.row;
    row.clear();
    row.add("step", m.stepper.step());
    row.add("time", m.stepper.time());
    row.add("dt", s.dt);
    row.add("newton_iterations", s.result.newton_iterations);
    row.add("linear_iterations", s.result.linear_iterations);
    row.add("linear_fallbacks", s.result.linear_fallbacks);
    row.add("newton_halvings", s.result.newton_halvings);
    row.add("newton_line_searches", s.result.newton_line_searches);
    row.add("step_cuts", s.cuts);
    row.add("particles", cloud.size());
    row.add("elements", s.topology.cells.size());
    row.add("contact_elements", s.contact_elements.size());
    row.add("slivers", s.topology.n_slivers);
    row.add("tessellated_bodies", s.topology.n_bodies_tessellated);
    row.add("fe_space_reused", s.space_reused ? 1u : 0u);
    row.add("inserted", s.refined.inserted);
    row.add("released", s.refined.released);
    const StepContext<dim> c = m.context();
    for (const auto &module : m.modules)
      module.second->add_statistics(c, row);
    row.add("mesh_time", s.timings.mesh);
    row.add("build_time", s.timings.build);
    row.add("solver_time", s.timings.solve);
    row.add("transfer_time", s.timings.transfer);
    row.add("output_time", s.timings.output);
    row.add("total_time", s.timings.total);
    if (!m.csv)
      {
        m.csv_columns = row.columns();
        m.csv         = std::make_unique<CsvWriter>(m.comm,
                                            m.output.directory + "/" +
                                              m.output.base_name + ".csv",
                                            m.csv_columns,
                                            m.csv_continue_after);
        // the unit and meaning of every column, beside it
        write_columns_file(m.comm,
                           m.output.directory,
                           m.output.base_name,
                           m.csv_columns,
                           dim,
                           m.model.thickness);
      }
    if (!row.has_columns(m.csv_columns))
      throw std::logic_error("the statistics columns changed during the run");
    m.csv->write_row(row.values());

    if (m.root && m.output.progress)
      m.out << m.progress_line->line(m.stepper.step(),
                                     m.stepper.time(),
                                     s.dt,
                                     s.result.newton_iterations,
                                     s.timings,
                                     m.output.print_timings)
            << "\n"
            << std::flush;
    m.meshing->finish_step(s.result, *s.space, cloud, std::move(s.topology));
  }

  template <int dim>
  int
    Simulator<dim>::maybe_checkpoint()
  {
    Impl &m = *impl;
    // The signal and the wall clock can differ between ranks, so the ranks
    // agree on them first (all must take part in the write).
    int stop_and_clock[2] = {stop_signal_received(),
                             m.root && m.checkpoints.wall_time > 0. &&
                               std::chrono::duration<double>(
                                 Impl::Clock::now() - m.last_checkpoint_wall)
                                   .count() >= m.checkpoints.wall_time};
    MPI_Allreduce(MPI_IN_PLACE, stop_and_clock, 2, MPI_INT, MPI_MAX, m.comm);
    const bool last = m.stepper.done();
    const bool checkpointing =
      m.checkpoints.interval > 0 || m.checkpoints.wall_time > 0.;
    const bool due = (m.checkpoints.interval > 0 &&
                      m.stepper.step() % m.checkpoints.interval == 0) ||
                     stop_and_clock[1] != 0 || (checkpointing && last);
    if (due || stop_and_clock[0] != 0)
      m.write_and_report_checkpoint(cloud, m.run_state());
    return last ? 0 : stop_and_clock[0];
  }

  template <int dim>
  std::string
    Simulator<dim>::Impl::write_and_report_checkpoint(
      const ParticleCloud<dim> &cloud,
      const RunState<dim>      &state,
      const std::string        &note)
  {
    const auto        start = Clock::now();
    const std::string file =
      write_checkpoint(comm, output.directory, checkpoint_layout, cloud, state);
    last_checkpoint_wall = Clock::now();
    if (root)
      {
        out << "checkpoint: step " << state.step << ", t = " << state.time
            << " s, " << file << note;
        if (output.print_timings)
          out << " (" << std::setprecision(3)
              << std::filesystem::file_size(file) / 1048576. << " MiB, "
              << std::chrono::duration<double>(Clock::now() - start).count()
              << " s)" << std::setprecision(6);
        out << "\n" << std::flush;
      }
    return file;
  }

  template <int dim>
  int
    Simulator<dim>::checkpoint_abandoned_step()
  {
    Impl     &m      = *impl;
    const int signal = m.stop_requested();
    m.write_and_report_checkpoint(*m.snapshot_cloud,
                                  m.snapshot_state,
                                  " (step " +
                                    std::to_string(m.snapshot_state.step + 1) +
                                    " abandoned at signal " +
                                    std::to_string(signal) + ")");
    return signal;
  }

  template <int dim>
  RunSummary<dim>
    Simulator<dim>::finish_run(const int interrupted)
  {
    Impl           &m = *impl;
    RunSummary<dim> summary;
    summary.steps                   = m.stepper.step();
    summary.final_time              = m.stepper.time();
    summary.step_cuts               = m.step_cuts;
    summary.total_newton_iterations = m.newton_iterations;
    summary.interrupted             = interrupted;
    const StepContext<dim> c        = m.context();
    // (a step abandoned at a signal, the clock not past it, leaves the
    // modules mid-step: no report of theirs)
    if (m.advanced)
      for (const auto &module : m.modules)
        module.second->fill_summary(c, summary);
    if (!m.root)
      return summary;
    if (!interrupted)
      mark_run_finished(m.output.directory,
                        m.output.base_name,
                        true,
                        "finished at step " + std::to_string(summary.steps) +
                          ", t = " + std::to_string(summary.final_time) +
                          " s\n");
    if (interrupted)
      {
        m.out << "pfem: stopped by signal " << interrupted << " after step "
              << summary.steps << " (t = " << summary.final_time
              << " s); continue with: pfem <input> --resume\n";
        return summary;
      }
    m.out << std::setprecision(8);
    m.out << "done: " << summary.steps << " steps to t = " << summary.final_time
          << " s, " << summary.total_newton_iterations << " Newton iterations, "
          << summary.step_cuts << " time-step cuts\n";
    std::vector<
      const std::pair<StepModuleInfo, std::unique_ptr<StepModule<dim>>> *>
      by_report;
    for (const auto &module : m.modules)
      by_report.push_back(&module);
    std::stable_sort(by_report.begin(),
                     by_report.end(),
                     [](const auto *a, const auto *b) {
                       return a->first.summary_order < b->first.summary_order;
                     });
    for (const auto *module : by_report)
      module->second->write_summary(c, m.out);
    if (m.output.write_vtu)
      m.out << "output: " << m.output.directory << "/" << m.output.base_name
            << ".pvd (ParaView), " << m.output.directory << "/"
            << m.output.base_name << ".csv\n";
    return summary;
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace pfem
