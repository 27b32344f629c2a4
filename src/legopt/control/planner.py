"""Kinematic trot planner (paper Sec. V-A): gait schedule, base reference, Raibert
footholds and Catmull-Rom swing trajectories.

Everything here is a pure JAX function of explicit data, so it can be jit-compiled,
run inside ``lax.scan`` and differentiated with respect to the measured state
(the footholds depend on the measured base velocity, the lift-off and touchdown
points on the measured feet).  Gait parameters are a frozen dataclass of Python
floats (pass it as a static argument: it is hashable); a task's reference is arrays.

Conventions: world frame x forward, y left, z up; feet in pairs from the front, left first
(FL, FR, HL, HR on four legs; shapes (4, …) below are (n_feet, …) on any other number).
No ``stop_gradient`` is used anywhere: the only discontinuities are the contact
transitions, and those are driven by time alone, so every output is piecewise
smooth in the state and its derivative is the physically meaningful one (e.g. a
foot that lands elsewhere really does move the later stance target and the next
swing's start). Over stairs (`ground_height`, `stairs_pose`) one more is driven by the
state: the tread a swing aims at, chosen from the predicted foothold at lift-off. Rough ground
(`rough_height`, `rough_pose`) is smooth and adds none.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

__all__ = [
    "GaitConfig", "Reference", "stance_time", "swing_time",
    "contact_schedule", "catmull_rom", "catmull_rom_padded",
    "BaseTarget", "base_reference", "raibert_foothold", "swing_trajectory",
    "ground_height", "tread_of", "on_tread", "smooth_stairs", "stairs_pose", "rough_height", "rough_normal", "terrain_height", "rough_pose",
    "PlannerState", "Targets", "planner_init", "plan",
]


@dataclass(frozen=True)
class GaitConfig:
    """The trot's planner parameters, and the timing every gait shares (settle, ramps).

    The gait numbers of a task (stride period, duty factor, phase offsets, swing height,
    Raibert gain) travel in its `Reference`, as arrays, so one compiled rollout runs any gait
    and they can be differentiated (control parameters as design variables, sim/control.py);
    `sim.tasks.reference` fills them from the task, its gait (sim/gaits.py) and this trot.

    stride_period: 6 strides in the paper's 4.24 s trial.
    duty_factor:   fraction of a stride a foot is in stance.  0.6 > 0.5 gives two
                   four-foot-support phases of 0.1 period (~71 ms, ~8 steps) per
                   stride, so the QP controller hands the weight from one diagonal to
                   the other gradually instead of within a single step.
    swing_height:  apex of the swing foot above its lift-off/touchdown line, m.
    phase_offsets: per foot (FL, FR, HL, HR); FL+HR and FR+HL form the diagonals.
    raibert_gain:  k of the Raibert velocity-error term, s: the foothold moves by
                   k (v - v_ref).  Over a diagonal pair of point feet the whole-body
                   controller cannot make a moment about the support line, so lateral
                   balance must come from foot placement; k ≈ 0.9·√(z/g) (0.2 s at
                   z = 0.48 m, the capture-point time constant) damps the lateral sway
                   that grows stride by stride with MIT's convex-MPC value 0.03 s
                   (measured: Dog V2 fell at 4 s of POWER TROT with 0.03 s).
    settle_time:   all four feet stay down for this long at the start (60 steps), so
                   the controller absorbs the initial-state transient and the height
                   ramp begins before any foot is lifted.
    ramp_time:     the base height reference ramps from the initial height over
                   [0, ramp_time]; the velocity references ramp from 0 over
                   [settle_time, settle_time + ramp_time], i.e. once stepping starts.
    """
    stride_period: float = 4.24 / 6
    duty_factor: float = 0.6
    swing_height: float = 0.08
    phase_offsets: tuple = (0.0, 0.5, 0.5, 0.0)
    raibert_gain: float = 0.2
    settle_time: float = 0.5
    ramp_time: float = 1.0

    @property
    def stance_time(self) -> float:
        return self.duty_factor * self.stride_period

    @property
    def swing_time(self) -> float:
        return (1.0 - self.duty_factor) * self.stride_period


class Reference(NamedTuple):
    """What a task asks of the planner and the controller, as numbers (arrays, so one compiled
    rollout serves every task and gait, `vmap` runs several at once, and the gait numbers can be
    design variables); `sim.tasks.reference` makes them from tasks."""
    height: jax.Array         # base height reference after the ramp, m
    velocity: jax.Array       # forward velocity (base heading) after the ramp, m/s
    stepping: jax.Array       # 1.0: the feet follow the gait; 0.0: all feet stay in contact (stand)
    lateral: jax.Array        # lateral velocity (to the base's left) after the ramp, m/s
    yaw_rate: jax.Array       # yaw rate after the ramp, rad/s
    stride_period: jax.Array  # s
    duty_factor: jax.Array    # fraction of a stride each foot is in stance
    phase_offsets: jax.Array  # (n_feet,) per foot (in pairs from the front, left first: FL, FR, HL, HR), in strides
    swing_height: jax.Array   # apex of a swing above its lift-off/touchdown line, m
    raibert_gain: jax.Array   # s (GaitConfig)
    bounce: jax.Array         # flights a stride, the base ballistic in each (`bounce_profile`; 0: none, 1: a pronk's, 2: a flying trot's)
    wbc_scale: jax.Array      # (4,) factors on WBCConfig's w_base_lin, w_base_ang, w_swing, w_torque
    gravity: jax.Array        # (3,) g in the task's ground frame, m/s² ((0, 0, −9.81) on the flat: sim/terrain.py)
    # The stairs, the jump and the rough ground are None where no task of the set has them (`sim.tasks.reference`):
    # the planner's code for them is then not traced (a quarter of a flat trot's step, measured), and what it
    # would add is exactly zero; a set where one task has them gives every task its row (zeros: none).
    stairs: jax.Array = None  # (5,) rise, run, count, at of the stairs ahead (`ground_height`; count 0: none)
                              # and reach, the hips' half spacing along the body (`stairs_pose`)
    mpc: jax.Array = 0.0      # 1.0: the WBC tracks the centroidal MPC's forces (control/mpc.py; a Problem with `mpc`)
    jump: jax.Array = None    # (5,) a jump (`jump_profile`): its flight's rise H (0: none),
                              # the crouch's depth and the take-off's extension below and above the stance height,
                              # m, the crouch's duration, s, and the distance it travels forward, m (`jump_travel`)
    rough: jax.Array = None   # (K, 4) rough ground's sinusoids (amplitude, kx, ky, phase; `rough_height`)
    rough_span: jax.Array = None  # (4,) where it fades in and over what length, and the
                              # hips' half spacings along and across the body (`rough_pose`)


def stance_time(spec: Reference):
    return spec.duty_factor * spec.stride_period


def swing_time(spec: Reference):
    """A swing's duration; a jump's swing is its flight."""
    periodic = (1.0 - spec.duty_factor) * spec.stride_period
    if spec.jump is None:
        return periodic
    jump = jnp.asarray(spec.jump)
    return jnp.where(jump[0] > 0, _jump_times(spec)[1], periodic)


def _jump_times(spec: Reference):
    """(push-off time, flight time, take-off speed, push-off acceleration) of a jump: a constant
    acceleration a from the crouch's bottom to the take-off height (d + e, from rest) reaches the take-off
    speed v0 = √(2 g H) of a flight that rises H (g along the ground's normal)."""
    jump = jnp.asarray(spec.jump)
    H = jnp.where(jump[0] > 0, jump[0], 1.0)  # (no jump: finite numbers, unused)
    g = -spec.gravity[2]
    v0 = jnp.sqrt(2.0 * g * H)
    a = v0**2 / (2.0 * (jump[1] + jump[2]))
    return v0 / a, 2.0 * v0 / g, v0, a


def jump_phases(t, spec: Reference, cfg: GaitConfig):
    """The jump's segment boundaries after the settle: crouch, push-off, flight, landing, rise, standing."""
    jump = jnp.asarray(spec.jump)
    Tp, Tf, _, _ = _jump_times(spec)
    t1 = cfg.settle_time
    t2 = t1 + jump[3]
    t3 = t2 + Tp
    t4 = t3 + Tf
    t5 = t4 + Tp
    return t1, t2, t3, t4, t5, t5 + jump[3]


def jump_profile(t, spec: Reference, cfg: GaitConfig):
    """Height offset of a vertical jump from the stance height, its rate and acceleration: a quintic
    crouch by d, a push-off at constant acceleration to the take-off height e above the stance height,
    a ballistic flight that rises H more (the base's apex e + H above its stance height: the task's
    jump_height), a landing that brakes at the push-off's acceleration to the crouch's depth, a quintic
    rise back. Zero where the task has no jump."""
    if spec.jump is None:
        return _zeros(t)
    jump = jnp.asarray(spec.jump)
    d, e, Tc = jump[1], jump[2], jump[3]
    Tc = jnp.where(Tc > 0, Tc, 1.0)
    _, _, v0, a = _jump_times(spec)
    g = -spec.gravity[2]
    t1, t2, t3, t4, t5, _ = jump_phases(t, spec, cfg)
    S, dS, ddS, _ = _smootherstep((t - t1) / Tc)
    R, dR, ddR, _ = _smootherstep((t - t5) / Tc)
    tp, tf, tl = t - t2, t - t3, t - t4
    segments = [  # (z, ż, z̈) on each segment, in order
        (-d * S, -d * dS / Tc, -d * ddS / Tc**2),
        (-d + 0.5 * a * tp**2, a * tp, a + 0.0 * tp),
        (e + v0 * tf - 0.5 * g * tf**2, v0 - g * tf, -g + 0.0 * tf),
        (e - v0 * tl + 0.5 * a * tl**2, -v0 + a * tl, a + 0.0 * tl),
        (-d + d * R, d * dR / Tc, d * ddR / Tc**2),
    ]
    k = (t >= t2).astype(int) + (t >= t3) + (t >= t4) + (t >= t5)
    out = [jnp.choose(k, [sg[i] for sg in segments], mode="clip") for i in range(3)]
    return tuple(jnp.where(jump[0] > 0, x, 0.0) for x in out)


def jump_travel(t, spec: Reference, cfg: GaitConfig):
    """Forward offset of a jump that travels D = jump[4] along x, its rate and acceleration: a constant
    acceleration over the push-off to the take-off speed v = D / (T_p + T_f), the flight at v, a landing
    that brakes at the same rate (the horizontal twin of `jump_profile`'s push-off and landing). Zero
    for a vertical jump, and without one."""
    if spec.jump is None:
        return _zeros(t)
    jump = jnp.asarray(spec.jump)
    Tp, Tf, _, _ = _jump_times(spec)
    v = jump[4] / (Tp + Tf)
    a = v / Tp
    _, t2, t3, t4, t5, _ = jump_phases(t, spec, cfg)
    tp, tf, tl = t - t2, t - t3, t - t4
    zero = 0.0 * t
    segments = [(zero, zero, zero), (0.5 * a * tp**2, a * tp, a + zero), (0.5 * v * Tp + v * tf, v + zero, zero),
                (0.5 * v * Tp + v * Tf + v * tl - 0.5 * a * tl**2, v - a * tl, -a + zero), (jump[4] + zero, zero, zero)]
    k = (t >= t2).astype(int) + (t >= t3) + (t >= t4) + (t >= t5)
    out = [jnp.choose(k, [sg[i] for sg in segments], mode="clip") for i in range(3)]
    return tuple(jnp.where(jump[0] > 0, x, 0.0) for x in out)


def in_flight(t, spec: Reference, cfg: GaitConfig):
    """(flag, phase): whether a jump's flight is on at t, and how far through it."""
    if spec.jump is None:
        return jnp.zeros(jnp.shape(t), bool), jnp.zeros(jnp.shape(t))
    _, _, t3, t4, _, _ = jump_phases(t, spec, cfg)
    on = (jnp.asarray(spec.jump)[0] > 0) & (t >= t3) & (t < t4)
    return on, jnp.clip((t - t3) / (t4 - t3), 0.0, 1.0)


def _zeros(t):
    """(value, rate, acceleration) of an offset that is not there."""
    zero = jnp.zeros(jnp.shape(t))
    return zero, zero, zero


# --------------------------------------------------------------------------- schedule

def contact_schedule(t, spec: Reference, cfg: GaitConfig = GaitConfig()):
    """Time-based contact schedule.

    Returns ``(contact[n_feet], swing_phase[n_feet])``: contact is 1.0 in stance and 0.0 in
    swing; swing_phase runs 0 -> 1 over a swing and is 0 in stance.  Time alone
    decides which feet are down, so no gradient flows through the flags; the swing phase
    is smooth in the stride period and duty factor (their derivatives flow through it).
    """
    t = jnp.asarray(t)
    dtype = jnp.result_type(t, float)
    offsets = jnp.asarray(spec.phase_offsets, dtype)
    ones = jnp.ones(offsets.shape[-1:], dtype)
    phase = jnp.mod((t - cfg.settle_time) / spec.stride_period + offsets, 1.0)
    settling = t < cfg.settle_time
    # standing never lifts a foot; `stepping` is a traced flag, so one compiled rollout serves every task
    stance = settling | (phase < spec.duty_factor) | jnp.logical_not(jnp.asarray(spec.stepping, bool))
    contact = jnp.where(stance, ones, 0.0)
    swing_phase = jnp.where(stance, 0.0, (phase - spec.duty_factor) / (1.0 - spec.duty_factor))
    if spec.jump is None:
        return contact, jnp.clip(swing_phase, 0.0, 1.0)
    flight, flight_phase = in_flight(t, spec, cfg)  # a jump: every foot off the ground in its flight
    return jnp.where(flight, 0.0, contact), jnp.clip(jnp.where(flight, flight_phase, swing_phase), 0.0, 1.0)


# ---------------------------------------------------------------------- Catmull-Rom

# Uniform Catmull-Rom segment between P1 and P2 (neighbours P0, P3), u in [0, 1]:
#   p(u) = 1/2 [1 u u^2 u^3] M [P0 P1 P2 P3]^T   (Catmull & Rom 1974)
# (a NumPy constant: no JAX array may be created at import, before x64 is set)
_CR = 0.5 * np.array([[0.0, 2.0, 0.0, 0.0],
                       [-1.0, 0.0, 1.0, 0.0],
                       [2.0, -5.0, 4.0, -1.0],
                       [-1.0, 3.0, -3.0, 1.0]])


def catmull_rom_padded(points, s):
    """Uniform Catmull-Rom spline through ``points[1:-1]``; ``points[0]`` and
    ``points[-1]`` are ghost points that only set the end tangents.

    points: (K+2, d) with K >= 2; s: any shape, clipped to [0, 1] and spread
    uniformly over the K-1 segments.  Returns ``(pos, dpos/ds, d2pos/ds2)``, each of
    shape s.shape + (d,).  The spline is C1 (the second derivative jumps at knots);
    it is linear in the points, hence differentiable with respect to them.
    """
    points = jnp.asarray(points)
    n_seg = points.shape[0] - 3
    x = jnp.clip(jnp.asarray(s, points.dtype), 0.0, 1.0) * n_seg
    i = jnp.clip(jnp.floor(x), 0, n_seg - 1).astype(jnp.int32)
    u = x - i
    p = points[i[..., None] + jnp.arange(4)]                      # (..., 4, d)
    one, zero = jnp.ones_like(u), jnp.zeros_like(u)
    powers = jnp.stack([one, u, u * u, u * u * u], -1)
    d_powers = jnp.stack([zero, one, 2 * u, 3 * u * u], -1) * n_seg
    dd_powers = jnp.stack([zero, zero, 2 * one, 6 * u], -1) * n_seg ** 2
    coef = jnp.asarray(_CR, points.dtype)
    def ev(pw):
        return jnp.einsum("...k,kj,...jd->...d", pw, coef, p)
    return ev(powers), ev(d_powers), ev(dd_powers)


def catmull_rom(points, s, ends: str = "reflect"):
    """Uniform Catmull-Rom spline through all of ``points`` (K, d), K >= 2.

    The end tangents come from ghost points added beyond each end:
      ends="reflect":   P_-1 = 2 P_0 - P_1, so the end tangent is P_1 - P_0 (the
                        chord, as if the polygon continued straight);
      ends="duplicate": P_-1 = P_0, end tangent (P_1 - P_0)/2 (gentler start).
    (Likewise at the last point.)  See ``catmull_rom_padded`` for s and the outputs.
    """
    points = jnp.asarray(points)
    if ends == "reflect":
        first, last = 2 * points[0] - points[1], 2 * points[-1] - points[-2]
    elif ends == "duplicate":
        first, last = points[0], points[-1]
    else:
        raise ValueError(f"ends must be 'reflect' or 'duplicate', got {ends!r}")
    return catmull_rom_padded(jnp.concatenate([first[None], points, last[None]]), s)


# --------------------------------------------------------------------- base reference

class BaseTarget(NamedTuple):
    pos: jax.Array      # (3,) world position of the base
    vel: jax.Array      # (3,) exact time derivative of pos
    acc: jax.Array      # (3,) exact time derivative of vel
    rpy: jax.Array      # (3,) roll (zero), pitch (zero but over stairs: `stairs_pose`) and the heading ψ
    omega: jax.Array    # (3,) world angular velocity: (0, 0, ψ') off stairs
    domega: jax.Array   # (3,) its time derivative


def _smootherstep(s):
    """Quintic ramp S(s) = 10s^3 - 15s^4 + 6s^5 on s in [0, 1] (clipped), with S', S''
    and the integral I(s) = int_0^s S.  S' and S'' vanish at both ends, so a ramp of
    a position is C2 and a ramp of a velocity has continuous acceleration."""
    s = jnp.clip(s, 0.0, 1.0)
    S = s ** 3 * (10 - 15 * s + 6 * s * s)
    dS = 30 * s * s * (1 - s) ** 2
    ddS = 60 * s * (1 - s) * (1 - 2 * s)
    I = s ** 4 * (2.5 - 3 * s + s * s)        # I(1) = 1/2
    return S, dS, ddS, I


def _turn(theta):
    """(sin θ/θ, (1 − cos θ)/θ), smooth through θ = 0: ∫₀^τ R(Ωσ) dσ = τ [[s, −c], [c, s]] at θ = Ωτ."""
    half = 0.5 * theta
    return jnp.sinc(theta / jnp.pi), half * jnp.sinc(half / jnp.pi) ** 2


def bounce_profile(t, spec: Reference, cfg: GaitConfig):
    """Height offset of a gait with flights, its rate and acceleration: zero mean over each flight's cycle.

    n = spec.bounce flights a stride T split it into n cycles of P = T / n, each a group's stance over
    [0, duty T) from the first foot's phase, then a flight of T_f = P − duty T (a pronk: n = 1, the
    whole swing; a flying trot: n = 2). In flight the base falls freely (z̈ = −g), so it must leave
    the ground rising at v0 = g T_f / 2; in stance it decelerates and turns round at the constant
    z̈ = g T_f / T_s (the impulse balances the weight's). The offset is faded in with the velocity
    ramp, so it starts from rest after the settle. Zero without flights.
    """
    g = -spec.gravity[2]  # along the ground's normal
    n = jnp.maximum(spec.bounce, 1.0)
    P = spec.stride_period / n
    Ts = stance_time(spec)
    Tf = jnp.where(n > 1.5, P - Ts, swing_time(spec))
    v0, a_s = 0.5 * g * Tf, g * Tf / Ts
    c = -v0 * (Tf ** 2 - Ts ** 2) / (6.0 * P)  # makes the cycle's mean zero
    phase = jnp.mod(((t - cfg.settle_time) / spec.stride_period + spec.phase_offsets[0]) * n, 1.0)
    in_stance = phase < spec.duty_factor * n
    tau, sig = phase * P, (phase - spec.duty_factor * n) * P
    z = jnp.where(in_stance, c - v0 * tau + 0.5 * a_s * tau ** 2, c + v0 * sig - 0.5 * g * sig ** 2)
    vz = jnp.where(in_stance, -v0 + a_s * tau, v0 - g * sig)
    az = jnp.where(in_stance, a_s, -g)
    S, dS, ddS, _ = _smootherstep((t - cfg.settle_time) / cfg.ramp_time)
    R = cfg.ramp_time
    k = jnp.minimum(spec.bounce, 1.0)
    return k * S * z, k * (S * vz + dS / R * z), k * (S * az + 2.0 * dS / R * vz + ddS / R ** 2 * z)


def base_reference(t, spec: Reference, cfg: GaitConfig, base0) -> BaseTarget:
    """Open-loop base reference in time.

    Height: base0[2] -> spec.height with a quintic ramp over [0, ramp_time] (feet all
    down during the first settle_time, so most of a crouch happens on four feet), plus the
    ballistic profile of a gait with flight (`bounce_profile`).
    Velocity in the base's heading frame: (0, 0) -> (spec.velocity, spec.lateral) and the yaw rate
    0 -> spec.yaw_rate, all with the same ramp S over [settle_time, settle_time + ramp_time]. The
    heading is then ψ = Ω τ with τ = ∫S dt, and the path has the closed form
    xy = base0 + ∫₀^τ R(Ωσ) dσ (V, V_y) (`_turn`): an arc of constant curvature, a straight line
    at Ω = 0 (x = V τ exactly).  Roll and pitch references are zero.  We use closed-form quintic
    ramps rather than a Catmull-Rom curve through (start, end) because a Catmull-Rom segment has
    non-zero end slopes, which would make the velocity/acceleration references jump.
    """
    base0 = jnp.asarray(base0)
    t = jnp.asarray(t, base0.dtype)
    T = cfg.ramp_time

    Sz, dSz, ddSz, _ = _smootherstep(t / T)
    dz = spec.height - base0[2]
    bz, bvz, baz = bounce_profile(t, spec, cfg)
    z, vz, az = base0[2] + dz * Sz + bz, dz * dSz / T + bvz, dz * ddSz / T ** 2 + baz
    jx = jvx = jax = 0.0
    if spec.jump is not None:
        jz, jvz, jaz = jump_profile(t, spec, cfg)
        z, vz, az = z + jz, vz + jvz, az + jaz
        jx, jvx, jax = jump_travel(t, spec, cfg)  # a jump cannot turn: along x

    tv = t - cfg.settle_time
    Sv, dSv, _, Iv = _smootherstep(tv / T)
    tau = T * Iv + jnp.maximum(tv - T, 0.0)
    V, Vy, W = spec.velocity, spec.lateral, spec.yaw_rate
    psi = W * tau
    s, c = _turn(psi)
    x = base0[0] + tau * (V * s - Vy * c) + jx
    y = base0[1] + tau * (V * c + Vy * s)
    cos, sin = jnp.cos(psi), jnp.sin(psi)
    hx, hy = V * cos - Vy * sin, V * sin + Vy * cos  # the commanded velocity, in the world frame
    vx, vy = hx * Sv, hy * Sv
    ax, ay = hx * dSv / T - W * Sv * vy, hy * dSv / T + W * Sv * vx  # d/dt (R(ψ) v S), ψ' = W S
    vx, ax = vx + jvx, ax + jax

    # over stairs the base rises and pitches with the treads under its hips (`stairs_pose`)
    th = dth = ddth = 0.0 * x
    if spec.stairs is not None:
        (hs, dhs, ddhs), (th, dth, ddth) = stairs_pose(x, vx, ax, spec.stairs)
        z, vz, az = z + hs, vz + dhs, az + ddhs
    # over rough ground it rises with the mean ground under its hips, level (`rough_pose`)
    if spec.rough is not None:
        hr, dhr, ddhr = rough_pose(jnp.stack([x, y, psi]), jnp.stack([vx, vy, W * Sv]),
                                   jnp.stack([ax, ay, W * dSv / T]), spec)
        z, vz, az = z + hr, vz + dhr, az + ddhr
    # on a slope the base leans uphill of its feet over the settle (`plumb`), four feet down
    Sl, dSl, ddSl, _ = _smootherstep(t / cfg.settle_time)
    lx, ly = -plumb(spec)
    x, vx, ax = x + lx * Sl, vx + lx * dSl / cfg.settle_time, ax + lx * ddSl / cfg.settle_time ** 2
    y, vy, ay = y + ly * Sl, vy + ly * dSl / cfg.settle_time, ay + ly * ddSl / cfg.settle_time ** 2

    zero = 0.0 * x
    pos = jnp.stack([x, y, z])
    vel = jnp.stack([vx, vy, vz])
    acc = jnp.stack([ax, ay, az])
    # R = R_z(ψ) R_y(θ): ω = ψ' e_z + θ' R_z(ψ) e_y (θ ≡ 0 off stairs, which run without a turn)
    dpsi, ddpsi = W * Sv, W * dSv / T
    omega = jnp.stack([-sin * dth, cos * dth, dpsi])
    domega = jnp.stack([-cos * dpsi * dth - sin * ddth, -sin * dpsi * dth + cos * ddth, ddpsi])
    return BaseTarget(pos, vel, acc, jnp.stack([zero, th, psi]), omega, domega)


# ---------------------------------------------------------------- stairs along the heading

def ground_height(x, stairs):
    """Height of the stairs' treads at x (along the heading, the ground frame), above the ground at the
    start: `count` steps of `rise` (negative: down) and depth `run`, the first riser at x = `at`, the last
    tread the landing beyond. stairs = (rise, run, count, at); count 0 or None: flat, exactly 0."""
    if stairs is None:
        return jnp.zeros(jnp.shape(x))
    rise, run, count, at = stairs[..., 0], stairs[..., 1], stairs[..., 2], stairs[..., 3]
    return rise * jnp.clip(jnp.floor((x - at) / run) + 1.0, 0.0, count)


def tread_of(x, stairs):
    """Index of the tread at x: −1 the ground before the stairs, count − 1 the landing after."""
    return jnp.clip(jnp.floor((x - stairs[..., 3]) / stairs[..., 1]), -1.0, stairs[..., 2] - 1.0)


def on_tread(x, tread, stairs):
    """x moved onto the middle half of tread `tread` (a quarter of the run from each edge: a foot never
    lands on a nosing), unchanged without stairs."""
    run, count, at = stairs[..., 1], stairs[..., 2], stairs[..., 3]
    lo = jnp.where(tread < 0, -jnp.inf, at + tread * run + 0.25 * run)
    hi = jnp.where(tread >= count - 1, jnp.inf, at + (tread + 1.0) * run - 0.25 * run)
    return jnp.where(count > 0, jnp.clip(x, lo, hi), x)


def smooth_stairs(x, stairs):
    """The stairs smoothed for the base to follow: each riser's rise spread over one run centred on it
    by a quintic (C², flat at the treads' centres), and its first two derivatives in x."""
    rise, run, count, at = stairs[..., 0], stairs[..., 1], stairs[..., 2], stairs[..., 3]
    u = (x - at) / run + 0.5
    k = jnp.clip(jnp.floor(u), 0.0, jnp.maximum(count - 1.0, 0.0))
    S, dS, ddS, _ = _smootherstep(u - k)
    inside = (u >= 0.0) & (u < count)
    H = jnp.where(u >= count, count, jnp.where(inside, k + S, 0.0))
    return rise * H, jnp.where(inside, rise * dS / run, 0.0), jnp.where(inside, rise * ddS / run ** 2, 0.0)


def stairs_pose(x, vx, ax, stairs):
    """The base over stairs at path position x (velocity vx, acceleration ax along it): its height above
    the start's ground, the mean of the smoothed treads (`smooth_stairs`) under the front and the hind
    hips (stairs[4] ahead of and behind x), and its pitch θ, nose up by the slope between them; each as
    (value, d/dt, d²/dt²). Exactly zero off stairs (and None: none)."""
    if stairs is None:
        zero = 0.0 * x
        return (zero, zero, zero), (zero, zero, zero)
    reach = stairs[..., 4]
    (hf, dhf, ddhf), (hh, dhh, ddhh) = smooth_stairs(x + reach, stairs), smooth_stairs(x - reach, stairs)
    z = (0.5 * (hf + hh), 0.5 * (dhf + dhh) * vx, 0.5 * (ddhf + ddhh) * vx * vx + 0.5 * (dhf + dhh) * ax)
    span = jnp.where(reach > 0, 2.0 * reach, 1.0)
    s, ds = (hf - hh) / span, (dhf - dhh) / span * vx
    dds = (ddhf - ddhh) / span * vx * vx + (dhf - dhh) / span * ax
    k = 1.0 / (1.0 + s * s)
    return z, (-jnp.arctan(s), -ds * k, -dds * k + 2.0 * s * ds * ds * k * k)


# ------------------------------------------------------------------------ rough ground

def rough_height(xy, rough, span):
    """Height of rough ground at xy (..., 2) (the ground frame) above the start's ground: the sum of the
    sinusoids rough (..., K, 4) (amplitude, kx, ky, phase), faded in from x = span[0] over span[1] by a
    quintic (sim/terrain.py). Exactly 0 on the flat (amplitudes 0, or None)."""
    if rough is None:
        return jnp.zeros(jnp.shape(xy)[:-1])
    wave = jnp.sum(rough[..., 0] * jnp.sin(jnp.sum(xy[..., None, :] * rough[..., 1:3], axis=-1) + rough[..., 3]), axis=-1)
    return _smootherstep((xy[..., 0] - span[..., 0]) / span[..., 1])[0] * wave


def rough_normal(xy, rough, span):
    """Unit normal (..., 3) of the rough ground at xy (..., 2) (`rough_height`'s field, ground frame):
    (−∂h/∂x, −∂h/∂y, 1) normalised; exactly (0, 0, 1) where the field is flat."""
    slope = jax.grad(lambda p: jnp.sum(rough_height(p, rough, span)))(xy)  # (each point's height its own)
    n = jnp.concatenate([-slope, jnp.ones_like(slope[..., :1])], axis=-1)
    return n / jnp.linalg.norm(n, axis=-1, keepdims=True)


def terrain_height(xy, stairs, rough, span):
    """Height of the ground at xy (..., 2) above the start's: the stairs' tread (`ground_height`) and the
    rough ground (`rough_height`), a Reference's rows stairs, rough and rough_span broadcast to xy's."""
    return ground_height(xy[..., 0], stairs) + rough_height(xy, rough, span)


def rough_pose(path, dpath, ddpath, spec: Reference):
    """The base's rise over rough ground at path = (x, y, ψ) (its d/dt dpath and d²/dt² ddpath): the mean
    ground under the corners of the hips' rectangle (rough_span[2] along the heading, rough_span[3]
    across), as (value, d/dt, d²/dt²). The base stays level: the legs take the ground's tilt."""
    along, across = spec.rough_span[2], spec.rough_span[3]
    dx, dy = jnp.array([1.0, 1.0, -1.0, -1.0]) * along, jnp.array([1.0, -1.0, 1.0, -1.0]) * across

    def mean(s):
        c, sn = jnp.cos(s[2]), jnp.sin(s[2])
        corners = jnp.stack([s[0] + c * dx - sn * dy, s[1] + sn * dx + c * dy], axis=-1)
        return jnp.mean(rough_height(corners, spec.rough, spec.rough_span))

    def rate(s):
        return jax.jvp(mean, (s,), (dpath,))

    z, dz = rate(path)
    return z, dz, jax.jvp(lambda s: rate(s)[1], (path,), (dpath,))[1] + jax.jvp(mean, (path,), (ddpath,))[1]


# ------------------------------------------------------------------- feet, footholds

def plumb(spec: Reference):
    """(2,) where the plumb line from the base's reference height meets the ground, from the point
    below it along the normal: height × the ground-frame gravity's tangential / normal part (zero on
    the flat). A diagonal pair of point feet holds no moment about its support line, so on a slope
    the stance must straddle the plumb line, not the normal: the footholds shift downhill by this and
    the base reference uphill (measured: a 10° cross-slope trot of Dog V2 diverged at 1.6 s with the
    footholds on the normal, and swayed 0.33 m downhill with the footholds alone shifted). A stand
    keeps its feet and holds the moment on four: it does not lean (its base stays put)."""
    return spec.stepping * spec.height * spec.gravity[:2] / -spec.gravity[2]


def raibert_foothold(hip_pos_world, base_vel, vel_ref, time_to_touchdown, ground_z,
                     spec: Reference):
    """Raibert heuristic footholds (4, 3).

    x, y = hip predicted at touchdown (hip + v_ref * time_to_touchdown)
           + T_stance/2 * v_ref + k (v - v_ref);   z = ground_z.
    The feed-forward term centres the stance under the hip (along gravity, `plumb`); the
    feedback term steps in the direction of excess velocity to brake it.
    hip_pos_world (4,3), base_vel (3,), vel_ref (3,), time_to_touchdown (4,),
    ground_z (4,).
    """
    v, v_ref = base_vel[:2], vel_ref[:2]
    xy = (hip_pos_world[:, :2] + plumb(spec) + v_ref * time_to_touchdown[:, None]
          + 0.5 * stance_time(spec) * v_ref + spec.raibert_gain * (v - v_ref))
    return jnp.concatenate([xy, ground_z[:, None]], axis=1)


def swing_trajectory(liftoff, foothold, swing_phase, spec: Reference):
    """Swing-foot position, velocity and acceleration, (4, 3) each.

    A Catmull-Rom spline through lift-off L -> apex A -> foothold F, with A the
    midpoint of L and F raised by swing_height.  Both ghost points are A itself,
    so the tangent at L is (A - A)/2 = 0 and likewise at F: the foot leaves and
    lands with zero velocity (vertical and horizontal), matching the stance foot at
    rest, and with level ground (F_z = L_z) the apex tangent is horizontal and z
    rises monotonically to exactly swing_height.  The derivatives treat F as fixed
    over the step; at steady state the Raibert prediction keeps F (nearly) still.
    Over stairs the apex stands swing_height above the higher of L and F, right above the
    edge the swing crosses (`_stairs_apex`); over rough ground it rises, beside, by the ground's
    bulge halfway over the chord LF (smooth in L and F: `rough_height`).
    """
    lift = jnp.zeros(3, liftoff.dtype).at[2].set(spec.swing_height)
    apex = 0.5 * (liftoff + foothold)
    if spec.rough is not None:
        bulge = rough_height(apex[:, :2], spec.rough, spec.rough_span) - 0.5 * (
            rough_height(liftoff[:, :2], spec.rough, spec.rough_span)
            + rough_height(foothold[:, :2], spec.rough, spec.rough_span))
        apex = apex.at[:, 2].add(bulge)
    if spec.stairs is not None:
        apex = jnp.where(spec.stairs[2] > 0, _stairs_apex(liftoff, foothold, spec.stairs), apex)
    apex = apex + lift
    points = jnp.stack([apex, liftoff, apex, foothold, apex], axis=1)     # (4, 5, 3)
    pos, dpos, ddpos = jax.vmap(catmull_rom_padded)(points, swing_phase)
    sdot = 1.0 / swing_time(spec)        # swing_phase is linear in time: no s-ddot term
    return pos, dpos * sdot, ddpos * sdot ** 2


def _stairs_apex(liftoff, foothold, stairs):
    """The swing's apex over stairs, before the lift: at the height of the higher end, and where the
    swing crosses an edge, above it — the first riser ahead of L going up (the foot rises before it
    moves on), the last nosing before F going down (it moves on before it drops); the treads between
    are lower than that end, so the spline, monotone from the apex, clears them."""
    rise, run, count, at = stairs[..., 0], stairs[..., 1], stairs[..., 2], stairs[..., 3]
    L, F = liftoff[:, 0], foothold[:, 0]
    up = at + jnp.clip(jnp.ceil((L - at) / run), 0.0, count - 1.0) * run
    down = at + jnp.clip(jnp.floor((F - at) / run), 0.0, count - 1.0) * run
    edge = jnp.where(rise > 0, up, down)
    mid = 0.5 * (liftoff + foothold)
    x = jnp.where((edge > L) & (edge < F), edge, mid[:, 0])
    return jnp.stack([x, mid[:, 1], jnp.maximum(liftoff[:, 2], foothold[:, 2])], axis=1)


# ------------------------------------------------------------------------- planner

class PlannerState(NamedTuple):
    liftoff_pos: jax.Array    # (4, 3) measured foot position at the last lift-off
    stance_pos: jax.Array     # (4, 3) stance target: measured x, y at the last touchdown, z = ground_z
    prev_contact: jax.Array   # (4,) contact flag of the previous call (1.0 / 0.0)
    ground_z: jax.Array       # (4,) ground height under each foot: its initial z
    liftoff_phase: jax.Array  # (4,) swing phase at the first swing sample of the last swing
    tread: jax.Array          # (4,) the stairs' tread each foot's last swing aims at (`tread_of`; −1 before them)
    feet_xy: jax.Array = None  # (4, 2) the feet's x, y measured at the previous call (None: as now)
    feet_dxy: jax.Array = None  # (4, 2) their change over the call before (None: none)


class Targets(NamedTuple):
    base: BaseTarget
    feet_pos: jax.Array       # (4, 3) world-frame foot position targets
    feet_vel: jax.Array       # (4, 3)
    feet_acc: jax.Array       # (4, 3)
    contact: jax.Array        # (4,) 1.0 stance, 0.0 swing
    landing: jax.Array        # (4,) 1.0 on the last two steps of a swing (touchdown within 2h)
    foothold: jax.Array = None  # (4, 3) where each swing lands (the MPC's lever arms: control/mpc.py)
    forces: jax.Array = None    # (4, 3) ground forces the WBC tracks on the feet down (the MPC's plan; None: none)
    forces_on: jax.Array = None  # (4,) 1.0 where the plan holds the foot down
    normals: jax.Array = None   # (4, 3) the ground's normal under each stance foot (rough ground; None: +z)


def planner_init(feet_pos) -> PlannerState:
    """All feet in stance where they stand; their heights define the (flat) ground."""
    feet_pos = jnp.asarray(feet_pos)
    n = feet_pos.shape[0]
    return PlannerState(feet_pos, feet_pos, jnp.ones(n, feet_pos.dtype), feet_pos[:, 2], jnp.zeros(n, feet_pos.dtype),
                        -jnp.ones(n, feet_pos.dtype), feet_pos[:, :2], 0.0 * feet_pos[:, :2])


def plan(c, state: PlannerState, t, base_vel, hip_pos_world, feet_pos):
    """One planner step: ``(new_state, Targets)``.

    c: the step's settings (control.step.Controller: the task's reference `ref`, the `gait`,
    `base0`, the initial base position that anchors the open-loop base reference, and the
    control step `h` the feet are sampled at); state: PlannerState from the previous call (or
    planner_init); t: time, s; base_vel (3,): measured base velocity; hip_pos_world (4,3):
    measured hip positions; feet_pos (4,3): measured feet.  The base reference is
    deliberately open loop (a reference re-anchored at the measured base position would
    let tracking errors accumulate unpunished).

    Stance feet: target = where the foot touched down in x, y (recorded at the
    swing -> stance transition) and the ground height in z, zero velocity and
    acceleration.  Swing feet: the Catmull-Rom swing toward the Raibert foothold,
    re-evaluated every step from the current measured velocity, and sampled as the
    integrator samples the foot: the foot leaves its lift-off point at the first
    swing sample (not between samples), so the spline's phase s is remapped to
    start there, (s - s0) / (1 - s0) with s0 the phase of that sample; velocity and
    acceleration targets are the backward and second differences of the samples
    at t - h, t, t + h (the phase clipped to [0, 1], so the sample after the last
    swing step is the foothold itself).  Semi-implicit Euler tracks such a sampled
    reference without the O(h) lead the continuous derivatives give it (measured:
    the foot ran 4 mm ahead of, below, a descending swing) and lands on the foothold
    at the touchdown sample.
    """
    spec, cfg, h = c.ref, c.gait, c.h
    base = base_reference(t, spec, cfg, c.base0)
    contact, swing_phase = contact_schedule(t, spec, cfg)

    was_down, is_down = state.prev_contact > 0.5, contact > 0.5
    lifted = (was_down & ~is_down)[:, None]
    landed = (~was_down & is_down)[:, None]
    liftoff_pos = jnp.where(lifted, feet_pos, state.liftoff_pos)
    # Foothold and stance-target height: the ground under the foot as seen at
    # planner_init, not a measured z, so a touchdown error can neither be held
    # through the stance nor ratchet the ground up stride by stride.
    # Over stairs that ground is the tread the swing aimed at, chosen at lift-off (`tread_of` the
    # foothold then) and kept through the swing, so the foothold moves within it, never across an edge.
    stairs = spec.stairs
    tread_z = lambda tread: state.ground_z if stairs is None else \
        state.ground_z + stairs[0] * jnp.clip(tread + 1.0, 0.0, stairs[2])  # noqa: E731
    rough = lambda xy: rough_height(xy, spec.rough, spec.rough_span)  # noqa: E731 (and over rough ground, its height)
    stance_z = tread_z(state.tread) if spec.rough is None else tread_z(state.tread) + rough(feet_pos[:, :2])
    stance_pos = jnp.where(landed, feet_pos.at[:, 2].set(stance_z), state.stance_pos)
    liftoff_phase = jnp.where(lifted[:, 0], swing_phase, state.liftoff_phase)

    time_to_touchdown = (1.0 - swing_phase) * swing_time(spec)
    foothold = raibert_foothold(hip_pos_world, base_vel, base.vel, time_to_touchdown,
                                state.ground_z, spec)
    tread = state.tread
    if stairs is not None:
        tread = jnp.where(lifted[:, 0], tread_of(foothold[:, 0], stairs), state.tread)
        foothold = jnp.stack([on_tread(foothold[:, 0], tread, stairs), foothold[:, 1], tread_z(tread)], axis=1)
    # over rough ground the foothold's height is the field's under it, but on a swing's last two steps
    # the field's where the foot will land, its x, y carried on to second order from their last two
    # steps: they trail the foothold (which moves with the measured velocity; the swing is soft there,
    # deadbeat only in z; deadbeat in x, y too it saturated the knees), and aimed at the foothold's height a
    # foot landed up to 1.5 mm off the field at 8.7° (Dog V2, tasks/rough.toml, measured)
    landing = (1.0 - contact) * contact_schedule(t + 2.0 * h, spec, cfg)[0]
    d = feet_pos[:, :2] - (feet_pos[:, :2] if state.feet_xy is None else state.feet_xy)
    if spec.rough is not None:
        dd = d - (d if state.feet_dxy is None else state.feet_dxy)
        k = (2.0 - contact_schedule(t + h, spec, cfg)[0])[:, None]  # steps to touchdown, on those two
        lands = feet_pos[:, :2] + k * d + 0.5 * k * (k + 1.0) * dd
        foothold = foothold.at[:, 2].add(rough(jnp.where(landing[:, None] > 0.5, lands, foothold[:, :2])))

    def phase_at(dt, in_stance):   # swing phase at t + dt, `in_stance` where the foot is down then
        c, s = contact_schedule(t + dt, spec, cfg)
        return jnp.where(c > 0.5, in_stance, s)

    s0 = liftoff_phase[:, None]
    phases = jnp.stack([phase_at(-h, 0.0), swing_phase, phase_at(h, 1.0)], axis=1)    # (4, 3)
    x = swing_trajectory(liftoff_pos, foothold, jnp.clip((phases - s0) / (1.0 - s0), 0.0, 1.0), spec)[0]
    if spec.jump is not None:
        x, foothold = _jump_feet(c, x, foothold, liftoff_pos, t)
    sw_pos, sw_vel, sw_acc = x[:, 1], (x[:, 1] - x[:, 0]) / h, (x[:, 2] - 2.0 * x[:, 1] + x[:, 0]) / h ** 2

    down = is_down[:, None]
    targets = Targets(
        base=base,
        feet_pos=jnp.where(down, stance_pos, sw_pos),
        feet_vel=jnp.where(down, 0.0, sw_vel),
        feet_acc=jnp.where(down, 0.0, sw_acc),
        contact=contact,
        landing=landing,
        foothold=foothold,
        # over rough ground the friction pyramid stands on the field's normal where the foot stands
        normals=None if spec.rough is None else rough_normal(stance_pos[:, :2], spec.rough, spec.rough_span),
    )
    return PlannerState(liftoff_pos, stance_pos, contact, state.ground_z, liftoff_phase, tread, feet_pos[:, :2], d), targets


def _jump_feet(c, x, foothold, liftoff_pos, t):
    """The swing samples x (4, 3 times, 3) and the footholds of a jump's feet (c: as `plan`'s)."""
    spec, cfg, h = c.ref, c.gait, c.h
    # a jump's feet rise with the base through the flight, the legs as they took off: the base's
    # reference then stays the CoM's ballistic path (legs drawn up under a flying body lower it:
    # Dog V2's 0.10 m jump peaked 17 mm under its reference with Catmull-Rom swings, measured)
    rise = jnp.stack([jnp.maximum(jump_profile(t + dt, spec, cfg)[0] - jnp.asarray(spec.jump)[2], 0.0)
                      for dt in (-h, 0.0, h)])
    x = x.at[:, :, 2].set(jnp.where(jnp.asarray(spec.jump)[0] > 0, liftoff_pos[:, 2:3] + rise, x[:, :, 2]))
    # a forward jump's feet travel with the base and reach ahead of it by v T_p over the flight, so they
    # land D ahead of where they took off, under the hips as they stood (`jump_travel`)
    jump = jnp.asarray(spec.jump)
    Tp, Tf, _, _ = _jump_times(spec)
    t3, t4 = jump_phases(t, spec, cfg)[2:4]
    reach = jump[4] * Tp / (Tp + Tf)
    ahead = jnp.stack([jump_travel(jnp.minimum(t + dt, t4), spec, cfg)[0] - jump_travel(t3, spec, cfg)[0]
                       + reach * _smootherstep((t + dt - t3) / Tf)[0] for dt in (-h, 0.0, h)])  # (held from t4)
    x = x.at[:, :, 0].set(jnp.where(jump[4] != 0, liftoff_pos[:, 0:1] + ahead, x[:, :, 0]))
    foothold = jnp.where(jump[4] != 0, foothold.at[:, 0].set(liftoff_pos[:, 0] + jump[4]), foothold)  # (the MPC's)
    return x, foothold
