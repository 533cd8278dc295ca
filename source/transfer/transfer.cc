#include <pfem/meshing/simplex_geometry.h>
#include <pfem/transfer/transfer.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pfem
{
  const ParameterTable<TransferParameters> &
    TransferParameters::table()
  {
    static const auto rows =
      ParameterTable<TransferParameters>()
        .add(
          "Stress transfer",
          "volume average",
          Patterns::Selection("volume average|patch recovery"),
          "How the increments of stress, strain and deformation gradient go "
          "from the integration points back to the particles (Box 1 step 4). "
          "'volume average': the volume-weighted mean of the increments of the "
          "elements around the particle; it smooths linear fields at the "
          "boundary (a boundary particle only sees inner elements), which "
          "accumulates over the steps. 'patch recovery': the linear polynomial "
          "fitted by volume-weighted least squares to the element-centroid "
          "increments of the elements around the particle (enlarged by the "
          "elements around its neighbours where they are too few or badly "
          "placed), evaluated at the particle (SPR, §2.2); exact for linear "
          "fields. Internal variables always take the volume average. With "
          "Remesh = false the mechanics keeps its integration-point states and "
          "this only changes the particle output.",
          [](ParameterHandler &prm, TransferParameters &t) {
            t.stress_transfer = prm.get("Stress transfer") == "patch recovery" ?
                                  StressTransfer::patch_recovery :
                                  StressTransfer::volume_average;
          })
        .add(
          "Deformation gradient",
          "reference positions",
          Patterns::Selection("reference positions|transferred"),
          "Where the total deformation gradient F of a new element comes from "
          "(used by the laws written on F: Neo-Hookean and the damage laws). "
          "'reference positions': F = dx/dX of the linear map from its "
          "particles' initial positions to their current ones, exact and "
          "unsmoothed (the same F as FEM on that element); elements whose "
          "particles were not neighbours at t = 0 (a principal stretch of F "
          "outside [1/4, 4]) "
          "fall back to 'transferred'. 'transferred': Box 1, the mean of the "
          "particles' F, which carry the increments of the elements around "
          "them (smooths F near stress concentrations at every remesh).",
          &TransferParameters::deformation_gradient_from_reference,
          "reference positions")
        .add(
          "Deformation gradient tolerance",
          "1",
          Patterns::Double(0.),
          "Deformation gradient = reference positions: an element takes the F "
          "of its particles' reference positions only where it differs from "
          "the "
          "mean of its particles' F (Box 1) by at most this, in the Frobenius "
          "norm; otherwise the mean. Where the two differ much, the element "
          "joins particles whose relative motion since t = 0 their own F does "
          "not know: in the 3D roadheader a face particle dragged 3 cm along "
          "the face by a pick, meshed anew with the rock under it, got a "
          "reference F with a shear of 0.14 (about 1 GPa of stress where its "
          "particles carried 0.3 MPa), and every Newton correction inverted "
          "the "
          "element; cases/roadheader_3d.prm sets 0.05 (the rock's elastic "
          "strains are near 1e-3). The default 1 leaves bodies in large "
          "deformation to the reference F: with 0.05 the squeezed ring of "
          "tests/validation/test_self_contact.cc (bending, Box 1 smoothing F "
          "there by more than 0.05) came 0.69 g^ close instead of 0.78 g^ and "
          "gained an element across its gap.",
          &TransferParameters::reference_tolerance)
        .add(
          "Carry states of an unchanged mesh",
          "false",
          Patterns::Bool(),
          "When a remesh gives exactly the last step's body elements (the same "
          "particles, every body's tessellation kept: Reuse Delaunay), carry "
          "their integration-point states (stress, deformation gradient, "
          "internal variables) to the new step, as plain FEM does, instead of "
          "mapping them from the particles (Box 1 step 2): the mapping of an "
          "unchanged mesh only smooths the state. The particles still receive "
          "the increments (Box 1 step 4). PFEM then steps like FEM on the "
          "kept elements (the 3D bench of bench/run.sh: within 0.004 % of FEM "
          "over 10 steps, against 1.6 % with Box 1), and so does its damage: "
          "the crack band of tests/app/damage_bar_2d locks as in plain FEM "
          "(2695 N left at the end instead of 11 N), which is why it is off by "
          "default. false: Box 1 at every step.",
          &TransferParameters::carry_unchanged);
    return rows;
  }

  /// Principal stretch of F = Dx DX^-1 beyond which (or below whose
  /// inverse) the reference simplex of an element is not taken as its
  /// undeformed shape: rock and the elastic tools do not reach it, an
  /// element across surfaces that met or a closed crack does.
  constexpr double max_reference_stretch = 4.;

  namespace
  {
    /// The rotation R of the polar decomposition F = R U (det F > 0).
    template <int dim>
    Tensor<2, dim>
      rotation_of(const Tensor<2, dim> &F)
    {
      SymmetricTensor<2, dim> U_inv;
      for (const auto &[l, v] : eigenvectors(symmetrize(transpose(F) * F)))
        U_inv += (1. / std::sqrt(l)) * symmetrize(outer_product(v, v));
      return F * Tensor<2, dim>(U_inv);
    }

    /// A deformation gradient for an element whose particles' mean F is
    /// inverted and one of whose particles carries damage (particles of
    /// one element turned far apart, as in a chip breaking off): R U with U the
    /// mean of the particles' stretches (a mean of positive definite tensors)
    /// and R the rotation nearest the mean of their rotations (that of the
    /// first particle when the rotations cancel). Particles whose own F is
    /// inverted are left out; the identity when none is left.
    template <int dim, typename Nodes>
    Tensor<2, dim>
      polar_mean(const ParticleCloud<dim> &cloud, const Nodes &nodes)
    {
      Tensor<2, dim>          R_sum, R_first;
      SymmetricTensor<2, dim> U_mean;
      unsigned int            n = 0;
      for (const unsigned int p : nodes)
        {
          const Tensor<2, dim> &F = cloud.deformation_gradient[p];
          if (!(determinant(F) > 0.))
            continue;
          const Tensor<2, dim> R = rotation_of(F);
          if (n == 0)
            R_first = R;
          R_sum += R;
          U_mean += symmetrize(transpose(R) * F);
          ++n;
        }
      if (n == 0)
        return unit_symmetric_tensor<dim>();
      U_mean /= static_cast<double>(n);
      const Tensor<2, dim> R =
        determinant(R_sum) > 1e-12 ? rotation_of(R_sum) : R_first;
      return R * Tensor<2, dim>(U_mean);
    }
  } // namespace

  template <int dim>
  std::vector<MaterialPointState<dim>>
    particles_to_integration_points(const ParticleCloud<dim> &cloud,
                                    const FESpace<dim>       &space,
                                    const bool from_reference_positions,
                                    const ElementDamageMemory<dim> *memory,
                                    const double reference_tolerance)
  {
    const unsigned int                   n_cells = space.cell_particles.size();
    std::vector<MaterialPointState<dim>> states(n_cells);
    const double                         w = 1. / (dim + 1);
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        MaterialPointState<dim> &s = states[c];
        s.deformation_gradient     = Tensor<2, dim>();
        for (const unsigned int p : space.cell_particles[c])
          {
            s.stress += w * cloud.stress[p];
            s.deformation_gradient += w * cloud.deformation_gradient[p];
            for (unsigned int q = 0; q < n_internal_variables; ++q)
              s.internal[q] += w * cloud.internal[p][q];
          }
        // broken rock only: in a sound body an inverted mean is a crushed
        // element, which the law refuses (the step is cut)
        if (!(determinant(s.deformation_gradient) > 0.) &&
            std::any_of(space.cell_particles[c].begin(),
                        space.cell_particles[c].end(),
                        [&](const unsigned int p) {
                          return cloud.internal[p][InternalVariable::damage] >
                                 0.;
                        }))
          {
            s.deformation_gradient = polar_mean(cloud, space.cell_particles[c]);
            s.rebuilt_deformation  = true;
          }
        // §2.2: a new element takes damage from its particles only when all
        // of them carry damage, and then the least of theirs: the minimum
        // over the nodes (0 as soon as one node is sound). With the
        // particles keeping the largest damage of the elements around them
        // (max_to_particles) this min-of-max is exact on an unchanged mesh
        // for a crack band one element wide, and applying it again changes
        // nothing, where a mean would widen the band by a ring of elements
        // at every remesh.
        bool kept = false;
        if (memory != nullptr && !memory->values.empty())
          {
            const auto it = memory->values.find(
              ElementDamageMemory<dim>::key(cloud, space.cell_particles[c]));
            if (it != memory->values.end())
              {
                s.internal[InternalVariable::damage_history] = it->second[0];
                s.internal[InternalVariable::damage]         = it->second[1];
                kept                                         = true;
              }
          }
        if (!kept)
          for (const unsigned int q :
               {InternalVariable::damage_history, InternalVariable::damage})
            {
              double least = std::numeric_limits<double>::max();
              for (const unsigned int p : space.cell_particles[c])
                least = std::min(least, cloud.internal[p][q]);
              s.internal[q] = std::max(least, 0.);
            }
        if (from_reference_positions)
          {
            // F = Dx DX^-1 with the edge matrices from node 0
            const auto    &nodes = space.cell_particles[c];
            Tensor<2, dim> Dx, DX;
            for (unsigned int k = 0; k < dim; ++k)
              for (unsigned int i = 0; i < dim; ++i)
                {
                  Dx[i][k] = cloud.position[nodes[k + 1]][i] -
                             cloud.position[nodes[0]][i];
                  DX[i][k] = cloud.initial_position[nodes[k + 1]][i] -
                             cloud.initial_position[nodes[0]][i];
                }
            // usable when the particles were neighbours at t = 0: every
            // principal stretch of F within [1/k, k] (a new element across
            // surfaces that met, or across a closed crack, has particles
            // that were far apart: stretches far below 1)
            if (std::abs(determinant(DX)) > 0.)
              {
                const Tensor<2, dim> F = Dx * invert(DX);
                if (determinant(F) > 0.)
                  {
                    const auto   c2 = eigenvalues(symmetrize(transpose(F) * F));
                    const double k2 =
                      max_reference_stretch * max_reference_stretch;
                    bool usable = true;
                    for (const double l2 : c2)
                      usable = usable && l2 <= k2 && l2 * k2 >= 1.;
                    usable = usable && (F - s.deformation_gradient).norm() <=
                                         reference_tolerance;
                    if (usable)
                      s.deformation_gradient = F;
                  }
              }
          }
      }
    return states;
  }

  namespace
  {
    /// n rows of `width` numbers in one vector (one MPI sum adds them
    /// all).
    class PackedRows
    {
    public:
      PackedRows(const std::size_t n, const unsigned int width)
          : width(width)
          , values(n * width, 0.)
      {
      }
      double *
        operator[](const std::size_t i)
      {
        return &values[i * width];
      }
      void
        sum_over_ranks(const MPI_Comm comm)
      {
        Utilities::MPI::sum(values, comm, values);
      }

    private:
      std::size_t         width;
      std::vector<double> values;
    };

    /// Packed increments of one element: stress, strain, F (the fields the
    /// patch fit acts on), then the internal variables.
    template <int dim>
    struct Packing
    {
      static constexpr unsigned int n_sym =
        SymmetricTensor<2, dim>::n_independent_components;
      /// Fields fitted by patch recovery.
      static constexpr unsigned int n_smooth = 2 * n_sym + dim * dim;
      static constexpr unsigned int n_per    = n_smooth + n_internal_variables;

      static void
        pack(const StepResult<dim> &result, const unsigned int c, double *s)
      {
        const auto                   &o      = result.old_states[c];
        const auto                   &n      = result.new_states[c];
        const SymmetricTensor<2, dim> dsigma = n.stress - o.stress;
        const Tensor<2, dim>          dF =
          n.deformation_gradient - o.deformation_gradient;
        for (unsigned int k = 0; k < n_sym; ++k)
          {
            const auto ij =
              SymmetricTensor<2, dim>::unrolled_to_component_indices(k);
            s[k]         = dsigma[ij];
            s[n_sym + k] = result.strain_increment[c][ij];
          }
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            s[2 * n_sym + i * dim + j] = dF[i][j];
        for (unsigned int q = 0; q < n_internal_variables; ++q)
          s[n_smooth + q] = n.internal[q] - o.internal[q];
        // Damage history and damage go by their own rule (max_to_particles)
        for (const unsigned int q :
             {InternalVariable::damage_history, InternalVariable::damage})
          s[n_smooth + q] = 0.;
      }

      /// cloud(p) += the packed increment s.
      static void
        add(const double *s, const unsigned int p, ParticleCloud<dim> &cloud)
      {
        for (unsigned int k = 0; k < n_sym; ++k)
          {
            const auto ij =
              SymmetricTensor<2, dim>::unrolled_to_component_indices(k);
            cloud.stress[p][ij] += s[k];
            cloud.strain[p][ij] += s[n_sym + k];
          }
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            cloud.deformation_gradient[p][i][j] += s[2 * n_sym + i * dim + j];
        for (unsigned int q = 0; q < n_internal_variables; ++q)
          cloud.internal[p][q] += s[n_smooth + q];
      }
    };

    // ---- patch recovery: acceptance of a patch ----

    /// A linear fit needs dim + 1 sampling points; with exactly dim + 1 it
    /// interpolates instead of averaging, so a patch needs at least one
    /// more element to be a least-squares fit (SPR's usual requirement).
    template <int dim>
    constexpr unsigned int min_patch_elements = dim + 2;

    /// Enlargements of a patch (each adds the elements around the nodes of
    /// the patch) before falling back to the volume average. One ring is
    /// enough for edges and convex corners of meshes of the generators; the
    /// second covers thin, one-element-wide parts.
    constexpr unsigned int max_patch_enlargements = 2;

    /// Largest accepted Lebesgue constant sum_c |w_pc| of a fit: it bounds
    /// how much the fit amplifies element-to-element scatter (non-linear
    /// part, round-off) of the increments; the volume average has 1.
    /// Measured (test_transfer_box1, jittered rectangle and box; the
    /// cantilever's lattice): interior patches 1.00-1.15; boundary
    /// particles' own patches 1.4-12.7 (median 2.6), after one enlargement
    /// 1.5-3.5 (2D), <= 4.0 (3D). Beyond 4 the fit extrapolates from nearly
    /// collinear centroids, and the patch is enlarged instead.
    constexpr double max_lebesgue_constant = 4.;

    /// Cholesky pivot of the scaled normal matrix, relative to its diagonal
    /// entry, below which the basis function is linearly dependent on the
    /// previous ones (collinear / coplanar centroids): exact degeneracy is
    /// round-off, ~1e-16; any patch the Lebesgue test accepts has > 1e-2.
    constexpr double singular_pivot_ratio = 1e-10;

    /// Geometry of the elements in the configuration at t, identical on
    /// every rank (computed from the particle positions, which every rank
    /// has), so that every rank chooses the same patches and weights.
    template <int dim>
    struct PatchGeometry
    {
      std::vector<Point<dim>> centroid;
      std::vector<double>     volume;
      /// Elements around each particle (CSR, ascending element index).
      std::vector<unsigned int> offset, cells;

      PatchGeometry(const ParticleCloud<dim> &cloud, const FESpace<dim> &space)
      {
        const unsigned int n_cells = space.cell_particles.size();
        centroid.resize(n_cells);
        volume.resize(n_cells);
        offset.assign(cloud.size() + 1, 0);
        for (unsigned int c = 0; c < n_cells; ++c)
          {
            std::array<Point<dim>, dim + 1> x;
            for (unsigned int k = 0; k <= dim; ++k)
              {
                x[k] = cloud.position[space.cell_particles[c][k]];
                centroid[c] += x[k] / static_cast<double>(dim + 1);
                ++offset[space.cell_particles[c][k] + 1];
              }
            volume[c] = std::abs(simplex::signed_volume<dim>(x));
          }
        for (unsigned int p = 0; p < cloud.size(); ++p)
          offset[p + 1] += offset[p];
        cells.resize(offset.back());
        std::vector<unsigned int> next(offset.begin(), offset.end() - 1);
        for (unsigned int c = 0; c < n_cells; ++c)
          for (const unsigned int p : space.cell_particles[c])
            cells[next[p]++] = c;
      }
    };

    /// Weights w_c of the volume-weighted least-squares linear fit to the
    /// centroid values of `patch`, evaluated at x_p: the fit's value there
    /// is sum_c w_c d_c. With phi_c = (1, (x_c - x_p)/L) (L the RMS distance
    /// of the centroids, so that the normal matrix is O(1)) and
    /// M = sum_c V_c phi_c phi_c^T, the coefficients are a = M^-1 sum_c V_c
    /// phi_c d_c and the value at x_p is a_0, i.e. w_c = V_c (M^-1 e_0) .
    /// phi_c. Returns false when M is singular.
    template <int dim>
    bool
      fit_weights(const Point<dim>                &x_p,
                  const std::vector<unsigned int> &patch,
                  const PatchGeometry<dim>        &geometry,
                  std::vector<double>             &weights)
    {
      constexpr unsigned int n = dim + 1;
      double                 V = 0., L2 = 0.;
      for (const unsigned int c : patch)
        {
          V += geometry.volume[c];
          L2 += geometry.volume[c] * (geometry.centroid[c] - x_p).norm_square();
        }
      if (!(V > 0.) || !(L2 > 0.))
        return false;
      const double inv_L = 1. / std::sqrt(L2 / V);
      auto         basis = [&](const unsigned int c) {
        std::array<double, n> phi;
        phi[0]                  = 1.;
        const Tensor<1, dim> dx = (geometry.centroid[c] - x_p) * inv_L;
        for (unsigned int d = 0; d < dim; ++d)
          phi[1 + d] = dx[d];
        return phi;
      };
      double M[n][n] = {};
      for (const unsigned int c : patch)
        {
          const auto   phi = basis(c);
          const double v   = geometry.volume[c] / V;
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              M[i][j] += v * phi[i] * phi[j];
        }
      // Cholesky M = R^T R, then R^T y = e_0, R z = y.
      double R[n][n] = {};
      for (unsigned int i = 0; i < n; ++i)
        {
          double d = M[i][i];
          for (unsigned int k = 0; k < i; ++k)
            d -= R[k][i] * R[k][i];
          if (!(d > singular_pivot_ratio * M[i][i]))
            return false;
          R[i][i] = std::sqrt(d);
          for (unsigned int j = i + 1; j < n; ++j)
            {
              double s = M[i][j];
              for (unsigned int k = 0; k < i; ++k)
                s -= R[k][i] * R[k][j];
              R[i][j] = s / R[i][i];
            }
        }
      double y[n], z[n];
      for (unsigned int i = 0; i < n; ++i)
        {
          double s = (i == 0) ? 1. : 0.;
          for (unsigned int k = 0; k < i; ++k)
            s -= R[k][i] * y[k];
          y[i] = s / R[i][i];
        }
      for (unsigned int i = n; i-- > 0;)
        {
          double s = y[i];
          for (unsigned int k = i + 1; k < n; ++k)
            s -= R[i][k] * z[k];
          z[i] = s / R[i][i];
        }
      weights.resize(patch.size());
      for (unsigned int k = 0; k < patch.size(); ++k)
        {
          const auto phi = basis(patch[k]);
          double     w   = 0.;
          for (unsigned int i = 0; i < n; ++i)
            w += z[i] * phi[i];
          weights[k] = geometry.volume[patch[k]] / V * w;
        }
      return true;
    }

    /// The elements around the nodes of the elements of `patch` (sorted).
    template <int dim>
    std::vector<unsigned int>
      enlarge(const std::vector<unsigned int> &patch,
              const PatchGeometry<dim>        &geometry,
              const FESpace<dim>              &space)
    {
      std::vector<unsigned int> larger;
      for (const unsigned int c : patch)
        for (const unsigned int q : space.cell_particles[c])
          larger.insert(larger.end(),
                        geometry.cells.begin() + geometry.offset[q],
                        geometry.cells.begin() + geometry.offset[q + 1]);
      std::sort(larger.begin(), larger.end());
      larger.erase(std::unique(larger.begin(), larger.end()), larger.end());
      return larger;
    }

    template <int dim>
    TransferStatistics
      patch_recovery(const StepResult<dim> &result,
                     const FESpace<dim>    &space,
                     ParticleCloud<dim>    &cloud)
    {
      using P                    = Packing<dim>;
      const unsigned int n_cells = space.cell_particles.size();
      PackedRows         increments(n_cells, P::n_per);
      for (unsigned int c = 0; c < n_cells; ++c)
        if (result.cell_owned[c])
          P::pack(result, c, increments[c]);

      const PatchGeometry<dim> geometry(cloud, space);
      TransferStatistics       statistics;
      PackedRows               sums(cloud.size(), P::n_per);
      std::vector<double>      weights;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          const std::vector<unsigned int> around(geometry.cells.begin() +
                                                   geometry.offset[p],
                                                 geometry.cells.begin() +
                                                   geometry.offset[p + 1]);
          if (around.empty())
            continue; // not in the mesh: no increment
          double V = 0.;
          for (const unsigned int c : around)
            V += geometry.volume[c];

          // Smallest acceptable patch: the elements around p, enlarged by
          // rings of elements around the patch's nodes.
          std::vector<unsigned int> patch    = around;
          bool                      found    = false;
          double                    lebesgue = 1.;
          for (unsigned int ring = 0; ring <= max_patch_enlargements; ++ring)
            {
              if (ring > 0)
                patch = enlarge(patch, geometry, space);
              if (patch.size() >= min_patch_elements<dim> &&
                  fit_weights(cloud.position[p], patch, geometry, weights))
                {
                  lebesgue = 0.;
                  for (const double w : weights)
                    lebesgue += std::abs(w);
                  if (lebesgue <= max_lebesgue_constant)
                    {
                      found = true;
                      statistics.n_enlarged += (ring > 0);
                      break;
                    }
                }
            }
          if (!found)
            {
              ++statistics.n_fallback;
              patch = around;
              weights.resize(around.size());
              for (unsigned int k = 0; k < around.size(); ++k)
                weights[k] = geometry.volume[around[k]] / V;
              lebesgue = 1.;
            }
          statistics.max_lebesgue_constant =
            std::max(statistics.max_lebesgue_constant, lebesgue);

          double *s = sums[p];
          for (unsigned int k = 0; k < patch.size(); ++k)
            if (result.cell_owned[patch[k]])
              {
                const double *d = increments[patch[k]];
                for (unsigned int i = 0; i < P::n_smooth; ++i)
                  s[i] += weights[k] * d[i];
              }
          // Internal variables: volume average (convex, see the header).
          for (const unsigned int c : around)
            if (result.cell_owned[c])
              {
                const double *d = increments[c];
                const double  v = geometry.volume[c] / V;
                for (unsigned int i = P::n_smooth; i < P::n_per; ++i)
                  s[i] += v * d[i];
              }
        }
      // The weights are the same on every rank; each rank has added its
      // owned elements' share of every particle's fit.
      sums.sum_over_ranks(space.comm);
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (geometry.offset[p + 1] > geometry.offset[p])
          P::add(sums[p], p, cloud);
      return statistics;
    }

    template <int dim>
    TransferStatistics
      volume_average(const StepResult<dim> &result,
                     const FESpace<dim>    &space,
                     ParticleCloud<dim>    &cloud)
    {
      // Packed per particle: weight, then the increments of Packing.
      using P                      = Packing<dim>;
      constexpr unsigned int n_per = 1 + P::n_per;
      PackedRows             sums(cloud.size(), n_per);
      double                 d[P::n_per];
      for (unsigned int c = 0; c < space.cell_particles.size(); ++c)
        {
          if (!result.cell_owned[c])
            continue;
          const double V = result.cell_volume[c];
          P::pack(result, c, d);
          for (const unsigned int p : space.cell_particles[c])
            {
              double *s = sums[p];
              s[0] += V;
              for (unsigned int i = 0; i < P::n_per; ++i)
                s[1 + i] += V * d[i];
            }
        }
      sums.sum_over_ranks(space.comm);
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          double *s = sums[p];
          if (!(s[0] > 0.))
            continue;
          const double inv = 1. / s[0];
          for (unsigned int i = 0; i < P::n_per; ++i)
            s[1 + i] *= inv;
          P::add(s + 1, p, cloud);
        }
      return TransferStatistics();
    }
  } // namespace

  template <int dim>
  void
    ElementDamageMemory<dim>::record(const StepResult<dim>    &result,
                                     const FESpace<dim>       &space,
                                     const ParticleCloud<dim> &cloud)
  {
    ElementDamageMemory<dim> mine;
    for (unsigned int c = 0; c < space.cell_particles.size(); ++c)
      {
        const auto &internal = result.new_states[c].internal;
        if (result.cell_owned[c] &&
            (internal[InternalVariable::damage_history] > 0. ||
             internal[InternalVariable::damage] > 0.))
          mine.values[key(cloud, space.cell_particles[c])] = {
            {internal[InternalVariable::damage_history],
             internal[InternalVariable::damage]}};
      }
    std::vector<double> all;
    for (const auto &part :
         Utilities::MPI::all_gather(space.comm, mine.flatten()))
      all.insert(all.end(), part.begin(), part.end());
    unflatten(all);
  }

  template <int dim>
  typename ElementDamageMemory<dim>::Key
    ElementDamageMemory<dim>::key(
      const ParticleCloud<dim>                &cloud,
      const std::array<unsigned int, dim + 1> &nodes)
  {
    Key k;
    for (unsigned int i = 0; i <= dim; ++i)
      k[i] = cloud.id[nodes[i]];
    std::sort(k.begin(), k.end());
    return k;
  }

  template <int dim>
  std::vector<double>
    ElementDamageMemory<dim>::flatten() const
  {
    std::vector<double> rows;
    rows.reserve(values.size() * row_length);
    for (const auto &[key, v] : values)
      {
        for (const auto id : key)
          rows.push_back(static_cast<double>(id));
        rows.push_back(v[0]);
        rows.push_back(v[1]);
      }
    return rows;
  }

  template <int dim>
  void
    ElementDamageMemory<dim>::unflatten(const std::vector<double> &rows)
  {
    values.clear();
    for (std::size_t r = 0; r + row_length <= rows.size(); r += row_length)
      {
        Key key;
        for (unsigned int k = 0; k <= dim; ++k)
          key[k] = static_cast<std::uint64_t>(rows[r + k]);
        values[key] = {{rows[r + dim + 1], rows[r + dim + 2]}};
      }
  }

  template struct ElementDamageMemory<2>;
  template struct ElementDamageMemory<3>;

  namespace
  {
    /// Damage history and damage of a particle: the largest of its own and
    /// of the elements around it (they never decrease).
    template <int dim>
    void
      max_to_particles(const StepResult<dim> &result,
                       const FESpace<dim>    &space,
                       ParticleCloud<dim>    &cloud)
    {
      constexpr std::array<unsigned int, 2> slots = {
        {InternalVariable::damage_history, InternalVariable::damage}};
      std::vector<double> largest(2 * std::size_t(cloud.size()), 0.);
      for (unsigned int c = 0; c < space.cell_particles.size(); ++c)
        if (result.cell_owned[c])
          for (const unsigned int p : space.cell_particles[c])
            for (unsigned int k = 0; k < 2; ++k)
              largest[2 * std::size_t(p) + k] =
                std::max(largest[2 * std::size_t(p) + k],
                         result.new_states[c].internal[slots[k]]);
      Utilities::MPI::max(largest, space.comm, largest);
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          for (unsigned int k = 0; k < 2; ++k)
            {
              double &v = cloud.internal[p][slots[k]];
              v         = std::max(v, largest[2 * std::size_t(p) + k]);
            }
          double &d = cloud.internal[p][InternalVariable::damage];
          d         = std::min(d, 1.);
        }
    }
  } // namespace

  template <int dim>
  TransferStatistics
    integration_points_to_particles(const StepResult<dim> &result,
                                    const FESpace<dim>    &space,
                                    ParticleCloud<dim>    &cloud,
                                    const StressTransfer   rule)
  {
    const TransferStatistics statistics =
      (rule == StressTransfer::patch_recovery) ?
        patch_recovery(result, space, cloud) :
        volume_average(result, space, cloud);
    max_to_particles(result, space, cloud);
    return statistics;
  }

  template std::vector<MaterialPointState<2>>
    particles_to_integration_points(const ParticleCloud<2> &,
                                    const FESpace<2> &,
                                    const bool,
                                    const ElementDamageMemory<2> *,
                                    const double);
  template std::vector<MaterialPointState<3>>
    particles_to_integration_points(const ParticleCloud<3> &,
                                    const FESpace<3> &,
                                    const bool,
                                    const ElementDamageMemory<3> *,
                                    const double);
  template TransferStatistics
    integration_points_to_particles(const StepResult<2> &,
                                    const FESpace<2> &,
                                    ParticleCloud<2> &,
                                    const StressTransfer);
  template TransferStatistics
    integration_points_to_particles(const StepResult<3> &,
                                    const FESpace<3> &,
                                    ParticleCloud<3> &,
                                    const StressTransfer);
} // namespace pfem
