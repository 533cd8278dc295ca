// The entries of one subsection as one table: each row names the entry once
// (name, default, pattern, documentation) and says where its value goes, so
// that declare_parameters and parse_parameters walk the same rows and an
// entry cannot be declared under one name and read under another (ASPECT
// and step-44 write both by hand; doc/architecture.md, "Parameters").
// Two forms: ParameterTable (any member type, a reader of its own per
// row) and ParameterEntry arrays (numbers into double members).
//
//   static const ParameterTable<NewtonParameters> &table() {
//     static const auto t = ParameterTable<NewtonParameters>()
//       .add("Maximum iterations", "25", Patterns::Integer(1), "...",
//            &NewtonParameters::max_iterations);
//     return t; }
#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

namespace pfem
{
  using namespace dealii;

  template <typename Settings>
  class ParameterTable
  {
  public:
    /// An entry read into a member (bool, int, unsigned int, double or
    /// std::string: the ParameterHandler getter of that type).
    template <typename T>
    ParameterTable &&
      add(const std::string           &name,
          const std::string           &default_value,
          const Patterns::PatternBase &pattern,
          const std::string           &documentation,
          T Settings::*member) &&
    {
      return std::move(*this).add(name,
                                  default_value,
                                  pattern,
                                  documentation,
                                  [member, name](ParameterHandler &prm,
                                                 Settings         &s) {
                                    s.*member = read<T>(prm, name);
                                  });
    }

    /// A selection read into a switch: the member is true when the value
    /// is `when_true` (Patterns::Selection of two names, say).
    ParameterTable &&
      add(const std::string           &name,
          const std::string           &default_value,
          const Patterns::PatternBase &pattern,
          const std::string           &documentation,
          bool Settings::   *member,
          const std::string &when_true) &&
    {
      return std::move(*this).add(
        name,
        default_value,
        pattern,
        documentation,
        [member, name, when_true](ParameterHandler &prm, Settings &s) {
          s.*member = prm.get(name) == when_true;
        });
    }

    /// An entry read by a function of its own (a selection turned into
    /// an enumeration, a unit converted).
    ParameterTable &&
      add(const std::string                                  &name,
          const std::string                                  &default_value,
          const Patterns::PatternBase                        &pattern,
          const std::string                                  &documentation,
          std::function<void(ParameterHandler &, Settings &)> parse) &&
    {
      rows.push_back({name,
                      default_value,
                      pattern.clone(),
                      documentation,
                      std::move(parse)});
      return std::move(*this);
    }

    /// The rows of another table, read into the member `part` of
    /// Settings: a subsection whose entries several classes read, as one
    /// table (Meshing: the loop's, the transfer's, the mesher's and the
    /// refinement's entries).
    template <typename Part>
    ParameterTable &&
      add(const ParameterTable<Part> &part_rows, Part Settings::*part) &&
    {
      for (const auto &row : part_rows.rows)
        rows.push_back(
          {row.name,
           row.default_value,
           row.pattern->clone(),
           row.documentation,
           [part, parse = row.parse](ParameterHandler &prm, Settings &s) {
             parse(prm, s.*part);
           }});
      return std::move(*this);
    }

    /// Declare every row, in the table's order (in the current subsection).
    void
      declare(ParameterHandler &prm) const
    {
      for (const Row &row : rows)
        prm.declare_entry(row.name,
                          row.default_value,
                          *row.pattern,
                          row.documentation);
    }

    /// Read every row into `settings` (in the current subsection).
    void
      parse(ParameterHandler &prm, Settings &settings) const
    {
      for (const Row &row : rows)
        row.parse(prm, settings);
    }

    /// Declare every row in subsection `subsection` (of the current one).
    void
      declare(ParameterHandler &prm, const std::string &subsection) const
    {
      prm.enter_subsection(subsection);
      declare(prm);
      prm.leave_subsection();
    }

    /// Read every row of subsection `subsection` into `settings`.
    void
      parse(ParameterHandler  &prm,
            const std::string &subsection,
            Settings          &settings) const
    {
      prm.enter_subsection(subsection);
      parse(prm, settings);
      prm.leave_subsection();
    }

  private:
    template <typename>
    friend class ParameterTable;

    template <typename T>
    static T
      read(ParameterHandler &prm, const std::string &name)
    {
      if constexpr (std::is_same_v<T, bool>)
        return prm.get_bool(name);
      else if constexpr (std::is_same_v<T, double>)
        return prm.get_double(name);
      else if constexpr (std::is_same_v<T, std::string>)
        return prm.get(name);
      else
        return static_cast<T>(prm.get_integer(name));
    }

    struct Row
    {
      std::string                                         name, default_value;
      std::unique_ptr<Patterns::PatternBase>              pattern;
      std::string                                         documentation;
      std::function<void(ParameterHandler &, Settings &)> parse;
    };
    std::vector<Row> rows;
  };

  // The lighter form, for subsections whose entries are numbers read into
  // members of double type and a few read by hand: a static array of rows
  // (materials, bodies, contact).

  /**
   * One entry of a subsection: its name, default value, pattern and
   * documentation (the text --print-parameters shows), and the member of
   * Parameters that read_numbers() reads it into (nullptr for an entry
   * read by hand: not a number, or not a member of its own).
   */
  template <class Parameters>
  using ParameterEntry = std::tuple<const char *,
                                    std::string,
                                    std::unique_ptr<Patterns::PatternBase>,
                                    const char *,
                                    double Parameters::*>;

  /// Declares the entries of a table in the current subsection.
  template <class Parameters, std::size_t n>
  void
    declare_entries(ParameterHandler &prm,
                    const ParameterEntry<Parameters> (&entries)[n])
  {
    for (const auto &[name, value, pattern, documentation, member] : entries)
      prm.declare_entry(name, value, *pattern, documentation);
  }

  /// Reads the entries of a table that have a member from the current
  /// subsection into `parameters` (ParameterHandler::get_double).
  template <class Parameters, std::size_t n>
  void
    read_numbers(const ParameterHandler &prm,
                 const ParameterEntry<Parameters> (&entries)[n],
                 Parameters &parameters)
  {
    for (const auto &[name, value, pattern, documentation, member] : entries)
      if (member != nullptr)
        parameters.*member = prm.get_double(name);
  }
} // namespace pfem
