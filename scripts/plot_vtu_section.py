#!/usr/bin/env python3
"""Draw a point field on a plane section of one body of 3D pfem VTUs, to a PNG.

The section view of a 3D run, as the paper's Fig. 22 (contour lines of the
accelerations the excavation sends into the ground): the body's
tetrahedra are cut by the plane AXIS = VALUE with VTK's cutter (the field
interpolated linearly along the cut edges, as ParaView's Slice does), and
the field is drawn as filled contours with contour lines. Several VTUs
(stages of a run) are drawn side by side on one colour scale.

    /usr/bin/python3 scripts/plot_vtu_section.py \\
        results/roadheader_3d/roadheader_3d_00005.vtu \\
        results/roadheader_3d/roadheader_3d_00018.vtu --body 1 \\
        --field acceleration:mag --plane x=0 --titles "t = 5 s,t = 18 s" \\
        -o accelerations.png

Options:
    --body B        the body, numbered as in the input (Body B; the VTU's
                    "body" counts from 0); default 1
    --field NAME    a PointData array (default acceleration:mag); NAME:mag
                    the magnitude of a vector array, NAME:i its component i
    --plane A=V     the section plane: A is x, y or z, V its value in m
                    (default x=0)
    --levels N      contour levels (default 12)
    --range lo,hi   colour scale (default min,max over all sections; write
                    --range=-1,1 for a negative lo)
    --log           logarithmic levels (values <= 0 are left blank): an
                    acceleration falls by decades away from the source
    --titles a,b,.. one title per VTU (default: the file names)
    -o FILE         the PNG (default section.png)
Prints, per VTU, the number of section points and the field's range on
the section. Reads the files with VTK's own reader (python3-vtk9); needs
python3-matplotlib.
"""
import pfem_python  # noqa: E402  (first: the interpreter)

pfem_python.require('matplotlib', 'vtk')

import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_vtu_surface import field_part, read, vtk  # noqa: E402


def section(path, body, axis, value, spec):
    """The triangles of body `body` (numbered from 1) cut by the plane
    x[axis] = value: (u, v, values, triangles) in the plane's coordinates."""
    grid = read(path)
    field_part(grid, spec)  # refuse a bad field before cutting
    if grid.GetCellData().GetArray("body") is None:
        sys.exit("no cell field body in " + path)
    select = vtk.vtkThreshold()
    select.SetInputData(grid)
    select.SetInputArrayToProcess(0, 0, 0,
                                  vtk.vtkDataObject.FIELD_ASSOCIATION_CELLS,
                                  "body")
    select.SetLowerThreshold(body - 1 - 0.5)
    select.SetUpperThreshold(body - 1 + 0.5)
    select.SetThresholdFunction(vtk.vtkThreshold.THRESHOLD_BETWEEN)
    select.Update()
    if select.GetOutput().GetNumberOfCells() == 0:
        sys.exit("no cells of body %d in %s" % (body, path))
    plane = vtk.vtkPlane()
    origin = [0.0, 0.0, 0.0]
    origin[axis] = value
    normal = [0.0, 0.0, 0.0]
    normal[axis] = 1.0
    plane.SetOrigin(*origin)
    plane.SetNormal(*normal)
    cutter = vtk.vtkCutter()
    cutter.SetInputConnection(select.GetOutputPort())
    cutter.SetCutFunction(plane)
    cutter.GenerateTrianglesOn()
    # one point per cut edge: the cutter gives each tetrahedron's polygon
    # its own points
    merge = vtk.vtkCleanPolyData()
    merge.SetInputConnection(cutter.GetOutputPort())
    merge.Update()
    cut = merge.GetOutput()
    if cut.GetNumberOfPoints() == 0:
        sys.exit("the plane %s = %g does not cut body %d in %s"
                 % ("xyz"[axis], value, body, path))
    field, value_of = field_part(cut, spec)
    u_axis, v_axis = [(1, 2), (2, 0), (0, 1)][axis]
    if axis == 1:  # the section y = V seen from +y: x to the right
        u_axis, v_axis = 0, 2
    u, v, values = [], [], []
    for i in range(cut.GetNumberOfPoints()):
        x = cut.GetPoint(i)
        u.append(x[u_axis])
        v.append(x[v_axis])
        values.append(value_of(field.GetTuple(i)))
    triangles = []
    ids = vtk.vtkIdList()
    for c in range(cut.GetNumberOfCells()):
        cut.GetCellPoints(c, ids)
        if ids.GetNumberOfIds() == 3:
            triangles.append([ids.GetId(k) for k in range(3)])
    if not triangles:
        sys.exit("no triangles on the section of body %d in %s" % (body, path))
    return u, v, values, triangles, "xyz"[u_axis], "xyz"[v_axis]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("vtu", nargs="+")
    parser.add_argument("--body", type=int, default=1)
    parser.add_argument("--field", default="acceleration:mag")
    parser.add_argument("--plane", default="x=0")
    parser.add_argument("--levels", type=int, default=12)
    parser.add_argument("--range")
    parser.add_argument("--log", action="store_true")
    parser.add_argument("--titles")
    parser.add_argument("-o", "--output", default="section.png")
    args = parser.parse_args()
    if vtk is None:
        sys.exit("needs VTK's Python module (Debian: python3-vtk9)")
    name, eq, text = args.plane.partition("=")
    if name not in ("x", "y", "z") or not eq:
        sys.exit("--plane %s: write x=V, y=V or z=V" % args.plane)
    try:
        value = float(text)
    except ValueError:
        sys.exit("--plane %s: %s is not a number" % (args.plane, text))
    if args.levels < 2:
        sys.exit("--levels %d: at least 2" % args.levels)
    titles = args.titles.split(",") if args.titles else \
        [os.path.basename(p) for p in args.vtu]
    if len(titles) != len(args.vtu):
        sys.exit("--titles: %d titles for %d files"
                 % (len(titles), len(args.vtu)))
    axis = "xyz".index(name)

    cuts = [section(p, args.body, axis, value, args.field) for p in args.vtu]
    every = [x for c in cuts for x in c[2]]
    positive = [x for x in every if x > 0.]
    if args.range:
        lo, hi = (float(x) for x in args.range.split(","))
    elif args.log:
        if not positive:
            sys.exit("--log: no positive %s on the sections" % args.field)
        lo, hi = min(positive), max(positive)
    else:
        lo, hi = min(every), max(every)
    if args.log and lo <= 0.:
        sys.exit("--log: the range must be positive")
    if hi <= lo:
        hi = lo * 10. if args.log else lo + 1.0
    if args.log:
        levels = [math.exp(math.log(lo) + (math.log(hi) - math.log(lo)) * k
                           / (args.levels - 1)) for k in range(args.levels)]
        norm = matplotlib.colors.LogNorm(lo, hi)
    else:
        levels = [lo + (hi - lo) * k / (args.levels - 1)
                  for k in range(args.levels)]
        norm = matplotlib.colors.Normalize(lo, hi)

    n = len(cuts)
    fig, axes = plt.subplots(1, n, figsize=(5.5 * n, 4.5), squeeze=False)
    filled = None
    for ax, cut, title, path in zip(axes[0], cuts, titles, args.vtu):
        u, v, values, triangles, u_name, v_name = cut
        mesh = matplotlib.tri.Triangulation(u, v, triangles)
        shown = [min(max(x, lo), hi) for x in values]
        if args.log:
            mesh.set_mask([min(values[i] for i in t) <= 0. for t in triangles])
        filled = ax.tricontourf(mesh, shown, levels=levels, norm=norm,
                                cmap="viridis", extend="neither")
        if max(shown) > min(shown):  # a constant field has no lines
            ax.tricontour(mesh, shown, levels=levels, colors="k",
                          linewidths=0.4)
        ax.set_aspect("equal")
        ax.set_xlabel(u_name + " [m]")
        ax.set_ylabel(v_name + " [m]")
        ax.set_title(title)
        print("%s: %d points on the section %s = %g of body %d, %s from %g "
              "to %g" % (os.path.basename(path), len(u), name, value,
                         args.body, args.field, min(values), max(values)))
    fig.colorbar(filled, ax=list(axes[0]), label=args.field,
                 ticks=levels[::2] if len(levels) > 6 else levels,
                 format="%.2g")
    fig.savefig(args.output, dpi=100)
    print("wrote " + args.output)


if __name__ == "__main__":
    main()
