# Type stubs of the package jetddp, for editors and type checkers: the public API of
# python/jetddp/*.py (docstrings there). Settings are keyword arguments named after the
# program's flags (max_iter for --max-iter, lam for --lambda); their set depends on the problem.
import os
from typing import Any, Callable, Dict, Iterable, Iterator, List, Mapping, Optional, Sequence, Union

import numpy as np

__version__: str
max_grid_cells: int
max_axis_values: int

PathLike = Union[str, os.PathLike]
Table = Any  # a numpy structured array, or a pandas.DataFrame when pandas is installed
Setting = Union[float, int, str, bool, Sequence[float], Mapping[str, Any], PathLike, None]


class Problem:
    settings: Dict[str, Any]
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    def with_settings(self, **changes: Setting) -> "Problem": ...


ProblemFactory = Callable[..., Problem]


def cartpole(**settings: Setting) -> Problem: ...
def pendulum(**settings: Setting) -> Problem: ...
def double_integrator(**settings: Setting) -> Problem: ...
def satellite(**settings: Setting) -> Problem: ...
def valkyrie(**settings: Setting) -> Problem: ...
def quadrotor(**settings: Setting) -> Problem: ...
def problem_factory(handle: Any, module: str, name: str) -> ProblemFactory: ...
def flags_of(settings: Mapping[str, Setting], search: bool = ...) -> List[str]: ...
def data_file(relative: str) -> str: ...


class Result:
    summary: Dict[str, Any]
    X: np.ndarray
    U: np.ndarray
    K: Optional[np.ndarray]
    history: np.ndarray
    # Set by a lambda search (target_zeros= / max_task_cost=) or a control selection.
    search: Table
    selected: List[str]
    rounds: List[int]
    # Every field of summary.json is an attribute too:
    status: str
    converged: bool
    iterations: int
    cost: float
    task_cost: float
    control_cost: float
    stationarity: float
    gradient_norm: float
    final_state_error: float
    task_error: float
    task_tolerance: Optional[float]
    task_reached: Optional[bool]
    zero_controls: int
    exact_zero_controls: int
    num_controls: int
    bounds_violation: float
    constraints: List[str]
    constraint_violation: float
    constraint_tolerance: Optional[float]
    multiplier_norm: float
    outer_iterations: int
    solver_options: Dict[str, Any]
    version: str
    def __getattr__(self, name: str) -> Any: ...
    def save(self, directory: PathLike) -> str: ...


def solve(problem: Problem, solver: Optional[str] = ..., max_iter: Optional[int] = ...,
          init: Union[None, str, PathLike, np.ndarray, Result] = ...,
          callback: Optional[Callable[[Dict[str, Any]], Any]] = ...,
          *, target_zeros: Optional[float] = ..., max_task_cost: Optional[float] = ...,
          exact: bool = ..., max_solves: Optional[int] = ..., ignore_task: bool = ...,
          select_joints: bool = ...,
          select_controls: bool = ..., select_rounds: Optional[int] = ...,
          select_groups: Optional[str] = ..., **options: Setting) -> Result: ...


class SolverRun:
    summary: Dict[str, Any]
    history: np.ndarray
    def __getattr__(self, name: str) -> Any: ...


class Comparison:
    solvers: List[str]
    same_as: Dict[str, str]
    runs: Dict[str, SolverRun]
    table: Table
    @property
    def converged(self) -> bool: ...
    def __getitem__(self, solver: str) -> SolverRun: ...
    def __iter__(self) -> Iterator[SolverRun]: ...
    def __len__(self) -> int: ...
    def save(self, directory: PathLike) -> str: ...


def compare(problem: Problem, solvers: Union[str, Sequence[str]] = ...,
            output: Optional[str] = ..., **options: Setting) -> Comparison: ...


class ClosedLoop:
    summary: Dict[str, Any]
    goal_reached: bool
    trajectory: np.ndarray
    def __getattr__(self, name: str) -> Any: ...
    def save(self, directory: PathLike) -> str: ...


def mpc(problem: Problem, *, horizon: Optional[int] = ..., duration: Optional[float] = ...,
        iterations: Optional[int] = ..., max_time: Optional[float] = ...,
        mass_error: Optional[float] = ..., noise: Optional[float] = ..., seed: Optional[int] = ...,
        push: Union[None, float, Sequence[float]] = ..., push_time: Optional[float] = ...,
        regularization: Optional[str] = ..., **options: Setting) -> ClosedLoop: ...


def path(problem: Problem, lambdas: Union[float, Iterable[float]], upwards: bool = ...,
         both_directions: bool = ..., progress: bool = ..., output: Optional[str] = ...,
         **options: Setting) -> Table: ...


class GridInterrupted(KeyboardInterrupt):
    table: Table


class GridFailed(RuntimeError):
    table: Table


def grid(problem_factory: ProblemFactory, losses: Sequence[str], betas: Iterable[float],
         lambdas: Iterable[float], client: Any = ..., jobs: Optional[int] = ...,
         progress: bool = ..., output: Optional[str] = ..., **options: Setting) -> Table: ...
def write_csv(table: Table, path: PathLike) -> str: ...
def view(run: Union[Result, PathLike], path: Optional[PathLike] = ...,
         cell: Optional[int] = ...) -> str: ...
def plot(result: Union[Result, PathLike], output: PathLike = ...) -> str: ...
