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
  mm; doc/validation.md 9.6);
- the run ends (no step dies at the minimum time step) and at most 25 % of
  its steps were retried. This is a regression guard, not the issue's
  goal of 10 % (measured: 10.1 %; 3.4 % at half the time step).
Usage: test_chisel_cutting.py <source dir> <scratch dir> <pfem>
"""
import csv
import os
import subprocess
import sys

source, scratch, pfem = sys.argv[1:4]
sys.path.insert(0, os.path.join(source, "scripts"))
import cutting_references  # noqa: E402

os.makedirs(scratch, exist_ok=True)

d = 0.005  # depth of cut of prm/chisel_2d.prm, m
name = "chisel_reduced"
args = [pfem, os.path.join(source, "prm", "chisel_2d.prm"),
        "--set", "Output/Directory=" + os.path.join(scratch, "results"),
        "--set", "Output/Base name=" + name,
        "--set", "Output/Interval=1000"]
run = subprocess.run(args, cwd=scratch, capture_output=True, text=True)
log = run.stdout + run.stderr
failed = False


def check(ok, what):
    global failed
    print(("ok    " if ok else "FAILED ") + what)
    failed = failed or not ok


check(run.returncode == 0, f"pfem exits 0 (exit {run.returncode})")
if run.returncode != 0:
    print(log[-3000:])
    sys.exit(1)

rows = list(csv.DictReader(open(os.path.join(scratch, "results",
                                             name + ".csv"))))
t = [float(r["time"]) for r in rows]
advance = [float(r["advance_2"]) for r in rows]
fc = [-float(r["contact_force_2_x"]) for r in rows]
fn = [float(r["contact_force_2_y"]) for r in rows]
total = weight = normal = 0.
for i in range(1, len(rows)):
    if 0.010 < advance[i] <= 0.040:
        dt = t[i] - t[i - 1]
        total += fc[i] * dt
        normal += fn[i] * dt
        weight += dt
mean_fc = total / weight
mean_fn = normal / weight
retried = sum(1 for r in rows if int(r["step_cuts"]) > 0)

# the references, from the rock of prm/chisel_2d.prm
nishimatsu = cutting_references.nishimatsu(d, 0.)
evans = cutting_references.evans(d, 0.)
f_t = cutting_references.drucker_prager_tensile_strength()

print(f"depth of cut {d * 1e3:g} mm, {len(rows)} steps, {retried} retried "
      f"({100. * retried / len(rows):.1f} %)")
print(f"mean cutting force {mean_fc / 1e3:.3f} kN/m, mean normal force "
      f"{mean_fn / 1e3:.3f} kN/m (advance 10-40 mm)")
print(f"Nishimatsu {nishimatsu / 1e3:.3f} kN/m, Evans {evans / 1e3:.3f} kN/m "
      f"(f_t {f_t / 1e6:.3f} MPa); force / Nishimatsu "
      f"{mean_fc / nishimatsu:.3f}")
check(nishimatsu <= mean_fc <= evans,
      "mean cutting force between Nishimatsu and Evans")
check(retried <= 0.25 * len(rows), "at most 25 % of the steps retried")
sys.exit(1 if failed else 0)
