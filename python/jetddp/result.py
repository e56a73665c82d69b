"""The outcome of jetddp.solve: the program's summary as attributes, the trajectory and the
gains as numpy arrays, the per-iteration history as a structured array.

    r = jetddp.solve(jetddp.cartpole())
    r.cost, r.status, r.converged, r.zero_controls    # every field of summary.json
    r.X.shape, r.U.shape, r.K.shape     # (knots, nx), (knots - 1, nu), (knots - 1, nu, ndx)
    r.history["cost"]                   # one entry per iteration (iterations.csv's columns)
    print(r)                            # the program's summary text
    r.save("run")                       # summary.json, trajectory.csv, iterations.csv, scene.json
    jetddp.view(r, "run.html")          # the page that plays it in a browser
"""
import json
import os

import numpy as np

from . import _jetddp


class SummaryFields:
    """The fields of `self.summary` (a dict of summary.json) as attributes too."""

    def __getattr__(self, name):
        # Only reached for names that are not attributes: the summary's fields.
        summary = self.__dict__.get("summary")
        if summary is not None and name in summary:
            return summary[name]
        raise AttributeError("%s has no attribute or summary field %r"
                             % (type(self).__name__, name))

    def __dir__(self):
        return sorted(set(object.__dir__(self)) | set(self.__dict__.get("summary", {})))


def history_array(columns):
    """The per-iteration columns (name: numpy array) as one structured array."""
    dtype = [(name, values.dtype) for name, values in columns.items()]
    n = len(next(iter(columns.values()))) if columns else 0
    history = np.zeros(n, dtype=dtype)
    for name, values in columns.items():
        history[name] = values
    return history


class Result(SummaryFields):
    def __init__(self, raw):
        self.summary = json.loads(raw["summary_json"])
        self.X = raw["X"]
        self.U = raw["U"]
        # K[t] maps a state deviation to a control change: u = U[t] + K[t] (x (-) X[t]);
        # None for NLopt (single shooting has no gains).
        self.K = raw["K"]
        self.history = history_array(raw["history"])
        self._text = raw["summary_text"]
        self._files = {"summary.json": raw["summary_json"],
                       "trajectory.csv": raw["trajectory_csv"],
                       "iterations.csv": raw["iterations_csv"]}
        if raw.get("scene_json"):
            self._files["scene.json"] = raw["scene_json"]

    def __str__(self):
        return self._text

    def __repr__(self):
        return "<jetddp.Result %s on %s: %s, cost %.6g, %d of %d controls zero>" % (
            self.summary["solver"], self.summary["problem"], self.summary["status"],
            self.summary["cost"], self.summary["zero_controls"], self.summary["num_controls"])

    def save(self, directory):
        """Writes the run folder of `jetddp solve --out DIR` (scripts/plot_run.py draws it,
        `jetddp view DIR` or jetddp.view plays it); the files replaced together
        (all or none; only regular files are replaced, never one of the run's inputs)."""
        directory = os.fspath(directory)
        _jetddp.write_files([(os.path.join(directory, name), text.encode())
                             for name, text in self._files.items()])
        return directory
