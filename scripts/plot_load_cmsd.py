#!/usr/bin/env python3
"""Load against crack-mouth sliding displacement (CMSD) of the notched shear beam.

Reads one or more pfem CSV time series (header row of column names, one row
per step; e.g. results/notched_beam_pfem/notched_beam_pfem.csv from prm/notched_beam_pfem.prm)
and writes a PNG with one load-CMSD curve per file, each curve's peak marked
with a dot and its peak values (kN at mm) in the legend. Prints one line per
curve to stdout: peak load, CMSD at peak, number of rows.

    /usr/bin/python3 scripts/plot_load_cmsd.py results/notched_beam_pfem/notched_beam_pfem.csv \\
        results/notched_beam_fem/notched_beam_fem.csv --experiment 130,145 -o load_cmsd.png

Definitions (defaults; see prm/notched_beam_pfem.prm):
    P    [kN] = thickness * (reaction_1_y + reaction_2_y) / 1000
               (the two support reactions, N per m of a plane-strain model,
               times the 0.156 m specimen thickness; the supports push the
               beam up, so their y reactions are positive and P > 0)
    CMSD [mm] = (monitor_1_uy - monitor_2_uy) * 1000
               (relative vertical displacement of the notch-mouth corners)

Options:
    -o, --output FILE       PNG to write (default load_cmsd.png)
    --labels a,b,...        curve labels (default: the file stems)
    --load-columns c1,c2    columns summed into the load; prefix a name with
                            '-' to subtract it, e.g. --load-columns=-reaction_4_y
                            (write it with '=' when it starts with '-')
                            (default reaction_1_y,reaction_2_y)
    --thickness T           specimen thickness in m (default 0.156)
    --cmsd-columns a,b      CMSD = a - b (default monitor_1_uy,monitor_2_uy)
    --experiment lo,hi      shaded horizontal band "experimental peak range"
                            between lo and hi kN (the prm header quotes about
                            130,145 from memory of the literature)
    --title TEXT            plot title (default none)
    --xlim lo,hi / --ylim lo,hi   axis limits (mm / kN)
    --dpi N                 PNG resolution (default 150)

Rows whose field count does not match the header (a line still being written)
and non-finite values are skipped with a warning. Exits with status 1 and a
message if a file cannot be read or a column is missing.
"""

import pfem_python  # noqa: E402  (first: the interpreter)

pfem_python.require('numpy', 'matplotlib')

import argparse
import csv
import os
import sys

import numpy as np


def fail(message):
    sys.exit("plot_load_cmsd.py: error: " + message)


def warn(message):
    print("plot_load_cmsd.py: warning: " + message, file=sys.stderr)


def read_csv(path):
    """Return (header, dict column -> float array) of a pfem CSV."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail("cannot read '%s': %s" % (path, e.strerror or e))
    except (UnicodeDecodeError, csv.Error) as e:
        fail("cannot parse '%s': %s" % (path, e))
    rows = [r for r in rows if r and any(x.strip() for x in r)]
    if not rows:
        fail("'%s' is empty" % path)
    header = [h.strip() for h in rows[0]]
    data = []
    skipped = 0
    for r in rows[1:]:
        if len(r) != len(header):
            skipped += 1
            continue
        try:
            data.append([float(x) for x in r])
        except ValueError:
            skipped += 1
    if skipped:
        warn("'%s': skipped %d malformed row(s)" % (path, skipped))
    if not data:
        fail("'%s' has no data rows (header: %s...)"
             % (path, ",".join(header[:5])))
    table = np.array(data, dtype=float)
    return header, {h: table[:, i] for i, h in enumerate(header)}


def column(columns, name, path):
    if name not in columns:
        near = [c for c in columns if c.split("_")[0] == name.split("_")[0]]
        hint = (" (columns like it: %s)" % ", ".join(near[:12])) if near else ""
        fail("column '%s' missing in '%s'%s" % (name, path, hint))
    return columns[name]


def parse_pair(text, what):
    try:
        lo, hi = (float(x) for x in text.split(","))
    except ValueError:
        fail("%s must be 'lo,hi', got '%s'" % (what, text))
    return lo, hi


def main():
    ap = argparse.ArgumentParser(
        description="Load vs CMSD of the notched shear beam from pfem CSV "
                    "files (one curve per file).")
    ap.add_argument("csv", nargs="+", help="pfem CSV time series")
    ap.add_argument("-o", "--output", default="load_cmsd.png")
    ap.add_argument("--labels", help="comma-separated curve labels")
    ap.add_argument("--load-columns", default="reaction_1_y,reaction_2_y",
                    help="columns summed into the load ('-name' subtracts)")
    ap.add_argument("--thickness", type=float, default=0.156,
                    help="specimen thickness in m (default 0.156)")
    ap.add_argument("--cmsd-columns", default="monitor_1_uy,monitor_2_uy",
                    help="a,b: CMSD = a - b")
    ap.add_argument("--experiment", metavar="LO,HI",
                    help="experimental peak-load band in kN")
    ap.add_argument("--title")
    ap.add_argument("--xlim", metavar="LO,HI")
    ap.add_argument("--ylim", metavar="LO,HI")
    ap.add_argument("--dpi", type=int, default=150)
    args = ap.parse_args()

    labels = [os.path.splitext(os.path.basename(p))[0] for p in args.csv]
    if args.labels is not None:
        given = args.labels.split(",")
        if len(given) != len(args.csv):
            fail("--labels has %d entries for %d files"
                 % (len(given), len(args.csv)))
        labels = given

    load_terms = []
    for name in args.load_columns.split(","):
        name = name.strip()
        sign = 1.0
        if name.startswith("-"):
            sign, name = -1.0, name[1:]
        elif name.startswith("+"):
            name = name[1:]
        if not name:
            fail("empty name in --load-columns '%s'" % args.load_columns)
        load_terms.append((sign, name))
    cmsd_cols = [c.strip() for c in args.cmsd_columns.split(",")]
    if len(cmsd_cols) != 2:
        fail("--cmsd-columns must be two names 'a,b', got '%s'"
             % args.cmsd_columns)

    curves = []
    for path, label in zip(args.csv, labels):
        _, cols = read_csv(path)
        load = sum(sign * column(cols, name, path) for sign, name in load_terms)
        load = args.thickness * load / 1000.0
        cmsd = (column(cols, cmsd_cols[0], path)
                - column(cols, cmsd_cols[1], path)) * 1000.0
        nrows = len(load)
        ok = np.isfinite(load) & np.isfinite(cmsd)
        if not ok.all():
            warn("'%s': %d row(s) with non-finite load or CMSD left out"
                 % (path, int((~ok).sum())))
        if not ok.any():
            fail("'%s': no row with a finite load and CMSD" % path)
        steps = cols.get("step", np.arange(1, nrows + 1, dtype=float))
        i = int(np.argmax(np.where(ok, load, -np.inf)))
        curves.append((label, cmsd[ok], load[ok], cmsd[i], load[i], nrows,
                       steps[i]))
        print("%s: peak load %.2f kN at CMSD %.4f mm (step %d), %d rows"
              % (label, load[i], cmsd[i], int(steps[i]), nrows))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    if args.experiment:
        lo, hi = parse_pair(args.experiment, "--experiment")
        ax.axhspan(min(lo, hi), max(lo, hi), color="0.85", zorder=0,
                   label="experimental peak range")
    for k, (label, x, y, xp, yp, _, _) in enumerate(curves):
        color = "C%d" % k
        ax.plot(x, y, "-", color=color, lw=1.5,
                label="%s (peak %.1f kN at %.3f mm)" % (label, yp, xp))
        ax.plot([xp], [yp], "o", color=color, ms=6, zorder=3)
    ax.set_xlabel("CMSD [mm]")
    ax.set_ylabel("load P [kN]")
    if args.xlim:
        ax.set_xlim(*parse_pair(args.xlim, "--xlim"))
    if args.ylim:
        ax.set_ylim(*parse_pair(args.ylim, "--ylim"))
    ax.grid(True, alpha=0.4)
    ax.legend(loc="best", fontsize="small")
    if args.title:
        ax.set_title(args.title)
    fig.tight_layout()
    try:
        fig.savefig(args.output, dpi=args.dpi)
    except OSError as e:
        fail("cannot write '%s': %s" % (args.output, e.strerror or e))


if __name__ == "__main__":
    main()
