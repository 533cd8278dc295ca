// Small helpers shared by the validation tests: entries of a parameter
// handler by path, and the CSV time series a run writes.
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pfem_test
{
  /// Enters the subsections of "Subsection/.../Entry", calls f(entry name),
  /// leaves them again.
  template <typename F>
  auto
    at_path(dealii::ParameterHandler &prm, const std::string &path, F f)
  {
    std::vector<std::string> parts;
    std::stringstream        s(path);
    std::string              part;
    while (std::getline(s, part, '/'))
      parts.push_back(part);
    for (unsigned int k = 0; k + 1 < parts.size(); ++k)
      prm.enter_subsection(parts[k]);
    const auto result = f(parts.back());
    for (unsigned int k = 0; k + 1 < parts.size(); ++k)
      prm.leave_subsection();
    return result;
  }

  /// Sets "Subsection/.../Entry" to value.
  inline void
    set_entry(dealii::ParameterHandler &prm,
              const std::string        &path,
              const std::string        &value)
  {
    at_path(prm, path, [&](const std::string &entry) {
      prm.set(entry, value);
      return 0;
    });
  }

  /// The value of "Subsection/.../Entry".
  inline std::string
    get_entry(dealii::ParameterHandler &prm, const std::string &path)
  {
    return at_path(prm, path, [&](const std::string &entry) {
      return prm.get(entry);
    });
  }

  /// The columns of a run's CSV.
  struct Csv
  {
    std::vector<std::string>         header;
    std::vector<std::vector<double>> rows;

    unsigned int
      column(const std::string &name) const
    {
      const auto it = std::find(header.begin(), header.end(), name);
      if (it == header.end())
        throw std::runtime_error("no CSV column " + name);
      return it - header.begin();
    }
  };

  inline Csv
    read_csv(const std::string &file)
  {
    std::ifstream in(file);
    if (!in)
      throw std::runtime_error("cannot read " + file);
    Csv         csv;
    std::string line, item;
    std::getline(in, line);
    std::stringstream h(line);
    while (std::getline(h, item, ','))
      csv.header.push_back(item);
    while (std::getline(in, line))
      {
        std::vector<double> row;
        std::stringstream   r(line);
        while (std::getline(r, item, ','))
          row.push_back(std::stod(item));
        csv.rows.push_back(row);
      }
    return csv;
  }
} // namespace pfem_test
