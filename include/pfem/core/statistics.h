// One row of the statistics time series (the CSV), keyed by column name:
// a column is added where its value is computed (as with deal.II's
// TableHandler, which ASPECT uses for its statistics file). The first row of
// a run fixes the columns and their order; every later row must have the
// same columns.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pfem
{
  class Statistics
  {
  public:
    /// Start a new row (forget the values of the last one).
    void
      clear()
    {
      row.clear();
    }

    /// Add the value of a column to the current row.
    void
      add(const std::string &column, const double value)
    {
      for (const auto &c : row)
        if (c.first == column)
          throw std::logic_error("statistics column '" + column +
                                 "' added twice to one row");
      row.emplace_back(column, value);
    }

    /// The value of a column of the current row (throws when absent).
    double
      get(const std::string &column) const
    {
      for (const auto &c : row)
        if (c.first == column)
          return c.second;
      throw std::logic_error("statistics column '" + column +
                             "' is not in the row");
    }

    std::vector<std::string>
      columns() const
    {
      std::vector<std::string> names;
      for (const auto &c : row)
        names.push_back(c.first);
      return names;
    }

    std::vector<double>
      values() const
    {
      std::vector<double> v;
      for (const auto &c : row)
        v.push_back(c.second);
      return v;
    }

    /// True when the row has exactly these columns, in this order.
    bool
      has_columns(const std::vector<std::string> &names) const
    {
      if (names.size() != row.size())
        return false;
      for (std::size_t i = 0; i < row.size(); ++i)
        if (row[i].first != names[i])
          return false;
      return true;
    }

  private:
    std::vector<std::pair<std::string, double>> row;
  };
} // namespace pfem
