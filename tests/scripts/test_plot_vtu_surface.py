#!/usr/bin/env python3
"""ctest scripts/plot_vtu_surface: scripts/plot_vtu_surface.py on a VTU
written here with VTK (so the expected counts are known exactly).

The VTU has 12 particles in two bodies (PointData "body" 0 and 1, as pfem
writes them: Body 1 and Body 2), some on the free surface, with a scalar
wear_volume and a vector velocity. Checked:
- --body 2 draws the 4 surface particles of body 2 (not its 2 inner ones,
  not body 1's), and names the range of wear_volume over them: 0 to 3e-06;
- --all draws its 6 particles (range 0 to 5e-06);
- --log draws the same 4, the colour scale over the positive values;
- velocity:mag is the magnitude (3-4-0: 5), velocity:1 a component;
- --xlim 0.5,1.5 (seen along -x: the picture's horizontal axis is y)
  keeps the 2 surface particles of body 2 at y = 1: 2e-06 to 3e-06;
- the PNG is a PNG of 7 x 6 inches at 120 dpi: 840 x 720 pixels;
- a missing field, a component out of range, a body without particles,
  an empty window and a reversed one are refused with a nonzero exit and
  a message.
Usage: test_plot_vtu_surface.py <source dir> <scratch dir>
"""
import sys

import vtk

from script_check import ScriptCheck, write_vtu

check = ScriptCheck(sys.argv, "plot_vtu_surface.py", "surface.png")
vtu = check.path("two_bodies.vtu")

# body 0: 6 particles; body 1: 6 particles, 4 of them on the surface
rows = [  # x, y, z, body, surface, wear, velocity
    (0, 0, 0, 0, 1, 9e-6, (1, 0, 0)), (1, 0, 0, 0, 1, 9e-6, (1, 0, 0)),
    (0, 1, 0, 0, 0, 9e-6, (1, 0, 0)), (1, 1, 0, 0, 1, 9e-6, (1, 0, 0)),
    (0, 0, 1, 0, 1, 9e-6, (1, 0, 0)), (1, 0, 1, 0, 0, 9e-6, (1, 0, 0)),
    (2, 0, 0, 1, 1, 0.0, (3, 4, 0)), (3, 0, 0, 1, 1, 1e-6, (3, 4, 0)),
    (2, 1, 0, 1, 1, 2e-6, (0, 2, 0)), (3, 1, 0, 1, 1, 3e-6, (0, 2, 0)),
    (2, 0, 1, 1, 0, 4e-6, (0, 0, 1)), (3, 0, 1, 1, 0, 5e-6, (0, 0, 1)),
]
points = vtk.vtkPoints()
grid = vtk.vtkUnstructuredGrid()
arrays = {}
for name, n in (("body", 1), ("free_surface", 1), ("wear_volume", 1),
                ("velocity", 3)):
    a = vtk.vtkDoubleArray()
    a.SetName(name)
    a.SetNumberOfComponents(n)
    arrays[name] = a
for x, y, z, b, s, w, v in rows:
    points.InsertNextPoint(x, y, z)
    arrays["body"].InsertNextValue(b)
    arrays["free_surface"].InsertNextValue(s)
    arrays["wear_volume"].InsertNextValue(w)
    arrays["velocity"].InsertNextTuple3(*v)
grid.SetPoints(points)
for i in range(len(rows)):
    grid.InsertNextCell(vtk.VTK_VERTEX, 1, [i])
for a in arrays.values():
    grid.GetPointData().AddArray(a)
write_vtu(grid, vtu)


check.expect([vtu, "--body", "2", "--field", "wear_volume", "--view=-x"],
             "4 particles, wear_volume from 0 to 3e-06")
check.png_is(840, 720)
for args, text in (
        (["--body", "2", "--all"], "6 particles, wear_volume from 0 to 5e-06"),
        (["--body", "2", "--log", "--view=+z"],
         "4 particles, wear_volume from 0 to 3e-06"),
        (["--body", "2", "--field", "velocity:mag", "--view=+y"],
         "4 particles, velocity:mag from 2 to 5"),
        (["--body", "2", "--field", "velocity:1"],
         "4 particles, velocity:1 from 2 to 4"),
        (["--body", "1"], "4 particles, wear_volume from 9e-06 to 9e-06"),
        (["--body", "2", "--xlim", "0.5,1.5", "--ylim=-1,1"],
         "2 particles, wear_volume from 2e-06 to 3e-06")):
    check.expect([vtu] + args, text)

for args, message in ((["--field", "stress"], "no point field stress"),
                      (["--field", "velocity:3"], "has 3 components"),
                      (["--body", "3"], "no surface particles of body 3"),
                      (["--body", "2", "--xlim", "5,6"], "in the window"),
                      (["--xlim", "1,0"], "lo must be below hi")):
    check.refuse([vtu] + args, message)
check.finish()
