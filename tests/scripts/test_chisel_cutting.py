#!/usr/bin/env python3
"""ctest validation/chisel_cutting_2d: the first rung of the single-tool
ladder of issue 30 (doc/validation.md 9.6), in a reduced form that runs in
about a minute.

prm/chisel_2d.prm as it is: a block of 0.12 x 0.05 m (2.5 mm triangles in
the top 20 mm), a chisel of 20 x 15 mm (rake 0, 1 mm triangles), the tip
d = 5 mm below the top surface, driven at 0.5 m/s to an advance of 42 mm.
The rock fails by its own damage and release (no excavation law).

Checked, against references computed here from the input's rock (c = 4 MPa,
phi = 30 deg, the Drucker-Prager law's own tensile strength f_t = k /
(alpha_DP + 1/sqrt 3) = 5.94 MPa) and tool friction (0.3), independently of
pfem's excavation/cutting_models (scripts/cutting_references.py):
- the mean cutting force per metre, the mean of -contact_force_2_x over the
  steps with the tool advanced 10 to 40 mm (time-weighted: the steps are
  not all of one length), lies between Nishimatsu's shear-chip peak force
  (9.9 kN/m at d = 5 mm) and Evans' tensile-chip peak force (143 kN/m):
  the band the issue names, a factor of 14 wide. Measured 14.1 kN/m (1.42
  times Nishimatsu; four starts 1 um apart gave 14.0-16.0): the bound that
  could fail is the lower one (a contact or damage law that lets the tool
  through the rock at a fraction of its strength: the forced excavation
  coefficients of the machine cases gave 1/40 - 1/600 of it). It is not a
  converged value: this 2.5 mm mesh chips, finer meshes crush, and the
  mean force grows about as 1 / spacing (25 kN/m at 1.25 mm, 33 at 0.88
  mm; doc/validation.md 9.6; with a Softening length the series
  converges: validation/chisel_softening_length_2d);
- the run ends (no step dies at the minimum time step) and at most 25 % of
  its steps were retried. This is a regression guard, not the issue's
  goal of 10 % (measured: 10.1 %; 3.4 % at half the time step).
Usage: test_chisel_cutting.py <source dir> <scratch dir> <pfem>
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(sys.argv[1], "scripts"))
import cutting_references  # noqa: E402
from chisel_run import ChiselRun, mean_forces, retried  # noqa: E402

chisel = ChiselRun(sys.argv)
d = 0.005  # depth of cut of prm/chisel_2d.prm, m
rows = chisel.run("chisel_reduced", [], interval=1000)
mean_fc, mean_fn = mean_forces(rows)
n_retried = retried(rows)

# the references, from the rock of prm/chisel_2d.prm
nishimatsu = cutting_references.nishimatsu(d, 0.)
evans = cutting_references.evans(d, 0.)
f_t = cutting_references.drucker_prager_tensile_strength()

print(f"depth of cut {d * 1e3:g} mm, {len(rows)} steps, {n_retried} retried "
      f"({100. * n_retried / len(rows):.1f} %)")
print(f"mean cutting force {mean_fc / 1e3:.3f} kN/m, mean normal force "
      f"{mean_fn / 1e3:.3f} kN/m (advance 10-40 mm)")
print(f"Nishimatsu {nishimatsu / 1e3:.3f} kN/m, Evans {evans / 1e3:.3f} kN/m "
      f"(f_t {f_t / 1e6:.3f} MPa); force / Nishimatsu "
      f"{mean_fc / nishimatsu:.3f}")
chisel.check(nishimatsu <= mean_fc <= evans,
             "mean cutting force between Nishimatsu and Evans")
chisel.check(n_retried <= 0.25 * len(rows),
             "at most 25 % of the steps retried")
chisel.finish()
