"""`legopt optimize --config run.toml`: a run's configuration as a file a person writes.

    robot = "dog-v3"                   # a built-in robot, or a robot file (path relative to this file)
    metric = "pzr"
    init = "paper:V3-PZR"              # a preset, or a design file (relative to this file)
    fix = ["a2", "xi"]
    tasks = ["stand", "nominal-trot"]  # default: all of Table I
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

Every key is checked (an unknown one is named, with the valid ones); an option given on the
command line wins over the file. The run folder's config.json is the resolved configuration.
"""

from __future__ import annotations

import dataclasses
import math
import os
from pathlib import Path

from ..errors import ConfigError
from ..files import read_toml
from .config import Options

TOP = {"robot": str, "metric": str, "init": str, "fix": list, "tasks": list, "steps": int, "out": str,
       "weights": dict, "optimizer": dict, "barrier": dict}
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
        name = {float: "a finite number", int: "a whole number", str: "a string", list: "a list", dict: "a table",
                bool: "true or false"}[kind]
        raise ConfigError(f"{where} must be {name}, got {value!r}")
    return value


def _unknown(table: dict, valid, where: str):
    bad = sorted(set(table) - set(valid))
    if bad:
        raise ConfigError(f"{where}: unknown key(s) {', '.join(bad)}; valid: {', '.join(sorted(valid))}")


def read_run_file(path) -> dict:
    """The run file at `path` as the optimize command's options (None: not given), paths resolved
    against the file's folder; 'options' and 'barrier' as keyword arguments of Options / ObjectiveSpec."""
    path = Path(path)
    data = read_toml(path, "--config", ConfigError)
    where = str(path)
    _unknown(data, TOP, where)
    for k, v in data.items():
        _typed(v, TOP[k], f"{where}: {k}")
    here = path.parent

    def rel(v):  # a path relative to the run file; a built-in name or preset stays as it is
        return os.path.normpath(here / v) if (here / v).exists() or v.endswith((".toml", ".json")) else v

    out = {k: data.get(k) for k in ("metric", "steps")}
    out["robot"] = rel(data["robot"]) if "robot" in data else None
    out["init"] = rel(data["init"]) if "init" in data else None
    out["out"] = os.path.normpath(here / data["out"]) if "out" in data else None
    for key in ("fix", "tasks"):
        if key in data:
            names = [_typed(x, str, f"{where}: {key} entry") for x in data[key]]
            if not names and key == "tasks":
                raise ConfigError(f"{where}: tasks is empty")
            out[key] = tuple(dict.fromkeys(names))
        else:
            out[key] = None
    if "steps" in data and data["steps"] < 1:
        raise ConfigError(f"{where}: steps must be ≥ 1, got {data['steps']}")
    out["weights"] = ({k: _typed(v, float, f"{where}: weights.{k}") for k, v in data["weights"].items()}
                      if "weights" in data else None)
    fields = {f.name: f.type for f in dataclasses.fields(Options)}
    opt = data.get("optimizer", {})
    _unknown(opt, fields, f"{where}: [optimizer]")
    kinds = {"int": int, "float": float, "float | None": float, "str": str}
    out["options"] = {k: _typed(v, kinds[str(fields[k])], f"{where}: optimizer.{k}") for k, v in opt.items()}
    bar = data.get("barrier", {})
    _unknown(bar, BARRIER, f"{where}: [barrier]")
    out["barrier"] = {BARRIER[k][0]: _typed(v, BARRIER[k][1], f"{where}: barrier.{k}") for k, v in bar.items()}
    return out
