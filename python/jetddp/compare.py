"""jetddp.compare: several solvers on the identical problem, as `jetddp compare` runs them
(the same code: app/compare_command.hpp).

    c = jetddp.compare(jetddp.cartpole(), ["boxfddp", "fddp", "ddp", "lbfgs"])
    print(c)                          # the program's table and notes
    c.table["cost"], c.table["bounds_violation"], c.table["task_reached"]   # compare.csv
    c["lbfgs"].status, c["lbfgs"].history["cost"]   # one solver's summary and iterations
    c.save("runs/compare")            # compare.csv and convergence_<solver>.csv

Two solvers that are the same computation on the problem (fddp and ilqr from a rollout, a box
solver and its plain twin without finite bounds) are solved once: `same_as` names the twin.
"""
import json
import os

import numpy as np

from . import _jetddp
from .problems import Problem, flags_of
from .result import SummaryFields, history_array
from .tables import dtype_of, parse_row, table

# compare.csv's columns that are not float64.
_TYPES = {"solver": "U40", "status": "U24", "converged": "?", "iterations": "i8",
          "evaluations": "i8", "zero_controls": "i8", "zero_controls_tol": "i8",
          "num_controls": "i8", "same_as": "U40", "task_reached": "U5"}


class SolverRun(SummaryFields):
    """One solver's row: its summary's fields as attributes, its iterations as `history`."""

    def __init__(self, summary, history):
        self.summary = summary
        self.history = history_array(history)

    def __repr__(self):
        return "<jetddp compare row %s: %s, cost %.6g>" % (
            self.summary["solver"], self.summary["status"], self.summary["cost"])


class Comparison:
    """The outcome of jetddp.compare: `table` (compare.csv), one SolverRun per solver by name
    (c["fddp"]), the printed table (str(c)), save(DIR)."""

    def __init__(self, raw, output):
        self.solvers = list(raw["solvers"])
        self.same_as = {s: t for s, t in zip(self.solvers, raw["same_as"]) if t}
        self.runs = {s: SolverRun(json.loads(j), h)
                     for s, j, h in zip(self.solvers, raw["summaries"], raw["histories"])}
        self._text = raw["table"] + raw["notes"]
        self._files = [(name, bytes(text)) for name, text in raw["files"]]
        csv = dict(self._files)["compare.csv"].decode()
        header, *rows = csv.splitlines()
        dtype = dtype_of(header, _TYPES)
        parsed = [parse_row(row, dtype) for row in rows]
        self.table = table(parsed, dtype, output)

    @property
    def converged(self):
        """Every solver converged (the program's exit code 0)."""
        return all(r.converged for r in self.runs.values())

    def __getitem__(self, solver):
        try:
            return self.runs[solver]
        except KeyError:
            raise KeyError("compare: no solver %r (ran %s)" % (solver, ", ".join(self.solvers)))

    def __iter__(self):
        return iter(self.runs.values())

    def __len__(self):
        return len(self.runs)

    def __str__(self):
        return self._text

    def __repr__(self):
        return "<jetddp.Comparison of %s>" % ", ".join(self.solvers)

    def save(self, directory):
        """Writes compare.csv and convergence_<solver>.csv under `directory`, replaced together
        (all or none), as `jetddp compare --out DIR`."""
        directory = os.fspath(directory)
        _jetddp.write_files([(os.path.join(directory, name), text) for name, text in self._files])
        return directory


def compare(problem, solvers=("boxfddp", "fddp", "ddp", "lbfgs"), output=None, **options):
    """Runs each solver of `solvers` (names as `jetddp compare --solvers`: ddp, ilqr, fddp,
    boxddp, boxfddp, lbfgs, nlopt:<ALGORITHM>) on `problem` with its settings and `options`
    (max_iter=..., solver_options={...}); returns a Comparison. The problem's own solver=
    setting, if any, is replaced by `solvers`. output: the table as "numpy" or "pandas"
    (default: pandas when installed). Ctrl-C stops the running solve."""
    if not isinstance(problem, Problem):
        raise TypeError("compare: expected a jetddp.Problem (e.g. jetddp.cartpole()), got %r"
                        % (problem,))
    if isinstance(solvers, str):
        solvers = [solvers]
    names = [str(s) for s in solvers]
    if not names:
        raise ValueError("compare: solvers needs at least one solver")
    table([], np.dtype([("x", "f8")]), output)  # a bad output fails before any solve
    settings = {k: v for k, v in problem.settings.items() if k != "solver"}
    settings.update(options)
    settings.pop("solver", None)
    flags = flags_of(settings) + ["--solvers=" + ",".join(names)]
    return Comparison(_jetddp.compare(problem._handle, flags), output)
