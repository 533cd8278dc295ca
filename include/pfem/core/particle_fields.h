// Per-particle fields beyond the kinematic core of ParticleCloud: each is
// declared once, by the room or step module that owns it, with what an
// inserted particle gets, whether it goes to the VTU output and whether it
// is checkpointed. Insertion, removal, the VTU/PVTU writer and the
// checkpoint iterate over the declarations, so adding a field is one
// declaration (doc/architecture.md).
#pragma once

#include <deal.II/base/tensor.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

namespace pfem
{
  using namespace dealii;

  /// What a particle inserted by the refinement (Box 2) gets in a field.
  enum class OnInsertion
  {
    /// zero (a fresh particle has no contact force, no wear, ...)
    zero,
    /// the weighted combination of its parents' values (the refinement's
    /// weights, which sum to one)
    interpolate
  };

  /// The declaration of one field.
  struct ParticleFieldDescription
  {
    /// Name of the VTU array and of the checkpoint dataset.
    std::string name;
    /// The room or step module that declares it (shown in errors).
    std::string owner;
    OnInsertion on_insertion = OnInsertion::zero;
    /// Written to the VTU/PVTU output.
    bool output = true;
    /// Stored in checkpoints (a field that is recomputed every step before
    /// it is read may say false).
    bool checkpoint = true;
    /// For vector fields: also write the magnitude as "<name>_magnitude".
    bool output_magnitude = false;
  };

  /// The value types a field may have and how they map to components.
  template <typename T>
  struct ParticleFieldTraits;

  template <>
  struct ParticleFieldTraits<double>
  {
    static constexpr unsigned int n_components = 1;
    static constexpr bool         integer      = false;
    static double
      get(const double &v, const unsigned int)
    {
      return v;
    }
    static void
      set(double &v, const unsigned int, const double x)
    {
      v = x;
    }
  };

  template <>
  struct ParticleFieldTraits<std::uint8_t>
  {
    static constexpr unsigned int n_components = 1;
    static constexpr bool         integer      = true;
    static double
      get(const std::uint8_t &v, const unsigned int)
    {
      return v;
    }
    static void
      set(std::uint8_t &v, const unsigned int, const double x)
    {
      v = static_cast<std::uint8_t>(x);
    }
  };

  template <int dim>
  struct ParticleFieldTraits<Tensor<1, dim>>
  {
    static constexpr unsigned int n_components = dim;
    static constexpr bool         integer      = false;
    static double
      get(const Tensor<1, dim> &v, const unsigned int c)
    {
      return v[c];
    }
    static void
      set(Tensor<1, dim> &v, const unsigned int c, const double x)
    {
      v[c] = x;
    }
  };

  /// One field, its type erased: what the generic code (insertion, removal,
  /// output, checkpoint) needs.
  class ParticleFieldBase
  {
  public:
    explicit ParticleFieldBase(const ParticleFieldDescription &d)
        : description(d)
    {
    }
    virtual ~ParticleFieldBase() = default;

    virtual std::unique_ptr<ParticleFieldBase>
      clone() const = 0;
    /// The same declaration with no value.
    virtual std::unique_ptr<ParticleFieldBase>
      clone_empty() const = 0;
    virtual const std::type_info &
      value_type() const = 0;
    virtual unsigned int
      n_components() const = 0;
    /// Integer-valued (written as Int32).
    virtual bool
      integer() const = 0;
    virtual std::size_t
      size() const = 0;
    /// Component c of particle p, as a double (exact for the integer
    /// fields).
    virtual double
      component(const std::size_t p, const unsigned int c) const = 0;
    /// |value| of particle p (the vector magnitude; |v| of a scalar).
    virtual double
      magnitude(const std::size_t p) const = 0;
    /// Set the values of all particles from n * n_components() doubles.
    virtual void
      assign(const std::vector<double> &values) = 0;

    virtual void
      push_zero() = 0;
    virtual void
      push_combination(const std::vector<unsigned int> &parents,
                       const std::vector<double>       &weights) = 0;
    virtual void
      compact(const std::vector<bool> &remove) = 0;
    virtual void
      reserve(const std::size_t n) = 0;

    const ParticleFieldDescription description;
  };

  template <typename T>
  class ParticleField : public ParticleFieldBase
  {
  public:
    using Traits = ParticleFieldTraits<T>;

    ParticleField(const ParticleFieldDescription &d, const std::size_t n)
        : ParticleFieldBase(d)
        , values(n, T())
    {
    }

    std::unique_ptr<ParticleFieldBase>
      clone() const override
    {
      return std::make_unique<ParticleField<T>>(*this);
    }
    std::unique_ptr<ParticleFieldBase>
      clone_empty() const override
    {
      return std::make_unique<ParticleField<T>>(description, 0);
    }
    const std::type_info &
      value_type() const override
    {
      return typeid(T);
    }
    unsigned int
      n_components() const override
    {
      return Traits::n_components;
    }
    bool
      integer() const override
    {
      return Traits::integer;
    }
    std::size_t
      size() const override
    {
      return values.size();
    }
    double
      component(const std::size_t p, const unsigned int c) const override
    {
      return Traits::get(values[p], c);
    }
    double
      magnitude(const std::size_t p) const override
    {
      double s = 0.;
      for (unsigned int c = 0; c < Traits::n_components; ++c)
        s += Traits::get(values[p], c) * Traits::get(values[p], c);
      return std::sqrt(s);
    }
    void
      assign(const std::vector<double> &x) override
    {
      const std::size_t n = x.size() / Traits::n_components;
      values.assign(n, T());
      for (std::size_t p = 0; p < n; ++p)
        for (unsigned int c = 0; c < Traits::n_components; ++c)
          Traits::set(values[p], c, x[p * Traits::n_components + c]);
    }
    void
      push_zero() override
    {
      values.push_back(T());
    }
    void
      push_combination(const std::vector<unsigned int> &parents,
                       const std::vector<double>       &weights) override
    {
      if (description.on_insertion == OnInsertion::zero)
        {
          values.push_back(T());
          return;
        }
      // component-wise, so that the integer fields round as their type does
      T v = T();
      for (unsigned int c = 0; c < Traits::n_components; ++c)
        {
          double x = 0.;
          for (std::size_t k = 0; k < parents.size(); ++k)
            x += weights[k] * Traits::get(values[parents[k]], c);
          Traits::set(v, c, x);
        }
      values.push_back(v);
    }
    void
      compact(const std::vector<bool> &remove) override
    {
      std::size_t j = 0;
      for (std::size_t i = 0; i < values.size(); ++i)
        if (!remove[i])
          values[j++] = values[i];
      values.resize(j);
    }
    void
      reserve(const std::size_t n) override
    {
      values.reserve(n);
    }

    std::vector<T> values;
  };

  /**
   * The registry of a cloud's fields. A field is declared with its value
   * type (double, std::uint8_t or Tensor<1, dim>); declaring it again with
   * the same type returns the existing one, so that a room may declare its
   * fields wherever it first needs them. The vectors returned stay valid
   * until the registry is assigned or cleared.
   */
  class ParticleFields
  {
  public:
    ParticleFields() = default;
    ParticleFields(const ParticleFields &other);
    ParticleFields(ParticleFields &&) = default;
    ParticleFields &
      operator=(const ParticleFields &other);
    ParticleFields &
      operator=(ParticleFields &&) = default;

    /// Declare a field (or find the one declared before under this name,
    /// which must have the same type). New fields start with n_particles
    /// zero values.
    template <typename T>
    std::vector<T> &
      declare(const ParticleFieldDescription &d, const std::size_t n_particles)
    {
      if (ParticleFieldBase *f = find(d.name))
        {
          if (f->value_type() != typeid(T))
            throw std::logic_error("particle field '" + d.name +
                                   "' declared twice with different types");
          return static_cast<ParticleField<T> *>(f)->values;
        }
      auto  field = std::make_unique<ParticleField<T>>(d, n_particles);
      auto &v     = field->values;
      fields.push_back(std::move(field));
      return v;
    }

    bool
      has(const std::string &name) const
    {
      return find(name) != nullptr;
    }

    /// The values of a declared field (throws std::logic_error when it is
    /// not declared or has another type).
    template <typename T>
    std::vector<T> &
      get(const std::string &name)
    {
      return typed<T>(name)->values;
    }
    template <typename T>
    const std::vector<T> &
      get(const std::string &name) const
    {
      return const_cast<ParticleFields *>(this)->typed<T>(name)->values;
    }

    unsigned int
      size() const
    {
      return static_cast<unsigned int>(fields.size());
    }
    const ParticleFieldBase &
      operator[](const unsigned int i) const
    {
      return *fields[i];
    }
    ParticleFieldBase &
      operator[](const unsigned int i)
    {
      return *fields[i];
    }
    ParticleFieldBase *
      find(const std::string &name) const;

    /// The same declarations, every field empty.
    ParticleFields
      empty_copy() const;

    // ---- called by ParticleCloud for every particle it adds or removes
    void
      push_zero();
    void
      push_combination(const std::vector<unsigned int> &parents,
                       const std::vector<double>       &weights);
    void
      compact(const std::vector<bool> &remove);
    void
      reserve(const std::size_t n);
    /// True when every field has n values.
    bool
      all_of_size(const std::size_t n) const;

  private:
    template <typename T>
    ParticleField<T> *
      typed(const std::string &name)
    {
      ParticleFieldBase *f = find(name);
      if (f == nullptr)
        throw std::logic_error("particle field '" + name + "' is not declared");
      if (f->value_type() != typeid(T))
        throw std::logic_error("particle field '" + name +
                               "' has another type");
      return static_cast<ParticleField<T> *>(f);
    }

    std::vector<std::unique_ptr<ParticleFieldBase>> fields;
  };
} // namespace pfem
