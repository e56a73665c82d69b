"""Every program command has its Python twin, giving the program's numbers: jetddp.compare
(jetddp compare), jetddp.mpc (jetddp mpc), jetddp.solve(target_zeros= / max_task_cost=)
(jetddp solve --target-zeros / --max-task-cost), jetddp.solve(select_joints=True) (jetddp
solve --select-joints); the version and the solver options in every summary."""
import csv
import json
import os
import subprocess

import numpy as np
import pytest

import jetddp



def is_time(name):
    """A field or column that is measured wall time (or a rate of it), not a result."""
    return "time" in name


def run(cli, *args, codes=(0, 3)):
    done = subprocess.run([cli, *args], capture_output=True, text=True)
    assert done.returncode in codes, done.stderr
    return done.stdout


def assert_summaries_equal(got, want):
    assert got.keys() == want.keys(), set(got) ^ set(want)
    for key in want:
        if not is_time(key):
            assert got[key] == want[key], (key, got[key], want[key])


def test_compare_equals_the_program(cli, tmp_path):
    solvers = ["boxfddp", "boxddp", "fddp", "lbfgs"]
    c = jetddp.compare(jetddp.cartpole(T=80, loss="l1", lam=0.05), solvers, max_iter=150,
                       output="numpy")
    run(cli, "compare", "--T", "80", "--loss", "l1", "--lambda", "0.05", "--max-iter", "150",
        "--solvers", ",".join(solvers), "--out", str(tmp_path / "ref"))
    with open(tmp_path / "ref" / "compare.csv") as f:
        rows = list(csv.DictReader(f))
    assert list(c.table["solver"]) == solvers == [r["solver"] for r in rows]
    for got, want in zip(c.table, rows):
        for name in c.table.dtype.names:
            if is_time(name):
                continue
            kind, text = c.table.dtype[name].kind, want[name]
            expected = (text == "1" if kind == "b" else text if kind == "U" else
                        int(text) if kind == "i" else float(text))
            assert got[name] == expected or (kind == "f" and np.isnan(got[name])
                                              and text == "nan"), (name, got[name], text)
    # boxddp from a rollout is boxfddp step for step: solved once, named.
    assert c.same_as == {"boxddp": "boxfddp"} and "same computation as boxfddp" in str(c)
    # The columns a user asks for: bounds kept by the box solvers and broken by FDDP (which
    # ignores them: the column shows it), the task judged, one stationarity for all.
    assert set(c.table["task_reached"]) <= {"0", "1"}
    violation = dict(zip(c.table["solver"], c.table["bounds_violation"]))
    assert violation["boxfddp"] == violation["lbfgs"] == 0.0 < violation["fddp"]
    assert c["lbfgs"].history["stationarity"].size == c["lbfgs"].iterations
    assert c["lbfgs"].stationarity == pytest.approx(
        c["lbfgs"].gradient_norm / c["lbfgs"].history["stop_measure"][0], rel=1e-12)
    c.save(tmp_path / "py")
    for name in os.listdir(tmp_path / "ref"):
        assert (tmp_path / "py" / name).is_file(), name


def test_mpc_equals_the_program(cli, tmp_path):
    m = jetddp.mpc(jetddp.cartpole(), duration=0.6, mass_error=0.1, noise=0.5, seed=3)
    ref = json.loads(run(cli, "mpc", "--duration", "0.6", "--mass-error", "0.1", "--noise", "0.5",
                         "--seed", "3", "--json"))
    assert_summaries_equal(m.summary, ref)
    assert m.goal_reached == ref["goal_reached"]
    assert m.trajectory.shape == (61,) and m.trajectory["t"][-1] == pytest.approx(0.6)
    assert "input noise sigma 0.5 in each input's unit" in str(m) and "no push" in str(m)
    m.save(tmp_path / "mpc")
    assert sorted(os.listdir(tmp_path / "mpc")) == ["closed_loop.csv", "scene.json",
                                                     "summary.json"]


@pytest.mark.parametrize("keywords,flags", [
    ({"target_zeros": 0.6}, ["--target-zeros", "0.6"]),
    ({"target_zeros": 0.3, "exact": True, "loss": "l1", "lam": 0.01},
     ["--target-zeros", "0.3", "--exact", "--loss", "l1", "--lambda", "0.01"]),
    ({"max_task_cost": 0.01, "max_solves": 12}, ["--max-task-cost", "0.01", "--max-solves", "12"]),
])
def test_lambda_search_equals_the_program(cli, tmp_path, keywords, flags):
    problem_keys = {k: v for k, v in keywords.items() if k in ("loss", "lam")}
    search_keys = {k: v for k, v in keywords.items() if k not in problem_keys}
    r = jetddp.solve(jetddp.cartpole(T=100, **problem_keys), **search_keys)
    ref = json.loads(run(cli, "solve", "--T", "100", *flags, "--json", "--out",
                         str(tmp_path / "ref")))
    assert_summaries_equal(r.summary, ref)
    assert r.target_met == ref["target_met"] and r.target_lambda == ref["target_lambda"]
    with open(tmp_path / "ref" / "search.csv") as f:
        rows = list(csv.DictReader(f))
    search = r.search.to_records(index=False) if hasattr(r.search, "to_records") else r.search
    assert len(search) == len(rows) == r.target_solves
    for got, want in zip(search, rows):
        for name in search.dtype.names:
            if not is_time(name):
                kind = search.dtype[name].kind
                text = want[name]
                expected = (text == "1" if kind == "b" else text if kind in "UO" else
                            float(text))
                assert got[name] == expected, (name, got[name], text)
    # The result is the solve at the lambda found: its arrays and run folder.
    assert r.U.shape == (99, 1) and r.X.shape == (100, 4) and r.K.shape == (99, 1, 4)
    r.save(tmp_path / "py")
    with open(tmp_path / "py" / "trajectory.csv") as f, open(tmp_path / "ref" / "trajectory.csv") as g:
        assert f.read() == g.read()
    assert (tmp_path / "py" / "search.csv").is_file()


def test_control_selection_equals_the_program(cli):
    r = jetddp.solve(jetddp.double_integrator(loss="l1", lam=0.5), select_joints=True)
    ref = json.loads(run(cli, "solve", "--problem", "double-integrator", "--loss", "l1",
                         "--lambda", "0.5", "--select-joints", "--json"))
    assert_summaries_equal(r.summary, ref)
    assert r.selected == ref["selected_controls"] and len(r.rounds) == ref["selection_rounds"]


def test_version_and_solver_options_are_recorded(cli):
    version = run(cli, "--version", codes=(0,)).split()[-1]
    assert jetddp.__version__ == version
    r = jetddp.solve(jetddp.cartpole(T=60), max_iter=40)
    assert r.version == version
    # Every SolverOptions field by name, as solver_options= takes them back: the same solve.
    assert {"max_iterations", "reg_init", "settle_support", "threads"} <= set(r.solver_options)
    assert r.solver_options["max_iterations"] == 40
    again = jetddp.solve(jetddp.cartpole(T=60), solver_options=r.solver_options)
    assert (again.cost, again.iterations) == (r.cost, r.iterations)
    lbfgs = jetddp.solve(jetddp.cartpole(T=60), solver="lbfgs", max_iter=40)
    assert lbfgs.solver_options["algorithm"] == "LD_LBFGS"


def test_task_reached_is_judged_per_problem():
    assert jetddp.solve(jetddp.cartpole()).task_reached is True
    # A weight too large to swing up: the summary says the task was missed.
    r = jetddp.solve(jetddp.cartpole(lam=1e4, T=60), max_iter=30)
    assert r.task_reached is False and r.task_error > r.task_tolerance == 0.05
    assert "task           missed: final state error" in str(r)
    v = jetddp.solve(jetddp.valkyrie(), max_iter=5)
    assert v.task_measure == "palm error (m)" and v.task_error == v.palm_error


def test_the_namespace_holds_only_the_api():
    public = {n for n in dir(jetddp) if not n.startswith("_")}
    assert not public & {"np", "os", "sys", "json", "table", "parse_row"}, public
    assert set(jetddp.__all__) <= public
