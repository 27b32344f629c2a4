"""Design parameters, robots and designs.

A `Robot` is a parametric model: a static `Topology`, named `Parameter`s with units and
bounds, and a pure function ``build(p) -> Geometry`` whose arrays are JAX functions of
the full parameter vector p. A `Design` is a robot plus concrete parameter values and
an optional fixed subset (the paper's "+" runs fix a2 = ξ = 0).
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


@dataclass(frozen=True)
class Guide:
    """A redundant link that carries an exact parallelogram through its change point.

    When all four pivots of a parallelogram line up (the change point), its two assembly
    branches meet and the linkage as drawn can continue as an anti-parallelogram: an
    uncontrolled degree of freedom. Builders add a redundant parallel link that holds only on
    the parallelogram branch; kinematically it is the linear joint relation
    Σ coef_j·q_j = const (const taken at the standing pose). Our simulator keeps the branch
    by construction (loop projection from the previous state), so the guide is what the
    exported MJCF needs to be the same mechanism.
    """

    name: str
    joints: tuple[tuple[str, float], ...]  # (hinge name, coefficient)


@dataclass(frozen=True, eq=False)  # robots are registry singletons: hashed by identity (jit caches key on them)
class Robot:
    name: str
    description: str
    topology: Topology
    parameters: tuple[Parameter, ...]
    build: Callable  # p (n_p,) -> Geometry, pure JAX
    initial_guess: Callable  # p (numpy) -> hinge angles (nj,) in the intended assembly mode; checks feasibility
    presets: Mapping[str, Mapping[str, float]] = field(default_factory=dict)  # named initial designs
    guides: Callable | None = None  # p (numpy) -> tuple[Guide, ...]: redundant parallelogram links (see Guide)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)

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

    def geometry(self, p) -> Geometry:
        return self.build(p)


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

    def to_json(self) -> dict:
        return {"robot": self.robot.name, "params": self.params}


def load_design(robot: Robot, path: str | Path | None = None, fixed=()) -> Design:
    """Design from a JSON file ``{"robot": ..., "params": {...}}`` (missing parameters: defaults)."""
    values: dict = {}
    if path is not None:
        try:
            data = json.loads(Path(path).read_text())
        except (OSError, json.JSONDecodeError) as e:
            raise DesignError(f"cannot read design file {path}: {e}") from None
        if not isinstance(data, dict) or not isinstance(data.get("params", {}), dict):
            raise DesignError(f"design file {path}: expected {{'robot': ..., 'params': {{name: value}}}}")
        unknown_keys = sorted(set(data) - {"robot", "params"})
        if unknown_keys:
            raise DesignError(f"design file {path}: unknown key(s) {', '.join(unknown_keys)}; valid: robot, params")
        if data.get("robot", robot.name) != robot.name:
            raise DesignError(f"design file {path} is for robot {data['robot']!r}, not {robot.name!r}")
        values = data.get("params", {})
    return Design(robot, robot.vector(values), frozenset(fixed))
