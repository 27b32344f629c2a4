"""Tracking figures: did the controller do its job? One implementation for both engines' per-step
records (sim.record.Record), of which it reads

    t, q, tau, lam, contact, base_ref, feet_pos, loop_residual, loop_cond, range_violation, qp_primal, qp_dual

(per control step; q in MuJoCo's qpos convention, lam the controller's contact forces, feet_pos
the foot sites — sphere centres — whose heights at the first step are the ground's).
"""

from __future__ import annotations

import math

import jax
import jax.numpy as jnp
import numpy as np

from ..control import planner as pl
from ..control.planner import GaitConfig
from ..control.qp import converged
from .tasks import H

SETTLE_CHECK = 0.5  # tracking figures count from this time on, s
# A run that leaves its reference height by more than this after SETTLE_CHECK, or rolls or pitches
# more than this, fell (MuJoCo's validation stops there: validate.loop.FallCriteria).
FALL_HEIGHT_M = 0.05
FALL_ROLL_PITCH_DEG = 30.0
STATUSES = ("tracked", "diverged", "fell")
FLIGHT_CLEARANCE_M = 1e-3  # every foot this far above the ground: in flight (a jump's figures)  # what a simulated task's figures say of it


def stride_speeds(rec, gait: GaitConfig, h: float = H, stride_period: float | None = None):
    """Mean speed, measured and referenced, over each whole stride after settling: the base's travel
    along the reference's travel over the stride (+x where the reference stays put), so a turning
    task's arc is measured along itself."""
    T = gait.stride_period if stride_period is None else stride_period
    t = np.asarray(rec.t)
    xy, xyr = np.asarray(rec.q[:, :2]), np.asarray(rec.base_ref[:, :2])
    out = []
    start = gait.settle_time
    while start + T <= t[-1] + 1e-9:
        i, j = int(round(start / h)), int(round((start + T) / h))
        j = min(j, len(t) - 1)
        dt = t[j] - t[i]
        d, dr = xy[j] - xy[i], xyr[j] - xyr[i]
        n = np.linalg.norm(dr)
        e = dr / n if n > 1e-9 else np.array([1.0, 0.0])
        out.append((float(d @ e / dt), float(dr @ e / dt), float(t[i])))
        start += T
    return out


def heading_error_max_deg(rec, spec, gait: GaitConfig, k0: int = 0) -> float:
    """Largest |yaw − ψ_ref| from step k0 on, degrees; ψ_ref = Ω τ, τ the integral of the velocity ramp
    (planner.base_reference, in closed form here)."""
    q, t = np.asarray(rec.q, dtype=float), np.asarray(rec.t, dtype=float)
    w, x, y, z = (q[:, 3 + i] for i in range(4))
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    T, tv = gait.ramp_time, t - gait.settle_time
    s = np.clip(tv / T, 0.0, 1.0)
    psi = spec.yaw_rate * (T * s ** 4 * (2.5 - 3 * s + s * s) + np.maximum(tv - T, 0.0))
    return float(np.degrees(np.abs(np.angle(np.exp(1j * (yaw - psi)))))[k0:].max())


def ground_clearance(feet, ref):
    """Each foot's height above the ground under it, (…, N, n_feet): its height less its height at the
    start (the flat ground it stood on) and the ground's rise under it, stairs and rough ground (ref: one
    task's Reference row; control/planner.terrain_height)."""
    feet = jnp.asarray(feet)
    ground = (ref.stairs, ref.rough, ref.rough_span)
    rise = pl.terrain_height(feet[..., :2], *ground) - pl.terrain_height(feet[..., :1, :, :2], *ground)
    return np.asarray(feet[..., 2] - feet[..., :1, :, 2] - rise)


def pitch_reference_deg(base_ref, stairs):
    """(N,) the base's pitch reference, degrees, at the reference positions base_ref (N, 3): zero but
    over stairs (planner.stairs_pose)."""
    x = jnp.asarray(np.asarray(base_ref)[:, 0])
    stairs = None if stairs is None else jnp.asarray(stairs)
    return np.degrees(np.asarray(pl.stairs_pose(x, 0.0 * x, 0.0 * x, stairs)[1][0]))


def stance_drift(rec):
    """Largest displacement of a stance foot from where it touched down, per foot, m."""
    c = np.asarray(rec.contact) > 0.5
    pos = np.asarray(rec.feet_pos)
    worst = 0.0
    for f in range(c.shape[1]):
        k = 0
        while k < len(c):
            if c[k, f]:
                k0 = k
                while k < len(c) and c[k, f]:
                    k += 1
                seg = pos[k0:k, f]
                worst = max(worst, float(np.linalg.norm(seg - seg[0], axis=1).max()))
            else:
                k += 1
    return worst


def qp_failure(rec):
    """The first step whose QP did not converge (primal or dual residual above tolerance, or not finite), else None."""
    pr, du = np.asarray(rec.qp_primal), np.asarray(rec.qp_dual)
    bad = ~converged(pr, du)
    if not bad.any():
        return None
    k = int(np.argmax(bad))
    return {"step": k, "t": float(np.asarray(rec.t)[k]), "primal_residual": float(pr[k]), "dual_residual": float(du[k])}


def roll_pitch_deg(q):
    """(N, 2) roll and pitch of the base, degrees, from qpos rows (unit quaternion w, x, y, z):
    `model.spatial.rot_to_rpy` of its rotation, in NumPy (the MuJoCo loop asks every step)."""
    w, x, y, z = (np.asarray(q, dtype=float)[:, 3 + i] for i in range(4))
    r20, r21, r22 = 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)
    return np.degrees(np.stack([np.arctan2(r21, r22), np.arcsin(np.clip(-r20, -1.0, 1.0))], axis=-1))


def tracking(rec, problem, i: int, stride_period: float | None = None) -> dict:
    """The figures of the record of task i of `problem` (sim.problem.Problem; see the module doc for the
    fields it reads); stride_period: the task's as it ran (None: the gait's)."""
    spec, gait, mu, h, nominal_speed = problem.tasks[i], problem.gait, problem.wbc.mu, problem.h, problem.nominal_speed
    q, tau, lam = (np.asarray(a) for a in (rec.q, rec.tau, rec.lam))
    n = len(q)
    if n == 0:
        return {}
    k0 = min(int(round(SETTLE_CHECK / h)), n - 1)  # short runs: at least the last step
    c = np.asarray(rec.contact)[..., None] > 0.5
    fric = np.maximum(np.abs(lam[..., :2]) - mu * lam[..., 2:3], 0.0).max(axis=-1)
    fric = np.where(c[..., 0], np.maximum(fric, -lam[..., 2]), 0.0)
    feet = np.asarray(rec.feet_pos)
    ref = jax.tree_util.tree_map(lambda a: jnp.asarray(a)[i], problem.refs)
    stairs = ref.stairs
    above = ground_clearance(feet, ref)  # height of each foot above the ground under it
    rp = roll_pitch_deg(q) - np.stack([0.0 * q[:, 0], pitch_reference_deg(rec.base_ref, stairs)], axis=-1)
    figures = {
        "finite": bool(np.isfinite(q).all() and np.isfinite(tau).all()),
        # a stance foot off the ground, and a swing foot below it
        "stance_height_error_max_m": float(np.abs(np.where(c[..., 0], above, 0.0)).max()),
        "swing_penetration_max_m": float(np.maximum(np.where(c[..., 0], 0.0, -above), 0.0).max()),
        "height_error_max_m": float(np.abs(q[k0:, 2] - np.asarray(rec.base_ref[k0:, 2])).max()),
        "roll_pitch_max_deg": float(np.abs(rp).max()),  # from the reference's (level but over stairs)
        "stance_drift_max_m": stance_drift(rec),
        "loop_residual_max_m": float(np.asarray(rec.loop_residual).max()),
        "loop_condition_max": float(np.asarray(rec.loop_cond).max(initial=0.0)),
        "joint_range_violation_max_rad": float(np.asarray(rec.range_violation).max(initial=0.0)),
        "torque_max_Nm": float(np.abs(tau).max()),
        "friction_violation_N": float(fric.max()),
        "swing_force_max_N": float(np.abs(np.where(c, 0.0, lam)).max()),
        "qp_primal_residual_max": float(np.nanmax(np.asarray(rec.qp_primal))),
        "qp_failure": qp_failure(rec),
    }
    if spec.yaw_rate or spec.lateral_speed:
        figures["heading_error_max_deg"] = heading_error_max_deg(rec, spec, gait, k0)
    if spec.jump_height:  # the apex above the stance height, and how long every foot was off the ground
        stance = float(np.asarray(problem.refs.height)[i])
        figures["jump_height_m"] = float(q[:, 2].max() - stance)
        figures["jump_height_target_m"] = float(spec.jump_height)
        figures["jump_height_error"] = figures["jump_height_m"] / spec.jump_height - 1.0
        figures["flight_time_s"] = float(h * (above.min(axis=-1) > FLIGHT_CLEARANCE_M).sum())
        if spec.jump_distance:  # how far the base went, start to end (the jump is all it does)
            figures["jump_distance_m"] = float(q[-1, 0] - q[0, 0])
            figures["jump_distance_error"] = figures["jump_distance_m"] / spec.jump_distance - 1.0
    flights = float(np.asarray(problem.refs.bounce)[i])
    if flights:  # a gait with flights: the share of the time no foot bore weight (the ground's normal forces
        # under 1 % of their mean, the weight), against the plan's (a flying trot's feet rise < 1 mm in its flights)
        fz = np.asarray(rec.grf)[k0:, :, 2].sum(axis=-1)
        airborne = fz < 0.01 * fz.mean()
        figures["flight_time_s"] = float(h * airborne.sum())
        figures["flight_fraction"] = float(airborne.mean())
        figures["flight_fraction_planned"] = float(1.0 - flights * np.asarray(problem.refs.duty_factor)[i])
    strides = stride_speeds(rec, gait, h, stride_period) if spec.stepping else []
    if strides:  # whole strides only: a short run may hold none
        # tolerance: 10 % of the target speed; stepping in place gets 10 % of the nominal trot's speed
        figures["stride_speed_m_s"] = [round(v, 4) for v, _, _ in strides]
        figures["stride_speed_ref_m_s"] = [round(v, 4) for _, v, _ in strides]
        figures["stride_speed_error_max_m_s"] = float(max(abs(v - vr) for v, vr, _ in strides))
        figures["stride_speed_tolerance_m_s"] = 0.1 * max(math.hypot(spec.speed, spec.lateral_speed), nominal_speed)
    return figures


def outcome(figures: dict) -> tuple[str, str]:
    """One of STATUSES for a task's tracking figures, and why ("" when it tracked): diverged (a state or
    torque not finite, a QP that stopped converging), fell (FALL_HEIGHT_M, FALL_ROLL_PITCH_DEG)."""
    if not figures.get("finite", True):
        return "diverged", "its state or torques became non-finite"
    f = figures.get("qp_failure")
    if f:
        return "diverged", (f"its QP stopped converging at step {f['step']} (t = {f['t']:.3f} s): the figures after it "
                            f"are not physical")
    dz, rp = figures.get("height_error_max_m", 0.0), figures.get("roll_pitch_max_deg", 0.0)
    if dz > FALL_HEIGHT_M:
        return "fell", f"its base left the reference height by {dz * 1e3:.0f} mm (> {FALL_HEIGHT_M * 1e3:.0f} mm)"
    if rp > FALL_ROLL_PITCH_DEG:
        return "fell", f"its base rolled or pitched {rp:.0f}° (> {FALL_ROLL_PITCH_DEG:g}°)"
    return "tracked", ""
