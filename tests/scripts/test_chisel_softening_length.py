#!/usr/bin/env python3
"""ctest validation/chisel_softening_length_2d: the chisel of issue 30's
first rung with a softening length (Material/Softening length, doc/
validation.md 9.6), on a mesh where the mean cutting force has converged.

prm/chisel_2d.prm (d = 5 mm, rake 0, the reduced 0.12 x 0.05 m block) with
the rock's cutting band at 1.77 mm (`Body 1/Geometry parameters ... hf`),
Time step 0.125 ms and `Softening length = 0.005`: every element is finer
than L, so a broken element dissipates G_f / L = 40 kJ/m^3 whatever its
size. The spacing series of doc/validation.md 9.6 with this L gave 5.88
(2.5 mm), 7.19 (1.77 mm), 6.90 (1.25 mm) and 6.83 kN/m (0.88 mm): from
1.77 mm on, halving the spacing moves the force by 5 %, and Time step / 2
(+11 %), penalty x 4 (-5 %) and / 4 (-6 %) at 1.25 mm stay inside the
issue's 15 %. Without L the same meshes gave 11.8, 17.7, 24.9, 33.3 kN/m.

Checked:
- the mean cutting force (-contact_force_2_x, time mean over the advance
  10-40 mm) within 15 % (the issue's convergence bound) of 6.87 kN/m, the
  mean of the 1.25 and 0.88 mm runs: this mesh gives the converged value.
  Measured 7.19 kN/m (+4.7 %). Without the softening length this mesh
  gives 17.7 kN/m (2.6 times): the check fails if L is not applied;
- at most 10 % of the steps retried (the issue's bound; measured 8.0 %);
- the energy the damage law books (the CSV's damage_dissipation, the
  softening's D(kappa) summed over the steps) is no more than the work of
  the drive (cutting_energy_2; conservation: measured about 5 % of it),
  and at least half of G_f / L times the released volume (every released
  particle's elements reached d = 0.99, where the linear softening has
  dissipated 0.9 G_f / L per unit volume; measured about 3 times it: the
  damaged zone is larger than what leaves);
- issue 30 item 3.1, the contact does not set the depth of cut: the gap
  at which the tool pushes (the CSV's contact_gap, force-weighted over the
  advance 10-40 mm) lies within 10 % below the rest distance g^ the header
  prints (the penalty's closure under the rock's strength is 0.5 % of g^,
  `--check`; measured 0.480 of 0.488 mm) and is at most a tenth of d
  (measured 0.096 d: this tool's 1 mm spacing puts g^ = 0.5 h at the
  bound; Contact/Prior gap 0.1 gives 0.019 d, doc/validation.md 9.6).
The force is printed against Nishimatsu's (9.9 kN/m at d = 5 mm), which it
does not reach with this L (0.73 times; with L = 2.5 mm the series tends to
about 15 kN/m, 1.5 times): the force scales with G_f / L, a property of
the rock to be calibrated, not a convergence parameter.
Usage: test_chisel_softening_length.py <source dir> <scratch dir> <pfem>
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(sys.argv[1], "scripts"))
import cutting_references  # noqa: E402
from chisel_run import (ChiselRun, mean_forces, retried,  # noqa: E402
                        mean_contact_gap, prior_gap)

chisel = ChiselRun(sys.argv)
d = 0.005         # depth of cut of prm/chisel_2d.prm, m
L = 0.005         # softening length, m
G_f = 200.        # prm/chisel_2d.prm's Fracture energy, N/m
converged = 6.87e3  # N/m, mean of the 1.25 and 0.88 mm runs
rows = chisel.run("chisel_L5", [
    "Body 1/Geometry parameters=L = 0.12; H = 0.05; b = 0.02; hf = 0.00177",
    f"Body 1/Material/Softening length={L}",
    "Time/Time step=0.000125"])
mean_fc = mean_forces(rows)[0]
n_retried = retried(rows)
last = rows[-1]
dissipated = float(last["damage_dissipation"])
work = float(last["cutting_energy_2"])
released = float(last["released_volume_1"])
nishimatsu = cutting_references.nishimatsu(d, 0.)
gap = mean_contact_gap(rows)
rest = prior_gap(os.path.join(chisel.scratch, "chisel_L5", "chisel_L5.log"))

print(f"{len(rows)} steps, {n_retried} retried "
      f"({100. * n_retried / len(rows):.1f} %)")
print(f"mean cutting force {mean_fc / 1e3:.3f} kN/m (advance 10-40 mm), "
      f"{mean_fc / converged:.3f} of the finer meshes' {converged / 1e3:g}, "
      f"{mean_fc / nishimatsu:.3f} of Nishimatsu's "
      f"{nishimatsu / 1e3:.3f} kN/m")
print(f"damage dissipation {dissipated:.4g} J, work of the drive {work:.4g} "
      f"J ({dissipated / work:.3f}), released volume {released:.4g} m^3 x "
      f"G_f / L = {released * G_f / L:.4g} J")
print(f"contact gap {gap * 1e3:.4f} mm where the tool pushes (force-weighted"
      f" mean), rest distance {rest * 1e3:.4f} mm: {gap / d:.4f} of the "
      f"depth of cut, closure {(rest - gap) / d:.5f} of it")
chisel.check(0.9 * rest <= gap <= rest,
             "contact gap within 10 % below the rest distance")
chisel.check(gap <= 0.10 * d,
             "contact gap at most a tenth of the depth of cut")
chisel.check(abs(mean_fc / converged - 1.) <= 0.15,
             "mean cutting force within 15 % of the converged 6.87 kN/m")
chisel.check(n_retried <= 0.10 * len(rows),
             "at most 10 % of the steps retried")
chisel.check(0. < dissipated <= work,
             "damage dissipation positive and at most the drive's work")
chisel.check(dissipated >= 0.5 * released * G_f / L,
             "damage dissipation at least half of G_f / L x released volume")
chisel.finish()
