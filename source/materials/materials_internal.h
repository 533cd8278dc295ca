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

    /// The deformation of a point at the end of a step, F = f F_t, with
    /// the determinants of F_t and F.
    template <int dim>
    struct TotalDeformation
    {
      Tensor<2, dim> F;
      double         J;
      double         det_F_t;
    };

    /// F = f F_t from the step's f and the point's F_t; f, F_t and F must
    /// each have a positive determinant (else positive_determinant throws,
    /// naming the first that does not).
    template <int dim>
    TotalDeformation<dim>
      total_deformation(const Tensor<2, dim> &f,
                        const Tensor<2, dim> &F_t,
                        const Material<dim>  &law)
    {
      positive_determinant(f, law, "det f");
      TotalDeformation<dim> d;
      d.det_F_t = positive_determinant(F_t, law, "det F_t");
      d.F       = f * F_t;
      d.J       = positive_determinant(d.F, law, "det F");
      return d;
    }
  } // namespace materials_internal
} // namespace pfem
