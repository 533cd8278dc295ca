#include <pfem/core/input.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace pfem
{
  namespace
  {
    std::string
      trim(const std::string &s)
    {
      return Utilities::trim(s);
    }

    std::vector<std::string>
      split_path(const std::string &path)
    {
      std::vector<std::string> parts;
      std::string              part;
      std::istringstream       in(path);
      while (std::getline(in, part, '/'))
        parts.push_back(trim(part));
      return parts;
    }

    /// The 1-based line of the first byte that is not UTF-8 text (a NUL, a
    /// malformed sequence); 0 if the whole buffer is text.
    unsigned int
      first_non_text_line(const std::string &buffer)
    {
      unsigned int line = 1;
      for (std::size_t i = 0; i < buffer.size();)
        {
          const auto c = static_cast<unsigned char>(buffer[i]);
          if (c == '\n')
            ++line;
          if (c == 0)
            return line;
          unsigned int follow = 0;
          if (c < 0x80)
            follow = 0;
          else if (c >= 0xC2 && c <= 0xDF)
            follow = 1;
          else if (c >= 0xE0 && c <= 0xEF)
            follow = 2;
          else if (c >= 0xF0 && c <= 0xF4)
            follow = 3;
          else
            return line;
          for (unsigned int k = 1; k <= follow; ++k)
            if (i + k >= buffer.size() ||
                (static_cast<unsigned char>(buffer[i + k]) & 0xC0) != 0x80)
              return line;
          i += 1 + follow;
        }
      return 0;
    }

    /// A line as ParameterHandler reads it: the comment dropped, trimmed.
    std::string
      stripped(std::string line)
    {
      const auto hash = line.find('#');
      if (hash != std::string::npos)
        line.erase(hash);
      return trim(line);
    }

    /// Walk the lines as ParameterHandler reads them (subsections tracked)
    /// and return the index of the first for which `match(current
    /// subsection path, line)` holds; lines.size() if none.
    template <typename Match>
    std::size_t
      find_line(const std::vector<std::string> &lines, const Match &match)
    {
      std::vector<std::string> current;
      for (std::size_t i = 0; i < lines.size(); ++i)
        {
          const std::string &line = lines[i];
          if (line.rfind("subsection ", 0) == 0)
            current.push_back(trim(line.substr(11)));
          else if (line == "end" && !current.empty())
            current.pop_back();
          if (match(current, line))
            return i;
        }
      return lines.size();
    }

    /// Walk the `set` lines: visit(index, "A/B/Entry", value text) for each
    /// in order until it returns true; returns that index, or lines.size().
    template <typename Visit>
    std::size_t
      find_set_line(const std::vector<std::string> &lines, const Visit &visit)
    {
      std::size_t index = 0;
      return find_line(lines,
                       [&](const std::vector<std::string> &current,
                           const std::string              &line) {
                         const std::size_t i = index++;
                         if (line.rfind("set ", 0) != 0)
                           return false;
                         const auto eq = line.find('=');
                         if (eq == std::string::npos)
                           return false;
                         std::string path;
                         for (const auto &s : current)
                           path += s + "/";
                         path += trim(line.substr(4, eq - 4));
                         return visit(i, path, line.substr(eq + 1));
                       });
    }
  } // namespace

  InputFile::InputFile(const std::string &name)
      : filename(name)
  {
    std::vector<std::string> stack;
    read(name, InputOrigin{name, 0}, stack);
    apply_overrides();
  }

  void
    InputFile::apply_overrides()
  {
    // `override Entry = value`: the one way a later line may change an
    // entry an earlier one (of this file or of a file it includes) sets;
    // that earlier `set` is dropped, the override becomes a `set`.
    std::map<std::string, std::size_t> last_set;
    std::vector<std::string>           current;
    for (std::size_t i = 0; i < lines.size(); ++i)
      {
        std::string &line = lines[i];
        if (line.rfind("subsection ", 0) == 0)
          current.push_back(trim(line.substr(11)));
        else if (line == "end" && !current.empty())
          current.pop_back();
        const bool is_override = line.rfind("override ", 0) == 0;
        if (!is_override && line.rfind("set ", 0) != 0)
          continue;
        const std::size_t keyword = is_override ? 9 : 4;
        const auto        eq      = line.find('=');
        if (eq == std::string::npos)
          {
            if (is_override)
              throw InputFileError(origins[i],
                                   "'override' needs 'override Entry = "
                                   "value'");
            continue;
          }
        std::string path;
        for (const auto &s : current)
          path += s + "/";
        const std::string name = trim(line.substr(keyword, eq - keyword));
        path += name;
        if (is_override)
          {
            const auto earlier = last_set.find(path);
            if (earlier == last_set.end())
              throw InputFileError(
                origins[i],
                "'override " + name +
                  "' changes an entry that no earlier line sets (in this "
                  "file or a file it includes); write 'set " +
                  name + " = ...'");
            // the earlier line is left empty (the line count, and so every
            // line's origin, stays)
            lines[earlier->second].clear();
            raw[earlier->second].clear();
            line          = "set " + line.substr(keyword);
            const auto at = raw[i].find("override");
            raw[i].replace(at, 8, "set");
          }
        last_set[path] = i;
      }
  }

  void
    InputFile::read(const std::string        &file,
                    const InputOrigin        &included_from,
                    std::vector<std::string> &stack)
  {
    namespace fs            = std::filesystem;
    const bool        top   = stack.empty();
    const std::string which = top ? "input file" : "included file";
    std::error_code   ec;
    if (fs::is_directory(file, ec))
      throw InputFileError(included_from,
                           "'" + file + "' is a directory, not " +
                             (top ? "an input file" : "a parameter file"));
    std::ifstream in(file, std::ios::binary);
    if (!in)
      throw InputFileError(included_from,
                           "cannot open " + which + " '" + file + "'");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string content = buffer.str();

    const std::string extension = fs::path(file).extension().string();
    const auto        first     = content.find_first_not_of(" \t\r\n");
    // what else a user may hand pfem: a body's mesh, or pfem's own output
    for (const auto &[ext, what] :
         std::vector<std::pair<std::string, std::string>>{
           {".geo", "a Gmsh geometry"},
           {".msh", "a Gmsh mesh"},
           {".vtu", "a VTU file (pfem output)"},
           {".pvtu", "a PVTU file (pfem output)"},
           {".pvd", "a ParaView collection (pfem output)"},
           {".csv", "a CSV time series (pfem output)"},
           {".h5", "an HDF5 file (a pfem checkpoint is read by --resume)"}})
      if (extension == ext)
        throw InputFileError(
          included_from,
          "'" + file + "' is " + what + ", not a parameter file" +
            (ext == ".geo" || ext == ".msh" ?
               std::string(": a body reads it through its Mesh file entry "
                           "(subsection Body N, e.g. cases/tbm_3d.prm)") :
               std::string()));
    if (extension == ".json" || extension == ".xml" ||
        (first != std::string::npos &&
         (content[first] == '{' || content[first] == '<')))
      throw InputFileError(included_from,
                           "'" + file +
                             "' looks like JSON or XML; pfem reads "
                             "parameter files in deal.II's text format "
                             "(subsection / set / end, as written by "
                             "'pfem --print-parameters')");
    if (const unsigned int bad = first_non_text_line(content))
      throw InputFileError(InputOrigin{file, bad},
                           "'" + file +
                             "' is not a text parameter file (a byte that "
                             "is not UTF-8 text, e.g. a binary file)");

    const std::string canonical = fs::weakly_canonical(file, ec).string();
    for (std::size_t k = 0; k < stack.size(); ++k)
      if (stack[k] == canonical)
        {
          std::string cycle;
          for (std::size_t j = k; j < stack.size(); ++j)
            cycle += stack[j] + " -> ";
          throw InputFileError(included_from,
                               "the include forms a cycle: " + cycle +
                                 canonical);
        }
    if (stack.size() > max_include_depth)
      throw InputFileError(included_from,
                           "includes nest deeper than " +
                             std::to_string(max_include_depth) + " files");
    stack.push_back(canonical);

    std::istringstream lines_in(content);
    std::string        line;
    unsigned int       number = 0;
    int                depth  = 0;
    // the subsections this file has open: name and line
    std::vector<std::pair<std::string, unsigned int>> open;
    while (std::getline(lines_in, line))
      {
        ++number;
        if (!line.empty() && line.back() == '\r')
          line.pop_back();
        const std::string s = stripped(line);
        if (s.rfind("include ", 0) == 0 || s.rfind("INCLUDE ", 0) == 0)
          {
            const std::string target = trim(s.substr(8));
            const fs::path    path(target);
            const std::string resolved = path.is_absolute() ?
                                           target :
                                           (fs::path(file).parent_path() / path)
                                             .lexically_normal()
                                             .string();
            read(resolved, InputOrigin{file, number}, stack);
            continue;
          }
        if (s.rfind("subsection ", 0) == 0)
          {
            ++depth;
            open.emplace_back(trim(s.substr(11)), number);
          }
        else if (s == "end")
          {
            if (depth == 0)
              throw InputFileError(InputOrigin{file, number},
                                   top ? "'end' closes no subsection (one "
                                         "'end' too many)" :
                                         "'end' closes a subsection that "
                                         "this included file did not open");
            --depth;
            open.pop_back();
          }
        raw.push_back(line);
        lines.push_back(s);
        origins.push_back(InputOrigin{file, number});
      }
    if (!top && depth > 0)
      throw InputFileError(InputOrigin{file, number},
                           "the included file leaves " + std::to_string(depth) +
                             " subsection(s) open at its end");
    if (top && depth > 0)
      throw InputFileError(InputOrigin{file, open.back().second},
                           "subsection '" + open.back().first +
                             "' has no 'end' (the file ends inside it)");
    stack.pop_back();
  }

  std::string
    InputFile::text() const
  {
    std::string result;
    for (const auto &line : raw)
      result += line + "\n";
    return result;
  }

  InputOrigin
    InputFile::origin(const unsigned int expanded_line) const
  {
    if (expanded_line == 0 || expanded_line > origins.size())
      return InputOrigin{filename, 0};
    return origins[expanded_line - 1];
  }

  InputOrigin
    InputFile::entry(const std::string &path) const
  {
    std::string wanted;
    for (const auto &part : split_path(path))
      wanted += (wanted.empty() ? "" : "/") + part;
    const std::size_t i = find_set_line(
      lines, [&](std::size_t, const std::string &p, const std::string &) {
        return p == wanted;
      });
    return (!wanted.empty() && i < lines.size()) ? origins[i] :
                                                   InputOrigin{filename, 0};
  }

  InputOrigin
    InputFile::subsection(const std::string &path) const
  {
    const std::vector<std::string> wanted = split_path(path);
    const std::size_t              i =
      find_line(lines,
                [&](const std::vector<std::string> &current,
                    const std::string              &line) {
                  return line.rfind("subsection ", 0) == 0 && current == wanted;
                });
    return i < lines.size() ? origins[i] : InputOrigin{filename, 0};
  }

  InputFile::Duplicate
    InputFile::duplicate_entry() const
  {
    std::map<std::string, std::size_t> first_index;
    Duplicate                          found;
    find_set_line(lines,
                  [&](const std::size_t  i,
                      const std::string &path,
                      const std::string &) {
                    const auto [it, first] = first_index.emplace(path, i);
                    if (first)
                      return false;
                    found.path   = path;
                    found.first  = origins[it->second];
                    found.second = origins[i];
                    return true;
                  });
    return found;
  }

  InputFile::BadNumber
    InputFile::out_of_range_number() const
  {
    BadNumber found;
    find_set_line(
      lines,
      [&](const std::size_t i, const std::string &path, std::string value) {
        for (char &c : value)
          if (c == ',' || c == '(' || c == ')' || c == ';' || c == '\t')
            c = ' ';
        std::istringstream tokens(value);
        std::string        token;
        while (tokens >> token)
          {
            if (token.find_first_of("0123456789") == std::string::npos)
              continue;
            errno     = 0;
            char *end = nullptr;
            std::strtod(token.c_str(), &end);
            if (end != token.c_str() + token.size() || errno != ERANGE)
              continue;
            found.path   = path;
            found.number = token;
            found.where  = origins[i];
            return true;
          }
        return false;
      });
    return found;
  }

  std::string
    InputFile::describe(const InputOrigin &where)
  {
    return where.line == 0 ?
             where.file :
             where.file + ", line " + std::to_string(where.line);
  }

  template <int dim>
  Tensor<1, dim>
    parse_vector(const std::string &text, const std::string &entry)
  {
    const std::vector<std::string> parts =
      Utilities::split_string_list(text, ',');
    if (parts.size() != dim)
      throw InputError(entry,
                       "expected " + std::to_string(dim) +
                         " comma-separated numbers, got \"" + text + "\"");
    Tensor<1, dim> v;
    for (unsigned int d = 0; d < dim; ++d)
      {
        try
          {
            std::size_t pos = 0;
            v[d]            = std::stod(parts[d], &pos);
            if (pos != parts[d].size())
              throw std::invalid_argument("trailing characters");
          }
        catch (const std::exception &)
          {
            throw InputError(entry, "\"" + parts[d] + "\" is not a number");
          }
        // nan and inf parse; no vector of the input may hold them
        if (!std::isfinite(v[d]))
          throw InputError(entry,
                           "\"" + Utilities::trim(parts[d]) +
                             "\" is not a finite number");
      }
    return v;
  }

  std::vector<std::string>
    split_trimmed(const std::string &text, const char delimiter)
  {
    std::vector<std::string> pieces;
    std::size_t              start = 0;
    while (true)
      {
        const std::size_t end = text.find(delimiter, start);
        pieces.push_back(Utilities::trim(text.substr(
          start, end == std::string::npos ? std::string::npos : end - start)));
        if (end == std::string::npos)
          return pieces;
        start = end + 1;
      }
  }

  std::string
    entry_path(const std::vector<std::string> &subsections,
               const std::string              &entry)
  {
    std::string path;
    for (const auto &s : subsections)
      path += s + "/";
    return path + entry;
  }

  template Tensor<1, 2>
    parse_vector<2>(const std::string &, const std::string &);
  template Tensor<1, 3>
    parse_vector<3>(const std::string &, const std::string &);
} // namespace pfem
