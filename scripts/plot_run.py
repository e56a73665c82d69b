#!/usr/bin/python3
"""Draws one run folder (jetddp solve --out DIR, or io/run_folder.hpp for any model; or
jetddp mpc --out DIR; or jetddp path --out DIR) to PNG.

    scripts/plot_run.py DIR [-o FILE.png]      (default DIR/run.png; a path: DIR/pareto.png)

A path folder (path.csv) gets its Pareto figure: task cost against zero controls, lambda as colour.

Three panels: the states over time (named by the model; with many coordinates, the ones that
move most are labelled), the controls as held steps with their bounds (dashed) and the zero
band |u - u_ref| <= beta (shaded), and per iteration the cost and the solver's stationarity
measure (log scales) - or, for a closed loop (closed_loop.csv), the solve time and iterations
of every control cycle. Headless (matplotlib's Agg backend; Debian python3-matplotlib,
python3-numpy, installed by scripts/setup).
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

if __name__ == "__main__":
    # Headless as a script; imported (jetddp.plot) it leaves the caller's backend alone.
    matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

MAX_LABELLED = 8


def fail(message):
    sys.exit("plot_run.py: " + message)


def read_closed_loop(directory):
    """summary, header, data (t, states, controls), nx, nu, cycles (iterations, time, status)."""
    with open(os.path.join(directory, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(directory, "closed_loop.csv")) as f:
        rows = list(csv.reader(f))
    header, body = rows[0][:-3], rows[1:]
    if not body:
        fail(directory + "/closed_loop.csv has no rows")
    data = np.array([[float(v) for v in row[:-3]] for row in body])
    cycles = [(int(row[-3]), float(row[-2]), row[-1]) for row in body[:-1]]
    nx = len(summary["state_names"])
    return summary, header, data, nx, len(header) - 1 - nx, cycles


def read_run(directory):
    paths = {name: os.path.join(directory, name) for name in
             ("summary.json", "trajectory.csv", "iterations.csv")}
    for name, path in paths.items():
        if not os.path.isfile(path):
            fail("%s is not a run folder: %s missing" % (directory, name))
    with open(paths["summary.json"]) as f:
        summary = json.load(f)
    with open(paths["trajectory.csv"]) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    if not body:
        fail(paths["trajectory.csv"] + " has no rows")
    data = np.array([[float(v) for v in row] for row in body])
    state_names = summary.get("state_names") or header[1:len(header) - len(summary.get("control_names", []))]
    nx = len(state_names)
    nu = len(header) - 1 - nx
    if nu <= 0:
        fail("%s: %d columns do not fit %d states" % (paths["trajectory.csv"], len(header), nx))
    with open(paths["iterations.csv"]) as f:
        iterations = list(csv.DictReader(f))
    return summary, header, data, nx, nu, iterations


def per_control(values, nu, fallback):
    if not values:
        return [fallback] * nu
    return list(values) * nu if len(values) == 1 else list(values)


def plot_lines(ax, t, values, names, step):
    spread = np.ptp(values, axis=0) if len(values) else np.zeros(values.shape[1])
    labelled = set(np.argsort(-spread)[:MAX_LABELLED]) if values.shape[1] > MAX_LABELLED else set(range(values.shape[1]))
    for k in range(values.shape[1]):
        kwargs = dict(linewidth=1.3, label=names[k]) if k in labelled else dict(color="0.75", linewidth=0.7)
        if step:
            ax.step(t, values[:, k], where="post", **kwargs)
        else:
            ax.plot(t, values[:, k], **kwargs)
    ax.legend(fontsize=7, ncol=4, loc="best")
    ax.grid(alpha=0.3)


def plot_path(directory, output):
    """The Pareto figure of a lambda path (jetddp path --out DIR): task cost against zero
    controls, one point per lambda coloured by log10 lambda, the cold-start cells ringed."""
    with open(os.path.join(directory, "path.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail(directory + "/path.csv has no rows")
    lam = np.array([float(r["lambda"]) for r in rows])
    zeros = np.array([int(r["zero_controls"]) for r in rows])
    task = np.array([float(r["task_cost"]) for r in rows])
    converged = np.array([r["converged"] == "1" for r in rows])
    fig, ax = plt.subplots(figsize=(8, 6))
    colour = np.log10(np.maximum(lam, 1e-300))
    points = ax.scatter(zeros[converged], task[converged], c=colour[converged], cmap="viridis",
                        s=40, label="converged")
    if (~converged).any():
        ax.scatter(zeros[~converged], task[~converged], c=colour[~converged], cmap="viridis",
                   marker="x", s=40, label="not converged")
    order = np.argsort(lam)
    ax.plot(zeros[order], task[order], color="0.7", linewidth=0.8, zorder=0)
    ax.set_yscale("log")
    ax.set_xlabel("zero controls (|u - u_ref| <= beta) of %s" % rows[0]["num_controls"])
    ax.set_ylabel("task cost")
    fig.colorbar(points, ax=ax, label="log10 lambda")
    solves = sum(int(r["solves"]) for r in rows)
    ax.set_title("lambda path: %d lambdas, %d solves, %d converged" % (len(rows), solves, converged.sum()))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    output = output or os.path.join(directory, "pareto.png")
    tmp = output + ".tmp.png"
    fig.savefig(tmp, dpi=100)
    os.replace(tmp, output)
    print("plot_run.py: wrote " + output)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run", help="run folder (summary.json, trajectory.csv, iterations.csv), "
                        "or a jetddp path folder (path.csv)")
    parser.add_argument("-o", "--output", help="PNG file (default RUN/run.png; a path: RUN/pareto.png)")
    args = parser.parse_args()
    if os.path.isfile(os.path.join(args.run, "path.csv")) and not os.path.isfile(
            os.path.join(args.run, "summary.json")):
        plot_path(args.run, args.output)
        return
    draw_run(args.run, args.output)


def draw_run(directory, output=None):
    """The three-panel figure of a run folder (or closed loop) to `output` (default
    DIR/run.png); also what jetddp.plot(result) draws."""
    closed_loop = os.path.isfile(os.path.join(directory, "closed_loop.csv"))
    if closed_loop:
        summary, header, data, nx, nu, cycles = read_closed_loop(directory)
        iterations = []
    else:
        summary, header, data, nx, nu, iterations = read_run(directory)
    t = data[:, 0]
    x = data[:, 1:1 + nx]
    u = data[:-1, 1 + nx:1 + nx + nu]
    control_names = header[1 + nx:1 + nx + nu]

    # A Figure of its own, not pyplot's: no global state, whatever the caller's backend.
    fig = Figure(figsize=(11, 11))
    axes = fig.subplots(3, 1, gridspec_kw={"height_ratios": [1.2, 1.2, 1]})
    if closed_loop:
        title = ("closed loop, %s on %s: final error %.3g, %s of %s controls zero, %.0fx real time"
                 % (summary.get("solver", "?"), summary.get("problem", "?"),
                    summary.get("final_error", float("nan")), summary.get("zero_controls", "?"),
                    summary.get("num_controls", "?"), summary.get("realtime_factor", float("nan"))))
    else:
        title = "%s on %s: %s after %s iterations, cost %.4g; %s of %s controls zero" % (
            summary.get("solver", "?"), summary.get("problem", "?"), summary.get("status", "?"),
            summary.get("iterations", "?"), summary.get("cost", float("nan")),
            summary.get("zero_controls", "?"), summary.get("num_controls", "?"))
    fig.suptitle(title, fontsize=11)

    plot_lines(axes[0], t, x, header[1:1 + nx], step=False)
    axes[0].set_ylabel("state")
    axes[0].set_xlabel("time (s)")

    ax = axes[1]
    plot_lines(ax, t[:-1], u, control_names, step=True)
    beta = per_control(summary.get("beta"), nu, 0.0)
    reference = per_control(summary.get("control_reference"), nu, 0.0)
    lows = per_control(summary.get("umin"), nu, None)
    highs = per_control(summary.get("umax"), nu, None)
    for value in sorted(set(v for v in lows + highs if v is not None and math.isfinite(v))):
        ax.axhline(value, color="k", linestyle="--", linewidth=0.8)
    for ref, b in sorted(set(zip(reference, beta))):
        ax.axhspan(ref - b, ref + b, color="tab:green", alpha=0.15, linewidth=0)
    ax.set_ylabel("control (bounds dashed, zero band shaded)")
    ax.set_xlabel("time (s)")

    ax = axes[2]
    if closed_loop:
        tc = t[:-1]
        ax.plot(tc, [1e6 * c[1] for c in cycles], color="tab:blue", linewidth=0.8)
        ax.set_ylabel("solve time per cycle (us)", color="tab:blue")
        twin = ax.twinx()
        twin.step(tc, [c[0] for c in cycles], where="post", color="tab:red", linewidth=0.8)
        twin.set_ylabel("iterations per cycle", color="tab:red")
        ax.set_xlabel("time (s)")
    elif iterations:
        k = [int(r["iteration"]) for r in iterations]
        cost = [float(r["cost"]) for r in iterations]
        measure = [abs(float(r["stop_measure"])) for r in iterations]
        ax.semilogy(k, cost, color="tab:blue", label="cost")
        ax.set_ylabel("cost", color="tab:blue")
        twin = ax.twinx()
        twin.semilogy(k, [m if m > 0 else np.nan for m in measure], color="tab:red", linewidth=0.9)
        twin.set_ylabel("stationarity (stopping measure)", color="tab:red")
        ax.set_xlabel("iteration")
    ax.grid(alpha=0.3)

    fig.tight_layout(rect=(0, 0, 1, 0.97))
    output = output or os.path.join(directory, "run.png")
    tmp = output + ".tmp.png"
    fig.savefig(tmp, dpi=100)
    os.replace(tmp, output)
    print("plot_run.py: wrote " + output)


if __name__ == "__main__":
    main()
