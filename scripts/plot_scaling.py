#!/usr/bin/env python3
"""The scaling figure of bench/bench_scaling.cpp: time per BoxFDDP iteration against the horizon
(satellite, cart-pole) and against the state size (joint-space double integrator), log-log,
with the least-squares slope of each series (1: linear; the horizon's must stay <= 1.1).

  build/bench/bench_scaling --benchmark_format=json > scaling.json
  scripts/plot_scaling.py scaling.json docs/images/scaling.png

Prints one line per series (name, sizes, times, slope) and exits 1 when a horizon slope is
above 1.1.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HORIZON_LIMIT = 1.1


def series(report):
    """{name: [(size, seconds per iteration)]} from Google Benchmark's JSON."""
    out = {}
    for b in report["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        name, _, arg = b["name"].partition("/")
        if name.startswith("stateSize"):
            size = b.get("states") or 2 * int(name.split("<")[1].rstrip(">"))
            name = "stateSize"
        else:
            size = int(arg.split("/")[0])
        out.setdefault(name, []).append((float(size), float(b["per_iteration"])))
    return {k: sorted(v) for k, v in out.items()}


def slope(points):
    xs = [math.log(x) for x, _ in points]
    ys = [math.log(y) for _, y in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_scaling.py SCALING.json OUT.png")
    with open(sys.argv[1]) as f:
        data = series(json.load(f))
    labels = {"satelliteHorizon": "satellite (13 states, 18 controls)",
              "cartPoleHorizon": "cart-pole (4 states, 1 control)",
              "stateSize": "joint-space double integrator, 50 knots"}
    fig, (ax_h, ax_s) = plt.subplots(1, 2, figsize=(11, 4.2))
    failed = False
    for name, points in data.items():
        k = slope(points)
        sizes = ", ".join("%g" % x for x, _ in points)
        times = ", ".join("%.3g" % (y * 1e3) for _, y in points)
        print("%s: sizes %s; ms per iteration %s; slope %.2f" % (name, sizes, times, k))
        horizon = name != "stateSize"
        failed |= horizon and k > HORIZON_LIMIT
        ax = ax_h if horizon else ax_s
        ax.loglog([x for x, _ in points], [y * 1e3 for _, y in points], "o-",
                  label="%s: slope %.2f" % (labels.get(name, name), k))
    ax_h.set_xlabel("knots")
    ax_h.set_title("against the horizon (linear: slope 1)")
    ax_s.set_xlabel("states (2 x coordinates; controls = coordinates)")
    ax_s.set_title("against the state size (backward pass: up to slope 3)")
    for ax in (ax_h, ax_s):
        ax.set_ylabel("ms per BoxFDDP iteration")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    tmp = sys.argv[2] + ".tmp-%d.png" % os.getpid()
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, sys.argv[2])
    print("wrote", sys.argv[2])
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
