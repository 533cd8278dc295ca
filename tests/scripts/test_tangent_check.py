"""Newton/Check tangent on committed inputs (doc/usage.md, "When Newton
does not converge"): the first steps of an elastic body, of two bodies in
frictional contact and of a damage law run with Log iterations and Check
tangent, and every iteration's check must find the assembled tangent equal
to the differences of the residual, for the whole assembly, the
element terms and the contributions apart.

Why the bound: the differences move a DoF by h = 1e-8 of the mean element
size; their truncation error is O(h^2) (central) or O(h) (one-sided) of
the tangent's own variation and
their round-off eps |u| / h, both below 1e-7 of the column's largest entry
here (measured below 1e-8 on the elastic and contact inputs), while a
missing term of a tangent (a contact's geometric stiffness, a damage law's
-d' S (x) d eps/dE) is 1e-3 to 1 of it. So 1e-5. The nearest of the
central, forward and backward differences counts, so that a damage point
that switches between loading and unloading within h does not show (with
central differences alone 46 % of the notched beam's checks lay above
1e-5 at h = 1e-6 of the element size). The tries with the secant damage
tangent (the fallback after a failed step) are left out: that tangent is
by design not the derivative where damage grows, and their lines say so.

    test_tangent_check.py <source dir> <scratch dir> <pfem>
"""
import os
import re
import subprocess
import sys

source, scratch, pfem = sys.argv[1:4]
os.makedirs(scratch, exist_ok=True)
failed = False
bound = 1e-5


def check(ok, what):
    global failed
    print(("ok    " if ok else "FAILED ") + what)
    failed = failed or not ok


line_pattern = re.compile(
    r"tangent against differences .*? all ([-+0-9.e]+) of .*?"
    r" elements ([-+0-9.e]+) of .*? contributions ([-+0-9.e]+) of ")

cases = [
    # name, input, end time, what must be exercised
    ("cantilever", "prm/cantilever_2d.prm", "0.3", "elastic"),
    ("cylinder", "prm/cylinder_on_block_2d.prm", None, "contact"),
    ("notched_beam", "prm/notched_beam_fem.prm", None, "damage"),
]
for name, prm, end, kind in cases:
    args = [pfem, os.path.join(source, prm),
            "--set", "Newton/Log iterations=true",
            "--set", "Newton/Check tangent=true",
            "--set", "Output/Directory=" + os.path.join(scratch, name),
            "--set", "Output/Base name=" + name,
            "--set", "Output/Progress=false"]
    if end is not None:
        args += ["--set", "Time/End time=" + end]
    r = subprocess.run(args, cwd=scratch, capture_output=True, text=True)
    check(r.returncode == 0, f"{name}: pfem exits 0 (exit {r.returncode})")
    if r.returncode != 0:
        print((r.stdout + r.stderr)[-3000:])
        continue
    text = r.stdout + r.stderr
    checks = [line for line in text.splitlines()
              if "tangent against differences" in line]
    secant = [line for line in checks if "secant damage tangent" in line]
    found = [tuple(float(x) for x in m.groups())
             for line in checks if line not in secant
             for m in line_pattern.finditer(line)]
    print(f"{name}: {len(secant)} checks of secant tries left out")
    check(len(found) > 0, f"{name}: {len(found)} tangent checks logged")
    if not found:
        print(text[-2000:])
        continue
    worst = [max(f[k] for f in found) for k in range(3)]
    above = sum(1 for f in found if max(f) >= bound)
    print(f"{name} ({kind}): largest relative difference all {worst[0]:.2e}, "
          f"elements {worst[1]:.2e}, contributions {worst[2]:.2e} "
          f"over {len(found)} iterations, {above} above {bound:g}")
    if kind != "damage":
        check(max(worst) < bound,
              f"{name}: the tangent equals the differences to {bound:g}")
        continue
    # A damage iterate that lies on a switch of state itself (eps = kappa
    # within h) differs on every side: measured 3 of 609 checks above 1e-5
    # (0.5 %, the largest 8.2e-3), the median 3e-9. A term the consistent
    # tangent missed would show in most checks where damage grows.
    check(above <= 0.02 * len(found),
          f"{name}: at most 2 % of the checks above {bound:g}")
    check(sorted(max(f) for f in found)[len(found) // 2] < 1e-7,
          f"{name}: the median check below 1e-7")
    # the negative control: the secant tries' tangent (1 - d) C misses the
    # damage term, and the check must see it (measured 0.52)
    control = [tuple(float(x) for x in m.groups())
               for line in secant for m in line_pattern.finditer(line)]
    check(len(control) > 0 and max(max(f) for f in control) > 1e-2,
          f"{name}: the secant tries' checks show their missing term "
          f"(largest {max((max(f) for f in control), default=0.):.2e})")
sys.exit(1 if failed else 0)
