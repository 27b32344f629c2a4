"""QP whole-body controller (paper §III-C, eq. 5–7).

Decision variables z = [u̇, τ, λ_feet, λ_loops, σ] (n_u + n_τ + 3·n_feet + 2·n_loops + n_planar).

Equalities A z = b (eq. 6):
  * dynamics        M u̇ − Sᵀτ − J_feetᵀλ_feet − J_CKCᵀλ_loops = −h
  * stance feet     J_i u̇ = −½J̇_i u − (1/h) J_i u − K_p (r_i − r_i^td)   (eq. 2, stabilised in discrete time)
                    (+ n_i σ_i on a planar leg, below)
  * swing feet      λ_i = 0
  * closed chains   J_CKC u̇ = −J̇_CKC u − 2α J_CKC u − β² f_CKC  (eq. 4, Baumgarte, gains from h)
Inequalities G z ≤ l:
  * |τ| ≤ τ̄, each actuator's torque limit (eq. 7; the topology's `torque_limits`), and within it,
    for a robot with motors, their torque–speed lines at the measured speeds (model/drive.py)
  * friction pyramid on stance feet (Bellicoso et al. 2016, eq. 29): |λx|, |λy| ≤ μ λz, λz ≥ 0 (over rough
    ground on the field's normal under the foot);
    a swing foot's rows become 0 ≤ 1 so the interior point keeps a strict interior.
Objective ½ zᵀQz + cᵀz: weighted least squares of base 6-D tracking (PD on the planner's
reference), swing-foot tracking, torque minimisation, plus a small regularisation of u̇
and λ that makes Q positive definite; under the centroidal MPC (control/mpc.py) also the
tracking of its planned ground forces, w ‖λ_i − f_i‖² on the stance feet it holds. The
contact-foot position tracking acts through the stance rows' stabilisation term (K_p, K_d),
where it is enforced exactly.

A planar leg (Solo-8's: hip pitch and knee, one axis) cannot move its foot along its plane's normal
n_i relative to the base, so its stance rows along n_i are the base's: four such feet put four rows
on the base's three lateral motions, and A loses its full row rank. Each planar foot gets a slack σ_i
along n_i, weighted by `slip_weight`: A has full rank again, and a foot slips sideways only as much as
the other feet make it. A swing foot's tracking drops the n_i component its hinges cannot reach.
Robots without planar legs build the same QP as before, to the bit.

Contact flags blend rows (c·row_stance + (1−c)·row_swing), so the QP keeps static shapes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import jax.numpy as jnp

from ..model import loops
from ..model.dynamics import Dynamics, torque_bounds
from .planner import Targets
from .qp import QP, QPSolution, solve_qp


@dataclass(frozen=True)
class WBCConfig:
    """Every gain and weight of the controller (SI units; gains in 1/s² and 1/s).

    PD gains are chosen critically damped (K_d = 2√K_p) and well inside the stability
    region of semi-implicit Euler at h = 8.3 ms (h·K_d ≪ 2).
    """

    # Horizontal position is held softly: over a diagonal pair of point feet no moment about
    # the support line exists, so lateral balance comes from foot placement (Raibert), and a
    # stiff x–y position task only saturates the hips. Height is held stiffly.
    base_kp_lin: tuple = (25.0, 25.0, 400.0)  # x, y, z position
    base_kd_lin: tuple = (10.0, 10.0, 40.0)
    base_kp_ang: tuple = (400.0, 400.0, 100.0)  # roll, pitch, yaw
    base_kd_ang: tuple = (40.0, 40.0, 20.0)
    # Feet, in discrete time (gains tied to the step h in `assemble`): semi-implicit Euler moves a
    # foot by h·(J u − ½h·J̇u) + h²·a over a step, a = J u̇ + J̇u, so the PD law a = a_ref +
    # K_p (r_ref − r) + K_d (v_ref − (J u − ½h·J̇u)), i.e. the row J u̇ = a_ref + K_p (r_ref − r) +
    # K_d (v_ref − J u) − c J̇u with c = 1 − ½h·K_d, gives the sampled error e_{k+1} − 2e_k + e_{k−1}
    # = −h²K_p e_k − h K_d (e_k − e_{k−1}) + O(h³) when the planner's v_ref, a_ref are the backward
    # and second differences of its samples (they are). Swing: soft (critically damped, ω = 30 rad/s),
    # except in z on the last two swing steps, which are deadbeat (K_p = 1/h², K_d = 1/h, c = ½, the
    # loops' gains): the foot is put on the spline's last sample, then on the foothold, never below
    # the ground (measured before: stance feet touched down up to 1.5 mm above it, swing feet
    # dipped up to 2–7 mm below it at a power trot).
    swing_kp: float = 900.0
    swing_kd: float = 60.0
    # Contact feet, enforced in the stance rows: K_d = 1/h with c = ½ absorbs a landing foot's speed
    # in the step after touchdown and leaves no O(h²) drift (c = 1 let a power-trot stance foot
    # drift 0.3 mm); the position error then decays as (1 − h²K_p)^k = e^(−t/τ), K_p = 1/(h τ).
    # τ = 75 ms, several times the ground's own contact time constant in MuJoCo (20 ms): a
    # deadbeat K_p = 1/h² pulls a foot sunk into soft ground back up within a step, and it
    # bounces off (MuJoCo, Dog V2 NOMINAL TROT: fell at 2.19 s, measured).
    stance_time_constant: float = 0.075
    w_base_lin: float = 1.0
    w_base_ang: float = 1.0
    w_swing: float = 1.0
    w_torque: float = 1e-4  # torque minimisation, relative to tracking in (m/s²)²
    reg_udot: float = 1e-6
    reg_force: float = 1e-7
    # Closed chains, J u̇ = −c J̇u − 2α J u − β² f: 2α = 1/h and β² = 1/h² come from the step h
    # (loops.baumgarte_rhs); c = ½ because semi-implicit Euler moves q with the step's midpoint velocity.
    loop_jdu: float = 0.5
    mu: float = 0.7
    qp_iterations: int = 25
    qp_kappa: float = 1e-6
    # Stance feet of planar legs, along the leg's normal: the weight of the slack σ (module docstring),
    # relative to tracking in (m/s²)²; 10³ keeps a standing Solo-8's feet within µm of their holds.
    slip_weight: float = 1e3


class WBCOutput(NamedTuple):
    udot: jnp.ndarray
    tau: jnp.ndarray
    lam_feet: jnp.ndarray  # (n_feet, 3) world-frame ground reaction forces on the feet
    lam_loops: jnp.ndarray
    sol: QPSolution


def _orientation_error(R, rpy):
    """Rotation error toward the reference of pitch rpy[1] (zero but over stairs) and heading rpy[2],
    world frame (vee of the skew part of R_ref Rᵀ − R R_refᵀ, R_ref = R_z(yaw) R_y(pitch))."""
    c, s = jnp.cos(rpy[2]), jnp.sin(rpy[2])
    zero, one = 0.0 * c, 1.0 + 0.0 * c
    R_ref = jnp.array([[c, -s, zero], [s, c, zero], [zero, zero, one]])
    cp, sp = jnp.cos(rpy[1]), jnp.sin(rpy[1])
    R_ref = R_ref @ jnp.array([[cp, zero, sp], [zero, one, zero], [-sp, zero, cp]])
    E = R_ref @ R.T - R @ R_ref.T
    return 0.5 * jnp.array([E[2, 1], E[0, 2], E[1, 0]])


def friction_pyramid(n, mu):
    """The friction pyramid's rows (..., 5, 3) on unit normals n (..., 3): |λ·t₁|, |λ·t₂| ≤ μ λ·n, λ·n ≥ 0,
    t₁ the x axis projected onto the tangent plane, t₂ = n × t₁ (n = +z gives the flat pyramid exactly)."""
    t1 = jnp.zeros_like(n).at[..., 0].set(1.0) - n[..., :1] * n
    t1 = t1 / jnp.linalg.norm(t1, axis=-1, keepdims=True)
    t2 = jnp.cross(n, t1)
    return jnp.stack([t1 - mu * n, -t1 - mu * n, t2 - mu * n, -t2 - mu * n, -n], axis=-2)


def assemble(c, q, u, D: Dynamics, base_R, tg: Targets) -> QP:
    """The QP of one control step at the measured state (q, u) (D: its dynamics; base_R: the base's
    rotation; c: the step's control.step.Controller: its topology, geometry, WBCConfig, step h, and
    the task reference's `wbc_scale`, factors on w_base_lin, w_base_ang, w_swing, w_torque). Targets
    with forces (the centroidal MPC's plan, control/mpc.py) have them tracked by the stance feet the
    plan holds, in a task that asks for the MPC."""
    topo, geom, cfg, h, scale = c.topo, c.geom, c.wbc, c.h, c.ref.wbc_scale
    w_lin, w_ang, w_sw, w_tau = (scale[i] * w for i, w in
                                 enumerate((cfg.w_base_lin, cfg.w_base_ang, cfg.w_swing, cfg.w_torque)))
    nv, nt, nl = topo.nv, topo.nu_act, 2 * len(topo.loops)
    nf = len(topo.feet)
    nλ = 3 * nf
    planar = [(i, a) for i, a in enumerate(topo.plane_normals) if a is not None]
    n = nv + nt + nλ + nl + len(planar)
    iu, it, iff = slice(0, nv), slice(nv, nv + nt), slice(nv + nt, nv + nt + nλ)
    S = topo.selection()
    c_flag = tg.contact  # (nf,)
    J_ckc = loops.loop_jacobian(topo, geom, q)
    J_feet = D.J_feet.reshape(nλ, nv)

    # --- objective: Σ w ‖A_t z − b_t‖² + torque and regularisation terms. Every task acts on
    # u̇ alone, so its Gauss–Newton terms fill only the (nv × nv) block of Q (built there, then
    # padded: the dense n-wide products cost most of the adjoint's time in assembly).
    bt = tg.base
    a_lin = bt.acc + jnp.asarray(cfg.base_kp_lin) * (bt.pos - q[:3]) + jnp.asarray(cfg.base_kd_lin) * (bt.vel - u[:3])
    omega_w = base_R @ u[3:6]
    a_ang_w = jnp.asarray(cfg.base_kp_ang) * _orientation_error(base_R, bt.rpy) + jnp.asarray(cfg.base_kd_ang) * (bt.omega - omega_w) + bt.domega
    swing = (1.0 - c_flag)[:, None]
    land = jnp.zeros((nf, 3)).at[:, 2].set(tg.landing) > 0.5  # z of a foot on its last two swing steps
    kp = jnp.where(land, 1.0 / h**2, cfg.swing_kp)
    kd = jnp.where(land, 1.0 / h, cfg.swing_kd)
    a_feet = tg.feet_acc + kp * (tg.feet_pos - D.feet_pos) + kd * (tg.feet_vel - D.feet_vel)
    J_sw = swing[:, :, None] * D.J_feet
    b_sw = swing * (a_feet - jnp.where(land, 0.5, 1.0 - 0.5 * h * cfg.swing_kd) * D.Jdu_feet)
    normals = jnp.stack([base_R @ jnp.asarray(a) for _, a in planar]) if planar else None
    if planar:  # a planar leg's swing foot: only what its hinges reach (I − n nᵀ)
        idx = jnp.array([i for i, _ in planar])
        P = jnp.eye(3) - normals[:, :, None] * normals[:, None, :]
        J_sw = J_sw.at[idx].set(P @ J_sw[idx])
        b_sw = b_sw.at[idx].set(jnp.einsum("kij,kj->ki", P, b_sw[idx]))
    J_sw, b_sw = J_sw.reshape(nλ, nv), b_sw.reshape(nλ)
    Q_base = jnp.zeros((6, 6)).at[:3, :3].set(w_lin * jnp.eye(3)).at[3:, 3:].set(w_ang * base_R.T @ base_R)
    # u̇[3:6] is the body-frame angular acceleration: R u̇ = ω̇_world
    c_base = -jnp.concatenate([w_lin * a_lin, w_ang * base_R.T @ a_ang_w])
    Q_uu = w_sw * J_sw.T @ J_sw + jnp.pad(Q_base, ((0, nv - 6), (0, nv - 6)))
    c_u = -w_sw * J_sw.T @ b_sw + jnp.pad(c_base, (0, nv - 6))
    reg = jnp.concatenate([jnp.full(nv, cfg.reg_udot), jnp.full(nt, w_tau), jnp.full(nλ + nl, cfg.reg_force),
                           jnp.full(len(planar), cfg.slip_weight)])
    cvec = jnp.pad(c_u, (0, n - nv))
    if tg.forces is not None:  # w ‖λ_i − f_i‖² on the stance feet the plan holds
        w_f = jnp.repeat(c.mpc.w_track * c.ref.mpc * c_flag * tg.forces_on, 3)
        reg = reg.at[iff].add(w_f)
        cvec = cvec.at[iff].add(-w_f * tg.forces.reshape(nλ))
    Q = jnp.pad(Q_uu, ((0, n - nv), (0, n - nv))) + jnp.diag(reg)

    # --- equalities
    dyn_rows = jnp.concatenate([D.M, -S.T, -J_feet.T, -J_ckc.T, jnp.zeros((nv, len(planar)))], axis=1)
    stance = jnp.repeat(c_flag, 3)[:, None]
    contact_rows = stance * jnp.concatenate([J_feet, jnp.zeros((nλ, n - nv))], axis=1) + (1.0 - stance) * jnp.zeros(
        (nλ, n)
    ).at[:, iff].set(jnp.eye(nλ))
    for k, (i, _) in enumerate(planar):  # J_i u̇ − n_i σ_i = w_i (a stance foot may slip along n_i)
        contact_rows = contact_rows.at[3 * i:3 * i + 3, n - len(planar) + k].set(-c_flag[i] * normals[k])
    w_feet = -0.5 * D.Jdu_feet - D.feet_vel / h - (D.feet_pos - tg.feet_pos) / (h * cfg.stance_time_constant)
    contact_rhs = jnp.repeat(c_flag, 3) * w_feet.reshape(nλ)
    loop_rows = jnp.concatenate([J_ckc, jnp.zeros((nl, n - nv))], axis=1)
    A = jnp.concatenate([dyn_rows, contact_rows, loop_rows])
    b = jnp.concatenate([-D.h, contact_rhs, loops.baumgarte_rhs(topo, geom, q, u, h, cfg.loop_jdu)])

    # --- inequalities
    G_tau = jnp.zeros((2 * nt, n)).at[:nt, it].set(jnp.eye(nt)).at[nt:, it].set(-jnp.eye(nt))
    if geom.drive is None:
        l_tau = jnp.tile(jnp.asarray(topo.torque_limits, dtype=float), 2)
    else:  # the motors' torque–speed lines at the measured speeds
        lo, hi = torque_bounds(topo, geom, u)
        l_tau = jnp.concatenate([hi, -lo])
    mu = cfg.mu
    if tg.normals is None:  # flat ground (a slope's is the ground frame's z)
        pyramid = jnp.array([[1.0, 0.0, -mu], [-1.0, 0.0, -mu], [0.0, 1.0, -mu], [0.0, -1.0, -mu], [0.0, 0.0, -1.0]])
        G_fr = jnp.kron(jnp.diag(c_flag), pyramid)
    else:  # over rough ground each foot's pyramid on the normal under it (its edges along x and y as on the flat)
        rows = c_flag[:, None, None] * friction_pyramid(tg.normals, mu)  # (nf, 5, 3), block-diagonal below
        G_fr = jnp.einsum("ij,ikl->ikjl", jnp.eye(nf), rows).reshape(5 * nf, nλ)
    G_fr = jnp.pad(G_fr, ((0, 0), (nv + nt, nl + len(planar))))  # a pyramid per stance foot
    l_fr = jnp.repeat(1.0 - c_flag, 5)
    G = jnp.concatenate([G_tau, G_fr])
    l = jnp.concatenate([l_tau, l_fr])
    return QP(Q, cvec, A, b, G, l)


def control(c, q, u, D: Dynamics, base_R, tg: Targets) -> WBCOutput:
    """The WBC's answer at the measured state: the QP of `assemble`, solved."""
    sol = solve_qp(assemble(c, q, u, D, base_R, tg), iterations=c.wbc.qp_iterations, kappa=c.wbc.qp_kappa)
    nv, nt, nλ, nl = c.topo.nv, c.topo.nu_act, 3 * len(c.topo.feet), 2 * len(c.topo.loops)
    z = sol.z
    return WBCOutput(z[:nv], z[nv : nv + nt], z[nv + nt : nv + nt + nλ].reshape(-1, 3), z[nv + nt + nλ : nv + nt + nλ + nl],
                     sol)
