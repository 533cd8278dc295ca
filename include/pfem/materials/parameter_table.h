// Tables of input entries: the entries of a subsection are named, declared
// and (the numbers) read from one table, so that each is written down once.
// Used by the materials, the bodies and the contact entries.
#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <cstddef>
#include <memory>
#include <string>
#include <tuple>

namespace pfem
{
  using namespace dealii;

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
