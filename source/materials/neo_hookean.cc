// The compressible "Neo-Hookean" law (see neo_hookean.h for the equations).
#include <pfem/materials/neo_hookean.h>

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include "materials_internal.h"

#include <cmath>

namespace pfem
{
  using materials_internal::positive_determinant;

  template <int dim>
  void
    NeoHookean<dim>::evaluate(const Tensor<2, dim>          &f,
                              const MaterialPointState<dim> &old_state,
                              Tensor<2, dim>                &P,
                              Tensor<4, dim>                &A,
                              MaterialPointState<dim>       &new_state) const
  {
    const Tensor<2, dim> &F_t = old_state.deformation_gradient;
    // det F computed from F (not det f det F_t) to see the state used
    const auto [F, J, det_F_t] =
      materials_internal::total_deformation(f, F_t, *this);
    const double ln_J = std::log(J);

    // Relative to the configuration at t, with F = f F_t and
    // F^{-T} F_t^T = (F_t F^{-1})^T = f^{-T}:
    //   P = P_tot F_t^T / det F_t
    //     = (mu f b_t + (lambda ln J - mu) f^{-T}) / det F_t,
    // b_t = F_t F_t^T. This equals det f sigma f^{-T}.
    const Tensor<2, dim> f_inv = invert(f);
    const Tensor<2, dim> b_t   = F_t * transpose(F_t);
    P = (mu * (f * b_t) + (lambda * ln_J - mu) * transpose(f_inv)) / det_F_t;

    // A = dP/df. Chain rule on P_tot(f F_t) F_t^T / det F_t with
    //   AA_iMkN = dP_tot/dF = mu d_ik d_MN + (mu - lambda ln J) F^-1_Ni F^-1_Mk
    //                         + lambda F^-1_Mi F^-1_Nk
    // gives A_iJkL = AA_iMkN (F_t)_LN (F_t)_JM / det F_t; the contractions
    // F_t F^{-1} = f^{-1} turn this into
    //   A_iJkL = (mu d_ik (b_t)_LJ + (mu - lambda ln J) f^-1_Li f^-1_Jk
    //             + lambda f^-1_Ji f^-1_Lk) / det F_t,
    // which is also d/df of the closed form of P above (d ln J/df_kL =
    // f^-1_Lk, d f^-1_Ji/df_kL = -f^-1_Jk f^-1_Li).
    const double c_geo = (mu - lambda * ln_J) / det_F_t;
    const double c_vol = lambda / det_F_t;
    const double c_iso = mu / det_F_t;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int J_ = 0; J_ < dim; ++J_)
        for (unsigned int k = 0; k < dim; ++k)
          for (unsigned int L = 0; L < dim; ++L)
            A[i][J_][k][L] = (i == k ? c_iso * b_t[L][J_] : 0.) +
                             c_geo * f_inv[L][i] * f_inv[J_][k] +
                             c_vol * f_inv[J_][i] * f_inv[L][k];

    // sigma = P_tot F^T / J = (mu (b - I) + lambda ln J I) / J, b = F F^T:
    // written with b it is symmetric by construction.
    const SymmetricTensor<2, dim> I = unit_symmetric_tensor<dim>();
    const SymmetricTensor<2, dim> b = symmetrize(F * transpose(F));
    new_state.stress                = (mu * (b - I) + lambda * ln_J * I) / J;
    new_state.deformation_gradient  = F;
    new_state.internal              = old_state.internal;
  }

  template <int dim>
  double
    NeoHookean<dim>::strain_energy_density(
      const MaterialPointState<dim> &state) const
  {
    const Tensor<2, dim> &F    = state.deformation_gradient;
    const double          J    = positive_determinant(F, *this, "det F");
    const double          ln_J = std::log(J);
    // W = mu/2 (tr F^T F - dim) - mu ln J + lambda/2 (ln J)^2 per unit
    // reference volume; dividing by J gives it per unit current volume. In
    // 2D (F_zz = 1) the out-of-plane terms cancel: tr F^T F - 3 loses 1 - 1.
    const double W = 0.5 * mu * (scalar_product(F, F) - dim) - mu * ln_J +
                     0.5 * lambda * ln_J * ln_J;
    return W / J;
  }

  template <int dim>
  double
    NeoHookean<dim>::out_of_plane_stress(
      const SymmetricTensor<2, dim> &,
      const Tensor<2, dim> &F,
      const std::array<double, n_internal_variables> &) const
  {
    const double J = positive_determinant(F, *this, "det F");
    return lambda * std::log(J) / J;
  }

  template <int dim>
  std::string
    NeoHookean<dim>::name() const
  {
    return model_name;
  }

  template class NeoHookean<2>;
  template class NeoHookean<3>;
} // namespace pfem
