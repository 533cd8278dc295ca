"""The closed-form chisel models that pfem's chisel runs are read against
(doc/validation.md 9.5, 9.6), for the rock of prm/chisel_2d.prm: forces
per metre of tool width, N/m, at depth of cut d (m) and rake angle alpha
(rad). Written apart from pfem's C++ (excavation/cutting_models), so that
the chisel test and the plot check pfem against an independent evaluation.
Imported by scripts/plot_chisel_ladder.py and tests/scripts/
test_chisel_cutting.py; needs nothing beyond the standard library.
"""
import math

# prm/chisel_2d.prm's rock: cohesion (Pa), friction angle; tool friction
COHESION, FRICTION_ANGLE, TOOL_FRICTION = 4e6, math.radians(30.), 0.3


def drucker_prager_tensile_strength(c=COHESION, phi=FRICTION_ANGLE):
    """f_t = k / (alpha_DP + 1/sqrt 3) of pfem's Drucker-Prager damage law
    (its cone matched to Mohr-Coulomb in compression), Pa."""
    s = math.sin(phi)
    a = 2. * s / (math.sqrt(3.) * (3. - s))
    k = 6. * c * math.cos(phi) / (math.sqrt(3.) * (3. - s))
    return k / (a + 1. / math.sqrt(3.))


def nishimatsu(d, alpha, c=COHESION, phi=FRICTION_ANGLE, mu=TOOL_FRICTION):
    """Nishimatsu's shear-chip peak cutting force, N/m."""
    i = math.atan(mu)
    n = 11.3 - 0.18 * math.degrees(alpha)
    return (2. * c * d * math.cos(phi) * math.cos(i - alpha)
            / ((n + 1.) * (1. - math.sin(phi - alpha + i))))


def evans(d, alpha, f_t=None):
    """Evans' tensile-chip peak cutting force, N/m (f_t: the law's own
    tensile strength by default)."""
    if f_t is None:
        f_t = drucker_prager_tensile_strength()
    theta = (math.pi / 2. - alpha) / 2.
    return 2. * f_t * d * math.sin(theta) / (1. - math.sin(theta))
