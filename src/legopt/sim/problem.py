"""The problem a design is judged on: the robot, its task set (with their weights), the time grid
(h, N), the gait and the controller's settings, and the tasks' stacked references — built once
and checked once by `problem`, then handed whole to everything that runs a design: the rollout,
`evaluate`, the objective, the MuJoCo loop.

MJX's `Model` pattern: one registered pytree, the structure static (the robot and the numbers
that shape the computation: a jit compiles once per structure) and the rest arrays: the
references, the weights, and which tasks each control parameter sets. The tasks themselves
(names, and the numbers the host's figures read) ride along outside the compile key, so one
compilation serves every task set of a size (as it did before the Problem, when the references
were an argument); no traced code reads them. A robot with control parameters (sim/control.py)
gets its references from the design vector at run time (`Problem.reference`), so their
derivatives are exact. `with_scenarios` adds the disturbed worlds each task also runs in
(sim/scenarios.py: their arrays, weights and how the objective takes them; the rollout's plant,
sim/plant.py); without them a Problem compiles and computes as before.
"""

from __future__ import annotations

import dataclasses
import math
import os
from dataclasses import dataclass

import jax
import numpy as np

from ..control.mpc import MPCConfig
from ..control.planner import GaitConfig, Reference
from ..control.wbc import WBCConfig
from ..designs.base import Robot
from ..errors import ConfigError
from . import control
from . import scenarios as sc
from . import tasks as tk
from .rollout import check_horizon


@dataclass(frozen=True)
class Robust:
    """How the objective takes a task's scenarios (static): their weighted mean, or a smooth worst case
    (a log-sum-exp of each metric at `temperature` × its weighted mean), plus `slip_weight` × the
    metric's scale × the scenarios' slip penalty (scenarios.slip_penalty: stance forces outside the
    ground's friction cone, a foot that pulls); max_latency sizes the plant's queue of past torques."""

    mode: str = "mean"
    temperature: float = 0.05
    max_latency: int = 1
    slip_weight: float = 0.0

    def __post_init__(self):
        if self.mode not in ROBUST:
            raise ConfigError(f"robust = {self.mode!r}: valid {', '.join(ROBUST)}")
        if isinstance(self.temperature, bool) or not (isinstance(self.temperature, (int, float))
                                                      and 0 < self.temperature <= 10):
            raise ConfigError(f"robust temperature = {self.temperature!r} must be a number in (0, 10]")
        if isinstance(self.slip_weight, bool) or not (isinstance(self.slip_weight, (int, float))
                                                      and 0 <= self.slip_weight < math.inf):
            raise ConfigError(f"slip weight = {self.slip_weight!r} must be a finite number ≥ 0")


ROBUST = ("mean", "worst")


@dataclass(frozen=True, eq=False)  # (arrays inside: compared by identity, like a Robot)
class Problem:
    robot: Robot  # static
    steps: int  # static: N, every task's horizon
    h: float  # static: control and integration step, s
    gait: GaitConfig  # static
    wbc: WBCConfig  # static
    refs: Reference  # array: the tasks' references stacked on a leading axis (control parameters at their defaults)
    weights: np.ndarray  # array (T,): each task's weight in the weighted figures and the objective
    control_masks: tuple  # arrays (T,) per control parameter of the robot: the tasks it sets
    tasks: tuple[tk.Task, ...]  # host: at the robot's scale (outside the compile key: traced code never reads it)
    nominal_speed: float  # host: the robot's NOMINAL TROT speed (the scale of a speed tolerance), m/s
    # Scenarios (sim/scenarios.py): each task rolls out in each of them, and the objective takes their
    # weighted mean or smooth worst case (`robust`). None: the nominal world alone, as before.
    disturbances: sc.Disturbance | None = None  # array (S, …)
    scenario_weights: np.ndarray | None = None  # array (S,), summing to 1
    robust: Robust = None  # static
    scenarios: tuple = ()  # host: the Scenarios
    mpc: MPCConfig | None = None  # static: the centroidal MPC's settings where a task asks for it (control/mpc.py)

    @property
    def n_scenarios(self) -> int:
        """S, from the arrays (traced code reads it; the Scenarios themselves are host data)."""
        return 0 if self.disturbances is None else int(np.shape(self.disturbances.friction)[0])

    @property
    def max_latency(self) -> int:
        """Rows of the plant's queue of past torques (static: the longest delay of the scenarios, ≥ 1)."""
        return self.robust.max_latency

    @property
    def nominal(self) -> Problem:
        """The same problem in the nominal world alone (no scenarios)."""
        return dataclasses.replace(self, disturbances=None, scenario_weights=None, robust=None, scenarios=())

    def with_scenarios(self, scenarios, weights=None, robust: str = "mean", temperature: float = 0.05,
                       slip_weight: float = 0.0) -> Problem:
        """This problem with each task rolled out in each of `scenarios` (Scenarios or names of the
        standard set; sim/scenarios.py), weighed by `weights` (None: equally), the objective taking their
        mean ("mean") or a smooth worst case ("worst": a log-sum-exp at `temperature` × the metric's
        mean), and penalising slips by `slip_weight` (Robust)."""
        scs = sc.scenarios(scenarios) if isinstance(scenarios, str) or any(isinstance(x, str) for x in scenarios) \
            else tuple(scenarios)
        if not scs:
            return self.nominal
        w = np.ones(len(scs)) if weights is None else np.asarray(weights, dtype=float)
        if w.shape != (len(scs),) or not np.isfinite(w).all() or (w < 0).any() or not w.sum() > 0:
            raise ConfigError(f"scenario weights {list(map(float, np.ravel(w)))} for {len(scs)} scenarios "
                              f"({', '.join(s.name for s in scs)}): need one finite weight ≥ 0 each, not all 0")
        rb = Robust(robust, float(temperature), max(1, max(s.latency for s in scs)), float(slip_weight))
        check_horizon(self.robot.topology, self.steps, len(self.tasks) * len(scs))
        return dataclasses.replace(self, disturbances=sc.disturbance(scs, self.h),
                                   scenario_weights=w / w.sum(), robust=rb, scenarios=scs)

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

    @property
    def moving(self):
        """(T,) bool: which tasks travel (a forward or lateral speed), as JAX reads it from the references."""
        return (self.refs.velocity != 0) | (self.refs.lateral != 0)

    @property
    def horizon_warning(self) -> str | None:
        """Why its N steps are too short for its stepping tasks (no foot ever lifts), else None."""
        return tk.horizon_problem(self.tasks, self.steps, self.gait, self.h, self.robot)

    def reference(self, p=None) -> Reference:
        """The stacked references with the control parameters of design vector p (JAX functions of p)."""
        if p is None or not self.robot.control:
            return self.refs
        return control.apply(self.robot, p, self.refs, self.control_masks, self.wbc)

    def subset(self, tasks) -> Problem:
        """The problem of some of its tasks (names or indices), with their weights: a worker's share of
        the tasks (optimize/split.py), one task for the MuJoCo loop."""
        idx = np.asarray([self.index(t) for t in tasks])
        ts = tuple(self.tasks[i] for i in idx)
        return dataclasses.replace(self, refs=jax.tree_util.tree_map(lambda a: a[idx], self.refs),
                                   weights=np.asarray(_weights(ts, [float(self.weights[i]) for i in idx])),
                                   control_masks=tuple(np.asarray(m)[idx] for m in self.control_masks), tasks=ts)

    def __reduce__(self):  # to a worker process: the robot by its key (designs.robot_key), the rest as it is
        from ..designs import robot_key

        arrays = jax.tree_util.tree_map(np.asarray, (self.refs, self.weights, self.control_masks))
        worlds = jax.tree_util.tree_map(np.asarray, (self.disturbances, self.scenario_weights))
        return _rebuild, (robot_key(self.robot), self.steps, self.h, self.gait, self.wbc, *arrays, self.tasks,
                          self.nominal_speed, *worlds, self.robust, self.scenarios, self.mpc)


def _rebuild(key, *rest):
    from ..designs import from_key

    return Problem(from_key(key), *rest)


class _Host:
    """The host-side fields of a Problem inside its pytree's static part, equal to any other: they
    are not part of a compilation's key (see the module doc)."""

    def __init__(self, tasks, nominal_speed, scenarios):
        self.tasks, self.nominal_speed, self.scenarios = tasks, nominal_speed, scenarios

    def __eq__(self, other):
        return isinstance(other, _Host)

    def __hash__(self):
        return 0


def _flatten(pb: Problem):
    return (pb.refs, pb.weights, pb.control_masks, pb.disturbances, pb.scenario_weights), \
        (pb.robot, pb.steps, pb.h, pb.gait, pb.wbc, pb.robust, pb.mpc, _Host(pb.tasks, pb.nominal_speed, pb.scenarios))


def _unflatten(static, arrays):
    robot, steps, h, gait, wbc, robust, mpc, host = static
    refs, weights, masks, worlds, sw = arrays
    return Problem(robot, steps, h, gait, wbc, refs, weights, masks, host.tasks, host.nominal_speed, worlds, sw,
                   robust, host.scenarios, mpc)


jax.tree_util.register_pytree_node(Problem, _flatten, _unflatten)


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


def _check_terrain_ahead(robot: Robot, ts) -> None:
    """Stairs and rough ground must begin ahead of the front feet (in the stance pose they stand under the
    hips): the planner takes the ground under every foot at the start for the flat before them."""
    if not any(t.stairs_rise or t.rough_height for t in ts):
        return
    front = float(tk.hips_x(robot).max())
    for t in ts:
        if t.stairs_rise and t.stairs_at <= front + 0.25 * t.stairs_run:
            raise ConfigError(f"task {t.name}: stairs_at = {t.stairs_at:g} m puts the first riser under or behind "
                              f"{robot.name}'s front feet (x = {front:.3f} m at the start): give it more than "
                              f"{front + 0.25 * t.stairs_run:.3f} m")
        if t.rough_height and t.rough_at <= front:
            raise ConfigError(f"task {t.name}: rough_at = {t.rough_at:g} m puts rough ground under or behind "
                              f"{robot.name}'s front feet (x = {front:.3f} m at the start): give it more than "
                              f"{front:.3f} m")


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
    _check_terrain_ahead(robot, ts)
    gait = tk.gait_for(robot) if gait is None else gait
    nominal = tk.task("nominal-trot", robot).speed
    # the MPC's settings where a task asks for it (other ones: dataclasses.replace); none: compiled without it
    mpc = MPCConfig() if any(t.planner == "mpc" for t in ts) else None
    return Problem(robot, steps, tk.H, gait, wbc, tk.reference(ts, robot, gait), np.asarray(_weights(ts, weights)),
                   control.masks(robot, ts), ts, float(nominal), mpc=mpc)
