#include <pfem/core/input.h>
#include <pfem/simulator/overrides.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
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
    /// Levenshtein distance of two names, case ignored.
    std::size_t
      edit_distance(const std::string &a, const std::string &b)
    {
      std::vector<std::size_t> row(b.size() + 1);
      for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
      for (std::size_t i = 1; i <= a.size(); ++i)
        {
          std::size_t diagonal = row[0];
          row[0]               = i;
          for (std::size_t j = 1; j <= b.size(); ++j)
            {
              const std::size_t above = row[j];
              const bool        same =
                std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                std::tolower(static_cast<unsigned char>(b[j - 1]));
              row[j] = std::min(
                {row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
              diagonal = above;
            }
        }
      return row[b.size()];
    }

    /// The declared subsections and entries of each subsection path ("" the
    /// top level, "A/B" a nested one), from prm's own listing.
    struct Declared
    {
      std::map<std::string, std::vector<std::string>> subsections, entries;
    };

    Declared
      declared(const ParameterHandler &prm)
    {
      std::ostringstream listing;
      prm.print_parameters(listing, ParameterHandler::ShortPRM);
      Declared                 d;
      std::vector<std::string> path;
      const auto               joined = [&]() {
        std::string s;
        for (const auto &p : path)
          s += (s.empty() ? "" : "/") + p;
        return s;
      };
      std::istringstream in(listing.str());
      std::string        line;
      while (std::getline(in, line))
        {
          line = Utilities::trim(line);
          if (line.rfind("subsection ", 0) == 0)
            {
              const std::string name = Utilities::trim(line.substr(11));
              d.subsections[joined()].push_back(name);
              path.push_back(name);
            }
          else if (line == "end" && !path.empty())
            path.pop_back();
          else if (line.rfind("set ", 0) == 0 &&
                   line.find('=') != std::string::npos)
            d.entries[joined()].push_back(
              Utilities::trim(line.substr(4, line.find('=') - 4)));
        }
      return d;
    }

    std::string
      where_in(const std::string &path)
    {
      return path.empty() ? std::string("at the top level") :
                            "in subsection '" + path + "'";
    }

    /// A name as a message quotes it: a very long one by its start.
    std::string
      shown(const std::string &name)
    {
      constexpr std::size_t longest = 80;
      return name.size() <= longest ?
               name :
               name.substr(0, longest) + "... (" + std::to_string(name.size()) +
                 " characters)";
    }

    std::string
      did_you_mean(const std::string              &name,
                   const std::vector<std::string> &candidates)
    {
      // no declared name is near one of hundreds of characters
      const std::string best =
        name.size() > 200 ? std::string() : closest_name(name, candidates);
      return best.empty() ? std::string(" (pfem --print-parameters lists "
                                        "them)") :
                            "; did you mean '" + best + "'?";
    }
  } // namespace

  std::string
    closest_name(const std::string              &name,
                 const std::vector<std::string> &candidates)
  {
    const std::size_t allowed = std::max<std::size_t>(2, name.size() / 3);
    std::string       best;
    std::size_t       best_distance = allowed + 1;
    for (const auto &c : candidates)
      if (const std::size_t d = edit_distance(name, c); d < best_distance)
        best = c, best_distance = d;
    return best;
  }

  std::string
    undeclared_name(const InputFile &input, const ParameterHandler &prm)
  {
    const Declared           d = declared(prm);
    std::vector<std::string> path;
    std::istringstream       text(input.text());
    std::string              line;
    unsigned int             number = 0;
    // a subsection that is not declared: its lines are not checked again
    while (std::getline(text, line))
      {
        ++number;
        const auto hash = line.find('#');
        if (hash != std::string::npos)
          line.erase(hash);
        line = Utilities::trim(line);
        std::string here;
        for (const auto &p : path)
          here += (here.empty() ? "" : "/") + p;
        const auto fail = [&](const std::string &why) {
          return "pfem: error in " + InputFile::describe(input.origin(number)) +
                 ": " + why + "\n";
        };
        // "" when `name` is one of the declared names of its kind here
        const auto unknown =
          [&](const char                                            *kind,
              const std::map<std::string, std::vector<std::string>> &names,
              const std::string                                     &name) {
            const auto  it = names.find(here);
            const auto &known =
              it != names.end() ? it->second : std::vector<std::string>();
            return std::find(known.begin(), known.end(), name) != known.end() ?
                     std::string() :
                     fail(std::string("there is no ") + kind + " '" +
                          shown(name) + "' " + where_in(here) +
                          did_you_mean(name, known));
          };
        std::string why;
        if (line.rfind("subsection ", 0) == 0)
          {
            const std::string name = Utilities::trim(line.substr(11));
            why                    = unknown("subsection", d.subsections, name);
            path.push_back(name);
          }
        else if (line == "end" && !path.empty())
          path.pop_back();
        else if (line.rfind("set ", 0) == 0 &&
                 line.find('=') != std::string::npos)
          why = unknown("entry",
                        d.entries,
                        Utilities::trim(line.substr(4, line.find('=') - 4)));
        if (!why.empty())
          return why;
      }
    return "";
  }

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
            {
              std::string parent;
              for (std::size_t k = 0; k + 1 < n; ++k)
                parent += (parent.empty() ? "" : "/") + subsections[k];
              const auto names = declared(prm).subsections[parent];
              throw OverrideError(
                quoted(o) + ": the input has no subsection '" +
                subsections[n - 1] + "'" +
                (n > 1 ? " in '" + subsections[n - 2] + "'" : std::string()) +
                did_you_mean(subsections[n - 1], names));
            }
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
            const std::string parent =
              subsections.empty() ?
                std::string() :
                o.path.substr(0, o.path.size() - entry.size() - 1);
            throw OverrideError(
              quoted(o) + ": there is no entry '" + entry + "' " +
              where_in(parent) +
              did_you_mean(entry, declared(prm).entries[parent]));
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
