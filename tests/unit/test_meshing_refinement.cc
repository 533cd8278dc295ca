// Box 4 step 4: particle insertion (exact for linear fields) and release
// (lumped mass and momentum handed to the neighbours).
#include "test_meshing_common.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace pfem;
using namespace pfem::test;

namespace
{
  template <int dim>
  Tensor<1, dim>
    linear_velocity(const Point<dim> &x)
  {
    Tensor<1, dim> v;
    for (unsigned int d = 0; d < dim; ++d)
      {
        v[d] = 0.3 - 0.2 * d;
        for (unsigned int e = 0; e < dim; ++e)
          v[d] += (1. + d + 2. * e) * x[e];
      }
    return v;
  }

  /// Lattice particles with h from Eq. (1), then positions scaled along x.
  template <int dim>
  MeshTopology<dim>
    scaled_lattice(ParticleCloud<dim> &cloud, const double scale_x)
  {
    AlphaShapeMesher<dim> mesher;
    Cells<dim>            cells;
    if constexpr (dim == 2)
      add_body(generators::rectangle({0, 0}, {1, 0.5}, 0.1), 0, cloud, cells);
    else
      add_body(generators::box({0, 0, 0}, {0.6, 0.4, 0.4}, 0.1),
               0,
               cloud,
               cells);
    initial_topology(mesher, cloud, cells);
    for (auto &x : cloud.position)
      x[0] *= scale_x;
    return mesher.from_cells(cloud, cells);
  }

  template <int dim>
  void
    insertion_is_exact_for_linear_fields()
  {
    ParticleCloud<dim>      cloud;
    const MeshTopology<dim> topology = scaled_lattice(cloud, 2.5);
    for (unsigned int i = 0; i < cloud.size(); ++i)
      cloud.velocity[i] = linear_velocity(cloud.position[i]);
    const unsigned int            n0 = cloud.size();
    const ParticleRefinement<dim> refinement;
    const RefinementStatistics    s = refinement.refine(cloud, topology);
    std::cout << dim << "D stretched x2.5: inserted " << s.inserted
              << ", released " << s.released << std::endl;
    // Stretched by 2.5, every element's longest edge is >= 2.5 h > 2 h_e.
    EXPECT_EQ(s.inserted, topology.cells.size());
    EXPECT_EQ(s.released, 0u);
    ASSERT_EQ(cloud.size(), n0 + s.inserted);
    EXPECT_TRUE(cloud.is_consistent());
    for (unsigned int i = n0; i < cloud.size(); ++i)
      {
        // Barycentric weights 1/(dim+1): exact for linear fields up to
        // round-off of a (dim+1)-term sum of O(1) values.
        const Tensor<1, dim> exact = linear_velocity(cloud.position[i]);
        EXPECT_NEAR((cloud.velocity[i] - exact).norm(), 0., 1e-14);
        EXPECT_TRUE(cloud.has_flag(i, ParticleFlags::inserted));
        EXPECT_GT(cloud.alpha_size[i], 0.);
      }
    // The undistorted lattice triggers nothing.
    ParticleCloud<dim>      plain;
    const MeshTopology<dim> t0 = scaled_lattice(plain, 1.);
    const auto              s0 = refinement.refine(plain, t0);
    EXPECT_EQ(s0.inserted + s0.released, 0u);
  }

  template <int dim>
  Tensor<1, dim>
    momentum(const ParticleCloud<dim> &cloud, double &mass)
  {
    Tensor<1, dim> p;
    mass = 0;
    for (unsigned int i = 0; i < cloud.size(); ++i)
      {
        const double m = std::pow(cloud.alpha_size[i], dim);
        p += m * cloud.velocity[i];
        mass += m;
      }
    return p;
  }

  template <int dim>
  void
    release_conserves_mass_and_momentum()
  {
    ParticleCloud<dim>      cloud;
    const MeshTopology<dim> topology = scaled_lattice(cloud, 0.2);
    std::mt19937            generator(3);
    std::uniform_real_distribution<double> uniform(-1., 1.);
    for (auto &v : cloud.velocity)
      for (unsigned int d = 0; d < dim; ++d)
        v[d] = uniform(generator);
    // Prescribed particles are never released.
    for (unsigned int i = 0; i < cloud.size(); ++i)
      if (cloud.position[i][1] == 0)
        cloud.set_flag(i, ParticleFlags::prescribed, true);
    std::vector<std::uint64_t> prescribed_ids;
    for (unsigned int i = 0; i < cloud.size(); ++i)
      if (cloud.has_flag(i, ParticleFlags::prescribed))
        prescribed_ids.push_back(cloud.id[i]);

    double               m0, m1;
    const Tensor<1, dim> p0    = momentum(cloud, m0);
    double               scale = 0;
    for (unsigned int i = 0; i < cloud.size(); ++i)
      scale += std::pow(cloud.alpha_size[i], dim) * cloud.velocity[i].norm();

    const unsigned int         n0 = cloud.size();
    const RefinementStatistics s =
      ParticleRefinement<dim>().refine(cloud, topology);
    std::cout << dim << "D compressed x0.2: " << n0 << " particles, released "
              << s.released << ", inserted " << s.inserted << std::endl;
    const Tensor<1, dim> p1 = momentum(cloud, m1);
    EXPECT_EQ(cloud.size(), n0 - s.released + s.inserted);
    EXPECT_EQ(s.inserted, 0u);
    // Neighbours along x are 0.2 h apart (< 0.25 h): many releases, and
    // since a releasing particle locks its neighbours, at most one per
    // neighbourhood: fewer than half of them.
    EXPECT_GT(s.released, n0 / 20);
    EXPECT_LT(s.released, n0 / 2);
    // sum m and sum m v (m = h^dim) change only by round-off: a few flops
    // per particle, relative to sum |m v|.
    EXPECT_NEAR(m1 / m0, 1., 1e-13);
    EXPECT_NEAR((p1 - p0).norm() / scale, 0., 1e-13);
    for (const auto id : prescribed_ids)
      EXPECT_NE(std::find(cloud.id.begin(), cloud.id.end(), id),
                cloud.id.end());
  }
} // namespace

TEST(MeshingRefinement, InsertionIsExactForLinearFields2D)
{
  insertion_is_exact_for_linear_fields<2>();
}

TEST(MeshingRefinement, InsertionIsExactForLinearFields3D)
{
  insertion_is_exact_for_linear_fields<3>();
}

TEST(MeshingRefinement, ReleaseConservesMassAndMomentum2D)
{
  release_conserves_mass_and_momentum<2>();
}

TEST(MeshingRefinement, ReleaseConservesMassAndMomentum3D)
{
  release_conserves_mass_and_momentum<3>();
}

TEST(MeshingRefinement, ReleaseKeepsAUniformVelocity)
{
  ParticleCloud<2>      cloud;
  const MeshTopology<2> topology = scaled_lattice(cloud, 0.2);
  for (auto &v : cloud.velocity)
    v = Tensor<1, 2>({1.5, -0.5});
  const auto s = ParticleRefinement<2>().refine(cloud, topology);
  EXPECT_GT(s.released, 0u);
  for (const auto &v : cloud.velocity)
    EXPECT_NEAR((v - Tensor<1, 2>({1.5, -0.5})).norm(), 0., 1e-15);
}

TEST(MeshingRefinement, WhichOfAClosePairIsReleased)
{
  // One close pair in a lattice: a particle moved to 0.1 h of its right
  // neighbour. Interior before surface, never a prescribed particle, and
  // exactly one of the pair.
  const double h = 0.1;
  for (const int variant : {0, 1, 2, 3})
    {
      AlphaShapeMesher<2> mesher;
      ParticleCloud<2>    cloud;
      Cells<2>            cells;
      add_body(generators::rectangle({0, 0}, {1, 0.5}, h), 0, cloud, cells);
      initial_topology(mesher, cloud, cells);
      // variant 0, 2, 3: the pair (0.5, 0.2)-(0.6, 0.2), both interior;
      // variant 1: (0.5, 0)-(0.6, 0) on the surface next to (0.5, 0.1).
      unsigned int moved = 0, neighbour = 0, inner = 0;
      const double y = (variant == 1) ? 0. : 0.2;
      for (unsigned int i = 0; i < cloud.size(); ++i)
        {
          if (cloud.position[i].distance(Point<2>(0.5, y)) < 1e-12)
            moved = i;
          if (cloud.position[i].distance(Point<2>(0.6, y)) < 1e-12)
            neighbour = i;
          if (cloud.position[i].distance(Point<2>(0.55, 0.1)) < 1e-12)
            inner = i;
        }
      if (variant == 1)
        {
          // A surface pair with an interior particle brought close instead.
          inner = 0;
          for (unsigned int i = 0; i < cloud.size(); ++i)
            if (cloud.position[i].distance(Point<2>(0.5, 0.1)) < 1e-12)
              inner = i;
          cloud.position[inner] = Point<2>(0.5, 0.01);
        }
      else
        cloud.position[moved] = Point<2>(0.59, y);
      (void)inner;
      if (variant == 2)
        cloud.set_flag(neighbour, ParticleFlags::prescribed, true);
      if (variant == 3)
        {
          cloud.set_flag(neighbour, ParticleFlags::prescribed, true);
          cloud.set_flag(moved, ParticleFlags::prescribed, true);
        }
      const MeshTopology<2> t            = mesher.from_cells(cloud, cells);
      const std::uint64_t   id_moved     = cloud.id[moved];
      const std::uint64_t   id_neighbour = cloud.id[neighbour];
      const std::uint64_t   id_inner     = cloud.id[inner];
      const auto            s       = ParticleRefinement<2>().refine(cloud, t);
      const auto            present = [&](const std::uint64_t id) {
        return std::find(cloud.id.begin(), cloud.id.end(), id) !=
               cloud.id.end();
      };
      if (variant == 0)
        {
          // Both interior: the later-added one of the pair goes.
          EXPECT_EQ(s.released, 1u);
          EXPECT_NE(present(id_moved), present(id_neighbour));
        }
      if (variant == 1)
        {
          // The interior particle 0.01 from the surface particle (0.5, 0)
          // goes, the surface one stays.
          EXPECT_EQ(s.released, 1u);
          EXPECT_FALSE(present(id_inner));
          EXPECT_TRUE(present(id_moved));
        }
      if (variant == 2)
        {
          EXPECT_EQ(s.released, 1u);
          EXPECT_FALSE(present(id_moved));
          EXPECT_TRUE(present(id_neighbour));
        }
      if (variant == 3)
        {
          EXPECT_EQ(s.released, 0u);
        }
      EXPECT_EQ(s.inserted, 0u);
    }
}

TEST(MeshingRefinement, Parameters)
{
  ParameterHandler prm;
  prm.enter_subsection("Meshing");
  ParticleRefinement<3>::table().declare(prm);
  AlphaShapeMesher<3>::table().declare(prm);
  prm.set("Insertion size factor", "3");
  prm.set("Release distance factor", "0.1");
  prm.set("Particle refinement", "false");
  prm.leave_subsection();
  ParticleRefinement<3> r;
  ParticleRefinement<3>::table().parse(prm, "Meshing", r);
  EXPECT_EQ(r.insertion_factor, 3.);
  EXPECT_EQ(r.release_factor, 0.1);
  EXPECT_FALSE(r.enabled);
}
