"""Start-up hook of the folder that holds the package jetddp (<build>/python, copied there by
python/CMakeLists.txt, and the installed package's folder): Python runs it when PYTHONPATH
names that folder.

An interpreter of the version jetddp was built for, but without the build interpreter's
packages (pyenv's or a virtualenv's python3 first on PATH, without numpy), gets that
interpreter's package folders (numpy, Dask) at the end of sys.path, so that `import numpy`
works before `import jetddp` as well as after it. Then the sitecustomize this file shadows, if
there is one (Debian's), runs as it would have.
"""
import importlib.util
import os
import sys


def _borrow_build_packages():
    if importlib.util.find_spec("numpy") is not None:
        return
    build = {}
    try:
        with open(os.path.join(os.path.dirname(__file__), "jetddp", "_build.py")) as f:
            exec(f.read(), build)  # the CMake-written facts: interpreter, version, folders
    except OSError:
        return
    if tuple(sys.version_info[:2]) == build.get("PYTHON_VERSION"):
        sys.path.extend(p for p in build.get("SITE_PACKAGES", []) if p not in sys.path)


def _run_shadowed():
    here = os.path.dirname(os.path.abspath(__file__))
    for entry in sys.path:
        if os.path.abspath(entry or os.curdir) == here:
            continue
        candidate = os.path.join(entry or os.curdir, "sitecustomize.py")
        if os.path.isfile(candidate):
            spec = importlib.util.spec_from_file_location("_shadowed_sitecustomize", candidate)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
            return


_borrow_build_packages()
_run_shadowed()
