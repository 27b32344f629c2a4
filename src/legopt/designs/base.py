"""Design parameters, robots and designs.

A `Robot` is a parametric model: a static `Topology`, named `Parameter`s with units and
bounds, a pure function ``build(p) -> Geometry`` whose arrays are JAX functions of the full
parameter vector p, its stance rule (nominal standing height, an analytic first guess of the
stance angles) and the hooks of robots with closed chains (guides, assembly modes). Everything
below designs/ sees a robot only through these fields. A `Design` is a robot plus concrete
parameter values and an optional fixed subset (the paper's "+" runs fix a2 = ξ = 0).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping

import numpy as np

from ..errors import DesignError
from ..model.tree import Geometry, Topology


@dataclass(frozen=True)
class Parameter:
    name: str
    default: float
    lower: float
    upper: float
    unit: str  # "m" or "rad"
    doc: str = ""


@dataclass(frozen=True, eq=False)  # robots are registry singletons: hashed by identity (jit caches key on them)
class Robot:
    name: str
    description: str
    topology: Topology
    parameters: tuple[Parameter, ...]
    build: Callable  # p (n_p,) -> Geometry, pure JAX
    initial_guess: Callable  # p (numpy) -> hinge angles (nj,) in the intended assembly mode; checks feasibility
    nominal_height: float  # base height of the stance pose (feet on the ground under the hips), m
    presets: Mapping[str, Mapping[str, float]] = field(default_factory=dict)  # named initial designs
    guides: Callable | None = None  # p (numpy) -> tuple[model.tree.Guide, ...]: redundant parallelogram links
    # (topology, body positions (nb, 3), site positions (ns, 3)) -> {loop name: branch sign}: which
    # assembly mode each closed chain is in, so the stance solve can refuse a silent switch
    assembly_modes: Callable | None = None
    # the robot's own task heights and speeds, {task: {"height": m, "speed": m/s}} (sim/tasks.py scales the rest)
    task_overrides: Mapping[str, Mapping[str, float]] = field(default_factory=dict)
    source: str | None = None  # the robot file it was read from (None: built in)
    urdf: Callable | None = None  # p -> the robot's URDF with the design's changes (robots read from a URDF)
    # names of the trailing parameters that are not geometry but the controller's (sim/control.py:
    # stride period, swing height, …); `build` and the other hooks never see them
    control: tuple[str, ...] = ()
    base: Robot | None = None  # the robot without them (with_parameters)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)

    def named(self, p) -> dict:
        """The entries of a full parameter vector by name (NumPy or JAX): builders bind by name, so
        reordering `parameters` cannot silently swap two lengths."""
        if len(p) != len(self.parameters):
            raise DesignError(f"robot {self.name} has {len(self.parameters)} parameters, got a vector of {len(p)}")
        return {n: p[i] for i, n in enumerate(self.names)}

    def defaults(self) -> np.ndarray:
        return np.array([p.default for p in self.parameters])

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return np.array([p.lower for p in self.parameters]), np.array([p.upper for p in self.parameters])

    def vector(self, values: Mapping[str, float] | None = None) -> np.ndarray:
        """Full parameter vector from named values (missing ones take the defaults), checked."""
        values = dict(values or {})
        unknown = sorted(set(values) - set(self.names))
        if unknown:
            raise DesignError(
                f"unknown parameter(s) {', '.join(unknown)} for robot {self.name}; valid: {', '.join(self.names)}"
            )
        for name, v in values.items():
            if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer)):
                raise DesignError(f"parameter {name} = {json.dumps(v) if _jsonable(v) else repr(v)} is not a number "
                                  f"(SI units: m or rad)")
        p = np.array([float(values.get(par.name, par.default)) for par in self.parameters])
        self.check_bounds(p)
        return p

    def check_bounds(self, p) -> None:
        for par, v in zip(self.parameters, np.asarray(p, dtype=float)):
            if not np.isfinite(v):
                raise DesignError(f"parameter {par.name} = {v} is not a finite number")
            if not par.lower <= v <= par.upper:
                raise DesignError(
                    f"parameter {par.name} = {v:g} {par.unit} is out of bounds [{par.lower:g}, {par.upper:g}] {par.unit}"
                )

    @property
    def mechanical(self) -> Robot:
        """The robot without its control parameters (itself where it has none)."""
        return self if self.base is None else self.base


_DERIVED: dict = {}


def with_parameters(robot: Robot, extra: tuple[Parameter, ...]) -> Robot:
    """`robot` with the non-geometric parameters `extra` appended to its vector (control parameters):
    its hooks see the geometric part only. One object per (robot, extra), so jit caches keyed on the
    robot compile once."""
    robot = robot.mechanical
    if not extra:
        return robot
    key = (id(robot), tuple(extra))
    if key not in _DERIVED:
        clash = sorted(set(robot.names) & {e.name for e in extra})
        if clash:
            raise DesignError(f"robot {robot.name} already has parameter(s) {', '.join(clash)}")
        n = len(robot.parameters)
        cut = lambda f: None if f is None else (lambda p, *a: f(p[:n], *a))
        _DERIVED[key] = (robot, Robot(
            robot.name, robot.description, robot.topology, robot.parameters + tuple(extra), cut(robot.build),
            cut(robot.initial_guess), robot.nominal_height, robot.presets, cut(robot.guides), robot.assembly_modes,
            robot.task_overrides, robot.source, cut(robot.urdf), tuple(e.name for e in extra), robot))
    return _DERIVED[key][1]


@dataclass(frozen=True)
class Design:
    robot: Robot
    p: np.ndarray  # full parameter vector, SI units
    fixed: frozenset[str] = frozenset()

    def __post_init__(self):
        unknown = sorted(set(self.fixed) - set(self.robot.names))
        if unknown:
            raise DesignError(f"cannot fix unknown parameter(s) {', '.join(unknown)}; valid: {', '.join(self.robot.names)}")

    @property
    def params(self) -> dict[str, float]:
        return {n: float(v) for n, v in zip(self.robot.names, self.p)}

    @property
    def free(self) -> tuple[str, ...]:
        return tuple(n for n in self.robot.names if n not in self.fixed)


def _jsonable(v) -> bool:
    try:
        json.dumps(v)
        return True
    except (TypeError, ValueError):
        return False


def read_design_file(path: str | Path) -> dict:
    """The checked content of a design file: ``{"robot": NAME (optional), "params": {name: value}}``."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except UnicodeDecodeError:
        raise DesignError(f"design file {path} is not UTF-8 text (expected JSON)") from None
    except (OSError, json.JSONDecodeError) as e:
        raise DesignError(f"cannot read design file {path}: {e}") from None
    if not isinstance(data, dict) or not isinstance(data.get("params", {}), dict):
        raise DesignError(f"design file {path}: expected a JSON object {{\"robot\": ..., \"params\": {{name: value}}}}")
    unknown_keys = sorted(set(data) - {"robot", "params"})
    if unknown_keys:
        raise DesignError(f"design file {path}: unknown key(s) {', '.join(unknown_keys)}; valid: robot, params")
    if "robot" in data and not isinstance(data["robot"], str):
        raise DesignError(f"design file {path}: \"robot\" must be a robot's name, got {json.dumps(data['robot'])}")
    return data


def load_design(robot: Robot, path: str | Path | None = None, fixed=()) -> Design:
    """Design from a JSON file ``{"robot": ..., "params": {...}}`` (missing parameters: defaults)."""
    values: dict = {}
    if path is not None:
        data = read_design_file(path)
        if data.get("robot", robot.name) != robot.name:
            raise DesignError(f"design file {path} is for robot {data['robot']!r}, not {robot.name!r}")
        values = data.get("params", {})
        try:
            return Design(robot, robot.vector(values), frozenset(fixed))
        except DesignError as e:
            raise DesignError(f"design file {path}: {e}") from None
    return Design(robot, robot.vector(values), frozenset(fixed))
