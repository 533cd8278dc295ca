// Validation: self-contact (Box 3). An elastic ring squeezed flat until its
// inner surfaces meet must not let them pass through or weld together.
//
// The ring: an annulus (inner radius 0.4 m, outer 0.5 m, spacing 0.025 m:
// 681 particles, 4 layers over the wall; plane strain, Neo-Hookean,
// E = 1e6 Pa, nu = 0.3). The particles of its top (|x| <= 0.15, y >= 0.44)
// are pushed down by 0.8 m (ramped, 100 quasi-static steps), those of its
// bottom are fixed. Without contact the inner surfaces, 0.8 m apart at
// x = 0, would meet at the end; with it, they come to rest a little
// closer than the prior gap g^ = 0.5 times the median alpha size of the
// ring (0.0122 m; J^n < 1 where they press). They first touch at
// |x| = 0.12 to 0.17 m (below the edges of the pushed patch) at t = 0.96 s
// (6 active elements); the contact zone then spreads over |x| < 0.2 m.
//
// Checked (self-contact on):
//   - at every step the monitored particles of the upper inner surface
//     (at x = 0 and at x = +-0.12 m, where the contact starts) stay above
//     their partners on the lower inner surface by more than g^ / 2
//     (measured minimum over the run 0.0100 m = 0.82 g^);
//   - at the end, along |x| < 0.15 m, every particle of the upper inner
//     surface lies above the lower inner surface (linear between its
//     particles) by between g^ / 2 and g^: measured 0.00957 to 0.0109 m,
//     i.e. 0.78 g^ to 0.89 g^ (below g^: every one of them is in contact);
//   - the 20 inner-surface particles in |x| < 0.15 m are all in contact
//     (contact_status slip, the pair being frictionless), and the last
//     step's contact elements are all self-contact elements (CSV
//     self_contact_elements = contact_elements = 28, contact_active 24);
//   - no welding: the body keeps all its 681 particles and its 1135
//     elements at every step (a triangulation of the annulus with fixed
//     boundary particles has a fixed number of triangles; an element
//     bridging the gap changes it, and a released particle the particles).
// The bounds g^ / 2 and g^ hold the measured 0.78 g^ to 0.89 g^ with a
// margin; an interpenetration of 0.3 g^ (4 mm) fails them.
//
// The same run with Contact/Self contact = false shows that this can fail:
// the surfaces cross (at the end the upper inner surface lies 0.0050 m
// below the lower one at x = 0.063 m; along |x| < 0.15 m the separation
// runs from -0.41 g^ to +0.38 g^), 2 particles are released where the
// surfaces meet and the body gains 7 elements across the gap (1142): the
// surfaces weld. That run is the second test, which checks that the first
// test's criterion fails there.
//
// Run time: about 3 s each.
#include <pfem/contact/contact.h>
#include <pfem/core/input.h>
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
  constexpr double inner_radius = 0.4;
  constexpr double outer_radius = 0.5;
  constexpr double squeeze      = 0.8; ///< downward displacement of the top
  /// Monitor points: pairs (upper, lower) on the inner surface at x = 0
  /// and x = +-0.12 (the particles nearest to them are monitored).
  const std::vector<Point<2>> monitor_points = {Point<2>(0., 0.4),
                                                Point<2>(0., -0.4),
                                                Point<2>(0.1165, 0.3827),
                                                Point<2>(0.1165, -0.3827),
                                                Point<2>(-0.1165, 0.3827),
                                                Point<2>(-0.1165, -0.3827)};

  std::string
    input(const bool self_contact, const std::string &name)
  {
    std::ostringstream s;
    s.precision(17);
    s << "set Dimension = 2\n"
         "set Number of bodies = 1\n"
         "set Number of boundary conditions = 2\n"
         "subsection Time\n"
         "  set End time = 1\n"
         "  set Time step = 0.01\n"
         "end\n"
         "subsection Time integration\n"
         "  set Quasi-static = true\n"
         "end\n"
         "subsection Contact\n"
         "  set Self contact = "
      << (self_contact ? "true" : "false")
      << "\n"
         "end\n"
         "subsection Body 1\n"
         "  set Name = ring\n"
         "  set Geometry = annulus\n"
         "  set Center = 0, 0\n"
         "  set Inner radius = "
      << inner_radius
      << "\n"
         "  set Radius = "
      << outer_radius
      << "\n"
         "  set Spacing = 0.025\n"
         "  subsection Material\n"
         "    set Model = Neo-Hookean\n"
         "    set Young's modulus = 1e6\n"
         "    set Poisson's ratio = 0.3\n"
         "    set Density = 1000\n"
         "  end\n"
         "end\n"
         "subsection Boundary condition 1\n"
         "  set Type = fixed\n"
         "  set Body = ring\n"
         "  set Region = box(-0.15, -0.55; 0.15, -0.44)\n"
         "end\n"
         "subsection Boundary condition 2\n"
         "  set Type = displacement\n"
         "  set Body = ring\n"
         "  set Region = box(-0.15, 0.44; 0.15, 0.55)\n"
         "  set Value = 0, "
      << -squeeze
      << "\n"
         "  set Ramp time = 1\n"
         "end\n"
         "subsection Monitor\n"
         "  set Points = ";
    for (unsigned int k = 0; k < monitor_points.size(); ++k)
      s << (k > 0 ? "; " : "") << monitor_points[k][0] << ", "
        << monitor_points[k][1];
    s << "\n"
         "end\n"
         "subsection Output\n"
         "  set Directory = results\n"
         "  set Base name = "
      << name
      << "\n"
         "  set Write VTU = false\n"
         "  set Progress = false\n"
         "end\n";
    return s.str();
  }

  /// All rows of a CSV file, column -> value.
  std::vector<std::map<std::string, double>>
    read_csv(const std::string &file)
  {
    std::ifstream                              in(file);
    std::string                                header, line;
    std::vector<std::map<std::string, double>> rows;
    std::getline(in, header);
    while (std::getline(in, line))
      {
        if (line.empty())
          continue;
        std::map<std::string, double> row;
        std::stringstream             h(header), v(line);
        std::string                   name, value;
        while (std::getline(h, name, ',') && std::getline(v, value, ','))
          row[name] = std::stod(value);
        rows.push_back(row);
      }
    return rows;
  }

  struct Outcome
  {
    double prior_gap = 0.; ///< g^ of the ring, m
    /// Over the run, the smallest y_upper - y_lower of the monitored pairs.
    double min_monitor_separation = 1e300;
    /// At the end, along |x| < 0.15: the smallest and largest height of
    /// the upper inner surface above the lower one, m.
    double       min_separation = 1e300, max_separation = -1e300;
    unsigned int n_window = 0, n_window_open = 0; ///< inner particles there
    unsigned int initial_particles = 0, initial_elements = 0;
    unsigned int max_elements = 0, min_elements = ~0u;
    unsigned int min_particles         = ~0u;
    double       self_contact_elements = 0., contact_elements = 0.,
           contact_active = 0.;
  };

  Outcome
    squeeze_ring(const bool self_contact)
  {
    const std::string name =
      self_contact ? "self_contact_ring" : "self_contact_ring_off";
    InputLayout layout;
    layout.dimension    = 2;
    layout.n_bodies     = 1;
    layout.n_conditions = 2;
    ParameterHandler prm;
    declare_all_parameters(prm, layout);
    prm.parse_input_from_string(input(self_contact, name));
    std::ostringstream log;
    Simulator<2>       simulator(MPI_COMM_WORLD, prm, layout, ".", log);
    simulator.setup();

    Outcome o;
    // the prior gap (Contact/Prior gap 0.5 times the median alpha size)
    // and the initial positions of the monitored particles
    std::array<Point<2>, 6> monitored;
    {
      const auto         &cloud = simulator.particles();
      std::vector<double> h(cloud.alpha_size.begin(), cloud.alpha_size.end());
      auto                mid = h.begin() + h.size() / 2;
      std::nth_element(h.begin(), mid, h.end());
      o.prior_gap         = 0.5 * *mid;
      o.initial_particles = cloud.size();
      for (unsigned int k = 0; k < monitor_points.size(); ++k)
        {
          double best = 1e300;
          for (unsigned int p = 0; p < cloud.size(); ++p)
            if (cloud.position[p].distance(monitor_points[k]) < best)
              {
                best         = cloud.position[p].distance(monitor_points[k]);
                monitored[k] = cloud.position[p];
              }
          // on the inner surface
          EXPECT_NEAR(monitored[k].norm(), inner_radius, 1e-9);
        }
    }
    const RunSummary<2> summary = simulator.run();
    std::cout << log.str();
    EXPECT_EQ(summary.step_cuts, 0u);
    EXPECT_NEAR(summary.final_time, 1., 1e-12);

    // history: monitored pairs, particles and elements at every step
    const auto rows = read_csv("results/" + name + ".csv");
    EXPECT_EQ(rows.size(), 100u);
    if (!rows.empty())
      o.initial_elements = rows.front().at("elements");
    for (const auto &row : rows)
      {
        for (unsigned int k = 0; k < monitored.size(); k += 2)
          {
            const auto   m = std::to_string(k + 1), n = std::to_string(k + 2);
            const double y_upper =
              monitored[k][1] + row.at("monitor_" + m + "_uy");
            const double y_lower =
              monitored[k + 1][1] + row.at("monitor_" + n + "_uy");
            o.min_monitor_separation =
              std::min(o.min_monitor_separation, y_upper - y_lower);
          }
        o.max_elements =
          std::max<unsigned int>(o.max_elements, row.at("elements"));
        o.min_elements =
          std::min<unsigned int>(o.min_elements, row.at("elements"));
        o.min_particles =
          std::min<unsigned int>(o.min_particles, row.at("particles"));
      }
    if (!rows.empty())
      {
        o.self_contact_elements = rows.back().at("self_contact_elements");
        o.contact_elements      = rows.back().at("contact_elements");
        o.contact_active        = rows.back().at("contact_active");
      }

    // the end: the upper inner surface above the lower one along |x| < 0.15
    const auto                            &cloud = simulator.particles();
    std::vector<std::pair<double, double>> lower; // current (x, y)
    std::vector<Point<2>>                  upper; // current x
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if (std::abs(cloud.initial_position[p].norm() - inner_radius) < 1e-9)
        {
          if (cloud.initial_position[p][1] < 0.)
            lower.emplace_back(cloud.position[p][0], cloud.position[p][1]);
          else
            upper.push_back(cloud.position[p]);
          if (std::abs(cloud.position[p][0]) < 0.15)
            {
              ++o.n_window;
              if (contact_fields(cloud).status[p] == ContactStatus::open)
                ++o.n_window_open;
            }
        }
    std::sort(lower.begin(), lower.end());
    for (const auto &x : upper)
      {
        if (std::abs(x[0]) >= 0.15)
          continue;
        for (unsigned int k = 0; k + 1 < lower.size(); ++k)
          if (lower[k].first <= x[0] && x[0] <= lower[k + 1].first)
            {
              const double t =
                (x[0] - lower[k].first) / (lower[k + 1].first - lower[k].first);
              const double y =
                lower[k].second + t * (lower[k + 1].second - lower[k].second);
              o.min_separation = std::min(o.min_separation, x[1] - y);
              o.max_separation = std::max(o.max_separation, x[1] - y);
              break;
            }
      }

    std::cout << name << ": prior gap " << o.prior_gap
              << " m; monitored pairs, smallest separation over the run "
              << o.min_monitor_separation << " m; at the end along |x| < "
              << "0.15: separation " << o.min_separation << " to "
              << o.max_separation << " m (" << o.min_separation / o.prior_gap
              << " to " << o.max_separation / o.prior_gap << " g^), "
              << o.n_window << " inner particles there, " << o.n_window_open
              << " not in contact; elements " << o.min_elements << " to "
              << o.max_elements << " (initial " << o.initial_elements
              << "), particles down to " << o.min_particles << " of "
              << o.initial_particles
              << "; last step: " << o.self_contact_elements
              << " self-contact of " << o.contact_elements
              << " contact elements, " << o.contact_active << " active\n";
    return o;
  }
} // namespace

TEST(ValidationSelfContact, SqueezedRingSurfacesDoNotPenetrate)
{
  const Outcome o = squeeze_ring(true);
  ASSERT_GT(o.prior_gap, 0.);
  EXPECT_GT(o.min_monitor_separation, 0.5 * o.prior_gap);
  EXPECT_GT(o.min_separation, 0.5 * o.prior_gap);
  EXPECT_LT(o.max_separation, o.prior_gap);
  EXPECT_GE(o.n_window, 20u);
  EXPECT_EQ(o.n_window_open, 0u);
  EXPECT_GT(o.contact_active, 0.);
  EXPECT_EQ(o.self_contact_elements, o.contact_elements);
  EXPECT_EQ(o.min_elements, o.initial_elements);
  EXPECT_EQ(o.max_elements, o.initial_elements);
  EXPECT_EQ(o.min_particles, o.initial_particles);
}

// Self contact off: the first test's criterion must fail (the surfaces
// cross; measured -0.0050 m at the end). The monitored pairs are not
// checked here: a monitored particle may be released (its displacement then
// reads zero).
TEST(ValidationSelfContact, WithoutSelfContactTheSurfacesCross)
{
  const Outcome o = squeeze_ring(false);
  EXPECT_LT(o.min_separation, 0.);
  EXPECT_EQ(o.contact_active, 0.);
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
