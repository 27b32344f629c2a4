"""The initial state x0(p) of eq. 8: f0(x0, p) = 0, and its sensitivity s0 = dx0/dp (eq. 9).

f0 stacks every loop closure, each foot under its hip at the robot's nominal body height
(base at (0, 0, robot.nominal_height), level), HAA = 0 and zero velocity. It is square in the hinge angles.
Newton's method solves it from the robot's analytic guess in the intended assembly mode;
`jax.lax.custom_root` differentiates the root by the implicit function theorem, so
`jax.jacfwd` / `jax.grad` through `initial_state` give exactly eq. 9 — the Newton
iterations themselves are never differentiated.
"""

from __future__ import annotations

from functools import partial
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from ..designs.base import Robot
from ..errors import InfeasibleDesignError
from ..model import dynamics as dyn
from ..model import loops
from ..model.tree import ROLL_AXIS, joint_positions

NEWTON_ITERATIONS = 12
CLOSURE_TOL = 1e-10


def full_q(qj, height):
    """q of the stance pose: base at (0, 0, height), level, hinges qj."""
    return jnp.concatenate([jnp.array([0.0, 0.0, height, 1.0, 0.0, 0.0, 0.0]), qj])


def stance_residual(robot: Robot, geom, qj):
    """f0 restricted to positions (velocities are zero): loops, feet under hips, HAA = 0 (geom:
    `robot.build(p)`)."""
    topo = robot.topology
    q = full_q(qj, robot.nominal_height)
    feet = dyn.site_positions(topo, geom, q)[jnp.array(topo.feet)]
    hips_world = joint_positions(geom)[jnp.array(topo.hip_bodies)] + q[:3]
    target_z = topo.foot_radius  # the sphere foot rests on the ground
    haa = jnp.array([qj[i - 1] for i in range(1, topo.nb) if tuple(map(abs, topo.axes[i])) == ROLL_AXIS])  # ±x
    return jnp.concatenate([
        loops.closure(topo, geom, q).reshape(-1),
        (feet[:, 0] - hips_world[:, 0]),
        (feet[:, 2] - target_z),
        haa,
    ])


def _newton(f, x0):
    def both(y):
        r = f(y)
        return r, r

    def step(_, x):
        J, r = jax.jacfwd(both, has_aux=True)(x)  # f traced once for its value and its Jacobian
        return x - jnp.linalg.solve(J, r)

    return jax.lax.fori_loop(0, NEWTON_ITERATIONS, step, x0)


def stance_angles(robot: Robot, p, guess):
    """Hinge angles of the stance pose; derivatives w.r.t. p by the implicit function theorem."""
    geom = robot.build(p)  # closed over: custom_root differentiates through it to p
    f = lambda qj: stance_residual(robot, geom, qj)  # noqa: E731
    tangent_solve = lambda g, y: jnp.linalg.solve(jax.jacfwd(g)(y), y)  # noqa: E731
    return jax.lax.custom_root(f, jax.lax.stop_gradient(guess), lambda f_, x0: _newton(f_, x0), tangent_solve)


def initial_state(robot: Robot, p, guess):
    """x0 = (q0, u0) as JAX arrays, differentiable w.r.t. p (guess: `robot.initial_guess(p)`)."""
    q0 = full_q(stance_angles(robot, p, guess), robot.nominal_height)
    return q0, jnp.zeros(robot.topology.nv)


class StanceReport(NamedTuple):
    q0: np.ndarray
    residual: float  # max |f0|
    loop_residuals: dict  # loop name → max |f_CKC| (m)
    rank_J_ckc: int
    dof_per_leg: dict  # leg → hinge count − independent closure rows


def solve_initial_state(robot: Robot, p) -> StanceReport:
    """Host-side: solve, then check closure, rank and assembly mode; raise InfeasibleDesignError if not."""
    topo = robot.topology
    p = np.asarray(p, dtype=float)
    robot.check_bounds(p)
    guess = robot.initial_guess(p)
    q0, res, clos, J, points = _stance_quantities(robot, jnp.asarray(p), jnp.asarray(guess))
    q0, res, clos, J = (np.asarray(a) for a in (q0, res, clos, J))
    loop_res = {lp.name: float(np.abs(clos[k]).max()) for k, lp in enumerate(topo.loops)}
    if not np.all(np.isfinite(res)) or np.abs(res).max() > 1e-9:
        worst = max(loop_res, key=loop_res.get) if loop_res else None
        lp = next((lp for lp in topo.loops if lp.name == worst), None)
        raise InfeasibleDesignError(
            f"stance pose not found (residual {np.abs(res).max():.2e})"
            + (f"; worst loop {worst} misses by {loop_res[worst]:.2e} m (parameters {', '.join(lp.params)})" if lp else ""),
            loop=worst,
            params=lp.params if lp else (),
        )
    rank = int(np.linalg.matrix_rank(J)) if J.size else 0
    dof = {}
    for leg in topo.legs:
        hinges = topo.leg_bodies(leg)
        rows = [r for r in range(J.shape[0]) if np.any(J[r, [5 + i for i in hinges]] != 0)]
        r = int(np.linalg.matrix_rank(J[rows])) if rows else 0
        dof[leg] = len(hinges) - r
    _check_assembly_mode(robot, points)
    for (lo, hi), name, v in zip(topo.joint_ranges, topo.joint_names, q0[7:]):
        if not lo - 1e-9 <= v <= hi + 1e-9:
            raise InfeasibleDesignError(f"{name} = {v:.3f} rad at the stance pose, outside its range [{lo:g}, {hi:g}] rad")
    return StanceReport(q0, float(np.abs(res).max()), loop_res, rank, dof)


def _check_assembly_mode(robot: Robot, points):
    """Newton must not silently switch linkage branches: compare the robot's branch signs
    (its `assembly_modes` hook) at the guess and at the solution.

    `points`: (body positions, site positions) at the guess and at the solution.
    """
    if robot.assembly_modes is None:
        return
    topo = robot.topology
    guess = robot.assembly_modes(topo, np.asarray(points[0]), np.asarray(points[1]))
    solved = robot.assembly_modes(topo, np.asarray(points[2]), np.asarray(points[3]))
    for name, sign in guess.items():
        if solved[name] != sign:
            raise InfeasibleDesignError(f"{name} flipped assembly mode while solving the stance pose", loop=name)


@partial(jax.jit, static_argnums=0)
def _stance_quantities(robot: Robot, p, guess):
    """Everything the host-side checks need, in one compiled call (eager ops cost ~0.4 s)."""
    topo = robot.topology
    geom = robot.build(p)
    q0, _ = initial_state(robot, p, guess)
    points = []
    for q in (full_q(guess, robot.nominal_height), q0):
        kin = dyn.kinematics(topo, geom, q)
        points += [kin.p, dyn.site_positions(topo, geom, q, kin)]
    return (q0, stance_residual(robot, geom, q0[7:]), loops.closure(topo, geom, q0),
            loops.loop_jacobian(topo, geom, q0), tuple(points))
