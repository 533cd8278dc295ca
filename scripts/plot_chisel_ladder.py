#!/usr/bin/env python3
"""Plot the chisel runs of doc/validation.md 9.6 beside Nishimatsu and Evans.

Reads a CSV of measured mean forces (doc/figures/chisel_ladder.csv: one row
a run, columns block, rake_deg, d_mm, dt_ms, hf_mm (the rock's spacing in
the cutting band; 2.5 mm unless studied), start_um, law, F_c, F_n in
kN/m, L_mm; law is "none" (the rock fails by its own damage) or the drag
pick law with K of Eq. 24, "eq24 H=<hardness in Pa>"; L_mm the rock's
Softening length, 0 for the crack band; lines starting with # are
comments) and writes one PNG of four panels: the mean cutting force
against the depth of cut d, with Nishimatsu's shear-chip and Evans'
tensile-chip forces for the rock of prm/chisel_2d.prm (c = 4 MPa, phi = 30
deg, the Drucker-Prager law's f_t = 5.94 MPa, tool friction 0.3) at rake 0
and 20 degrees; F_n / F_c against d; the specific energy, the cutting
work per volume of the groove, F_c / d (per metre of width), against d
beside the two models' (both are linear in d, so their specific energy is
one value each); and the mean cutting force at d = 5 mm, rake 0, against
the rock's spacing in the cutting band (the runs at a time step of 0.125
ms), one series per softening length, the crack band's beside a line
proportional to 1 / spacing.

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



def dress(axis, ylabel, title, log=False, legend=(7, "best"),
          xlabel="depth of cut d [mm]"):
    """Labels, title, legend and grid of one panel."""
    if log:
        axis.set_yscale("log")
    axis.set_xlabel(xlabel)
    axis.set_ylabel(ylabel)
    axis.set_title(title)
    axis.legend(fontsize=legend[0], loc=legend[1])
    axis.grid(True, which="both" if log else "major", alpha=0.3)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("csv")
    parser.add_argument("-o", dest="out", default="chisel_ladder.png")
    args = parser.parse_args()
    rows = [r for r in csv.DictReader(
        line for line in open(args.csv) if not line.startswith("#"))]
    fig, (ax, ax2, ax3, ax4) = plt.subplots(1, 4, figsize=(19, 4.2))
    depths = [0.002 + 0.0002 * k for k in range(100)]
    for alpha, style in ((0., "-"), (20., "--")):
        a = math.radians(alpha)
        for model, name, colour in ((nishimatsu, "Nishimatsu", "k"),
                                    (evans, "Evans", "r")):
            label = f"{name}, rake {alpha:g}°"
            ax.plot([d * 1e3 for d in depths],
                    [model(d, a) / 1e3 for d in depths], colour + style,
                    lw=1, label=label)
            # F / d: J/m^3 = N/m / m, in MJ/m^3
            ax3.plot([d * 1e3 for d in depths],
                     [model(d, a) / d / 1e6 for d in depths], colour + style,
                     lw=1, label=label)
    marks = {("reduced", "0", "0.25"): ("o", "C0", "rake 0, Δt 0.25 ms"),
             ("reduced", "0", "0.125"): ("v", "C1", "rake 0, Δt 0.125 ms"),
             ("reduced", "0", "0.0625"): ("^", "C2", "rake 0, Δt 0.0625 ms"),
             ("reduced", "20", "0.25"): ("s", "C3", "rake 20°, Δt 0.25 ms"),
             ("reduced", "20", "0.0625"): ("P", "C5",
                                           "rake 20°, Δt 0.0625 ms"),
             ("larger", "0", "0.25"): ("D", "C4",
                                       "rake 0, larger block, Δt 0.25 ms")}
    seen = set()
    law_colours, hf_colours = {}, {}
    spacing = {}  # softening length: [(hf, F_c)] of the mesh series
    plotted = 0
    for r in rows:
        law = r["law"].strip()
        key = (r["block"], r["rake_deg"], r["dt_ms"])
        m, colour, label = marks.get(key, ("x", "k", "other"))
        length = float(r.get("L_mm") or 0.)
        if length > 0.:
            # a softening length: its own colour, the marker the time step
            key = key + ("L", length)
            colour = {5.: "C2", 2.5: "C1"}.get(length, "C7")
            m = {"0.125": "<", "0.0625": ">"}.get(r["dt_ms"], "x")
            label = (f"rake {r['rake_deg']}, Δt {r['dt_ms']} ms, "
                     f"Softening length {length:g} mm")
        elif float(r["hf_mm"]) != 2.5:
            # another spacing in the rock's cutting band (the mesh study)
            key = key + (r["hf_mm"],)
            # colour: the spacing; marker: the time step
            colour = hf_colours.setdefault(
                r["hf_mm"], ("C8", "C9", "k", "C7")[len(hf_colours) % 4])
            m = {"0.25": "p", "0.125": "h", "0.0625": "d"}.get(r["dt_ms"],
                                                             "x")
            label = (f"rake {r['rake_deg']}, Δt {r['dt_ms']} ms, "
                     f"rock spacing {r['hf_mm']} mm")
        if law != "none":
            # the drag pick law on: filled, one colour per hardness
            key = key + (law,)
            colour = law_colours.setdefault(law, f"C{6 + len(law_colours)}")
            m = "*"
            label = f"rake {r['rake_deg']}, Δt {r['dt_ms']} ms, law {law}"
        d, fc, fn = float(r["d_mm"]), float(r["F_c"]), float(r["F_n"])
        lab = None if key in seen else label
        seen.add(key)
        fill = "none" if law == "none" else colour
        ax.plot(d, fc, m, color=colour, ms=6, mfc=fill)
        ax2.plot(d, fn / fc, m, color=colour, label=lab, ms=6, mfc=fill)
        ax3.plot(d, fc / d, m, color=colour, ms=6, mfc=fill)
        if (law == "none" and r["block"] == "reduced" and d == 5.
                and r["rake_deg"] == "0" and r["dt_ms"] == "0.125"):
            spacing.setdefault(length, []).append((float(r["hf_mm"]), fc))
        plotted += 1
    dress(ax, "mean cutting force [kN/m]",
          "chisel in Drucker–Prager rock: mean cutting force", log=True,
          legend=(7, "upper left"))
    dress(ax2, "mean normal / mean cutting force", "force ratio",
          legend=(6, "upper right"))
    ax2.set_ylim(0, 0.5)
    # kN/m / mm = MN/m^2 per m = MJ/m^3
    dress(ax3, "specific energy F_c / d [MJ/m³]",
          "specific energy (groove volume)", log=True,
          legend=(7, "upper right"))
    nish = nishimatsu(0.005, 0.) / 1e3
    ax4.axhline(nish, color="k", lw=1, label="Nishimatsu, rake 0°")
    for length, series in sorted(spacing.items()):
        series = sorted(series)
        colour = {0.: "C0", 5.: "C2", 2.5: "C1"}.get(length, "C7")
        name = ("crack band" if length == 0. else
                f"Softening length {length:g} mm")
        ax4.plot([h for h, _ in series], [f for _, f in series], "o-",
                 color=colour, mfc="none", lw=0.8,
                 label=f"pfem, {name}, Δt 0.125 ms")
        if length == 0.:
            # the 1 / hf line through the finest point of the crack band
            h0 = series[0][0]
            f0 = max(f for h, f in series if h == h0)
            hs = sorted({h for h, _ in series})
            ax4.plot(hs, [f0 * h0 / h for h in hs], ":", color="C3", lw=1,
                     label="∝ 1 / hf")
    dress(ax4, "mean cutting force [kN/m]",
          "mesh series at d = 5 mm",
          xlabel="rock spacing in the cutting band hf [mm]")
    ax4.set_xlim(0, 3)
    ax4.set_ylim(0, None)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}: {plotted} runs")


if __name__ == "__main__":
    main()
