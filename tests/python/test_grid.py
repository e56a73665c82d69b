"""jetddp.grid: the rows of `jetddp grid`, on local threads and on a 2-worker Dask LocalCluster."""
import csv
import subprocess

import numpy as np
import pytest

import jetddp
from program_rows import assert_rows_equal

LOSSES = ["huber", "l1", "pseudohuber"]
BETAS = [1e-3, 3e-3, 1e-2, 3e-2, 1e-1]
LAMBDAS = [0.1, 1.0, 10.0, 30.0, 100.0]


def program_grid(cli, path, *extra):
    subprocess.run([cli, "grid", "--loss", ",".join(LOSSES), "--beta", ",".join(map(repr, BETAS)),
                    "--lambda", ",".join(map(repr, LAMBDAS)), "--jobs", "2", "--quiet",
                    "--out", str(path), *extra], check=True)
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


@pytest.fixture(scope="module")
def reference(cli, tmp_path_factory):
    return program_grid(cli, tmp_path_factory.mktemp("grid") / "grid.csv")


@pytest.fixture(scope="module")
def threads():
    return jetddp.grid(jetddp.cartpole, LOSSES, BETAS, LAMBDAS, jobs=2, output="numpy",
                       progress=False)


def test_threads_equal_the_program_row_for_row(reference, threads):
    assert len(threads) == 75
    assert_rows_equal(threads, reference)
    assert threads["converged"].sum() >= 60 and (threads["zero_controls"] > 0).all()


def test_dask_local_cluster_equals_the_threads(reference, threads, capfd):
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        table = jetddp.grid(jetddp.cartpole, LOSSES, BETAS, LAMBDAS, client=client,
                            output="numpy")
    assert_rows_equal(table, reference)
    for name in table.dtype.names:
        if name != "solve_time_s":
            np.testing.assert_array_equal(table[name], threads[name], name)
    assert "jetddp.grid: 75/75 cells" in capfd.readouterr().err  # the progress


def test_settings_options_and_factories_reach_every_cell(cli, tmp_path):
    table = jetddp.grid(lambda: jetddp.cartpole(T=120), ["l1"], [1e-3], [0.01, 0.1],
                        solver="fddp", max_iter=300, output="numpy", progress=False)
    subprocess.run([cli, "grid", "--loss", "l1", "--beta", "1e-3", "--lambda", "0.01,0.1",
                    "--T", "120", "--solver", "fddp", "--max-iter", "300", "--quiet", "--out",
                    str(tmp_path / "g.csv")], check=True)
    with open(tmp_path / "g.csv") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    assert [float(r["cost"]) for r in rows] == list(table["cost"])
    same = jetddp.grid(jetddp.cartpole(T=120), ["l1"], [1e-3], [0.01, 0.1], solver="fddp",
                       max_iter=300, output="numpy", progress=False)
    np.testing.assert_array_equal(same["cost"], table["cost"])


def test_pandas_output_and_the_csv_file(tmp_path, threads):
    import pandas  # Debian python3-pandas, a dependency of python3-distributed
    frame = jetddp.grid(jetddp.cartpole, ["huber"], [1e-3], [1.0, 10.0], progress=False)
    assert isinstance(frame, pandas.DataFrame) and list(frame["lambda"]) == [1.0, 10.0]
    path = jetddp.write_csv(threads, str(tmp_path / "grid.csv"))
    with open(path) as f:
        lines = f.read().splitlines()
    assert lines[0] == ",".join(threads.dtype.names)
    assert lines[1].startswith("huber,0.001,0.10000000000000001,converged,")
    assert len(lines) == 76


def test_bad_axes_fail_before_any_solve():
    with pytest.raises(ValueError, match="unknown loss 'abc'"):
        jetddp.grid(jetddp.cartpole, ["huber", "abc"], [1e-3], [1.0])
    with pytest.raises(ValueError, match="betas: each must be finite and > 0, got -1"):
        jetddp.grid(jetddp.cartpole, ["huber"], [-1.0], [1.0])
    with pytest.raises(ValueError, match="lambdas needs at least one value"):
        jetddp.grid(jetddp.cartpole, ["huber"], [1e-3], [])
    with pytest.raises(ValueError, match="unknown flag '--bogus'"):
        jetddp.grid(jetddp.cartpole, ["huber"], [1e-3], [1.0], bogus=2)
    with pytest.raises(TypeError, match="jetddp.Problem"):
        jetddp.grid(lambda: 3, ["huber"], [1e-3], [1.0])
