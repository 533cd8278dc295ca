// Output: VTU (PVTU under MPI) + PVD index for ParaView, on the current mesh
// with the particle fields; CSV time series.
#pragma once

#include <pfem/core/particle_cloud.h>
#include <pfem/io/vtk_xml.h>

#include <deal.II/base/mpi.h>

#include <array>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace pfem
{
  /**
   * Writes <directory>/<base>_NNNNN.vtu (serial) or
   * <base>_NNNNN.pvtu + <base>_NNNNN.rank.vtu (MPI), and keeps
   * <base>.pvd up to date so that a run can be opened while it goes.
   */
  template <int dim>
  class VtuWriter
  {
  public:
    VtuWriter(const MPI_Comm          comm,
              const std::string      &directory,
              const std::string      &base,
              const vtk_xml::Encoding encoding = vtk_xml::Encoding::binary);

    /// cells: the body elements (particle indices); cell_owner: the MPI
    /// rank that writes each (all 0 in serial); cell_body: their body.
    /// Particles in no element are written as vertices by rank 0.
    /// stress_zz: 2D, the out-of-plane stress of each particle (the zz
    /// component of "stress", in "von_mises" and "pressure"; null: 0).
    /// Returns the name of the file to open (.vtu or .pvtu).
    std::string
      write(const double                                          time,
            const ParticleCloud<dim>                             &cloud,
            const std::vector<std::array<unsigned int, dim + 1>> &cells,
            const std::vector<unsigned int>                      &cell_body,
            const std::vector<unsigned int>                      &cell_owner,
            const std::vector<double> *stress_zz = nullptr);

    /// The number of the next file and the PVD records so far: the run
    /// state a checkpoint stores.
    unsigned int
      next_number() const
    {
      return counter;
    }
    const std::vector<std::pair<double, std::string>> &
      pvd_records() const
    {
      return records;
    }

    /// Continue a run from a checkpoint: the next file gets number
    /// next_number, and the PVD lists the given records (rewritten at the
    /// next write).
    void
      restore(const unsigned int                                 next_number,
              const std::vector<std::pair<double, std::string>> &pvd_records)
    {
      counter = next_number;
      records = pvd_records;
    }

  private:
    MPI_Comm                                    comm;
    std::string                                 directory, base;
    vtk_xml::Encoding                           encoding;
    unsigned int                                counter = 0;
    std::vector<std::pair<double, std::string>> records;
  };

  /// von Mises equivalent stress sqrt(3/2 s:s), s the deviator; in 2D with
  /// the out-of-plane stress s_zz (plane strain: the "plane_strain"
  /// module's stress_zz; 0 gives the plane-stress value). Unused in 3D.
  template <int dim>
  double
    von_mises(const SymmetricTensor<2, dim> &s, const double s_zz = 0.);

  /**
   * CSV time series: one header line, one row per call, flushed each time
   * so that a running simulation can be plotted. Only rank 0 writes; a
   * failed write (a full disk) throws on every rank, with the path.
   */
  class CsvWriter
  {
  public:
    /// A fresh file with a header; or, with continue_after_step >= 0 (a
    /// run resumed from the checkpoint of that step), the existing file is
    /// continued: its rows of later steps (written after the checkpoint by
    /// the interrupted run) are dropped and new rows are appended, so that
    /// the series has neither duplicates nor gaps. The header of an
    /// existing file must be this one.
    CsvWriter(const MPI_Comm                  comm,
              const std::string              &filename,
              const std::vector<std::string> &columns,
              const long long                 continue_after_step = -1);
    void
      write_row(const std::vector<double> &values);

  private:
    void
      open(const std::vector<std::string> &columns,
           const long long                 continue_after_step);

    MPI_Comm      comm;
    std::ofstream out;
    std::string   filename;
    std::size_t   n_columns;
  };
} // namespace pfem
