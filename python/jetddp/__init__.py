"""JetDDP from Python: sparsity-inducing optimal control by DDP (Dinev, Merkt et al., ICRA 2021).

    import jetddp
    r = jetddp.solve(jetddp.cartpole(loss="huber", beta=1e-3, lam=25))
    print(r)                       # the program's summary
    r.cost, r.zero_controls, r.X.shape, r.U.shape, r.K.shape, r.history["cost"]
    jetddp.solve(jetddp.cartpole(), solver="lbfgs", max_iter=2000)        # NLopt single shooting
    jetddp.solve(p, init=r.U)                                             # a warm start
    jetddp.solve(p, callback=lambda rec: rec["iteration"] >= 10)          # True stops
    t = jetddp.grid(jetddp.cartpole, ["huber", "l1"], [1e-3], [1, 10])    # threads or Dask
    t = jetddp.path(jetddp.cartpole(), np.logspace(2, -2, 25))            # warm-started sweep
    r = jetddp.solve(jetddp.cartpole(), target_zeros=0.8)                 # the lambda search
    c = jetddp.compare(jetddp.cartpole(), ["boxfddp", "lbfgs"])           # jetddp compare
    m = jetddp.mpc(jetddp.cartpole(), mass_error=0.1)                     # jetddp mpc
    jetddp.plot(r, "run.png")

Problems: cartpole, pendulum, double_integrator, satellite, valkyrie, quadrotor, each taking the
settings of `jetddp solve` as keywords (jetddp.problems explains the mapping; help(jetddp.cartpole)
lists them). Bad settings raise ValueError with the program's message.
"""
import os as _os
import sys as _sys

try:
    import numpy as _np
except ImportError:
    # Another interpreter of the version the module was built for (pyenv's or a virtualenv's
    # python3 first on PATH, without numpy): take the build interpreter's packages (numpy,
    # Dask), which the module was built and tested with.
    from . import _build

    if tuple(_sys.version_info[:2]) != _build.PYTHON_VERSION:
        raise ImportError("jetddp was built for Python %d.%d (%s), this is %d.%d" % (
            _build.PYTHON_VERSION + (_build.PYTHON_EXECUTABLE,) + tuple(_sys.version_info[:2])))
    _sys.path.extend(p for p in _build.SITE_PACKAGES if p not in _sys.path)
    try:
        import numpy as _np
    except ImportError as e:
        raise ImportError("jetddp needs numpy (Debian: apt-get install python3-numpy, for %s)"
                          % _build.PYTHON_EXECUTABLE) from e

# An installed package (<prefix>/lib/pythonX.Y/dist-packages/jetddp) finds the shipped data of
# its prefix (<prefix>/share/jetddp) first, as the installed program does.
_PREFIX_DATA = _os.path.normpath(_os.path.join(_os.path.dirname(__file__), *[".."] * 4, "share",
                                             "jetddp"))
if "JETDDP_DATA_DIR" not in _os.environ and _os.path.isdir(_PREFIX_DATA):
    _os.environ["JETDDP_DATA_DIR"] = _PREFIX_DATA

from . import _build, _jetddp  # noqa: E402,F401
from .grid import GridFailed, GridInterrupted, grid, write_csv  # noqa: E402
from .compare import Comparison, compare  # noqa: E402
from .mpc import ClosedLoop, mpc  # noqa: E402
from .path import DTYPE as _PATH_DTYPE  # noqa: E402
from .path import path  # noqa: E402
from .plotting import plot  # noqa: E402
from .problems import SEARCH_KEYWORDS as _SEARCH_KEYWORDS  # noqa: E402
from .problems import SELECTION_KEYWORDS as _SELECTION_KEYWORDS  # noqa: E402
from .problems import TARGET_KEYWORDS as _TARGET_KEYWORDS  # noqa: E402
from .problems import Problem, flags_of, problem_factory  # noqa: E402
from .tables import parse_row as _parse_row  # noqa: E402
from .tables import table as _table  # noqa: E402
from .result import Result  # noqa: E402

__version__ = _jetddp.__version__
data_file = _jetddp.data_file  # data_file("valkyrie/valkyrie.urdf"): the path the problems use

for _handle in _jetddp.builtin_problems():
    _name = _handle.name.replace("-", "_")
    globals()[_name] = problem_factory(_handle, __name__, _name)
del _handle, _name


def solve(problem, solver=None, max_iter=None, init=None, callback=None, **options):
    """Solves `problem` (a jetddp.Problem) and returns a jetddp.Result.

    With target_zeros=F (exact=True counts exact zeros; max_task_cost=C bounds the task cost of
    the answer, which must also reach the problem's task unless ignore_task=True) or
    max_task_cost=C alone (and max_solves=N), the lambda search of `jetddp solve --target-zeros F`: the result is the solve at the lambda
    found (r.target_met, r.target_lambda, r.target_measure, ...) and r.search the table of every
    solve (path.csv's columns). With select_joints=True (select_rounds=, select_groups=), the
    control selection of `jetddp solve --select-joints`: r.selected names the controls kept,
    r.rounds the count per round. Ctrl-C stops either at the running solve's next iteration.

    solver: "boxfddp" (default of most problems), "fddp", "ddp", "ilqr", "boxddp", "lbfgs" or
        "nlopt:<ALGORITHM>"; max_iter: the iteration (NLopt: evaluation) limit;
    init: None (the problem's initial guess), "rollout" | "hold" | "interpolate" | a
        trajectory.csv path, a (knots - 1, nu) array of controls, or a Result (its U);
    callback: called with each iteration's record (a dict: iteration, cost, gap,
        stationarity, zeros_exact, ...); returning True stops the solve (status
        stopped_by_callback); an exception in it stops the solve and is raised;
    options: any further setting (cost_tol=1e-8, reg_init=0.1, verbose=True, ...), over the
        problem's own; solver_options={"armijo_fraction": 0.2, ...} sets any SolverOptions
        field by name, flag or not.
    """
    if not isinstance(problem, Problem):
        raise TypeError("solve: expected a jetddp.Problem (e.g. jetddp.cartpole()), got %r"
                        % (problem,))
    if callback is not None and not callable(callback):
        raise TypeError("solve: callback must be callable, got %r" % (callback,))
    # The search keywords given (None and False: not given).
    search = {k: v for k, v in ((k, options.pop(k)) for k in list(options)
                                if k in _SEARCH_KEYWORDS) if v is not None and v is not False}
    settings = dict(problem.settings)
    settings.update(options)
    if solver is not None:
        settings["solver"] = solver
    if max_iter is not None:
        settings["max_iter"] = max_iter
    if search:
        return _search(problem, settings, search, init, callback)
    start = None
    if isinstance(init, _os.PathLike):
        init = _os.fspath(init)
    if isinstance(init, str):
        settings["init"] = init
    elif isinstance(init, Result):
        start = init.U
    elif init is not None:
        start = _np.asarray(init, dtype=float)
    return Result(_jetddp.solve(problem._handle, flags_of(settings), start, callback))


def _search(problem, settings, search, init, callback):
    """jetddp.solve's lambda search or control selection (the program's own code)."""
    target = [k for k in _TARGET_KEYWORDS if k in search]
    selection = [k for k in _SELECTION_KEYWORDS if k in search]
    kind = "a lambda search" if target else "a control selection"
    if target and selection:
        raise ValueError("solve: the lambda search and the control selection exclude each other "
                         "(%s= with %s=)" % (target[0], selection[0]))
    for name in ("exact", "ignore_task", "max_solves"):
        if name in target and "target_zeros" not in target and "max_task_cost" not in target:
            raise ValueError("solve: max_solves= applies to target_zeros= or max_task_cost= only"
                             if name == "max_solves" else
                             "solve: %s= applies to target_zeros= only" % name)
    for name in ("select_rounds", "select_groups"):
        if name in selection and not {"select_joints", "select_controls"} & set(selection):
            raise ValueError("solve: %s= applies to select_joints=True only" % name)
    if init is not None:
        raise ValueError("solve: init= does not apply to %s (its solves start from the problem's "
                         "own guess and from each other)" % kind)
    if callback is not None:
        raise ValueError("solve: callback= does not apply to %s (it runs many solves)" % kind)
    flags = flags_of(settings) + flags_of(search, search=True)
    if target:
        raw = _jetddp.search(problem._handle, flags)
        result = Result(raw)
        result.search = _table([_parse_row(r, _PATH_DTYPE) for r in raw["search_rows"]], _PATH_DTYPE,
                              None)
        result._files["search.csv"] = raw["search_csv"]
        return result
    raw = _jetddp.select(problem._handle, flags)
    result = Result(raw)
    result.selected = list(raw["selected"])
    result.rounds = list(raw["rounds"])
    return result


def view(run, path=None, cell=None):
    """Writes the self-contained HTML page that plays a run in a browser (as `jetddp view`)
    and returns its path.

    run: a jetddp.Result, or a run folder of `jetddp solve --out`, `jetddp mpc --out` or
        `jetddp path --out` (then `cell`: its row in path.csv);
    path: the page to write (default: "view.html" beside the run folder's files; for a
        Result, "view.html" in the current directory).
    """
    import tempfile
    if isinstance(run, Result):
        target = _os.path.abspath(path or "view.html")
        with tempfile.TemporaryDirectory(prefix="jetddp-view-") as folder:
            run.save(folder)
            _jetddp.view_folder(folder, target, -1, "jetddp.solve result")
        return target
    if not isinstance(run, (str, _os.PathLike)):
        raise TypeError("view: expected a jetddp.Result or a run folder path, got %r" % (run,))
    if cell is not None and (not isinstance(cell, int) or isinstance(cell, bool) or cell < 0):
        raise ValueError("view: cell must be an integer >= 0, got %r" % (cell,))
    return _jetddp.view_folder(_os.fspath(run), "" if path is None else _os.fspath(path),
                               -1 if cell is None else cell)


__all__ = ["Problem", "Result", "solve", "compare", "Comparison", "mpc", "ClosedLoop", "path",
           "grid", "GridInterrupted", "GridFailed", "write_csv", "view", "plot",
           "problem_factory", "flags_of", "data_file"] + [
               h.name.replace("-", "_") for h in _jetddp.builtin_problems()]
