// The state one step module keeps in a checkpoint, by name.
//
// A module declares its state once (StepModule::declare_checkpoint): one
// named item per member that holds it, CheckpointItems::add. A checkpoint
// walks that list and puts every item into the module's CheckpointGroup; a
// resume walks the same list and takes every item back by its name. So a
// module cannot write in one order and read in another, and an item added
// or removed is one line. The io room writes a group as one HDF5 dataset
// per item, modules/<module>/<name>, and reads a file's groups back by
// those names; a module only declares its items and knows nothing of HDF5.
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace pfem
{
  using namespace dealii;

  /// One dataset of a group: rows of `columns` numbers, either doubles or
  /// unsigned 64-bit integers (counters and ids, which a double would not
  /// hold exactly beyond 2^53).
  struct CheckpointDataset
  {
    unsigned int               columns = 1;
    bool                       integer = false;
    std::vector<double>        values;   ///< the numbers, if not integer
    std::vector<std::uint64_t> integers; ///< the numbers, if integer

    std::size_t
      rows() const
    {
      return (integer ? integers.size() : values.size()) / columns;
    }
  };

  /// The datasets of one step module, by name: what a checkpoint holds of
  /// the module, between the module's items and the file.
  class CheckpointGroup
  {
  public:
    CheckpointGroup() = default;
    explicit CheckpointGroup(const std::string &module)
        : module_name(module)
    {
    }

    /// The step module whose state this is.
    const std::string &
      module() const
    {
      return module_name;
    }

    /// Where the dataset `name` is in a checkpoint file (the HDF5 path;
    /// also what the errors name).
    std::string
      path(const std::string &name) const
    {
      return "modules/" + module_name + "/" + name;
    }

    /// Store a dataset; a name is stored once.
    void
      put(const std::string &name, CheckpointDataset dataset)
    {
      const std::size_t n =
        dataset.integer ? dataset.integers.size() : dataset.values.size();
      if (dataset.columns == 0 || n % dataset.columns != 0)
        throw std::logic_error("checkpoint dataset " + path(name) +
                               " has a ragged size");
      if (!sets.emplace(name, std::move(dataset)).second)
        throw std::logic_error("checkpoint dataset " + path(name) +
                               " is stored twice");
    }

    bool
      has(const std::string &name) const
    {
      return sets.count(name) != 0;
    }

    /// The dataset stored under name; throws std::runtime_error, naming
    /// the module and the dataset, when the checkpoint has none.
    const CheckpointDataset &
      get(const std::string &name) const
    {
      const auto it = sets.find(name);
      if (it == sets.end())
        throw std::runtime_error("step module '" + module_name +
                                 "': the checkpoint has no dataset " +
                                 path(name));
      return it->second;
    }

    /// Every dataset, by name (what the io room writes).
    const std::map<std::string, CheckpointDataset> &
      datasets() const
    {
      return sets;
    }

  private:
    std::string                              module_name;
    std::map<std::string, CheckpointDataset> sets;
  };

  /// How one value of an item is one row of a dataset: its number of
  /// columns, whether they are integers, and the copies both ways. The
  /// doubles are copied as they are, so that a resumed run continues bit
  /// for bit.
  template <typename T>
  struct CheckpointValueTraits;

  template <>
  struct CheckpointValueTraits<double>
  {
    using Number                          = double;
    static constexpr unsigned int columns = 1;
    static void
      write(const double &v, double *row)
    {
      row[0] = v;
    }
    static void
      read(const double *row, double &v)
    {
      v = row[0];
    }
  };

  template <>
  struct CheckpointValueTraits<std::uint64_t>
  {
    using Number                          = std::uint64_t;
    static constexpr unsigned int columns = 1;
    static void
      write(const std::uint64_t &v, std::uint64_t *row)
    {
      row[0] = v;
    }
    static void
      read(const std::uint64_t *row, std::uint64_t &v)
    {
      v = row[0];
    }
  };

  template <>
  struct CheckpointValueTraits<unsigned int>
  {
    using Number                          = std::uint64_t;
    static constexpr unsigned int columns = 1;
    static void
      write(const unsigned int &v, std::uint64_t *row)
    {
      row[0] = v;
    }
    static void
      read(const std::uint64_t *row, unsigned int &v)
    {
      if (row[0] > std::numeric_limits<unsigned int>::max())
        throw std::runtime_error("holds a count beyond the range of "
                                 "unsigned int");
      v = static_cast<unsigned int>(row[0]);
    }
  };

  template <int dim>
  struct CheckpointValueTraits<Tensor<1, dim>>
  {
    using Number                          = double;
    static constexpr unsigned int columns = dim;
    static void
      write(const Tensor<1, dim> &v, double *row)
    {
      for (unsigned int d = 0; d < dim; ++d)
        row[d] = v[d];
    }
    static void
      read(const double *row, Tensor<1, dim> &v)
    {
      for (unsigned int d = 0; d < dim; ++d)
        v[d] = row[d];
    }
  };

  template <int dim>
  struct CheckpointValueTraits<Point<dim>>
      : public CheckpointValueTraits<Tensor<1, dim>>
  {
    static void
      read(const double *row, Point<dim> &v)
    {
      for (unsigned int d = 0; d < dim; ++d)
        v[d] = row[d];
    }
  };

  /// Row-major, i * dim + j.
  template <int dim>
  struct CheckpointValueTraits<Tensor<2, dim>>
  {
    using Number                          = double;
    static constexpr unsigned int columns = dim * dim;
    static void
      write(const Tensor<2, dim> &v, double *row)
    {
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          row[i * dim + j] = v[i][j];
    }
    static void
      read(const double *row, Tensor<2, dim> &v)
    {
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          v[i][j] = row[i * dim + j];
    }
  };

  template <std::size_t n>
  struct CheckpointValueTraits<std::array<double, n>>
  {
    using Number                          = double;
    static constexpr unsigned int columns = n;
    static void
      write(const std::array<double, n> &v, double *row)
    {
      for (std::size_t k = 0; k < n; ++k)
        row[k] = v[k];
    }
    static void
      read(const double *row, std::array<double, n> &v)
    {
      for (std::size_t k = 0; k < n; ++k)
        v[k] = row[k];
    }
  };

  /**
   * The state of one step module, declared once: a list of named items,
   * each bound to the member that holds it. save() walks the list into a
   * CheckpointGroup, load() walks the same list out of one, taking each
   * item by its name; the module's members must be sized as at the start
   * of a run (the loop declares the items of a resumed run after
   * initialize).
   *
   * A value is a double, an unsigned int, a std::uint64_t, a Tensor<1,
   * dim> or Point<dim> (dim columns), a Tensor<2, dim> (dim^2 columns,
   * row-major) or a std::array<double, n>.
   */
  class CheckpointItems
  {
  public:
    /// One value: a dataset of one row.
    template <typename T>
    void
      add(const std::string &name, T &value)
    {
      T *v = &value;
      add_item<T>(
        name,
        [] { return std::size_t(1); },
        [v](std::size_t) -> T & { return *v; },
        nullptr);
    }

    /// One row per element. Their number is the module's (per body, per
    /// tool, per condition: fixed by the input), and a checkpoint with
    /// another number of rows is refused.
    template <typename T>
    void
      add(const std::string &name, std::vector<T> &rows)
    {
      std::vector<T> *v = &rows;
      add_item<T>(
        name,
        [v] { return v->size(); },
        [v](const std::size_t i) -> T & { return (*v)[i]; },
        nullptr);
    }

    /// The member `member` of each record, one row per record (a tool's
    /// worn volume, a drive's energy); the number of records is the
    /// module's, as above.
    template <typename Record, typename T>
    void
      add(const std::string   &name,
          std::vector<Record> &records,
          T Record::*const member)
    {
      std::vector<Record> *v = &records;
      add_item<T>(
        name,
        [v] { return v->size(); },
        [v, member](const std::size_t i) -> T & { return (*v)[i].*member; },
        nullptr);
    }

    /// A list whose length is part of the state (a window of the last
    /// steps; a std::vector or std::deque): a resume gives it the
    /// checkpoint's number of rows.
    template <typename Container>
    void
      add_resizable(const std::string &name, Container &rows)
    {
      using T      = typename Container::value_type;
      Container *v = &rows;
      add_item<T>(
        name,
        [v] { return v->size(); },
        [v](const std::size_t i) -> T & { return (*v)[i]; },
        [v](const std::size_t n) { v->resize(n); });
    }

    /// Every item into group, under its name.
    void
      save(CheckpointGroup &group) const
    {
      for (const Item &item : items)
        group.put(item.name, item.save());
    }

    /// Every item from group, by its name. Throws std::runtime_error,
    /// naming the module and the dataset, when the group lacks one or it
    /// has another shape (the items before it are loaded by then: a
    /// refused resume stops the run).
    void
      load(const CheckpointGroup &group) const
    {
      for (const Item &item : items)
        {
          const CheckpointDataset &set = group.get(item.name);
          try
            {
              item.load(set);
            }
          catch (const std::runtime_error &e)
            {
              throw std::runtime_error("step module '" + group.module() +
                                       "': dataset " + group.path(item.name) +
                                       " " + e.what());
            }
        }
    }

  private:
    struct Item
    {
      std::string                                    name;
      std::function<CheckpointDataset()>             save;
      std::function<void(const CheckpointDataset &)> load;
    };

    template <typename Number>
    static std::vector<Number> &
      numbers(CheckpointDataset &set)
    {
      if constexpr (std::is_same_v<Number, double>)
        return set.values;
      else
        return set.integers;
    }
    template <typename Number>
    static const std::vector<Number> &
      numbers(const CheckpointDataset &set)
    {
      return numbers<Number>(const_cast<CheckpointDataset &>(set));
    }

    /// An item of rows of T: `count` rows now, row i is `element(i)`;
    /// `resize` (null: the number is fixed) sets the number at a load.
    template <typename T, typename Count, typename Element>
    void
      add_item(const std::string                      &name,
               Count                                   count,
               Element                                 element,
               const std::function<void(std::size_t)> &resize)
    {
      // the name is an HDF5 link of the module's group
      if (name.empty() || name.find_first_of("/.") != std::string::npos)
        throw std::logic_error("checkpoint item '" + name +
                               "' is empty or has a slash or a dot");
      for (const Item &item : items)
        if (item.name == name)
          throw std::logic_error("checkpoint item '" + name +
                                 "' is declared twice");
      using Traits             = CheckpointValueTraits<T>;
      using Number             = typename Traits::Number;
      constexpr unsigned int c = Traits::columns;
      Item                   item;
      item.name = name;
      item.save = [count, element]() {
        CheckpointDataset set;
        set.columns = c;
        set.integer = !std::is_same_v<Number, double>;
        auto &x     = numbers<Number>(set);
        x.resize(count() * c);
        for (std::size_t i = 0; i < count(); ++i)
          Traits::write(element(i), &x[i * c]);
        return set;
      };
      item.load = [count, element, resize](const CheckpointDataset &set) {
        const bool integer = !std::is_same_v<Number, double>;
        if (set.integer != integer)
          throw std::runtime_error(
            std::string("holds ") + (set.integer ? "integers" : "doubles") +
            ", expected " + (integer ? "integers" : "doubles"));
        if (set.columns != c)
          throw std::runtime_error("has " + std::to_string(set.columns) +
                                   " columns, expected " + std::to_string(c));
        const std::size_t n = set.rows();
        if (resize)
          resize(n);
        else if (n != count())
          throw std::runtime_error("has " + std::to_string(n) +
                                   " rows, this run has " +
                                   std::to_string(count()));
        const auto &x = numbers<Number>(set);
        for (std::size_t i = 0; i < n; ++i)
          Traits::read(&x[i * c], element(i));
      };
      items.push_back(std::move(item));
    }

    std::vector<Item> items;
  };
} // namespace pfem
