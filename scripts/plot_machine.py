#!/usr/bin/env python3
"""Plot the machine-level results of a pfem run (its CSV) to three PNGs.

<prefix>_machine.png: over time, the thrust, the drive torque and the drive
    power of the driven body (columns thrust_<b>, drive_torque_<b>,
    drive_power_<b>) with their moving averages (*_avg_<b>, Machine/Averaging
    window: the "averaged contact interaction curve" of the paper's Fig. 19).
<prefix>_tools.png: the tools (picks, discs) ranked by worn volume at the end
    (tool_<k>_wear_volume), and each tool's normal force over time.
<prefix>_ground.png: the rock removed (removed_volume_<g>) and the specific
    energy, and the velocity magnitude and peak particle velocity at each
    vibration monitor (monitor_<k>_v*, monitor_<k>_ppv; Monitor/Vibration).

    /usr/bin/python3 scripts/plot_machine.py \\
        results/roadheader_2d/roadheader_2d.csv --body 2 --ground 1 \\
        -o doc/figures/roadheader_2d

Options:
    --body B        the driven body (default 2)
    --ground G      the excavated body (default 1)
    -o PREFIX       the PNGs' prefix (default machine)
Needs python3-matplotlib (Debian).
"""
import pfem_python  # noqa: E402  (first: the interpreter)

pfem_python.require('matplotlib')

import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv")
    parser.add_argument("--body", type=int, default=2)
    parser.add_argument("--ground", type=int, default=1)
    parser.add_argument("-o", "--output", default="machine")
    args = parser.parse_args()

    with open(args.csv) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit("no rows in " + args.csv)
    names = rows[0].keys()

    def column(name):
        if name not in names:
            sys.exit("no column %s in %s" % (name, args.csv))
        return [float(r[name]) for r in rows]

    def numbered(pattern):
        """1, 2, ... while pattern % k is a column."""
        found = []
        while pattern % (len(found) + 1) in names:
            found.append(len(found) + 1)
        return found

    t = column("time")
    b = str(args.body)

    # the drive
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for ax, (name, label, scale, unit) in zip(
        axes,
        [
            ("thrust", "thrust", 1e-3, "kN"),
            ("drive_torque", "drive torque", 1e-3, "kN m"),
            ("drive_power", "drive power", 1e-3, "kW"),
        ],
    ):
        ax.plot(t, [scale * v for v in column(name + "_" + b)], lw=0.6,
                color="0.6", label="per step")
        ax.plot(t, [scale * v for v in column(name + "_avg_" + b)], lw=1.5,
                color="C0", label="moving average")
        ax.set_ylabel("%s [%s]" % (label, unit))
        ax.grid(True, lw=0.3)
    axes[0].legend(loc="upper left", fontsize=8)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("drive of body %s" % b)
    fig.tight_layout()
    fig.savefig(args.output + "_machine.png", dpi=120)
    plt.close(fig)

    # the tools
    tools = numbered("tool_%d_wear_volume")
    if tools:
        fig, axes = plt.subplots(2, 1, figsize=(7, 7))
        worn = [(float(rows[-1]["tool_%d_wear_volume" % k]), k) for k in tools]
        worn.sort(reverse=True)
        print("tools by wear: " + ", ".join("tool %d" % k for _, k in worn))
        axes[0].bar(range(len(worn)), [w for w, _ in worn], color="C3")
        axes[0].set_xticks(range(len(worn)))
        # many tools (the 3D roadheader's 50 picks): upright labels overlap
        many = len(worn) > 20
        axes[0].set_xticklabels([str(k) for _, k in worn],
                                fontsize=6 if many else 8,
                                rotation=90 if many else 0)
        axes[0].set_xlabel("tool, most worn first")
        axes[0].set_ylabel("worn volume at t = %g s" % t[-1])
        axes[0].grid(True, axis="y", lw=0.3)
        for k in tools:
            axes[1].plot(t, [1e-3 * v for v in
                             column("tool_%d_normal_force" % k)],
                         lw=0.6, label="tool %d" % k)
        axes[1].set_xlabel("time [s]")
        axes[1].set_ylabel("normal force [kN]")
        axes[1].grid(True, lw=0.3)
        if len(tools) <= 12:
            axes[1].legend(fontsize=6, ncol=4)
        fig.tight_layout()
        fig.savefig(args.output + "_tools.png", dpi=120)
        plt.close(fig)

    # the ground
    monitors = numbered("monitor_%d_ppv")
    fig, axes = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    g = str(args.ground)
    if "removed_volume_" + g in names:
        axes[0].plot(t, column("removed_volume_" + g), color="C2",
                     label="removed from body " + g)
        axes[0].set_ylabel("volume [m^3, m^2 in 2D]")
    if "specific_energy" in names:
        ax2 = axes[0].twinx()
        ax2.plot(t, [1e-6 * v for v in column("specific_energy")],
                 color="C1", lw=0.8, label="specific energy")
        ax2.set_ylabel("specific energy [MJ/m^3]", color="C1")
    axes[0].legend(loc="upper left", fontsize=8)
    axes[0].grid(True, lw=0.3)
    dims = [d for d in "xyz" if "monitor_1_v" + d in names]
    for k in monitors:
        speed = [math.sqrt(sum(float(r["monitor_%d_v%s" % (k, d)]) ** 2
                               for d in dims)) for r in rows]
        line, = axes[1].plot(t, speed, lw=0.6, label="monitor %d |v|" % k)
        axes[1].plot(t, column("monitor_%d_ppv" % k), lw=1.2, ls="--",
                     color=line.get_color(), label="monitor %d PPV" % k)
    axes[1].set_xlabel("time [s]")
    axes[1].set_ylabel("particle velocity [m/s]")
    axes[1].grid(True, lw=0.3)
    if monitors:
        axes[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.output + "_ground.png", dpi=120)
    plt.close(fig)
    print("wrote %s_machine.png, %s_tools.png, %s_ground.png"
          % ((args.output,) * 3))


if __name__ == "__main__":
    main()
