"""A user's own C++ model as a module (examples/python_model/boat_module.cpp, built by CMake):
solved, warm-started, gridded on threads and Dask, with the program's settings and errors."""
import json
import pickle

import numpy as np
import pytest

import jetddp
import jetddp_boat


def test_the_boat_moors_with_sparse_controls():
    r = jetddp.solve(jetddp_boat.boat())
    assert r.converged and r.problem == "boat"
    assert r.state_names == ["px", "py", "heading", "speed"]
    assert r.control_names == ["thrust", "turn"]
    assert r.final_state_error < 1e-2
    np.testing.assert_allclose(r.X[-1], [2.0, 2.0, np.pi / 2, 0.0], atol=1e-2)
    assert r.X.shape == (81, 4) and r.U.shape == (80, 2) and r.K.shape == (80, 2, 4)
    assert np.abs(r.U).max() <= 3.0 + 1e-12
    sparse = jetddp.solve(jetddp_boat.boat(loss="l1", lam=2.0))
    assert sparse.exact_zero_controls >= 40 and sparse.final_state_error < 0.05


def test_the_boats_scene_goes_with_its_runs(tmp_path):
    # The scene the module gives its entry (withScene) reaches the run folder and the page.
    r = jetddp.solve(jetddp_boat.boat(), max_iter=20)
    r.save(tmp_path / "run")
    scene = json.loads((tmp_path / "run" / "scene.json").read_text())
    assert scene["title"] == "boat" and scene["frames"][0]["joint"]["type"] == "planar"
    page = open(jetddp.view(r, tmp_path / "boat.html")).read()
    assert '"title": "boat"' in page and "var THREE=" in page


def test_settings_errors_and_pickling_work_as_for_built_in_problems():
    p = jetddp_boat.boat(T=41, dt=0.1, umax=2.5, umin=-2.5)
    r = jetddp.solve(p, solver="lbfgs")
    assert r.U.shape == (40, 2) and np.abs(r.U).max() <= 2.5 + 1e-12
    assert pickle.loads(pickle.dumps(p)).settings == p.settings
    with pytest.raises(ValueError, match=r"--umin needs 1 or 2 values \(one per control\), got 3"):
        jetddp_boat.boat(umin=[-1, -1, -1])
    with pytest.raises(ValueError, match="--integrator"):
        jetddp_boat.boat(integrator="rk4")


def test_a_user_model_grids_on_dask_like_on_threads():
    from distributed import Client, LocalCluster

    axes = (["pseudohuber", "l1"], [1e-2], [0.5, 2.0])
    threads = jetddp.grid(jetddp_boat.boat, *axes, output="numpy", progress=False)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        dask = jetddp.grid(jetddp_boat.boat, *axes, client=client, output="numpy",
                           progress=False)
    np.testing.assert_array_equal(dask["cost"], threads["cost"])
    np.testing.assert_array_equal(dask["zero_controls"], threads["zero_controls"])
    assert list(threads["loss"]) == ["pseudohuber", "pseudohuber", "l1", "l1"]


def test_the_boat_reaches_every_command_from_its_plain_factory():
    # problemFromFactory (app/problem_from_factory.hpp): the task judged, the model's own step
    # named, and the twins of compare and the lambda search working on a user's model.
    r = jetddp.solve(jetddp_boat.boat())
    assert r.task_reached and r.task_tolerance == 0.01 and r.integrator == "the model's own step"
    c = jetddp.compare(jetddp_boat.boat(), ["boxfddp", "lbfgs"], output="numpy")
    assert list(c.table["solver"]) == ["boxfddp", "lbfgs"]
    assert c["boxfddp"].cost == r.cost and (c.table["bounds_violation"] <= 1e-12).all()
    s = jetddp.solve(jetddp_boat.boat(loss="l1", lam=2.0), target_zeros=0.5, exact=True)
    assert s.target_met and s.exact_zero_controls >= 0.5 * s.num_controls
    assert len(s.search) == s.target_solves and s.problem == "boat"
