#!/usr/bin/env python3
"""ctest scripts/plot_machine: scripts/plot_machine.py on a committed CSV.

The CSV (tests/data/plot_machine_disc_cutter.csv) is the statistics of
examples/step-3's ctest run: two discs (tools), two vibration monitors, the
machine columns of body 2 and the excavation columns of body 1. Checked:
- the script exits with 0 and writes the three PNGs it names;
- each is a PNG (its signature) of the size the script draws, 7 x 8 inches
  (machine) and 7 x 7 inches (tools, ground) at 120 dpi, read from the IHDR
  chunk: 840 x 960 and 840 x 840 pixels, exactly;
- the tools' plot ranks the discs by worn volume: the script's printout
  names them most worn first, in the order of the CSV's last row;
- a body without machine columns (--body 7) is refused with a nonzero exit
  and a message naming the missing column, and no PNG is written.
Usage: test_plot_machine.py <source dir> <scratch dir>
"""
import csv
import os
import subprocess
import sys

from script_check import png_size

source, scratch = sys.argv[1], sys.argv[2]
script = os.path.join(source, "scripts", "plot_machine.py")
data = os.path.join(source, "tests", "data", "plot_machine_disc_cutter.csv")
os.makedirs(scratch, exist_ok=True)
prefix = os.path.join(scratch, "disc")
failed = []


for suffix in ("_machine.png", "_tools.png", "_ground.png"):
    if os.path.exists(prefix + suffix):
        os.remove(prefix + suffix)
run = subprocess.run([sys.executable, script, data, "--body", "2",
                      "--ground", "1", "-o", prefix],
                     capture_output=True, text=True)
print(run.stdout + run.stderr)
if run.returncode != 0:
    failed.append("exit status %d" % run.returncode)
for suffix, size in (("_machine.png", (840, 960)),
                     ("_tools.png", (840, 840)),
                     ("_ground.png", (840, 840))):
    path = prefix + suffix
    if not os.path.exists(path):
        failed.append("no " + path)
        continue
    got = png_size(path)
    if got != size:
        failed.append("%s: %s pixels, expected %s" % (path, got, size))

# the ranking, most worn first, from the CSV's last row
with open(data) as f:
    last = list(csv.DictReader(f))[-1]
worn = sorted(((float(last["tool_%d_wear_volume" % k]), k) for k in (1, 2)),
              reverse=True)
expected = "tools by wear: " + ", ".join("tool %d" % k for _, k in worn)
if expected not in run.stdout:
    failed.append("the printout does not say '%s'" % expected)

bad = subprocess.run([sys.executable, script, data, "--body", "7",
                      "-o", prefix + "_bad"], capture_output=True, text=True)
if bad.returncode == 0 or "no column thrust_7" not in bad.stderr:
    failed.append("--body 7: exit %d, stderr '%s'" %
                  (bad.returncode, bad.stderr.strip()))
if any(os.path.exists(prefix + "_bad" + s)
       for s in ("_machine.png", "_tools.png", "_ground.png")):
    failed.append("--body 7 wrote a PNG")

for f in failed:
    print("FAILED: " + f)
sys.exit(1 if failed else 0)
