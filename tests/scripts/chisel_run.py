"""What the chisel tests (tests/scripts/test_chisel_*.py, doc/validation.md
9.6) share: run prm/chisel_2d.prm with some --set entries, collect the
checks' failures, and read the mean cutting force from the CSV.

    chisel = ChiselRun(sys.argv)
    rows = chisel.run("name", ["Body 1/Material/Softening length=0.005"])
    mean_fc, mean_fn = mean_forces(rows)
    chisel.check(mean_fc > 0., "a force")
    chisel.finish()
"""
import csv
import math
import os
import subprocess
import sys


class ChiselRun:
    """argv: the test's own (<source dir> <scratch dir> <pfem>)."""

    def __init__(self, argv):
        self.source, self.scratch, self.pfem = argv[1:4]
        os.makedirs(self.scratch, exist_ok=True)
        self.failed = False

    def check(self, ok, what):
        print(("ok    " if ok else "FAILED ") + what)
        self.failed = self.failed or not ok

    def run(self, name, entries, interval=100000):
        """Runs the chisel with each "path=value" of entries set, its
        output in <scratch>/<name>/; returns the CSV rows. A failed run is
        a failed check, and the test stops there with pfem's last words."""
        args = [self.pfem, os.path.join(self.source, "prm", "chisel_2d.prm")]
        for entry in list(entries) + [
                "Output/Directory=" + os.path.join(self.scratch, name),
                "Output/Base name=" + name,
                f"Output/Interval={interval}"]:
            args += ["--set", entry]
        r = subprocess.run(args, cwd=self.scratch, capture_output=True,
                           text=True)
        self.check(r.returncode == 0,
                   f"{name}: pfem exits 0 (exit {r.returncode})")
        if r.returncode != 0:
            print((r.stdout + r.stderr)[-3000:])
            sys.exit(1)
        return list(csv.DictReader(open(os.path.join(self.scratch, name,
                                                     name + ".csv"))))

    def finish(self):
        sys.exit(1 if self.failed else 0)


def advance_window(rows, first=0.010, last=0.040):
    """(row, dt) of each step with the tool advanced from first to last
    (m), dt its length (the steps are not all of one length)."""
    for i in range(1, len(rows)):
        if first < float(rows[i]["advance_2"]) <= last:
            yield rows[i], float(rows[i]["time"]) - float(rows[i - 1]["time"])


def mean_forces(rows, first=0.010, last=0.040):
    """The time means of the cutting force -contact_force_2_x and of the
    normal force contact_force_2_y over the steps with the tool advanced
    from first to last (m), N/m."""
    total = normal = weight = 0.
    for row, dt in advance_window(rows, first, last):
        total += -float(row["contact_force_2_x"]) * dt
        normal += float(row["contact_force_2_y"]) * dt
        weight += dt
    return total / weight, normal / weight


def retried(rows):
    """The number of steps that were retried (step_cuts > 0)."""
    return sum(1 for r in rows if int(r["step_cuts"]) > 0)


def mean_contact_gap(rows, first=0.010, last=0.040):
    """The mean of the CSV's contact_gap (the force-weighted gap of the
    active contact elements) over the steps with the tool advanced from
    first to last, weighted by the step's length and the magnitude of the
    tool's contact force (steps without contact weigh nothing), m."""
    total = weight = 0.
    for row, dt in advance_window(rows, first, last):
        gap = float(row["contact_gap"])
        if gap > 0.:
            w = dt * math.hypot(float(row["contact_force_2_x"]),
                                float(row["contact_force_2_y"]))
            total += gap * w
            weight += w
    return total / weight if weight > 0. else 0.


def prior_gap(log_file):
    """The rest distance g^ the run's header prints for bodies 1-2, m."""
    key = "contact prior gap: bodies 1-2 "
    for line in open(log_file):
        if key in line:
            return float(line.split(key)[1].split()[0])
    return 0.

