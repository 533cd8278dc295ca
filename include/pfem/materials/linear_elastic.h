// Linear elasticity in the current configuration (§2.4, Eq. 5 with d = 0),
// written as an incremental St. Venant-Kirchhoff law relative to the
// configuration at time t so that it stays objective under the large
// rotations of a PFEM body (a cutting head turns through whole revolutions).
#pragma once

#include <pfem/materials/material.h>

namespace pfem
{
  /**
   * Incremental St. Venant-Kirchhoff law "linear elastic". With the relative
   * deformation gradient f of the step and the Cauchy stress sigma_t at t:
   *
   *   E_rel = 1/2 (f^T f - I),    S = sigma_t + C : E_rel,
   *   P = f S,                    sigma_{t+dt} = f S f^T / det f,
   *
   * with C the isotropic tensor of (lambda, mu); in 2D plane strain. S is the
   * second Piola-Kirchhoff stress relative to the configuration at t, whose
   * Cauchy stress at the start of the step is sigma_t. For small steps this
   * is Hooke's law on the strain increment, and a rigid rotation R of the
   * step gives E_rel = 0 and sigma_{t+dt} = R sigma_t R^T exactly.
   *
   * The law keeps no internal variables; F is updated for output only.
   */
  template <int dim>
  class LinearElastic : public Material<dim>
  {
  public:
    /// The name this law is registered under (the input's `set Model`).
    static constexpr const char *model_name = "linear elastic";

    using Material<dim>::Material;

    void
      evaluate(const Tensor<2, dim>          &f,
               const MaterialPointState<dim> &old_state,
               Tensor<2, dim>                &P,
               Tensor<4, dim>                &A,
               MaterialPointState<dim>       &new_state) const override;

    /// 1/2 sigma : C^{-1} : sigma, the complementary energy of small-strain
    /// linear elasticity (exact there; for finite strain it is the energy
    /// of the linearised law at the current stress). In 2D C^{-1} is the
    /// plane-strain compliance, so the energy of the implied
    /// sigma_zz = nu (sigma_xx + sigma_yy) is included.
    double
      strain_energy_density(
        const MaterialPointState<dim> &state) const override;

    std::string
      name() const override;

  private:
    using Material<dim>::lambda;
    using Material<dim>::mu;
  };
} // namespace pfem
