// The contributions to the residual and the tangent of a step, chosen once
// per run by the MechanicsSolver (the shape of lethe's assemblers): the
// internal force of the material (with the stiffness-proportional Rayleigh
// stress), inertia (Newmark/Bossak, with the mass-proportional Rayleigh
// term) and gravity, element by element; then the contact elements and the
// nodal loads, which are not per element (mechanics.cc).
#pragma once

#include <pfem/materials/material.h>
#include <pfem/system/step_kind.h>

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/full_matrix.h>

#include <array>
#include <memory>
#include <vector>

namespace pfem
{
  using namespace dealii;

  /// One element at the current Newton iterate: what its contributions
  /// read. Nodes in the element's local vertex order.
  template <int dim>
  struct CellState
  {
    // the element at t (fixed during Newton)
    std::array<Tensor<1, dim>, dim + 1> grad; ///< P1 shape gradients at t
    double                              volume = 0.; ///< at t, m^dim
    Point<dim>                          centroid;    ///< at t
    const Material<dim>                *material = nullptr;
    /// Small-strain elasticity of the material (the damping stress).
    const SymmetricTensor<4, dim> *elasticity = nullptr;
    /// Integration-point state at t (with the element's crack-band size).
    const MaterialPointState<dim> *old_state = nullptr;
    double                         density   = 0.; ///< at t, kg/m^dim
    // the nodal kinematics of the iterate (t + dt)
    std::array<Tensor<1, dim>, dim + 1> u, v_old, a_old, v_new, a_new;
    Tensor<2, dim>                      F;      ///< I + grad du
    Tensor<2, dim>                      grad_v; ///< grad v_{n+1}
    /// Local DoF i is component component[i] of node node[i].
    const std::vector<unsigned int> *component = nullptr, *node = nullptr;
  };

  /// What the contributions of one element produce.
  template <int dim>
  struct CellOutput
  {
    /// R_i = f_int + f_inertia + f_damping - f_ext, per local DoF.
    std::vector<double> residual;
    /// dR/d(du); null when only the residual is assembled.
    FullMatrix<double>     *matrix = nullptr;
    MaterialPointState<dim> new_state;
    // energies of the state at t + dt, J
    double kinetic_energy = 0., strain_energy = 0., gravity_energy = 0.;
    /// dissipated by the material law over the step, J
    double dissipated_energy = 0.;
  };

  /**
   * One term of the element residual and tangent. add() adds to
   * out.residual and out.matrix (the first contribution sets the matrix);
   * it throws std::runtime_error when the element cannot be evaluated (the
   * step then fails and is retried with a smaller time step).
   */
  template <int dim>
  class CellContribution
  {
  public:
    virtual ~CellContribution() = default;
    virtual void
      add(const CellState<dim> &cell,
          const StepKind       &kind,
          CellOutput<dim>      &out) const = 0;
  };

  /// Eq. (6), first term: V P : grad N, with the material's consistent
  /// tangent, and the stiffness-proportional Rayleigh stress a2 C0 : sym
  /// grad v; the strain energy. Always present.
  template <int dim>
  std::unique_ptr<CellContribution<dim>>
    create_internal_force();

  /// The consistent P1 mass matrix with Newmark/Bossak and the
  /// mass-proportional Rayleigh term a1 M v; the kinetic energy. Dynamic
  /// runs only.
  template <int dim>
  std::unique_ptr<CellContribution<dim>>
    create_inertia();

  /// The weight rho V g / (dim + 1) on each node; the gravity potential.
  /// Only with a nonzero Gravity.
  template <int dim>
  std::unique_ptr<CellContribution<dim>>
    create_gravity(const Tensor<1, dim> &gravity);
} // namespace pfem
