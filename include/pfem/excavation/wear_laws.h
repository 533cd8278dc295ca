// §4: the laws that turn contact into lost volume. Every law has the
// incremental form of Eq. (27),
//
//   dV = f K |F_N| |v_t| dt / S,
//
// with F_N v_t the contact's slip power on a surface particle (each contact
// element's normal force times its slip speed, shared by the particles of
// each side: ContactFields::slip_power), K a dimensionless
// coefficient, S a strength (Pa) and f the acceleration factor (1: the
// physical rate). They differ in what K and S are:
//   Archard abrasive wear, Eq. (22):  K = k_abr, S = H    (the worn body's)
//   drag pick, Eqs. (23)-(24):        K = K_dp,  S = H_dp (the rock's)
//   disc cutter, Eqs. (25)-(26):      K = K_d,   S = UCS  (the rock's)
// and the excavation laws (pick, disc) are divided by 1 - d when the rock
// carries damage d (Eq. 28-29).
#pragma once

#include <pfem/core/particle_cloud.h>

#include <memory>
#include <string>
#include <vector>

namespace pfem
{
  /// Eq. (24): K_dp = tan(beta + alpha) / pi from the mean clearance and rake
  /// angles of the picks, degrees. Throws std::invalid_argument unless
  /// 0 <= beta + alpha < 90.
  double
    drag_pick_coefficient(const double clearance_angle_deg,
                          const double rake_angle_deg);

  /// Eq. (26): K_d = k_p (w + s) / 10^3 from the mean disc edge width w and
  /// the mean cutter spacing s, both in m (k_p = 3940 for hard rock). The
  /// 17-inch check of doc/theory.md §4.2 fixes the units. Throws
  /// std::invalid_argument for a negative input.
  double
    disc_cutter_coefficient(const double penetration_coefficient,
                            const double edge_width,
                            const double spacing);

  /// Eq. (28): 1 / (1 - d) with d capped at damage_cap < 1.
  double
    damage_amplification(const double damage, const double damage_cap);

  /// One law of the form of Eq. (27).
  class VolumeLossLaw
  {
  public:
    VolumeLossLaw(const std::string &name,
                  const std::string &equation,
                  const double       coefficient,
                  const double       strength,
                  const double       acceleration_factor,
                  const bool         damage_coupling);

    /// Eq. (27): the volume lost over dt at a normal force |F_N| (N, N/m in
    /// 2D) and a sliding speed |v_t| (m/s), by a particle of damage d (only
    /// read when the law couples to damage), m^dim (m^2 per m in 2D).
    double
      volume_loss(const double normal_force,
                  const double sliding_speed,
                  const double dt,
                  const double damage     = 0.,
                  const double damage_cap = 0.99) const;

    /// Eq. (27) with F_N v_t given as one number, the contact's slip
    /// power on the particle (ContactFields::slip_power, W; W/m in 2D).
    double
      volume_loss_at_power(const double slip_power,
                           const double dt,
                           const double damage     = 0.,
                           const double damage_cap = 0.99) const;

    /// The loss the same contact causes at the physical rate (factor 1).
    double
      physical_volume_loss(const double simulated_loss) const
    {
      return simulated_loss / acceleration_factor;
    }

    const std::string &
      name() const
    {
      return law_name;
    }
    /// The paper's equations the law codes, e.g. "Eq. (22)".
    const std::string &
      equation() const
    {
      return law_equation;
    }
    double
      coefficient() const
    {
      return K;
    }
    double
      strength() const
    {
      return S;
    }
    double
      acceleration() const
    {
      return acceleration_factor;
    }
    bool
      couples_to_damage() const
    {
      return damage_coupling;
    }

  private:
    std::string law_name, law_equation;
    double      K, S, acceleration_factor;
    bool        damage_coupling;
  };

  /// The excavation laws a tool may carry, by input name.
  std::vector<std::string>
    excavation_law_names();

  /// A tool's excavation law by name ("drag pick" or "disc cutter").
  /// Throws std::invalid_argument for an unknown name or a coefficient,
  /// strength or factor that is not positive.
  std::unique_ptr<VolumeLossLaw>
    create_excavation_law(const std::string &name,
                          const double       coefficient,
                          const double       strength,
                          const double       acceleration_factor);

  /// A material's Archard law, Eq. (22). Throws std::invalid_argument for
  /// a non-positive hardness or factor.
  std::unique_ptr<VolumeLossLaw>
    create_archard_law(const double wear_coefficient,
                       const double hardness,
                       const double acceleration_factor);

  /// Fig. 15: the particles whose lost volume (loss, m^dim) reached their
  /// share of the body (tributary, m^dim, from tributary_volumes) at the end
  /// of a step: on the free surface, not prescribed, not leaving already
  /// (excavated or damage released: the ReleaseMarks, which must be
  /// declared on the cloud), with a positive share. Increasing indices.
  template <int dim>
  std::vector<unsigned int>
    volume_released_particles(const ParticleCloud<dim>  &cloud,
                              const std::vector<double> &tributary,
                              const std::vector<double> &loss);

  /// The mass a released particle takes with it: rho_0 times its reference
  /// volume, its share of the current volume divided by det F, kg (kg/m in
  /// 2D).
  template <int dim>
  double
    released_mass(const ParticleCloud<dim> &cloud,
                  const unsigned int        p,
                  const double              reference_density,
                  const double              tributary);
} // namespace pfem
