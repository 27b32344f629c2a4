"""The problem a design is judged on: the robot, its task set (with their weights), the time grid
(h, N), the gait and the controller's settings, and the tasks' stacked references — built once
and checked once by `problem`, then handed whole to everything that runs a design: the rollout,
`evaluate`, the objective, the MuJoCo loop.

MJX's `Model` pattern: one registered pytree, the structure static (the robot, the tasks, the
numbers that shape the computation: a jit compiles once per structure) and the references
arrays. A robot with control parameters (sim/control.py) gets its references from the design
vector at run time (`Problem.reference`), so their derivatives are exact.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import jax
import numpy as np

from ..control.planner import GaitConfig, Reference
from ..control.wbc import WBCConfig
from ..designs.base import Robot
from ..errors import ConfigError
from . import control
from . import tasks as tk
from .rollout import check_horizon


@dataclass(frozen=True)
class Problem:
    robot: Robot  # static
    tasks: tuple[tk.Task, ...]  # static: at the robot's scale
    weights: tuple[float, ...]  # static: each task's weight in the weighted figures and the objective
    steps: int  # static: N, every task's horizon
    h: float  # static: control and integration step, s
    gait: GaitConfig  # static
    wbc: WBCConfig  # static
    nominal_speed: float  # static: the robot's NOMINAL TROT speed (the scale of a speed tolerance), m/s
    refs: Reference  # the tasks' references stacked on a leading axis (control parameters at their defaults)

    @property
    def names(self) -> tuple[str, ...]:
        return tk.names(self.tasks)

    def index(self, task) -> int:
        """The position of task `task` (a name or an index) in the set; a ConfigError lists the names."""
        if isinstance(task, int) and not isinstance(task, bool) and 0 <= task < len(self.tasks):
            return task
        if task in self.names:
            return self.names.index(task)
        raise ConfigError(f"no task {task!r} in the problem; its tasks: {', '.join(self.names)}")

    def reference(self, p=None) -> Reference:
        """The stacked references with the control parameters of design vector p (JAX functions of p)."""
        if p is None or not self.robot.control:
            return self.refs
        return control.apply(self.robot, p, self.refs, self.tasks, self.wbc)

    def subset(self, tasks) -> Problem:
        """The problem of some of its tasks (names or indices), with their weights: a worker's share of
        the tasks (optimize/split.py), one task for the MuJoCo loop."""
        idx = [self.index(t) for t in tasks]
        refs = jax.tree_util.tree_map(lambda a: a[np.asarray(idx)], self.refs)
        ts = tuple(self.tasks[i] for i in idx)
        return Problem(self.robot, ts, _weights(ts, [self.weights[i] for i in idx]), self.steps, self.h, self.gait,
                       self.wbc, self.nominal_speed, refs)

    def __reduce__(self):  # to a worker process: the robot by its key (designs.robot_key), the rest as it is
        from ..designs import robot_key

        refs = jax.tree_util.tree_map(np.asarray, self.refs)
        return _rebuild, (robot_key(self.robot), self.tasks, self.weights, self.steps, self.h, self.gait, self.wbc,
                          self.nominal_speed, refs)


def _rebuild(key, *rest):
    from ..designs import from_key

    return Problem(from_key(key), *rest)


jax.tree_util.register_dataclass(
    Problem, data_fields=["refs"],
    meta_fields=["robot", "tasks", "weights", "steps", "h", "gait", "wbc", "nominal_speed"])


def _weights(ts, weights) -> tuple[float, ...]:
    if weights is None:
        w = tuple(float(t.weight) for t in ts)
    else:
        if len(weights) != len(ts):
            raise ConfigError(f"{len(weights)} weights for {len(ts)} tasks ({', '.join(tk.names(ts))})")
        for t, v in zip(ts, weights):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                raise ConfigError(f"the weight of task {t.name} must be a finite number ≥ 0, got {v!r}")
        w = tuple(map(float, weights))
    if not sum(w) > 0:
        if len(ts) > 1:
            raise ConfigError(f"the weights of the tasks {', '.join(tk.names(ts))} are all 0: nothing to weigh "
                              f"the metrics by (give a task a weight > 0)")
        w = (1.0,)  # one task alone is its own weighted figure
    return w


def problem(robot: Robot, tasks=None, steps: int | None = None, weights=None, gait: GaitConfig | None = None,
            wbc: WBCConfig = WBCConfig()) -> Problem:
    """The Problem of `robot` on `tasks` (None: Table I; a task file's path; names or Tasks), at the
    robot's scale (sim/tasks.py), every input checked: steps None → the tasks' own horizon, weights
    None → the tasks' own, gait None → the robot's; every task runs on steps of h = tk.H (paper §V-A)."""
    if tasks is None or isinstance(tasks, os.PathLike) or (isinstance(tasks, str) and tasks.endswith(".toml")):
        tasks = tk.task_set(tasks)
    elif isinstance(tasks, (str, tk.Task)):
        tasks = (tasks,)
    ts = tk.tasks(tasks, robot)
    steps = tk.horizon(ts, steps)
    if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 1:
        raise ConfigError(f"steps must be a whole number ≥ 1, got {steps!r}")
    steps = int(steps)
    check_horizon(robot.topology, steps, len(ts))
    gait = tk.gait_for(robot) if gait is None else gait
    nominal = tk.task("nominal-trot", robot).speed
    return Problem(robot, ts, _weights(ts, weights), steps, tk.H, gait, wbc, float(nominal),
                   tk.reference(ts, robot, gait))
