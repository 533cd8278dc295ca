// §2.2 damage rules of the particle <-> integration point transfer
// (source/transfer/transfer.cc):
//
//  - particles_to_integration_points: a NEW element (not in the
//    ElementDamageMemory) takes the damage history kappa and the damage d
//    from its particles only when all of them carry damage, and then the
//    smallest of theirs (the minimum over its nodes: one sound node makes a
//    sound element, the paper's rule); an element listed in the memory (the
//    same particle ids as an element of the last mesh) keeps its stored
//    kappa and d;
//  - integration_points_to_particles: a particle keeps the largest of its
//    own kappa, d and those of the elements around it (both only grow);
//    d never exceeds 1.
//
// The rules are min / max / copies of doubles: every comparison below is
// exact (EXPECT_EQ on doubles), whatever the transfer rule of the other
// fields.
//
// The clouds are the generator lattices with their generator connectivity
// (initial_topology, no Delaunay), so which particles an element has is
// known; the FE space is built from it as the simulator does.
#include <pfem/system/fe_space.h>
#include <pfem/transfer/transfer.h>

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include "test_mpi_environment.h"

#include "test_meshing_common.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>

using namespace pfem;
using namespace pfem::test;

namespace
{
  constexpr unsigned int kappa_slot = InternalVariable::damage_history;
  constexpr unsigned int d_slot     = InternalVariable::damage;

  /// A generator lattice as particles, meshed with its own connectivity,
  /// and the FE space of that mesh.
  template <int dim>
  struct Lattice
  {
    ParticleCloud<dim> cloud;
    MeshTopology<dim>  topology;
    FESpace<dim>       space{MPI_COMM_WORLD};

    explicit Lattice(const InitialMesh<dim> &mesh)
    {
      AlphaShapeMesher<dim> mesher;
      Cells<dim>            cells;
      add_body(mesh, 0, cloud, cells);
      topology = initial_topology(mesher, cloud, cells);
      space.reinit(cloud, topology);
    }

    unsigned int
      n_cells() const
    {
      return space.cell_particles.size();
    }

    /// The memory key of cell c: its particles' ids, sorted.
    typename ElementDamageMemory<dim>::Key
      key(const unsigned int c) const
    {
      typename ElementDamageMemory<dim>::Key k;
      for (unsigned int i = 0; i <= dim; ++i)
        k[i] = cloud.id[space.cell_particles[c][i]];
      std::sort(k.begin(), k.end());
      return k;
    }

    /// A StepResult as the mechanics makes it (serial: every cell owned),
    /// old states from the particles, new = old.
    StepResult<dim>
      step(const ElementDamageMemory<dim> *memory = nullptr) const
    {
      StepResult<dim> r;
      r.converged = true;
      r.old_states =
        particles_to_integration_points(cloud, space, false, memory);
      r.new_states = r.old_states;
      r.strain_increment.resize(n_cells());
      r.cell_owned.assign(n_cells(), true);
      r.cell_volume.assign(n_cells(), 0.);
      for (unsigned int c = 0; c < n_cells(); ++c)
        r.cell_volume[c] = std::abs(simplex::signed_volume<dim>(
          vertices(cloud, space.cell_particles[c])));
      return r;
    }
  };

  InitialMesh<2>
    rectangle()
  {
    // 11 x 6 particles, 100 triangles
    return generators::rectangle({0, 0}, {1, 0.5}, 0.1);
  }

  InitialMesh<3>
    box()
  {
    // 4 x 3 x 3 particles, 72 tetrahedra
    return generators::box({0, 0, 0}, {0.3, 0.2, 0.2}, 0.1);
  }

  /// Distinct, irregular damage values in (0.05, 0.95) and histories
  /// kappa in (1e-4, 2e-3) (not ordered like d, so that the two minima are
  /// taken separately), one per particle.
  template <int dim>
  void
    damage_every_particle(ParticleCloud<dim> &cloud)
  {
    for (unsigned int p = 0; p < cloud.size(); ++p)
      {
        const double a                = 0.5 + 0.5 * std::sin(12.9898 * p + 1.);
        const double b                = 0.5 + 0.5 * std::cos(78.233 * p + 2.);
        cloud.internal[p][d_slot]     = 0.05 + 0.9 * a;
        cloud.internal[p][kappa_slot] = 1e-4 + 1.9e-3 * b;
      }
  }

  // ---- particles -> integration points ----

  /// Every element whose particles all carry damage gets the smallest of
  /// their kappa and the smallest of their d; the elements holding the one
  /// sound particle (d = 0 and kappa = 0, as the laws store a sound point)
  /// get 0 and 0 although their other particles are damaged.
  template <int dim>
  void
    check_minimum_rule(const InitialMesh<dim> &mesh)
  {
    Lattice<dim> lattice(mesh);
    auto        &cloud = lattice.cloud;
    damage_every_particle(cloud);
    // the sound particle: an interior one (in the most elements)
    std::vector<unsigned int> n_cells_of(cloud.size(), 0);
    for (const auto &c : lattice.space.cell_particles)
      for (const unsigned int p : c)
        ++n_cells_of[p];
    const unsigned int sound =
      std::max_element(n_cells_of.begin(), n_cells_of.end()) -
      n_cells_of.begin();
    cloud.internal[sound][d_slot]     = 0.;
    cloud.internal[sound][kappa_slot] = 0.;

    const auto states =
      particles_to_integration_points(cloud, lattice.space, false);
    ASSERT_EQ(states.size(), lattice.n_cells());
    unsigned int n_sound = 0, n_damaged = 0;
    for (unsigned int c = 0; c < lattice.n_cells(); ++c)
      {
        const auto &nodes   = lattice.space.cell_particles[c];
        double      least_d = 1e300, least_kappa = 1e300;
        for (const unsigned int p : nodes)
          {
            least_d     = std::min(least_d, cloud.internal[p][d_slot]);
            least_kappa = std::min(least_kappa, cloud.internal[p][kappa_slot]);
          }
        const bool has_sound =
          std::find(nodes.begin(), nodes.end(), sound) != nodes.end();
        if (has_sound)
          {
            ++n_sound;
            EXPECT_EQ(states[c].internal[d_slot], 0.) << "cell " << c;
            EXPECT_EQ(states[c].internal[kappa_slot], 0.) << "cell " << c;
          }
        else
          {
            ++n_damaged;
            EXPECT_GT(states[c].internal[d_slot], 0.);
            EXPECT_EQ(states[c].internal[d_slot], least_d) << "cell " << c;
            EXPECT_EQ(states[c].internal[kappa_slot], least_kappa)
              << "cell " << c;
          }
        // the other internal variables are the mean of the nodes
        double mean = 0.;
        for (const unsigned int p : nodes)
          mean += cloud.internal[p][InternalVariable::equivalent_strain];
        EXPECT_NEAR(states[c].internal[InternalVariable::equivalent_strain],
                    mean / (dim + 1),
                    1e-15);
      }
    // an interior lattice particle is in 6 triangles / 24 tetrahedra of
    // the generator meshes
    EXPECT_EQ(n_sound, dim == 2 ? 6u : 24u);
    EXPECT_GT(n_damaged, n_sound);
    std::cout << dim << "D: " << lattice.n_cells() << " elements, " << n_sound
              << " around the sound particle " << sound << std::endl;
  }

  /// Elements listed in the memory keep their stored (kappa, d), also where
  /// the minimum rule would give something else (a sound node: 0; damaged
  /// nodes: their minimum); the other elements follow the minimum rule; a
  /// key that matches no element changes nothing.
  template <int dim>
  void
    check_memory_keeps_values(const InitialMesh<dim> &mesh)
  {
    Lattice<dim> lattice(mesh);
    auto        &cloud = lattice.cloud;
    damage_every_particle(cloud);
    const unsigned int sound          = lattice.space.cell_particles[0][0];
    cloud.internal[sound][d_slot]     = 0.;
    cloud.internal[sound][kappa_slot] = 0.;

    // Remember every third element (values unlike anything the particles
    // carry), and cell 0, which holds the sound particle.
    ElementDamageMemory<dim> memory;
    std::set<unsigned int>   remembered;
    for (unsigned int c = 0; c < lattice.n_cells(); c += 3)
      {
        remembered.insert(c);
        memory.values[lattice.key(c)] = {{3e-3 + 1e-6 * c, 0.001 * c + 0.01}};
      }
    // a stale entry: ids of no element of this mesh
    typename ElementDamageMemory<dim>::Key stale;
    for (unsigned int k = 0; k <= dim; ++k)
      stale[k] = 100000 + k;
    memory.values[stale] = {{1., 0.5}};

    const auto with =
      particles_to_integration_points(cloud, lattice.space, false, &memory);
    const auto without =
      particles_to_integration_points(cloud, lattice.space, false);
    for (unsigned int c = 0; c < lattice.n_cells(); ++c)
      if (remembered.count(c) != 0)
        {
          const auto &v = memory.values.at(lattice.key(c));
          EXPECT_EQ(with[c].internal[kappa_slot], v[0]) << "cell " << c;
          EXPECT_EQ(with[c].internal[d_slot], v[1]) << "cell " << c;
        }
      else
        {
          EXPECT_EQ(with[c].internal[kappa_slot],
                    without[c].internal[kappa_slot])
            << "cell " << c;
          EXPECT_EQ(with[c].internal[d_slot], without[c].internal[d_slot])
            << "cell " << c;
        }
    // cell 0 holds the sound particle: 0 by the minimum rule, its stored
    // value with the memory
    EXPECT_EQ(without[0].internal[d_slot], 0.);
    EXPECT_EQ(with[0].internal[d_slot], 0.01);
    EXPECT_EQ(with[0].internal[kappa_slot], 3e-3);
  }

  /// ElementDamageMemory::record keeps exactly the damaged elements of a
  /// step, by their particle ids, and the next particles_to_integration_
  /// points on the same mesh hands each of them its own values back, even
  /// when its particles carry other damage.
  template <int dim>
  void
    check_record_round_trip(const InitialMesh<dim> &mesh)
  {
    Lattice<dim>    lattice(mesh);
    StepResult<dim> result    = lattice.step();
    unsigned int    n_damaged = 0;
    for (unsigned int c = 0; c < lattice.n_cells(); ++c)
      if (c % 4 == 1)
        {
          result.new_states[c].internal[kappa_slot] = 2e-4 + 1e-6 * c;
          result.new_states[c].internal[d_slot]     = 0.003 * c;
          ++n_damaged;
        }
    ElementDamageMemory<dim> memory;
    memory.record(result, lattice.space, lattice.cloud);
    ASSERT_EQ(memory.values.size(), n_damaged);

    // the particles carry something else (here: all fully damaged)
    for (auto &q : lattice.cloud.internal)
      {
        q[kappa_slot] = 1.;
        q[d_slot]     = 1.;
      }
    const auto states = particles_to_integration_points(lattice.cloud,
                                                        lattice.space,
                                                        false,
                                                        &memory);
    for (unsigned int c = 0; c < lattice.n_cells(); ++c)
      if (c % 4 == 1)
        {
          EXPECT_EQ(states[c].internal[kappa_slot], 2e-4 + 1e-6 * c);
          EXPECT_EQ(states[c].internal[d_slot], 0.003 * c);
        }
      else
        {
          // not damaged at the last step: not remembered, a new element
          EXPECT_EQ(states[c].internal[kappa_slot], 1.);
          EXPECT_EQ(states[c].internal[d_slot], 1.);
        }

    // flatten / unflatten (the checkpoint) is the identity
    ElementDamageMemory<dim> copy;
    copy.unflatten(memory.flatten());
    EXPECT_EQ(copy.values, memory.values);
  }

  // ---- integration points -> particles ----

  /// After the step: kappa_p = max(kappa_p, max over the elements around p),
  /// d_p = min(1, max(d_p, max over the elements around p)), whatever the
  /// increments of the other fields and the rule that transfers them.
  template <int dim>
  void
    check_maximum_rule(const InitialMesh<dim> &mesh, const StressTransfer rule)
  {
    Lattice<dim> lattice(mesh);
    auto        &cloud = lattice.cloud;
    damage_every_particle(cloud);
    // some particles sound
    for (unsigned int p = 0; p < cloud.size(); p += 5)
      cloud.internal[p] = {};
    const auto before = cloud.internal;

    StepResult<dim> result = lattice.step();
    // New element values: below the particles' for some elements (the
    // particles must not decrease), above for others, above 1 for a few
    // (a particle's d must stop at 1; kappa is not bounded), and stress
    // increments so that the other fields do move.
    for (unsigned int c = 0; c < lattice.n_cells(); ++c)
      {
        auto        &s = result.new_states[c];
        const double w = 0.5 + 0.5 * std::sin(3.7 * c + 0.3);
        s.internal[d_slot] =
          (c % 7 == 3) ? 1.25 : (c % 3 == 0 ? 0.5 * w : 0.3 + 0.69 * w);
        s.internal[kappa_slot] = (c % 7 == 3) ? 0.05 : 2e-3 * w;
        s.internal[InternalVariable::equivalent_strain] = 1e-4 * w;
        for (unsigned int i = 0; i < dim; ++i)
          s.stress[i][i] += 1e5 * (1. + w);
        result.strain_increment[c][0][0] = 1e-5 * w;
      }

    std::vector<double> largest_d(cloud.size(), 0.),
      largest_kappa(cloud.size(), 0.);
    for (unsigned int c = 0; c < lattice.n_cells(); ++c)
      for (const unsigned int p : lattice.space.cell_particles[c])
        {
          largest_d[p] =
            std::max(largest_d[p], result.new_states[c].internal[d_slot]);
          largest_kappa[p] =
            std::max(largest_kappa[p],
                     result.new_states[c].internal[kappa_slot]);
        }

    integration_points_to_particles(result, lattice.space, cloud, rule);

    unsigned int n_kept = 0, n_raised = 0, n_capped = 0;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      {
        const double d     = cloud.internal[p][d_slot];
        const double kappa = cloud.internal[p][kappa_slot];
        EXPECT_EQ(d, std::min(1., std::max(before[p][d_slot], largest_d[p])))
          << "particle " << p;
        EXPECT_EQ(kappa, std::max(before[p][kappa_slot], largest_kappa[p]))
          << "particle " << p;
        EXPECT_GE(d, before[p][d_slot]);
        EXPECT_GE(kappa, before[p][kappa_slot]);
        EXPECT_LE(d, 1.);
        n_kept += (before[p][d_slot] >= largest_d[p]);
        n_raised += (before[p][d_slot] < largest_d[p] && largest_d[p] <= 1.);
        n_capped += (largest_d[p] > 1.);
        // the stress did move (the increments are transferred as usual)
        EXPECT_GT(cloud.stress[p][0][0], 0.);
      }
    // every case occurred
    EXPECT_GT(n_kept, 0u);
    EXPECT_GT(n_raised, 0u);
    EXPECT_GT(n_capped, 0u);
    std::cout << dim << "D "
              << (rule == StressTransfer::patch_recovery ? "patch recovery" :
                                                           "volume average")
              << ": " << cloud.size() << " particles, d kept " << n_kept
              << ", raised " << n_raised << ", capped at 1 " << n_capped
              << std::endl;
  }

  /// A crack band one element wide (the elements between two particle
  /// columns of the lattice) with uniform damage: particles -> elements
  /// by the minimum rule gives the band its value back exactly and the
  /// neighbouring elements (one sound node at least) 0: the band does not
  /// widen, however often the cycle is repeated.
  void
    check_band_does_not_widen()
  {
    Lattice<2>        lattice(rectangle());
    auto             &cloud = lattice.cloud;
    const double      x0 = 0.4, x1 = 0.5, tol = 1e-9;
    constexpr double  d_band = 0.7, kappa_band = 1.5e-3;
    std::vector<bool> in_band(lattice.n_cells(), false);
    unsigned int      n_band = 0;
    for (unsigned int c = 0; c < lattice.n_cells(); ++c)
      {
        bool inside = true;
        for (const unsigned int p : lattice.space.cell_particles[c])
          inside = inside && cloud.position[p][0] > x0 - tol &&
                   cloud.position[p][0] < x1 + tol;
        in_band[c] = inside;
        n_band += inside;
      }
    ASSERT_EQ(n_band, 10u); // 5 rows of 2 triangles

    StepResult<2> result = lattice.step();
    for (unsigned int c = 0; c < lattice.n_cells(); ++c)
      if (in_band[c])
        {
          result.new_states[c].internal[d_slot]     = d_band;
          result.new_states[c].internal[kappa_slot] = kappa_band;
        }
    for (unsigned int cycle = 0; cycle < 3; ++cycle)
      {
        integration_points_to_particles(result,
                                        lattice.space,
                                        cloud,
                                        StressTransfer::volume_average);
        result = lattice.step();
        for (unsigned int c = 0; c < lattice.n_cells(); ++c)
          {
            EXPECT_EQ(result.old_states[c].internal[d_slot],
                      in_band[c] ? d_band : 0.)
              << "cycle " << cycle << ", cell " << c;
            EXPECT_EQ(result.old_states[c].internal[kappa_slot],
                      in_band[c] ? kappa_band : 0.)
              << "cycle " << cycle << ", cell " << c;
          }
      }
  }

  /// Deformation gradient = reference positions against the particles' F:
  /// all particles mapped by x = A X and carrying F = A (times a scatter of
  /// 1e-3, so that the mean differs from A), then one particle dragged by
  /// 0.3 of the spacing without its F knowing. Elements away from it take
  /// the exact reference F = A; elements at it, whose reference F now
  /// differs from the mean of their particles' F by about 0.3, take the
  /// mean with a tolerance of 0.05 (as cases/roadheader_3d.prm), and the
  /// reference F with the default 1.
  template <int dim>
  void
    check_reference_tolerance(const InitialMesh<dim> &mesh)
  {
    Lattice<dim>   lattice(mesh);
    auto          &cloud = lattice.cloud;
    Tensor<2, dim> A     = unit_symmetric_tensor<dim>();
    A[0][1]              = 0.2; // a shear of 0.2
    A[1][1]              = 0.9;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      {
        cloud.position[p] = Point<dim>(A * cloud.initial_position[p]);
        cloud.deformation_gradient[p] = A;
        cloud.deformation_gradient[p][0][0] += 1e-3 * (p % 3);
      }
    const auto  &first = lattice.space.cell_particles[0];
    const double h     = cloud.initial_position[first[0]].distance(
      cloud.initial_position[first[1]]);
    const unsigned int dragged = first[0];
    cloud.position[dragged][0] += 0.3 * h;

    for (const double tolerance : {0.05, 1.})
      {
        const auto states = particles_to_integration_points(
          cloud,
          lattice.space,
          true,
          static_cast<const ElementDamageMemory<dim> *>(nullptr),
          tolerance);
        unsigned int at_dragged = 0;
        for (unsigned int c = 0; c < lattice.n_cells(); ++c)
          {
            const auto    &nodes = lattice.space.cell_particles[c];
            Tensor<2, dim> mean;
            for (const unsigned int p : nodes)
              mean += cloud.deformation_gradient[p] / double(dim + 1);
            const bool has =
              std::find(nodes.begin(), nodes.end(), dragged) != nodes.end();
            const Tensor<2, dim> &F = states[c].deformation_gradient;
            if (!has)
              EXPECT_LT((F - A).norm(), 1e-12) << "cell " << c;
            else
              {
                ++at_dragged;
                if (tolerance < 0.3)
                  EXPECT_LT((F - mean).norm(), 1e-12) << "cell " << c;
                else
                  EXPECT_GT((F - A).norm(), 0.05) << "cell " << c;
              }
          }
        EXPECT_GT(at_dragged, 0u);
      }
  }

  /// A new element whose particles' mean F is inverted: dim of its
  /// particles unstrained (F = I), the last turned by 180 degrees and
  /// stretched, F = -diag(4, 1/4) (3D: diag(-4, -1/4, 1), a turn about z),
  /// so that the mean has det < 0 (a chip's particles after it broke off
  /// and turned). In a sound body it keeps that mean (the law refuses
  /// it); with damage on the turned particle it gets R U instead: U the mean of
  /// the particles' stretches, diag(4, 1/4[, 1]) and I, so (dim I + diag(4,
  /// 1/4[, 1])) / (dim + 1), and R the rotation nearest the mean of their
  /// rotations (their sum, I + ... + R_180, has the polar rotation I: R =
  /// I); it is marked rebuilt. Elements without that particle
  /// keep the mean, I, and are not marked. Eigen decompositions of
  /// diagonal tensors: exact to 1e-12.
  template <int dim>
  void
    check_inverted_mean(const InitialMesh<dim> &mesh)
  {
    Lattice<dim>       lattice(mesh);
    auto              &cloud           = lattice.cloud;
    const auto        &first           = lattice.space.cell_particles[0];
    const unsigned int turned          = first[dim];
    Tensor<2, dim>     F               = unit_symmetric_tensor<dim>();
    F[0][0]                            = -4.;
    F[1][1]                            = -0.25;
    cloud.deformation_gradient[turned] = F;
    // a sound body: the mean stays (inverted), for the law to refuse
    {
      const auto sound = particles_to_integration_points(cloud, lattice.space);
      EXPECT_FALSE(sound[0].rebuilt_deformation);
      EXPECT_LT(determinant(sound[0].deformation_gradient), 0.);
    }
    // broken rock: the turned particle carries damage
    cloud.internal[turned][InternalVariable::damage] = 0.5;
    const auto states = particles_to_integration_points(cloud, lattice.space);
    Tensor<2, dim> expected = unit_symmetric_tensor<dim>();
    expected[0][0]          = (dim + 4.) / (dim + 1.);
    expected[1][1]          = (dim + 0.25) / (dim + 1.);
    EXPECT_TRUE(states[0].rebuilt_deformation);
    EXPECT_LT((states[0].deformation_gradient - expected).norm(), 1e-12)
      << states[0].deformation_gradient;
    EXPECT_GT(determinant(states[0].deformation_gradient), 0.);
    for (unsigned int c = 0; c < lattice.n_cells(); ++c)
      {
        const auto &nodes = lattice.space.cell_particles[c];
        if (std::find(nodes.begin(), nodes.end(), turned) != nodes.end())
          {
            EXPECT_GT(determinant(states[c].deformation_gradient), 0.)
              << "cell " << c;
            continue;
          }
        EXPECT_FALSE(states[c].rebuilt_deformation) << "cell " << c;
        EXPECT_EQ((states[c].deformation_gradient -
                   Tensor<2, dim>(unit_symmetric_tensor<dim>()))
                    .norm(),
                  0.)
          << "cell " << c;
      }
  }
} // namespace

TEST(TransferReference, DraggedParticleKeepsTheInterpolatedF2D)
{
  check_reference_tolerance<2>(rectangle());
}

TEST(TransferReference, DraggedParticleKeepsTheInterpolatedF3D)
{
  check_reference_tolerance<3>(box());
}

TEST(TransferDamage, OneSoundParticleMakesTheElementSound2D)
{
  check_minimum_rule<2>(rectangle());
}

TEST(TransferDamage, OneSoundParticleMakesTheElementSound3D)
{
  check_minimum_rule<3>(box());
}

TEST(TransferDamage, ElementInMemoryKeepsItsDamage2D)
{
  check_memory_keeps_values<2>(rectangle());
}

TEST(TransferDamage, ElementInMemoryKeepsItsDamage3D)
{
  check_memory_keeps_values<3>(box());
}

TEST(TransferDamage, RecordedElementsGetTheirValuesBack2D)
{
  check_record_round_trip<2>(rectangle());
}

TEST(TransferDamage, RecordedElementsGetTheirValuesBack3D)
{
  check_record_round_trip<3>(box());
}

TEST(TransferDamage, ParticleTakesLargestDamageVolumeAverage2D)
{
  check_maximum_rule<2>(rectangle(), StressTransfer::volume_average);
}

TEST(TransferDamage, ParticleTakesLargestDamagePatchRecovery2D)
{
  check_maximum_rule<2>(rectangle(), StressTransfer::patch_recovery);
}

TEST(TransferDamage, ParticleTakesLargestDamagePatchRecovery3D)
{
  check_maximum_rule<3>(box(), StressTransfer::patch_recovery);
}

TEST(TransferDamage, CrackBandOneElementWideDoesNotWiden2D)
{
  check_band_does_not_widen();
}

TEST(TransferDeformation, InvertedMeanIsRebuiltFromStretchesAndRotations2D)
{
  check_inverted_mean<2>(rectangle());
}

TEST(TransferDeformation, InvertedMeanIsRebuiltFromStretchesAndRotations3D)
{
  check_inverted_mean<3>(box());
}
