// Validation: the contact patch test. A uniform pressure must pass through a
// contact interface between non-matching meshes unchanged.
//
// Two elastic blocks (plane strain, E = 1e8 Pa, nu = 0.3, 1 m wide, 0.5 m
// high), the lower one on rollers (bottom fixed in y, the corner (0, 0)
// also in x), the upper one resting on it with a gap of 0.9 times the
// contact prior gap and pressed by a uniform traction p = 1e5 Pa on its
// top, ramped over the quasi-static steps. The spacings do not match:
// 0.05 (lower) and 1/30 (upper), so 21 and 31 particles face each other,
// opposite one another only at x = 0, 0.1, ..., 1.
// Friction mu_s = 0.5, mu_d = 0.4 holds the upper block in x (stick); a
// second case is frictionless with the upper block's top corner (0, top)
// fixed in x, the spacings swapped and 4 steps.
//
// Exact solution: both blocks in the same uniform state, sigma_yy = -F / L,
// all other stress components zero, L the current width (both blocks have
// the same material, hence the same lateral strain, and nothing slides).
// F, the total load, is the traction times the width of the loaded
// facets in the configuration at the start of the step (pfem applies a
// traction on the facets at t, not at t + dt), so after N steps
// F = p L_{N-1}, and sigma_yy = -p L_{N-1} / L_N differs from -p by the
// lateral strain of one load step: nu (1 + nu) p / E / N = 1.95e-4 for
// N = 2 (-99980.48 Pa for p = 1e5 Pa; checked to 2 % of that difference).
// In 3D (boxes 1 x 1 x 0.5 m, rollers: bottom fixed in z, (0, 0, 0) in x
// and y, (1, 0, 0) in y) the same with sigma_zz, the area L^2 and the
// lateral strain nu p / E in both directions.
//
// Why the discrete solution is this one exactly: the uniform state makes
// the gap uniform, hence the normal Jacobian J^n and the contact stress
// sigma_c the same in every contact element. The force of element e on
// node I is a w_I sigma_c n = V_e (n . grad N_I) sigma_c n (a = V_e / g0,
// w_I = g0 n . grad N_I), so the force on I summed over the elements is
// sigma_c n n . (integral of grad N_I over the tessellated gap), which by
// the divergence theorem is sigma_c times the integral of N_I over the
// two flat surfaces that bound the gap (the lateral ends of the gap, at
// x = 0 and x = 1, are parallel to n and give nothing): the consistent
// nodal forces of a uniform pressure on each surface, whatever the two
// spacings, provided the elements tile the gap exactly. The blocks' P1
// elements in a uniform stress state need exactly those forces, so the
// uniform state is the discrete equilibrium. The tangential part vanishes
// too: a uniform lateral strain moves both sides of an element alike
// (sum_I w_I x_I = g0 n), so there is no relative tangential motion and no
// friction force. The transfer to the particles (Box 1) and the remesh keep
// a uniform state uniform. The test therefore checks, to round-off:
//   - sigma_yy at every particle of both blocks: the spread and the
//     difference from -F / L_N, 1e-9 p (measured spread < 1e-10 p);
//   - sigma_xx and sigma_xy: below 1e-9 p (measured 3e-13 p);
//   - the contact forces: on body 2 equal and opposite to that on body 1,
//     equal to the reaction of the rollers and to the load p L_{N-1}
//     (L_{N-1} = 1 + (N - 1) / N (L_N - 1); the neglected term is of the
//     order of (L_N - 1) p / E ~ 4e-7 (L_N - 1), the tolerance 1e-6);
//   - every Delaunay element of the gap is a contact element and active:
//     in 2D (21 - 1) + (31 - 1) = 50 (a triangulation of the strip between
//     two rows of points has one triangle per segment of either row); every
//     particle on the two surfaces is in contact and carries the consistent
//     nodal force F h / L (h / 2 at the ends; 3D: F h^2 / L^2 inside the
//     face, the edges not checked, their share depending on the diagonals
//     CGAL picks in the cocircular squares), to 1e-9 F, and no tangential
//     force (1e-9 F);
//   - the gap: the law sigma_c = K ln J / J of Eq. (11) at the final gap
//     gives the contact pressure F / L_{N-1} within 1e-6: the contact
//     pressure is the applied traction (both act on the area at t).
//     g^ is taken as the contact room defines it, 0.5 times the median
//     alpha size of the finer body after setup (and compared with the
//     printed value, 6 digits).
//
// What would make it fail: a contact element missing (e.g. rejected by the
// facing or foot-of-normal tests at the ends or corners, or not
// tessellated) or counted twice, or elements that overlap or leave holes in
// the gap; an area a, gap share w_I or normal that is not the exact P1 one
// (the nodal forces then no longer integrate to the consistent ones: the
// stress varies near the interface); a prior gap or penalty that differs
// between elements of the pair; friction forces where nothing slides; a
// transfer or remesh that does not keep a uniform state.
//
// Measured (serial, this machine):
//   2D, friction, 2 steps (727 particles): sigma_yy = -99980.4841346 Pa at
//     every particle of both blocks (spread 0 to the 12 printed digits),
//     F = 100019.50698 N, p L_1 = 100019.51523 N (8e-8), contact pressure
//     from the final gap 100000 Pa; 50 contact elements, all active; 0.1 s.
//   2D, frictionless, spacings swapped, 4 steps: sigma_yy = -99990.239689
//     Pa, F = 100029.26760 N; 0.1 s.
//   3D, one step (see below): equal spacings 0.125 (9 x 9 particles facing
//     9 x 9; 810 particles, 384 contact elements) and non-matching 0.125
//     and 1/12 (9 x 9 facing 13 x 13; 1588 particles, 608 contact
//     elements): sigma_zz = -99939.9759001 Pa everywhere in both cases
//     (-p (1 - 2 nu p / E) to first order), F = p L_0^2 = 1e5 N; 0.6 s and
//     2 s. (Before commit 7ae0f30 the foot-of-normal test rejected 39 of
//     the 608 elements of the non-matching case and sigma_zz ranged from
//     -1.06e5 to -0.38e5 Pa.)
//
// 3D is run for one step only. From the second step on a contact-
// independent error appears: the remesh of a strained cubic lattice
// (cospherical in eights, perturbed by round-off) yields flat slivers (92
// in the lower block alone; 328 in the non-matching pair), which are
// dropped; the two faces of a dropped flat sliver are the two different
// triangulations of one square, so the mesh is no longer conforming, and
// a single box under a uniform traction is no longer uniform after step 2
// (sigma_zz from -1.50e5 to -0.91e5 Pa; with Remesh = false it is exact;
// Sliver threshold 1e-6 changes nothing, 0 inverts an element).
#include <pfem/contact/contact.h>
#include <pfem/core/input.h>
#include <pfem/postprocess/summaries.h>
#include <pfem/simulator/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace pfem;

namespace
{
  constexpr double pressure = 1e5;
  constexpr double young    = 1e8;
  constexpr double poisson  = 0.3;
  /// K of the contact law: the bulk modulus E / (3 (1 - 2 nu)).
  constexpr double bulk_modulus = young / (3. * (1. - 2. * poisson));
  constexpr double height       = 0.5;

  struct Case
  {
    double       h_lower = 0.05, h_upper = 1. / 30.;
    double       gap      = 0.017; ///< initial gap, m
    unsigned int steps    = 2;
    bool         friction = true; ///< else: upper top corner fixed in x
    /// Contact/Prior gap: g^ in units of the finer body's median spacing
    double      prior_gap_factor = 0.5;
    std::string name;
  };

  /// The last line of a CSV file as column -> value.
  std::map<std::string, double>
    last_csv_row(const std::string &file)
  {
    std::ifstream in(file);
    std::string   header, line, last;
    std::getline(in, header);
    while (std::getline(in, line))
      if (!line.empty())
        last = line;
    std::map<std::string, double> row;
    std::stringstream             h(header), v(last);
    std::string                   name, value;
    while (std::getline(h, name, ',') && std::getline(v, value, ','))
      row[name] = std::stod(value);
    return row;
  }

  /// Integral of the P1 shape function of the particle at x over its face
  /// (of unit area) of a lattice of spacing h: 2D h, h / 2 at the ends.
  /// 3D h^2 inside the face; on the edges of the face it depends on the
  /// diagonals along which the body's Delaunay splits the squares there
  /// (four cocircular particles: the choice is CGAL's), so 0 = not checked.
  template <int dim>
  double
    consistent_share(const Point<dim> &x, const double h)
  {
    bool edge = false;
    for (unsigned int d = 0; d + 1 < dim; ++d)
      edge = edge || x[d] < 1e-9 || x[d] > 1. - 1e-9;
    if (dim == 2)
      return edge ? h / 2. : h;
    return edge ? 0. : h * h;
  }

  template <int dim>
  std::string
    input(const Case &c)
  {
    const double top = height + c.gap + height;
    // a point whose last coordinate is z and whose others are all v
    auto point = [](const double v, const double z) {
      std::ostringstream p;
      p.precision(17);
      for (unsigned int d = 0; d + 1 < dim; ++d)
        p << v << ", ";
      p << z;
      return p.str();
    };
    auto fixed = [](const std::string &body,
                    const std::string &region,
                    const std::string &components) {
      return "  set Type = fixed\n  set Body = " + body +
             "\n  set Region = " + region +
             "\n  set Components = " + components + "\n";
    };
    std::vector<std::string> conditions;
    // rollers: the bottom fixed normal to it, the corner at the origin in
    // the plane, in 3D the corner (1, 0, 0) in y against the rotation
    conditions.push_back(
      fixed("lower",
            "box(" + point(-1., -0.01) + "; " + point(2., 0.01) + ")",
            dim == 2 ? "y" : "z"));
    conditions.push_back(fixed("lower",
                               "ball(" + point(0., 0.) + "; 0.001)",
                               dim == 2 ? "x" : "x, y"));
    if (dim == 3)
      conditions.push_back(fixed("lower", "ball(1, 0, 0; 0.001)", "y"));
    // without friction the upper block is held the same way at its top
    if (!c.friction)
      {
        conditions.push_back(fixed("upper",
                                   "ball(" + point(0., top) + "; 0.001)",
                                   dim == 2 ? "x" : "x, y"));
        if (dim == 3)
          conditions.push_back(
            fixed("upper", "ball(" + point(1., top) + "; 0.001)", "y"));
      }
    std::ostringstream t;
    t.precision(17);
    t << "  set Type = traction\n  set Body = upper\n  set Region = box("
      << point(-1., top - 0.001) << "; " << point(2., top + 1.)
      << ")\n  set Value = " << point(0., -pressure)
      << "\n  set Ramp time = 1\n";
    conditions.push_back(t.str());

    std::ostringstream s;
    s.precision(17);
    s << "set Dimension = " << dim << "\n"
      << "set Number of bodies = 2\n"
      << "set Number of boundary conditions = " << conditions.size() << "\n"
      << "subsection Time\n"
      << "  set End time = 1\n"
      << "  set Time step = " << 1. / c.steps << "\n"
      << "end\n"
      << "subsection Time integration\n"
      << "  set Quasi-static = true\n"
      << "end\n"
      << "subsection Contact\n"
      << "  set Static friction coefficient = " << (c.friction ? 0.5 : 0.)
      << "\n"
      << "  set Dynamic friction coefficient = " << (c.friction ? 0.4 : 0.)
      << "\n"
      << "  set Prior gap = " << c.prior_gap_factor << "\n"
      << "end\n";
    for (unsigned int b = 0; b < 2; ++b)
      s << "subsection Body " << b + 1 << "\n"
        << "  set Name = " << (b == 0 ? "lower" : "upper") << "\n"
        << "  set Geometry = " << (dim == 2 ? "rectangle" : "box") << "\n"
        << "  set Corner 1 = " << point(0., b == 0 ? 0. : height + c.gap)
        << "\n"
        << "  set Corner 2 = " << point(1., b == 0 ? height : top) << "\n"
        << "  set Spacing = " << (b == 0 ? c.h_lower : c.h_upper) << "\n"
        << "  subsection Material\n"
        << "    set Model = linear elastic\n"
        << "    set Young's modulus = " << young << "\n"
        << "    set Poisson's ratio = " << poisson << "\n"
        << "    set Density = 1000\n"
        << "  end\n"
        << "end\n";
    for (unsigned int k = 0; k < conditions.size(); ++k)
      s << "subsection Boundary condition " << k + 1 << "\n"
        << conditions[k] << "end\n";
    s << "subsection Output\n"
      << "  set Directory = results\n"
      << "  set Base name = " << c.name << "\n"
      << "  set Write VTU = false\n"
      << "  set Progress = false\n"
      << "end\n";
    return s.str();
  }

  /// What a run leaves to check.
  template <int dim>
  struct Result
  {
    RunSummary<dim>               summary;
    ParticleCloud<dim>            cloud;
    std::map<std::string, double> csv;            ///< the last step's CSV row
    double                        prior_gap = 0.; ///< g^, m
  };

  template <int dim>
  Result<dim>
    run(const Case &c)
  {
    const std::string text = input<dim>(c);
    InputLayout       layout;
    layout.dimension    = dim;
    layout.n_bodies     = 2;
    layout.n_conditions = 0;
    for (std::size_t k = text.find("subsection Boundary condition");
         k != std::string::npos;
         k = text.find("subsection Boundary condition", k + 1))
      ++layout.n_conditions;
    ParameterHandler prm;
    declare_all_parameters(prm, layout);
    prm.parse_input_from_string(text);
    std::ostringstream log;
    Simulator<dim>     simulator(MPI_COMM_WORLD, prm, layout, ".", log);
    simulator.setup();
    Result<dim> r;
    {
      // the prior gap as the contact room defines it: Prior gap (0.5 by
      // default) times the median alpha size of the finer body at the start
      std::array<std::vector<double>, 2> h;
      const auto                        &start = simulator.particles();
      for (unsigned int p = 0; p < start.size(); ++p)
        h[start.body[p]].push_back(start.alpha_size[p]);
      double finer = 1e300;
      for (auto &v : h)
        {
          auto mid = v.begin() + v.size() / 2;
          std::nth_element(v.begin(), mid, v.end());
          finer = std::min(finer, *mid);
        }
      r.prior_gap = c.prior_gap_factor * finer;
    }
    r.summary = simulator.run();
    r.cloud   = simulator.particles();
    r.csv     = last_csv_row("results/" + c.name + ".csv");
    std::cout << log.str();
    // ... and as the run prints it (6 digits)
    const std::string key = "contact prior gap: bodies 1-2 ";
    const auto        at  = log.str().find(key);
    EXPECT_NE(at, std::string::npos);
    if (at != std::string::npos)
      {
        EXPECT_NEAR(std::stod(log.str().substr(at + key.size())) / r.prior_gap,
                    1.,
                    1e-5);
      }
    return r;
  }

  /// The checks of the header comment.
  template <int dim>
  void
    check(const Case &c, const Result<dim> &r)
  {
    const auto        &cloud = r.cloud;
    const unsigned int z     = dim - 1; // the loading direction
    EXPECT_EQ(r.summary.step_cuts, 0u);
    ASSERT_GT(r.prior_gap, 0.);
    // the initial gap is below the prior gap (the upper block is carried
    // from the first step) but not by much
    EXPECT_GT(c.gap / r.prior_gap, 0.8);
    EXPECT_LT(c.gap / r.prior_gap, 0.95);

    // current extent of each body (both in the same uniform state)
    std::array<std::array<double, dim>, 2> low, high;
    for (auto &a : low)
      a.fill(1e300);
    for (auto &a : high)
      a.fill(-1e300);
    for (unsigned int p = 0; p < cloud.size(); ++p)
      for (unsigned int d = 0; d < dim; ++d)
        {
          low[cloud.body[p]][d] =
            std::min(low[cloud.body[p]][d], cloud.position[p][d]);
          high[cloud.body[p]][d] =
            std::max(high[cloud.body[p]][d], cloud.position[p][d]);
        }
    // the loaded area now (L_N) and at the start of the last step (L_{N-1})
    double area = 1., area_before = 1.;
    for (unsigned int d = 0; d < z; ++d)
      {
        const double l = high[1][d] - low[1][d];
        area *= l;
        area_before *= 1. + (c.steps - 1.) / c.steps * (l - 1.);
        EXPECT_NEAR(high[0][d] - low[0][d], l, 1e-12);
      }
    const double load = pressure * area_before;

    // contact forces, reactions, load
    const double f2 =
      r.summary.parts.template get<ContactSummary<dim>>().body_force[1][z];
    const double f1 =
      r.summary.parts.template get<ContactSummary<dim>>().body_force[0][z];
    std::cout.precision(12);
    std::cout << c.name << ": contact force on the upper block " << f2
              << " N, load p L_{N-1} " << load << " N, area " << area
              << ", prior gap " << r.prior_gap << " m\n";
    EXPECT_NEAR(f2 / load, 1., 1e-6);
    EXPECT_NEAR(f1 / f2, -1., 1e-12);
    EXPECT_NEAR(summary_reactions(r.summary)[0][z] / f2, 1., 1e-9);
    for (unsigned int d = 0; d < z; ++d)
      {
        EXPECT_LT(std::abs(r.summary.parts.template get<ContactSummary<dim>>()
                             .body_force[1][d]),
                  1e-9 * f2);
        EXPECT_LT(std::abs(summary_reactions(r.summary)[0][d]), 1e-9 * f2);
      }

    // stress: uniform, sigma_zz = -F / L_N, the rest zero
    const double expected = -f2 / area;
    double       s_min = 1e300, s_max = -1e300, other = 0.;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      {
        s_min = std::min(s_min, cloud.stress[p][z][z]);
        s_max = std::max(s_max, cloud.stress[p][z][z]);
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = a; b < dim; ++b)
            if (a != z || b != z)
              other = std::max(other, std::abs(cloud.stress[p][a][b]));
      }
    std::cout << c.name << ": sigma_zz in [" << s_min << ", " << s_max
              << "] Pa, -F / L_N = " << expected
              << " Pa, largest other component " << other << " Pa\n";
    EXPECT_LT(s_max - s_min, 1e-9 * pressure);
    EXPECT_NEAR(s_min, expected, 1e-9 * pressure);
    EXPECT_NEAR(s_max, expected, 1e-9 * pressure);
    EXPECT_LT(other, 1e-9 * pressure);
    // -p up to the lateral strain of one load step (nu (1 + nu) p / E / N
    // in 2D, 2 nu p / E / N in 3D)
    const double lateral =
      (dim == 2 ? poisson * (1. + poisson) : 2. * poisson) * pressure / young /
      c.steps;
    EXPECT_NEAR(s_min / -pressure, 1. - lateral, 0.02 * lateral);

    // every element of the gap is a contact element, active
    EXPECT_EQ(r.csv.at("contact_active"), r.csv.at("contact_elements"));
    EXPECT_EQ(r.csv.at("self_contact_elements"), 0.);
    if (dim == 2)
      {
        EXPECT_EQ(r.csv.at("contact_elements"),
                  std::round(1. / c.h_lower) + std::round(1. / c.h_upper));
      }

    // consistent nodal forces on both surfaces, F times the integral of
    // the particle's shape function over its face of unit area; every
    // facing particle in contact (stick with friction, slip without)
    unsigned int n_facing = 0; // on the lower top and the upper bottom
    for (unsigned int p = 0; p < cloud.size(); ++p)
      {
        const unsigned int b  = cloud.body[p];
        const Point<dim>  &x0 = cloud.initial_position[p];
        if (std::abs(x0[z] - (b == 0 ? height : height + c.gap)) > 1e-9)
          continue;
        ++n_facing;
        EXPECT_NE(contact_fields(cloud).status[p], ContactStatus::open)
          << "body " << b + 1 << " particle at " << x0;
        EXPECT_LT(contact_fields(cloud).tangential_force[p].norm(), 1e-9 * f2);
        const double share =
          consistent_share<dim>(x0, b == 0 ? c.h_lower : c.h_upper);
        if (share > 0.)
          {
            EXPECT_NEAR(contact_fields(cloud).normal_force[p][z],
                        (b == 0 ? -1. : 1.) * f2 * share,
                        1e-9 * f2)
              << "body " << b + 1 << " particle at " << x0;
          }
      }
    unsigned int n_expected = 0;
    for (const double h : {c.h_lower, c.h_upper})
      n_expected += std::pow(std::round(1. / h) + 1., dim - 1);
    EXPECT_EQ(n_facing, n_expected);

    // the gap and the law of Eq. (11): K ln J / J = -F / L_{N-1} (the
    // contact area of an element is that of the step's start)
    const double gap = low[1][z] - high[0][z];
    const double J   = gap / r.prior_gap;
    const double pc  = -bulk_modulus * std::log(J) / J;
    std::cout << c.name << ": gap " << gap << " m, J " << J
              << ", contact pressure from the law " << pc << " Pa\n";
    EXPECT_NEAR(pc / (f2 / area_before), 1., 1e-6);
    // the contact_gap column (the force-weighted gap of the active
    // elements) is this gap: every element has it (round-off)
    std::cout << c.name << ": contact_gap column " << r.csv.at("contact_gap")
              << " m\n";
    EXPECT_NEAR(r.csv.at("contact_gap") / gap, 1., 1e-9);
  }
} // namespace

// 2D, friction holds the upper block; lower 0.05, upper 1/30; 2 steps.
TEST(ValidationContactPatch, UniformPressure2D)
{
  Case c;
  c.name = "contact_patch_2d";
  check<2>(c, run<2>(c));
}

// 2D, frictionless, upper block held in x at its top corner; spacings
// swapped (lower 1/30, upper 0.05); 4 steps.
TEST(ValidationContactPatch, UniformPressure2DFrictionless)
{
  Case c;
  c.h_lower  = 1. / 30.;
  c.h_upper  = 0.05;
  c.gap      = 0.017;
  c.steps    = 4;
  c.friction = false;
  c.name     = "contact_patch_2d_frictionless";
  check<2>(c, run<2>(c));
}

// 2D as the first case with a rest distance five times smaller (Prior gap
// 0.1: g^ = 3.8e-3 m, the gap 0.9 g^): the law is as exact when the
// contact elements are slivers 15 times wider than high, and the gap at
// which the blocks carry the load shrinks with g^ (what issue 30 asks of
// a cutting tool: a rest distance well below its depth of cut).
TEST(ValidationContactPatch, UniformPressure2DSmallRestDistance)
{
  Case c;
  c.gap              = 0.0034;
  c.prior_gap_factor = 0.1;
  c.name             = "contact_patch_2d_small_gap";
  check<2>(c, run<2>(c));
}

// 3D, equal spacings 0.125, one step (see the header: more steps remesh a
// cospherical lattice into a non-conforming mesh).
TEST(ValidationContactPatch, UniformPressure3DMatching)
{
  Case c;
  c.h_lower = 0.125;
  c.h_upper = 0.125;
  c.gap     = 0.07;
  c.steps   = 1;
  c.name    = "contact_patch_3d";
  check<3>(c, run<3>(c));
}

// 3D, spacings 0.125 and 1/12, one step.
TEST(ValidationContactPatch, UniformPressure3DNonMatching)
{
  Case c;
  c.h_lower = 0.125;
  c.h_upper = 1. / 12.;
  c.gap     = 0.048;
  c.steps   = 1;
  c.name    = "contact_patch_3d_nonmatching";
  check<3>(c, run<3>(c));
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
