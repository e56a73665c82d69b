#!/usr/bin/env python3
"""Fingerprints of default solves, to show that a change left the solver's arithmetic alone.

Runs `jetddp solve --json` on every built-in problem's default solve and on the settings of
bench/bench_sparse_convergence.cpp (and a few that reach the other parts of the engine: every
solver kind, exact L1, the elastic net, a group lasso, a start from states), and records of
each summary everything but the times (status, message, iterations, evaluations, cost, task
cost, stationarity, zero counts, the final state, as exact decimal strings: repr of a double)
and digests of its trajectory.csv and of its iterations.csv's arithmetic columns (not the times,
not columns added later).

  scripts/solve_fingerprints.py record [--jetddp build/jetddp] [--out fingerprints.json]
  scripts/solve_fingerprints.py compare BEFORE.json AFTER.json

`compare` prints each setting whose fingerprint differs, field by field, and exits 1 if any
does: a refactoring of the solver must leave every bit as it was.
"""
import argparse
import concurrent.futures
import csv
import hashlib
import json
import os
import subprocess
import sys
import tempfile

# name: extra flags of `jetddp solve`.
SETTINGS = {
    "cartpole_default": [],
    "pendulum_default": ["--problem", "pendulum"],
    "double_integrator_default": ["--problem", "double-integrator"],
    "quadrotor_default": ["--problem", "quadrotor"],
    "satellite_default": ["--problem", "satellite"],
    "valkyrie_default": ["--problem", "valkyrie"],
    "valkyrie_pseudohuber": ["--problem", "valkyrie", "--loss", "pseudohuber"],
    "cartpole_huber_7": ["--loss", "huber", "--lambda", "7"],
    "cartpole_smoothl1_0.023": ["--loss", "smoothl1", "--lambda", "0.023"],
    "cartpole_smoothl1_0.01": ["--loss", "smoothl1", "--lambda", "0.01"],
    "cartpole_pseudohuber_25": ["--loss", "pseudohuber", "--lambda", "25"],
    "cartpole_pseudohuber_9": ["--loss", "pseudohuber", "--lambda", "9"],
    "cartpole_l1_0.025": ["--loss", "l1", "--lambda", "0.025"],
    "cartpole_l1l2": ["--loss", "l1l2"],
    "cartpole_l2": ["--loss", "l2"],
    "cartpole_ddp": ["--solver", "ddp"],
    "cartpole_ilqr": ["--solver", "ilqr"],
    "cartpole_fddp": ["--solver", "fddp"],
    "cartpole_boxddp": ["--solver", "boxddp"],
    "cartpole_lbfgs": ["--solver", "lbfgs"],
    "cartpole_taylor": ["--loss-model", "taylor", "--smoothing-stages", "0"],
    "cartpole_exact_huber": ["--loss-model", "exact"],
    "cartpole_clamp_fddp": ["--solver", "fddp", "--clamp"],
    "cartpole_init_hold": ["--init", "hold"],
    "cartpole_init_interpolate": ["--init", "interpolate", "--solver", "fddp"],
    "cartpole_secant": ["--curvature", "secant"],
    "pendulum_rk4": ["--problem", "pendulum", "--integrator", "rk4"],
    "satellite_huber_1e-5": ["--problem", "satellite", "--lambda", "1e-5"],
    "satellite_huber_1e-1": ["--problem", "satellite", "--lambda", "1e-1"],
    "satellite_l1": ["--problem", "satellite", "--loss", "l1"],
    "satellite_groups": ["--problem", "satellite", "--groups", "bot_1+top_1,bot_2+top_2",
                         "--group-lambda", "1e-3", "--max-iter", "30"],
    "cartpole_groups_taylor": ["--groups", "force", "--group-lambda", "0.01", "--loss", "l2",
                               "--loss-model", "taylor"],
}

KEEP = ["status", "message", "iterations", "evaluations", "cost", "task_cost", "control_cost",
        "stationarity", "gradient_norm", "zero_controls", "zero_controls_tol",
        "exact_zero_controls", "final_state", "final_state_error", "max_abs_control",
        "bounds_violation"]


# The columns of iterations.csv that the solver's arithmetic writes (not the wall times, and
# not the columns added since, so that a new column leaves the fingerprints comparable).
ITERATION_COLUMNS = ["iteration", "cost", "gap", "regularization", "step_length",
                     "expected_improvement", "stop_measure", "stationarity",
                     "zeros_within_beta", "zeros_exact", "at_bound", "support_changes"]


def digest(path, columns=None):
    """sha256 of a CSV file, or of the named columns of it only."""
    with open(path) as f:
        rows = list(csv.reader(f))
    if columns is not None and rows:
        keep = [rows[0].index(c) for c in columns]
        rows = [[r[k] for k in keep] for r in rows]
    return hashlib.sha256("\n".join(",".join(r) for r in rows).encode()).hexdigest()


def fingerprint(jetddp, flags):
    with tempfile.TemporaryDirectory() as out:
        run = subprocess.run([jetddp, "solve", "--json", "--out", out, *flags],
                             capture_output=True, text=True)
        if run.returncode not in (0, 3):  # 3: a solve that stopped without converging
            return {"error": run.stderr.strip()}
        summary = json.loads(run.stdout)
        # Floats as repr: the shortest string that reads back to the same double.
        prints = {k: repr(summary[k]) for k in KEEP if k in summary}
        prints["trajectory_csv"] = digest(os.path.join(out, "trajectory.csv"))
        prints["iterations_csv"] = digest(os.path.join(out, "iterations.csv"), ITERATION_COLUMNS)
    return prints


def record(args):
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = {name: pool.submit(fingerprint, args.jetddp, flags)
                   for name, flags in SETTINGS.items()}
        prints = {name: f.result() for name, f in futures.items()}
    with open(args.out, "w") as f:
        json.dump(prints, f, indent=1, sort_keys=True)
    print("wrote %d fingerprints to %s" % (len(prints), args.out))


def compare(args):
    before, after = (json.load(open(p)) for p in (args.before, args.after))
    differing = 0
    for name in sorted(set(before) | set(after)):
        a, b = before.get(name), after.get(name)
        if a == b:
            continue
        differing += 1
        print("%s:" % name)
        for k in sorted(set(a or {}) | set(b or {})):
            if (a or {}).get(k) != (b or {}).get(k):
                print("  %s: %s -> %s" % (k, (a or {}).get(k), (b or {}).get(k)))
    print("%d of %d settings identical" % (len(set(before) | set(after)) - differing,
                                          len(set(before) | set(after))))
    return 1 if differing else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("record")
    r.add_argument("--jetddp", default="build/jetddp")
    r.add_argument("--out", default="fingerprints.json")
    r.add_argument("--jobs", type=int, default=2)
    c = sub.add_parser("compare")
    c.add_argument("before")
    c.add_argument("after")
    args = parser.parse_args()
    if args.command == "record":
        record(args)
        return 0
    return compare(args)


if __name__ == "__main__":
    sys.exit(main())
