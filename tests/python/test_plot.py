"""jetddp.plot draws the figure scripts/plot_run.py draws of the program's run folder."""
import os
import subprocess
import sys

import matplotlib
import matplotlib.image
import numpy as np

import jetddp

PLOT_RUN = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "plot_run.py")


def test_plot_is_the_run_folder_figure(cli, tmp_path):
    r = jetddp.solve(jetddp.cartpole())
    mine = jetddp.plot(r, str(tmp_path / "mine.png"))
    subprocess.run([cli, "solve", "--out", str(tmp_path / "run")], check=True,
                   capture_output=True)
    subprocess.run([sys.executable, PLOT_RUN, str(tmp_path / "run"), "-o",
                    str(tmp_path / "program.png")], check=True, capture_output=True)
    a, b = matplotlib.image.imread(mine), matplotlib.image.imread(tmp_path / "program.png")
    assert a.shape == b.shape and a.shape[0] > 500
    np.testing.assert_array_equal(a, b)  # same data, same code: the same pixels
    assert a.std() > 0.05  # not blank


def test_plot_leaves_the_callers_pyplot_alone(tmp_path):
    import matplotlib.pyplot as plt

    figures = plt.get_fignums()
    backend = matplotlib.get_backend()
    jetddp.plot(jetddp.solve(jetddp.cartpole(T=50)), str(tmp_path / "x.png"))
    assert plt.get_fignums() == figures and matplotlib.get_backend() == backend
    assert os.path.getsize(tmp_path / "x.png") > 10000
