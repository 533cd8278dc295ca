#include <pfem/core/input.h>

#include <cmath>

#include <deal.II/base/utilities.h>

#include <algorithm>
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

    /// Walk an input file as ParameterHandler reads it (comments stripped,
    /// subsections tracked) and return the first line number for which
    /// `match(current subsection path, line)` holds; 0 if none.
    template <typename Match>
    unsigned int
      find_line(const std::string &filename, const Match &match)
    {
      std::ifstream in(filename);
      if (!in)
        return 0;
      std::vector<std::string> current;
      std::string              line;
      unsigned int             number = 0;
      while (std::getline(in, line))
        {
          ++number;
          const auto hash = line.find('#');
          if (hash != std::string::npos)
            line.erase(hash);
          line = trim(line);
          if (line.rfind("subsection ", 0) == 0)
            current.push_back(trim(line.substr(11)));
          else if (line == "end" && !current.empty())
            current.pop_back();
          if (match(current, line))
            return number;
        }
      return 0;
    }
  } // namespace

  unsigned int
    find_entry_line(const std::string &filename, const std::string &path)
  {
    const std::vector<std::string> wanted = split_path(path);
    if (wanted.empty())
      return 0;
    return find_line(
      filename,
      [&](const std::vector<std::string> &current, const std::string &line) {
        if (line.rfind("set ", 0) != 0 || current.size() + 1 != wanted.size() ||
            !std::equal(current.begin(), current.end(), wanted.begin()))
          return false;
        const auto eq = line.find('=');
        return eq != std::string::npos &&
               trim(line.substr(4, eq - 4)) == wanted.back();
      });
  }

  DuplicateEntry
    find_duplicate_entry(const std::string &filename)
  {
    std::map<std::string, unsigned int> first_line;
    DuplicateEntry                      found;
    unsigned int                        number = 0;
    find_line(filename,
              [&](const std::vector<std::string> &current,
                  const std::string              &line) {
                ++number;
                if (line.rfind("set ", 0) != 0)
                  return false;
                const auto eq = line.find('=');
                if (eq == std::string::npos)
                  return false;
                std::string path;
                for (const auto &s : current)
                  path += s + "/";
                path += trim(line.substr(4, eq - 4));
                const auto it = first_line.find(path);
                if (it == first_line.end())
                  {
                    first_line[path] = number;
                    return false;
                  }
                found.path   = path;
                found.first  = it->second;
                found.second = number;
                return true;
              });
    return found;
  }

  unsigned int
    find_subsection_line(const std::string &filename, const std::string &path)
  {
    const std::vector<std::string> wanted = split_path(path);
    return find_line(filename,
                     [&](const std::vector<std::string> &current,
                         const std::string              &line) {
                       return line.rfind("subsection ", 0) == 0 &&
                              current == wanted;
                     });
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
