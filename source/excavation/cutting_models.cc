// The closed-form cutting models (see cutting_models.h).
#include <pfem/excavation/cutting_models.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pfem
{
  namespace
  {
    void
      require(const bool ok, const char *model, const std::string &what)
    {
      if (!ok)
        throw std::invalid_argument(std::string(model) + ": " + what);
    }

    constexpr double half_pi = 1.5707963267948966;

    /// The checks of a chisel model's depth of cut and rake angle.
    void
      require_chisel(const char *model, const double d, const double alpha)
    {
      require(d > 0., model, "the depth of cut must be > 0 (m)");
      require(alpha >= 0. && alpha < half_pi,
              model,
              "the rake angle must lie in [0, pi/2)");
    }
  } // namespace

  MohrCoulombStrengths
    mohr_coulomb_strengths(const double c, const double phi)
  {
    require(c > 0., "Mohr-Coulomb", "the cohesion must be > 0 (Pa)");
    require(phi >= 0. && phi < half_pi,
            "Mohr-Coulomb",
            "the friction angle must lie in [0, pi/2)");
    MohrCoulombStrengths s;
    s.compressive = 2. * c * std::cos(phi) / (1. - std::sin(phi));
    s.tensile     = 2. * c * std::cos(phi) / (1. + std::sin(phi));
    return s;
  }

  double
    evans_cutting_force(const double sigma_t,
                        const double d,
                        const double alpha)
  {
    require(sigma_t > 0., "Evans", "the tensile strength must be > 0 (Pa)");
    require_chisel("Evans", d, alpha);
    const double s = std::sin(0.5 * (half_pi - alpha));
    return 2. * sigma_t * d * s / (1. - s);
  }

  double
    nishimatsu_cutting_force(const double c,
                             const double d,
                             const double alpha,
                             const double phi,
                             const double i)
  {
    require(c > 0., "Nishimatsu", "the cohesion must be > 0 (Pa)");
    require_chisel("Nishimatsu", d, alpha);
    require(phi >= 0. && phi < half_pi && i >= 0. && i < half_pi,
            "Nishimatsu",
            "the friction angles must lie in [0, pi/2)");
    const double n = 11.3 - 0.18 * alpha * 180. / M_PI;
    return 2. * c * d * std::cos(phi) * std::cos(i - alpha) /
           ((n + 1.) * (1. - std::sin(phi - alpha + i)));
  }

  DiscCutterForces
    csm_disc_forces(const double R,
                    const double T,
                    const double s,
                    const double p,
                    const double ucs,
                    const double bts,
                    const double psi)
  {
    require(R > 0. && T > 0. && s > 0.,
            "CSM",
            "the radius, tip width and spacing must be > 0 (m)");
    require(p > 0. && p < R, "CSM", "the penetration must lie in (0, R)");
    require(ucs > 0. && bts > 0., "CSM", "the strengths must be > 0 (Pa)");
    require(psi > -1., "CSM", "psi must be > -1");
    DiscCutterForces f;
    f.contact_angle   = std::acos((R - p) / R);
    f.pressure        = 2.12 * std::cbrt(s * ucs * ucs * bts /
                                  (f.contact_angle * std::sqrt(R * T)));
    f.total           = f.pressure * f.contact_angle * R * T / (1. + psi);
    f.normal          = f.total * std::cos(0.5 * f.contact_angle);
    f.rolling         = f.total * std::sin(0.5 * f.contact_angle);
    f.specific_energy = f.rolling / (s * p);
    return f;
  }
} // namespace pfem
