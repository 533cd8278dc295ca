// Validation: Hertz contact of elastic bodies, frictionless and
// quasi-static: a cylinder on a block (plane strain, line contact) and a
// sphere on a block (3D, point contact).
//
// Inputs: prm/cylinder_on_block_2d.prm and prm/sphere_on_block_3d.prm, the
// documented examples (their header comments give the set-up), as they
// are (1 mm elements in the contact zone, a/h = 10) and on the coarse
// meshes of this folder (hertz_coarse_*.msh: the same .geo files with
// hf = 2 mm, a/h = 5). Both bodies have R = 0.1 m (the cylinder / sphere),
// E1 = 2e7 Pa, nu1 = 0.3 (indenter), E2 = 1e7 Pa, nu2 = 0.25 (block); the
// block's bottom is clamped.
//
// Reference (Johnson, Contact Mechanics, 1985, sec. 4.2-4.3), with P the
// contact force taken from the run, 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2:
//   line contact  (P per unit length)  a = sqrt(4 P R / (pi E*)),
//                 p0 = 2 P / (pi a),    p(x) = p0 sqrt(1 - x^2/a^2)
//   point contact                      a = (3 P R / (4 E*))^(1/3),
//                 p0 = 3 P / (2 pi a^2), p(r) = p0 sqrt(1 - r^2/a^2)
// Both examples are loaded to a = 10 mm (a/R = 0.1). The blocks are
// 40 a x 20 a (2D) and 20 a x 20 a x 10 a (3D): half-spaces for the
// contact.
//
// Measured from the contact_normal_force of the block's particles (the
// force acting on each, the nodal forces of the contact pressure):
//   a:  from the force-weighted second moment about the centre of the
//       forces: <x^2> = a^2/4 (2D), <r^2> = 2 a^2/5 (3D) for the Hertz
//       pressure, so a = 2 sqrt(<x^2>), a = sqrt(5 <r^2> / 2);
//   p0: the largest nodal force over its tributary length (2D) / area
//       (3D), the node's Voronoi cell among the block's top-surface
//       particles (in 2D half the distance between its neighbours);
//       and, robust to the scatter of single nodes, the fit of the Hertz
//       profile to the nodes within r < a/2 (force over the sum of
//       tributary area times sqrt(1 - r^2/a^2), a measured);
//   the extent: the largest distance of a block particle with a contact
//       force from the centre.
//
// Measured (P from the run, errors against Hertz at that P):
//   2D, the cylinder's top arc pushed down 2.1 mm in 5 steps:
//     mesh  P (N/m)  a (mm)          p0 largest node    p0 fit   extent
//     1 mm  5640.2   10.31 (+3.1 %)  3.514e5 (-2.1 %)   -2.5 %   1.07 a
//     2 mm  5725.3   10.83 (+7.4 %)  3.441e5 (-4.9 %)   -5.4 %   1.14 a
//   3D quarter model, 96 N (24 N on the quarter) in 4 steps:
//     mesh  a (mm)          p0 fit             largest  central  extent
//     1 mm  10.34 (+3.3 %)  4.341e5 (-5.1 %)   -2.0 %   +9.0 %   1.14 a
//     2 mm  10.70 (+6.9 %)  4.028e5 (-12.0 %)  -8.1 %   +3.6 %   1.38 a
// In 3D single nodes scatter about the fitted profile (rms 5.7 % at 1 mm,
// 9.2 % at 2 mm): the contact elements split the pressure between the
// nodes of the two unstructured surfaces by where those face each other,
// so one node's pressure (the central one: +9 %) does not measure p0;
// the fit over r < a/2 does. In 2D the surfaces are nearly regular
// (scatter 0.4 %) and all measures agree.
//
// Where the error comes from: halving h halves it (first order; 2D with
// 0.5 mm elements: a +1.4 %, p0 -1.0 %), and most of it is the compliance
// of the contact layer (stiffness K / g^ per unit area, g^ = h/2): with
// Penalty factor = 10 the errors at 1 mm are +1.6 % / -0.9 % (2D, a /
// largest node) and +1.9 % / -3.0 % (3D, a / fit).
//
// Asserted: the requirement, a and p0 within 10 % of Hertz on the
// 1 mm meshes (2D: the largest-node pressure and the fit; 3D: the fit),
// which the 2 mm meshes also meet in 2D but not in 3D (fit -12 %); the
// errors of a and p0 at 1 mm at most 0.7 times those at 2 mm (measured
// 0.42-0.48: a loss of convergence fails); no contact force farther than
// 1.3 a from the centre (measured 1.07 a and 1.14 a: a spurious contact
// element outside the contact zone fails, e.g. the edge-to-edge element
// that appears at r = 3.4 a with Time step = 0.5 in 3D); more than 10
// loaded particles; and equilibrium, the sum of the block's nodal
// contact forces equal to RunSummary::contact_force and to the reaction
// of its clamped bottom (relative 1e-6). With Penalty factor = 0.1 the 2D
// case fails (a +11.5 %).
//
// Run time about 2.5 s (2D) and 17 s (3D, CG-AMG) on 2 shared cores.
#include <pfem/contact/contact.h>
#include <pfem/core/input.h>
#include <pfem/postprocess/summaries.h>
#include <pfem/simulator/simulator.h>

#include "validation_common.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace pfem;
using namespace pfem_test;

namespace
{
  const std::string source_dir = PFEM_SOURCE_DIR;

  /// The radius of the cylinder / sphere of both examples (their .geo).
  constexpr double indenter_radius = 0.1;

  using Overrides = std::vector<std::pair<std::string, std::string>>;

  /// What the test reads off the contact forces on the block (body 1).
  struct Measured
  {
    double       force            = 0.; ///< P from the nodal forces
    double       summary_force    = 0.; ///< P from RunSummary
    double       reaction         = 0.; ///< reaction of condition 1
    double       half_width       = 0.; ///< a from the second moment, m
    double       extent           = 0.; ///< farthest loaded particle, m
    double       peak_pressure    = 0.; ///< largest nodal force / measure
    double       central_pressure = 0.; ///< the node nearest the centre
    double       fitted_pressure  = 0.; ///< Hertz profile fit, r < a/2
    double       scatter          = 0.; ///< rms deviation from the fit
    double       tributary        = 0.; ///< measure of the peak node
    unsigned int loaded           = 0;  ///< block particles with a force
    double       seconds          = 0.;
    double       star_modulus     = 0.; ///< E* of the input's materials
  };

  /// The Hertz values for the measured force.
  struct Hertz
  {
    double half_width, peak_pressure;
  };

  /// Clips the convex polygon to the half-plane {y : y . n <= c}.
  void
    clip(std::vector<std::array<double, 2>> &polygon,
         const double                        nx,
         const double                        ny,
         const double                        c)
  {
    std::vector<std::array<double, 2>> out;
    for (unsigned int k = 0; k < polygon.size(); ++k)
      {
        const auto  &u  = polygon[k];
        const auto  &v  = polygon[(k + 1) % polygon.size()];
        const double fu = u[0] * nx + u[1] * ny - c;
        const double fv = v[0] * nx + v[1] * ny - c;
        if (fu <= 0.)
          out.push_back(u);
        if ((fu < 0.) != (fv < 0.) && fu != fv)
          {
            const double s = fu / (fu - fv);
            out.push_back(
              {{u[0] + s * (v[0] - u[0]), u[1] + s * (v[1] - u[1])}});
          }
      }
    polygon = out;
  }

  /// Length (2D) or area (3D) of the Voronoi cell of the point c among the
  /// points q, in the plane normal to the last axis; in a quarter model
  /// the cell is cut by the symmetry planes x = 0 and y = 0.
  template <int dim>
  double
    voronoi_measure(const Point<dim>              &c,
                    const std::vector<Point<dim>> &q,
                    const bool                     quarter)
  {
    if constexpr (dim == 2)
      {
        (void)quarter;
        double left = -1e300, right = 1e300;
        for (const auto &p : q)
          {
            const double d = p[0] - c[0];
            if (d > 1e-14)
              right = std::min(right, 0.5 * d);
            else if (d < -1e-14)
              left = std::max(left, 0.5 * d);
          }
        return right - left;
      }
    else
      {
        double reach = 0.;
        for (const auto &p : q)
          reach = std::max(reach, std::hypot(p[0] - c[0], p[1] - c[1]));
        // the cell, in coordinates relative to c
        std::vector<std::array<double, 2>> cell = {{{-reach, -reach}},
                                                   {{reach, -reach}},
                                                   {{reach, reach}},
                                                   {{-reach, reach}}};
        for (const auto &p : q)
          {
            const double nx = p[0] - c[0], ny = p[1] - c[1];
            const double d2 = nx * nx + ny * ny;
            if (d2 > 1e-28)
              clip(cell, nx, ny, 0.5 * d2);
          }
        if (quarter)
          {
            clip(cell, -1., 0., c[0]);
            clip(cell, 0., -1., c[1]);
          }
        double area = 0.;
        for (unsigned int k = 0; k < cell.size(); ++k)
          {
            const auto &u = cell[k];
            const auto &v = cell[(k + 1) % cell.size()];
            area += 0.5 * (u[0] * v[1] - u[1] * v[0]);
          }
        return area;
      }
  }

  /// Runs the input with the overrides and measures the contact on body 1
  /// (the block, its top surface normal to the last axis) under body 2.
  /// quarter: the 3D model of x >= 0, y >= 0, its centre on the z axis.
  template <int dim>
  Measured
    run(const std::string &file,
        const Overrides   &overrides,
        const bool         quarter = false)
  {
    const InputLayout layout = read_input_layout(file);
    ParameterHandler  prm;
    declare_all_parameters(prm, layout);
    prm.parse_input(file);
    for (const auto &[path, value] : overrides)
      set_entry(prm, path, value);
    set_entry(prm, "Output/Write VTU", "false");
    set_entry(prm, "Output/Progress", "false");

    Measured m;
    {
      double compliance = 0.;
      for (const char *body : {"Body 1", "Body 2"})
        {
          const std::string path = std::string(body) + "/Material/";
          const double E  = std::stod(get_entry(prm, path + "Young's modulus"));
          const double nu = std::stod(get_entry(prm, path + "Poisson's ratio"));
          compliance += (1. - nu * nu) / E;
        }
      m.star_modulus = 1. / compliance;
    }

    const auto         start = std::chrono::steady_clock::now();
    std::ostringstream log;
    Simulator<dim>     simulator(
      MPI_COMM_WORLD, prm, layout, file.substr(0, file.find_last_of('/')), log);
    simulator.setup();
    const RunSummary<dim> summary = simulator.run();
    m.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
    {
      const std::string text = log.str();
      const auto        gap  = text.find("contact prior gap");
      if (gap != std::string::npos)
        std::cout << text.substr(gap, text.find('\n', gap) - gap + 1);
    }

    const ParticleCloud<dim> &cloud  = simulator.particles();
    constexpr unsigned int    z      = dim - 1;
    const double              copies = quarter ? 4. : 1.;
    m.summary_force =
      -copies *
      summary.parts.template get<ContactSummary<dim>>().body_force[0][z];
    m.reaction = copies * summary_reactions(summary)[0][z];

    // the block's top surface, and its particles with a contact force
    std::vector<Point<dim>> top, loaded;
    std::vector<double>     q; // force pushing down, N (2D: N/m)
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if (cloud.body[p] == 0)
        {
          if (cloud.has_flag(p, ParticleFlags::free_surface) &&
              cloud.normal[p][z] > 0.5)
            top.push_back(cloud.position[p]);
          const double f = -contact_fields(cloud).normal_force[p][z];
          if (contact_fields(cloud).normal_force[p].norm() > 0.)
            {
              loaded.push_back(cloud.position[p]);
              q.push_back(f);
            }
        }
    m.loaded = loaded.size();
    if (q.empty())
      return m;

    double     force = 0.;
    Point<dim> centre;
    for (unsigned int k = 0; k < q.size(); ++k)
      {
        force += q[k];
        centre += q[k] * loaded[k];
      }
    centre /= force;
    if (quarter)
      centre = Point<dim>();
    m.force     = copies * force;
    auto radius = [&](const Point<dim> &x) {
      Tensor<1, dim> r = x - centre;
      r[z]             = 0.;
      return r.norm();
    };

    double       moment = 0.;
    unsigned int i_max = 0, i_centre = 0;
    for (unsigned int k = 0; k < q.size(); ++k)
      {
        const double r = radius(loaded[k]);
        moment += q[k] * r * r;
        m.extent = std::max(m.extent, r);
        if (q[k] > q[i_max])
          i_max = k;
        if (r < radius(loaded[i_centre]))
          i_centre = k;
      }
    moment /= force;
    m.half_width =
      (dim == 2) ? 2. * std::sqrt(moment) : std::sqrt(2.5 * moment);

    // tributary length / area of a loaded particle
    auto measure = [&](const unsigned int k) {
      std::vector<Point<dim>> near;
      for (const auto &p : top)
        if (p.distance(loaded[k]) < 0.5 * m.half_width)
          near.push_back(p);
      return voronoi_measure<dim>(loaded[k], near, quarter);
    };
    m.tributary        = measure(i_max);
    m.peak_pressure    = q[i_max] / m.tributary;
    m.central_pressure = q[i_centre] / measure(i_centre);

    const double        a2         = m.half_width * m.half_width;
    double              zone_force = 0., zone_area = 0.;
    std::vector<double> pressure, shape;
    for (unsigned int k = 0; k < q.size(); ++k)
      {
        const double r = radius(loaded[k]);
        if (r < 0.5 * m.half_width)
          {
            const double A = measure(k);
            zone_force += q[k];
            zone_area += A * std::sqrt(1. - r * r / a2);
            pressure.push_back(q[k] / A);
            shape.push_back(std::sqrt(1. - r * r / a2));
          }
      }
    m.fitted_pressure = zone_force / zone_area;
    for (unsigned int k = 0; k < pressure.size(); ++k)
      m.scatter +=
        std::pow(pressure[k] / (m.fitted_pressure * shape[k]) - 1., 2);
    m.scatter = std::sqrt(m.scatter / pressure.size());
    return m;
  }

  template <int dim>
  Hertz
    hertz(const Measured &m)
  {
    const double P = m.force, R = indenter_radius, E = m.star_modulus;
    if (dim == 2)
      {
        const double a = std::sqrt(4. * P * R / (numbers::PI * E));
        return {a, 2. * P / (numbers::PI * a)};
      }
    const double a = std::cbrt(3. * P * R / (4. * E));
    return {a, 3. * P / (2. * numbers::PI * a * a)};
  }

  double
    error(const double value, const double reference)
  {
    return value / reference - 1.;
  }

  template <int dim>
  void
    print(const std::string &name, const Measured &m)
  {
    const Hertz h = hertz<dim>(m);
    std::cout.precision(5);
    std::cout << name << " (" << m.seconds << " s): P " << m.force
              << " (summary " << m.summary_force << ", reaction " << m.reaction
              << "), " << m.loaded << " loaded particles\n"
              << "  a " << m.half_width << " m, Hertz " << h.half_width << ": "
              << 100. * error(m.half_width, h.half_width) << " %; extent "
              << m.extent << " m = " << m.extent / h.half_width << " a\n"
              << "  p0 Hertz " << h.peak_pressure << " Pa; largest node "
              << m.peak_pressure << " ("
              << 100. * error(m.peak_pressure, h.peak_pressure)
              << " %, tributary " << m.tributary << "), central node "
              << m.central_pressure << " ("
              << 100. * error(m.central_pressure, h.peak_pressure)
              << " %), fit r < a/2 " << m.fitted_pressure << " ("
              << 100. * error(m.fitted_pressure, h.peak_pressure)
              << " %, scatter " << 100. * m.scatter << " %)\n";
  }

  /// The checks common to both dimensions (see the file comment).
  template <int dim>
  void
    check_equilibrium_and_extent(const Measured &m)
  {
    const Hertz h = hertz<dim>(m);
    EXPECT_GT(m.loaded, 10u);
    EXPECT_NEAR(m.summary_force, m.force, 1e-6 * m.force);
    EXPECT_NEAR(m.reaction, m.force, 1e-6 * m.force);
    EXPECT_LT(m.extent, 1.3 * h.half_width);
    EXPECT_GT(m.extent, 0.95 * h.half_width);
  }
} // namespace

// Cylinder on a block, plane strain: the example and the coarse mesh.
TEST(ValidationHertz, CylinderOnBlock2D)
{
  const std::string file = source_dir + "/prm/cylinder_on_block_2d.prm";
  const std::string dir  = source_dir + "/tests/validation/";
  const Measured    fine = run<2>(file, {});
  const Measured    coarse =
    run<2>(file,
           {{"Body 1/Mesh file", dir + "hertz_coarse_2d_block.msh"},
            {"Body 2/Mesh file", dir + "hertz_coarse_2d_cylinder.msh"},
            // prior gap 1.0 mm = hf/2 (median spacing 5.0 mm), start at 0.9 mm
            {"Contact/Prior gap", "0.2"},
            {"Body 2/Translation", "0, 0.0009"}});
  print<2>("2D, 1 mm", fine);
  print<2>("2D, 2 mm", coarse);

  const Hertz hf = hertz<2>(fine), hc = hertz<2>(coarse);
  check_equilibrium_and_extent<2>(fine);
  EXPECT_LT(std::abs(error(fine.half_width, hf.half_width)), 0.10);
  EXPECT_LT(std::abs(error(fine.peak_pressure, hf.peak_pressure)), 0.10);
  EXPECT_LT(std::abs(error(fine.fitted_pressure, hf.peak_pressure)), 0.10);
  EXPECT_LT(std::abs(error(fine.half_width, hf.half_width)),
            0.7 * std::abs(error(coarse.half_width, hc.half_width)));
  EXPECT_LT(std::abs(error(fine.peak_pressure, hf.peak_pressure)),
            0.7 * std::abs(error(coarse.peak_pressure, hc.peak_pressure)));
}

// Sphere on a block, 3D quarter model: the example and the coarse mesh.
TEST(ValidationHertz, SphereOnBlock3D)
{
  const std::string file = source_dir + "/prm/sphere_on_block_3d.prm";
  const std::string dir  = source_dir + "/tests/validation/";
  const Measured    fine = run<3>(file, {}, true);
  const Measured    coarse =
    run<3>(file,
           {{"Body 1/Mesh file", dir + "hertz_coarse_3d_block.msh"},
            {"Body 2/Mesh file", dir + "hertz_coarse_3d_sphere.msh"},
            // prior gap 1.0 mm = hf/2 (median spacing 4.6 mm), start at 0.9 mm
            {"Contact/Prior gap", "0.22"},
            {"Body 2/Translation", "0, 0, 0.0009"}},
           true);
  print<3>("3D, 1 mm", fine);
  print<3>("3D, 2 mm", coarse);

  const Hertz hf = hertz<3>(fine), hc = hertz<3>(coarse);
  check_equilibrium_and_extent<3>(fine);
  EXPECT_LT(std::abs(error(fine.half_width, hf.half_width)), 0.10);
  EXPECT_LT(std::abs(error(fine.fitted_pressure, hf.peak_pressure)), 0.10);
  EXPECT_LT(std::abs(error(fine.half_width, hf.half_width)),
            0.7 * std::abs(error(coarse.half_width, hc.half_width)));
  EXPECT_LT(std::abs(error(fine.fitted_pressure, hf.peak_pressure)),
            0.7 * std::abs(error(coarse.fitted_pressure, hc.peak_pressure)));
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
