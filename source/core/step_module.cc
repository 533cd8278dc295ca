#include <pfem/core/step_module.h>

#include <algorithm>
#include <stdexcept>

namespace pfem
{
  namespace
  {
    /// The registry, made on first use (the registration macros run during
    /// the static initialisation of the rooms' libraries, in no fixed
    /// order).
    std::vector<StepModuleInfo> &
      registry()
    {
      static std::vector<StepModuleInfo> modules;
      return modules;
    }
  } // namespace

  bool
    register_step_module(const StepModuleInfo &info)
  {
    if (info.name.empty() ||
        info.name.find_first_of(" \t\n.") != std::string::npos)
      throw std::logic_error("step module name '" + info.name +
                             "' is empty or has blanks or dots");
    for (const auto &m : registry())
      if (m.name == info.name)
        throw std::logic_error("step module '" + info.name +
                               "' registered twice");
    registry().push_back(info);
    return true;
  }

  std::vector<StepModuleInfo>
    registered_step_modules()
  {
    std::vector<StepModuleInfo> modules = registry();
    // by order, ties by name: the same on every rank and in every run
    std::sort(modules.begin(),
              modules.end(),
              [](const StepModuleInfo &a, const StepModuleInfo &b) {
                return a.order != b.order ? a.order < b.order : a.name < b.name;
              });
    return modules;
  }

  template <int dim>
  std::vector<std::pair<StepModuleInfo, std::unique_ptr<StepModule<dim>>>>
    create_step_modules()
  {
    std::vector<std::pair<StepModuleInfo, std::unique_ptr<StepModule<dim>>>>
      modules;
    for (const auto &info : registered_step_modules())
      {
        if constexpr (dim == 2)
          modules.emplace_back(info, info.create_2d());
        else
          modules.emplace_back(info, info.create_3d());
      }
    return modules;
  }

  template std::vector<
    std::pair<StepModuleInfo, std::unique_ptr<StepModule<2>>>>
    create_step_modules<2>();
  template std::vector<
    std::pair<StepModuleInfo, std::unique_ptr<StepModule<3>>>>
    create_step_modules<3>();
} // namespace pfem
