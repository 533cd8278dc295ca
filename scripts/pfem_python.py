"""Imported first by pfem's plot scripts: the modules they need, or a
clear way to get them.

A python3 earlier on the PATH (a pyenv, a conda, a module) may lack
matplotlib, numpy or VTK while Debian's /usr/bin/python3 has them
(scripts/pfem-setup installs python3-matplotlib and python3-vtk9 there).
require() runs the script again under /usr/bin/python3 when the running
interpreter lacks a module that one has, and otherwise stops with the
package to install, instead of an ImportError traceback.
"""

import importlib.util
import os
import subprocess
import sys

DEBIAN_PYTHON = "/usr/bin/python3"
PACKAGES = {
    "matplotlib": "python3-matplotlib",
    "numpy": "python3-numpy",
    "vtk": "python3-vtk9",
}


def _has(module, python=None):
    if python is None:
        return importlib.util.find_spec(module) is not None
    probe = "import importlib.util, sys; " \
            "sys.exit(importlib.util.find_spec(%r) is None)" % module
    return subprocess.run([python, "-c", probe]).returncode == 0


def require(*modules):
    """Make sure the modules can be imported (see the module's text)."""
    missing = [m for m in modules if not _has(m)]
    if not missing:
        return
    here = os.path.realpath(sys.executable or "")
    if (os.path.exists(DEBIAN_PYTHON)
            and here != os.path.realpath(DEBIAN_PYTHON)
            and not os.environ.get("PFEM_PYTHON_RETRIED")
            and all(_has(m, DEBIAN_PYTHON) for m in missing)):
        os.environ["PFEM_PYTHON_RETRIED"] = "1"
        os.execv(DEBIAN_PYTHON, [DEBIAN_PYTHON] + sys.argv)
    script = os.path.basename(sys.argv[0]) if sys.argv else "the script"
    names = ", ".join(missing)
    packages = " ".join(PACKAGES.get(m, "python3-" + m) for m in missing)
    sys.exit("%s: needs the Python module(s) %s, which %s lacks. Install "
             "them (Debian: apt-get install %s, or scripts/pfem-setup), or "
             "run the script with a python3 that has them."
             % (script, names, sys.executable or "this python", packages))
