#!/usr/bin/env python3
"""ctest scripts/vtu_format: the two encodings of Output/VTU format, read
back by VTK's own readers as ParaView reads them.

prm/cantilever_2d.prm runs four times: serial and on 2 MPI ranks, each
with VTU format = binary (the default: zlib-compressed, base64) and
ascii. For every written step, checked:
- vtkXMLUnstructuredGridReader (vtkXMLPUnstructuredGridReader for the
  PVTUs of 2 ranks) reads the binary file without an error or a warning,
  with the same number of points and cells, the same cell types and
  connectivity, and the same point and cell arrays (names, components) as
  the ascii file;
- every Float64 array agrees with the ascii one to 5e-9 of the largest
  magnitude of the array, and the point coordinates to 5e-9 of the
  largest coordinate: the ascii file holds 9 significant digits, whose
  rounding is at most half a unit of the 9th, 5e-9 relative; the integer
  arrays (body, material, flags, id) are equal;
- scripts/plot_vtu_field.py (which decodes the XML itself, without VTK)
  reads the binary file to the same von_mises values;
- the binary file is at most 0.7 times the size of the ascii one (the
  point of compression; 0.54 on this beam, 0.5 to 0.6 on the bench
  sizes, doc/performance.md).
Usage: test_vtu_format.py <source dir> <scratch dir> <pfem> <mpiexec>
"""
import glob
import os
import subprocess
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

source, scratch, pfem, mpiexec = sys.argv[1:5]
sys.path.insert(0, os.path.join(source, "scripts"))
import plot_vtu_field  # noqa: E402

os.makedirs(scratch, exist_ok=True)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1",
           OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")
failed = []


def check(condition, what):
    if not condition:
        failed.append(what)
        print("FAILED: " + what)


def run(ranks, fmt):
    out = os.path.join(scratch, "%s-np%d" % (fmt, ranks))
    command = [pfem, os.path.join(source, "prm", "cantilever_2d.prm"),
               "--set", "Output/Directory=" + out,
               "--set", "Output/VTU format=" + fmt,
               "--set", "Output/Progress=false"]
    if ranks > 1:
        command = [mpiexec, "-np", str(ranks)] + command
    r = subprocess.run(command, capture_output=True, text=True, env=env,
                       cwd=scratch)
    check(r.returncode == 0, "%s on %d ranks ran (%s)" % (fmt, ranks,
                                                          r.stderr[-500:]))
    return out


def read(path):
    reader = (vtk.vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu")
              else vtk.vtkXMLUnstructuredGridReader())
    messages = []
    observer = vtk.vtkFileOutputWindow()  # keep VTK quiet on the console
    observer.SetFileName(os.path.join(scratch, "vtk-messages.txt"))
    vtk.vtkOutputWindow.SetInstance(observer)
    reader.AddObserver("ErrorEvent", lambda o, e: messages.append(e))
    reader.AddObserver("WarningEvent", lambda o, e: messages.append(e))
    reader.SetFileName(path)
    reader.Update()
    check(not messages, "VTK reads %s without a message" % path)
    return reader.GetOutput()


def arrays(data):
    return {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i))
            for i in range(data.GetNumberOfArrays())}


def compare(binary_path, ascii_path):
    b, a = read(binary_path), read(ascii_path)
    name = os.path.basename(binary_path)
    check(b.GetNumberOfPoints() == a.GetNumberOfPoints() > 0,
          name + ": the points")
    check(b.GetNumberOfCells() == a.GetNumberOfCells() > 0,
          name + ": the cells")
    check(np.array_equal(vtk_to_numpy(b.GetCellTypesArray()),
                         vtk_to_numpy(a.GetCellTypesArray())),
          name + ": the cell types")
    check(np.array_equal(vtk_to_numpy(b.GetCells().GetData()),
                         vtk_to_numpy(a.GetCells().GetData())),
          name + ": the connectivity")
    pb = vtk_to_numpy(b.GetPoints().GetData())
    pa = vtk_to_numpy(a.GetPoints().GetData())
    check(np.max(np.abs(pb - pa)) <= 5e-9 * np.max(np.abs(pa)),
          name + ": the coordinates")
    for section in ("GetPointData", "GetCellData"):
        xb, xa = (arrays(getattr(g, section)()) for g in (b, a))
        check(list(xb) == list(xa), name + ": the arrays of " + section)
        for key in xb:
            x, y = xb[key], xa.get(key)
            if y is None or x.shape != y.shape:
                check(False, "%s: %s has the shape of ascii" % (name, key))
                continue
            if np.issubdtype(x.dtype, np.integer):
                check(np.array_equal(x, y), "%s: %s equal" % (name, key))
            else:
                scale = max(np.max(np.abs(y)), 1e-300)
                worst = np.max(np.abs(x - y)) / scale
                check(worst <= 5e-9, "%s: %s within 5e-9 (%.2g)"
                      % (name, key, worst))
    return b.GetNumberOfPoints()


for ranks in (1, 2):
    outs = {fmt: run(ranks, fmt) for fmt in ("binary", "ascii")}
    pattern = "cantilever_2d_*.vtu" if ranks == 1 else "cantilever_2d_*.pvtu"
    files = sorted(glob.glob(os.path.join(outs["binary"], pattern)))
    check(len(files) == 11, "%d ranks: 11 files (%d)" % (ranks, len(files)))
    for path in files:
        compare(path, os.path.join(outs["ascii"], os.path.basename(path)))
    if ranks == 1 and files:
        last = os.path.basename(files[-1])
        vb = plot_vtu_field.read_vtu(os.path.join(outs["binary"], last))
        va = plot_vtu_field.read_vtu(os.path.join(outs["ascii"], last))
        sb = plot_vtu_field.field_values(vb, "von_mises")[0]
        sa = plot_vtu_field.field_values(va, "von_mises")[0]
        check(np.max(np.abs(sb - sa)) <= 5e-9 * np.max(np.abs(sa)),
              "plot_vtu_field reads the binary von_mises")
        check(np.array_equal(vb["conn"], va["conn"]),
              "plot_vtu_field reads the binary connectivity")
        ratio = (os.path.getsize(files[-1]) /
                 os.path.getsize(os.path.join(outs["ascii"], last)))
        print("binary / ascii size: %.3f" % ratio)
        check(ratio <= 0.7, "binary at most 0.7 of ascii (%.3f)" % ratio)

if failed:
    print("FAILED: %d checks" % len(failed))
    sys.exit(1)
print("vtu_format: all checks passed")
