"""jetddp.plot: the figure scripts/plot_run.py (the command jetddp-plot) draws, drawn by that
very code (copied into the package at build time as jetddp/plot_run.py): of a Result, of a
ClosedLoop (jetddp.mpc), or of a run folder on disk (a solve's, a closed loop's, a path's).

    jetddp.plot(jetddp.solve(jetddp.cartpole()), "cartpole.png")
    jetddp.plot("runs/path", "pareto.png")          # a folder of `jetddp path --out`
"""
import os
import tempfile


def plot(result, output="run.png"):
    """Draws `result` (a Result, a ClosedLoop, or a run folder's path) to the PNG file
    `output` (replaced only when complete); returns its path. Needs matplotlib (Debian
    python3-matplotlib), imported here only."""
    try:
        from . import plot_run
    except ImportError as e:
        raise ImportError("jetddp.plot needs matplotlib and numpy (Debian python3-matplotlib): "
                          + str(e)) from e
    output = os.fspath(output)
    if isinstance(result, (str, os.PathLike)):
        folder = os.fspath(result)
        if not os.path.isdir(folder):
            raise ValueError("plot: %r is not a run folder" % folder)
        if os.path.isfile(os.path.join(folder, "path.csv")) and not os.path.isfile(
                os.path.join(folder, "summary.json")):
            plot_run.plot_path(folder, output)
        else:
            plot_run.draw_run(folder, output)
        return output
    if not hasattr(result, "save"):
        raise TypeError("plot: expected a jetddp.Result, a jetddp.ClosedLoop or a run folder, "
                        "got %r" % (result,))
    with tempfile.TemporaryDirectory(prefix="jetddp-plot-") as folder:
        result.save(folder)
        plot_run.draw_run(folder, output)
    return output
