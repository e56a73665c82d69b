"""jetddp.mpc: the closed loop of `jetddp mpc` (the same code: app/mpc_command.hpp): at every
control step the problem is re-solved from the measured state, warm-started and within a
budget, its first control applied to a plant that may differ from the model.

    m = jetddp.mpc(jetddp.cartpole(), mass_error=0.1, noise=0.5, duration=4)
    print(m)                      # the program's closed-loop summary
    m.goal_reached, m.summary["final_error"], m.trajectory["t"]
    m.save("runs/mpc")            # summary.json, closed_loop.csv, scene.json

Settings: the problem's, then the closed loop's keywords (horizon, duration, iterations,
max_time, mass_error, noise: the standard deviation of the Gaussian noise on every applied
input, in the input's unit; seed, push, push_time, regularization), each a flag of
`jetddp mpc`.
"""
import json
import os

import numpy as np

from . import _jetddp
from .problems import Problem, flags_of
from .result import SummaryFields
from .tables import dtype_of, parse_row


class ClosedLoop(SummaryFields):
    """The outcome of jetddp.mpc: `summary` (summary.json's fields, also as attributes),
    `trajectory` (closed_loop.csv as a numpy structured array), str() the summary text."""

    def __init__(self, raw):
        self.summary = json.loads(raw["summary_json"])
        self.goal_reached = bool(raw["goal_reached"])
        self._text = raw["summary_text"]
        self._files = [(name, bytes(text)) for name, text in raw["files"]]
        text = raw["closed_loop_csv"]
        header, *rows = text.splitlines()
        dtype = dtype_of(header, {"status": "U24", "iterations": "i8"})
        self.trajectory = np.array([parse_row(row, dtype) for row in rows], dtype=dtype)

    def __str__(self):
        return self._text

    def __repr__(self):
        return "<jetddp.ClosedLoop %s: goal %s>" % (
            self.summary.get("problem", "?"), "reached" if self.goal_reached else "missed")

    def save(self, directory):
        """Writes the run folder of `jetddp mpc --out DIR` (closed_loop.csv, scene.json,
        summary.json), replaced together (all or none)."""
        directory = os.fspath(directory)
        _jetddp.write_files([(os.path.join(directory, name), text) for name, text in self._files])
        return directory


def mpc(problem, **options):
    """Simulates `problem`'s closed loop (problems with one: cartpole, pendulum, satellite) with
    its settings and `options` (the closed loop's keywords above, solve settings such as
    solver="fddp"); returns a ClosedLoop. Ctrl-C stops it at the next iteration."""
    if not isinstance(problem, Problem):
        raise TypeError("mpc: expected a jetddp.Problem (e.g. jetddp.cartpole()), got %r"
                        % (problem,))
    settings = dict(problem.settings)
    settings.update(options)
    return ClosedLoop(_jetddp.mpc(problem._handle, flags_of(settings)))
