"""jetddp.grid: one solve per (loss, beta, lambda) cell, on local threads or a Dask cluster,
with the rows of `jetddp grid`'s CSV.

    t = jetddp.grid(jetddp.cartpole, ["huber", "l1"], [1e-3, 1e-2], [1, 10, 100])
    t["cost"], t["zero_controls"]                  # numpy structured array (or pandas)

    from distributed import Client
    t = jetddp.grid(jetddp.cartpole, losses, betas, lambdas, client=Client("tcp://host:8786"))

Cells are ordered loss, then beta, then lambda (the last fastest), as `jetddp grid` orders them,
and each is solved as it solves them: the problem's settings with its default loss, then the
cell's loss, beta and lambda. Progress goes to stderr as cells finish (progress=False hides it).
"""
import collections
import concurrent.futures
import contextlib
import os
import signal
import sys
import time

import numpy as np

from . import _jetddp
from .problems import Problem, flags_of
from .tables import dtype_of, parse_row, table

# kGridHeader's columns and their types.
DTYPE = dtype_of(_jetddp.grid_header, {
    "loss": "U16", "status": "U24", "iterations": "i8", "zero_controls": "i8",
    "zero_controls_tol": "i8", "converged": "?", "task_reached": "U1"})
COLUMNS = list(DTYPE.names)


def _cores():
    """The cores this process may run on (its affinity mask, as the program counts them)."""
    try:
        return len(os.sched_getaffinity(0)) or 1
    except AttributeError:
        return os.cpu_count() or 1


def _solve_cell(problem, options, loss, beta, lam):
    """One cell's row (the grid file's text); runs in a thread or on a Dask worker."""
    return _jetddp.solve_cell(problem._handle, flags_of(dict(problem.settings, **options)),
                              loss, beta, lam)


class _Progress:
    """A bar on a terminal, a line every 5 s otherwise (like jetddp grid's)."""

    def __init__(self, total, show):
        self.total, self.show = total, show and total > 0
        self.tty = sys.stderr.isatty()
        self.start = self.last = time.monotonic()

    def update(self, done, final=False):
        if not self.show:
            return
        now = time.monotonic()
        if not final and now - self.last < (0.2 if self.tty else 5.0):
            return
        self.last = now
        rate = done / (now - self.start) if now > self.start else 0.0
        if self.tty:
            filled = 30 * done // self.total
            sys.stderr.write("\r  grid [%s%s] %d/%d cells, %.2f cells/s%s" % (
                "#" * filled, "." * (30 - filled), done, self.total, rate,
                ", done\n" if final else "   "))
        else:
            sys.stderr.write("jetddp.grid: %d/%d cells (%.0f%%), %.2f cells/s%s\n" % (
                done, self.total, 100.0 * done / self.total, rate, ", done" if final else ""))
        sys.stderr.flush()


def grid(problem_factory, losses, betas, lambdas, client=None, jobs=None, progress=True,
         output=None, **options):
    """Solves every cell and returns the table (rows in cell order).

    problem_factory: a problem factory (jetddp.cartpole, a user's model), a function of no
        arguments returning a Problem (lambda: jetddp.cartpole(T=100)), or a Problem;
    losses, betas, lambdas: the axes (loss names; positive betas; lambdas >= 0);
    client: a dask.distributed.Client (cells become its tasks), or None: local threads
        (`jobs`, default the CPU count; the GIL is released while a cell solves); each cell's
        solve takes threads=cores // jobs (Dask: 1) unless `threads` is given;
    output: None (pandas when installed, else numpy), "numpy" or "pandas";
    options: solve settings for every cell (solver="fddp", max_iter=500, ...).
    """
    problem = problem_factory if isinstance(problem_factory, Problem) else problem_factory()
    if not isinstance(problem, Problem):
        raise TypeError("grid: problem_factory must give a jetddp.Problem, got %r" % (problem,))
    table([], DTYPE, output)  # a bad output fails before any solve
    losses = [losses] if isinstance(losses, str) else list(losses)
    betas, lambdas = [float(b) for b in np.atleast_1d(betas)], [float(v) for v in np.atleast_1d(lambdas)]
    for name, axis in (("losses", losses), ("betas", betas), ("lambdas", lambdas)):
        if not axis:
            raise ValueError("grid: %s needs at least one value" % name)
        if len(axis) > _jetddp.max_axis_values:
            raise ValueError("grid: %d %s, more than the %d an axis may have"
                             % (len(axis), name, _jetddp.max_axis_values))
        repeated = sorted(v for v, n in collections.Counter(axis).items() if n > 1)
        if repeated:
            raise ValueError("grid: %s: %r is given twice (each value once)" % (name, repeated[0]))
    size = len(losses) * len(betas) * len(lambdas)
    if size > _jetddp.max_grid_cells:
        raise ValueError("grid: %d losses x %d betas x %d lambdas = %d cells, more than the %d "
                         "a grid may have" % (len(losses), len(betas), len(lambdas), size,
                                              _jetddp.max_grid_cells))
    cells = [(loss, beta, lam) for loss in losses for beta in betas for lam in lambdas]
    # Every distinct loss, and each axis value, built once before any solve (bad input
    # fails now, with the program's message).
    flags = flags_of(dict(problem.settings, **options))
    for loss in losses:
        _jetddp.solve_cell(problem._handle, flags, loss, betas[0], lambdas[0], solve=False)
    for beta in betas:
        _jetddp.solve_cell(problem._handle, flags, losses[0], beta, lambdas[0], solve=False)
    for lam in lambdas:
        _jetddp.solve_cell(problem._handle, flags, losses[0], betas[0], lam, solve=False)

    bar = _Progress(len(cells), progress)
    rows = [None] * len(cells)
    # The cells share the cores (as jetddp grid --jobs does): each solve computes its knots on
    # its part of them, unless threads= says (results do not depend on it). On Dask every
    # worker thread already runs a cell of its own.
    given = "threads" in options or "threads" in problem.settings
    if client is None:
        workers = jobs or _cores()
        if not given:
            options = dict(options, threads=max(1, _cores() // workers))
        pool = concurrent.futures.ThreadPoolExecutor(max_workers=workers)
        futures = {pool.submit(_solve_cell, problem, options, *cell): i
                   for i, cell in enumerate(cells)}
        try:
            for done, future in enumerate(concurrent.futures.as_completed(futures), 1):
                rows[futures[future]] = parse_row(future.result(), DTYPE)
                bar.update(done)
        except BaseException as stop:
            # The solves still running stop at their next iteration; the pool is joined before
            # anything is raised (a second Ctrl-C meanwhile is absorbed), so no thread runs on
            # while the interpreter winds down, and the rows that finished are kept.
            with _ctrl_c_absorbed():
                for future in futures:
                    future.cancel()
                _jetddp.cancel_solves(True)
                try:
                    pool.shutdown(wait=True)
                finally:
                    _jetddp.cancel_solves(False)
            _raise_stopped(stop, rows, DTYPE, output)
        pool.shutdown(wait=True)
    else:
        from distributed import as_completed

        if not given:
            options = dict(options, threads=1)

        futures = [client.submit(_solve_cell, problem, options, *cell, pure=False)
                   for cell in cells]
        index = {future.key: i for i, future in enumerate(futures)}
        try:
            for done, future in enumerate(as_completed(futures), 1):
                rows[index[future.key]] = parse_row(future.result(), DTYPE)
                bar.update(done)
        except BaseException as stop:
            client.cancel(futures)
            _raise_stopped(stop, rows, DTYPE, output)
    bar.update(len(cells), final=True)
    return table(rows, DTYPE, output)


class GridInterrupted(KeyboardInterrupt):
    """jetddp.grid stopped by Ctrl-C; `table` holds the rows that finished (cell order)."""

    def __init__(self, message, table):
        super().__init__(message)
        self.table = table


class GridFailed(RuntimeError):
    """A cell of jetddp.grid failed (its error is the cause); `table` holds the rows that
    finished."""

    def __init__(self, message, table):
        super().__init__(message)
        self.table = table


@contextlib.contextmanager
def _ctrl_c_absorbed():
    """Ctrl-C does nothing inside: a KeyboardInterrupt raised in Thread.join would mark a thread
    that still runs as stopped (CPython bpo-45274's handler), and the interpreter would then
    exit under it. Only the main thread has a handler to swap; elsewhere Ctrl-C cannot land."""
    try:
        previous = signal.signal(signal.SIGINT, lambda signum, frame: None)
    except ValueError:
        previous = None
    try:
        yield
    finally:
        if previous is not None:
            signal.signal(signal.SIGINT, previous)


def _raise_stopped(stop, rows, dtype, output):
    finished = [r for r in rows if r is not None]
    partial = table(finished, dtype, output)
    what = "%d of %d cells finished" % (len(finished), len(rows))
    if isinstance(stop, KeyboardInterrupt):
        raise GridInterrupted("jetddp.grid interrupted: " + what + " (in .table)", partial) from stop
    raise GridFailed("jetddp.grid failed: %s: %s (%s, in .table)"
                     % (type(stop).__name__, stop, what), partial) from stop


def write_csv(table, path):
    """The table as `jetddp grid` writes its file (header and rows; no configuration line),
    replaced only when complete, and only where a regular file (or nothing) stands."""
    array = table.to_records(index=False) if hasattr(table, "to_records") else table
    lines = [_jetddp.grid_header]
    for row in array:
        lines.append(",".join(_field(name, row[name]) for name in COLUMNS))
    _jetddp.write_files([(os.fspath(path), ("\n".join(lines) + "\n").encode())])
    return path


def _field(name, value):
    if name == "converged":
        return "1" if value else "0"
    if isinstance(value, (float, np.floating)):
        return "%.17g" % value
    return str(value)
