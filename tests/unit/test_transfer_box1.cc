// Box 1 round trip particles -> integration points -> particles on jittered,
// remeshed particles: a uniform state stays uniform under both rules; patch
// recovery (SPR, §2.2) reproduces a linear increment field at every
// particle, boundary included; the volume average does not at the boundary.
//
// Run under MPI too (mpirun -np 2): the StepResult marks only the locally
// owned cells, as the mechanics does, so the sums over ranks are tested.
#include <pfem/system/fe_space.h>
#include <pfem/transfer/transfer.h>

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include "test_mpi_environment.h"

#include "test_meshing_common.h"

#include <cmath>
#include <iostream>

using namespace pfem;
using namespace pfem::test;

namespace
{
  /// Particle spacing of the test bodies, m.
  constexpr double spacing = 0.05;
  /// Jitter of the particles, in units of their spacing: distorted enough
  /// that no two patches are alike, within what the mesher keeps free of
  /// slivers (test_meshing_alpha_shape_2d).
  constexpr double jitter_amplitude = 0.2;

  /// Jittered particles of a body, remeshed (Box 4 step 7), and the FE
  /// space of the new mesh.
  template <int dim>
  struct Remeshed
  {
    ParticleCloud<dim>  cloud;
    MeshTopology<dim>   topology;
    FESpace<dim>        space{MPI_COMM_WORLD};
    std::vector<bool>   owned;
    std::vector<double> volume;

    explicit Remeshed(const InitialMesh<dim> &mesh)
    {
      AlphaShapeMesher<dim> mesher;
      Cells<dim>            cells;
      add_body(mesh, 0, cloud, cells);
      initial_topology(mesher, cloud, cells);
      jitter(cloud, jitter_amplitude, /*seed=*/3);
      topology = mesher.build(cloud);
      space.reinit(cloud, topology);
      owned.assign(space.cell_particles.size(), false);
      volume.assign(space.cell_particles.size(), 0.);
      for (const auto &cell : space.triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const unsigned int c = cell->active_cell_index();
            owned[c]             = true;
            volume[c]            = std::abs(simplex::signed_volume<dim>(
              vertices(cloud, space.cell_particles[c])));
          }
    }

    Point<dim>
      centroid(const unsigned int c) const
    {
      Point<dim> x;
      for (const unsigned int p : space.cell_particles[c])
        x += cloud.position[p] / static_cast<double>(dim + 1);
      return x;
    }

    /// A StepResult as the mechanics makes it: old states from the
    /// particles, new = old + the increments of each cell, volumes and
    /// strain increments on the owned cells only.
    template <typename Increment>
    StepResult<dim>
      step(const Increment &increment) const
    {
      StepResult<dim> r;
      r.converged  = true;
      r.old_states = particles_to_integration_points(cloud, space);
      r.new_states = r.old_states;
      r.strain_increment.resize(r.old_states.size());
      r.cell_owned  = owned;
      r.cell_volume = volume;
      for (unsigned int c = 0; c < r.old_states.size(); ++c)
        increment(centroid(c), r.new_states[c], r.strain_increment[c]);
      return r;
    }
  };

  template <int dim>
  InitialMesh<dim>
    test_body();
  template <>
  InitialMesh<2>
    test_body<2>()
  {
    return generators::rectangle({0, 0}, {1, 0.5}, spacing);
  }
  template <>
  InitialMesh<3>
    test_body<3>()
  {
    return generators::box({0, 0, 0}, {0.4, 0.3, 0.3}, 2 * spacing);
  }

  template <int dim>
  SymmetricTensor<2, dim>
    some_symmetric(const double scale, const double shift)
  {
    SymmetricTensor<2, dim> s;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        s[i][j] = scale * (1. + i + 2. * j + shift);
    return s;
  }

  template <int dim>
  Tensor<2, dim>
    some_tensor(const double scale, const double shift)
  {
    Tensor<2, dim> t;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        t[i][j] = scale * (1. + 3. * i - j + shift);
    return t;
  }

  // ---- (a) uniform fields ----

  // A uniform field is reproduced by both rules with weights summing to
  // one: the result is exact up to round-off of sums of ~10 terms, each
  // ~1e-16 relative, amplified by the Lebesgue constant (<= 4) of patch
  // recovery; 1e-12 leaves 2-3 decades of margin and still fails on any
  // weight error larger than round-off.
  constexpr double uniform_tolerance = 1e-12;

  template <int dim>
  void
    check_uniform(const StressTransfer rule)
  {
    Remeshed<dim>                 r(test_body<dim>());
    const SymmetricTensor<2, dim> sigma0 = some_symmetric<dim>(1e6, 0.);
    const Tensor<2, dim>          F0 =
      unit_symmetric_tensor<dim>() + some_tensor<dim>(1e-3, 0.);
    for (unsigned int p = 0; p < r.cloud.size(); ++p)
      {
        r.cloud.stress[p]               = sigma0;
        r.cloud.deformation_gradient[p] = F0;
        r.cloud.internal[p].fill(0.25);
      }
    const SymmetricTensor<2, dim> dsigma = some_symmetric<dim>(1e5, 1.);
    const SymmetricTensor<2, dim> deps   = some_symmetric<dim>(1e-4, 2.);
    const Tensor<2, dim>          dF     = some_tensor<dim>(1e-4, 1.);
    const double                  dq     = 0.125;
    const StepResult<dim>         result = r.step([&](const Point<dim> &,
                                              MaterialPointState<dim> &s,
                                              SymmetricTensor<2, dim> &strain) {
      // the interpolated old state is uniform too (mean of the nodes)
      EXPECT_LE((s.stress - sigma0).norm(), uniform_tolerance * sigma0.norm());
      s.stress += dsigma;
      s.deformation_gradient += dF;
      for (auto &q : s.internal)
        q += dq;
      strain = deps;
    });
    const TransferStatistics      stats =
      integration_points_to_particles(result, r.space, r.cloud, rule);
    unsigned int checked = 0;
    for (unsigned int p = 0; p < r.cloud.size(); ++p)
      {
        if (!r.topology.particle_in_mesh[p])
          continue;
        ++checked;
        EXPECT_LE((r.cloud.stress[p] - sigma0 - dsigma).norm(),
                  uniform_tolerance * (sigma0 + dsigma).norm())
          << "particle " << p;
        EXPECT_LE((r.cloud.strain[p] - deps).norm(),
                  uniform_tolerance * deps.norm());
        EXPECT_LE((r.cloud.deformation_gradient[p] - F0 - dF).norm(),
                  uniform_tolerance * (F0 + dF).norm());
        for (const double q : r.cloud.internal[p])
          EXPECT_NEAR(q, 0.25 + dq, uniform_tolerance);
      }
    EXPECT_GT(checked, 0u);
    std::cout << dim << "D: " << checked << " particles, "
              << r.space.cell_particles.size() << " elements, "
              << stats.n_enlarged << " enlarged patches, " << stats.n_fallback
              << " fallbacks, max Lebesgue constant "
              << stats.max_lebesgue_constant << std::endl;
  }

  // ---- (b), (c) linear fields ----

  /// Linear increment fields f(x) = f_0 + sum_d x_d f_d of the stress, the
  /// strain and F, with gradients of the size of the values over the body,
  /// so that a rule that is not exact errs by ~|grad f| h / 3 at a boundary
  /// particle (a few % of the values).
  template <int dim>
  struct LinearField
  {
    std::array<SymmetricTensor<2, dim>, dim + 1> sigma, eps;
    std::array<Tensor<2, dim>, dim + 1>          F;

    LinearField()
    {
      for (unsigned int d = 0; d <= dim; ++d)
        {
          sigma[d] = some_symmetric<dim>(1e5, d);
          eps[d]   = some_symmetric<dim>(1e-4, 2. * d + 1.);
          F[d]     = some_tensor<dim>(1e-4, d - 1.);
        }
    }
    template <typename T>
    static T
      at(const std::array<T, dim + 1> &f, const Point<dim> &x)
    {
      T v = f[0];
      for (unsigned int d = 0; d < dim; ++d)
        v += x[d] * f[d + 1];
      return v;
    }
  };

  /// Largest relative error of the transferred linear field over the
  /// interior and the free-surface particles: |f_p - f(x_p)| / max |f|.
  struct Errors
  {
    double       interior = 0., boundary = 0.;
    unsigned int n_interior = 0, n_boundary = 0;
  };

  template <int dim>
  Errors
    linear_errors(const StressTransfer rule, TransferStatistics &stats)
  {
    Remeshed<dim>          r(test_body<dim>());
    const LinearField<dim> f;
    const StepResult<dim>  result = r.step([&](const Point<dim>        &x,
                                              MaterialPointState<dim> &s,
                                              SymmetricTensor<2, dim> &strain) {
      s.stress += f.at(f.sigma, x);
      s.deformation_gradient += f.at(f.F, x);
      strain = f.at(f.eps, x);
    });
    // The exact fields at the particles, in the configuration at t (the
    // transfer is called before the particles move).
    std::vector<Point<dim>> x           = r.cloud.position;
    double                  scale_sigma = 0., scale_eps = 0., scale_F = 0.;
    for (unsigned int p = 0; p < r.cloud.size(); ++p)
      {
        scale_sigma = std::max(scale_sigma, f.at(f.sigma, x[p]).norm());
        scale_eps   = std::max(scale_eps, f.at(f.eps, x[p]).norm());
        scale_F     = std::max(scale_F, f.at(f.F, x[p]).norm());
      }
    // the cloud starts from zero stress and strain, F = I
    stats = integration_points_to_particles(result, r.space, r.cloud, rule);
    Errors e;
    for (unsigned int p = 0; p < r.cloud.size(); ++p)
      {
        if (!r.topology.particle_in_mesh[p])
          continue;
        const double error = std::max(
          {(r.cloud.stress[p] - f.at(f.sigma, x[p])).norm() / scale_sigma,
           (r.cloud.strain[p] - f.at(f.eps, x[p])).norm() / scale_eps,
           (r.cloud.deformation_gradient[p] - unit_symmetric_tensor<dim>() -
            f.at(f.F, x[p]))
               .norm() /
             scale_F});
        if (r.cloud.has_flag(p, ParticleFlags::free_surface))
          {
            e.boundary = std::max(e.boundary, error);
            ++e.n_boundary;
          }
        else
          {
            e.interior = std::max(e.interior, error);
            ++e.n_interior;
          }
      }
    std::cout << dim << "D "
              << (rule == StressTransfer::patch_recovery ? "patch recovery" :
                                                           "volume average")
              << ": " << e.n_interior << " interior, " << e.n_boundary
              << " boundary particles; max relative error interior "
              << e.interior << ", boundary " << e.boundary << "; "
              << stats.n_enlarged << " enlarged patches, " << stats.n_fallback
              << " fallbacks, max Lebesgue constant "
              << stats.max_lebesgue_constant << std::endl;
    return e;
  }

  // The fit reproduces a linear field exactly in exact arithmetic; its
  // round-off is that of a (dim+1)^2 normal-matrix solve of condition
  // <~ 1e2 on O(1) scaled coordinates, times the Lebesgue constant:
  // ~1e-14. 1e-10 is far below any real error (the volume average errs by
  // ~1e-2, a wrong weight by much more).
  constexpr double linear_tolerance = 1e-10;
  /// The volume average moves a boundary particle's value to the mean of
  /// its elements' centroids, ~h/3 inside: with the gradients above that
  /// is ~1e-2 relative (observed: 2.3e-2 at the boundary, 1.2e-2 inside,
  /// where the jitter makes patches asymmetric); 1e-3 is safely below.
  constexpr double volume_average_boundary_error = 1e-3;
} // namespace

TEST(TransferBox1, UniformStateStaysUniformVolumeAverage2D)
{
  check_uniform<2>(StressTransfer::volume_average);
}

TEST(TransferBox1, UniformStateStaysUniformPatchRecovery2D)
{
  check_uniform<2>(StressTransfer::patch_recovery);
}

TEST(TransferBox1, UniformStateStaysUniformPatchRecovery3D)
{
  check_uniform<3>(StressTransfer::patch_recovery);
}

TEST(TransferBox1, PatchRecoveryIsExactForLinearFields2D)
{
  TransferStatistics stats;
  const Errors e = linear_errors<2>(StressTransfer::patch_recovery, stats);
  EXPECT_GT(e.n_interior, 0u);
  EXPECT_GT(e.n_boundary, 0u);
  EXPECT_LE(e.interior, linear_tolerance);
  EXPECT_LE(e.boundary, linear_tolerance);
  // corners and edges needed enlarged patches, and found them
  EXPECT_GT(stats.n_enlarged, 0u);
  EXPECT_EQ(stats.n_fallback, 0u);
}

TEST(TransferBox1, PatchRecoveryIsExactForLinearFields3D)
{
  TransferStatistics stats;
  const Errors e = linear_errors<3>(StressTransfer::patch_recovery, stats);
  EXPECT_GT(e.n_interior, 0u);
  EXPECT_GT(e.n_boundary, 0u);
  EXPECT_LE(e.interior, linear_tolerance);
  EXPECT_LE(e.boundary, linear_tolerance);
  EXPECT_EQ(stats.n_fallback, 0u);
}

TEST(TransferBox1, VolumeAverageIsNotExactAtTheBoundary2D)
{
  TransferStatistics stats;
  const Errors e = linear_errors<2>(StressTransfer::volume_average, stats);
  EXPECT_GT(e.n_boundary, 0u);
  EXPECT_GT(e.boundary, volume_average_boundary_error);
}

TEST(TransferBox1, PatchRecoveryKeepsInternalVariablesBounded2D)
{
  // Damage-like internal variables: increments in [0, 1 - q0] per element
  // (varying wildly); the volume average they take is a convex combination,
  // so every particle ends in [q0, 1], which a linear fit extrapolated to
  // the boundary would not guarantee.
  Remeshed<2>  r(test_body<2>());
  const double q0 = 0.5;
  for (auto &q : r.cloud.internal)
    q.fill(q0);
  const StepResult<2> result = r.step(
    [&](const Point<2> &x, MaterialPointState<2> &s, SymmetricTensor<2, 2> &) {
      const double dq =
        (1. - q0) * (0.5 + 0.5 * std::sin(97. * x[0] + 41. * x[1]));
      for (auto &q : s.internal)
        q += dq;
    });
  integration_points_to_particles(result,
                                  r.space,
                                  r.cloud,
                                  StressTransfer::patch_recovery);
  for (unsigned int p = 0; p < r.cloud.size(); ++p)
    for (const double q : r.cloud.internal[p])
      {
        EXPECT_GE(q, q0 - uniform_tolerance);
        EXPECT_LE(q, 1. + uniform_tolerance);
      }
}
