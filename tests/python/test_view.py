"""jetddp.view: the page of `jetddp view`, from a Result or a run folder."""
import json
import re
import subprocess

import pytest

import jetddp


def page_data(path):
    text = open(path).read()
    found = re.search(r'<script id="jetddp-data" type="application/json">(.*?)</script>', text, re.S)
    assert found, "no data element in %s" % path
    return text, json.loads(found.group(1))


def test_a_result_gets_the_programs_page(cli, tmp_path):
    r = jetddp.solve(jetddp.cartpole(), max_iter=20)
    page = jetddp.view(r, tmp_path / "mine.html")
    assert page == str(tmp_path / "mine.html")
    text, data = page_data(page)
    assert "var THREE=" in text  # three.js inlined: no network needed
    assert data["summary"]["cost"] == r.cost
    assert data["run"]["knots"] == r.X.shape[0] and data["run"]["nx"] == 4
    assert data["scene"]["title"] == "cart-pole"
    # The same solve through the program gives the same scene and data.
    solved = subprocess.run([cli, "solve", "--max-iter", "20", "--out", str(tmp_path / "run")],
                            capture_output=True)
    assert solved.returncode == 3  # stopped at the iteration limit: exit 3, the folder written
    subprocess.run([cli, "view", str(tmp_path / "run"), "--quiet"], check=True)
    _, program = page_data(tmp_path / "run" / "view.html")
    assert program["scene"] == data["scene"]
    assert program["run"]["X"] == data["run"]["X"] and program["run"]["U"] == data["run"]["U"]


def test_run_folders_and_path_cells(cli, tmp_path):
    r = jetddp.solve(jetddp.pendulum(), max_iter=10)
    r.save(tmp_path / "run")
    assert (tmp_path / "run" / "scene.json").exists()
    assert jetddp.view(tmp_path / "run") == str(tmp_path / "run" / "view.html")
    subprocess.run([cli, "path", "--lambda", "1,10", "--quiet", "--out", str(tmp_path / "p")],
                   check=True)
    page = jetddp.view(tmp_path / "p", cell=1)
    assert page.endswith("cells/1/view.html")
    _, data = page_data(page)
    assert data["run"]["kind"] == "path-cell"


def test_bad_arguments_name_the_culprit(tmp_path):
    with pytest.raises(TypeError, match="expected a jetddp.Result or a run folder"):
        jetddp.view(42)
    with pytest.raises(ValueError, match="cell must be an integer >= 0"):
        jetddp.view(tmp_path, cell=-1)
    with pytest.raises(ValueError, match="not a run folder"):
        jetddp.view(tmp_path / "none")
    with pytest.raises(ValueError, match="choose a cell with --cell"):
        (tmp_path / "p" / "cells" / "0").mkdir(parents=True)
        (tmp_path / "p" / "path.csv").write_text("lambda\n1\n")
        jetddp.view(tmp_path / "p")
