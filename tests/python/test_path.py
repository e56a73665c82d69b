"""jetddp.path: the rows of `jetddp path` (warm-started sweeps, downwards by default)."""
import csv
import os
import signal
import subprocess
import threading

import numpy as np
import pytest

import jetddp
from program_rows import assert_rows_equal


def program_path(cli, tmp_path, *flags):
    subprocess.run([cli, "path", *flags, "--quiet", "--out", str(tmp_path)], check=True)
    with open(tmp_path / "path.csv") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("kwargs,flags,sweep", [
    ({}, [], {}),
    ({"loss": "l1", "beta": 1e-3}, ["--loss", "l1", "--beta", "1e-3"], {"both_directions": True}),
    ({"loss": "pseudohuber"}, ["--loss", "pseudohuber", "--upwards"], {"upwards": True}),
])
def test_path_equals_the_program(cli, tmp_path, kwargs, flags, sweep):
    rows = program_path(cli, tmp_path, "--lambda", "1e-2:1e2:9", *flags,
                        *(["--both-directions"] if sweep.get("both_directions") else []))
    lambdas = [float(r["lambda"]) for r in rows]  # the program's log range, to the last bit
    table = jetddp.path(jetddp.cartpole(**kwargs), lambdas[::-1], output="numpy",
                        progress=False, **sweep)
    assert len(table) == 9
    assert_rows_equal(table, rows)
    order = table["lambda"]
    assert (np.diff(order) > 0).all() if sweep.get("upwards") else (np.diff(order) < 0).all()


def test_the_downward_path_is_quicker_than_cold_solves_and_no_worse():
    lambdas = np.logspace(-2, 2, 9)
    table = jetddp.path(jetddp.cartpole(), lambdas, output="numpy", progress=False)
    cold = [jetddp.solve(jetddp.cartpole(lam=float(v))) for v in table["lambda"]]
    assert table["iterations"].sum() < sum(r.iterations for r in cold) / 2
    for row, r in zip(table, cold):
        assert row["converged"] and row["cost"] <= r.cost * 1.005, (row["lambda"], r.cost)


def test_progress_and_bad_input(capfd):
    jetddp.path(jetddp.cartpole(T=60), [1.0, 10.0], output="numpy")
    err = capfd.readouterr().err
    assert "jetddp.path: 1/2  lambda 10 (cold)" in err and "jetddp.path: 2/2  lambda 1 (forward)" in err
    with pytest.raises(ValueError, match="a path needs at least one lambda"):
        jetddp.path(jetddp.cartpole(), [])
    with pytest.raises(ValueError, match="each must be finite and >= 0, got -1"):
        jetddp.path(jetddp.cartpole(), [1.0, -1.0])
    with pytest.raises(ValueError, match="output must be"):
        jetddp.path(jetddp.cartpole(), [1.0], output="excel")
    with pytest.raises(ValueError, match="unknown loss"):
        jetddp.path(jetddp.cartpole(loss="nope"), [1.0])
    with pytest.raises(TypeError, match="jetddp.Problem"):
        jetddp.path(jetddp.cartpole, [1.0])


def test_ctrl_c_stops_the_path_after_a_solve(capfd):
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        jetddp.path(jetddp.satellite(), [1e-3, 1e-4, 1e-5, 1e-6])  # over 1 s per solve
    timer.join()
    err = capfd.readouterr().err
    assert "jetddp.path: 1/4" in err and "jetddp.path: 4/4" not in err
