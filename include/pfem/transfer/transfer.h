// Particle <-> integration point transfer of Box 1: stresses, deformation
// gradients and internal variables live on the particles between steps;
// each step they are interpolated to the integration points, and only the
// increment computed there goes back to the particles.
#pragma once

#include <pfem/core/parameter_table.h>
#include <pfem/core/particle_cloud.h>
#include <pfem/materials/material.h>
#include <pfem/system/fe_space.h>
#include <pfem/system/step_result.h>

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

namespace pfem
{
  /// How Box 1 step 4 (integration point increment -> particle increment)
  /// is done; selected by `Stress transfer` in subsection "Meshing".
  enum class StressTransfer
  {
    /// Delta sigma_p = volume-weighted mean of the increments of the
    /// elements around p (the rule, the default).
    volume_average,
    /// Delta sigma_p = value at x_p of the linear polynomial fitted, by
    /// volume-weighted least squares, to the element-centroid increments
    /// of a patch of elements around p: superconvergent patch recovery
    /// (SPR, ref. [11] of the paper, §2.2) with one sampling point per P1
    /// element. Exact for linear increment fields, also at the boundary.
    patch_recovery
  };

  /// Default of `Meshing/Deformation gradient tolerance`.
  constexpr double default_reference_tolerance = 1.;

  /// The entry `Stress transfer` of subsection "Meshing".
  struct TransferParameters
  {
    StressTransfer stress_transfer = StressTransfer::volume_average;
    /// `Deformation gradient = reference positions`: the total F of an
    /// element is computed from its particles' initial and current
    /// positions instead of interpolated from the particles' F.
    bool deformation_gradient_from_reference = true;
    /// `Deformation gradient tolerance`: the largest |F_reference -
    /// F_interpolated| (Frobenius) at which the reference F is used.
    double reference_tolerance = default_reference_tolerance;
    /// `Carry states of an unchanged mesh`: when a remesh gives exactly
    /// the last step's elements, their integration-point states are
    /// carried instead of mapped from the particles.
    bool carry_unchanged = false;

    /// The transfer's entries of subsection "Meshing" (the loop declares
    /// and reads them with the rest of the subsection, as one table).
    static const ParameterTable<TransferParameters> &
      table();
  };

  /// What one call of integration_points_to_particles did (same on every
  /// rank).
  struct TransferStatistics
  {
    /// Particles whose patch was enlarged beyond the elements around them
    /// (patch recovery only).
    unsigned int n_enlarged = 0;
    /// Particles where no acceptable patch was found and the volume
    /// average was used (patch recovery only).
    unsigned int n_fallback = 0;
    /// Largest Lebesgue constant sum_c |w_pc| of the fits used (1 for the
    /// volume average): how much the rule can amplify element-to-element
    /// scatter of the increments.
    double max_lebesgue_constant = 1.;
  };

  /**
   * §2.2: the damage of the elements of the last mesh, by their particles'
   * ids. An element of the new mesh made of the same particles is the same
   * piece of material: it keeps its own damage history and damage instead
   * of taking them from its particles ("new" elements take them from the
   * particles, by the rule of particles_to_integration_points). Elements
   * without damage are not stored.
   */
  template <int dim>
  struct ElementDamageMemory
  {
    using Key = std::array<std::uint64_t, dim + 1>; ///< sorted particle ids
    std::map<Key, std::array<double, 2>> values;    ///< kappa, d

    /// The key of an element: its particles' ids, sorted.
    static Key
      key(const ParticleCloud<dim>                &cloud,
          const std::array<unsigned int, dim + 1> &nodes);

    /// Replace the memory by the damaged elements of a solved step (every
    /// rank gets those of all ranks).
    void
      record(const StepResult<dim>    &result,
             const FESpace<dim>       &space,
             const ParticleCloud<dim> &cloud);

    /// Flattened rows (ids as doubles, kappa, d) for a checkpoint, and
    /// back; ids are counters far below 2^53, exact in a double.
    std::vector<double>
      flatten() const;
    void
                                  unflatten(const std::vector<double> &rows);
    static constexpr unsigned int row_length = dim + 3;
  };

  /// Box 1 step 1: the state at the integration point of each active cell
  /// (one point: P1 interpolation at the centroid = mean of the nodes).
  /// Exact for particle fields linear in x; patch recovery on the way back
  /// is exact for linear fields too, so a linear state survives a whole
  /// particle -> integration point -> particle cycle unchanged.
  ///
  /// Damage history and damage (§2.2): an element of `memory` (the same
  /// particles as an element of the last mesh) keeps its own; a new one
  /// takes the minimum over its particles, so it is undamaged as soon as
  /// one of them is sound (the paper's rule: damage is transferred to a
  /// new element only when all its nodes carry damage).
  ///
  /// With from_reference_positions, the deformation gradient of each cell
  /// is instead the exact F = dx/dX of the linear map that takes its
  /// particles' initial positions X to their positions x: no transfer, no
  /// smoothing, the same F as a fixed-mesh FEM on the same element (the
  /// particles carry X, §2.2). Where that map is unusable -- the particles
  /// were not neighbours at t = 0 (a principal stretch of F outside [1/4,
  /// 4], e.g. an element across surfaces that met or a closed crack) or
  /// inserted particles made the reference simplex flat -- or where it
  /// differs from the interpolated F by more than reference_tolerance
  /// (Frobenius norm: the element joins particles whose relative motion
  /// since t = 0 their own F does not know, e.g. a surface particle
  /// dragged along by a tool and now meshed with the rock under it), the
  /// interpolated F is kept.
  ///
  /// A cell whose interpolated F is inverted (det <= 0) and one of whose
  /// particles carries damage (a chip that broke off and turned) takes R U
  /// instead: U the mean of its particles' stretches, R the rotation
  /// nearest the mean of their rotations; its state is marked
  /// rebuilt_deformation (the step module rebuilt_deformation reports it).
  /// In a sound body the inverted mean stays, for the law to refuse.
  template <int dim>
  std::vector<MaterialPointState<dim>>
    particles_to_integration_points(
      const ParticleCloud<dim>       &cloud,
      const FESpace<dim>             &space,
      const bool                      from_reference_positions = false,
      const ElementDamageMemory<dim> *memory                   = nullptr,
      const double reference_tolerance = default_reference_tolerance);

  /// Box 1 steps 4-5: sigma_p += Delta sigma_p, with Delta sigma_p from the
  /// increments of the elements around p by the given rule; the same for
  /// F and the strain (which accumulates sym grad(Delta u) of each step).
  /// Damage history and damage are not increments: a particle keeps the
  /// largest of its own and of the elements around it (both only grow);
  /// with the minimum on the way in, an unchanged mesh gets its element
  /// values back exactly for crack bands one element wide.
  /// The other internal variables always take the volume average, also under
  /// patch recovery: it is a convex combination, so bounded, monotone
  /// variables (damage in [0, 1], never decreasing) stay so, which a
  /// linear fit extrapolated to a boundary particle does not guarantee.
  /// Contributions of the cells this rank owns are summed over all ranks,
  /// so every rank gets the same cloud.
  ///
  /// Must be called before the particles move: the patch fit is done in
  /// the configuration at t (cloud.position = the nodes of `space`).
  template <int dim>
  TransferStatistics
    integration_points_to_particles(
      const StepResult<dim> &result,
      const FESpace<dim>    &space,
      ParticleCloud<dim>    &cloud,
      const StressTransfer   rule = StressTransfer::volume_average);
} // namespace pfem
