"""What the plot-script tests (tests/scripts/test_*.py) share: run a
script of scripts/ with Debian's python3, check its printout, its exit
status and the PNG it writes, collect the failures and report them.

    check = ScriptCheck(sys.argv, "plot_vtu_section.py", "section.png")
    check.expect([vtu, "--plane", "z=0.5"], "pressure from 4.5 to 9.5")
    check.refuse([vtu, "--plane", "w=1"], "write x=V")
    check.png_is(1100, 450)
    check.finish()
"""
import os
import struct
import subprocess
import sys


def png_size(path):
    """(width, height) from a PNG's IHDR chunk; None if not a PNG."""
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def write_vtu(grid, path):
    """An ASCII VTU of a vtkUnstructuredGrid, as pfem writes them."""
    import vtk
    writer = vtk.vtkXMLUnstructuredGridWriter()
    writer.SetFileName(path)
    writer.SetDataModeToAscii()
    writer.SetInputData(grid)
    writer.Write()


class ScriptCheck:
    """argv: the test's own (<source dir> <scratch dir>); script: a file
    of scripts/; png: the name of the PNG each run writes (-o), in the
    scratch folder."""

    def __init__(self, argv, script, png):
        self.source, self.scratch = argv[1], argv[2]
        self.script = os.path.join(self.source, "scripts", script)
        os.makedirs(self.scratch, exist_ok=True)
        self.png = os.path.join(self.scratch, png)
        self.failed = []

    def path(self, name):
        return os.path.join(self.scratch, name)

    def run(self, args):
        if os.path.exists(self.png):
            os.remove(self.png)
        return subprocess.run([sys.executable, self.script] + list(args) +
                              ["-o", self.png], capture_output=True, text=True)

    def expect(self, args, text):
        """The run succeeds and prints text."""
        r = self.run(args)
        if r.returncode != 0 or text not in r.stdout:
            self.failed.append("%s: exit %d, '%s', expected '%s'"
                               % (" ".join(args), r.returncode,
                                  (r.stdout + r.stderr).strip(), text))
        return r

    def refuse(self, args, message):
        """The run fails, says message on stderr and writes no PNG."""
        r = self.run(args)
        if r.returncode == 0 or message not in r.stderr or \
                os.path.exists(self.png):
            self.failed.append("%s: exit %d, '%s', expected '%s' and no PNG"
                               % (" ".join(args), r.returncode,
                                  r.stderr.strip(), message))

    def png_is(self, width, height):
        """The last run's PNG has these pixel sizes."""
        got = png_size(self.png) if os.path.exists(self.png) else None
        if got != (width, height):
            self.failed.append("the PNG is %s pixels, expected %d x %d"
                               % (got, width, height))

    def finish(self):
        for f in self.failed:
            print("FAILED: " + f)
        sys.exit(1 if self.failed else 0)
