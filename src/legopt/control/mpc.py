"""Convex centroidal MPC above the whole-body QP (Di Carlo et al., "Dynamic locomotion in the MIT
Cheetah 3 through convex model-predictive control", IROS 2018).

The robot as one rigid body: its mass, centre of mass and inertia about it read from the base block
of the design's mass matrix at the measured state (`body`: M[:6, :6] is the composite rigid body of
the whole tree), so they change with the design p and with the legs' pose. State x = (Θ, c, ω, ċ):
roll–pitch–yaw, CoM, world angular velocity, CoM velocity; inputs the ground forces f_i of the feet.
Linearized about the reference heading ψ (small roll and pitch, ω × Iω dropped), as Cheetah 3's:

    Θ̇ = R_z(ψ)ᵀ ω,   ω̇ = I_w⁻¹ Σ_i r_i × f_i,   c̈ = Σ_i f_i / m + g

with r_i = p_i − c the lever arms along the reference path, over N steps of dt = `every` · h, each
step's forces held (the double integrators integrated exactly). The feet's contacts come from the
task's schedule at each step's middle; a foot down now stays where it is, a swinging foot lands on the
planner's foothold, a later stance under its hip on the reference path. The cost Σ‖x_k − x_ref,k‖²_W
+ α‖f − f_w‖² (f_w: the weight shared by the feet down) tracks the planner's base reference (its CoM); every foot the schedule puts down keeps its
force in the WBC's friction pyramid with a normal force in [0, f_max], the others carry none.
Condensed to the forces alone (x = Φ x₀ + Γ f), it is solved by control/qp.py, whose implicit-function
derivatives carry the design gradient through the plan. The WBC then tracks the first step's forces
(control/wbc.py, the Targets' forces), re-planned every `every` control steps (sim/rollout.py, validate/loop.py).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from ..model import spatial as sp
from . import planner as pl
from .qp import QP, solve_qp


@dataclass(frozen=True)
class MPCConfig:
    """The MPC's horizon and weights (SI units): Cheetah 3's horizon (10 steps of ~30 ms) and state
    weights (roll, pitch, yaw; x, y, z; ω; ċ) but for roll and pitch (1 and 5, not 0.25: Dog V2's
    bound pitched 5.9° with theirs, 3.4° with these, measured), x and y (5, not 2: its stride speed
    missed by 0.053 m/s, 0.050 with 5) and α, the force regularization per N² (1e-8: at their 4e-5
    the plan traded 1–2° of pitch at rest for sharing the weight evenly)."""

    every: int = 4  # control steps per MPC step: dt = 4 h = 33 ms, re-planned at that rate
    # MPC steps that share one force vector (move blocking), summing to the horizon: the first two
    # steps their own, then pairs (Dog V2's pronk: 15 mm off its height with every step its own force
    # at 7.9 ms a plan, 28 mm with pairs throughout at 1.7 ms; measured)
    blocks: tuple = (1, 1, 2, 2, 2, 2)

    @property
    def horizon(self) -> int:
        return sum(self.blocks)
    w_rpy: tuple = (1.0, 5.0, 10.0)
    w_pos: tuple = (5.0, 5.0, 50.0)
    w_omega: tuple = (0.0, 0.0, 0.3)
    w_vel: tuple = (0.2, 0.2, 0.1)
    alpha: float = 1e-8
    max_normal: float = 1.0  # f_max per foot, × the robot's weight
    # The WBC's weight on ‖λ_i − f_i‖² for a stance foot the plan holds, per N², relative to its
    # tracking tasks in (m/s²)²: 10 N off costs as much as 5.5 m/s² of base-acceleration error (Dog V2's
    # bound: 0.01 left the base's PD in charge and missed the speed by 0.2 m/s; 1.0 pitched it 3.5°).
    w_track: float = 0.3
    qp_iterations: int = 30


class Plan(NamedTuple):
    """What the WBC tracks until the next re-plan."""

    forces: jax.Array  # (n_feet, 3) the first step's ground forces on the feet, ground frame
    on: jax.Array  # (n_feet,) 1.0 where the plan puts the foot down over its first step


class Body(NamedTuple):
    mass: jax.Array  # kg
    com: jax.Array  # (3,) CoM in the base frame
    inertia: jax.Array  # (3, 3) about the CoM, base frame


def centroid(M, R) -> Body:
    """The composite rigid body of the whole tree from the base block of M at base rotation R (base
    velocity: world-frame translation of the base origin, body-frame rotation): M_ll = m I,
    M_la = −m R [c]×, M_aa = I_c + m [c]×ᵀ[c]×."""
    m = M[0, 0]
    C = -(R.T @ M[:3, 3:6]) / m  # [c]×
    c = jnp.array([C[2, 1], C[0, 2], C[1, 0]])
    return Body(m, c, M[3:6, 3:6] - m * C.T @ C)


def rpy(R):
    """Roll, pitch, yaw (Z-Y-X) of rotation R."""
    return jnp.array([jnp.arctan2(R[2, 1], R[2, 2]), -jnp.arcsin(jnp.clip(R[2, 0], -1.0, 1.0)),
                      jnp.arctan2(R[1, 0], R[0, 0])])


def _rz(psi):
    c, s = jnp.cos(psi), jnp.sin(psi)
    z, o = 0.0 * c, 1.0 + 0.0 * c
    return jnp.array([[c, -s, z], [s, c, z], [z, z, o]])


def _horizon(c, t, dt, n):
    """Contacts (n, n_feet) at each step's middle and the base reference at each step's end."""
    ts = t + dt * jnp.arange(n)
    contact = jax.vmap(lambda s: pl.contact_schedule(s, c.ref, c.gait)[0])(ts + 0.5 * dt)
    base = jax.vmap(lambda s: pl.base_reference(s, c.ref, c.gait, c.base0))(ts + dt)
    return contact, base


def solve(c, D, q, u, t, tg: pl.Targets) -> Plan:
    """The MPC at the measured state (q, u), time t (c: control.step.Controller with its `mpc`; D: the
    dynamics there, its M and feet; tg: the planner's targets, its footholds on the ground)."""
    cfg, n, nf = c.mpc, c.mpc.horizon, len(c.topo.feet)
    dt = cfg.every * c.h
    R = sp.quat_to_rot(q[3:7])
    b = centroid(D.M, R)
    g = c.ref.gravity
    contact, base = _horizon(c, t, dt, n)

    # the measured state, yaw unwrapped about the reference's
    th = rpy(R)
    psi = base.rpy[0, 2]
    th = th.at[2].set(psi + jnp.arctan2(jnp.sin(th[2] - psi), jnp.cos(th[2] - psi)))
    w = R @ u[3:6]
    x0 = jnp.concatenate([th, q[:3] + R @ b.com, w, u[:3] + jnp.cross(w, R @ b.com)])

    # the reference's CoM: its base pose carries the CoM's offset
    Rref = jax.vmap(lambda r: _rz(r[2]) @ _ry(r[1]))(base.rpy)
    com_ref = base.pos + Rref @ b.com
    xref = jnp.concatenate([base.rpy, com_ref, base.omega, base.vel], axis=1)  # (n, 12)

    # feet along the horizon: down now and since → where it stands; the first landing of a swing →
    # the planner's foothold; a later stance → under its hip on the reference path
    now = tg.contact
    stay = jnp.cumprod(contact, axis=0) * now
    landed = jnp.cumsum(jnp.maximum(contact - jnp.concatenate([now[None], contact[:-1]]), 0.0), axis=0)
    hips = base.pos[:, None, :] + jnp.einsum("kij,fj->kfi", Rref, c.hips)
    hips = hips.at[..., 2].set(tg.foothold[:, 2])
    first = (landed == 1.0) & (now < 0.5)
    feet = jnp.where(stay[..., None] > 0.5, D.feet_pos[None],
                     jnp.where(first[..., None], tg.foothold[None], hips))
    r = feet - com_ref[:, None, :]  # (n, nf, 3)

    # x_{k+1} = A x_k + B_k f_k + d with A = I + N, N² = 0 (N: Θ ← dt R_zᵀ ω, c ← dt ċ), so A^m = I + m N
    # and x_k = x₀ + k (N x₀ + d) + k(k−1)/2 N d + Σ_{j<k} (I + (k−1−j) N) B_j f_j in closed form
    Rz = _rz(psi)
    Iw_inv = jnp.linalg.inv(R @ b.inertia @ R.T)
    eye = jnp.eye(3)
    N = jnp.zeros((12, 12)).at[0:3, 6:9].set(dt * Rz.T).at[3:6, 9:12].set(dt * eye)
    d = jnp.concatenate([jnp.zeros(3), 0.5 * dt**2 * g, jnp.zeros(3), dt * g])
    ang = jnp.einsum("ij,kfjl->kfil", Iw_inv, jax.vmap(jax.vmap(sp.skew))(r)) * contact[..., None, None]  # (n, nf, 3, 3)
    lin = contact[..., None, None] * eye / b.mass
    B = jnp.concatenate([0.5 * dt**2 * jnp.einsum("ij,kfjl->kfil", Rz.T, ang), 0.5 * dt**2 * lin, dt * ang, dt * lin],
                        axis=2)  # (n, nf, 12, 3): B_k's columns, per foot
    B = jnp.moveaxis(B, 1, 2).reshape(n, 12, 3 * nf)
    k = jnp.arange(1, n + 1)[:, None]  # x_k for k = 1 … n
    j = jnp.arange(n)[None, :]
    lag = jnp.where(j < k, (k - 1 - j).astype(float), -1.0)  # A^lag B_j; −1: j ≥ k, no term
    Gam = (lag >= 0)[..., None, None] * (B[None] + lag[..., None, None] * (N @ B)[None])  # (n, n, 12, 3 nf)
    # the forces are held over blocks of steps (move blocking, `blocks`: the QP has one force vector a
    # block, its cost an iteration ~ their number cubed), a block's force acting on the steps its foot is down
    of = np.repeat(np.arange(len(cfg.blocks)), cfg.blocks)  # each step's block
    nb = len(cfg.blocks)
    Gam = jnp.einsum("kjrc,jb->kbrc", Gam, jnp.asarray(np.eye(nb)[of]))
    nF = 3 * nf * nb
    Gam = jnp.moveaxis(Gam, 2, 1).reshape(12 * n, nF)
    kf = k.astype(float)
    phi = (x0[None] + kf * (N @ x0 + d)[None] + 0.5 * kf * (kf - 1.0) * (N @ d)[None]).reshape(-1)
    W = jnp.tile(jnp.concatenate([jnp.asarray(v, float) for v in (cfg.w_rpy, cfg.w_pos, cfg.w_omega, cfg.w_vel)]), n)
    down = jnp.stack([jnp.max(contact[of == j], axis=0) for j in range(nb)])  # (nb, nf): down in the block
    # α‖f − f_w‖², f_w the feet down sharing the weight: a regularization toward zero would trade the
    # horizon's end for smaller forces (the plan sagged: 245 N, then 23 N, under a 211 N dog at rest)
    share = down / jnp.maximum(jnp.sum(down, axis=1, keepdims=True), 1.0)
    f_w = (-b.mass * share[..., None] * g).reshape(-1)
    Q = Gam.T @ (W[:, None] * Gam) + cfg.alpha * jnp.eye(nF)
    cvec = Gam.T @ (W * (phi - xref.reshape(-1))) - cfg.alpha * f_w

    mu, fmax = c.wbc.mu, cfg.max_normal * b.mass * jnp.linalg.norm(g)
    cone = jnp.array([[1.0, 0.0, -mu], [-1.0, 0.0, -mu], [0.0, 1.0, -mu], [0.0, -1.0, -mu], [0.0, 0.0, -1.0],
                      [0.0, 0.0, 1.0]])
    on = down.reshape(-1)  # (nb nf,)
    G = jnp.kron(jnp.diag(on), cone)  # a foot the schedule lifts: rows 0 ≤ 1
    lim = jnp.where(on[:, None] > 0.5, jnp.array([0.0, 0.0, 0.0, 0.0, 0.0, 1.0]) * fmax, 1.0).reshape(-1)
    sol = solve_qp(QP(Q, cvec, jnp.zeros((0, nF)), jnp.zeros(0), G, lim), iterations=cfg.qp_iterations,
                   kappa=c.wbc.qp_kappa)
    return Plan(sol.z[:3 * nf].reshape(nf, 3), contact[0])


def _ry(th):
    c, s = jnp.cos(th), jnp.sin(th)
    z, o = 0.0 * c, 1.0 + 0.0 * c
    return jnp.array([[c, z, s], [z, o, z], [-s, z, c]])
