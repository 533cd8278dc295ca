// Entries set on the command line: `pfem case.prm --set "Time/End time=0.4"`
// (repeatable), applied after the file is read, so that a parameter study
// is a loop in the shell rather than a copy of the file per value. Checked
// as the file is: an unknown subsection or entry, a value that does not
// match the entry's pattern, an entry set twice, each stop the run naming
// the --set argument.
#pragma once

#include <pfem/core/input.h>

#include <deal.II/base/parameter_handler.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace pfem
{
  /// One --set argument.
  struct InputOverride
  {
    /// The argument as given ("Time/End time=0.4").
    std::string text;
    /// The entry's path, subsections and entry joined by '/', with the
    /// spaces around each part removed ("Time/End time").
    std::string path;
    /// The path's parts: the subsections, then the entry.
    std::vector<std::string> subsections;
    std::string              entry;
    /// The value, without the spaces around it.
    std::string value;
  };

  /// An --set argument that cannot be taken; what() is the whole message
  /// (it names the argument).
  class OverrideError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// Read one argument "Subsection/.../Entry=value" (the value may hold
  /// '='; it may be empty). Throws OverrideError when there is no '=' or
  /// no entry name, or when it sets one of the entries that decide which
  /// subsections the input has (Dimension, Number of bodies, Number of
  /// boundary conditions: they are read before the entries are declared,
  /// so they are changed in the file).
  InputOverride
    parse_override(const std::string &text);

  /// Set every override in prm, in their order. Throws OverrideError for an
  /// entry set twice on the command line, a subsection or entry that the
  /// input does not declare, or a value that does not match the entry's
  /// pattern; prm is then left at the top level.
  void
    apply_overrides(dealii::ParameterHandler         &prm,
                    const std::vector<InputOverride> &overrides);

  /// The override of the entry at `path`, or null.
  const InputOverride *
    find_override(const std::vector<InputOverride> &overrides,
                  const std::string                &path);

  /// Of `candidates`, the one closest to a misspelt `name` (edit distance,
  /// case ignored, at most a third of the name's length and at least 2),
  /// or "" when none is that close: the "did you mean" of the messages.
  std::string
    closest_name(const std::string              &name,
                 const std::vector<std::string> &candidates);

  /// The input's first `subsection` or `set` line that prm does not
  /// declare, as the line of a message ("error in <file>, line N: there is
  /// no entry 'End tme' in subsection 'Time'; did you mean 'End time'?"),
  /// or "" when every name is declared. Read before ParameterHandler
  /// parses the text, whose own message names neither the subsection path
  /// nor a likely intended name.
  std::string
    undeclared_name(const InputFile                &input,
                    const dealii::ParameterHandler &prm);
} // namespace pfem
