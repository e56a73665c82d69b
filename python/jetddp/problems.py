"""Problems as Python objects: a problem entry (built in, or a user's C++ model exposed with
python/jetddp_python.hpp) with its settings as keyword arguments.

    p = jetddp.cartpole(loss="huber", beta=1e-3, lam=25, T=200)
    p.settings                       # {'loss': 'huber', 'beta': 0.001, 'lam': 25, 'T': 200}
    q = p.with_settings(lam=10)      # a copy with one setting changed

A setting is a flag of `jetddp solve` without its dashes, '-' as '_' (`max_iter` for
--max-iter, `reg_init`, `umin`), `lam` for --lambda (lambda is a Python keyword); lists give
one value per control; True is a switch (`clamp=True`); `solver_options` a dict of any
SolverOptions fields by name (`solver_options={"line_search_steps": 20}`, --solver-options).
Settings are checked when the problem is made: a bad one raises ValueError with the program's
message.
"""
import functools
import math
import numbers
import os

from . import _jetddp


def flag_of(name):
    """The program's flag of a keyword: 'max_iter' -> '--max-iter', 'lam' -> '--lambda'."""
    if name in ("lam", "lambda_"):
        return "--lambda"
    return "--" + name.replace("_", "-")


def _text(name, value):
    if isinstance(value, os.PathLike):
        value = os.fspath(value)
    if isinstance(value, bytes):
        raise ValueError("%s: expected a str, not bytes (%r)" % (name, value))
    if isinstance(value, dict):
        # solver_options={"armijo_fraction": 0.2, "settle_support": False}: NAME=VALUE pairs.
        # None: the field as it is (summary.json's null for an infinite max_time_s).
        return ",".join("%s=%s" % (key, int(v) if isinstance(v, bool) else _text(key, v))
                        for key, v in value.items() if v is not None)
    if isinstance(value, bool):
        raise ValueError("%s: a switch takes True or False, not a value" % name)
    if isinstance(value, numbers.Real):
        if not math.isfinite(float(value)):
            raise ValueError("%s must be finite, got %r" % (name, value))
        return repr(float(value)) if not isinstance(value, numbers.Integral) else str(int(value))
    if isinstance(value, str):
        # A C string ends at a NUL: "2\x000" would silently be 2.
        if "\0" in value:
            raise ValueError("%s: the value %r holds a NUL character" % (name, value))
        return value
    try:
        items = list(value)
    except TypeError:
        raise ValueError("%s: expected a number, a string or a list, got %r" % (name, value))
    return ",".join(_text(name, v) for v in items)


# Keywords of jetddp.solve that make it a whole search, not one solve (the flags of `jetddp
# solve` they are): not settings of a problem.
SEARCH_KEYWORDS = {
    "target_zeros": "the lambda search: jetddp.solve(problem, target_zeros=F)",
    "max_task_cost": "the lambda search: jetddp.solve(problem, max_task_cost=C)",
    "exact": "a setting of the lambda search: jetddp.solve(problem, target_zeros=F, exact=True)",
    "max_solves": "a setting of the lambda search: jetddp.solve(problem, target_zeros=F, "
                  "max_solves=N)",
    "ignore_task": "a setting of the lambda search: jetddp.solve(problem, target_zeros=F, "
                   "ignore_task=True)",
    "select_joints": "the control selection: jetddp.solve(problem, select_joints=True)",
    "select_controls": "the control selection: jetddp.solve(problem, select_controls=True)",
    "select_rounds": "a setting of the control selection: jetddp.solve(problem, "
                     "select_joints=True, select_rounds=N)",
    "select_groups": "a setting of the control selection: jetddp.solve(problem, "
                     "select_joints=True, select_groups=G)",
}
TARGET_KEYWORDS = ("target_zeros", "max_task_cost", "exact", "max_solves", "ignore_task")
SELECTION_KEYWORDS = ("select_joints", "select_controls", "select_rounds", "select_groups")


def flags_of(settings, search=False):
    """The program's flags for a dict of settings (None and False leave a flag out), each as
    one word: '--max-iter=500', '--clamp'. With `search`, the keywords of a lambda search or a
    control selection (SEARCH_KEYWORDS) are flags too."""
    flags = []
    for name, value in settings.items():
        if name in SEARCH_KEYWORDS and not search:
            raise ValueError("%s= is not a setting of a problem but %s"
                             % (name, SEARCH_KEYWORDS[name]))
        if value is None or value is False:
            continue
        # NAME=VALUE in one word: a value given to a switch (clamp=1.5) is then the program's
        # "flag --clamp takes no value", not a stray argument.
        flags.append(flag_of(name) if value is True else flag_of(name) + "=" + _text(name, value))
    return flags


class Problem:
    """One problem with its settings; made by a factory (jetddp.cartpole, ...), taken by
    jetddp.solve, jetddp.grid and pickled (for Dask) as (factory, settings)."""

    def __init__(self, handle, factory, settings):
        self._handle = handle
        self._factory = factory
        self.settings = dict(settings)
        _jetddp.check(handle, flags_of(self.settings))

    @property
    def name(self):
        return self._handle.name

    @property
    def description(self):
        return self._handle.description

    def with_settings(self, **changes):
        """A copy with some settings changed (None removes one)."""
        merged = dict(self.settings)
        merged.update(changes)
        return self._factory(**{k: v for k, v in merged.items() if v is not None})

    def __reduce__(self):
        return (_rebuild, (self._factory, self.settings))

    def __repr__(self):
        inner = ", ".join("%s=%r" % kv for kv in self.settings.items())
        return "jetddp.%s(%s)" % (self._factory.__name__, inner)


def _rebuild(factory, settings):
    return factory(**settings)


def problem_factory(handle, module, name):
    """The function `module.name(**settings) -> Problem` for a problem entry; picklable by
    reference (module and name), as Dask ships it to its workers."""

    def factory(**settings):
        return Problem(handle, factory, settings)

    factory.__module__ = module
    factory.__name__ = factory.__qualname__ = name
    factory.__doc__ = "%s: %s\n\nSettings (keyword arguments; flags of `jetddp solve`):\n%s" % (
        handle.name, handle.description, _jetddp.flag_help(handle))
    return factory


@functools.lru_cache(maxsize=None)
def builtin_handles():
    return {h.name: h for h in _jetddp.builtin_problems()}
