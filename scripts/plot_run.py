#!/usr/bin/python3
"""Draws one run folder (jetddp solve --out DIR, or io/run_folder.hpp for any model; or
jetddp mpc --out DIR; or jetddp path --out DIR) to PNG.

    scripts/plot_run.py DIR [-o FILE.png]      (default DIR/run.png; a path: DIR/pareto.png)

A path folder (path.csv) gets its figure: zero controls and task cost against lambda (every
lambda its own point), and the Pareto front of task cost against zero controls, each point
labelled with its lambda.

Panels, for a paper as much as for a look: the states over time, one axis per kind (positions
and angles; velocities and rates), named by the model (with many coordinates, the ones that
move most are labelled); the controls as held steps with their bounds (dashed) and the zero
band |u - u_ref| <= beta (shaded); the sparsity pattern (which control is zero at which knot,
exact zeros darker: visible whatever the band's width on the control axis); and per iteration
(NLopt: per objective evaluation) the cost and the stationarity (the relative projected
gradient, the same measure for every solver; log scales, spikes of the line search clipped
and said so), smoothing-continuation stages marked - or, for a closed loop (closed_loop.csv),
the solve time and iterations of every control cycle. Headless (matplotlib's Agg backend;
Debian python3-matplotlib, python3-numpy, installed by scripts/setup). Installed as the
command `jetddp-plot`.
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
    """The figure of a lambda path (jetddp path --out DIR): zero controls and task cost against
    lambda, and the Pareto front (task cost against zero controls) with every point labelled by
    its lambda, cold starts ringed, unconverged cells crossed, repriced warm starts boxed."""
    with open(os.path.join(directory, "path.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail(directory + "/path.csv has no rows")
    lam = np.array([float(r["lambda"]) for r in rows])
    zeros = np.array([int(r["zero_controls"]) for r in rows])
    task = np.array([float(r["task_cost"]) for r in rows])
    converged = np.array([r["converged"] == "1" for r in rows])
    cold = np.array([r["start"] == "cold" for r in rows])
    # A warm start left as it was (path.csv's repriced; older paths have no such column).
    repriced = np.array([r.get("repriced") == "1" for r in rows])
    total = int(rows[0]["num_controls"])
    order = np.argsort(lam)
    fig = Figure(figsize=(12, 5.5))
    left, right = fig.subplots(1, 2)

    positive = lam > 0
    left.plot(lam[order][positive[order]], zeros[order][positive[order]], color="tab:blue",
              marker="o", markersize=5, linewidth=1)
    left.set_xscale("log")
    left.set_xlabel("lambda (log scale)")
    left.set_ylabel("zero controls of %d" % total, color="tab:blue")
    twin = left.twinx()
    twin.plot(lam[order][positive[order]], task[order][positive[order]], color="tab:red",
              marker="s", markersize=4, linewidth=1)
    twin.set_yscale("log")
    twin.set_ylabel("task cost (log scale)", color="tab:red")
    if (~converged).any():
        left.scatter(lam[~converged & positive], zeros[~converged & positive], marker="x",
                     color="k", s=50, zorder=5, label="not converged")
        left.legend(fontsize=8, loc="upper left")
    left.grid(alpha=0.3)
    left.set_title("along the path")

    colour = np.log10(np.maximum(lam, 1e-300))
    points = right.scatter(zeros, task, c=colour, cmap="viridis", s=45, zorder=3)
    right.scatter(zeros[cold], task[cold], facecolors="none", edgecolors="k", s=110, zorder=4,
                  label="cold start")
    right.scatter(zeros[~converged], task[~converged], marker="x", color="k", s=60, zorder=5,
                  label="not converged")
    if repriced.any():
        right.scatter(zeros[repriced], task[repriced], marker="s", facecolors="none",
                      edgecolors="tab:red", s=90, zorder=4,
                      label="repriced: the neighbour's solution, unmoved")
    right.plot(zeros[order], task[order], color="0.7", linewidth=0.8, zorder=1)
    # Cells on the same point (the same solution at several lambdas) get their labels stacked.
    seen = {}
    for k in order:
        key = (zeros[k], task[k])
        n = seen.get(key, 0)
        seen[key] = n + 1
        right.annotate("%.3g" % lam[k], (zeros[k], task[k]), textcoords="offset points",
                       xytext=(6, 4 + 9 * n), fontsize=7)
    right.set_yscale("log")
    right.set_xlabel("zero controls (|u - u_ref| <= beta) of %d" % total)
    right.set_ylabel("task cost (log scale)")
    fig.colorbar(points, ax=right, label="log10 lambda")
    right.legend(fontsize=8)
    right.grid(alpha=0.3)
    right.set_title("Pareto front, points labelled by lambda")
    solves = sum(int(r["solves"]) for r in rows)
    fig.suptitle("lambda path: %d lambdas, %d solves, %d converged"
                 % (len(rows), solves, converged.sum()))
    fig.tight_layout(rect=(0, 0, 1, 0.95))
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


# State names that are rates (velocities, angular rates, joint speeds), by the models' naming:
# cart-pole pdot, thetadot; vx, wz of rigid bodies; v0 of the double integrator; qd_<joint>.
RATE_PREFIXES = ("qd_", "v_", "w_", "omega")
RATE_PARTS = ("dot", "vel", "speed", "rate", "omega")


def is_rate(name):
    n = name.lower()
    short = len(n) <= 3 and n[:1] in ("v", "w") and (n[1:].isdigit() or n[1:] in ("x", "y", "z"))
    return short or n.startswith(RATE_PREFIXES) or any(p in n for p in RATE_PARTS)


def robust_limits(values):
    """Log-axis limits that isolated spikes (a line-search trial of NLopt far above both its
    neighbours) do not set, and whether there were any."""
    v = np.asarray(values, dtype=float)
    ok = np.isfinite(v) & (v > 0)
    spike = np.zeros(v.size, dtype=bool)
    for i in range(v.size):
        neighbours = [v[j] for j in (i - 1, i + 1) if 0 <= j < v.size and ok[j]]
        spike[i] = ok[i] and bool(neighbours) and v[i] > 10.0 * max(neighbours)
    kept = v[ok & ~spike]
    if kept.size == 0:
        return None, False
    return (kept.min() / 1.5, kept.max() * 1.5), bool(spike.any())


def draw_run(directory, output=None):
    """The figure of a run folder (or closed loop) to `output` (default DIR/run.png); also what
    jetddp.plot(result) draws."""
    closed_loop = os.path.isfile(os.path.join(directory, "closed_loop.csv"))
    if closed_loop:
        summary, header, data, nx, nu, cycles = read_closed_loop(directory)
        iterations = []
    else:
        summary, header, data, nx, nu, iterations = read_run(directory)
    t = data[:, 0]
    x = data[:, 1:1 + nx]
    u = data[:-1, 1 + nx:1 + nx + nu]
    state_names = header[1:1 + nx]
    control_names = header[1 + nx:1 + nx + nu]
    rates = [k for k in range(nx) if is_rate(state_names[k])]
    configuration = [k for k in range(nx) if k not in rates]
    state_groups = [(g, label) for g, label in (
        (configuration, "positions and angles (model units: m, rad, ...)"),
        (rates, "velocities and rates (per s)")) if g]

    # A Figure of its own, not pyplot's: no global state, whatever the caller's backend.
    ratios = [1.0] * len(state_groups) + [1.2, 0.45 + 0.02 * min(nu, 40), 1.0]
    fig = Figure(figsize=(11, 3.2 * sum(ratios)))
    axes = fig.subplots(len(ratios), 1, gridspec_kw={"height_ratios": ratios})
    if closed_loop:
        title = ("closed loop, %s on %s: final error %.3g (goal %s), %s of %s controls zero, "
                 "%.0fx real time"
                 % (summary.get("solver", "?"), summary.get("problem", "?"),
                    summary.get("final_error", float("nan")),
                    "reached" if summary.get("goal_reached") else "missed",
                    summary.get("zero_controls", "?"), summary.get("num_controls", "?"),
                    summary.get("realtime_factor", float("nan"))))
    else:
        task = summary.get("task_reached")
        title = "%s on %s: %s after %s iterations, cost %.4g; %s of %s controls zero%s%s" % (
            summary.get("solver", "?"), summary.get("problem", "?"), summary.get("status", "?"),
            summary.get("iterations", "?"), summary.get("cost", float("nan")),
            summary.get("zero_controls", "?"), summary.get("num_controls", "?"),
            "" if task is None else "; task " + ("reached" if task else "missed"),
            "; constraint violation %.2g" % summary["constraint_violation"]
            if summary.get("constraints") else "")
    fig.suptitle(title, fontsize=11)

    # A state limit the problem names (summary.json's track_limit: the cart's |p| <= P) is
    # drawn on the axis of its state, dashed, so an active constraint shows as a trajectory
    # lying along it.
    track = summary.get("track_limit")
    for ax, (group, label) in zip(axes, state_groups):
        plot_lines(ax, t, x[:, group], [state_names[k] for k in group], step=False)
        if track is not None and any(state_names[k] == "p" for k in group):
            for value in (-track, track):
                ax.axhline(value, color="tab:red", linestyle="--", linewidth=0.9)
            ax.text(t[0], track, " track limit |p| <= %g m" % track, color="tab:red",
                    fontsize=8, va="bottom")
        ax.set_ylabel(label, fontsize=9)
        ax.set_xlabel("time (s)")
    row = len(state_groups)

    ax = axes[row]
    plot_lines(ax, t[:-1], u, control_names, step=True)
    beta = per_control(summary.get("beta"), nu, 0.0)
    reference = per_control(summary.get("control_reference"), nu, 0.0)
    lows = per_control(summary.get("umin"), nu, None)
    highs = per_control(summary.get("umax"), nu, None)
    for value in sorted(set(v for v in lows + highs if v is not None and math.isfinite(v))):
        ax.axhline(value, color="k", linestyle="--", linewidth=0.8)
    for ref, b in sorted(set(zip(reference, beta))):
        ax.axhspan(ref - b, ref + b, color="tab:green", alpha=0.15, linewidth=0)
    ax.set_ylabel("control (model units)\nbounds dashed, zero band shaded", fontsize=9)
    ax.set_xlabel("time (s)")

    # The sparsity pattern: the zero band as a picture, one row per control.
    ax = axes[row + 1]
    deviation = np.abs(u - np.asarray(reference)[None, :])
    pattern = np.where(deviation == 0.0, 2, np.where(deviation <= np.asarray(beta)[None, :], 1, 0))
    ax.imshow(pattern.T, aspect="auto", interpolation="nearest", cmap="Greys", vmin=0, vmax=2,
              extent=(t[0], t[-1], nu - 0.5, -0.5))
    if nu <= 24:
        ax.set_yticks(range(nu))
        ax.set_yticklabels(control_names, fontsize=7)
    ax.set_ylabel("zero controls\n(grey within beta,\nblack exactly 0)", fontsize=8)
    ax.set_xlabel("time (s)")

    ax = axes[row + 2]
    if closed_loop:
        tc = t[:-1]
        ax.plot(tc, [1e6 * c[1] for c in cycles], color="tab:blue", linewidth=0.8)
        ax.set_ylabel("solve time per cycle (us)", color="tab:blue")
        twin = ax.twinx()
        twin.step(tc, [c[0] for c in cycles], where="post", color="tab:red", linewidth=0.8)
        twin.set_ylabel("iterations per cycle (budget %s)" % summary.get("iterations_per_cycle", "?"),
                        color="tab:red")
        ax.set_xlabel("time (s)")
    elif iterations:
        nlopt = str(summary.get("solver", "")).startswith(("lbfgs", "nlopt"))
        k = [int(r["iteration"]) for r in iterations]
        cost = [float(r["cost"]) for r in iterations]
        ax.semilogy(k, cost, color="tab:blue", label="cost")
        limits, clipped = robust_limits(cost)
        if limits:
            ax.set_ylim(*limits)
        ax.set_ylabel("cost" + (" (spikes above clipped)" if clipped else ""), color="tab:blue")
        twin = ax.twinx()
        measure = [float(r.get("stationarity", "nan")) for r in iterations]
        twin.semilogy(k, [m if m > 0 else np.nan for m in measure], color="tab:red",
                      linewidth=0.9)
        twin.set_ylabel("stationarity (projected gradient,\nrelative to the start)",
                        color="tab:red", fontsize=9)
        stages = [int(r.get("smoothing_stage") or 0) for r in iterations]
        for i in range(1, len(stages)):
            if stages[i] != stages[i - 1]:
                ax.axvline(k[i] - 0.5, color="0.4", linestyle=":", linewidth=1)
                ax.text(k[i], ax.get_ylim()[1], " stage %s" % (stages[i] or "0: the problem"),
                        fontsize=7, va="top", color="0.3")
        ax.set_xlabel("objective evaluation" if nlopt else "iteration")
    ax.grid(alpha=0.3)

    fig.tight_layout(rect=(0, 0, 1, 0.97))
    output = output or os.path.join(directory, "run.png")
    tmp = output + ".tmp.png"
    fig.savefig(tmp, dpi=100)
    os.replace(tmp, output)
    print("plot_run.py: wrote " + output)


if __name__ == "__main__":
    main()
