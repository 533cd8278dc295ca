// The closed-form models of rock cutting by one tool that pfem's cutting
// runs are checked against (issue 30; doc/validation.md, "Cutting"): a
// chisel (drag) pick in plane strain by Evans (tensile breakage) and by
// Nishimatsu (shear breakage), and a disc cutter by the CSM model of the
// Colorado School of Mines. SI units throughout (m, Pa, N, rad); the 2D
// forces are per metre of tool width.
#pragma once

namespace pfem
{
  /// Mohr-Coulomb strengths from cohesion c (Pa) and friction angle phi
  /// (rad): UCS = 2 c cos phi / (1 - sin phi), and the tensile strength
  /// of the same envelope, 2 c cos phi / (1 + sin phi).
  struct MohrCoulombStrengths
  {
    double compressive = 0.;
    double tensile     = 0.;
  };
  MohrCoulombStrengths
    mohr_coulomb_strengths(const double cohesion, const double friction_angle);

  /// Evans' tensile breakage model of a chisel: the peak cutting force
  /// per metre of width at depth of cut d (m), rake angle alpha (rad) and
  /// tensile strength sigma_t (Pa),
  ///   F_c = 2 sigma_t d sin(theta) / (1 - sin(theta)),
  ///   theta = (pi/2 - alpha) / 2,
  /// the form usually quoted with the rake angle (Evans' own angle is the
  /// half wedge angle of a symmetric chisel). Linear in d. Throws
  /// std::invalid_argument outside d > 0, sigma_t > 0, 0 <= alpha < pi/2.
  double
    evans_cutting_force(const double tensile_strength,
                        const double depth_of_cut,
                        const double rake_angle);

  /// Nishimatsu's shear breakage model of a chisel: the peak cutting force
  /// per metre of width,
  ///   F_c = 2 c d cos(phi) cos(i - alpha)
  ///         / ((n + 1) (1 - sin(phi - alpha + i))),
  ///   n = 11.3 - 0.18 alpha (alpha in degrees),
  /// with c the cohesion (the shear strength, Pa), phi the rock's friction
  /// angle and i the rock-tool friction angle (atan of the friction
  /// coefficient), rad. Linear in d. Throws std::invalid_argument outside
  /// c > 0, d > 0, 0 <= alpha < pi/2, 0 <= phi, i < pi/2.
  double
    nishimatsu_cutting_force(const double cohesion,
                             const double depth_of_cut,
                             const double rake_angle,
                             const double friction_angle,
                             const double tool_friction_angle);

  /// The CSM model of a disc cutter (Rostami): radius R, tip width T,
  /// spacing s, penetration p (m), UCS and Brazilian tensile strength
  /// (Pa), pressure distribution exponent psi (0.1 for sharp discs ...
  /// -0.2 for blunt),
  ///   phi = acos((R - p) / R),
  ///   P0  = 2.12 cbrt(s UCS^2 BTS / (phi sqrt(R T))),
  ///   F   = P0 phi R T / (1 + psi),
  ///   F_N = F cos(phi / 2), F_R = F sin(phi / 2).
  struct DiscCutterForces
  {
    double contact_angle = 0.; ///< phi, rad
    double pressure      = 0.; ///< P0 at the tip, Pa
    double total         = 0.; ///< F, N
    double normal        = 0.; ///< F_N, N
    double rolling       = 0.; ///< F_R, N
    /// F_R / (s p): the energy per excavated volume of a linear cut, Pa
    /// (J/m^3).
    double specific_energy = 0.;
  };
  /// Throws std::invalid_argument outside R, T, s > 0, 0 < p < R,
  /// UCS, BTS > 0, -1 < psi.
  DiscCutterForces
    csm_disc_forces(const double radius,
                    const double tip_width,
                    const double spacing,
                    const double penetration,
                    const double compressive_strength,
                    const double tensile_strength,
                    const double psi = 0.);
} // namespace pfem
