// What the source files of the bodies room share: the default of a zero
// vector entry. Private to source/bodies.
#pragma once

#include <string>

namespace pfem
{
  namespace bodies_internal
  {
    /// The default of a vector entry that is zero: "0, 0" or "0, 0, 0".
    template <int dim>
    std::string
      zero_vector()
    {
      return dim == 2 ? "0, 0" : "0, 0, 0";
    }
  } // namespace bodies_internal
} // namespace pfem
