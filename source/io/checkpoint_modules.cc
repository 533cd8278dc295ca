// The step modules' state in a checkpoint (checkpoint_internal.h): the HDF5
// group "modules" holds one group per module of the run, in the run's
// order, and each of those one dataset per item the module declared
// (CheckpointItems), under the item's name: modules/<module>/<name>.
// Doubles are stored as doubles, the integer items as unsigned 64-bit
// integers.
#include "checkpoint_internal.h"

#include <algorithm>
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
      // the order of the modules is that of their links (tracked), so that
      // a resume compares the lists as the runs call them
      const Handle all(create_group(file, "modules", true), H5Gclose);
      for (const auto &[module, group] : modules)
        {
          const Handle g(create_group(all.id, module, false), H5Gclose);
          for (const auto &[name, set] : group.datasets())
            if (set.integer)
              put(g.id, name, set.integers, set.columns);
            else
              put(g.id, name, set.values, set.columns);
        }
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

      /// Every dataset of the module's group, by name.
      CheckpointGroup
        get_group(const hid_t file, const hid_t all, const std::string &module)
      {
        CheckpointGroup group(module);
        const Handle    g(H5Gopen2(all, module.c_str(), H5P_DEFAULT), H5Gclose);
        if (g.id < 0)
          throw std::runtime_error("modules/" + module + " is not a group");
        for (const std::string &name : link_names(g.id, false))
          {
            // by the path from the root, which the errors name
            const std::string  path = group.path(name);
            const DatasetShape s    = shape(file, path);
            CheckpointDataset  set;
            set.columns = s.columns;
            set.integer = s.integer;
            if (s.columns == 0)
              throw std::runtime_error("dataset " + path + " has no columns");
            if (s.integer)
              set.integers = get<std::uint64_t>(file, path, s.columns);
            else
              set.values = get<double>(file, path, s.columns);
            group.put(name, std::move(set));
          }
        return group;
      }
    } // namespace

    std::vector<std::pair<std::string, CheckpointGroup>>
      get_modules(const hid_t file, const std::vector<std::string> &run_modules)
    {
      if (H5Lexists(file, "modules", H5P_DEFAULT) <= 0)
        throw std::runtime_error("group modules is missing");
      const Handle all(H5Gopen2(file, "modules", H5P_DEFAULT), H5Gclose);
      if (all.id < 0)
        throw std::runtime_error("modules is not a group");
      // the step modules: the same as this run's, in the same order
      const std::vector<std::string> written = link_names(all.id, true);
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
        modules.emplace_back(m, get_group(file, all.id, m));
      return modules;
    }
  } // namespace checkpoint_internal
} // namespace pfem
