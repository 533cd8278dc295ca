// Input handling shared by all rooms: errors that name the entry, the line
// and the reason; small parsers for vectors in entries.
#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace pfem
{
  using namespace dealii;

  /**
   * An error in the input: which entry (full path "Body 1/Material/Young's
   * modulus"), and why. main() adds the file name and the line.
   */
  class InputError : public std::runtime_error
  {
  public:
    InputError(const std::string &entry_path, const std::string &reason)
        : std::runtime_error(reason)
        , entry(entry_path)
    {
    }
    std::string entry;
  };

  /// The line (1-based) of `set <entry> =` inside the nested subsections of
  /// entry_path ("A/B/Entry") in an input file; 0 if the entry is not set
  /// there (then its default was used).
  unsigned int
    find_entry_line(const std::string &filename, const std::string &entry_path);

  /// The line (1-based) where the nested subsection path ("A/B") opens in
  /// an input file; 0 if it does not appear.
  unsigned int
    find_subsection_line(const std::string &filename, const std::string &path);

  /// An entry set twice in the same subsection of an input file.
  struct DuplicateEntry
  {
    std::string  path; ///< "A/B/Entry"; empty when there is none
    unsigned int first = 0, second = 0; ///< its lines
  };

  /// The first entry an input file sets twice in one subsection
  /// (ParameterHandler would keep the second silently).
  DuplicateEntry
    find_duplicate_entry(const std::string &filename);

  /// Parse "a, b[, c]" into a Tensor<1,dim>; throws InputError(entry, ...)
  /// when the count is not dim or a number is malformed.
  template <int dim>
  Tensor<1, dim>
    parse_vector(const std::string &text, const std::string &entry);

  template <int dim>
  Point<dim>
    parse_point(const std::string &text, const std::string &entry)
  {
    return Point<dim>(parse_vector<dim>(text, entry));
  }

  /// The path of the subsections the handler is in, joined with "/", plus
  /// the entry name: used to build InputError paths.
  std::string
    entry_path(const std::vector<std::string> &subsections,
               const std::string              &entry);
} // namespace pfem
