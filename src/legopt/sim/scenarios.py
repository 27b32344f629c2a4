"""Disturbances and model mismatch as data: the scenarios a design is run in, by both engines.

A Scenario changes the world and never the controller, which keeps the nominal model, the
friction coefficient it assumes (WBCConfig.mu) and no delay:

    push       an impulse on the base, the robot's mass × Δv (m/s), spread over PUSH_STEPS control
               steps from time t, in the ground's plane at `direction` degrees from the heading
               (90: to the left), at the trunk's centre of mass;
    payload    a point mass, a fraction of the robot's mass, fixed to the base at (x, y), fractions
               of the hips' half length and half width from the base's origin (front and left > 0);
    friction   the feet's and the ground's friction coefficient;
    base_mass  the trunk's mass and rotational inertia × this (a model error of the trunk);
    latency    control steps between the state a torque is computed from and its application
               (until then the first torque).

MuJoCo applies them to its model (validate/scenarios.py); our simulator to its plant
(sim/plant.py: the same dynamics with the trunk changed, the push as a force and the torques
delayed, contacts rigid), where `Disturbance` holds a batch of scenarios as arrays, so that a
task's scenarios roll out as one vmapped batch and their derivatives are exact. Rigid contacts do
not slip: there a friction coefficient is a bound the feet's forces are checked against
(`friction_demand`), not a cause of slipping. (Nor is the nominal world's: the WBC bounds the forces by a pyramid,
|f_x|, |f_y| ≤ μ f_n, whose corners need √2 μ of a Coulomb ground; optima use them, measured.)

`STANDARD` is the set `legopt validate --scenarios` runs (twenty, from the nominal world to a
loaded, slippery, delayed one).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import jax.numpy as jnp
import numpy as np

from ..control import planner as pl
from ..errors import ConfigError
from ..model.mjcf import FRICTION
from ..model.tree import Geometry, joint_positions, total_mass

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
        if not isinstance(self.name, str) or not self.name:
            raise ConfigError(f"a scenario's name must be a non-empty string, got {self.name!r}")
        where = f"scenario {self.name}"

        def number(key, v):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ConfigError(f"{where}: {key} = {v!r} is not a finite number")

        for key in ("push", "payload"):
            v = getattr(self, key)
            if v is not None:
                if not isinstance(v, (tuple, list)) or len(v) != 3:
                    raise ConfigError(f"{where}: {key} must be three numbers "
                                      + ("(time s, Δv m/s, direction deg)" if key == "push" else
                                         "(fraction of the robot's mass, x and y fractions)") + f", got {v!r}")
                for x in v:
                    number(key, x)
                object.__setattr__(self, key, tuple(float(x) for x in v))
        if self.friction is not None:
            number("friction", self.friction)
        number("base_mass", self.base_mass)
        if self.friction is not None and not 0.0 < self.friction <= 2.0:
            raise ConfigError(f"{where}: friction = {self.friction:g} must lie in (0, 2]")
        if not 0.0 < self.base_mass <= 10.0:
            raise ConfigError(f"{where}: base_mass = {self.base_mass:g} must lie in (0, 10]")
        if isinstance(self.latency, bool) or not isinstance(self.latency, int) or not 0 <= self.latency <= 10:
            raise ConfigError(f"{where}: latency = {self.latency!r} must be a whole number of steps in 0…10")
        if self.payload is not None and not 0.0 < self.payload[0] <= 1.0:
            raise ConfigError(f"{where}: payload = {self.payload[0]:g} of the robot's mass must lie in (0, 1]")
        if self.push is not None and not (0.0 <= self.push[0] and 0.0 < self.push[1] <= 10.0):
            raise ConfigError(f"{where}: push = {self.push}: its time must be ≥ 0 s and its Δv in (0, 10] m/s")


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


def read(given) -> tuple[Scenario, ...]:
    """Scenarios from names of STANDARD ("standard": all), Scenarios, or their dicts (a run's config.json)."""
    if not given:
        return ()
    if isinstance(given, str):
        return scenarios(given)
    out = []
    for g in given:
        if isinstance(g, Scenario):
            out.append(g)
        elif isinstance(g, str):
            out.extend(scenarios(g))
        elif isinstance(g, dict):
            known = {"name", "push", "payload", "friction", "base_mass", "latency"}
            bad = sorted(set(g) - known)
            if bad or "name" not in g:
                raise ConfigError(f"scenario {g.get('name', '?')!r}: unknown key(s) {', '.join(bad)}" if bad
                                  else f"a scenario needs a name: {g}")
            out.append(Scenario(**{k: tuple(v) if isinstance(v, list) else v for k, v in g.items()}))
        else:
            raise ConfigError(f"a scenario is a name of the standard set or a table, got {g!r}")
    names = [s.name for s in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ConfigError(f"scenario(s) {', '.join(dup)} given twice")
    return tuple(out)


def scenarios(names) -> tuple[Scenario, ...]:
    """Scenarios of STANDARD by name ("standard" or None: all of them), checked."""
    if names is None or names == "standard" or names == ["standard"]:
        return STANDARD
    names = names.split(",") if isinstance(names, str) else list(names)
    bad = [n for n in names if n not in BY_NAME]
    if bad:
        raise ConfigError(f"unknown scenario(s) {', '.join(bad)}; valid: standard, {', '.join(BY_NAME)}")
    return tuple(BY_NAME[n] for n in dict.fromkeys(names))


class Disturbance(NamedTuple):
    """Scenarios as arrays for our plant (sim/plant.py), one row each (leading axis S, vmapped)."""

    push_step: jnp.ndarray  # (S,) int: the first control step of the push (a huge number: none)
    push_dv: jnp.ndarray  # (S, 3) the push's Δv in the ground frame, m/s
    payload: jnp.ndarray  # (S, 3) fraction of the robot's mass (0: none), x and y fractions
    base_mass: jnp.ndarray  # (S,) factor on the trunk's mass and inertia
    friction: jnp.ndarray  # (S,) the ground's friction coefficient (the exported world's where the scenario keeps it)
    latency: jnp.ndarray  # (S,) int: control steps of delay


NO_PUSH = 2**30


def disturbance(scs, h: float, mu: float = FRICTION) -> Disturbance:
    """The arrays of scenarios `scs` at step h (the ground's friction coefficient mu where a scenario
    keeps the nominal one: the exported world's, model/mjcf.FRICTION)."""
    rows = []
    for s in scs:
        if s.push is None:
            k0, dv = NO_PUSH, (0.0, 0.0, 0.0)
        else:
            t0, v, deg = s.push
            k0 = math.ceil(t0 / h - 1e-9 / h)  # the first step at t ≥ t0 (MuJoCo's window)
            a = math.radians(deg)
            dv = (v * math.cos(a), v * math.sin(a), 0.0)
        rows.append((k0, dv, s.payload or (0.0, 0.0, 0.0), s.base_mass, mu if s.friction is None else s.friction,
                     s.latency))
    k0, dv, pay, bm, fr, lat = zip(*rows)
    return Disturbance(np.asarray(k0, dtype=np.int32), np.asarray(dv, dtype=float), np.asarray(pay, dtype=float),
                       np.asarray(bm, dtype=float), np.asarray(fr, dtype=float), np.asarray(lat, dtype=np.int32))


def calm(d: Disturbance):
    """(S,) whether our plant under each scenario is the controller's model (no push, payload, trunk
    error or delay: at most the ground's friction differs), so that its rollout is the nominal one."""
    return (d.push_step >= NO_PUSH) & (d.payload[..., 0] == 0) & (d.base_mass == 1.0) & (d.latency == 0)


def _shift(mass, x):
    """Parallel-axis term of a mass at offset x."""
    return mass * (x @ x * jnp.eye(3) - jnp.outer(x, x))


def plant_geometry(geom: Geometry, d: Disturbance, hip_bodies) -> Geometry:
    """The design's geometry with the trunk (body 0) as scenario row d changes it: mass and inertia
    × base_mass, then the payload's point mass (of the nominal robot's mass) at its place
    (parallel axes). Pure JAX of the design: the plant's derivatives are exact."""
    m0, c0, I0 = geom.mass[0] * d.base_mass, geom.com[0], geom.inertia[0] * d.base_mass
    hips = joint_positions(geom)[jnp.asarray(hip_bodies)]
    half = jnp.max(jnp.abs(hips[:, :2]), axis=0)
    mp = d.payload[0] * total_mass(geom)
    r = jnp.array([d.payload[1] * half[0], d.payload[2] * half[1], 0.0])
    M = m0 + mp
    c = (m0 * c0 + mp * r) / M
    I = I0 + _shift(m0, c0 - c) + _shift(mp, r - c)
    return geom._replace(mass=geom.mass.at[0].set(M), com=geom.com.at[0].set(c), inertia=geom.inertia.at[0].set(I))


def push_force(d: Disturbance, mass, h: float):
    """(3,) the push's force in the ground frame while it lasts: mass × Δv over PUSH_STEPS steps."""
    return mass * d.push_dv / (PUSH_STEPS * h)


def pushing(d: Disturbance, k):
    """Whether control step k lies in the push's window."""
    return (k >= d.push_step) & (k < d.push_step + PUSH_STEPS)


def ground_normals(feet_pos, rough, span):
    """The ground's unit normal under each foot, (R, N, n_feet, 3) for feet_pos (R, N, n_feet, 3) of R
    rollouts whose grounds are rows of a Reference's rough (R, K, 4) and rough_span (R, 4): over rough
    ground the field's (`planner.rough_normal`, where the WBC stands each foot's pyramid); None where
    no row has rough ground (+z, the ground frame's)."""
    if rough is None:
        return None
    return pl.rough_normal(feet_pos[..., :2], rough[:, None, None], span[:, None, None, :])


def _normal_and_tangential(grf, normals):
    """(f_n, f_t (…, 3)) of forces (…, 3) on the ground of unit normals (…, 3) (None: +z)."""
    if normals is None:
        return grf[..., 2], grf[..., :2]
    fn = jnp.sum(grf * normals, axis=-1)
    return fn, grf - fn[..., None] * normals


def friction_demand(grf, contact, normals=None):
    """The friction coefficient each stance foot's force needs on a Coulomb ground (a circular cone),
    ‖f_t‖ / f_n, its largest over the steps and feet (the WBC bounds each of f_x, f_y by μ f_n, a
    pyramid whose corners need √2 μ) ((…, N, n_feet, 3) forces in the ground frame, (…, N, n_feet) contact flags,
    the ground's normals under the feet, `ground_normals`); a pull (f_n ≤ 0) needs an infinite one."""
    fn, ft = _normal_and_tangential(grf, normals)
    ft = jnp.linalg.norm(ft, axis=-1)
    need = jnp.where(fn > 0, ft / jnp.where(fn > 0, fn, 1.0), jnp.inf)
    return jnp.max(jnp.where(contact > 0.5, need, 0.0), axis=(-2, -1))


def slip_penalty(grf, contact, mu, weight, normals=None):
    """The time mean of Σ_feet max(0, ‖f_t‖ − μ f_n)² / (m g)² over a rollout's stance steps ((N, n_feet, 3)
    forces, (N, n_feet) flags, the scenario's μ, the robot's weight m g, the ground's normals or None):
    zero while every stance force lies in the friction cone, smooth (C¹) where one leaves it or a foot
    pulls on the ground."""
    fn, ft = _normal_and_tangential(grf, normals)
    out = jnp.maximum(jnp.sqrt(jnp.sum(ft**2, axis=-1) + 1e-12) - mu * fn, 0.0) / weight
    return jnp.mean(jnp.sum(jnp.where(contact > 0.5, out**2, 0.0), axis=-1))


def aggregate(values, weights, senses, mode: str, temperature: float):
    """Each task's metrics over its scenarios, (T, S, M) → (T, M): the weighted mean, or a smooth worst
    case, t·log Σ_s w_s exp(σ x_s / t) (σ the metric's sense: the worst is the largest loss) at
    t = temperature × |the weighted mean|, which lies between the mean and the worst and tends to the
    worst as t → 0. A metric undefined in a scenario (NaN: a stand's cost of transport) is NaN after,
    and spills no NaN into the derivatives of the others."""
    ok = jnp.all(jnp.isfinite(values), axis=1)  # (T, M)
    x = jnp.where(jnp.isfinite(values), values, 0.0)
    mean = jnp.einsum("s,tsm->tm", weights, x)
    if mode == "mean":
        return jnp.where(ok, mean, jnp.nan)
    t = temperature * jnp.abs(mean) + 1e-12
    y = senses * x / t[:, None, :]
    top = jnp.max(y, axis=1, keepdims=True)
    lse = top[:, 0] + jnp.log(jnp.einsum("s,tsm->tm", weights, jnp.exp(y - top)))
    return jnp.where(ok, senses * t * lse, jnp.nan)
