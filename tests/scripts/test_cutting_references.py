#!/usr/bin/env python3
"""ctest scripts/cutting_references: the closed-form models of
scripts/cutting_references.py that pfem's cutting runs are read against,
checked against numbers worked out by hand here (so that a typo in a
formula, a unit or a default fails).

- Nishimatsu and Evans at d = 5 mm, rake 0, for prm/chisel_2d.prm's rock
  (c = 4 MPa, phi = 30 deg, tool friction 0.3): n = 11.3, i = atan 0.3 =
  16.70 deg; F = 2 c d cos phi cos i / ((n + 1)(1 - sin(phi + i))) =
  2 * 4e6 * 0.005 * 0.86603 * 0.95783 / (12.3 * (1 - 0.72591)) =
  9 909 N/m. Evans: f_t = 6 c cos phi / (3 + sin phi) = 5.9385 MPa,
  theta = 45 deg, F = 2 f_t d sin theta / (1 - sin theta) = 143 367 N/m.
- The Drucker-Prager cone for UCS 150 MPa and BTS 10 MPa (issue 30 item
  2): (3 + s) / (3 (1 - s)) = 15 gives s = sin phi = 42 / 46, phi =
  65.929 deg, c = 150e6 (1 - s) / (2 cos phi) = 15.990 MPa; both strengths
  come back from (c, phi).
- CSM for the 17-inch disc (R = 0.216, T = 0.02, s = 0.08 m, UCS 150,
  BTS 10 MPa) at p = 5 mm, psi = 0: phi = acos(0.211 / 0.216) = 0.215685
  rad; P0 = 2.12 (0.08 * 150e6^2 * 10e6 / (0.215685 * sqrt(0.216 * 0.02)))
  ^(1/3) = 2.12 * (1.8e22 / 0.0141763)^(1/3) = 2.2955e8 Pa; F = P0 phi R T
  = 2.1388e5 N; F_N = F cos(phi / 2) = 212.59 kN, F_R = F sin(phi / 2) =
  23.00 kN. psi = 0.1 and -0.2 scale both by 1/1.1 and 1/0.8.
Tolerance 1e-4 relative: the hand values carry 5 digits.
Usage: test_cutting_references.py <source dir> <scratch dir>
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(sys.argv[1], "scripts"))
import cutting_references as c  # noqa: E402

failed = False


def check(name, got, expected, rel=1e-4):
    global failed
    ok = abs(got / expected - 1.) <= rel
    print(f"{'ok    ' if ok else 'FAILED '}{name}: {got:.6g} "
          f"(by hand {expected:.6g})")
    failed = failed or not ok


check("Nishimatsu, d = 5 mm, rake 0, N/m", c.nishimatsu(0.005, 0.), 9909.)
check("Evans, d = 5 mm, rake 0, N/m", c.evans(0.005, 0.), 143367.)
coh, phi = c.drucker_prager_for()
check("cone for UCS 150 / BTS 10 MPa: phi, deg", math.degrees(phi), 65.929)
check("cone for UCS 150 / BTS 10 MPa: c, Pa", coh, 15.990e6)
s = math.sin(phi)
check("its UCS 2 c cos phi / (1 - sin phi), Pa",
      2. * coh * math.cos(phi) / (1. - s), 150e6, 1e-12)
check("its f_t, Pa", c.drucker_prager_tensile_strength(coh, phi), 10e6,
      1e-12)
fn, fr = c.csm(0.005)
check("CSM F_N, p = 5 mm, N", fn, 212590.)
check("CSM F_R, p = 5 mm, N", fr, 23004.7)
fn_a, fr_a = c.csm(0.005, psi=0.1)
fn_b, _ = c.csm(0.005, psi=-0.2)
check("CSM F_N at psi = 0.1, N", fn_a, 212590. / 1.1)
check("CSM F_N at psi = -0.2, N", fn_b, 212590. / 0.8)
check("CSM F_R / F_N = tan(phi / 2)", fr_a / fn_a,
      math.tan(math.acos(0.211 / 0.216) / 2.), 1e-12)
sys.exit(1 if failed else 0)
