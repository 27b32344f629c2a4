"""Evaluate a design on the tasks of Table I: metrics per task and weighted, and the
tracking figures that say whether the controller really did its job.
"""

from __future__ import annotations

from functools import lru_cache

import jax
import jax.numpy as jnp
import numpy as np

from .. import metrics as mt
from ..control import planner as pl
from ..control.wbc import WBCConfig
from ..designs.base import Robot
from ..model import spatial as sp
from ..model.tree import total_mass
from .initial_state import solve_initial_state
from .rollout import H, N, Trajectory, simulate, task_params

TASKS = ("stand", "crouched-trot", "nominal-trot", "power-trot")
WEIGHTS = {name: pl.task(name).weight for name in TASKS}
SETTLE_CHECK = 0.5  # tracking figures count from this time on, s


@lru_cache(maxsize=None)
def rollout_fn(robot: Robot, steps: int, wbc: WBCConfig, gait: pl.GaitConfig, batched: bool):
    """Jitted p, guess, TaskParams → Trajectory (vmapped over tasks when `batched`)."""
    f = lambda p, g, task: simulate(robot, p, g, task, steps, wbc, gait)  # noqa: E731
    return jax.jit(jax.vmap(f, in_axes=(None, None, 0)) if batched else f)


def stride_speeds(traj: Trajectory, gait: pl.GaitConfig, h: float = H):
    """Mean forward speed, measured and referenced, over each whole stride after settling."""
    t = np.asarray(traj.t)
    x, xr = np.asarray(traj.q[:, 0]), np.asarray(traj.base_ref[:, 0])
    out = []
    start = gait.settle_time
    while start + gait.stride_period <= t[-1] + 1e-9:
        i, j = int(round(start / h)), int(round((start + gait.stride_period) / h))
        j = min(j, len(t) - 1)
        dt = t[j] - t[i]
        out.append(((x[j] - x[i]) / dt, (xr[j] - xr[i]) / dt, t[i]))
        start += gait.stride_period
    return out


def stance_drift(traj: Trajectory):
    """Largest displacement of a stance foot from where it touched down, per foot, m."""
    c = np.asarray(traj.contact) > 0.5
    pos = np.asarray(traj.feet_pos)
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


QP_TOL = 1e-6  # primal residual of a converged QP; the dual residual may be 1e3 × larger (it carries the barrier's κ)


def qp_converged(primal, dual, tol: float = QP_TOL):
    """Elementwise: finite residuals below the convergence thresholds."""
    primal, dual = np.asarray(primal), np.asarray(dual)
    return np.isfinite(primal) & np.isfinite(dual) & (primal <= tol) & (dual <= tol * 1e3)


def qp_failure(traj: Trajectory, tol: float = QP_TOL):
    """The first step whose QP did not converge (primal or dual residual above tol, or not finite), else None."""
    pr, du = np.asarray(traj.qp_primal), np.asarray(traj.qp_dual)
    bad = ~qp_converged(pr, du, tol)
    if not bad.any():
        return None
    k = int(np.argmax(bad))
    return {"step": k, "t": float(np.asarray(traj.t)[k]), "primal_residual": float(pr[k]), "dual_residual": float(du[k])}


def tracking(traj: Trajectory, task: str, gait: pl.GaitConfig, mu: float, h: float = H) -> dict:
    q, u, tau, lam = (np.asarray(a) for a in (traj.q, traj.u, traj.tau, traj.lam))
    finite = bool(np.isfinite(q).all() and np.isfinite(tau).all())
    k0 = min(int(round(SETTLE_CHECK / h)), len(q) - 1)  # short runs: at least the last step
    rpy = np.degrees(np.asarray(jax.vmap(lambda qq: sp.rot_to_rpy(sp.quat_to_rot(qq[3:7])))(traj.q)))
    c = np.asarray(traj.contact)[..., None] > 0.5
    fric = np.maximum(np.abs(lam[..., :2]) - mu * lam[..., 2:3], 0.0).max(axis=-1)
    fric = np.where(c[..., 0], np.maximum(fric, -lam[..., 2]), 0.0)
    figures = {
        "finite": finite,
        "height_error_max_m": float(np.abs(q[k0:, 2] - np.asarray(traj.base_ref[k0:, 2])).max()),
        "roll_pitch_max_deg": float(np.abs(rpy[:, :2]).max()),
        "stance_drift_max_m": stance_drift(traj),
        "loop_residual_max_m": float(np.asarray(traj.loop_residual).max()),
        "loop_condition_max": float(np.asarray(traj.loop_cond).max(initial=0.0)),
        "torque_max_Nm": float(np.abs(tau).max()),
        "friction_violation_N": float(fric.max()),
        "swing_force_max_N": float(np.abs(np.where(c, 0.0, lam)).max()),
        "qp_primal_residual_max": float(np.asarray(traj.qp_primal).max()),
        "qp_iterations_mean": float(np.asarray(traj.qp_iterations).mean()),
        "qp_iterations_max": int(np.asarray(traj.qp_iterations).max()),
        "qp_failure": qp_failure(traj),
    }
    spec = pl.task(task)
    strides = stride_speeds(traj, gait, h) if spec.trot else []
    if strides:  # whole strides only: a short run may hold none
        # tolerance: 10 % of the target speed; trotting in place gets 10 % of the nominal 0.4 m/s
        tol = 0.1 * max(spec.velocity, 0.4)
        figures["stride_speed_m_s"] = [round(v, 4) for v, _, _ in strides]
        figures["stride_speed_ref_m_s"] = [round(v, 4) for _, v, _ in strides]
        figures["stride_speed_error_max_m_s"] = float(max(abs(v - vr) for v, vr, _ in strides))
        figures["stride_speed_tolerance_m_s"] = tol
    return figures


def evaluate(robot: Robot, p, steps: int = N, tasks=TASKS, wbc: WBCConfig = WBCConfig(),
             gait: pl.GaitConfig = pl.GaitConfig()) -> dict:
    """Metrics and tracking figures of design p on `tasks` (all vmapped in one compiled rollout)."""
    p = np.asarray(p, dtype=float)
    solve_initial_state(robot, p)  # raises InfeasibleDesignError before any simulation
    guess = jnp.asarray(robot.initial_guess(p))
    trajs = rollout_fn(robot, steps, wbc, gait, True)(jnp.asarray(p), guess, task_params(list(tasks)))
    topo = robot.topology
    mass = float(total_mass(robot.build(p)))
    per_task = {}
    for i, name in enumerate(tasks):
        tr = jax.tree_util.tree_map(lambda a: a[i], trajs)
        m = {k: float(v) for k, v in mt.all_metrics(tr.u, tr.tau, topo.actuated_dofs).items()}
        dist = float(tr.q[-1, 0] - tr.q[0, 0])
        m["cost_of_transport"] = float(mt.cost_of_transport(tr.u, tr.tau, topo.actuated_dofs, mass, dist, H))
        m["peak_torque_Nm"] = float(mt.peak_torque(tr.tau))
        per_task[name] = {"metrics": m, "tracking": tracking(tr, name, gait, wbc.mu)}
    wsum = sum(WEIGHTS[n] for n in tasks)
    weighted = {k: sum(WEIGHTS[n] * per_task[n]["metrics"][k] for n in tasks) / wsum for k in mt.METRICS}
    return {"robot": robot.name, "params": dict(zip(robot.names, map(float, p))), "steps": steps,
            "tasks": per_task, "weighted": weighted, "trajectories": trajs}
