"""`legopt optimize --config run.toml`: a run's configuration as a file a person writes.

    robot = "dog-v3"                   # a built-in robot, or a robot file (path relative to this file)
    metric = "pzr"
    init = "paper:V3-PZR"              # a preset, or a design file (relative to this file)
    fix = ["a2", "xi"]
    tasks = ["stand", "nominal-trot"]  # default: all of Table I; or a task file: tasks = "tasks/gaits.toml"
    control = ["stride_period"]        # control parameters optimized with the mechanics (sim/control.py)
    steps = 508
    out = "runs/V3-PZR"                # the run folder (relative to this file)

    [weights]                          # optional, per task (default: Table I's)
    stand = 0.3
    nominal-trot = 0.7

    [optimizer]                        # config.Options: max_iter, mode, ftol, gtol, maxcor, maxls, …
    max_iter = 40

    [barrier]                          # the closed-chain barrier of the objective (ObjectiveSpec)
    on = true
    threshold = 50.0

    scenarios = ["nominal", "latency-1"]  # every task in each (sim/scenarios.py): names of the standard set,
    robust = "worst"                      # and/or [[scenario]] tables (name, push, payload, …); L takes their
    robust_temperature = 0.05             # mean (default) or smooth worst case, and penalises
    slip_weight = 100.0                   # stance forces outside a scenario's friction cone
    [[scenario]]
    name = "shove"
    push = [1.0, 0.5, 90.0]            # time s, Δv m/s, direction deg

Every key is checked (an unknown one is named, with the valid ones); an option given on the
command line wins over the file. The run folder's config.json is the resolved configuration.
"""

from __future__ import annotations

import dataclasses
import math
import os
from pathlib import Path

from ..errors import ConfigError, DesignError
from ..files import read_toml
from ..sim import tasks as tk
from ..sim.control import with_control
from .config import Options, RunConfig
from .objective import ObjectiveSpec

TOP = {"robot": str, "metric": str, "init": str, "fix": list, "tasks": (list, str), "control": list, "steps": int,
       "out": str, "weights": dict, "optimizer": dict, "barrier": dict, "scenarios": list, "scenario": list,
       "robust": str, "robust_temperature": float, "slip_weight": float}
BARRIER = {"on": ("barrier", bool), "threshold": ("cond_threshold", float), "max": ("cond_max", float),
           "weight": ("barrier_weight", float), "delta": ("barrier_delta", float)}


def _typed(value, kind, where: str):
    if kind is float:
        ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    elif kind is int:
        ok = isinstance(value, int) and not isinstance(value, bool)
    else:
        ok = isinstance(value, kind)
    if not ok:
        names = {float: "a finite number", int: "a whole number", str: "a string", list: "a list", dict: "a table",
                 bool: "true or false"}
        name = " or ".join(names[k] for k in kind) if isinstance(kind, tuple) else names[kind]
        raise ConfigError(f"{where} must be {name}, got {value!r}")
    return value


def _unknown(table: dict, valid, where: str):
    bad = sorted(set(table) - set(valid))
    if bad:
        raise ConfigError(f"{where}: unknown key(s) {', '.join(bad)}; valid: {', '.join(sorted(valid))}")


def read_run_file(path) -> dict:
    """The run file at `path` as the optimize command's options (`parse`)."""
    path = Path(path)
    return parse(read_toml(path, "--config", ConfigError), path.parent, str(path))


def parse(data: dict, here: Path, where: str, keys=TOP) -> dict:
    """A run file's table as the optimize command's options (None: not given), paths resolved against
    the folder `here`; 'options' and 'barrier' as keyword arguments of Options / ObjectiveSpec."""
    _unknown(data, keys, where)
    for k, v in data.items():
        _typed(v, keys[k], f"{where}: {k}")

    def rel(v):  # a path relative to the run file; a built-in name or preset stays as it is
        return os.path.normpath(here / v) if (here / v).exists() or v.endswith((".toml", ".json")) else v

    out = {k: data.get(k) for k in ("metric", "steps")}
    out["robot"] = rel(data["robot"]) if "robot" in data else None
    out["init"] = rel(data["init"]) if "init" in data else None
    out["out"] = os.path.normpath(here / data["out"]) if "out" in data else None
    if isinstance(data.get("tasks"), str):  # a task file
        data = {**data, "tasks": [os.path.normpath(here / data["tasks"])]}
        out["task_file"] = True
    for key in ("fix", "tasks", "control"):
        if key in data:
            names = [_typed(x, str, f"{where}: {key} entry") for x in data[key]]
            if not names and key == "tasks":
                raise ConfigError(f"{where}: tasks is empty")
            out[key] = tuple(dict.fromkeys(names))
        else:
            out[key] = None
    if "steps" in data and data["steps"] < 1:
        raise ConfigError(f"{where}: steps must be ≥ 1, got {data['steps']}")
    if out.pop("task_file", False):
        out["tasks"] = out["tasks"][0]
    out["weights"] = ({k: _typed(v, float, f"{where}: weights.{k}") for k, v in data["weights"].items()}
                      if "weights" in data else None)
    fields = {f.name: f.type for f in dataclasses.fields(Options)}
    opt = data.get("optimizer", {})
    _unknown(opt, fields, f"{where}: [optimizer]")
    kinds = {"int": int, "float": float, "float | None": float, "str": str, "int | None": int, "bool": bool}
    out["options"] = {k: _typed(v, kinds[str(fields[k])], f"{where}: optimizer.{k}") for k, v in opt.items()}
    bar = data.get("barrier", {})
    _unknown(bar, BARRIER, f"{where}: [barrier]")
    out["barrier"] = {BARRIER[k][0]: _typed(v, BARRIER[k][1], f"{where}: barrier.{k}") for k, v in bar.items()}
    given = [_typed(x, str, f"{where}: scenarios entry") for x in data.get("scenarios", [])] \
        + [_typed(x, dict, f"{where}: [[scenario]]") for x in data.get("scenario", [])]
    out["scenarios"] = _scenarios(given, where) if given else None
    out["robust"] = data.get("robust")
    out["robust_temperature"] = data.get("robust_temperature")
    out["slip_weight"] = data.get("slip_weight")
    return out


def _scenarios(given, where):
    from ..sim.scenarios import read

    try:
        return read(given)
    except ConfigError as e:
        raise ConfigError(f"{where}: {e}") from None


def initial_design(robot, init):
    """init: a design file (JSON) or a preset name of the robot; None: the robot's defaults. (p0, its name)."""
    from ..designs import load_design

    if init is None:
        return robot.defaults(), None
    if Path(init).is_file():
        return load_design(robot, init).p, Path(init).stem
    if init in robot.presets:
        return robot.vector(robot.presets[init]), init
    raise DesignError(f"--init {init}: no such design file, and not a preset of {robot.name} "
                      f"(presets: {', '.join(robot.presets) or 'none'})")


def _weights(given: dict | None, tasks) -> tuple[float, ...] | None:
    if given is None:
        return None
    tasks = tk.names(tasks)
    missing, extra = [t for t in tasks if t not in given], sorted(set(given) - set(tasks))
    if missing or extra:
        raise ConfigError(f"[weights] must give one weight per task of the run ({', '.join(tasks)})"
                          + (f"; missing: {', '.join(missing)}" if missing else "")
                          + (f"; not among the run's tasks: {', '.join(extra)}" if extra else ""))
    return tuple(float(given[t]) for t in tasks)


def resolve(entries: dict) -> RunConfig:
    """The RunConfig of a run file's options (`parse`, merged with the command line's), every value
    checked; what is not given takes its default (the default robot, SMAV, Table I, 508 steps)."""
    from ..designs import DEFAULT_ROBOT, get_robot

    robot = get_robot(entries.get("robot") or DEFAULT_ROBOT)
    tasks = tk.task_set(entries.get("tasks"))
    robust = {k: entries[k] for k in ("robust", "robust_temperature", "slip_weight") if entries.get(k) is not None}
    spec = ObjectiveSpec(metric=entries.get("metric") or "smav", steps=tk.horizon(tasks, entries.get("steps")),
                         tasks=tasks, weights=_weights(entries.get("weights"), tasks), gait=tk.gait_for(robot),
                         scenarios=entries.get("scenarios") or (), **robust, **(entries.get("barrier") or {}))
    robot = with_control(robot, entries.get("control") or (), spec.tasks, spec.gait, spec.wbc)
    p0, init_name = initial_design(robot, entries.get("init"))
    options = Options(**(entries.get("options") or {}))
    return RunConfig(robot, p0, spec, tuple(entries.get("fix") or ()), options, init_name)
