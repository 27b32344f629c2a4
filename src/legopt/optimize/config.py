"""A run's configuration: everything an optimization needs, as the JSON of its config.json.

`run_config` writes it, `load_config` reads it back with every key checked (and migrates the
keys of folders written by earlier versions, refusing where they meant something else).
"""

from __future__ import annotations

import dataclasses
import math
import os
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from .. import __version__
from ..control.planner import GaitConfig
from ..control.wbc import WBCConfig
from ..designs import get_robot
from ..designs.base import Robot
from ..errors import ConfigError, LegoptError
from ..sim.control import with_control
from ..sim.tasks import H
from .objective import MODES, ObjectiveSpec
from .store import RunError


METHODS = ("lbfgs", "cma", "cma+lbfgs")  # Options.method


@dataclass(frozen=True)
class Options:
    max_iter: int = 40
    ftol: float = 1e-6  # relative reduction of L per iteration
    gtol: float = 1e-5  # projected gradient of L/|L0| per whole parameter range
    maxcor: int = 10  # L-BFGS memory pairs
    maxls: int = 20  # evaluations per line search
    max_restarts: int = 3  # restarts from a better point a line search discarded (lbfgs.py)
    # where the line search goes after a refused trial point, as a fraction of its step (journal.py);
    # None: the value f(z0) + 1 and a zero gradient, as in run folders written before this option
    refused_step: float | None = 0.2
    # a rollout the controller did not carry out is a refused point: a closed chain open by more than
    # max_loop_gap (m; the chains stay closed to ~1e-8 m otherwise), a stance foot more than
    # max_stance_error (m) off the ground. Measured: a design whose upper five-bar passes its dead
    # point at the end of a power-trot stance opened it by 2 cm and lifted the foot 13 mm, while its
    # QP still converged. None: not checked (run folders written before these options).
    max_loop_gap: float | None = 1e-4
    max_stance_error: float | None = 1e-4
    mode: str = "reverse"  # gradient mode (the adjoint: one backward sweep for any n_p)
    # worker processes that share one evaluation's tasks (reverse mode; optimize/split.py): the
    # value and gradient of one design on both cores. 1: in this process
    task_workers: int = 1
    # "lbfgs": L-BFGS-B on the exact gradient from the initial design; "cma": CMA-ES alone (the `cma`
    # package, each generation one batched rollout of its designs, values only); "cma+lbfgs": CMA-ES,
    # then L-BFGS-B from its best design (optimize/cmaes.py). CMA-ES samples the range-scaled box with
    # step sigma (1 = a parameter's whole range), `population` designs a generation (None: 4 + 3 ln n),
    # for `generations` generations, from `seed` (so a resumed run retraces it).
    method: str = "lbfgs"
    # refuse every trial point that falls in MuJoCo on a task where the initial design stands there
    # (optimize/guard.py: the validation loop in the nominal world, one run per task and point)
    refuse_falls: bool = False
    generations: int = 20
    population: int | None = None
    sigma: float = 0.1
    seed: int = 1

    def __post_init__(self):
        if self.mode not in MODES:
            raise ConfigError(f"unknown gradient mode {self.mode!r}; valid: {', '.join(MODES)}")
        if self.method not in METHODS:
            raise ConfigError(f"unknown method {self.method!r}; valid: {', '.join(METHODS)}")
        if not (isinstance(self.sigma, (int, float)) and 0.0 < self.sigma <= 1.0):
            raise ConfigError(f"sigma must lie in (0, 1] (a fraction of each parameter's range), got {self.sigma!r}")
        if self.population is not None and (isinstance(self.population, bool) or not isinstance(self.population, int)
                                            or self.population < 2):
            raise ConfigError(f"population must be a whole number ≥ 2, got {self.population!r}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ConfigError(f"seed must be a whole number ≥ 0, got {self.seed!r}")
        for name in ("max_iter", "maxcor", "maxls", "max_restarts", "task_workers", "generations"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < (0 if name == "max_restarts" else 1):
                raise ConfigError(f"{name} must be a whole number ≥ {0 if name == 'max_restarts' else 1}, got {v!r}")
        for name in ("ftol", "gtol"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                raise ConfigError(f"{name} must be a finite number ≥ 0, got {v!r}")
        if not isinstance(self.refuse_falls, bool):
            raise ConfigError(f"refuse_falls must be true or false, got {self.refuse_falls!r}")
        if self.refused_step is not None and not 0.0 < self.refused_step < 0.5:
            # θ ≥ 0.5 would give a refused point a value ≤ f_k, which the Armijo test could accept
            raise ConfigError(f"refused_step must lie in (0, 0.5), got {self.refused_step}")


@dataclass(frozen=True)
class RunConfig:
    robot: Robot
    p0: np.ndarray  # initial design, full parameter vector
    spec: ObjectiveSpec
    fixed: tuple[str, ...] = ()
    options: Options = Options()
    init_name: str | None = None  # the preset or design file it started from

    @cached_property
    def problem(self):
        """The Problem the spec poses for the robot (sim/problem.py)."""
        return self.spec.problem(self.robot)


def run_config(run: RunConfig, folder=None) -> dict:
    """The JSON of a run's config.json (in `folder`: a robot file is named relative to it, so that the
    run folder and the robot file can move together, e.g. into a clone)."""
    spec_d = dataclasses.asdict(run.spec)
    robot = {"robot": run.robot.name}
    if run.robot.source is not None:
        robot["robot_file"] = os.path.relpath(run.robot.source, folder if folder is not None else os.getcwd())
    return {
        "legopt_version": __version__,
        **robot,
        "init": {"name": run.init_name, "params": {n: float(v) for n, v in zip(run.robot.names, run.p0)}},
        "fixed": sorted(run.fixed),
        **({"control": list(run.robot.control)} if run.robot.control else {}),
        "spec": {k: (list(v) if isinstance(v, tuple) else v) for k, v in spec_d.items()},
        "options": dataclasses.asdict(run.options),
    }


def _from_dict(cls, d, where: str):
    if not isinstance(d, dict):
        raise RunError(f"{where}: expected an object, got {type(d).__name__}")
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(d) - names)
    if unknown:
        raise RunError(f"{where}: unknown key(s) {', '.join(unknown)}; valid: {', '.join(sorted(names))}")
    try:
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in d.items()})
    except (LegoptError, TypeError) as e:
        raise RunError(f"{where}: {e}") from None


def _legacy_wbc(wbc: dict, robot: Robot, where: str) -> dict:
    """Keys of spec.wbc that earlier versions wrote and that are now derived: accepted only where
    they equal what those versions used by default (the Baumgarte gains from h, the torque bound
    from the robot; the stance gains 1600 / 80, replaced by the discrete-time law of WBCConfig —
    such a run's figures move with it: docs/results.md)."""
    wbc = dict(wbc)
    derived = {"loop_alpha": 0.5 / H, "loop_beta": 1.0 / H, "stance_kp": 1600.0, "stance_kd": 80.0}
    for key, value in derived.items():
        if key in wbc:
            v = wbc.pop(key)
            if not isinstance(v, (int, float)) or abs(v - value) > 1e-12 * value:
                raise RunError(f"{where}: spec.wbc.{key} = {v!r} differs from the value {value:.12g} of the "
                               f"versions that wrote it; this version derives the gain from the step h = {H} s")
    if "tau_max" in wbc:
        v = wbc.pop("tau_max")
        if any(v != t for t in robot.topology.torque_limits):
            raise RunError(f"{where}: spec.wbc.tau_max = {v!r} differs from {robot.name}'s torque limits "
                           f"{sorted(set(robot.topology.torque_limits))} N m (now the robot's data)")
    return wbc


def load_config(cfg: dict, where: str = "config.json") -> RunConfig:
    """The RunConfig of a config.json's content, every key checked."""
    if not isinstance(cfg, dict):
        raise RunError(f"{where}: expected a JSON object")
    known = {"format", "legopt_version", "robot", "robot_file", "init", "fixed", "control", "spec", "options"}
    unknown = sorted(set(cfg) - known)
    if unknown:
        raise RunError(f"{where}: unknown key(s) {', '.join(unknown)}; valid: {', '.join(sorted(known))}")
    missing = [k for k in ("robot", "init", "spec") if k not in cfg]
    if missing:
        raise RunError(f"{where}: missing key(s) {', '.join(missing)}")
    try:
        if "robot_file" in cfg:
            robot = get_robot(str(Path(where).parent / cfg["robot_file"]))
            if robot.name != cfg["robot"]:
                raise RunError(f"{where}: its robot file {cfg['robot_file']} now describes {robot.name!r}, "
                               f"not {cfg['robot']!r}")
        else:
            robot = get_robot(cfg["robot"])
    except LegoptError as e:
        raise RunError(f"{where}: {e}") from None
    spec_d = dict(cfg["spec"]) if isinstance(cfg["spec"], dict) else {}
    wbc = _from_dict(WBCConfig, _legacy_wbc(spec_d.pop("wbc", {}), robot, where), f"{where}: spec.wbc")
    gait = spec_d.pop("gait", {})
    gait = None if gait is None else _from_dict(GaitConfig, gait, f"{where}: spec.gait")
    spec = _from_dict(ObjectiveSpec, {**spec_d, "wbc": wbc, "gait": gait}, f"{where}: spec")
    try:
        robot = with_control(robot, tuple(cfg.get("control", ())), spec.tasks, spec.gait, spec.wbc)
        init = cfg["init"] if isinstance(cfg["init"], dict) else {}
        p0 = robot.vector(init.get("params", {}))
    except LegoptError as e:
        raise RunError(f"{where}: {e}") from None
    options_d = dict(cfg.get("options", {}))
    for key in ("refused_step", "max_loop_gap", "max_stance_error"):  # folders written before these options existed
        options_d.setdefault(key, None)
    options = _from_dict(Options, options_d, f"{where}: options")
    fixed = tuple(cfg.get("fixed", ()))
    unknown_fixed = sorted(set(fixed) - set(robot.names))
    if unknown_fixed:
        raise RunError(f"{where}: fixed: unknown parameter(s) {', '.join(unknown_fixed)}; valid: {', '.join(robot.names)}")
    return RunConfig(robot, p0, spec, fixed, options, init.get("name"))
