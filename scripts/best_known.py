#!/usr/bin/env python3
"""The best known optimum of each sparse setting of bench/bench_sparse_convergence.cpp.

"Best known" is the lowest cost that any of our solvers, curvature models, loss models and
continuation settings reach with 5000 iterations (L-BFGS: 50000; the satellite, quadrotor and
Valkyrie 2000) and tight tolerances (expected improvement 1e-12, relative cost change 1e-9).
Each setting is solved with every configuration below by the jetddp program; the lowest cost
is written with the zeros of that solution (|u - u_ref| <= beta, and exactly 0.0) and the
configuration that found it to bench/best_known_costs.csv, which the benchmark and the tests of
the sparse optimum read (the zeros a default solve must reach: docs/sparse_convergence.md).

  scripts/best_known.py [--jetddp build/jetddp] [--jobs 2] [--out bench/best_known_costs.csv]

Takes about 40 minutes on 2 cores (the satellite and Valkyrie runs dominate).
"""
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import sys
import tempfile

# name, problem, loss, lambda (the cart-pole: beta 1e-3, |u| <= 30 N; the others: their own
# defaults, e.g. the satellite's Huber beta 1).
SETTINGS = [
    ("cartpole_huber_25", "cartpole", "huber", "25"),
    ("cartpole_huber_7", "cartpole", "huber", "7"),
    ("cartpole_smoothl1_0.023", "cartpole", "smoothl1", "0.023"),
    ("cartpole_smoothl1_0.01", "cartpole", "smoothl1", "0.01"),
    ("cartpole_pseudohuber_25", "cartpole", "pseudohuber", "25"),
    ("cartpole_pseudohuber_9", "cartpole", "pseudohuber", "9"),
    ("cartpole_l1_0.025", "cartpole", "l1", "0.025"),
    ("satellite_huber_1e-5", "satellite", "huber", "1e-5"),
    ("satellite_huber_1e-3", "satellite", "huber", "1e-3"),
    ("satellite_huber_1e-1", "satellite", "huber", "1e-1"),
    ("quadrotor_huber_10", "quadrotor", "huber", "10"),
    ("valkyrie_pseudohuber_1000", "valkyrie", "pseudohuber", "1000"),
    ("valkyrie_l1_1", "valkyrie", "l1", "1"),
]

TIGHT = ["--gradient-tol", "1e-12", "--cost-tol", "1e-9"]
# Beyond the cart-pole the configurations that have found a best cost there.
LARGE_PROBLEM_CONFIGS = ("default", "exact_no_smoothing", "smoothing_8", "smoothing_5_secant")
DDP_CONFIGS = {
    "default": [],
    "paper": ["--reg-init", "0.1", "--smoothing-stages", "0", "--loss-model", "taylor"],
    "paper_secant": ["--reg-init", "0.1", "--smoothing-stages", "0", "--loss-model", "taylor",
                     "--curvature", "secant"],
    "exact_no_smoothing": ["--smoothing-stages", "0", "--loss-model", "exact"],
    "smoothing_8": ["--smoothing-stages", "8", "--smoothing-ratio", "0.4"],
    "smoothing_5_secant": ["--curvature", "secant"],
    "fddp_default": ["--solver", "fddp", "--clamp"],
}


def configurations(problem):
    for name, flags in DDP_CONFIGS.items():
        if problem != "cartpole" and name not in LARGE_PROBLEM_CONFIGS:
            continue
        iterations = "5000" if problem == "cartpole" else "2000"
        yield name, flags + TIGHT + ["--max-iter", iterations]
    yield "lbfgs", ["--solver", "lbfgs", "--max-iter", "50000" if problem == "cartpole" else "5000",
                    "--gradient-tol", "1e-12"]


def solve(jetddp, problem, loss, lam, flags):
    with tempfile.TemporaryDirectory() as tmp:
        command = [jetddp, "solve", "--problem", problem, "--loss", loss, "--lambda", lam,
                   "--json", "--out", tmp] + flags
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode not in (0, 3):
            return None, done.stderr.strip()
        summary = json.loads(done.stdout)
        return summary, summary["status"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--jetddp", default="build/jetddp")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    parser.add_argument("--out", default="bench/best_known_costs.csv")
    args = parser.parse_args()
    tasks = []
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for name, problem, loss, lam in SETTINGS:
            for config, flags in configurations(problem):
                future = pool.submit(solve, args.jetddp, problem, loss, lam, flags)
                tasks.append((name, config, future))
        best = {}
        for name, config, future in tasks:
            summary, status = future.result()
            cost = summary["cost"] if summary else None
            print("%-26s %-20s %s %s" % (name, config, cost, status), file=sys.stderr)
            if cost is not None and (name not in best or cost < best[name][0]):
                best[name] = (cost, config, status, summary)
    rows = []
    for name, problem, loss, lam in SETTINGS:
        if name not in best:
            sys.exit("best_known: no configuration solved %s" % name)
        cost, config, status, summary = best[name]
        rows.append({"setting": name, "problem": problem, "loss": loss, "lambda": lam,
                     "best_cost": repr(cost), "zeros": summary["zero_controls"],
                     "exact_zeros": summary["exact_zero_controls"], "found_by": config,
                     "status": status})
    tmp = args.out + ".tmp"
    with open(tmp, "w", newline="") as f:
        f.write("# Best known optima (scripts/best_known.py): the lowest cost any configuration "
                "reached with tight tolerances, and the zeros of that solution (|u| <= beta; "
                "exactly 0.0).\n")
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    os.replace(tmp, args.out)
    print("best_known: wrote %s" % args.out, file=sys.stderr)


if __name__ == "__main__":
    main()
