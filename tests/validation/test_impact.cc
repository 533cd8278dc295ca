// Validation: impact of two elastic bodies (contact, §3, in a dynamic
// run): momentum, interpenetration, separation.
//
// Reference: two equal elastic bodies, one moving at v0 = 1 m/s towards
// the other at rest, head-on, no gravity. The contact forces are internal
// to the pair, so the total momentum m v0 is conserved; the bodies must
// not interpenetrate and must separate again with the relative velocity
// reversed (perfectly elastic: the striker stops and the target leaves at
// v0, restitution 1; the contact duration of two spheres is Hertz's
// 2.87 (m*^2 / (R* E*^2 v0))^(1/5) = 14.1 ms here).
//
// Inputs: tests/validation/impact_2d.prm (two disks R = 0.1 m, spacing
// 0.01 m, 409 particles each, dt = 0.2 ms, 75 steps) and impact_3d.prm
// (two spheres R = 0.1 m, spacing 0.016 m, 1415 particles each, dt =
// 0.5 ms, 40 steps); E = 1e7 Pa, nu = 0.3, rho = 1000 kg/m^3,
// trapezoidal rule. The run is made one step at a time (each step a run
// resumed from the previous step's checkpoint; the result is that of one
// run: the 2D energy at the end, 14.630982 J, is the uninterrupted run's)
// so that the particles can be measured after every step.
//
// Momentum: sum m_p v_p with the lumped masses of a mesh of the particles
// (AlphaShapeMesher with the input's Meshing entries): each element gives
// rho_0 / det F V / (dim + 1) to each of its nodes (F the mean of the
// nodes'). With the consistent P1 mass matrix M of the mechanics,
// sum_I (M v)_I = sum_J m_J v_J with m_J these row sums, so this is the
// momentum of the finite element solution on that mesh. Also reported:
// every particle of a body with the same mass M_b / N_b.
// Interpenetration: the smallest distance between a particle of one body
// and one of the other, after every step, and the number of particles
// that lie inside an element of the other body.
//
// Measured:
//                          2D disks                 3D spheres
//   mass per body          31.3639 kg/m             4.14172 kg
//   contact active         2.8 - 10.4 ms            2.5 - 16.5 ms
//   largest |p - p0|/p0    0.094 % (uniform 0.096)  0.033 % (uniform 0.053)
//   |p - p0|/p0 at the end 0.072 %                  0.026 %
//   closest particles      0.00681 m = 1.36 g^      0.00882 m = 0.95 g^
//     (at t = 0            0.00911 m                0.01178 m)
//   particles inside       0                        0
//   v_x at the end         0.0390, 0.9603 m/s       0.1130, 0.8868 m/s
//   restitution            0.921                    0.774
//   energy change          -6.70 % (15.6819 J ->    -18.8 % (2.07086 J ->
//                          14.6310 J)               1.68224 J)
// (g^: the contact prior gap, 0.00499 m in 2D, 0.00924 m in 3D.) The
// energy is lost during the contact (penalty contact re-detected every
// step, remeshing and stress transfer; the trapezoidal rule itself
// conserves it): in 2D -5.2 % with dt = 0.1 ms and -4.0 % with 0.05 ms;
// a stiffer contact (Penalty factor 3) loses more (-7.7 %), a softer one
// (0.3) less (-4.7 %). In 3D the spheres also leave with opposite lateral
// velocities of 6 % of v0 (body 2: 0.0557, -0.0211 m/s), the lateral
// momentum staying zero: the coarse faceted surfaces (R / h = 6.25) do
// not meet symmetrically about the line of centres. With spacing
// 0.0125 m (2869 particles each, about 3 times the run time) the lateral
// velocity is 1.1 % of v0, the restitution 0.835 and the energy change
// -14.8 %.
//
// Tolerances: momentum within the 1 %, at every step and at the
// end. Energy: no gain above 0.5 %, a loss below 10 % (2D) and 28 % (3D),
// about 1.5 times the measured loss. No interpenetration: the closest particles
// stay above half the prior gap and no particle enters the other body; with
// Contact/Enabled = false (IMPACT_SET='Contact/Enabled=false') the bodies pass
// through each other and this fails (closest particles 0.0011 m = 0.22 g^ in
// 2D, 3.3e-5 m in 3D; 11 and 20 particles inside). Separation: no active
// contact element and no particle with a contact force at the end, the relative
// velocity reversed with a restitution above 0.5 (an elastic impact
// returns most of it; a contact that sticks or dissipates most of the
// energy fails) and the bodies moving apart. That the impact happened at
// all: contact elements became active and the closest distance fell
// below 0.9 times its initial value. Run time: about 5 s (2D) and 40 s
// (3D, 2 cores shared).
#include <pfem/contact/contact.h>
#include <pfem/core/input.h>
#include <pfem/core/particle_cloud.h>
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/postprocess/summaries.h>
#include <pfem/simulator/simulator.h>

#include "validation_common.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace pfem;
using namespace pfem_test;

namespace
{
  constexpr double approach_speed = 1.; // of body 1, m/s, along x

  /// What the test reads off the particles at one time.
  template <int dim>
  struct Sample
  {
    double time = 0.;
    /// sum m_p v_p with the lumped (row-sum) P1 masses of a mesh of the
    /// particles, per body and in all, kg m/s (per m thickness in 2D)
    Tensor<1, dim> momentum[2], total;
    /// sum (M_b / N_b) v_p: every particle of a body the same mass
    Tensor<1, dim> total_uniform;
    double         mass[2] = {0., 0.}; ///< lumped masses summed, kg
    /// smallest distance between a particle of body 1 and one of body 2, m
    double min_distance = std::numeric_limits<double>::max();
    /// particles of one body inside an element of the other
    unsigned int inside = 0;
    /// particles with a contact force
    unsigned int in_contact = 0;
  };

  template <int dim>
  double
    simplex_volume(const std::array<Point<dim>, dim + 1> &x,
                   Tensor<2, dim>                        &jacobian)
  {
    for (unsigned int k = 1; k <= dim; ++k)
      for (unsigned int d = 0; d < dim; ++d)
        jacobian[d][k - 1] = x[k][d] - x[0][d];
    return std::abs(determinant(jacobian)) / (dim == 2 ? 2. : 6.);
  }

  template <int dim>
  Sample<dim>
    measure(const ParticleCloud<dim>    &particles,
            const AlphaShapeMesher<dim> &mesher,
            const std::vector<double>   &density,
            const std::vector<double>   &uniform_mass,
            const double                 time)
  {
    Sample<dim> s;
    s.time = time;
    // the mesh of these particles (the mesher sets flags and normals on
    // its copy)
    ParticleCloud<dim>      cloud    = particles;
    const MeshTopology<dim> topology = mesher.build(cloud);
    const unsigned int      n        = cloud.size();

    // lumped masses: each node of an element carries rho V / (dim + 1),
    // rho = rho_0 / det F (F the mean of the nodes')
    std::vector<double> mass(n, 0.);
    for (unsigned int c = 0; c < topology.cells.size(); ++c)
      {
        const auto                     &cell = topology.cells[c];
        std::array<Point<dim>, dim + 1> x;
        double                          J = 0.;
        for (unsigned int k = 0; k <= dim; ++k)
          {
            x[k] = cloud.position[cell[k]];
            J += determinant(cloud.deformation_gradient[cell[k]]) / (dim + 1);
          }
        Tensor<2, dim> jac;
        const double   m = density[topology.cell_body[c]] / J *
                         simplex_volume<dim>(x, jac) / (dim + 1);
        for (const unsigned int p : cell)
          mass[p] += m;
      }
    // (the contact fields exist once the contact room has run a step)
    const bool with_contact_fields =
      cloud.fields.has(ContactFields<dim>::normal_force_name);
    for (unsigned int p = 0; p < n; ++p)
      {
        const unsigned int b = cloud.body[p];
        s.momentum[b] += mass[p] * cloud.velocity[p];
        s.mass[b] += mass[p];
        if (b < uniform_mass.size())
          s.total_uniform += uniform_mass[b] * cloud.velocity[p];
        if (with_contact_fields &&
            contact_fields(cloud).normal_force[p].norm() > 0.)
          ++s.in_contact;
      }
    s.total = s.momentum[0] + s.momentum[1];

    // closest pair of particles of the two bodies
    std::vector<unsigned int> of[2];
    for (unsigned int p = 0; p < n; ++p)
      of[cloud.body[p]].push_back(p);
    std::vector<double> nearest(n, std::numeric_limits<double>::max());
    for (const unsigned int p : of[0])
      for (const unsigned int q : of[1])
        {
          const double d = cloud.position[p].distance(cloud.position[q]);
          nearest[p]     = std::min(nearest[p], d);
          nearest[q]     = std::min(nearest[q], d);
          s.min_distance = std::min(s.min_distance, d);
        }

    // particles inside an element of the other body (only those near it)
    for (unsigned int c = 0; c < topology.cells.size(); ++c)
      {
        const auto                     &cell = topology.cells[c];
        const unsigned int              b    = topology.cell_body[c];
        std::array<Point<dim>, dim + 1> x;
        double                          reach = 0.;
        for (unsigned int k = 0; k <= dim; ++k)
          {
            x[k]  = cloud.position[cell[k]];
            reach = std::max(reach, cloud.alpha_size[cell[k]]);
          }
        if (nearest[cell[0]] > 3. * reach)
          continue; // far from the other body
        Tensor<2, dim> jac;
        simplex_volume<dim>(x, jac);
        const Tensor<2, dim> inv = invert(jac);
        for (const unsigned int p : of[1 - b])
          {
            if (cloud.position[p].distance(x[0]) > 2. * reach)
              continue;
            const Tensor<1, dim> l   = inv * (cloud.position[p] - x[0]);
            double               sum = 0.;
            bool                 in  = true;
            for (unsigned int d = 0; d < dim; ++d)
              {
                in = in && l[d] > 0.;
                sum += l[d];
              }
            if (in && sum < 1.)
              ++s.inside;
          }
      }
    return s;
  }

  template <int dim>
  struct Impact
  {
    std::vector<Sample<dim>> samples; ///< t = 0 and after every step
    double                   prior_gap      = 0.; ///< from the alpha sizes
    double                   printed_gap    = 0.; ///< by the run, m
    double                   initial_energy = 0.; ///< total, J
    double                   final_energy   = 0.; ///< total, J
    unsigned int             final_active   = 0;  ///< contact elements
    unsigned int             most_active    = 0;  ///< over the steps
    double                   contact_start = -1., contact_end = -1.;
    unsigned int             n_particles[2] = {0, 0};
    double                   seconds        = 0.;
  };

  /// Runs the input one step at a time (each step a run resumed from the
  /// previous one's checkpoint) and measures the particles after each.
  template <int dim>
  Impact<dim>
    run_impact(const std::string &file)
  {
    const auto        start    = std::chrono::steady_clock::now();
    const InputLayout layout   = read_input_layout(file);
    auto              make_prm = [&](ParameterHandler &prm) {
      declare_all_parameters(prm, layout);
      prm.parse_input(file);
      set_entry(prm, "Checkpoint/Interval", "1");
      // IMPACT_SET='Entry/path=value|...' overrides entries (to see the
      // test fail: 'Contact/Enabled=false')
      if (const char *extra = std::getenv("IMPACT_SET"))
        {
          std::stringstream s(extra);
          std::string       item;
          while (std::getline(s, item, '|'))
            {
              const auto eq = item.find('=');
              set_entry(prm, item.substr(0, eq), item.substr(eq + 1));
            }
        }
    };

    ParameterHandler prm;
    make_prm(prm);
    const double      dt        = std::stod(get_entry(prm, "Time/Time step"));
    const double      end_time  = std::stod(get_entry(prm, "Time/End time"));
    const std::string directory = get_entry(prm, "Output/Directory");
    const std::string csv_file =
      directory + "/" + get_entry(prm, "Output/Base name") + ".csv";
    const unsigned int  n_steps = std::lround(end_time / dt);
    std::vector<double> density;
    for (unsigned int b = 1; b <= 2; ++b)
      density.push_back(std::stod(
        get_entry(prm, "Body " + std::to_string(b) + "/Material/Density")));
    AlphaShapeMesher<dim> mesher;
    AlphaShapeMesher<dim>::table().parse(prm, "Meshing", mesher);
    std::filesystem::remove_all(directory);

    Impact<dim>         result;
    std::vector<double> uniform_mass;
    for (unsigned int k = 0; k <= n_steps; ++k)
      {
        ParameterHandler step_prm;
        make_prm(step_prm);
        const double t = k * dt;
        set_entry(step_prm,
                  "Time/End time",
                  std::to_string(k == 0 ? dt : t)); // (k = 0: setup only)
        std::ostringstream log;
        Simulator<dim> simulator(MPI_COMM_WORLD, step_prm, layout, ".", log);
        simulator.setup();
        if (k == 0)
          {
            // t = 0: the particles as generated
            const auto &cloud = simulator.particles();
            for (unsigned int p = 0; p < cloud.size(); ++p)
              ++result.n_particles[cloud.body[p]];
            // the prior gap as Contact::setup_bodies measures it: the
            // factor times the smaller median alpha size of the bodies
            std::vector<double> h[2];
            for (unsigned int p = 0; p < cloud.size(); ++p)
              if (cloud.alpha_size[p] > 0.)
                h[cloud.body[p]].push_back(cloud.alpha_size[p]);
            double median[2];
            for (unsigned int b = 0; b < 2; ++b)
              {
                auto mid = h[b].begin() + h[b].size() / 2;
                std::nth_element(h[b].begin(), mid, h[b].end());
                median[b] = *mid;
              }
            result.prior_gap =
              std::stod(get_entry(step_prm, "Contact/Prior gap")) *
              std::min(median[0], median[1]);
            const Sample<dim> s0 = measure<dim>(cloud, mesher, density, {}, 0.);
            for (unsigned int b = 0; b < 2; ++b)
              uniform_mass.push_back(s0.mass[b] / result.n_particles[b]);
            result.samples.push_back(
              measure<dim>(cloud, mesher, density, uniform_mass, 0.));
            continue;
          }
        if (k > 1)
          simulator.resume_from_newest_checkpoint();
        const RunSummary<dim> summary = simulator.run();
        if (k == 1)
          {
            const std::string text = log.str();
            const std::string key  = "contact prior gap: bodies 1-2 ";
            const auto        at   = text.find(key);
            if (at != std::string::npos)
              result.printed_gap = std::stod(text.substr(at + key.size()));
          }
        result.initial_energy = summary_energy(summary).initial_total_energy;
        result.samples.push_back(measure<dim>(
          simulator.particles(), mesher, density, uniform_mass, t));
      }

    const Csv csv = read_csv(csv_file);
    EXPECT_EQ(csv.rows.size(), n_steps);
    const unsigned int time  = csv.column("time");
    const unsigned int total = csv.column("total_energy");
    // (no contact columns when Contact/Enabled is false)
    const bool with_contact =
      std::count(csv.header.begin(), csv.header.end(), "contact_active") > 0;
    const unsigned int active =
      with_contact ? csv.column("contact_active") : time;
    for (const auto &row : csv.rows)
      {
        const unsigned int a = with_contact ? row[active] : 0;
        result.most_active   = std::max(result.most_active, a);
        if (a > 0 && result.contact_start < 0.)
          result.contact_start = row[time];
        if (a > 0)
          result.contact_end = row[time];
      }
    result.final_energy = csv.rows.back()[total];
    result.final_active = with_contact ? csv.rows.back()[active] : 0;
    result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
    return result;
  }

  template <int dim>
  void
    check_impact(const std::string &name, const double max_energy_loss)
  {
    const std::string file =
      std::string(PFEM_SOURCE_DIR) + "/tests/validation/" + name + ".prm";
    const Impact<dim>  r  = run_impact<dim>(file);
    const Sample<dim> &s0 = r.samples.front();
    const Sample<dim> &s1 = r.samples.back();

    const double p0    = s0.total.norm();
    double       worst = 0., worst_uniform = 0., worst_time = 0.;
    double closest = std::numeric_limits<double>::max(), closest_time = 0.;
    unsigned int inside = 0;
    for (const auto &s : r.samples)
      {
        const double e = (s.total - s0.total).norm() / p0;
        if (e > worst)
          {
            worst      = e;
            worst_time = s.time;
          }
        worst_uniform =
          std::max(worst_uniform,
                   (s.total_uniform - s0.total_uniform).norm() / p0);
        if (s.min_distance < closest)
          {
            closest      = s.min_distance;
            closest_time = s.time;
          }
        inside = std::max(inside, s.inside);
      }
    const Tensor<1, dim> v1          = s1.momentum[0] / s1.mass[0];
    const Tensor<1, dim> v2          = s1.momentum[1] / s1.mass[1];
    const double         restitution = (v2[0] - v1[0]) / approach_speed;
    const Sample<dim>   &before_last = r.samples[r.samples.size() - 2];

    std::cout.precision(6);
    std::cout << name << ": " << r.n_particles[0] << " + " << r.n_particles[1]
              << " particles, " << r.samples.size() - 1 << " steps, "
              << r.seconds << " s; prior gap " << r.prior_gap << " m (printed "
              << r.printed_gap << " m)\n"
              << "  mass " << s0.mass[0] << " + " << s0.mass[1]
              << " kg; momentum at t = 0 " << s0.total << ", at the end "
              << s1.total << " (lumped), " << s1.total_uniform
              << " (uniform)\n  largest momentum change " << 100. * worst
              << " % of |p0| (t = " << worst_time << " s; uniform masses "
              << 100. * worst_uniform << " %), at the end "
              << 100. * (s1.total - s0.total).norm() / p0 << " %\n"
              << "  contact from t = " << r.contact_start << " to "
              << r.contact_end << " s, at most " << r.most_active
              << " active elements, " << r.final_active << " at the end\n"
              << "  closest particles of the two bodies " << closest
              << " m at t = " << closest_time << " s (" << closest / r.prior_gap
              << " prior gaps; at t = 0 " << s0.min_distance
              << " m), particles inside the other body " << inside
              << "\n  velocities at the end: body 1 " << v1 << ", body 2 " << v2
              << " m/s; restitution " << restitution << "\n  energy "
              << r.initial_energy << " J at t = 0, " << r.final_energy
              << " J at the end ("
              << 100. * (r.final_energy / r.initial_energy - 1.) << " %)\n";

    EXPECT_NEAR(r.printed_gap, r.prior_gap, 1e-6 * r.prior_gap);
    // the impact happened: contact became active and closed the gap
    EXPECT_GT(r.most_active, 0u);
    EXPECT_LT(closest, 0.9 * s0.min_distance);
    // momentum: the 1 %, at every step and at the end
    EXPECT_LT(worst, 0.01);
    EXPECT_LT((s1.total - s0.total).norm() / p0, 0.01);
    // no interpenetration
    EXPECT_GT(closest, 0.5 * r.prior_gap);
    EXPECT_EQ(inside, 0u);
    // separated: contact open again, the relative velocity reversed and
    // the bodies moving apart
    EXPECT_EQ(r.final_active, 0u);
    EXPECT_EQ(s1.in_contact, 0u);
    EXPECT_GT(restitution, 0.5);
    EXPECT_GT(s1.min_distance, before_last.min_distance);
    // energy: the trapezoidal rule conserves it and penalty contact can only
    // dissipate, so the total must not grow (beyond 0.5 %, an instability
    // would gain much more); the loss stays below max_energy_loss, about
    // 1.5 times the measured one (6.70 % in 2D, 18.8 % in 3D), so that a
    // contact that dissipates twice as much fails
    const double change = r.final_energy / r.initial_energy - 1.;
    EXPECT_LT(change, 0.005);
    EXPECT_GT(change, -max_energy_loss);
  }
} // namespace

TEST(ValidationImpact, Disks2D)
{
  check_impact<2>("impact_2d", 0.10);
}

TEST(ValidationImpact, Spheres3D)
{
  check_impact<3>("impact_3d", 0.28);
}

int
  main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
