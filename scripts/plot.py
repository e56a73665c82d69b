#!/usr/bin/python3
"""Draws the reproduction figures from the jetddp outputs written by scripts/reproduce.

    /usr/bin/python3 scripts/plot.py DATA_DIR OUT_DIR

DATA_DIR holds grid CSVs (jetddp grid), and solve directories (jetddp solve --out: summary.json,
trajectory.csv: t, states, controls, named by the model). Every figure is a PNG in OUT_DIR; a figure whose data
is missing is skipped with a note on stderr. Uses Debian's python3-matplotlib and python3-numpy,
headless (Agg).
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SPARSE_LOSSES = ["smoothl1", "huber", "pseudohuber"]
LOSS_LABELS = {"l2": "L2", "l1": "L1", "smoothl1": "SmoothL1", "huber": "Huber", "pseudohuber": "PseudoHuber"}


def note(text):
    print("plot.py: " + text, file=sys.stderr)


def loss_value(name, x, beta):
    """The paper's losses (docs/problems.md, section 2)."""
    a = np.abs(x)
    if name == "l2":
        return x * x
    if name == "l1":
        return a
    if name == "smoothl1":
        return np.where(a <= beta, 0.5 * x * x / beta, a - 0.5 * beta)
    if name == "huber":
        return np.where(a <= beta, 0.5 * x * x, beta * (a - 0.5 * beta))
    return beta * beta * (np.sqrt(1.0 + (x / beta) ** 2) - 1.0)


def read_grid(path):
    # A grid file starts with its "# jetddp grid configuration: ..." line.
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def read_trajectory(directory):
    path = os.path.join(directory, "trajectory.csv")
    if not os.path.exists(path):
        return None
    # Columns: t, the states, the controls (named by the model; summary.json says how many
    # states). The last knot has no control (nan).
    data = np.genfromtxt(path, delimiter=",", skip_header=1, ndmin=2)
    with open(os.path.join(directory, "summary.json")) as f:
        nx = len(json.load(f)["state_names"])
    t = data[:, 0]
    x = data[:, 1:1 + nx]
    u = data[:-1, 1 + nx:]
    return t, x, u


def read_summary(directory):
    path = os.path.join(directory, "summary.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def save(fig, out, name):
    fig.tight_layout()
    path = os.path.join(out, name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    note("wrote " + path)


def plot_loss_shapes(out):
    x = np.linspace(-3, 3, 601)
    betas = [0.25, 0.5, 1.0, 2.0]
    fig, axes = plt.subplots(1, 5, figsize=(17, 3.6))
    for ax, name in zip(axes, ["l2", "l1", "smoothl1", "huber", "pseudohuber"]):
        if name in ("l2", "l1"):
            ax.plot(x, loss_value(name, x, 1.0), color="k", label="(no beta)")
        else:
            for beta in betas:
                ax.plot(x, loss_value(name, x, beta), label="beta = %g" % beta)
        ax.set_title(LOSS_LABELS[name])
        ax.set_xlabel("control u")
        ax.set_ylabel("loss l(u)")
        ax.set_ylim(0, 4)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, out, "loss_shapes.png")


def axis_labels(values):
    return ["%.2g" % v for v in values]


def plot_cartpole_grids(data, out):
    for loss in SPARSE_LOSSES:
        path = os.path.join(data, "cartpole_grid_%s.csv" % loss)
        if not os.path.exists(path):
            note("no %s, skipped" % path)
            continue
        rows = read_grid(path)
        betas = sorted({float(r["beta"]) for r in rows})
        lambdas = sorted({float(r["lambda"]) for r in rows})
        zeros = np.full((len(betas), len(lambdas)), np.nan)
        task = np.full_like(zeros, np.nan)
        for r in rows:
            i, j = betas.index(float(r["beta"])), lambdas.index(float(r["lambda"]))
            zeros[i, j] = float(r["zero_controls"])
            task[i, j] = math.log10(max(float(r["task_cost"]), 1e-12))
        fig, axes = plt.subplots(1, 2, figsize=(13, 4.6))
        for ax, values, title, label, cmap in [
            (axes[0], zeros, "zero controls (|u| <= beta, of 199)", "zero controls", "viridis"),
            (axes[1], task, "final task cost (log10)", "log10 task cost", "magma"),
        ]:
            image = ax.imshow(values, origin="lower", aspect="auto", cmap=cmap)
            ax.set_xticks(range(len(lambdas)))
            ax.set_xticklabels(axis_labels(lambdas), rotation=60, fontsize=8)
            ax.set_yticks(range(len(betas)))
            ax.set_yticklabels(axis_labels(betas), fontsize=8)
            ax.set_xlabel("lambda (loss weight)")
            ax.set_ylabel("beta (loss shape)")
            ax.set_title("Cart-pole, %s: %s" % (LOSS_LABELS[loss], title))
            fig.colorbar(image, ax=ax, label=label)
        save(fig, out, "cartpole_grid_%s.png" % loss)


PROFILES = {"huber": ("1", "25"), "pseudohuber": ("1", "25"), "smoothl1": ("0.001", "0.023")}


def plot_cartpole_profiles(data, out):
    fig, axes = plt.subplots(3, 1, figsize=(10, 9), sharex=True)
    drawn = 0
    for ax, loss in zip(axes, SPARSE_LOSSES):
        for lam, style in zip(PROFILES[loss], ["-", "-"]):
            traj = read_trajectory(os.path.join(data, "cartpole_profile_%s_%s" % (loss, lam)))
            if traj is None:
                continue
            t, _, u = traj
            ax.step(t[:-1], u[:, 0], style, where="post", linewidth=1.2, label="lambda = %s" % lam)
            drawn += 1
        ax.set_ylabel("force u (N)")
        ax.set_title("Cart-pole, %s, beta = 1e-3: small lambda (artefacts) vs tuned lambda" % LOSS_LABELS[loss])
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right")
    axes[-1].set_xlabel("time (s)")
    if drawn:
        save(fig, out, "cartpole_profiles.png")
    else:
        plt.close(fig)
        note("no cart-pole profiles, skipped")


def rotation_about_y_deg(q):
    """Signed rotation angle about y of quaternions (qx qy qz qw), in degrees."""
    return np.degrees(2.0 * np.arctan2(q[:, 1], q[:, 3]))


def plot_satellite(data, out):
    for lam in ["1e-3", "1e-5", "1e-1"]:
        directory = os.path.join(data, "satellite_huber_%s" % lam)
        traj = read_trajectory(directory)
        if traj is None:
            note("no %s, skipped" % directory)
            continue
        t, x, u = traj
        summary = read_summary(directory) or {}
        fig, axes = plt.subplots(3, 1, figsize=(11, 10), sharex=True,
                                 gridspec_kw={"height_ratios": [1, 2, 1.3]})
        for k, name in enumerate(["bot_0", "top_0"]):
            axes[0].step(t[:-1], u[:, k], where="post", label=name)
        axes[0].set_ylabel("main thrust (N)")
        axes[0].set_title("Satellite, Huber beta = 1, lambda = %s: %s after %s iterations, %s of %s "
                          "thruster-knots zero" % (lam, summary.get("status", "?"), summary.get("iterations", "?"),
                                                   summary.get("zero_controls", "?"), summary.get("num_controls", "?")))
        names = ["bot_%d" % i for i in range(1, 9)] + ["top_%d" % i for i in range(1, 9)]
        colours = plt.cm.tab20(np.linspace(0, 1, 16))
        for k, name in enumerate(names):
            axes[1].step(t[:-1], u[:, 2 + k], where="post", color=colours[k], linewidth=0.9, label=name)
        axes[1].set_ylabel("steering thrust (N)")
        axes[1].legend(ncol=8, fontsize=7, loc="upper right")
        for k, name in enumerate(["x", "y", "z"]):
            axes[2].plot(t, x[:, k], label="position %s (m)" % name)
        ax2 = axes[2].twinx()
        ax2.plot(t, rotation_about_y_deg(x[:, 3:7]), "k--", label="rotation about y (deg)")
        ax2.set_ylabel("rotation about y (deg)")
        axes[2].set_ylabel("position (m)")
        axes[2].set_xlabel("time (s)")
        lines = axes[2].get_legend_handles_labels()
        lines2 = ax2.get_legend_handles_labels()
        axes[2].legend(lines[0] + lines2[0], lines[1] + lines2[1], fontsize=8, loc="upper left")
        for ax in axes[:2]:
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, ncol=8 if ax is axes[1] else 2, loc="upper right")
        save(fig, out, "satellite_thrust_lambda_%s.png" % lam)


def plot_satellite_timing(data, out):
    path = os.path.join(data, "satellite_timing.csv")
    if not os.path.exists(path):
        note("no %s, skipped" % path)
        return
    rows = read_grid(path)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.4))
    for loss in ["l2", "smoothl1", "huber", "pseudohuber"]:
        mine = sorted((float(r["lambda"]), float(r["solve_time_s"]), int(r["iterations"]), r["status"])
                      for r in rows if r["loss"] == loss)
        if not mine:
            continue
        lam = [m[0] for m in mine]
        # SmoothL1 dashed: at beta = 1 it is Huber exactly, and the curves overlap.
        style = {"l2": "o-", "smoothl1": "s--", "huber": "o-", "pseudohuber": "^-"}[loss]
        axes[0].plot(lam, [m[1] for m in mine], style, label=LOSS_LABELS[loss])
        axes[1].plot(lam, [m[2] for m in mine], style, label=LOSS_LABELS[loss])
    for ax, label in zip(axes, ["solve time (s)", "iterations"]):
        ax.set_xscale("log")
        ax.set_xlabel("lambda (beta = 1)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend()
    axes[0].set_title("Satellite: convergence time per loss (BoxFDDP)")
    axes[1].set_title("Satellite: iterations to converge")
    save(fig, out, "satellite_timing.png")


def plot_valkyrie(data, out):
    runs = []
    for loss in ["l2", "pseudohuber"]:
        directory = os.path.join(data, "valkyrie_%s" % loss)
        traj, summary = read_trajectory(directory), read_summary(directory)
        if traj is not None and summary is not None:
            runs.append((loss, traj, summary))
    if not runs:
        note("no Valkyrie runs, skipped")
        return
    fig, axes = plt.subplots(len(runs), 1, figsize=(11, 4.2 * len(runs)), sharex=True, squeeze=False)
    for ax, (loss, (t, x, _), summary) in zip(axes[:, 0], runs):
        names = summary.get("coordinate_names", [])
        nq = x.shape[1] // 2
        active = set(summary.get("active_joint_names", []))
        for k in range(nq):
            name = names[k] if k < len(names) else "q%d" % k
            v = x[:, nq + k]
            if name in active:
                ax.plot(t, v, linewidth=1.4, label=name)
            else:
                ax.plot(t, v, color="0.75", linewidth=0.8)
        ax.set_ylabel("joint velocity (rad/s, m/s)")
        ax.set_title("Valkyrie reach, %s: %d of %d coordinates move (|qd| > 1e-3), palm error %.1f mm"
                     % (LOSS_LABELS[loss], len(active), nq, 1e3 * float(summary.get("palm_error", float("nan")))))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=4, loc="upper right")
    axes[-1, 0].set_xlabel("time (s)")
    save(fig, out, "valkyrie_velocities.png")


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    data, out = argv[1], argv[2]
    os.makedirs(out, exist_ok=True)
    plot_loss_shapes(out)
    plot_cartpole_grids(data, out)
    plot_cartpole_profiles(data, out)
    plot_satellite(data, out)
    plot_satellite_timing(data, out)
    plot_valkyrie(data, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
