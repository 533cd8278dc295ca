// What each column of a run's CSV holds: its unit and meaning, from one
// table (source/io/column_table.inc), written beside the CSV as
// <base>.columns.json so that a reader (pandas, a plot script) need not
// guess; doc/usage.md, "CSV".
#pragma once

#include <mpi.h>

#include <string>
#include <vector>

namespace pfem
{
  struct ColumnDescription
  {
    std::string name;
    std::string unit;    ///< SI ("N", "m^2", "1" for counts and ratios)
    std::string meaning; ///< one phrase
  };

  /// Adds a row to the table: a step module of another code (one not in
  /// column_table.inc, e.g. the toy module of the tests) describes the
  /// columns it adds this way, once, before the first step (in
  /// parse_parameters or initialize). The pattern's placeholders are those
  /// of the table: <b>, <c>, <k>, <t> a number, <axis> x, y or z.
  void
    describe_columns(const std::string &pattern,
                     const std::string &unit_2d,
                     const std::string &unit_3d,
                     const std::string &meaning);

  /// The description of a column of a dim-dimensional run's CSV. A column
  /// the table does not describe throws std::logic_error naming it: a
  /// module that adds a column adds its row to the table (or, from outside
  /// pfem, describes it with describe_columns).
  ColumnDescription
    describe_column(const std::string &name, const int dim);

  /// The JSON text of <base>.columns.json: the CSV's file name, the
  /// dimension, the thickness of a 2D slab, and one object per column
  /// (name, unit, meaning) in the CSV's order.
  std::string
    columns_json(const std::string              &csv_name,
                 const std::vector<std::string> &columns,
                 const int                       dim,
                 const double                    thickness);

  /// Writes columns_json into <directory>/<base>.columns.json (collective;
  /// rank 0 writes, through a temporary and a rename; every rank throws
  /// with the path when it cannot).
  void
    write_columns_file(const MPI_Comm                  comm,
                       const std::string              &directory,
                       const std::string              &base,
                       const std::vector<std::string> &columns,
                       const int                       dim,
                       const double                    thickness);
} // namespace pfem
