"""jetddp.plot(result): the figure scripts/plot_run.py draws of a run folder (states,
controls with bounds and zero band, cost and stationarity per iteration), drawn by that very
code (copied into the package at build time as jetddp/plot_run.py).

    jetddp.plot(jetddp.solve(jetddp.cartpole()), "cartpole.png")
"""
import tempfile


def plot(result, output="run.png"):
    """Draws `result` to the PNG file `output` (replaced only when complete); returns its path.
    Needs matplotlib (Debian python3-matplotlib), imported here only."""
    try:
        from . import plot_run
    except ImportError as e:
        raise ImportError("jetddp.plot needs matplotlib and numpy (Debian python3-matplotlib): "
                          + str(e)) from e
    with tempfile.TemporaryDirectory(prefix="jetddp-plot-") as folder:
        result.save(folder)
        plot_run.draw_run(folder, output)
    return output
