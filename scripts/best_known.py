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
                        [--only PROBLEM[,PROBLEM..]]

Takes about 40 minutes on 2 cores (the satellite and Valkyrie runs dominate). With --only, the
settings of those problems are solved again and the others' rows kept from --out; a row of
--out whose cost is lower than every new solve's stays (a best known optimum is never lost to
a later solver that does not find it again; its found_by says which configuration did).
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
LARGE_PROBLEM_CONFIGS = ("default", "exact_no_smoothing", "smoothing_8", "smoothing_5_secant",
                         "one_sided")
DDP_CONFIGS = {
    "default": [],
    "paper": ["--reg-init", "0.1", "--smoothing-stages", "0", "--loss-model", "taylor"],
    "paper_secant": ["--reg-init", "0.1", "--smoothing-stages", "0", "--loss-model", "taylor",
                     "--curvature", "secant"],
    "exact_no_smoothing": ["--smoothing-stages", "0", "--loss-model", "exact"],
    "smoothing_8": ["--smoothing-stages", "8", "--smoothing-ratio", "0.4"],
    "smoothing_5_secant": ["--curvature", "secant"],
    "fddp_default": ["--solver", "fddp", "--clamp"],
    "one_sided": ["--solver-options", "one_sided_breakpoints=true"],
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


def read_rows(path):
    """The rows of an earlier table by setting ({} when there is none)."""
    if not os.path.exists(path):
        return {}
    with open(path, newline="") as f:
        return {row["setting"]: row
                for row in csv.DictReader(line for line in f if not line.startswith("#"))}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--jetddp", default="build/jetddp")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    parser.add_argument("--out", default="bench/best_known_costs.csv")
    parser.add_argument("--only", default="",
                        help="solve only these problems' settings (comma-separated)")
    args = parser.parse_args()
    only = set(filter(None, args.only.split(",")))
    problems = {problem for _, problem, _, _ in SETTINGS}
    if only - problems:
        sys.exit("best_known: --only names %s; expected some of %s"
                 % (", ".join(sorted(only - problems)), ", ".join(sorted(problems))))
    kept = read_rows(args.out) if only else {}
    tasks = []
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for name, problem, loss, lam in SETTINGS:
            if only and problem not in only:
                continue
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
        old = kept.get(name)
        if old and (name not in best or float(old["best_cost"]) <= best[name][0]):
            rows.append(old)
            continue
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
