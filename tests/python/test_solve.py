"""jetddp.solve against the program: identical summaries, numpy shapes and dtypes, warm
starts, errors with the program's messages, the callback, the GIL released while solving."""
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import jetddp

HISTORY_COLUMNS = ("iteration,cost,gap,regularization,step_length,expected_improvement,"
                   "stop_measure,time_s,stationarity,zeros_within_beta,zeros_exact,at_bound,"
                   "support_changes,smoothing_stage,constraint_violation,outer_iteration").split(",")


@pytest.mark.parametrize("kwargs,flags", [
    ({}, []),
    ({"loss": "l1", "lam": 0.025}, ["--loss", "l1", "--lambda", "0.025"]),
    ({"loss": "pseudohuber", "beta": 1e-2, "lam": 10, "T": 150},
     ["--loss", "pseudohuber", "--beta", "0.01", "--lambda", "10", "--T", "150"]),
])
def test_cartpole_equals_the_program(program_json, kwargs, flags):
    r = jetddp.solve(jetddp.cartpole(**kwargs))
    ref = program_json(*flags)
    for field in ("status", "converged", "iterations", "evaluations", "cost", "task_cost",
                  "control_cost", "zero_controls", "zero_controls_tol", "exact_zero_controls",
                  "num_controls", "final_state", "stationarity", "loss", "beta", "lambda"):
        assert getattr(r, field) == ref[field], field
    assert r.converged and r.summary.keys() == ref.keys()


@pytest.mark.parametrize("problem,flags,solver", [
    ("pendulum", ["--problem", "pendulum"], "lbfgs"),
    ("double_integrator", ["--problem", "double-integrator", "--loss", "l1"], "fddp"),
    ("quadrotor", ["--problem", "quadrotor"], None),
])
def test_other_problems_and_solvers_equal_the_program(program_json, problem, flags, solver):
    kwargs = {"loss": "l1"} if "l1" in flags else {}
    r = jetddp.solve(getattr(jetddp, problem)(**kwargs), solver=solver, max_iter=300)
    ref = program_json(*flags, "--max-iter", "300", *(["--solver", solver] if solver else []))
    assert (r.cost, r.zero_controls, r.exact_zero_controls, r.status) == (
        ref["cost"], ref["zero_controls"], ref["exact_zero_controls"], ref["status"])


def test_satellite_and_valkyrie_equal_the_program(program_json):
    sat = jetddp.solve(jetddp.satellite(), max_iter=20)
    ref = program_json("--problem", "satellite", "--max-iter", "20")
    assert (sat.cost, sat.zero_controls) == (ref["cost"], ref["zero_controls"])
    assert sat.X.shape == (1400, 13) and sat.U.shape == (1399, 18) and sat.K.shape == (1399, 18, 12)
    val = jetddp.solve(jetddp.valkyrie(loss="l1"))
    ref = program_json("--problem", "valkyrie", "--loss", "l1")
    assert (val.cost, val.zero_controls, val.active_joint_names) == (
        ref["cost"], ref["zero_controls"], ref["active_joint_names"])


def test_arrays_are_the_trajectory_file_and_gains(cli, tmp_path):
    r = jetddp.solve(jetddp.cartpole())
    assert r.X.shape == (200, 4) and r.U.shape == (199, 1) and r.K.shape == (199, 1, 4)
    assert r.X.dtype == r.U.dtype == r.K.dtype == np.float64
    subprocess.run([cli, "solve", "--out", str(tmp_path)], check=True, capture_output=True)
    data = np.genfromtxt(tmp_path / "trajectory.csv", delimiter=",", skip_header=1)
    np.testing.assert_array_equal(r.X, data[:, 1:5])
    np.testing.assert_array_equal(r.U, data[:-1, 5:6])
    assert np.isfinite(r.K).all() and np.abs(r.K).max() > 0
    assert np.allclose(r.X[0], [0, 0, 0, 0]) and abs(r.X[-1, 1] - np.pi) < 0.01


def test_history_is_a_structured_array_of_the_iterations_file(cli, tmp_path):
    r = jetddp.solve(jetddp.cartpole())
    assert list(r.history.dtype.names) == HISTORY_COLUMNS
    assert r.history.dtype["iteration"] == np.int64 and r.history.dtype["cost"] == np.float64
    assert len(r.history) == r.iterations == 208
    assert r.history["iteration"][0] == 1 and (np.diff(r.history["iteration"]) > 0).all()
    subprocess.run([cli, "solve", "--out", str(tmp_path)], check=True, capture_output=True)
    file = np.genfromtxt(tmp_path / "iterations.csv", delimiter=",", names=True)
    np.testing.assert_array_equal(r.history["cost"], file["cost"])
    np.testing.assert_array_equal(r.history["zeros_within_beta"], file["zeros_within_beta"])


def test_warm_start_from_an_array_or_a_result():
    cold = jetddp.solve(jetddp.cartpole())
    for init in (cold, cold.U, cold.U.tolist()):
        warm = jetddp.solve(jetddp.cartpole(), init=init)
        assert warm.init == "warm-start" and warm.converged
        # From the cold solve's end the pattern has to hold for 7 iterations again; on the way
        # the last controls settle further (measured 15 iterations, 146 -> 149 zeros).
        assert warm.iterations <= 20 and warm.cost <= cold.cost * (1 + 1e-12)
    shifted = jetddp.solve(jetddp.cartpole(lam=20), init=cold)
    assert shifted.iterations < cold.iterations


def test_bad_input_raises_value_error_with_the_program_message(program_error):
    cases = [({"T": 1}, ["--T", "1"]), ({"loss": "abc"}, ["--loss", "abc"]),
             ({"beta": [1e-3, 1e-3]}, ["--beta", "1e-3,1e-3"]),
             ({"umin": -1, "umax": -2}, ["--umin", "-1", "--umax", "-2"]),
             ({"urdf": "x.urdf"}, ["--urdf", "x.urdf"])]
    for kwargs, flags in cases:
        with pytest.raises(ValueError) as e:
            jetddp.cartpole(**kwargs)
        assert program_error(*flags) == "jetddp solve: %s (see jetddp solve --help)" % e.value
    with pytest.raises(ValueError, match="unknown flag '--no-such-setting'"):
        jetddp.cartpole(no_such_setting=1)
    with pytest.raises(ValueError, match="satellite URDF /no/such/file.urdf: no such file"):
        jetddp.satellite(urdf="/no/such/file.urdf")
    with pytest.raises(ValueError, match="unknown solver|solver"):
        jetddp.solve(jetddp.cartpole(), solver="newton")
    with pytest.raises(ValueError, match=r"init: expected shape \(199, nu\)"):
        jetddp.solve(jetddp.cartpole(), init=np.zeros((10, 1)))
    with pytest.raises(ValueError, match="initial controls: got 398 values, expected 199"):
        jetddp.solve(jetddp.cartpole(), init=np.zeros((199, 2)))
    with pytest.raises(ValueError, match="NaN"):
        jetddp.solve(jetddp.cartpole(), init=np.full((199, 1), np.nan))
    with pytest.raises(ValueError, match="must be finite"):
        jetddp.cartpole(lam=float("inf"))
    with pytest.raises(ValueError, match="Result.save"):
        jetddp.solve(jetddp.cartpole(), out="x")
    with pytest.raises(TypeError, match="jetddp.Problem"):
        jetddp.solve("cartpole")


def test_callback_sees_every_iteration_and_can_stop_the_solve():
    seen = []
    r = jetddp.solve(jetddp.cartpole(), callback=lambda rec: seen.append(rec))
    # Every record is a callback's but a last one where the stopping test took no step and no
    # support polish came after it (the default cart-pole's polish: every record seen).
    assert len(r.history) - 1 <= len(seen) <= len(r.history)
    assert set(seen[0]) == set(HISTORY_COLUMNS)
    for name in HISTORY_COLUMNS:
        np.testing.assert_array_equal([s[name] for s in seen], r.history[name][:len(seen)], name)
    for solver in ("boxfddp", "ddp", "lbfgs"):
        stopped = jetddp.solve(jetddp.cartpole(), solver=solver,
                               callback=lambda rec: rec["iteration"] >= 7)
        assert stopped.status == "stopped_by_callback" and not stopped.converged
        assert stopped.iterations == 7 and len(stopped.history) == 7
        assert (stopped.K is None) == (solver == "lbfgs")  # single shooting has no gains


def test_an_exception_in_the_callback_stops_the_solve_and_is_raised():
    calls = []

    def failing(rec):
        calls.append(rec["iteration"])
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        jetddp.solve(jetddp.cartpole(), callback=failing)
    assert calls == [1]


def test_the_gil_is_released_while_solving():
    done = threading.Event()
    counted = []

    def solve():
        jetddp.solve(jetddp.cartpole(T=2000, dt=0.001), max_iter=400)
        done.set()

    worker = threading.Thread(target=solve)
    worker.start()
    ticks = 0
    while not done.is_set():
        ticks += 1  # pure Python: runs only while the solve does not hold the GIL
    worker.join()
    counted.append(ticks)
    assert ticks > 100000


def test_ctrl_c_stops_a_solve_between_iterations():
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        jetddp.solve(jetddp.satellite(), max_iter=2000)  # about 1.3 s, 83 iterations
    timer.join()
    assert time.monotonic() - start < 0.9


def test_an_interpreter_without_numpy_borrows_the_build_interpreters_packages():
    # -S: no site packages, as a pyenv or virtualenv python3 of the same version has none.
    done = subprocess.run([sys.executable, "-S", "-c", "import jetddp, numpy, sys; "
                           "print(jetddp.solve(jetddp.cartpole()).cost, numpy.__file__)"],
                          capture_output=True, text=True, env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    cost, numpy_file = done.stdout.split()
    assert float(cost) == jetddp.solve(jetddp.cartpole()).cost
    assert numpy_file.startswith(tuple(jetddp._build.SITE_PACKAGES))


def test_numpy_imported_before_jetddp_in_an_interpreter_without_numpy():
    # The start-up hook of the build's Python folder (python/sitecustomize.py), run as Python
    # runs it at start-up, in an interpreter with no site packages: numpy first, then jetddp.
    folder = os.path.dirname(os.path.dirname(jetddp.__file__))
    assert os.path.isfile(os.path.join(folder, "sitecustomize.py"))
    done = subprocess.run([sys.executable, "-S", "-c",
                           "import sys; sys.path.insert(0, %r); import sitecustomize; "
                           "import numpy, jetddp; print(numpy.__file__)" % folder],
                          capture_output=True, text=True, env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().startswith(tuple(jetddp._build.SITE_PACKAGES))


def test_help_lists_the_problems_own_settings_only():
    cartpole, valkyrie = jetddp.cartpole.__doc__, jetddp.valkyrie.__doc__
    assert "--urdf" not in cartpole and "--srdf" in valkyrie and "--target" in valkyrie
    assert "satellite=" not in cartpole and "valkyrie" not in cartpole
    assert "--T N" in cartpole and "(default 200)" in cartpole, cartpole


def test_settings_and_pickling():
    import pickle

    p = jetddp.cartpole(loss="l1", lam=0.05, T=120)
    q = pickle.loads(pickle.dumps(p))
    assert q.settings == p.settings and q.name == "cartpole" and repr(q) == repr(p)
    assert jetddp.solve(q).cost == jetddp.solve(p).cost
    assert p.with_settings(lam=None).settings == {"loss": "l1", "T": 120}
    assert "--max-iter" in jetddp.cartpole.__doc__ and jetddp.double_integrator().name == (
        "double-integrator")


def test_result_save_writes_a_run_folder(tmp_path):
    r = jetddp.solve(jetddp.cartpole())
    r.save(str(tmp_path / "run"))
    assert sorted(os.listdir(tmp_path / "run")) == ["iterations.csv", "scene.json",
                                                   "summary.json", "trajectory.csv"]
    assert "converged" in str(r) and "cartpole" in repr(r)


def test_solver_options_sets_any_field_by_name_like_the_program(program_json):
    # Fields without a flag of their own: the same result as the program's --solver-options.
    options = {"line_search_steps": 4, "armijo_fraction": 0.2, "settle_support": False}
    r = jetddp.solve(jetddp.cartpole(), solver_options=options)
    ref = program_json("--solver-options",
                       "line_search_steps=4,armijo_fraction=0.2,settle_support=0")
    assert (r.cost, r.iterations, r.zero_controls) == (ref["cost"], ref["iterations"],
                                                       ref["zero_controls"])
    default = jetddp.solve(jetddp.cartpole())
    assert r.iterations != default.iterations  # the options took effect
    with pytest.raises(ValueError, match="unknown solver option 'no_such_field'"):
        jetddp.solve(jetddp.cartpole(), solver_options={"no_such_field": 1})
    with pytest.raises(ValueError, match="armijo_fraction must be in"):
        jetddp.solve(jetddp.cartpole(), solver_options={"armijo_fraction": 2.0})


def test_a_loss_added_in_one_file_is_a_setting_too(program_json):
    r = jetddp.solve(jetddp.cartpole(loss="logcosh"))
    ref = program_json("--loss", "logcosh")
    assert (r.cost, r.zero_controls, r.status) == (ref["cost"], ref["zero_controls"],
                                                   ref["status"])
    assert r.loss == "logcosh"


def test_constraints_from_python_equal_the_program(program_json):
    # The cart on a finite track and a quadrotor around two spheres (a flat list: 4 numbers
    # each), as the program solves them; the history carries the violation per iteration.
    r = jetddp.solve(jetddp.cartpole(loss="l1", lam=0.025, track_limit=0.8))
    ref = program_json("--loss", "l1", "--lambda", "0.025", "--track-limit", "0.8")
    assert (r.status, r.cost, r.outer_iterations, r.constraint_violation) == (
        ref["status"], ref["cost"], ref["outer_iterations"], ref["constraint_violation"])
    assert r.converged and r.constraint_violation <= 1e-6 and np.abs(r.X[:, 0]).max() <= 0.8 + 1e-6
    assert r.history["constraint_violation"][-1] == pytest.approx(r.constraint_violation)
    assert r.history["constraint_violation"].max() > 1e-6  # inner iterates left the track
    quad = jetddp.solve(jetddp.quadrotor(obstacle=[0.5, 0.25, 0.15, 0.1, 0.8, 0.4, 0.25, 0.08]))
    assert quad.converged and len(quad.constraints) == 2 and quad.multiplier_norm > 0
    with pytest.raises(ValueError, match="4 numbers per sphere"):
        jetddp.solve(jetddp.quadrotor(obstacle=[0.5, 0.25, 0.15]))
