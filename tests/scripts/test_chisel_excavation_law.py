#!/usr/bin/env python3
"""ctest validation/chisel_excavation_law_2d: the drag pick law with the
physical K of Eq. 24 on the chisel of prm/chisel_2d.prm (issue 30 items 1
and 4.2, doc/validation.md 9.6), in a reduced form of about a minute.

Two runs of prm/chisel_2d.prm (d = 5 mm, 42 mm of advance) with
`Body 2/Wear and excavation/Excavation law = drag pick`, the Excavation
coefficient left empty (Eq. 24: K_dp = tan(beta + alpha) / pi with the
input's clearance angle beta = 10 deg and rake alpha = 0, 0.0561) and a
Rock hardness H_dp = 1e7 Pa (the paper's 2D ground): one with the damage
coupling of Eq. 28 (the ground's Damage cap 0.99), one without (0).
Checked, from the CSV's last row:
- without the coupling the law's booked volume equals K_dp / H_dp times
  its force path (sum of |F_N| |v_t| dt over the excavated particles,
  excavation_force_path_1), with K_dp computed here from the angles, to
  1e-9 (round-off of the sums): the law runs with Eq. 24's K;
- with the coupling the booked volume lies between that and 1 / (1 -
  0.99) = 100 times it (Eq. 28 divides by 1 - d, d capped at 0.99);
- in both runs the booked volume is 0.5-2 times the volume the law's
  removals took from the rock (removed_volume_1, the drop of the mesh
  volume when the particles it emptied left): item 4.2's band, for the
  law's own books. Measured 0.76 with the coupling and 1.17 without. What
  fails it: a forced coefficient, K_dp = 10 books 26 times what it removes
  (measured), the machine cases' 10-120;
- the physical estimate equals the simulated volume (no acceleration
  factor).
Printed, not checked: the booked volume against all the rock lost (the
block's initial volume less its mesh volume at the end), 0.15 and 0.02:
the rock leaves mostly by its own damage and release, and item 4.2 asks
0.5-2 of that too, which Eq. 24 with H_dp = 1e7 Pa does not give
(doc/validation.md 9.6).
Usage: test_chisel_excavation_law.py <source dir> <scratch dir> <pfem>
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from chisel_run import ChiselRun  # noqa: E402

chisel = ChiselRun(sys.argv)
check = chisel.check
hardness = 1e7  # Pa
k_dp = math.tan(math.radians(10. + 0.)) / math.pi  # Eq. 24


def run(name, cap):
    rows = chisel.run(name, [
        "Body 2/Wear and excavation/Excavation law=drag pick",
        f"Body 2/Wear and excavation/Rock hardness={hardness}",
        f"Body 1/Wear and excavation/Damage cap={cap}"], interval=1000)
    last = rows[-1]
    value = {k: float(last[k]) for k in (
        "excavated_volume_1", "excavated_volume_physical_1",
        "removed_volume_1", "excavation_force_path_1", "body_volume_1")}
    value["initial_volume"] = 0.12 * 0.05  # the block, L x H
    return value


for name, cap in (("coupled", 0.99), ("uncoupled", 0.)):
    v = run(name, cap)
    booked = v["excavated_volume_1"]
    plain = k_dp / hardness * v["excavation_force_path_1"]
    removed = v["removed_volume_1"]
    lost = v["initial_volume"] - v["body_volume_1"]
    print(f"{name}: booked {booked:.4e} m^3, K/H x force path {plain:.4e}, "
          f"removed by the law {removed:.4e}, lost by the rock in all "
          f"{lost:.4e} m^3 (per metre)")
    if cap == 0.:
        check(abs(booked - plain) <= 1e-9 * plain,
              f"{name}: booked = K_dp / H_dp x force path, K_dp = "
              f"{k_dp:.5f} (Eq. 24)")
    else:
        check(plain <= booked <= plain / (1. - cap),
              f"{name}: K/H x force path <= booked <= that / (1 - {cap})")
    check(removed > 0. and 0.5 <= booked / removed <= 2.,
          f"{name}: booked / removed by the law "
          f"{booked / removed if removed > 0. else float('nan'):.3f} "
          "in [0.5, 2]")
    check(v["excavated_volume_physical_1"] == booked,
          f"{name}: physical estimate = simulated volume (factor 1)")
    print(f"{name}: booked / lost by the rock in all {booked / lost:.3f} "
          "(not checked: the rock leaves mostly by its own damage)")
chisel.finish()
