#!/usr/bin/env python3
"""ctest scripts/plot_vtu_section: scripts/plot_vtu_section.py on a VTU
written here with VTK, with fields linear in x (so their values on a
section are known exactly: VTK's cutter interpolates linearly along the cut
edges, exact for a linear field).

The VTU has two unit cubes, each cut into the 6 tetrahedra about its
diagonal (CellData and PointData "body" 0 and 1, as pfem writes Body 1 and
Body 2): the first at the origin, the second at x = 2. PointData
"pressure" = 2x + 3y + z, "acceleration" = (3, 4, 0). Checked:
- the section z = 0.5 of body 2 cuts 9 edges (4 vertical, 4 face diagonals,
  the cube's diagonal) and the pressure on it runs from 4.5 to 9.5
  (x in [2, 3], y in [0, 1]); of body 1, from 0.5 to 5.5;
- x = 2.25 cuts body 2 only, pressure from 4.5 to 8.5;
- acceleration:mag is 5 (3-4-0) and acceleration:1 is 4;
- --log draws the same section;
- two files side by side make a PNG of 11 x 4.5 inches at 100 dpi:
  1100 x 450 pixels;
- a plane that misses the body, a bad plane, a missing field, a body
  without cells and a wrong number of titles are refused with a nonzero
  exit and a message.
Usage: test_plot_vtu_section.py <source dir> <scratch dir>
"""
import sys

import vtk

from script_check import ScriptCheck, write_vtu

check = ScriptCheck(sys.argv, "plot_vtu_section.py", "section.png")
vtu = check.path("two_cubes.vtu")

corners = [(i & 1, (i >> 1) & 1, (i >> 2) & 1) for i in range(8)]
# the 6 tetrahedra of a cube about its diagonal 0-7 (Kuhn)
tets = [(0, 1, 3, 7), (0, 1, 5, 7), (0, 2, 3, 7), (0, 2, 6, 7),
        (0, 4, 5, 7), (0, 4, 6, 7)]
points = vtk.vtkPoints()
grid = vtk.vtkUnstructuredGrid()
arrays = {}
for name, n in (("body", 1), ("pressure", 1), ("acceleration", 3)):
    a = vtk.vtkDoubleArray()
    a.SetName(name)
    a.SetNumberOfComponents(n)
    arrays[name] = a
cell_body = vtk.vtkDoubleArray()
cell_body.SetName("body")
for b, x0 in ((0, 0.0), (1, 2.0)):
    for x, y, z in corners:
        points.InsertNextPoint(x0 + x, y, z)
        arrays["body"].InsertNextValue(b)
        arrays["pressure"].InsertNextValue(2 * (x0 + x) + 3 * y + z)
        arrays["acceleration"].InsertNextTuple3(3, 4, 0)
grid.SetPoints(points)
for b in (0, 1):
    for t in tets:
        grid.InsertNextCell(vtk.VTK_TETRA, 4, [8 * b + k for k in t])
        cell_body.InsertNextValue(b)
for a in arrays.values():
    grid.GetPointData().AddArray(a)
grid.GetCellData().AddArray(cell_body)
write_vtu(grid, vtu)


check.expect([vtu, "--body", "2", "--plane", "z=0.5", "--field", "pressure"],
             "9 points on the section z = 0.5 of body 2, pressure from 4.5 to "
             "9.5")
check.expect([vtu, "--body", "1", "--plane", "z=0.5", "--field", "pressure"],
             "9 points on the section z = 0.5 of body 1, pressure from 0.5 to "
             "5.5")
check.expect([vtu, "--body", "2", "--plane", "x=2.25", "--field", "pressure"],
             "pressure from 4.5 to 8.5")
check.expect([vtu, "--body", "2", "--plane", "y=0.5"],
             "acceleration:mag from 5 to 5")
check.expect([vtu, "--body", "2", "--plane", "y=0.5", "--field",
              "acceleration:1"], "acceleration:1 from 4 to 4")
check.expect([vtu, "--body", "2", "--plane", "z=0.5", "--field", "pressure",
              "--log"], "pressure from 4.5 to 9.5")
check.expect([vtu, vtu, "--body", "2", "--plane", "z=0.5", "--field",
              "pressure", "--titles", "a,b"], "wrote")
check.png_is(1100, 450)

for args, message in (
        (["--body", "2", "--plane", "z=5"], "does not cut body 2"),
        (["--plane", "w=1"], "write x=V, y=V or z=V"),
        (["--plane", "x=a"], "a is not a number"),
        (["--field", "stress"], "no point field stress"),
        (["--body", "3"], "no cells of body 3"),
        (["--titles", "a,b"], "2 titles for 1 files")):
    check.refuse([vtu] + args, message)
check.finish()
