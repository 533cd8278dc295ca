#!/usr/bin/env python3
"""Plot the chisel runs of doc/validation.md 9.6 beside Nishimatsu and Evans.

Reads a CSV of measured mean forces (doc/figures/chisel_ladder.csv: one row
a run, columns block, rake_deg, d_mm, dt_ms, start_um, F_c, F_n in kN/m,
lines starting with # are comments) and writes one PNG of two panels:
the mean cutting force against the depth of cut d, with Nishimatsu's
shear-chip and Evans' tensile-chip forces for the rock of
prm/chisel_2d.prm (c = 4 MPa, phi = 30 deg, the Drucker-Prager law's f_t =
5.94 MPa, tool friction 0.3) at rake 0 and 20 degrees; and F_n / F_c
against d.

    /usr/bin/python3 scripts/plot_chisel_ladder.py doc/figures/chisel_ladder.csv \\
        -o doc/figures/chisel_ladder.png
Needs python3-matplotlib (Debian).
"""
import pfem_python  # noqa: E402  (first: the interpreter)

pfem_python.require('matplotlib')

import argparse  # noqa: E402
import csv  # noqa: E402
import math  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from cutting_references import evans, nishimatsu  # noqa: E402



def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("csv")
    parser.add_argument("-o", dest="out", default="chisel_ladder.png")
    args = parser.parse_args()
    rows = [r for r in csv.DictReader(
        line for line in open(args.csv) if not line.startswith("#"))]
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    depths = [0.002 + 0.0002 * k for k in range(100)]
    for alpha, style in ((0., "-"), (20., "--")):
        a = math.radians(alpha)
        ax.plot([d * 1e3 for d in depths],
                [nishimatsu(d, a) / 1e3 for d in depths], "k" + style,
                lw=1, label=f"Nishimatsu, rake {alpha:g}°")
        ax.plot([d * 1e3 for d in depths],
                [evans(d, a) / 1e3 for d in depths], "r" + style,
                lw=1, label=f"Evans, rake {alpha:g}°")
    marks = {("reduced", "0", "0.25"): ("o", "C0", "rake 0, Δt 0.25 ms"),
             ("reduced", "0", "0.125"): ("v", "C1", "rake 0, Δt 0.125 ms"),
             ("reduced", "0", "0.0625"): ("^", "C2", "rake 0, Δt 0.0625 ms"),
             ("reduced", "20", "0.25"): ("s", "C3", "rake 20°, Δt 0.25 ms"),
             ("larger", "0", "0.25"): ("D", "C4",
                                       "rake 0, larger block, Δt 0.25 ms")}
    seen = set()
    for r in rows:
        key = (r["block"], r["rake_deg"], r["dt_ms"])
        m, colour, label = marks.get(key, ("x", "k", "other"))
        d, fc, fn = float(r["d_mm"]), float(r["F_c"]), float(r["F_n"])
        lab = None if key in seen else label
        seen.add(key)
        ax.plot(d, fc, m, color=colour, label=lab, ms=6, mfc="none")
        ax2.plot(d, fn / fc, m, color=colour, label=lab, ms=6, mfc="none")
    ax.set_yscale("log")
    ax.set_xlabel("depth of cut d [mm]")
    ax.set_ylabel("mean cutting force [kN/m]")
    ax.set_title("chisel in Drucker–Prager rock (no excavation law)")
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(True, which="both", alpha=0.3)
    ax2.set_xlabel("depth of cut d [mm]")
    ax2.set_ylabel("mean normal / mean cutting force")
    ax2.set_ylim(0, 0.5)
    ax2.grid(True, alpha=0.3)
    ax2.set_title("force ratio")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
