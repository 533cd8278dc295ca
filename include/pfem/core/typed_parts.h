// Typed data that one room lends the others (doc/architecture.md, "The rooms":
// modules ask each other for typed data, not for CSV columns or names): the
// loop lends the contact room's Contact and the step's contact elements, a
// module lends its summary. Looked up by type, so that core names no type of
// the rooms above it and a reader gets a compile-time-checked type, not a
// string.
#pragma once

#include <any>
#include <map>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <typeinfo>
#include <utility>

namespace pfem
{
  namespace internal
  {
    /// The message of a lookup of a part that is not there.
    [[noreturn]] inline void
      throw_missing_part(const std::type_info &type, const char *why)
    {
      throw std::logic_error(std::string("no part of type ") + type.name() +
                             why);
    }
  } // namespace internal

  class TypedParts
  {
  public:
    /// Lend `part` (it must outlive the lookups); replaces an earlier part
    /// of the same type.
    template <typename T>
    void
      lend(const T &part)
    {
      parts[std::type_index(typeid(T))] = &part;
    }

    /// The part of type T, or null when none was lent.
    template <typename T>
    const T *
      find() const
    {
      const auto it = parts.find(std::type_index(typeid(T)));
      return it == parts.end() ? nullptr : static_cast<const T *>(it->second);
    }

    /// The part of type T; throws std::logic_error when none was lent (a
    /// hook that reads what the loop does not have at that point).
    template <typename T>
    const T &
      get() const
    {
      const T *part = find<T>();
      if (part == nullptr)
        internal::throw_missing_part(typeid(T),
                                     " is lent at this point of the run");
      return *part;
    }

  private:
    std::map<std::type_index, const void *> parts;
  };

  /// Typed data kept by value (a module's part of RunSummary, which
  /// outlives the module): one value per type.
  class OwnedParts
  {
  public:
    template <typename T>
    void
      put(T part)
    {
      parts[std::type_index(typeid(T))] = std::move(part);
    }

    /// The part of type T, or null when none was put.
    template <typename T>
    const T *
      find() const
    {
      const auto it = parts.find(std::type_index(typeid(T)));
      return it == parts.end() ? nullptr : std::any_cast<T>(&it->second);
    }

    /// The part of type T; throws std::logic_error when none was put (the
    /// module that owns it was not enabled).
    template <typename T>
    const T &
      get() const
    {
      const T *part = find<T>();
      if (part == nullptr)
        internal::throw_missing_part(typeid(T),
                                     " in the summary: its module did not run");
      return *part;
    }

  private:
    std::map<std::type_index, std::any> parts;
  };
} // namespace pfem
