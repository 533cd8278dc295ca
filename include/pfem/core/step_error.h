// A failure of a step that a smaller time step cannot cure.
#pragma once

#include <stdexcept>

namespace pfem
{
  /// Thrown where a step fails for a reason of the model or the mesh that
  /// does not depend on the time step (an element larger than the crack
  /// band of its softening law allows): the run stops at once with the
  /// message instead of halving the time step down to the minimum.
  class UnrecoverableStepError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace pfem
