// The contact element of the continuum constraint method on its own
// (include/pfem/contact/contact.h): its forces against Eq. (11) and
// Eq. (14) worked by hand, its tangent against central finite differences
// of its forces (open, stick, slip; 2D and 3D), and the balance of its
// forces (contact conserves momentum).
#include <pfem/contact/contact.h>
#include <pfem/contact/simplex_distance.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pfem;

namespace
{
  /// A node over the middle of a facet: 2D the edge (0,0)-(1,0), 3D the
  /// triangle (0,0,0)-(1,0,0)-(0,1,0); the node at height g0 above the
  /// point with barycentric coordinates lambda. Side A = the facet.
  template <int dim>
  ContactElement<dim>
    node_over_facet(const double                       g0,
                    const std::array<double, dim + 1> &lambda,
                    const double                       prior_gap,
                    const double                       mu_s,
                    const double                       mu_d)
  {
    ContactElement<dim> e;
    for (unsigned int k = 0; k <= dim; ++k)
      e.nodes[k] = k;
    // nodes 0..dim-1 on side A, node dim on side B
    for (unsigned int k = 0; k < dim; ++k)
      {
        e.on_side_b[k] = false;
        e.share[k]     = -lambda[k];
      }
    e.on_side_b[dim]       = true;
    e.share[dim]           = 1.;
    e.normal               = Tensor<1, dim>();
    e.normal[dim - 1]      = 1.;
    e.gap0                 = g0;
    e.prior_gap            = prior_gap;
    e.area                 = (dim == 2) ? 0.5 : 0.5 / 3.; // facet measure / dim
    e.bulk_modulus         = 2e9;
    e.tangential_stiffness = e.bulk_modulus / prior_gap;
    e.static_friction      = mu_s;
    e.dynamic_friction     = mu_d;
    return e;
  }

  /// Largest |tangent - FD tangent| relative to the largest tangent entry.
  template <int dim>
  double
    tangent_error(const ContactElement<dim>                 &e,
                  const std::array<Tensor<1, dim>, dim + 1> &du)
  {
    const ContactResponse<dim> r   = Contact<dim>::evaluate(e, du, true);
    const double               eps = 1e-9;
    double                     err = 0., scale = 0.;
    for (unsigned int J = 0; J <= dim; ++J)
      for (unsigned int b = 0; b < dim; ++b)
        {
          auto plus = du, minus = du;
          plus[J][b] += eps;
          minus[J][b] -= eps;
          const auto fp = Contact<dim>::evaluate(e, plus, false);
          const auto fm = Contact<dim>::evaluate(e, minus, false);
          for (unsigned int I = 0; I <= dim; ++I)
            for (unsigned int a = 0; a < dim; ++a)
              {
                const double fd =
                  (fp.force[I][a] - fm.force[I][a]) / (2. * eps);
                const double k = r.tangent[I * dim + a][J * dim + b];
                err            = std::max(err, std::abs(k - fd));
                scale          = std::max(scale, std::abs(k));
              }
        }
    return err / scale;
  }
} // namespace

// Eq. (11) with J = gap / prior gap, and Eq. (14): the node over the
// facet gets a sigma n, the facet nodes -lambda_k a sigma n.
TEST(ContactLaw, NormalForceIsEq11TimesTheCarriedArea)
{
  const double g_hat = 0.01, g0 = 0.008;
  auto         e = node_over_facet<2>(g0, {{0.3, 0.7, 0.}}, g_hat, 0., 0.);
  std::array<Tensor<1, 2>, 3> du{};
  du[2][1]           = -0.001; // the node comes 1 mm closer
  const auto   r     = Contact<2>::evaluate(e, du, false);
  const double J     = 0.007 / g_hat;
  const double sigma = 2e9 * std::log(J) / J;
  EXPECT_NEAR(r.jacobian, J, 1e-14);
  EXPECT_NEAR(r.pressure, -sigma, 1e-6 * std::abs(sigma));
  EXPECT_NEAR(r.force[2][1], 0.5 * sigma, 1e-6 * std::abs(sigma));
  EXPECT_NEAR(r.force[0][1], -0.3 * 0.5 * sigma, 1e-6 * std::abs(sigma));
  EXPECT_NEAR(r.force[1][1], -0.7 * 0.5 * sigma, 1e-6 * std::abs(sigma));
  EXPECT_EQ(r.force[2][0], 0.); // frictionless: no tangential force
}

// Eq. (8): beyond the prior gap there is no contact stress at all.
TEST(ContactLaw, OpenBeyondThePriorGap)
{
  auto e = node_over_facet<2>(0.012, {{0.5, 0.5, 0.}}, 0.01, 0.3, 0.2);
  std::array<Tensor<1, 2>, 3> du{};
  du[2][0]     = 0.002;
  const auto r = Contact<2>::evaluate(e, du, true);
  EXPECT_EQ(r.status, ContactStatus::open);
  EXPECT_EQ(r.pressure, 0.);
  for (unsigned int k = 0; k < 3; ++k)
    EXPECT_EQ(r.force[k].norm(), 0.);
}

// Coulomb: a small tangential motion sticks (traction k_T s), a large one
// slips with |t| = mu_d p against the motion.
TEST(ContactLaw, StickThenSlip)
{
  const double g_hat = 0.01;
  auto         e = node_over_facet<2>(0.009, {{0.5, 0.5, 0.}}, g_hat, 0.4, 0.3);
  std::array<Tensor<1, 2>, 3> du{};
  du[2][0]     = 1e-7;
  const auto r = Contact<2>::evaluate(e, du, false);
  EXPECT_EQ(r.status, ContactStatus::stick);
  EXPECT_NEAR(r.traction[0], e.tangential_stiffness * 1e-7, 1e-6);

  du[2][0]      = 1e-3;
  const auto r2 = Contact<2>::evaluate(e, du, false);
  EXPECT_EQ(r2.status, ContactStatus::slip);
  EXPECT_NEAR(r2.traction[0], 0.3 * r2.pressure, 1e-9 * r2.pressure);
  // the internal force on the moving node resists its motion (+x)
  EXPECT_GT(r2.force[2][0], 0.);
}

// Newton needs the exact tangent: central differences (O(eps^2) error) of
// the forces agree to 1e-6 of the largest entry in every state.
TEST(ContactLaw, TangentMatchesFiniteDifferences2D)
{
  auto e = node_over_facet<2>(0.009, {{0.4, 0.6, 0.}}, 0.01, 0.4, 0.3);
  std::array<Tensor<1, 2>, 3> du{};
  du[2][1] = -0.0005;
  du[0][0] = 2e-8; // stick
  EXPECT_LT(tangent_error<2>(e, du), 1e-6);
  du[2][0] = 2e-3; // slip: k_T s = 4e8 Pa > mu_s p = 1.5e8 Pa
  EXPECT_EQ(Contact<2>::evaluate(e, du, false).status, ContactStatus::slip);
  EXPECT_LT(tangent_error<2>(e, du), 1e-6);
  e.was_slipping    = true;
  e.traction_old[0] = -1e5;
  EXPECT_LT(tangent_error<2>(e, du), 1e-6);
}

// With a decay velocity the slip coefficient depends on the slip of the
// step: mu_d + (mu_s - mu_d) exp(-|s| / (v_c dt)); its derivative is in
// the tangent too.
TEST(ContactLaw, DecayVelocityTransition)
{
  auto e = node_over_facet<2>(0.009, {{0.4, 0.6, 0.}}, 0.01, 0.4, 0.3);
  e.friction_decay_velocity = 0.1;
  std::array<Tensor<1, 2>, 3> du{};
  du[2][1]            = -0.0005;
  du[2][0]            = 2e-3; // slip 2e-3 m in dt = 0.01 s: v = 0.2 m/s
  const double dt     = 0.01;
  const auto   r      = Contact<2>::evaluate(e, du, false, dt);
  const double mu_ref = 0.3 + 0.1 * std::exp(-2e-3 / (0.1 * dt));
  ASSERT_EQ(r.status, ContactStatus::slip);
  EXPECT_NEAR(r.traction.norm() / r.pressure, mu_ref, 1e-6);
  // the tangent, including d mu / d s, against central differences
  const ContactResponse<2> k   = Contact<2>::evaluate(e, du, true, dt);
  const double             eps = 1e-9;
  double                   err = 0., scale = 0.;
  for (unsigned int J = 0; J < 3; ++J)
    for (unsigned int b = 0; b < 2; ++b)
      {
        auto plus = du, minus = du;
        plus[J][b] += eps;
        minus[J][b] -= eps;
        const auto fp = Contact<2>::evaluate(e, plus, false, dt);
        const auto fm = Contact<2>::evaluate(e, minus, false, dt);
        for (unsigned int I = 0; I < 3; ++I)
          for (unsigned int a = 0; a < 2; ++a)
            {
              const double fd = (fp.force[I][a] - fm.force[I][a]) / (2. * eps);
              err =
                std::max(err, std::abs(k.tangent[I * 2 + a][J * 2 + b] - fd));
              scale = std::max(scale, std::abs(fd));
            }
      }
  EXPECT_LT(err / scale, 1e-6);
  // without dt (or v_c = 0) Coulomb's jump: mu_d
  const auto jump = Contact<2>::evaluate(e, du, false);
  EXPECT_NEAR(jump.traction.norm() / jump.pressure, 0.3, 1e-9);
}

TEST(ContactLaw, TangentMatchesFiniteDifferences3D)
{
  auto e = node_over_facet<3>(0.009, {{0.2, 0.3, 0.5, 0.}}, 0.01, 0.4, 0.3);
  std::array<Tensor<1, 3>, 4> du{};
  du[3][2] = -0.0004;
  du[3][0] = 2e-3; // slip in an oblique direction
  du[1][1] = -2e-4;
  EXPECT_EQ(Contact<3>::evaluate(e, du, false).status, ContactStatus::slip);
  EXPECT_LT(tangent_error<3>(e, du), 1e-6);
  du[3][0] = 1e-9;
  du[1][1] = 0.;
  EXPECT_EQ(Contact<3>::evaluate(e, du, false).status, ContactStatus::stick);
  EXPECT_LT(tangent_error<3>(e, du), 1e-6);
}

// The forces of an element sum to zero (the shares sum to zero on each
// side with opposite signs): contact exchanges momentum, never creates it.
TEST(ContactLaw, ForcesBalance)
{
  auto e = node_over_facet<3>(0.009, {{0.2, 0.3, 0.5, 0.}}, 0.01, 0.4, 0.3);
  std::array<Tensor<1, 3>, 4> du{};
  du[3]          = Tensor<1, 3>({3e-4, -1e-4, -5e-4});
  const auto   r = Contact<3>::evaluate(e, du, false);
  Tensor<1, 3> sum;
  for (const auto &f : r.force)
    sum += f;
  EXPECT_GT(r.force[3].norm(), 1e3);
  EXPECT_LT(sum.norm(), 1e-9 * r.force[3].norm());
}

// A crossed gap (J < 0) still pushes back, harder the deeper it is.
TEST(ContactLaw, CrossedGapPushesBack)
{
  auto e = node_over_facet<2>(0.009, {{0.5, 0.5, 0.}}, 0.01, 0., 0.);
  std::array<Tensor<1, 2>, 3> du{};
  du[2][1]     = -0.0095;
  const auto a = Contact<2>::evaluate(e, du, false);
  du[2][1]     = -0.0100;
  const auto b = Contact<2>::evaluate(e, du, false);
  EXPECT_LT(a.jacobian, 0.);
  EXPECT_GT(b.pressure, a.pressure);
  EXPECT_GT(a.pressure, 0.);
}

// ---------------------------------------------------------------------
// Detection: the contact elements between two flat blocks with
// non-matching spacings tile the gap exactly. Each element carries the
// area V0 / g0, so over a gap of uniform width g they must add up to the
// interface area exactly (sum V0 = A g), every normal must be the block
// normal and every gap g. This is what makes the patch test exact.
#include <pfem/meshing/alpha_shape_mesher.h>

namespace
{
  /// The contact elements between bodies 0 and 1 (both of bulk modulus
  /// 1e9) of a mesh.
  template <int dim>
  std::vector<ContactElement<dim>>
    detect_with(const ParticleCloud<dim> &cloud,
                const MeshTopology<dim>  &topology,
                const ContactParameters  &parameters,
                ContactStatistics        &statistics)
  {
    Contact<dim> contact;
    contact.set_parameters(parameters);
    contact.setup_bodies(cloud, {1e9, 1e9});
    return contact.detect(cloud, topology, statistics);
  }

  template <int dim>
  void
    add_block(ParticleCloud<dim> &cloud,
              const unsigned int  body,
              const double        y0,
              const double        height,
              const unsigned int  n_across,
              const unsigned int  n_up)
  {
    const double h = 1. / n_across;
    for (unsigned int k = 0; k <= (dim == 3 ? n_across : 0); ++k)
      for (unsigned int j = 0; j <= n_up; ++j)
        for (unsigned int i = 0; i <= n_across; ++i)
          {
            Point<dim> x;
            x[0]       = i * h;
            x[dim - 1] = y0 + j * height / n_up;
            if (dim == 3)
              x[1] = k * h;
            // 1.16 h: the alpha size of such a lattice (Eq. 1, measured)
            cloud.add_particle(x, body, body, 1.16 * h);
          }
  }

  template <int dim>
  void
    check_gap_tiling(const unsigned int n_lower, const unsigned int n_upper)
  {
    ParticleCloud<dim> cloud;
    const double       gap = 0.004;
    add_block<dim>(cloud, 0, 0., 0.5, n_lower, n_lower / 2);
    add_block<dim>(cloud, 1, 0.5 + gap, 0.5, n_upper, n_upper / 2);
    AlphaShapeMesher<dim> mesher;
    // twice: the second mesh has the surface flags and normals of the
    // first (Box 2 and the contact band read them)
    mesher.build(cloud);
    const MeshTopology<dim> topology = mesher.build(cloud);

    ContactParameters parameters;
    parameters.self_contact = false;
    ContactStatistics statistics;
    const auto elements = detect_with(cloud, topology, parameters, statistics);
    ASSERT_GT(elements.size(), 0u);
    double area = 0.;
    for (const auto &e : elements)
      {
        area += e.area;
        EXPECT_NEAR(std::abs(e.normal[dim - 1]), 1., 1e-12);
        EXPECT_NEAR(e.gap0, gap, 1e-12);
      }
    EXPECT_NEAR(area, 1., 1e-9)
      << elements.size() << " elements of " << topology.interface_cells.size()
      << " candidates, " << statistics.rejected << " rejected";
  }
} // namespace

TEST(ContactDetection, GapBetweenNonMatchingBlocksIsTiledExactly2D)
{
  check_gap_tiling<2>(20, 30);
  check_gap_tiling<2>(16, 22);
}

TEST(ContactDetection, GapBetweenNonMatchingBlocksIsTiledExactly3D)
{
  check_gap_tiling<3>(6, 8);
}

namespace
{
  /// The contact elements of the given cells (from_cells, twice: the
  /// second mesh has the surface normals of the first) between bodies 0
  /// and 1, detected at 2.5 h_e; the number of interface cells is checked.
  template <int dim>
  std::vector<ContactElement<dim>>
    detect_given_cells(
      ParticleCloud<dim>                                   &cloud,
      const std::vector<std::array<unsigned int, dim + 1>> &cells,
      const unsigned int                                    n_interface,
      const double minimum_facing = ContactParameters().minimum_facing)
  {
    AlphaShapeMesher<dim> mesher;
    mesher.from_cells(cloud, cells);
    const MeshTopology<dim> topology = mesher.from_cells(cloud, cells);
    EXPECT_EQ(topology.interface_cells.size(), n_interface);
    ContactParameters parameters;
    parameters.self_contact       = false;
    parameters.detection_distance = 2.5;
    parameters.minimum_facing     = minimum_facing;
    ContactStatistics statistics;
    const auto elements = detect_with(cloud, topology, parameters, statistics);
    EXPECT_GT(elements.size(), 0u) << statistics.rejected << " rejected";
    return elements;
  }
} // namespace

// A node beside a facet, level with the facet's plane, is not in contact
// with it: a tip (body B) in a notch of block A, a distance delta from the
// notch's right wall and eps below A's top face. The element joining the
// tip to the top facet right of the notch has a height over the facet's
// plane of -eps (a deep penetration, to Eq. 11); its gap must be the tip's
// distance from A's surface, delta (the wall). Before the detection
// measured it so, such an element carried a pressure of some 60 K: a
// pick's tip in its groove beside the untouched face, the 3D roadheader
// at t = 5.12 s (doc/cases.md). The mesh is given (from_cells): a
// Delaunay mesh has this element only where the void under the facet's
// plane lets it, as beside a 3D groove.
TEST(ContactDetection, NodeBesideAFacetLevelWithItIsNotPenetrating)
{
  ParticleCloud<2> cloud;
  const double     h = 0.05, delta = 0.4 * h, eps = 0.05 * h;
  // A: the lattice [0, 1] x [0, 0.5] without the notch x in (0.4, 0.6),
  // y > 0.35 (columns 8-11 of rows 8-10 gone)
  std::vector<std::array<unsigned int, 3>> cells;
  std::vector<int>                         id(21 * 11, -1);
  auto in_notch = [](const unsigned int i, const unsigned int j) {
    return i >= 8 && i <= 11 && j >= 8;
  };
  for (unsigned int j = 0; j <= 10; ++j)
    for (unsigned int i = 0; i <= 20; ++i)
      if (!in_notch(i, j))
        {
          id[j * 21 + i] = cloud.size();
          cloud.add_particle(Point<2>(i * h, j * h), 0, 0, 1.16 * h);
        }
  for (unsigned int j = 0; j < 10; ++j)
    for (unsigned int i = 0; i < 20; ++i)
      {
        const int a = id[j * 21 + i], b = id[j * 21 + i + 1],
                  c = id[(j + 1) * 21 + i + 1], d = id[(j + 1) * 21 + i];
        if (a < 0 || b < 0 || c < 0 || d < 0)
          continue;
        cells.push_back({{unsigned(a), unsigned(b), unsigned(c)}});
        cells.push_back({{unsigned(a), unsigned(c), unsigned(d)}});
      }
  // B: one triangle, its tip at (0.6 - delta, 0.5 - eps)
  const unsigned int tip = cloud.size();
  cloud.add_particle(Point<2>(0.6 - delta, 0.5 - eps), 1, 1, 1.16 * h);
  cloud.add_particle(Point<2>(0.6 - delta + 0.5 * h, 0.5 + 1.5 * h),
                     1,
                     1,
                     1.16 * h);
  cloud.add_particle(Point<2>(0.6 - delta - 0.5 * h, 0.5 + 1.5 * h),
                     1,
                     1,
                     1.16 * h);
  cells.push_back({{tip, tip + 1, tip + 2}});
  // the gap elements at the tip: to the top facet right of the notch
  // (0.6, 0.5)-(0.65, 0.5) and to the wall facet (0.6, 0.45)-(0.6, 0.5)
  const unsigned int top0 = id[10 * 21 + 12], top1 = id[10 * 21 + 13],
                     wall0 = id[9 * 21 + 12];
  cells.push_back({{top0, tip, top1}});
  cells.push_back({{wall0, top0, tip}});
  const auto   elements = detect_given_cells<2>(cloud, cells, 2);
  unsigned int over_top = 0;
  for (const auto &e : elements)
    if (std::abs(e.normal[1]) > 0.99)
      {
        ++over_top;
        // measured to A's surface: the wall, delta away (the height over
        // the facet's plane is -eps)
        EXPECT_NEAR(e.gap0, delta, 1e-12);
      }
  // the element was formed, so the assertion above bites (the one on the
  // wall is refused: the tip's normal does not face the wall)
  EXPECT_EQ(over_top, 1u);
}

// Edge to edge at a convex edge: the 3D 2 + 2 element of the 17-inch
// disc's rounded rim (doc/validation.md 9.7, step 33, coordinates in mm
// from the run, shifted to the rock node a): a rock edge a-b running
// down the groove's wall and a disc edge c-d along the rim. The two edge
// lines cross behind the surfaces: their common normal gives a gap of
// -0.86 mm (J = -2.1; Eq. 11's linear continuation then pushed a with
// 1.7e8 N, the step's whole residual, and the step failed at every time
// step), while the feet of the normal lie outside both edges and every
// node is well clear of the other body. The element's gap must be the
// least of its nodes' distances from the other body's surface, here each
// body one tetrahedron, so the distances from the other tetrahedron.
// The disc's node d also lies behind the plane of the rock's far face
// (b, r2, r3) and over it, 4.2 mm deep, while the rock's nearer faces
// have it 1.7 mm in front: a node's distance takes its sign from the
// nearest facet (before, the least signed distance over the facets made
// d a 4.2 mm penetration; beside the disc's rim such a node carried 1e8
// N in step 34).
TEST(ContactDetection, EdgesCrossingBehindAConvexEdgeAreNotPenetrating)
{
  ParticleCloud<3> cloud;
  const double     h = 2.5; // the run's spacing, mm
  // rock (body 0): a, b and two nodes below, on the side away from the disc
  const std::vector<Point<3>> rock = {Point<3>(0., 0., 0.),
                                      Point<3>(2.7805, -2.75743, 0.24456),
                                      Point<3>(1.2, -2.5, 2.6),
                                      Point<3>(0.4, -3.4, -1.2)};
  // disc (body 1): c, d and two nodes above, towards the disc's inside
  const std::vector<Point<3>> disc = {Point<3>(3.0395, 1.99652, 0.77834),
                                      Point<3>(0.6117, 1.39312, 0.77834),
                                      Point<3>(1.6, 3.9, -0.9),
                                      Point<3>(2.2, 2.4, -2.4)};
  for (const auto &x : rock)
    cloud.add_particle(x, 0, 0, 1.16 * h);
  for (const auto &x : disc)
    cloud.add_particle(x, 1, 1, 1.16 * h);
  const std::vector<std::array<unsigned int, 4>> cells = {{{0, 1, 2, 3}},
                                                          {{4, 5, 6, 7}},
                                                          {{0, 1, 4, 5}}};
  // a lone tetrahedron's particle normals (the mean of its facets') are
  // not those of a body's surface: the facing filter is left out here
  const auto elements = detect_given_cells<3>(cloud, cells, 1, -2.);
  ASSERT_EQ(elements.size(), 1u);
  const ContactElement<3> &e = elements[0];

  // the gap between the edge lines along their common normal n, by hand,
  // n oriented from the rock's centroid towards the disc's: negative (the
  // lines cross behind the surfaces), as the element had it before
  Tensor<1, 3> n = cross_product_3d(rock[1] - rock[0], disc[1] - disc[0]);
  Point<3>     rock_centre, disc_centre;
  for (unsigned int k = 0; k < 4; ++k)
    {
      rock_centre += rock[k] / 4.;
      disc_centre += disc[k] / 4.;
    }
  n /= n.norm();
  if (n * (disc_centre - rock_centre) < 0.)
    n = -n;
  EXPECT_NEAR((disc[0] - rock[0]) * n, -0.864052, 1e-6);

  // each node's distance from the other tetrahedron (the least over its
  // four faces), the least of the four
  double nearest = std::numeric_limits<double>::max();
  for (unsigned int side = 0; side < 2; ++side)
    {
      const auto &own   = side == 0 ? rock : disc;
      const auto &other = side == 0 ? disc : rock;
      for (unsigned int k = 0; k < 2; ++k)
        for (unsigned int f = 0; f < 4; ++f)
          {
            std::vector<Point<3>> face;
            for (unsigned int m = 0; m < 4; ++m)
              if (m != f)
                face.push_back(other[m]);
            nearest =
              std::min(nearest, simplex::hull_distance<3>({own[k]}, face));
          }
    }
  EXPECT_GT(nearest, 0.5);
  EXPECT_NEAR(e.gap0, nearest, 1e-12);
  EXPECT_GT(e.gap0 / e.prior_gap, 0.);
}

// The distance between two small simplices against distances worked by
// hand: point-point, point-segment (foot inside and beyond an end),
// point-triangle (over it, beside an edge, beyond a vertex), crossing and
// skew segments, parallel segments.
TEST(SimplexDistance, HullDistanceMatchesHandValues)
{
  using P3                  = Point<3>;
  const std::vector<P3> tri = {P3(0, 0, 0), P3(1, 0, 0), P3(0, 1, 0)};
  EXPECT_NEAR(simplex::hull_distance<3>({P3(0.2, 0.2, 0.3)}, tri), 0.3, 1e-14);
  EXPECT_NEAR(simplex::hull_distance<3>({P3(0.2, 0.2, -0.3)}, tri), 0.3, 1e-14);
  // beside the hypotenuse x + y = 1, 0.1 above the plane
  EXPECT_NEAR(simplex::hull_distance<3>({P3(1, 1, 0.1)}, tri),
              std::sqrt(0.5 + 0.01),
              1e-14);
  // beyond vertex (1, 0, 0)
  EXPECT_NEAR(simplex::hull_distance<3>({P3(2, -1, 0)}, tri),
              std::sqrt(2.),
              1e-14);
  // segment-segment: crossing seen from above, 0.5 apart
  const std::vector<P3> s1 = {P3(-1, 0, 0), P3(1, 0, 0)};
  EXPECT_NEAR(simplex::hull_distance<3>(s1, {P3(0, -1, 0.5), P3(0, 1, 0.5)}),
              0.5,
              1e-14);
  // skew, not crossing: closest points are the ends (1,0,0), (2,0,0.5)
  EXPECT_NEAR(simplex::hull_distance<3>(s1, {P3(2, 0, 0.5), P3(2, 1, 0.5)}),
              std::sqrt(1.25),
              1e-14);
  // parallel, overlapping: 0.5
  EXPECT_NEAR(simplex::hull_distance<3>(s1, {P3(0, 0, 0.5), P3(3, 0, 0.5)}),
              0.5,
              1e-14);
  // 2D point-segment
  const std::vector<Point<2>> e = {Point<2>(0, 0), Point<2>(1, 0)};
  EXPECT_NEAR(simplex::hull_distance<2>({Point<2>(0.5, 0.2)}, e), 0.2, 1e-14);
  EXPECT_NEAR(simplex::hull_distance<2>({Point<2>(1.3, 0.4)}, e), 0.5, 1e-14);
  EXPECT_NEAR(simplex::hull_distance<2>({Point<2>(0.3, 0.)},
                                        {Point<2>(0.3, 0.)}),
              0.,
              1e-14);
}
