// The wear and excavation laws of §4 (Eqs. 22-29).
#include <pfem/excavation/release_marks.h>
#include <pfem/excavation/wear_laws.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pfem
{
  namespace
  {
    [[noreturn]] void
      bad(const std::string &what, const double value, const std::string &why)
    {
      std::ostringstream s;
      s << what << " = " << value << " " << why;
      throw std::invalid_argument(s.str());
    }
  } // namespace

  double
    drag_pick_coefficient(const double clearance_angle_deg,
                          const double rake_angle_deg)
  {
    // theta = beta + alpha, the mean clearance plus rake angle of the bits
    const double theta = clearance_angle_deg + rake_angle_deg;
    if (!(theta >= 0. && theta < 90.))
      bad("clearance angle + rake angle", theta, "must lie in [0, 90) degrees");
    return std::tan(theta * M_PI / 180.) / M_PI;
  }

  double
    disc_cutter_coefficient(const double penetration_coefficient,
                            const double edge_width,
                            const double spacing)
  {
    if (!(penetration_coefficient > 0.))
      bad("penetration coefficient k_p",
          penetration_coefficient,
          "must be > 0");
    if (!(edge_width >= 0.))
      bad("edge width", edge_width, "must be >= 0 (m)");
    if (!(spacing >= 0.))
      bad("cutter spacing", spacing, "must be >= 0 (m)");
    // Eq. (26) with w and s in m; see doc/theory.md §4.2 for the check of
    // the units against a 17-inch disc
    return penetration_coefficient * (edge_width + spacing) / 1e3;
  }

  double
    damage_amplification(const double damage, const double damage_cap)
  {
    // Eq. (28) is singular at d = 1: the cap keeps the rate finite (a
    // particle at d = 1 on the surface is released by the damage module)
    const double d = std::clamp(damage, 0., damage_cap);
    return 1. / (1. - d);
  }

  VolumeLossLaw::VolumeLossLaw(const std::string &name,
                               const std::string &equation,
                               const double       coefficient,
                               const double       strength,
                               const double       factor,
                               const bool         coupling)
      : law_name(name)
      , law_equation(equation)
      , K(coefficient)
      , S(strength)
      , acceleration_factor(factor)
      , damage_coupling(coupling)
  {
    if (!(coefficient >= 0.))
      bad(name + " coefficient", coefficient, "must be >= 0");
    if (!(strength > 0.))
      bad(name + " strength", strength, "must be > 0 (Pa)");
    if (!(factor > 0.))
      bad(name + " acceleration factor", factor, "must be > 0");
  }

  double
    VolumeLossLaw::volume_loss(const double normal_force,
                               const double sliding_speed,
                               const double dt,
                               const double damage,
                               const double damage_cap) const
  {
    return volume_loss_at_power(
      std::abs(normal_force) * std::abs(sliding_speed), dt, damage, damage_cap);
  }

  double
    VolumeLossLaw::volume_loss_at_power(const double slip_power,
                                        const double dt,
                                        const double damage,
                                        const double damage_cap) const
  {
    // Eq. (27); Eqs. (28)-(29) for the excavation laws
    double dV = acceleration_factor * K * std::abs(slip_power) * dt / S;
    if (damage_coupling)
      dV *= damage_amplification(damage, damage_cap);
    return dV;
  }

  std::vector<std::string>
    excavation_law_names()
  {
    return {"drag pick", "disc cutter"};
  }

  std::unique_ptr<VolumeLossLaw>
    create_excavation_law(const std::string &name,
                          const double       coefficient,
                          const double       strength,
                          const double       acceleration_factor)
  {
    if (!(coefficient > 0.))
      bad(name + " coefficient", coefficient, "must be > 0");
    // the two laws differ only in the paper's equations they cite
    const char *equations = name == "drag pick" ? "Eqs. (23), (24), (27)-(29)" :
                            name == "disc cutter" ? "Eqs. (25)-(29)" :
                                                    nullptr;
    if (equations != nullptr)
      return std::make_unique<VolumeLossLaw>(
        name, equations, coefficient, strength, acceleration_factor, true);
    throw std::invalid_argument("'" + name +
                                "' is not an excavation law; known: drag "
                                "pick, disc cutter");
  }

  std::unique_ptr<VolumeLossLaw>
    create_archard_law(const double wear_coefficient,
                       const double hardness,
                       const double acceleration_factor)
  {
    return std::make_unique<VolumeLossLaw>("Archard",
                                           "Eqs. (22), (27)",
                                           wear_coefficient,
                                           hardness,
                                           acceleration_factor,
                                           false);
  }

  template <int dim>
  std::vector<unsigned int>
    volume_released_particles(const ParticleCloud<dim>  &cloud,
                              const std::vector<double> &tributary,
                              const std::vector<double> &loss)
  {
    const auto &excavated =
      ReleaseMarks<dim>::get(cloud, ReleaseMarks<dim>::excavated_name);
    const auto &damage_released =
      ReleaseMarks<dim>::get(cloud, ReleaseMarks<dim>::damage_released_name);
    std::vector<unsigned int> released;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if (cloud.has_flag(p, ParticleFlags::free_surface) &&
          !cloud.has_flag(p, ParticleFlags::prescribed) && excavated[p] == 0 &&
          damage_released[p] == 0 && tributary[p] > 0. &&
          loss[p] >= tributary[p])
        released.push_back(p);
    return released;
  }

  template <int dim>
  double
    released_mass(const ParticleCloud<dim> &cloud,
                  const unsigned int        p,
                  const double              reference_density,
                  const double              tributary)
  {
    return reference_density * tributary /
           std::abs(determinant(cloud.deformation_gradient[p]));
  }

  template std::vector<unsigned int>
    volume_released_particles(const ParticleCloud<2> &,
                              const std::vector<double> &,
                              const std::vector<double> &);
  template std::vector<unsigned int>
    volume_released_particles(const ParticleCloud<3> &,
                              const std::vector<double> &,
                              const std::vector<double> &);
  template double
    released_mass(const ParticleCloud<2> &,
                  const unsigned int,
                  const double,
                  const double);
  template double
    released_mass(const ParticleCloud<3> &,
                  const unsigned int,
                  const double,
                  const double);
} // namespace pfem
