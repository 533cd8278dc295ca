"""The closed-form cutting models that pfem's single-tool runs are read
against (doc/validation.md 9.5, 9.6): Nishimatsu and Evans for a chisel in
the rock of prm/chisel_2d.prm (forces per metre of tool width, N/m, at
depth of cut d (m) and rake angle alpha (rad)), and CSM for the 17-inch
disc of issue 30 item 2 (forces in N at penetration p (m)), with the
Drucker-Prager cone that matches a rock's UCS and BTS. Written apart from
pfem's C++ (excavation/cutting_models), so that the tests and the plot
check pfem against an independent evaluation; the formulas are checked
against hand-worked numbers in tests/scripts/test_cutting_references.py.
Imported by scripts/plot_chisel_ladder.py and tests/scripts/
test_chisel_*.py; needs nothing beyond the standard library.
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


# The 17-inch disc of issue 30 item 2 (prm/disc_csm_3d.prm): radius R, tip
# width T, spacing s (m); the rock's UCS and BTS (Pa).
DISC_RADIUS, DISC_TIP, DISC_SPACING = 0.216, 0.02, 0.08
ROCK_UCS, ROCK_BTS = 150e6, 10e6


def drucker_prager_for(ucs=ROCK_UCS, bts=ROCK_BTS):
    """The cohesion c (Pa) and friction angle phi (rad) of pfem's
    Drucker-Prager cone whose uniaxial compressive strength is
    2 c cos phi / (1 - sin phi) = ucs and whose tensile strength is
    6 c cos phi / (3 + sin phi) = bts: their ratio (3 + sin phi) /
    (3 (1 - sin phi)) fixes phi, then either strength c. UCS 150 and BTS 10
    MPa give phi = 65.9 deg, c = 16.0 MPa."""
    r = ucs / bts
    s = (3. * r - 3.) / (3. * r + 1.)
    phi = math.asin(s)
    return ucs * (1. - s) / (2. * math.cos(phi)), phi


def csm(p, R=DISC_RADIUS, T=DISC_TIP, s=DISC_SPACING, ucs=ROCK_UCS,
        bts=ROCK_BTS, psi=0.):
    """The Colorado School of Mines model of a constant-section disc at
    penetration p (m), as issue 30 states it: contact angle
    phi = acos((R - p) / R), base pressure
    P0 = 2.12 (s ucs^2 bts / (phi sqrt(R T)))^(1/3), resultant
    F = P0 phi R T / (1 + psi) (psi: the pressure's distribution over the
    arc, 0.1 ... -0.2, the band of the model), normal force F cos(phi / 2)
    and rolling force F sin(phi / 2). Returns (F_N, F_R), N."""
    phi = math.acos((R - p) / R)
    p0 = 2.12 * (s * ucs * ucs * bts / (phi * math.sqrt(R * T))) ** (1. / 3.)
    f = p0 * phi * R * T / (1. + psi)
    return f * math.cos(phi / 2.), f * math.sin(phi / 2.)
