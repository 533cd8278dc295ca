// Checkpoint and restart: the whole state a PFEM run needs to take its next
// step, in one HDF5 file, so that a run interrupted at hour 20 resumes there
// and produces the same results as the uninterrupted run.
//
// The particle cloud is replicated (every MPI rank holds all particles, the
// mesh is rebuilt deterministically from it on every rank), so the state is
// the same on every rank: rank 0 alone writes it, and every rank reads the
// same file. A checkpoint therefore does not depend on the number of ranks
// that wrote it and resumes on any other number; no collective (parallel)
// HDF5 I/O is needed for data that are not distributed.
#pragma once

#include <pfem/core/checkpoint_group.h>
#include <pfem/core/particle_cloud.h>
#include <pfem/materials/material.h>
#include <pfem/meshing/alpha_shape_mesher.h>

#include <deal.II/base/mpi.h>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace pfem
{
  /**
   * Everything the time loop carries between two steps besides the cloud.
   */
  template <int dim>
  struct RunState
  {
    unsigned int step = 0;  ///< steps taken
    double       time = 0.; ///< simulated time, s
    double       dt   = 0.; ///< the next step's time step (possibly cut), s
    double       next_output_time = 0.; ///< 'Output/Time interval' only, s
    // summary counters, so that a resumed run prints the summary of the
    // uninterrupted one
    unsigned int step_cuts = 0, total_newton_iterations = 0;
    /// The damaged elements of the last mesh (ElementDamageMemory rows:
    /// dim + 1 particle ids, kappa, d).
    std::vector<double> damage_memory;
    /// The contact's rest distances taken at t = 0 (Contact/Initial
    /// closure = rest): rows (body a, body b, distance in m).
    std::vector<double> contact_rest_distances;
    // the VTU writer's file counter and the PVD records (time, file)
    unsigned int                                vtu_counter = 0;
    std::vector<std::pair<double, std::string>> vtu_records;
    /// The previous step's Delaunay / alpha-shape mesh, stored as it was:
    /// the particle refinement of the next step reads it, and rebuilding it
    /// from the moved particles would give another mesh.
    MeshTopology<dim> previous_topology;
    /// Remesh = false only: the fixed connectivity and the integration-point
    /// states per topology element.
    std::vector<std::array<unsigned int, dim + 1>> initial_cells;
    std::vector<MaterialPointState<dim>>           fem_state_cache;
    /// The step modules of the run, in their order, and each one's own
    /// state (its checkpoint group, the datasets of the items the module
    /// declares, by name). A checkpoint resumes only a run with the same
    /// modules.
    std::vector<std::pair<std::string, CheckpointGroup>> modules;
    /// The fingerprint of the inputs of the run that wrote it
    /// (CheckpointLayout::inputs); the caller compares.
    std::string inputs;
  };

  /**
   * What must agree between the run that wrote a checkpoint and the one
   * that resumes it; a checkpoint of another model is refused.
   */
  struct CheckpointLayout
  {
    std::vector<std::string> body_names;
    unsigned int             n_conditions = 0;
    bool                     remesh       = true;
    /// run_fingerprint() of the input, stored in the checkpoint (read back
    /// into RunState::inputs).
    std::string inputs;
    /// run_fingerprint() of an unread input of the same layout: the
    /// defaults, which an entry another pfem version lacks is compared
    /// with (not stored).
    std::string default_inputs;
  };

  /// Version of the file layout below; bump it when a dataset changes.
  /// 2: the per-particle contact fields (cloud.contact_normal_force,
  /// cloud.contact_tangential_force, cloud.sliding_velocity,
  /// cloud.contact_traction, cloud.sliding_distance, cloud.contact_status),
  /// and the HDF5 1.10 file format, whose metadata is checksummed.
  /// 3: cloud.material is the index 2 b (+ 1 in the body's Material
  /// region) instead of the body index; the released volume of each body;
  /// the damage of the last mesh's elements (run.damage_memory).
  /// 4: the per-particle fields are those declared in the cloud's
  /// ParticleFields ("field.<name>", listed in "fields"); the state of each
  /// step module in its own group ("module.<module>.<array>", listed in
  /// "modules"): energies, reactions and released volumes moved there.
  /// 5: the fingerprint of the run's inputs ("inputs", run_fingerprint()).
  /// 6: the last remesh's tessellation of each body by particle id
  /// ("topology.tessellation", "topology.tessellation_body"), which the
  /// next remesh may keep (Meshing/Reuse Delaunay).
  /// 7: the step modules' state by name: the HDF5 group "modules" holds a
  /// group per module (in the run's order) with one dataset per declared
  /// item, "modules/<module>/<item>" (doubles, or unsigned 64-bit
  /// integers), in place of "module.<module>.<array>" and their list
  /// "modules"; the excavation module's per-body and per-tool rows and the
  /// energy and machine modules' values are items of their own.
  /// 8: "cloud.flags" holds only the core's bits (ParticleFlags; debris is
  /// the bit detached, 1 << 4); the excavation room's marks are the fields
  /// "damage_released" and "excavated" (ReleaseMarks), and the elastic
  /// contact layer is no longer stored per particle.
  constexpr int checkpoint_format_version = 8;

  /**
   * Write <directory>/checkpoint-<step>.h5 (rank 0 writes, collective
   * call): first to checkpoint.tmp.h5, flushed to disk, then renamed, so
   * that a crash while writing leaves the previous checkpoint intact. Keeps
   * the new checkpoint and the newest older one and deletes the others.
   * Returns the file name. Throws std::runtime_error on every rank when
   * rank 0 fails.
   */
  template <int dim>
  std::string
    write_checkpoint(const MPI_Comm            comm,
                     const std::string        &directory,
                     const CheckpointLayout   &layout,
                     const ParticleCloud<dim> &cloud,
                     const RunState<dim>      &state);

  /**
   * Read a checkpoint into cloud and state. The cloud's declared fields
   * (ParticleFields) that are checkpointed must be exactly those of the
   * file, and state.modules must name the modules of the file in the same
   * order (else "incompatible"); their groups are filled with every
   * dataset the file has for them (the modules' load then takes its items
   * by name). The cloud keeps its field objects (their values are
   * replaced), so that references to them stay valid. Everything is read
   * and checked into temporaries first: on any failure (unreadable,
   * truncated or corrupt file -- "checkpoint <file> is unreadable: ...";
   * another format version, dimension or bodies -- "checkpoint <file> is
   * incompatible: ...") a std::runtime_error is thrown and cloud and state
   * are unchanged.
   */
  template <int dim>
  void
    read_checkpoint(const std::string      &filename,
                    const CheckpointLayout &layout,
                    ParticleCloud<dim>     &cloud,
                    RunState<dim>          &state);

  /// The checkpoint-<N>.h5 with the largest N in a directory ("" if none).
  /// checkpoint.tmp.h5, a file being written when a run died, is ignored.
  std::string
    newest_checkpoint(const std::string &directory);

  /// Install handlers for SIGTERM and SIGINT that only set a flag: the time
  /// loop tests it at the end of each step, writes a checkpoint and stops.
  void
    install_stop_signal_handlers();

  /// The signal number received since install_stop_signal_handlers (0:
  /// none).
  int
    stop_signal_received();
} // namespace pfem
