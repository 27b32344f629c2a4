"""The differentiable closed-loop simulator: planner → QP whole-body controller →
semi-implicit Euler (paper eq. 13), one `lax.scan` over the N steps of a task.

    u_{k+1} = u_k + h u̇*_k,   q_{k+1} = q_k ⊕ h u_{k+1}

(⊕ integrates the base quaternion with the body-frame angular velocity), followed by a
Gauss–Newton projection of the closed-chain closures (`project_loops`). The rollout is
a pure function of the design vector p (and the host-computed stance guess), so
`jax.jacfwd` of it is the paper's direct sensitivity analysis and `jax.grad` its adjoint.
"""

from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp
from jax.scipy.linalg import cho_factor, cho_solve

from ..control import planner as pl
from ..control.qp import SOLUTION_NAME
from ..control.wbc import WBCConfig, control
from ..designs.base import Robot
from ..model import dynamics as dyn
from ..model import loops
from ..model import spatial as sp
from ..model.tree import joint_positions
from .initial_state import initial_state

H = 0.0083  # time step, s (paper §V-A)
N = 508  # steps per task


class TaskParams(NamedTuple):
    """The numbers of a task (paper Table I) as arrays, so one compiled rollout serves every task
    and `vmap` runs several at once."""

    height: jnp.ndarray
    velocity: jnp.ndarray
    trot: jnp.ndarray  # 1.0 trot, 0.0 stand


def task_params(names) -> TaskParams:
    """TaskParams of one task name (scalars) or a sequence of names (stacked)."""
    single = isinstance(names, str)
    specs = [pl.task(n) for n in ([names] if single else names)]
    arr = lambda xs: jnp.asarray(xs[0] if single else xs, dtype=float)  # noqa: E731
    return TaskParams(arr([s.height for s in specs]), arr([s.velocity for s in specs]), arr([float(s.trot) for s in specs]))


class Trajectory(NamedTuple):
    """Per-step records (leading axis: step k = 0…N−1; q, u are the states the controller saw)."""

    t: jnp.ndarray  # (N,)
    q: jnp.ndarray  # (N, nq) MuJoCo qpos convention
    u: jnp.ndarray  # (N, nv) MuJoCo qvel convention
    tau: jnp.ndarray  # (N, nτ)
    lam: jnp.ndarray  # (N, 4, 3) ground reaction forces on the feet, world frame
    contact: jnp.ndarray  # (N, 4) planned contact flags
    udot: jnp.ndarray  # (N, nv)
    base_ref: jnp.ndarray  # (N, 3) planner base position reference
    base_vel_ref: jnp.ndarray  # (N, 3)
    feet_pos: jnp.ndarray  # (N, 4, 3)
    feet_ref: jnp.ndarray  # (N, 4, 3)
    loop_residual: jnp.ndarray  # (N,) max |f_CKC|, m
    loop_cond: jnp.ndarray  # (N, n_loops) condition number of each loop's passive-joint Jacobian
    qp_primal: jnp.ndarray  # (N,) QP primal residual
    qp_dual: jnp.ndarray  # (N,) QP dual residual
    qp_iterations: jnp.ndarray  # (N,) interior-point iterations the QP needed


def project_loops(topo, geom, q):
    """Post-stabilisation: one Gauss–Newton step of the closures, q ← q − J⁺ f(q) (minimum norm).

    The Baumgarte rows keep f(q_{k+1}) = O(h³); this removes the rest (residual O(f²)), so the
    chains stay closed to ~1e-9 m over a whole run. The base columns of J_CKC are zero.
    """
    if not topo.loops:
        return q
    J = loops.loop_jacobian(topo, geom, q)[:, 6:]
    f = loops.closure(topo, geom, q).reshape(-1)
    # J Jᵀ is symmetric positive definite (the chains are independent): Cholesky, not LU,
    # whose pivoting took ~80 more small XLA operations per step, in each pass.
    return q.at[7:].add(-J.T @ cho_solve(cho_factor(J @ J.T), f))


def hip_offsets(topo, geom):
    """(4, 3) hip (HAA) joint positions in the base frame, per foot FL, FR, HL, HR (Raibert footholds)."""
    hip_bodies = jnp.array([topo.ancestors(topo.site_bodies[s])[-2] for s in topo.feet])
    return joint_positions(geom)[hip_bodies]


def control_step(topo, geom, wbc: WBCConfig, gait: pl.GaitConfig, spec: pl.TaskSpec, hip_offset, base0, q, u, t, ps):
    """Planner then WBC at the measured state (q, u), time t: (dynamics, targets, WBC output, planner state).

    The one controller step shared by our simulator and the MuJoCo validation loop."""
    D = dyn.dynamics(topo, geom, q, u)
    R = sp.quat_to_rot(q[3:7])
    hips = q[:3] + hip_offset @ R.T
    ps, tg = pl.plan(ps, t, spec, gait, q[:3], u[:3], hips, D.feet_pos, base0)
    return D, tg, control(topo, geom, wbc, q, u, D, R, tg), ps


def simulate(robot: Robot, p, guess, task: TaskParams, steps: int = N, wbc: WBCConfig = WBCConfig(),
             gait: pl.GaitConfig = pl.GaitConfig(), h: float = H, x0=None) -> Trajectory:
    """Roll out `task` from the stance state x0(p) (or from the given base-and-hinge q0 `x0`)."""
    topo = robot.topology
    spec = pl.TaskSpec("task", task.height, task.velocity, 0.0, task.trot)
    geom = robot.build(p)
    q0, u0 = initial_state(robot, p, guess)
    if x0 is not None:
        q0 = x0
    hip_offset = hip_offsets(topo, geom)
    feet0 = dyn.site_positions(topo, geom, q0)[jnp.array(topo.feet)]
    base0 = q0[:3]

    def step(carry, k):
        q, u, ps = carry
        t = k * h
        D, tg, out, ps = control_step(topo, geom, wbc, gait, spec, hip_offset, base0, q, u, t, ps)
        u_next = u + h * out.udot
        q_next = project_loops(topo, geom, dyn.integrate(q, u_next, h))
        rec = Trajectory(
            t=t, q=q, u=u, tau=out.tau, lam=out.lam_feet, contact=tg.contact, udot=out.udot,
            base_ref=tg.base.pos, base_vel_ref=tg.base.vel, feet_pos=D.feet_pos, feet_ref=tg.feet_pos,
            loop_residual=jnp.max(jnp.abs(loops.closure(topo, geom, q)), initial=0.0),
            loop_cond=loops.passive_condition_numbers(topo, geom, q),
            qp_primal=out.sol.primal_residual, qp_dual=out.sol.dual_residual, qp_iterations=out.sol.iterations,
        )
        return (q_next, u_next, ps), rec

    # The adjoint recomputes each step from its carry instead of storing the step's ~800
    # intermediates (their stores and loads cost more than the arithmetic); the QP's solution
    # is kept (qp.SOLUTION_NAME), so its interior-point iterations run once, forward only.
    step = jax.checkpoint(step, policy=jax.checkpoint_policies.save_only_these_names(SOLUTION_NAME))
    _, traj = jax.lax.scan(step, (q0, u0, pl.planner_init(feet0)), jnp.arange(steps))
    return traj
