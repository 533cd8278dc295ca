// The time loop (Box 4): the only place that knows the order of the steps.
#pragma once

#include <pfem/bodies/body.h>
#include <pfem/core/input.h>
#include <pfem/core/particle_cloud.h>
#include <pfem/core/run_summary.h>
#include <pfem/core/step_module.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace pfem
{
  /// Declare every entry of an input with the given layout.
  void
    declare_all_parameters(ParameterHandler &prm, const InputLayout &layout);

  /// The placeholder "<input>" of Output/Directory and Output/Base name
  /// (their defaults: results/<input> and <input>), the input file's name
  /// without its directory and extension.
  inline constexpr const char *input_placeholder = "<input>";

  /// Replaces input_placeholder in Output/Directory and Output/Base name by
  /// `input_name` (what `pfem input.prm` does with "input"; a program that
  /// runs a Simulator itself passes its own name, or the Simulator uses
  /// "solution": results/solution/solution.csv).
  void
    name_output_after(ParameterHandler &prm, const std::string &input_name);

  /// First pass over an input file: Dimension and the list lengths.
  InputLayout
    read_input_layout(const std::string &filename);

  /// The same from an input already read (includes expanded).
  InputLayout
    read_input_layout(const InputFile &input);

  template <int dim>
  class Simulator
  {
  public:
    /// Reads everything from a handler that has parsed the input (declared
    /// with declare_all_parameters); throws InputError on a bad value.
    Simulator(const MPI_Comm     comm,
              ParameterHandler  &prm,
              const InputLayout &layout,
              const std::string &input_directory,
              std::ostream      &out);
    ~Simulator();

    /// Make the particles of every body, check the boundary conditions,
    /// build the initial mesh (throws InputError on an empty particle set).
    void
      setup();

    /// Make run() continue from the newest checkpoint-<step>.h5 in the
    /// output directory instead of t = 0 (call after setup()). Throws from
    /// run() when there is none or it does not fit this input.
    void
      resume_from_newest_checkpoint();

    /// `pfem --restart`: a fresh run even where the output directory holds
    /// the checkpoint of a run that did not finish (its files are moved
    /// aside as an earlier run's always are). Without it such a run is
    /// refused (InputError on Output/Directory), since a forgotten
    /// --resume would otherwise set that checkpoint aside.
    void
      restart_over_unfinished_run();

    /// `pfem --check`: sets up the model (setup() if not yet done), builds
    /// the first mesh and its contact elements, and runs the set-up checks
    /// of a run's start without stepping or writing a file: an error
    /// throws (InputError naming the entry), the numbers the checks derive
    /// (spacings, wave speeds, crack-band limits, rest distances, the
    /// motion per step) and the warnings a run would print go to the
    /// output stream (rank 0). Returns the number of warnings.
    unsigned int
      check();

    /// Run to the end time. Throws std::runtime_error when a step fails at
    /// the minimum time step.
    RunSummary<dim>
      run();

    const ParticleCloud<dim> &
      particles() const
    {
      return cloud;
    }

  private:
    // The stages of run(), in their order (doc/architecture.md).
    /// Output, solver and modules; t = 0 (initial mesh, initial
    /// acceleration, header, first VTU) or the resumed checkpoint.
    void
      start_run();
    /// The clock's trial time step; Box 4 step 4 (particle refinement on
    /// the previous mesh); modules' before_mesh.
    void
      start_step();
    /// Box 4 step 7 (the meshing strategy), the FE space, the contact
    /// elements, the states at the integration points.
    void
      remesh();
    /// Box 4 step 5: Newton/Newmark, halving the time step on failure;
    /// modules' after_solve. False when a stop signal came during the step
    /// (Checkpoint/Stop at a signal = at once): the step is abandoned.
    bool
      solve_with_cuts();
    /// Box 4 step 6: Box 1 increments to the particles, x += du; the clock
    /// advances; modules' after_update.
    void
      update_particles();
    /// VTU, the statistics row (CSV), the progress line.
    void
      postprocess();
    /// Every Interval steps, after Wall time interval, at the end and on
    /// SIGTERM / SIGINT; returns the signal that stops the run (received
    /// by any rank, the same on all), 0 to go on.
    int
      maybe_checkpoint();
    /// A step abandoned at a stop signal: the checkpoint of the state the
    /// step started from (the last accepted step); returns the signal.
    int
      checkpoint_abandoned_step();
    /// The report at the end and what run() returns.
    RunSummary<dim>
      finish_run(const int interrupted);

    struct Impl;
    std::unique_ptr<Impl> impl;
    ParticleCloud<dim>    cloud;
  };
} // namespace pfem
