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

  /// Where a line of an input came from: the file (an included one, or the
  /// input itself) and its line there (1-based; 0: nowhere).
  struct InputOrigin
  {
    std::string  file;
    unsigned int line = 0;
  };

  /// The input file cannot be read as a parameter file at all: a directory,
  /// unreadable, binary or not UTF-8, JSON/XML, or an include that cannot be
  /// followed. `origin` is the file and line where it was found.
  class InputFileError : public std::runtime_error
  {
  public:
    InputFileError(const InputOrigin &where, const std::string &reason)
        : std::runtime_error(reason)
        , origin(where)
    {
    }
    InputOrigin origin;
  };

  /**
   * An input file with its `include` lines expanded, as ParameterHandler
   * reads it, each line remembering its file and line. An include names a
   * file relative to the directory of the file that includes it (or an
   * absolute path); includes nest at most 16 deep and may not form a cycle.
   * Every file must be UTF-8 text and open and close its own subsections.
   *
   * An entry is set once; a file that includes a base and changes one of
   * its entries says so with `override Entry = value` (in the entry's
   * subsection, after the include): the earlier `set` is dropped and the
   * override takes its place. An override of an entry no earlier line sets
   * is refused (a misspelt name would otherwise add a second entry).
   */
  class InputFile
  {
  public:
    /// Reads `filename` and what it includes; throws InputFileError.
    explicit InputFile(const std::string &filename);

    const std::string &
      name() const
    {
      return filename;
    }

    /// The expanded text (one line per physical line of the files).
    std::string
      text() const;

    /// Where the n-th line (1-based) of text() came from.
    InputOrigin
      origin(unsigned int expanded_line) const;

    /// Where `set <entry> =` of entry_path ("A/B/Entry") is; line 0 if the
    /// entry is not set (its default is used).
    InputOrigin
      entry(const std::string &entry_path) const;

    /// Where the nested subsection path ("A/B") opens; line 0 if nowhere.
    InputOrigin
      subsection(const std::string &path) const;

    /// The first entry set twice in one subsection (ParameterHandler would
    /// keep the second silently): its path, where first and where again.
    struct Duplicate
    {
      std::string path; ///< empty when there is none
      InputOrigin first, second;
    };
    Duplicate
      duplicate_entry() const;

    /// The first number in an entry's value that has no double-precision
    /// value: below the smallest normal number (denormal) or above the
    /// largest (ParameterHandler's patterns take some, and conversion then
    /// fails far from the input).
    struct BadNumber
    {
      std::string path; ///< empty when there is none
      std::string number;
      InputOrigin where;
    };
    BadNumber
      out_of_range_number() const;

    /// "file, line N" (or just "file" for line 0) for messages.
    static std::string
      describe(const InputOrigin &where);

    /// The most deeply nested includes allowed.
    static constexpr unsigned int max_include_depth = 16;

  private:
    /// Turns each `override` into the `set` it stands for, dropping the
    /// earlier `set` of the entry; throws InputFileError.
    void
      apply_overrides();

    void
      read(const std::string        &file,
           const InputOrigin        &included_from,
           std::vector<std::string> &stack);

    std::string              filename;
    std::vector<std::string> lines;   ///< comments stripped, trimmed
    std::vector<std::string> raw;     ///< as written
    std::vector<InputOrigin> origins; ///< per line
  };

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

  /// The pieces of `text` between the delimiters, each with its white space
  /// trimmed; every piece is kept, empty ones too ("a,,b," gives four), so
  /// that a caller can refuse them (Utilities::split_string_list drops a
  /// trailing empty piece).
  std::vector<std::string>
    split_trimmed(const std::string &text, char delimiter);

  /// The path of the subsections the handler is in, joined with "/", plus
  /// the entry name: used to build InputError paths.
  std::string
    entry_path(const std::vector<std::string> &subsections,
               const std::string              &entry);
} // namespace pfem
