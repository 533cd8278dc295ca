// The step modules' state in a checkpoint (checkpoint_internal.h): each
// module's group as the datasets "module.<module>.<array>" at the root of
// the file, and their list "modules" ("<module> <array> <columns>" per
// line; a module without state has a line of its name alone).
#include "checkpoint_internal.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

namespace pfem
{
  namespace checkpoint_internal
  {
    void
      put_modules(
        const hid_t                                                 file,
        const std::vector<std::pair<std::string, CheckpointGroup>> &modules)
    {
      std::string module_list;
      for (const auto &[module, group] : modules)
        {
          if (group.all().empty())
            module_list += module + '\n';
          for (const auto &[name, array] : group.all())
            {
              put(file,
                  "module." + module + "." + name,
                  array.values,
                  array.columns);
              module_list += module + ' ' + name + ' ' +
                             std::to_string(array.columns) + '\n';
            }
        }
      put(file, "modules", to_bytes(module_list), 1);
    }

    namespace
    {
      std::string
        join(const std::vector<std::string> &v)
      {
        std::string s;
        for (const auto &x : v)
          s += (s.empty() ? "" : ", ") + x;
        return s.empty() ? std::string("none") : s;
      }
    } // namespace

    std::vector<std::pair<std::string, CheckpointGroup>>
      get_modules(const hid_t file, const std::vector<std::string> &run_modules)
    {
      std::vector<std::string>               written;
      std::map<std::string, CheckpointGroup> groups;
      std::istringstream                     lines(
        from_bytes(get<std::uint8_t>(file, "modules", 1)));
      std::string line;
      while (std::getline(lines, line))
        {
          std::istringstream words(line);
          std::string        module, name;
          unsigned int       columns = 0;
          words >> module;
          if (module.empty())
            throw std::runtime_error("the module list is corrupt");
          if (written.empty() || written.back() != module)
            written.push_back(module);
          groups[module];
          if (!(words >> name))
            continue;
          if (!(words >> columns) || columns == 0)
            throw std::runtime_error("the module list is corrupt");
          groups[module].put(name,
                             get<double>(file,
                                         "module." + module + "." + name,
                                         columns),
                             columns);
        }
      // the step modules: the same as this run's, in the same order
      for (const auto &m : written)
        if (std::find(run_modules.begin(), run_modules.end(), m) ==
            run_modules.end())
          throw std::invalid_argument(
            "it was written by a run with the step module '" + m +
            "', which this input does not enable (modules of the "
            "checkpoint: " +
            join(written) + "; of this run: " + join(run_modules) + ")");
      if (written != run_modules)
        throw std::invalid_argument(
          "it was written by a run with the step modules " + join(written) +
          "; this input enables " + join(run_modules));
      std::vector<std::pair<std::string, CheckpointGroup>> modules;
      for (const auto &m : written)
        modules.emplace_back(m, groups[m]);
      return modules;
    }
  } // namespace checkpoint_internal
} // namespace pfem
