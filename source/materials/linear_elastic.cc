// The "linear elastic" law: incremental St. Venant-Kirchhoff relative to the
// configuration at t (see linear_elastic.h for the equations).
#include <pfem/materials/linear_elastic.h>

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include "materials_internal.h"

namespace pfem
{
  template <int dim>
  void
    LinearElastic<dim>::evaluate(const Tensor<2, dim>          &f,
                                 const MaterialPointState<dim> &old_state,
                                 Tensor<2, dim>                &P,
                                 Tensor<4, dim>                &A,
                                 MaterialPointState<dim>       &new_state) const
  {
    // sigma_{t+dt} = f S f^T / det f needs det f > 0; an inverted step is
    // reported like in the Neo-Hookean law so that the solver cuts dt.
    const double det_f =
      materials_internal::positive_determinant(f, *this, "det f");

    // Green-Lagrange strain of the step relative to the configuration at t;
    // zero for a rigid rotation, which is what makes the law objective.
    const SymmetricTensor<2, dim> I = unit_symmetric_tensor<dim>();
    // From the displacement gradient H = f - I when the mechanics gives
    // it: 0.5 (f^T f - I) = sym H + H^T H / 2, without the cancellation of
    // f^T f - I.
    const Tensor<2, dim>          H = old_state.has_step_gradient ?
                                        old_state.step_gradient :
                                        f - Tensor<2, dim>(unit_symmetric_tensor<dim>());
    const SymmetricTensor<2, dim> E_rel =
      symmetrize(H) + 0.5 * symmetrize(transpose(H) * H);

    // Second Piola-Kirchhoff stress relative to t: at f = I it is sigma_t
    // (Cauchy and PK2 coincide on their own reference), Eq. (5) with d = 0
    // adds the elastic response to the strain of the step.
    const SymmetricTensor<2, dim> S =
      old_state.stress + lambda * trace(E_rel) * I + 2. * mu * E_rel;
    const Tensor<2, dim> S_full = S;

    P = f * S_full;

    // A_iJkL = d(f S)_iJ / df_kL = delta_ik S_LJ + f_iM C_MJNL f_kN; with the
    // isotropic C_MJNL = lambda d_MJ d_NL + mu (d_MN d_JL + d_ML d_JN) the
    // second part is lambda f_iJ f_kL + mu (b_ik d_JL + f_iL f_kJ), b = f f^T.
    const Tensor<2, dim> b = f * transpose(f);
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int J = 0; J < dim; ++J)
        for (unsigned int k = 0; k < dim; ++k)
          for (unsigned int L = 0; L < dim; ++L)
            A[i][J][k][L] = (i == k ? S_full[L][J] : 0.) +
                            lambda * f[i][J] * f[k][L] +
                            mu * ((J == L ? b[i][k] : 0.) + f[i][L] * f[k][J]);

    // Push forward to the Cauchy stress at t + dt; f S f^T is symmetric up to
    // round-off, symmetrize() removes that.
    new_state.stress               = symmetrize(P * transpose(f)) / det_f;
    new_state.deformation_gradient = f * old_state.deformation_gradient;
    new_state.internal             = old_state.internal;
  }

  template <int dim>
  double
    LinearElastic<dim>::strain_energy_density(
      const MaterialPointState<dim> &state) const
  {
    // 1/2 sigma : C^{-1} : sigma with the compliance
    //   C^{-1} : sigma = (sigma - lambda / (dim lambda + 2 mu) tr(sigma) I)
    //                    / (2 mu).
    // In 3D lambda / (3 lambda + 2 mu) = nu / (1 + nu), the usual
    // eps = ((1 + nu) sigma - nu tr(sigma) I) / E. In 2D plane strain
    // lambda / (2 lambda + 2 mu) = nu, i.e. eps = (1 + nu)(sigma - nu tr(sigma)
    // I) / E, the inverse of the in-plane C with eps_zz = 0; the energy of
    // the implied sigma_zz is thus included. Exact for small-strain linear
    // elasticity.
    const SymmetricTensor<2, dim> &sigma = state.stress;
    const double                   tr    = trace(sigma);
    return (sigma * sigma - lambda / (dim * lambda + 2. * mu) * tr * tr) /
           (4. * mu);
  }

  template <int dim>
  std::string
    LinearElastic<dim>::name() const
  {
    return model_name;
  }

  template class LinearElastic<2>;
  template class LinearElastic<3>;
} // namespace pfem
