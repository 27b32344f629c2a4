"""Disturbances and model mismatch in MuJoCo: how a design fares when the world is not the one its
controller assumes (issue 32, the robustness check). The scenarios themselves are data shared with
our simulator (sim/scenarios.py); here MuJoCo's model takes them: `apply` changes the trunk, adds
the payload and sets the friction, `Push` pushes the base, and the loop delays the torques
(validate/loop.py). `summary` states the falls and the spread of the metrics over those that stand.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from ..model.tree import joint_positions, total_mass
from ..sim import terrain
from ..sim.scenarios import BY_NAME, PUSH_STEPS, PUSH_TIME, STANDARD, Scenario, scenarios  # noqa: F401  (the data)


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
