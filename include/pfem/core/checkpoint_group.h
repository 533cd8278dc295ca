// The state one step module keeps in a checkpoint: named arrays of doubles,
// each with its number of columns. The io room writes a module's group as
// the datasets "module.<module>.<name>" of the checkpoint file; a module
// only fills and reads its group and knows nothing of HDF5.
#pragma once

#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace pfem
{
  class CheckpointGroup
  {
  public:
    struct Array
    {
      unsigned int        columns = 1;
      std::vector<double> values;
    };

    /// Store an array of rows of the given number of columns.
    void
      put(const std::string         &name,
          const std::vector<double> &values,
          const unsigned int         columns = 1)
    {
      if (columns == 0 || values.size() % columns != 0)
        throw std::logic_error("checkpoint array " + name +
                               " has a ragged size");
      arrays[name] = Array{columns, values};
    }
    void
      put(const std::string &name, const double value)
    {
      put(name, std::vector<double>{value}, 1);
    }

    bool
      has(const std::string &name) const
    {
      return arrays.count(name) != 0;
    }

    /// The array stored under name, which must have the given number of
    /// columns (and, if rows > 0, that many rows). Throws
    /// std::runtime_error otherwise: the checkpoint does not fit.
    const std::vector<double> &
      get(const std::string &name,
          const unsigned int columns = 1,
          const std::size_t  rows    = 0) const
    {
      const auto it = arrays.find(name);
      if (it == arrays.end())
        throw std::runtime_error("array " + name + " is missing");
      if (it->second.columns != columns ||
          (rows > 0 && it->second.values.size() != rows * columns))
        throw std::runtime_error("array " + name + " has the wrong size");
      return it->second.values;
    }
    double
      get_scalar(const std::string &name) const
    {
      return get(name, 1, 1)[0];
    }

    const std::map<std::string, Array> &
      all() const
    {
      return arrays;
    }

  private:
    std::map<std::string, Array> arrays;
  };
} // namespace pfem
