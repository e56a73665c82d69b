"""The Python module against hostile input (issue 27), table-driven like tests/app/bad_inputs.tsv:
each case a call, the exception it must raise and the words its message must hold; then the
cases that need the operating system (devices, FIFOs, an input as output, read-only files) and
Ctrl-C pressed twice during a threaded grid, which must leave the interpreter alive with the
finished rows."""
import os
import pathlib
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import jetddp

CASES = [
    # Keyword values are typed: a NUL ends a C string, so it is refused, not cut.
    (lambda: jetddp.cartpole(T="2\x000"), ValueError, "holds a NUL character"),
    (lambda: jetddp.cartpole(urdf=b"robot.urdf"), ValueError, "expected a str, not bytes"),
    (lambda: jetddp.cartpole(T=True), ValueError, "flag --T needs a value"),  # True: a switch
    (lambda: jetddp.cartpole(clamp=1.5), ValueError, "flag --clamp takes no value"),
    (lambda: jetddp.cartpole(T=float("nan")), ValueError, "T must be finite"),
    # The searches are keywords of jetddp.solve, not settings of a problem: the message says
    # where they go; the program's own checks of them are the program's messages.
    (lambda: jetddp.cartpole(target_zeros=0.8), ValueError,
     "target_zeros= is not a setting of a problem but the lambda search: "
     "jetddp.solve(problem, target_zeros=F)"),
    (lambda: jetddp.valkyrie(select_joints=True), ValueError, "the control selection"),
    (lambda: jetddp.solve(jetddp.cartpole(), ignore_task=True), ValueError,
     "ignore_task= applies to target_zeros= only"),
    (lambda: jetddp.solve(jetddp.cartpole(), target_zeros=1.5), ValueError,
     "--target-zeros must be"),
    (lambda: jetddp.solve(jetddp.cartpole(), exact=True), ValueError,
     "exact= applies to target_zeros= only"),
    (lambda: jetddp.solve(jetddp.cartpole(), target_zeros=0.5, init="hold"), ValueError,
     "init= does not apply to a lambda search"),
    (lambda: jetddp.solve(jetddp.cartpole(), select_joints=True), ValueError,
     "--select-joints needs --loss l1"),
    (lambda: jetddp.solve(jetddp.cartpole(), target_zeros=0.5, select_joints=True), ValueError,
     "the lambda search and the control selection exclude each other"),
    (lambda: jetddp.compare(jetddp.cartpole(), []), ValueError, "solvers needs at least one"),
    (lambda: jetddp.compare(jetddp.cartpole(), ["boxfddp", "newton"]), ValueError, "newton"),
    (lambda: jetddp.mpc(jetddp.double_integrator()), ValueError,
     "mpc: --problem double-integrator has no closed loop"),
    (lambda: jetddp.mpc(jetddp.cartpole(), noise=-1), ValueError, "--noise must be"),
    # Bounded work, as the program bounds it.
    (lambda: jetddp.path(jetddp.cartpole(T=20), np.logspace(-2, 2, 20001), progress=False),
     ValueError, "20001 lambdas, more than the 10000 a path may have"),
    (lambda: jetddp.grid(jetddp.cartpole, ["huber"], np.logspace(-3, 0, 10001), [1.0]),
     ValueError, "10001 betas, more than the 10000 an axis may have"),
    (lambda: jetddp.grid(jetddp.cartpole, ["huber", "l1", "l2"], np.logspace(-3, 0, 1000),
                         np.logspace(-3, 3, 1000)),
     ValueError, "3000000 cells, more than the 1000000"),
    (lambda: jetddp.grid(jetddp.cartpole, ["huber"], [1e-3], [1.0, 1.0]), ValueError,
     "lambdas: 1.0 is given twice"),
    (lambda: jetddp.grid(jetddp.cartpole, ["huber", "huber"], [1e-3], [1.0]), ValueError,
     "losses: 'huber' is given twice"),
    # Inputs as the operating system has them.
    (lambda: jetddp.satellite(urdf="/dev/zero"), ValueError, "a device, not a regular file"),
    (lambda: jetddp.satellite(reference="/dev/urandom"), ValueError,
     "a device, not a regular file"),
    (lambda: jetddp.solve(jetddp.cartpole(), init="/dev/zero"), ValueError, "not a regular file"),
    (lambda: jetddp.view("/dev/null"), ValueError, "not a run folder"),
]


@pytest.mark.parametrize("call,error,words", CASES, ids=[c[2][:40] for c in CASES])
def test_bad_input_raises_a_clear_error(call, error, words):
    with pytest.raises(error) as raised:
        call()
    assert words in str(raised.value)


def test_a_fifo_as_input_is_refused_not_waited_for(tmp_path):
    fifo = tmp_path / "robot.urdf"
    os.mkfifo(fifo)
    with pytest.raises(ValueError, match="a FIFO, not a regular file"):
        jetddp.satellite(urdf=fifo)  # a path-like is a path


def test_outputs_go_only_where_a_regular_file_stands(tmp_path):
    r = jetddp.solve(jetddp.cartpole(T=30))
    with pytest.raises(OSError, match="a device stands there"):
        jetddp.write_csv(jetddp.grid(jetddp.cartpole(T=20), ["huber"], [1e-3], [1.0],
                                     progress=False, output="numpy"), "/dev/null")
    # A directory in the way of one file of the folder: no file of it is replaced.
    folder = tmp_path / "run"
    r.save(folder)
    earlier = {p.name: p.read_bytes() for p in folder.iterdir()}
    (folder / "summary.json").unlink()
    (folder / "summary.json").mkdir()
    del earlier["summary.json"]
    with pytest.raises(OSError, match="a directory stands there"):
        jetddp.solve(jetddp.cartpole(T=40)).save(folder)
    assert {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()} == earlier
    # A read-only earlier result is not replaced.
    locked = tmp_path / "locked.csv"
    locked.write_text("earlier\n")
    locked.chmod(0o444)
    with pytest.raises(OSError, match="read-only"):
        jetddp.write_csv(jetddp.grid(jetddp.cartpole(T=20), ["huber"], [1e-3], [1.0],
                                     progress=False, output="numpy"), locked)
    assert locked.read_text() == "earlier\n"
    # An input of this process is not replaced either.
    urdf = tmp_path / "sat.urdf"
    urdf.write_bytes(pathlib.Path(jetddp.data_file("satellite/satellite.urdf")).read_bytes())
    jetddp.satellite(urdf=urdf, T=10)
    with pytest.raises(OSError, match="one of this run's inputs"):
        jetddp.write_csv(jetddp.grid(jetddp.cartpole(T=20), ["huber"], [1e-3], [1.0],
                                     progress=False, output="numpy"), urdf)


# Ctrl-C twice during a threaded grid of slow cells: the first stops the running solves, the
# second arrives while the threads are joined; the interpreter survives, with the rows.
GRID_TWICE_INTERRUPTED = textwrap.dedent("""
    import os, signal, sys, threading, time
    import jetddp
    def press():
        time.sleep(1.0)
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(0.05)
        os.kill(os.getpid(), signal.SIGINT)
    threading.Thread(target=press, daemon=True).start()
    try:
        jetddp.grid(jetddp.satellite, ["huber"], [1e-3], [1e-3, 1e-2, 1e-1, 1.0, 10.0, 100.0],
                    jobs=2, progress=False, output="numpy", max_iter=2000)
    except jetddp.GridInterrupted as e:
        print("interrupted", len(e.table), isinstance(e, KeyboardInterrupt))
        sys.exit(0)
    print("not interrupted")
""")


def test_ctrl_c_twice_during_a_threaded_grid_keeps_the_interpreter_alive():
    done = subprocess.run([sys.executable, "-c", GRID_TWICE_INTERRUPTED], capture_output=True,
                          text=True, timeout=120, env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    assert "terminate called" not in done.stderr
    words = done.stdout.split()
    assert words[0] == "interrupted" and words[2] == "True", done.stdout
    assert 0 <= int(words[1]) < 6


def test_a_failing_cell_keeps_the_finished_rows(monkeypatch):
    grid_module = sys.modules["jetddp.grid"]
    solve_cell = grid_module._solve_cell

    def failing_at_lambda_2(problem, options, loss, beta, lam):
        if lam == 2.0:
            raise RuntimeError("a worker lost its disk")
        return solve_cell(problem, options, loss, beta, lam)

    monkeypatch.setattr(grid_module, "_solve_cell", failing_at_lambda_2)
    with pytest.raises(jetddp.GridFailed) as failed:
        jetddp.grid(jetddp.cartpole(T=20), ["huber"], [1e-3], [1.0, 2.0, 3.0], jobs=1,
                    progress=False, output="numpy")
    assert "RuntimeError: a worker lost its disk" in str(failed.value)
    assert isinstance(failed.value.__cause__, RuntimeError)
    finished = failed.value.table
    assert 1 <= len(finished) <= 2 and 2.0 not in list(finished["lambda"])
