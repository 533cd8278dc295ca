// What binds an output directory to one run: a lock while the run writes
// there, the fingerprint of the inputs that define its particles and its
// output (stored in its checkpoints and in <base>.run), and the move of an
// earlier run's files out of the way of a fresh run.
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace pfem
{
  using namespace dealii;

  /**
   * The entries of an input that a resumed run may set otherwise than the
   * run that wrote the checkpoint ("A/B/Entry"; "A/" stands for all of
   * subsection A): the end time and the time step, the solver settings, the
   * checkpoint and output schedules. Every other entry must be the same.
   */
  const std::vector<std::string> &
    entries_free_at_resume();

  /**
   * "path = value" lines of every entry of `prm` (set or default), in
   * ParameterHandler's order, without those of entries_free_at_resume();
   * each `Mesh file` entry is followed by a line with the hash of the file's
   * content (relative names are read from input_directory).
   */
  std::string
    run_fingerprint(const ParameterHandler &prm,
                    const std::string      &input_directory);

  /// The first difference between two fingerprints, as "entry 'X' is 'a'
  /// there and 'b' in this input"; empty when they are the same. An entry
  /// that one of them lacks (an entry added or removed by another version
  /// of pfem) counts as the same when the other holds it at its default,
  /// the value it has in `defaults` (the fingerprint of an unread input).
  std::string
    fingerprint_difference(const std::string &theirs,
                           const std::string &ours,
                           const std::string &defaults = "");

  /**
   * Holds <directory>/.pfem.lock for the lifetime of the object (rank 0; a
   * collective constructor): creates the directory, then the lock file with
   * the host, the process id and the start time. A lock whose process is
   * gone (same host, no such pid) is stale and taken over; a live one makes
   * the constructor throw on every rank, naming the owner. Every failure
   * (a directory that cannot be created) throws on every rank.
   */
  class OutputDirectoryLock
  {
  public:
    OutputDirectoryLock(const MPI_Comm comm, const std::string &directory);
    ~OutputDirectoryLock();
    OutputDirectoryLock(const OutputDirectoryLock &) = delete;
    OutputDirectoryLock &
      operator=(const OutputDirectoryLock &) = delete;

    /// What the constructor had to say (a stale lock taken over), or empty.
    std::string notice;

  private:
    std::string lock_file;
    bool        held = false;
  };

  /**
   * For a fresh run (collective): moves the files an earlier run left in
   * `directory` (<base>.pvd, <base>.csv, <base>.run, <base>_*, checkpoint-*.h5)
   * into <directory>/<base>.previous/, replacing what an even earlier run
   * left there, so that the directory never mixes two runs; then writes
   * <base>.run with this run's fingerprint. The checkpoint of a run that
   * did not finish is never removed: a <base>.previous/ that holds one and
   * no finished_marker is renamed <base>.previous-N/ (the first free N
   * from 2) instead. Returns a line for the run's header when
   * the files moved were written by another input (a
   * fingerprint_difference with `defaults`) or a .previous was kept, empty
   * otherwise.
   */
  std::string
    move_earlier_run_aside(const MPI_Comm     comm,
                           const std::string &directory,
                           const std::string &base,
                           const std::string &fingerprint,
                           const std::string &defaults = "");

  /// Writes `text` as the whole of `file`; throws naming the file and the
  /// system's reason when it cannot.
  void
    write_text_file(const std::string &file, const std::string &text);

  /// The file a run writes into its directory when it reaches its end time
  /// (not when a signal stops it or a step fails): <base>.finished.
  std::string
    finished_marker(const std::string &directory, const std::string &base);

  /// For a fresh run (collective): throws InputError (entry
  /// Output/Directory) naming the checkpoint and the ways on when the
  /// newest checkpoint in `directory` is of a run that did not finish (no
  /// finished_marker of any base in the directory as new as it: stopped by
  /// a signal, failed, killed). Checkpoints carry no base name, so a
  /// finished run of another base in the same directory counts.
  void
    refuse_over_unfinished_run(const MPI_Comm     comm,
                               const std::string &directory,
                               const std::string &base);

  /// Rank 0: writes the finished_marker of a run that reached its end
  /// (finished), or removes it from a resumed run's directory (the run
  /// goes on, unfinished until it ends). A mark that cannot be written is
  /// not: the directory then counts as unfinished.
  void
    mark_run_finished(const std::string &directory,
                      const std::string &base,
                      const bool         finished,
                      const std::string &how = "");

  /// The complete input of a run as a parameter file that runs it again:
  /// every entry of prm (the file's, its includes', the command line's and
  /// the defaults), relative mesh files made absolute from
  /// input_directory, after a header saying what wrote it.
  std::string
    input_copy(const ParameterHandler &prm, const std::string &input_directory);

  /// Rank 0 writes `text` to <directory>/<base>.input.prm (collective;
  /// throws on every rank when it cannot be written).
  void
    write_input_copy(const MPI_Comm     comm,
                     const std::string &directory,
                     const std::string &base,
                     const std::string &text);
} // namespace pfem
