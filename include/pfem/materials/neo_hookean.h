// Compressible Neo-Hookean hyperelasticity: the finite-strain elastic law for
// bodies whose rotations and stretches are both large. Its stress is a
// function of the total deformation gradient F carried by the particles, so
// it does not accumulate errors from step to step as a rate law would.
#pragma once

#include <pfem/materials/material.h>

namespace pfem
{
  /**
   * Compressible Neo-Hookean law "Neo-Hookean" (2D: plane strain, F_zz = 1):
   *
   *   W(F)  = mu/2 (tr F^T F - dim) - mu ln J + lambda/2 (ln J)^2,
   *   P_tot = dW/dF = mu (F - F^{-T}) + lambda ln J F^{-T},
   *   sigma = P_tot F^T / J = (mu (b - I) + lambda ln J I) / J,
   *
   * with F = f F_t, J = det F and b = F F^T. Relative to the configuration
   * at t (the reference of the step) the first Piola-Kirchhoff stress is
   * P = P_tot F_t^T / det F_t. The Cauchy stress at t in the old state is not
   * used.
   *
   * evaluate() and strain_energy_density() throw std::runtime_error
   * ("element inverted") when det f <= 0 or det F <= 0: ln J does not exist
   * there, and the solver reacts by cutting the time step.
   */
  template <int dim>
  class NeoHookean : public Material<dim>
  {
  public:
    /// The name this law is registered under (the input's `set Model`).
    static constexpr const char *model_name = "Neo-Hookean";

    using Material<dim>::Material;

    void
      evaluate(const Tensor<2, dim>          &f,
               const MaterialPointState<dim> &old_state,
               Tensor<2, dim>                &P,
               Tensor<4, dim>                &A,
               MaterialPointState<dim>       &new_state) const override;

    /// W(F) / J, J/m^3 of current volume.
    double
      strain_energy_density(
        const MaterialPointState<dim> &state) const override;

    std::string
      name() const override;

    /// sigma_zz = lambda ln J / J with F_zz = 1 (the zz part of
    /// (mu (b - I) + lambda ln J I) / J, b_zz = 1).
    double
      out_of_plane_stress(
        const SymmetricTensor<2, dim> &stress,
        const Tensor<2, dim>          &F,
        const std::array<double, n_internal_variables> &) const override;

  private:
    using Material<dim>::lambda;
    using Material<dim>::mu;
  };
} // namespace pfem
