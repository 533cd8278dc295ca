#include <pfem/core/input.h>
#include <pfem/simulator/overrides.h>

#include <deal.II/base/utilities.h>

#include <sstream>

namespace pfem
{
  namespace
  {
    std::string
      quoted(const InputOverride &o)
    {
      return "--set '" + o.text + "'";
    }

    /// The pattern's description in deal.II's message ("... does not
    /// match the given pattern <[Double -MAX_DOUBLE...MAX_DOUBLE]>.").
    std::string
      pattern_in(const dealii::ExceptionBase &e)
    {
      std::ostringstream out;
      e.print_info(out);
      const std::string text = out.str();
      const std::string head = "given pattern <";
      const auto        from = text.find(head);
      const auto        to   = text.rfind(">.");
      if (from == std::string::npos || to == std::string::npos ||
          to < from + head.size())
        return "see pfem --print-parameters";
      return text.substr(from + head.size(), to - from - head.size());
    }
  } // namespace

  InputOverride
    parse_override(const std::string &text)
  {
    InputOverride o;
    o.text               = text;
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos)
      throw OverrideError("--set '" + text +
                          "': write --set \"Subsection/Entry=value\" (no "
                          "'=' in it)");
    std::string path = text.substr(0, eq);
    o.value          = Utilities::trim(text.substr(eq + 1));
    // the parts of the path, each trimmed
    const std::vector<std::string> parts = split_trimmed(path, '/');
    for (const std::string &part : parts)
      {
        if (part.empty())
          throw OverrideError("--set '" + text +
                              "': the entry's path has an empty part (write "
                              "--set \"Subsection/Entry=value\")");
        o.path += (o.path.empty() ? "" : "/") + part;
      }
    o.entry = parts.back();
    o.subsections.assign(parts.begin(), parts.end() - 1);
    for (const char *layout :
         {"Dimension", "Number of bodies", "Number of boundary conditions"})
      if (o.path == layout)
        throw OverrideError(
          "--set '" + text + "': entry '" + o.path +
          "' decides which subsections the input has and is read before "
          "the others; change it in the input file");
    return o;
  }

  const InputOverride *
    find_override(const std::vector<InputOverride> &overrides,
                  const std::string                &path)
  {
    for (const auto &o : overrides)
      if (o.path == path)
        return &o;
    return nullptr;
  }

  void
    apply_overrides(dealii::ParameterHandler         &prm,
                    const std::vector<InputOverride> &overrides)
  {
    for (std::size_t k = 0; k < overrides.size(); ++k)
      {
        const InputOverride &o = overrides[k];
        for (std::size_t j = 0; j < k; ++j)
          if (overrides[j].path == o.path)
            throw OverrideError(quoted(o) + ": entry '" + o.path +
                                "' is set twice on the command line (also " +
                                quoted(overrides[j]) + "); set each once");
        const std::vector<std::string> &subsections = o.subsections;
        const std::string              &entry       = o.entry;
        // the longest declared part of the path, for the message
        for (std::size_t n = 1; n <= subsections.size(); ++n)
          if (!prm.subsection_path_exists(std::vector<std::string>(
                subsections.begin(), subsections.begin() + n)))
            throw OverrideError(
              quoted(o) + ": the input has no subsection '" +
              subsections[n - 1] + "'" +
              (n > 1 ? " in '" + subsections[n - 2] + "'" : std::string()) +
              " (pfem --print-parameters lists the entries)");
        for (const auto &s : subsections)
          prm.enter_subsection(s);
        const auto leave = [&]() {
          for (std::size_t n = 0; n < subsections.size(); ++n)
            prm.leave_subsection();
        };
        try
          {
            prm.set(entry, o.value);
          }
        catch (const dealii::ParameterHandler::ExcEntryUndeclared &)
          {
            leave();
            throw OverrideError(
              quoted(o) + ": there is no entry '" + entry + "'" +
              (subsections.empty() ?
                 std::string(" at the top level") :
                 " in subsection '" +
                   o.path.substr(0, o.path.size() - entry.size() - 1) + "'") +
              " (pfem --print-parameters lists the entries)");
          }
        catch (const dealii::ParameterHandler::ExcValueDoesNotMatchPattern &e)
          {
            leave();
            throw OverrideError(
              quoted(o) + ": entry '" + o.path + "': the value '" + o.value +
              "' does not match its pattern " + pattern_in(e));
          }
        leave();
      }
  }
} // namespace pfem
