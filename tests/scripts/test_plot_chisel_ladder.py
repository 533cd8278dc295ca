#!/usr/bin/env python3
"""ctest scripts/plot_chisel_ladder: scripts/plot_chisel_ladder.py on the
committed measurements (doc/figures/chisel_ladder.csv). Checked:
- the script exits with 0 and writes a PNG (its signature) of the size it
  draws, 19 x 4.2 inches at 110 dpi: 2090 x 462 pixels, exactly (four
  panels: force, force ratio, specific energy, the mesh series);
- the reference curves it draws (scripts/cutting_references.py, which the
  plot imports) at d = 5 and 10 mm, rake 0 and 20 degrees, equal the
  values doc/validation.md 9.5 and 9.6 quote (Nishimatsu 9.91, 19.8 kN/m
  at rake 0 and 7.21 at rake 20 and 5 mm; Evans 143.4 at rake 0 and 5 mm,
  with the law's f_t of 5.94 MPa), to 0.5 % (their rounding);
- every row of the CSV was read and plotted (the script's count equals the
  CSV's rows).
Usage: test_plot_chisel_ladder.py <source dir> <scratch dir>
"""
import math
import os
import sys

from script_check import ScriptCheck

check = ScriptCheck(sys.argv, "plot_chisel_ladder.py", "ladder.png")
data = os.path.join(check.source, "doc", "figures", "chisel_ladder.csv")
rows = [line for line in open(data)
        if not line.startswith("#") and not line.startswith("block")]
check.expect([data], f": {len(rows)} runs")
check.png_is(2090, 462)

sys.path.insert(0, os.path.join(check.source, "scripts"))
from cutting_references import evans, nishimatsu  # noqa: E402

for name, value, quoted in (
        ("Nishimatsu 5 mm rake 0", nishimatsu(0.005, 0.), 9.91e3),
        ("Nishimatsu 10 mm rake 0", nishimatsu(0.01, 0.), 19.8e3),
        ("Nishimatsu 5 mm rake 20", nishimatsu(0.005, math.radians(20.)),
         7.21e3),
        ("Evans 5 mm rake 0", evans(0.005, 0.), 143.4e3)):
    print(f"{name}: {value:.1f} N/m against {quoted:g}")
    if not abs(value / quoted - 1.) < 5e-3:
        check.failed.append(f"{name}: {value:.1f} N/m, quoted {quoted:g}")
check.finish()
