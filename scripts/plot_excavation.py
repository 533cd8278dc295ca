#!/usr/bin/env python3
"""Plot the wear and excavation time series of a pfem run (its CSV), to a PNG.

Three panels over time (or over the advance of the tool, --speed):
  1. the ground body's excavated volume (the law, Eqs. 23/25 with 28),
     the volume removed from its mesh and, if any, the worn volume;
  2. the tool's normal and tangential contact force (and their moving
     average over --window steps, the "averaged contact interaction
     curve" of the paper's Fig. 19);
  3. the tool's worn volume (Archard, Eq. 22) and its physical estimate.

    /usr/bin/python3 scripts/plot_excavation.py \\
        results/pick_groove_2d/pick_groove_2d.csv --ground 1 --tool 1 \\
        --speed 1 -o doc/figures/pick_groove_excavation.png

Options:
    --ground B      body number of the excavated body (default 1)
    --tool K        tool number (default 1)
    --speed V       plot against the advance V * t (m) instead of t (s)
    --window N      moving average over N steps (default 10)
    -o FILE         the PNG (default excavation.png)
Needs python3-matplotlib (Debian).
"""
import pfem_python  # noqa: E402  (first: the interpreter)

pfem_python.require('matplotlib')

import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv")
    parser.add_argument("--ground", type=int, default=1)
    parser.add_argument("--tool", type=int, default=1)
    parser.add_argument("--speed", type=float, default=0.0)
    parser.add_argument("--window", type=int, default=10)
    parser.add_argument("-o", "--output", default="excavation.png")
    args = parser.parse_args()

    with open(args.csv) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit("no rows in " + args.csv)

    def column(name):
        if name not in rows[0]:
            sys.exit("no column %s in %s" % (name, args.csv))
        return [float(r[name]) for r in rows]

    t = column("time")
    x = [args.speed * s for s in t] if args.speed > 0 else t
    xlabel = "advance of the tool [m]" if args.speed > 0 else "time [s]"
    g = str(args.ground)
    k = "tool_%d_" % args.tool

    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    ax = axes[0]
    ax.plot(x, column("excavated_volume_" + g), label="excavated (law)")
    ax.plot(x, column("removed_volume_" + g), label="removed from the mesh")
    worn = column("wear_volume_" + g)
    if max(worn) > 0:
        ax.plot(x, worn, label="worn (Archard)")
    ax.set_ylabel("body %s volume [m^n]" % g)
    ax.legend(loc="upper left")

    ax = axes[1]
    n = column(k + "normal_force")
    s = column(k + "tangential_force")
    w = max(1, args.window)

    def average(v):
        return [sum(v[max(0, i - w + 1):i + 1]) / len(v[max(0, i - w + 1):i + 1])
                for i in range(len(v))]

    ax.plot(x, n, color="C0", alpha=0.35, lw=0.8)
    ax.plot(x, s, color="C1", alpha=0.35, lw=0.8)
    ax.plot(x, average(n), color="C0", label="normal (mean of %d steps)" % w)
    ax.plot(x, average(s), color="C1",
            label="tangential (mean of %d steps)" % w)
    ax.set_ylabel("tool %d force [N or N/m]" % args.tool)
    ax.legend(loc="upper left")

    ax = axes[2]
    ax.plot(x, column(k + "wear_volume"), label="worn volume")
    ax.set_ylabel("tool %d wear [m^n]" % args.tool)
    ax.set_xlabel(xlabel)
    ax.legend(loc="upper left")

    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print("wrote " + args.output)


if __name__ == "__main__":
    main()
