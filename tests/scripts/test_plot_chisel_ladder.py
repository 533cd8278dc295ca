#!/usr/bin/env python3
"""ctest scripts/plot_chisel_ladder: scripts/plot_chisel_ladder.py on the
committed measurements (doc/figures/chisel_ladder.csv). Checked:
- the script exits with 0 and writes a PNG (its signature) of the size it
  draws, 19 x 4.2 inches at 110 dpi: 2090 x 462 pixels, exactly (four
  panels: force, force ratio, specific energy, the mesh series);
- its two reference curves at d = 5 and 10 mm, rake 0 and 20 degrees,
  equal the values doc/validation.md 9.5 and 9.6 quote (Nishimatsu 9.91,
  19.8 kN/m at rake 0 and 7.21 at rake 20 and 5 mm; Evans 143.4 at rake 0
  and 5 mm, with the law's f_t of 5.94 MPa), to 0.5 % (their rounding);
- every row of the CSV was read and plotted (the script's count equals the
  CSV's rows).
Usage: test_plot_chisel_ladder.py <source dir> <scratch dir>
"""
import importlib.util
import math
import os
import subprocess
import sys

from script_check import png_size

source, scratch = sys.argv[1], sys.argv[2]
script = os.path.join(source, "scripts", "plot_chisel_ladder.py")
data = os.path.join(source, "doc", "figures", "chisel_ladder.csv")
os.makedirs(scratch, exist_ok=True)
out = os.path.join(scratch, "ladder.png")
failed = []


def check(ok, what):
    print(("ok    " if ok else "FAILED ") + what)
    if not ok:
        failed.append(what)


run = subprocess.run([sys.executable, script, data, "-o", out],
                     capture_output=True, text=True)
check(run.returncode == 0, f"exit 0 ({run.returncode}: {run.stderr[-500:]})")
check(os.path.exists(out) and png_size(out) == (2090, 462),
      "a 2090 x 462 PNG")

sys.path.insert(0, os.path.join(source, "scripts"))
spec = importlib.util.spec_from_file_location("ladder", script)
ladder = importlib.util.module_from_spec(spec)
spec.loader.exec_module(ladder)
for name, value, quoted in (
        ("Nishimatsu 5 mm rake 0", ladder.nishimatsu(0.005, 0.), 9.91e3),
        ("Nishimatsu 10 mm rake 0", ladder.nishimatsu(0.01, 0.), 19.8e3),
        ("Nishimatsu 5 mm rake 20", ladder.nishimatsu(0.005,
                                                      math.radians(20.)),
         7.21e3),
        ("Evans 5 mm rake 0", ladder.evans(0.005, 0.), 143.4e3)):
    check(abs(value / quoted - 1.) < 5e-3,
          f"{name}: {value:.1f} N/m against {quoted:g}")
rows = [line for line in open(data)
        if not line.startswith("#") and not line.startswith("block")]
check(len(rows) > 0 and f": {len(rows)} runs" in run.stdout,
      f"all {len(rows)} runs of the CSV plotted ({run.stdout.strip()})")
sys.exit(1 if failed else 0)
