// The time loop (Box 4): the only place that knows the order of the steps.
#pragma once

#include <pfem/bodies/body.h>
#include <pfem/core/particle_cloud.h>
#include <pfem/fem/mechanics.h>
#include <pfem/materials/material.h>
#include <pfem/meshing/alpha_shape_mesher.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace pfem
{
  /// Counts that decide which subsections exist; read in a first pass.
  struct InputLayout
  {
    unsigned int dimension           = 2;
    unsigned int n_bodies            = 1;
    unsigned int n_conditions        = 1;
  };

  /// Declare every entry of an input with the given layout.
  void
  declare_all_parameters(ParameterHandler &prm, const InputLayout &layout);

  /// First pass over an input file: Dimension and the list lengths.
  InputLayout
  read_input_layout(const std::string &filename);

  /// What a finished run reports (same on every rank).
  template <int dim>
  struct RunSummary
  {
    unsigned int                steps      = 0;
    unsigned int                step_cuts  = 0;
    double                      final_time = 0.;
    double                      kinetic_energy = 0., strain_energy = 0.,
                                gravity_energy = 0., contact_energy = 0.,
                                external_work = 0.,
                                initial_total_energy = 0.;
    std::vector<Tensor<1, dim>> monitor_displacement;
    std::vector<Tensor<1, dim>> reactions;
    /// Resultant contact force on each body at the end, N (empty when
    /// contact is off).
    std::vector<Tensor<1, dim>> contact_force;
    unsigned int                total_newton_iterations = 0;
    /// The signal (SIGTERM, SIGINT) that stopped the run before its end
    /// after writing a checkpoint; 0 when it ran to the end.
    int interrupted = 0;
  };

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
    struct Impl;
    std::unique_ptr<Impl> impl;
    ParticleCloud<dim>    cloud;
  };
} // namespace pfem
