#include <pfem/core/particle_fields.h>

namespace pfem
{
  ParticleFields::ParticleFields(const ParticleFields &other)
  {
    *this = other;
  }

  ParticleFields &
    ParticleFields::operator=(const ParticleFields &other)
  {
    if (this == &other)
      return *this;
    fields.clear();
    for (const auto &f : other.fields)
      fields.push_back(f->clone());
    return *this;
  }

  ParticleFieldBase *
    ParticleFields::find(const std::string &name) const
  {
    for (const auto &f : fields)
      if (f->description.name == name)
        return f.get();
    return nullptr;
  }

  ParticleFields
    ParticleFields::empty_copy() const
  {
    ParticleFields copy;
    for (const auto &f : fields)
      copy.fields.push_back(f->clone_empty());
    return copy;
  }

  void
    ParticleFields::push_zero()
  {
    for (auto &f : fields)
      f->push_zero();
  }

  void
    ParticleFields::push_combination(const std::vector<unsigned int> &parents,
                                     const std::vector<double>       &weights)
  {
    for (auto &f : fields)
      f->push_combination(parents, weights);
  }

  void
    ParticleFields::compact(const std::vector<bool> &remove)
  {
    for (auto &f : fields)
      f->compact(remove);
  }

  void
    ParticleFields::reserve(const std::size_t n)
  {
    for (auto &f : fields)
      f->reserve(n);
  }

  bool
    ParticleFields::all_of_size(const std::size_t n) const
  {
    for (const auto &f : fields)
      if (f->size() != n)
        return false;
    return true;
  }
} // namespace pfem
