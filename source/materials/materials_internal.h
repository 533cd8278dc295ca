// What the constitutive laws share: the error of an inverted element.
// Private to source/materials.
#pragma once

#include <pfem/materials/material.h>

#include <deal.II/base/tensor.h>

#include <string>

namespace pfem
{
  namespace materials_internal
  {
    /// Throws the std::runtime_error of an element inverted in a step,
    /// "LAW: element inverted (WHAT = DET)" (the solver then cuts the time
    /// step).
    [[noreturn]] void
      throw_inverted(const std::string &law,
                     const char        *what,
                     const double       det);

    /// The determinant of a deformation gradient, which must be positive:
    /// else the element of the law is inverted (throw_inverted, WHAT naming
    /// the gradient; the law is named only then).
    template <int dim>
    double
      positive_determinant(const Tensor<2, dim> &F,
                           const Material<dim>  &law,
                           const char           *what)
    {
      const double det = determinant(F);
      if (!(det > 0.))
        throw_inverted(law.name(), what, det);
      return det;
    }
  } // namespace materials_internal
} // namespace pfem
