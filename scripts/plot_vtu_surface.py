#!/usr/bin/env python3
"""Draw a point field on the surface of one body of a 3D pfem VTU, to a PNG.

A front view for a 3D run: the particles of one body on its free surface
(PointData "free_surface" = 1), seen along an axis, coloured by a field;
the particles nearest the viewer are drawn last, so the visible side
covers the far one. The wear map of a cutting head (wear_volume), the
damage or excavation of the rock face (damage, excavated_volume).

    /usr/bin/python3 scripts/plot_vtu_surface.py results/tbm_3d/tbm_3d_00017.vtu \\
        --body 2 --field wear_volume --view=-x -o tbm_wear.png

Options:
    --body B        the body, numbered as in the input (Body B; the VTU's
                    PointData "body" counts from 0); default 2
    --field NAME    a PointData array (default wear_volume); NAME:mag the
                    magnitude of a vector array, NAME:i its component i
    --view=AXIS     +x, -x, +y, -y, +z or -z: the viewer looks along this
                    direction (default -x: from +x towards -x; write
                    --view=-x, with "=", for a leading minus)
    --range lo,hi   colour scale (default min,max of the drawn points)
    --log           a logarithmic colour scale (values <= 0 drawn grey, at the
                    back): wear concentrates on few particles
    --all           every particle of the body, not only its surface
    --xlim lo,hi    only the particles in this window of the picture's
    --ylim lo,hi    horizontal / vertical axis (m), drawn larger: a zoom
                    on a few tools of a large face (the count and range
                    printed are of the window)
    --title TEXT    the title (default: file, body, field)
    -o FILE         the PNG (default surface.png)
Reads the file with VTK's own reader (python3-vtk9) as ParaView does; needs
python3-matplotlib.
"""
import pfem_python  # noqa: E402  (first: the interpreter)

pfem_python.require('matplotlib', 'vtk')

import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

try:
    import vtk  # noqa: E402
except ImportError:
    vtk = None


def read(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid is None or grid.GetNumberOfPoints() == 0:
        sys.exit("no points in " + path)
    return grid


def array(grid, name):
    data = grid.GetPointData().GetArray(name)
    if data is None:
        names = [grid.GetPointData().GetArrayName(i)
                 for i in range(grid.GetPointData().GetNumberOfArrays())]
        sys.exit("no point field %s (there are: %s)" % (name, ", ".join(names)))
    return data


def field_part(grid, spec):
    """The point array of --field SPEC (NAME, NAME:mag or NAME:i) and the
    function that takes one of its tuples to the value drawn: the
    magnitude for NAME:mag and for a bare vector NAME, component i for
    NAME:i. Refuses an unknown part or a component out of range."""
    name, _, part = spec.partition(":")
    field = array(grid, name)
    ncomp = field.GetNumberOfComponents()
    if part not in ("", "mag") and not part.isdigit():
        sys.exit("--field %s: the part after ':' is 'mag' or a number" % spec)
    if part.isdigit() and int(part) >= ncomp:
        sys.exit("--field %s: %s has %d components" % (spec, name, ncomp))
    if part == "mag" or (part == "" and ncomp > 1):
        return field, lambda t: sum(c * c for c in t) ** 0.5
    k = int(part) if part.isdigit() else 0
    return field, lambda t: t[k]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("vtu")
    parser.add_argument("--body", type=int, default=2)
    parser.add_argument("--field", default="wear_volume")
    parser.add_argument("--view", default="-x",
                        choices=["+x", "-x", "+y", "-y", "+z", "-z"])
    parser.add_argument("--range")
    parser.add_argument("--log", action="store_true")
    parser.add_argument("--all", action="store_true")
    parser.add_argument("--xlim")
    parser.add_argument("--ylim")
    parser.add_argument("--title")
    parser.add_argument("-o", "--output", default="surface.png")
    args = parser.parse_args()
    if vtk is None:
        sys.exit("needs VTK's Python module (Debian: python3-vtk9)")

    grid = read(args.vtu)
    body = array(grid, "body")
    surface = None if args.all else array(grid, "free_surface")
    field, value_of = field_part(grid, args.field)

    axis = "xyz".index(args.view[1])
    sign = 1.0 if args.view[0] == "+" else -1.0
    # the picture's axes: the other two, right-handed as seen by the viewer
    u_axis, v_axis = [(1, 2), (2, 0), (0, 1)][axis]
    if sign > 0:
        u_axis, v_axis = v_axis, u_axis

    def window(text, option):
        if text is None:
            return -float("inf"), float("inf")
        try:
            lo, hi = (float(v) for v in text.split(","))
        except ValueError:
            sys.exit("%s %s: write lo,hi" % (option, text))
        if not lo < hi:
            sys.exit("%s %s: lo must be below hi" % (option, text))
        return lo, hi

    zoom = args.xlim is not None or args.ylim is not None
    u_lim = window(args.xlim, "--xlim")
    v_lim = window(args.ylim, "--ylim")
    points = []
    for i in range(grid.GetNumberOfPoints()):
        if int(round(body.GetTuple1(i))) + 1 != args.body:
            continue
        if surface is not None and surface.GetTuple1(i) < 0.5:
            continue
        x = grid.GetPoint(i)
        if not (u_lim[0] <= x[u_axis] <= u_lim[1] and
                v_lim[0] <= x[v_axis] <= v_lim[1]):
            continue
        value = value_of(field.GetTuple(i))
        # depth towards the viewer: the viewer looks along sign * axis, so
        # the nearest points have the smallest sign * x[axis]
        points.append((-sign * x[axis], x[u_axis], x[v_axis], value))
    if not points:
        sys.exit("no %sparticles of body %d in %s%s"
                 % ("" if args.all else "surface ", args.body, args.vtu,
                    " in the window" if zoom else ""))
    points.sort()
    values = [p[3] for p in points]
    shown = [p for p in points if p[3] > 0.] if args.log else points
    if args.log and not shown:
        sys.exit("--log: no positive %s on body %d" % (args.field, args.body))
    if args.range:
        lo, hi = (float(v) for v in args.range.split(","))
    else:
        lo, hi = min(p[3] for p in shown), max(p[3] for p in shown)
    if hi <= lo:
        hi = lo * 10. if args.log else lo + 1.0
    norm = matplotlib.colors.LogNorm(lo, hi) if args.log else \
        matplotlib.colors.Normalize(lo, hi)

    size = 16 if zoom else 4
    fig, ax = plt.subplots(figsize=(7, 6))
    if args.log:
        rest = [p for p in points if p[3] <= 0.]
        ax.scatter([p[1] for p in rest], [p[2] for p in rest], s=size,
                   color="0.8", linewidths=0)
    drawn = ax.scatter([p[1] for p in shown], [p[2] for p in shown],
                       c=[p[3] for p in shown], s=size, cmap="viridis",
                       norm=norm, linewidths=0)
    ax.set_aspect("equal")
    ax.set_xlabel("xyz"[u_axis] + " [m]")
    ax.set_ylabel("xyz"[v_axis] + " [m]")
    ax.set_title(args.title or "%s: body %d, %s, seen along %s"
                 % (args.vtu.split("/")[-1], args.body, args.field,
                    args.view))
    fig.colorbar(drawn, ax=ax, label=args.field)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print("wrote %s: %d particles, %s from %g to %g"
          % (args.output, len(points), args.field, min(values), max(values)))


if __name__ == "__main__":
    main()
