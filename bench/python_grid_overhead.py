#!/usr/bin/python3
"""The cost of the Python layer: a 3 losses x 5 betas x 5 lambdas cart-pole grid by
`jetddp grid --jobs 2`, by jetddp.grid on 2 threads and on a 2-worker Dask LocalCluster
(median wall time of REPEATS runs each, the cluster started once and not timed), and one
jetddp.solve against the solve time it reports. Checks that the three grids agree row for row.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_grid_overhead.py [build/jetddp] [REPEATS]
"""
import csv
import os
import statistics
import subprocess
import sys
import tempfile
import time

import jetddp

LOSSES = ["huber", "l1", "pseudohuber"]
BETAS = [1e-3, 3e-3, 1e-2, 3e-2, 1e-1]
LAMBDAS = [0.1, 1.0, 10.0, 30.0, 100.0]
CELLS = len(LOSSES) * len(BETAS) * len(LAMBDAS)


def timed(run, repeats):
    times, out = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        out = run()
        times.append(time.perf_counter() - start)
    return statistics.median(times), out


def main():
    cli = sys.argv[1] if len(sys.argv) > 1 else "build/jetddp"
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    path = os.path.join(tempfile.mkdtemp(), "grid.csv")
    command = [cli, "grid", "--loss", ",".join(LOSSES), "--beta", ",".join(map(repr, BETAS)),
               "--lambda", ",".join(map(repr, LAMBDAS)), "--jobs", "2", "--quiet", "--out", path]
    program, _ = timed(lambda: subprocess.run(command, check=True), repeats)
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))

    def grid(**kw):
        return jetddp.grid(jetddp.cartpole, LOSSES, BETAS, LAMBDAS, output="numpy",
                           progress=False, **kw)

    threads, table = timed(lambda: grid(jobs=2), repeats)
    from distributed import Client, LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        grid(client=client)  # workers import jetddp once
        dask, dask_table = timed(lambda: grid(client=client), repeats)
    for t in (table, dask_table):
        for got, want in zip(t, rows):
            assert got["cost"] == float(want["cost"]) and got["status"] == want["status"]

    solve_wall, r = timed(lambda: jetddp.solve(jetddp.cartpole()), repeats * 4)
    print("cart-pole grid, %d cells, median of %d runs (2 cores):" % (CELLS, repeats))
    print("  jetddp grid --jobs 2          %.3f s" % program)
    for name, t in (("jetddp.grid, 2 threads", threads), ("jetddp.grid, Dask 2 workers", dask)):
        print("  %-29s %.3f s  (%.2fx; %+.2f ms per cell)" % (
            name, t, t / program, 1e3 * (t - program) / CELLS))
    print("  rows equal to the program's: yes (cost and status of every cell)")
    print("jetddp.solve(jetddp.cartpole()): %.2f ms wall, %.2f ms solve time reported "
          "(%+.2f ms outside the solver)" % (1e3 * solve_wall, 1e3 * r.solve_time_s,
                                             1e3 * (solve_wall - r.solve_time_s)))


if __name__ == "__main__":
    main()
