"""jetddp.path: one problem along a sweep of lambdas, each solve warm-started from the one
before, as `jetddp path` solves it (docs/lambda_paths.md); the rows of its path.csv.

    t = jetddp.path(jetddp.cartpole(loss="huber", beta=1e-3), np.logspace(2, -2, 25))
    t["lambda"], t["cost"], t["zero_controls"], t["start"]      # "cold", "forward", "backward"
    t["task_reached"], t["bounds_violation"], t["repriced"]     # a warm start left as it was

The lambdas are swept from the largest down (a warm start stays in its neighbour's basin, and
the sparse ones serve the denser problems well); upwards=True sweeps up, both_directions=True
solves each lambda from both neighbours and keeps the cheaper. Rows come in sweep order.
"""
import numpy as np

from . import _jetddp
from .problems import Problem, flags_of
from .tables import dtype_of, parse_row, table

DTYPE = dtype_of(_jetddp.path_header, {
    "start": "U8", "solves": "i8", "status": "U24", "converged": "?", "iterations": "i8",
    "zero_controls": "i8", "exact_zero_controls": "i8", "num_controls": "i8",
    "task_reached": "U1", "repriced": "?"})


def path(problem, lambdas, upwards=False, both_directions=False, progress=True, output=None,
         **options):
    """Solves `problem` (its loss and beta) at every lambda (one value for every control) and
    returns the path table (path.csv's columns; pandas when installed, else numpy, or
    output="numpy"|"pandas"). options: solve settings (solver="fddp", max_iter=...).
    Progress on stderr after every solve unless progress=False; Ctrl-C stops after a solve."""
    if not isinstance(problem, Problem):
        raise TypeError("path: expected a jetddp.Problem (e.g. jetddp.cartpole()), got %r"
                        % (problem,))
    table([], DTYPE, output)  # a bad output fails before any solve
    values = [float(v) for v in np.atleast_1d(lambdas)]
    rows = _jetddp.path(problem._handle, flags_of(dict(problem.settings, **options)), values,
                        bool(upwards), bool(both_directions), bool(progress))
    return table([parse_row(r, DTYPE) for r in rows], DTYPE, output)
