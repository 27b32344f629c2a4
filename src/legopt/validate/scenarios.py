"""Disturbances and model mismatch in MuJoCo: how a design fares when the world is not the one its
controller assumes (issue 32, the robustness check).

A Scenario changes MuJoCo's world and never the controller, which keeps the nominal model, the
friction coefficient 0.7 and no delay:

    push       an impulse on the base, the robot's mass × Δv (m/s), spread over PUSH_STEPS control
               steps from time t, in the ground's plane at `direction` degrees from the heading
               (90: to the left);
    payload    a point mass, a fraction of the robot's mass, welded to the base at (x, y), fractions
               of the hips' half length and half width from the base's origin (front and left > 0);
    friction   the feet's and the ground's friction coefficient;
    base_mass  the trunk's mass and rotational inertia × this (a model error of the trunk);
    latency    control steps between the state a torque is computed from and its application.

`STANDARD` is the set `legopt validate --scenarios` runs (twenty, from the nominal world to a loaded,
slippery, delayed one); `run_scenarios` runs a design through some of them and `summary` states the
falls and the spread of the metrics over those that stand.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from ..errors import ConfigError
from ..model.tree import joint_positions, total_mass
from ..sim import terrain

PUSH_STEPS = 12  # control steps a push lasts (0.0996 s at h = 8.3 ms)
PUSH_TIME = 2.0  # s: after the ramps, in the steady gait


@dataclass(frozen=True)
class Scenario:
    name: str
    push: tuple[float, float, float] | None = None  # (time s, Δv m/s, direction deg)
    payload: tuple[float, float, float] | None = None  # (fraction of the robot's mass, x, y fractions)
    friction: float | None = None
    base_mass: float = 1.0
    latency: int = 0

    def __post_init__(self):
        where = f"scenario {self.name}"
        if self.friction is not None and not 0.0 < self.friction <= 2.0:
            raise ConfigError(f"{where}: friction = {self.friction:g} must lie in (0, 2]")
        if not 0.0 < self.base_mass <= 10.0:
            raise ConfigError(f"{where}: base_mass = {self.base_mass:g} must lie in (0, 10]")
        if isinstance(self.latency, bool) or not isinstance(self.latency, int) or not 0 <= self.latency <= 10:
            raise ConfigError(f"{where}: latency = {self.latency!r} must be a whole number of steps in 0…10")
        if self.payload is not None and not 0.0 < self.payload[0] <= 1.0:
            raise ConfigError(f"{where}: payload = {self.payload[0]:g} of the robot's mass must lie in (0, 1]")


def _s(name, **kw):
    return Scenario(name, **kw)


STANDARD = (
    _s("nominal"),
    _s("push-forward-0.3", push=(PUSH_TIME, 0.3, 0.0)),
    _s("push-back-0.3", push=(PUSH_TIME, 0.3, 180.0)),
    _s("push-left-0.3", push=(PUSH_TIME, 0.3, 90.0)),
    _s("push-right-0.3", push=(PUSH_TIME, 0.3, -90.0)),
    _s("push-left-0.6", push=(PUSH_TIME, 0.6, 90.0)),
    _s("push-right-0.6", push=(PUSH_TIME, 0.6, -90.0)),
    _s("payload-10", payload=(0.1, 0.0, 0.0)),
    _s("payload-20", payload=(0.2, 0.0, 0.0)),
    _s("payload-10-front", payload=(0.1, 0.5, 0.0)),
    _s("payload-10-back", payload=(0.1, -0.5, 0.0)),
    _s("payload-10-left", payload=(0.1, 0.0, 0.5)),
    _s("friction-0.5", friction=0.5),
    _s("friction-0.4", friction=0.4),
    _s("friction-0.3", friction=0.3),
    _s("base-mass-0.8", base_mass=0.8),
    _s("base-mass-1.2", base_mass=1.2),
    _s("latency-1", latency=1),
    _s("latency-2", latency=2),
    _s("loaded-slippery-late", payload=(0.1, 0.0, 0.0), friction=0.5, latency=1),
)
BY_NAME = {s.name: s for s in STANDARD}


def scenarios(names) -> tuple[Scenario, ...]:
    """Scenarios of STANDARD by name ("standard" or None: all of them), checked."""
    if names is None or names == "standard" or names == ["standard"]:
        return STANDARD
    names = names.split(",") if isinstance(names, str) else list(names)
    bad = [n for n in names if n not in BY_NAME]
    if bad:
        raise ConfigError(f"unknown scenario(s) {', '.join(bad)}; valid: standard, {', '.join(BY_NAME)}")
    return tuple(BY_NAME[n] for n in dict.fromkeys(names))


def base_body(m) -> int:
    """The free joint's body: the trunk."""
    free = [j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
    return int(m.jnt_bodyid[free[0]])


def _inertia_tensor(m, b):
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, m.body_iquat[b])
    R = R.reshape(3, 3)
    return R @ np.diag(m.body_inertia[b]) @ R.T


def _set_inertia(m, b, mass, com, I):
    w, V = np.linalg.eigh(I)
    if np.linalg.det(V) < 0:
        V[:, 0] = -V[:, 0]
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, V.reshape(-1))
    m.body_mass[b], m.body_ipos[b], m.body_inertia[b], m.body_iquat[b] = mass, com, w, q


def apply(m, d, sc: Scenario, robot, p) -> None:
    """Change MuJoCo's model `m` as scenario `sc` says (the trunk's mass, a payload, the friction), then
    recompute its derived constants (mj_setConst)."""
    if sc.friction is None and sc.payload is None and sc.base_mass == 1.0:
        return
    b = base_body(m)
    if sc.base_mass != 1.0:
        m.body_mass[b] *= sc.base_mass
        m.body_inertia[b] *= sc.base_mass
    if sc.payload is not None:
        geom = robot.build(np.asarray(p, dtype=float))
        hips = np.asarray(joint_positions(geom))[np.array(robot.topology.hip_bodies)]
        half = np.abs(hips[:, :2]).max(axis=0)
        mp = sc.payload[0] * float(total_mass(geom))
        r = np.array([sc.payload[1] * half[0], sc.payload[2] * half[1], 0.0])
        m0, c0, I0 = float(m.body_mass[b]), m.body_ipos[b].copy(), _inertia_tensor(m, b)
        M = m0 + mp
        c = (m0 * c0 + mp * r) / M
        shift = lambda mass, x: mass * (x @ x * np.eye(3) - np.outer(x, x))  # noqa: E731  (parallel axes)
        _set_inertia(m, b, M, c, I0 + shift(m0, c0 - c) + shift(mp, r - c))
    if sc.friction is not None:
        m.geom_friction[m.geom_contype + m.geom_conaffinity > 0, 0] = sc.friction
    mujoco.mj_setConst(m, d)


class Push:
    """The perturbation of `validate.loop.validate` that pushes the base (set before each control step)."""

    def __init__(self, sc: Scenario, mass: float, h: float, slope: float = 0.0, cross_slope: float = 0.0):
        t0, dv, direction = sc.push
        a = math.radians(direction)
        self.t0, self.t1 = t0 - 1e-9, t0 + (PUSH_STEPS - 0.5) * h  # PUSH_STEPS control steps exactly
        self.force = terrain.rotation(slope, cross_slope) @ np.array([math.cos(a), math.sin(a), 0.0]) \
            * mass * dv / (PUSH_STEPS * h)
        self.body = None

    def __call__(self, m, d, t):
        if self.body is None:
            self.body = base_body(m)
        d.xfrc_applied[self.body, :3] = self.force if self.t0 <= t < self.t1 else 0.0


def summary(results: dict) -> dict:
    """Falls and the metrics' spread over the scenarios that stood, relative to the nominal world's
    (results: scenario name → ValidationResult.to_dict())."""
    fell = [n for n, r in results.items() if r["fell"]]
    out = {"scenarios": len(results), "falls": len(fell), "fell": fell}
    nominal = results.get("nominal")
    for k in ("smav", "pq", "pzr"):
        vals = [r["metrics"][k] for n, r in results.items() if not r["fell"] and r["metrics"].get(k) is not None]
        if not vals:
            continue
        out[k] = {"min": min(vals), "max": max(vals)}
        ref = None if nominal is None or nominal["fell"] else nominal["metrics"].get(k)
        if ref:
            out[k]["spread"] = (max(vals) - min(vals)) / abs(ref)  # of the nominal world's value
    return out
