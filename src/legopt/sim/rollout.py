"""The differentiable closed-loop simulator: planner → QP whole-body controller →
semi-implicit Euler (paper eq. 13), one `lax.scan` over the N steps of a task.

    u_{k+1} = u_k + h u̇*_k,   q_{k+1} = q_k ⊕ h u_{k+1}

(⊕ integrates the base quaternion with the body-frame angular velocity), followed by a
Gauss–Newton projection of the rigid constraints, the closed chains and the stance feet (`project`). The rollout is
a pure function of the design vector p (and the host-computed stance guess), so
`jax.jacfwd` of it is the paper's direct sensitivity analysis and `jax.grad` its adjoint.
"""

from __future__ import annotations

import os
import jax
import jax.numpy as jnp
import numpy as np
from jax.scipy.linalg import cho_factor, cho_solve

from ..control import planner as pl
from ..control.qp import SOLUTION_NAME
from ..control.step import control_step, controller, initial_state as control_state
from ..errors import ConfigError
from ..model import dynamics as dyn
from ..model import loops
from ..model import spatial as sp
from . import plant
from . import scenarios as sc
from .initial_state import initial_state
from .record import Record


def project(topo, geom, q, feet_target, stance):
    """Post-stabilisation of the rigid constraints, q ← q ⊕ (−A⁺ r) (one Gauss–Newton step, minimum
    norm over all coordinates): the closed chains (r = f_CKC) and the stance feet (r = foot − its
    target, for the feet in stance over the step just taken).

    The stance rows of the WBC, like its loop rows, make the step's constraint error O(h³); at the end
    of a power-trot stance that residue, fed through the gentle stance gain (stance_time_constant),
    lifted a foot 0.2 mm over ten steps (measured). A rigid foot on rigid ground does not move, so the
    simulator projects it back, as it does the loops; MuJoCo's soft contacts do their own.
    """
    kin = dyn.kinematics(topo, geom, q)
    feet = sp.rows(dyn.site_positions(topo, geom, q, kin), np.array(topo.feet))
    m = jnp.repeat(stance, 3)
    rows = [m[:, None] * dyn.site_jacobians(topo, geom, kin, topo.feet).reshape(-1, topo.nv)]
    res = [m * (feet - feet_target).reshape(-1)]
    free = [1.0 - m]  # a swing foot's rows are zero: an identity there keeps A Aᵀ positive definite
    planar = np.repeat([a is not None for a in topo.plane_normals], 3)
    if planar.any():  # four planar feet's lateral rows span the base's three lateral motions: least squares
        free = [free[0] + PLANAR_DAMPING * m * planar]
    if topo.loops:
        rows.insert(0, loops.loop_jacobian(topo, geom, q))
        res.insert(0, loops.closure(topo, geom, q).reshape(-1))
        free.insert(0, jnp.zeros(2 * len(topo.loops)))
    A, r = jnp.concatenate(rows), jnp.concatenate(res)
    y = cho_solve(cho_factor(A @ A.T + jnp.diag(jnp.concatenate(free))), r)
    return dyn.integrate(q, -A.T @ y, 1.0)


# Damping of a planar leg's stance rows in `project` (m², against rows of order 1): their least-squares
# correction, where four such feet overdetermine the base's lateral motion (control/wbc.py).
PLANAR_DAMPING = 1e-9

# Bytes a step of one rollout keeps, per float of its record: the record itself, and under reverse
# mode the checkpointed carry and QP solution beside it (an estimate from below).
KEPT_PER_RECORD_FLOAT = 8 * 4


def check_horizon(topo, steps, batch: int = 1) -> None:
    """Refuse a horizon whose records cannot fit in this machine's memory, before anything is traced
    (2e9 steps would abort in XLA with std::bad_alloc; 1e20 is not even an int64)."""
    per_step = batch * (13 * len(topo.feet) + 13 + topo.nq + 2 * topo.nv + 2 * topo.nu_act + len(topo.loops)) \
        * KEPT_PER_RECORD_FLOAT  # the Record's floats a step
    need, have = steps * per_step, os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    if need > have:
        what = "a rollout" if batch == 1 else f"{batch} rollouts at once"
        raise ConfigError(f"steps = {steps}: {what} of that many steps keep at least {need / 2**30:.3g} GiB "
                          f"({per_step} bytes a step), more than this machine's {have / 2**30:.3g} GiB of memory "
                          f"(at most {have // per_step} steps)")


def simulate(problem, p, guess, ref: pl.Reference, x0=None, world: sc.Disturbance | None = None) -> Record:
    """Roll out one task of `problem` (its reference `ref`, a row of `problem.reference(p)`) from the
    stance state x0(p) (or from the given base-and-hinge q0 `x0`); `world`: a scenario row of
    `problem.disturbances` (sim/scenarios.py), which the plant (sim/plant.py) takes instead of the
    controller's model."""
    robot, h = problem.robot, problem.h
    topo = robot.topology
    geom = robot.build(p)
    q0 = initial_state(robot, p, guess)[0] if x0 is None else x0
    u0 = jnp.zeros(topo.nv, q0.dtype)  # (initial_state's: the stance is at rest)
    ctrl = controller(problem, geom, ref, q0[:3])
    feet0 = sp.rows(dyn.site_positions(topo, geom, q0), np.array(topo.feet))
    world = None if world is None else plant.Plant(problem, geom, world, ref.gravity)

    def step(carry, k, replan=True):
        q, u, ps, late = carry
        t = k * h
        D, tg, out, ps = control_step(ctrl, q, u, t, ps, replan)
        tau, udot, grf = out.tau, out.udot, out.lam_feet
        if world is not None:
            tau, late = world.delay(out.tau, late, k, u)
            udot, grf = world.accelerate(q, u, tau, k, tg)
        u_next = u + h * udot
        q_next = project(topo, geom, dyn.integrate(q, u_next, h), tg.feet_pos, tg.contact)
        rec = Record(
            t=t, time_engine=t, q=q, u=u, tau=tau, tau_cmd=out.tau, udot=udot, lam=out.lam_feet,
            grf=grf, contact=tg.contact,
            base_ref=tg.base.pos, base_vel_ref=tg.base.vel, feet_pos=D.feet_pos, feet_ref=tg.feet_pos,
            loop_residual=jnp.max(jnp.abs(loops.closure(topo, geom, q)), initial=0.0),
            loop_cond=loops.passive_condition_numbers(topo, geom, q), range_violation=topo.range_violation(q),
            qp_primal=out.sol.primal_residual, qp_dual=out.sol.dual_residual, qp_iterations=out.sol.iterations,
        )
        return (q_next, u_next, ps, late), rec

    # The adjoint recomputes each step from its carry instead of storing the step's ~800
    # intermediates (their stores and loads cost more than the arithmetic); the QP's solution
    # is kept (qp.SOLUTION_NAME), so its interior-point iterations run once, forward only.
    policy = jax.checkpoint_policies.save_only_these_names(SOLUTION_NAME)
    late0 = None if world is None else jnp.zeros((problem.max_latency, topo.nu_act))  # past torques
    carry = _from_the_start((q0, u0, control_state(ctrl, feet0), late0), ref, p)
    if ctrl.mpc is None:
        return jax.lax.scan(jax.checkpoint(step, policy=policy), carry, jnp.arange(problem.steps))[1]
    return _planned(jax.checkpoint(step, policy=policy, static_argnums=(2,)), carry, problem.steps, ctrl.mpc.every)


def _from_the_start(carry, ref, p):
    """The scan's first carry, each float leaf plus an exact zero made of the task's reference and the
    design. Under vmap, jvp and the adjoint's partial evaluation, JAX finds which carry leaves are
    batched, have a tangent, or are unknown by re-tracing the step until that set stops growing: a
    constant leaf (u0 = 0, the planner's flags) or one of the design alone (q0, the same for every task)
    costs one more pass over the ~8000 equations of a step (~1.5 s each, measured). Tied to both from
    the start, one pass does; the values are the same bit for bit."""
    zero = 0.0 * (jnp.asarray(ref.height) + p[0])
    return jax.tree_util.tree_map(lambda a: a + zero if jnp.issubdtype(jnp.result_type(a), jnp.floating) else a,
                                  carry)


def _planned(step, carry, steps, every):
    """The scan of a rollout whose MPC re-plans every `every` steps: blocks of a re-planning step and
    `every` − 1 steps that keep its plan (a scan of blocks, not a condition in each step: under vmap
    both sides of a condition would run, the MPC at every step)."""
    def block(carry, k0, n):
        carry, first = step(carry, k0, True)
        carry, rest = jax.lax.scan(lambda c, k: step(c, k, False), carry, k0 + 1 + jnp.arange(n - 1))
        return carry, jax.tree_util.tree_map(lambda a, b: jnp.concatenate([a[None], b]), first, rest)

    nb, tail = divmod(steps, every)
    carry, traj = jax.lax.scan(lambda c, k0: block(c, k0, every), carry, every * jnp.arange(nb))
    traj = jax.tree_util.tree_map(lambda a: a.reshape((nb * every,) + a.shape[2:]), traj)
    if tail:
        _, rest = block(carry, nb * every, tail)
        traj = jax.tree_util.tree_map(lambda a, b: jnp.concatenate([a, b]), traj, rest)
    return traj


def simulate_all(problem, p, guess, x0=None) -> Record:
    """`simulate` of every task of the problem at once (vmapped): the Record fields gain a leading
    task axis (pure JAX: what the objective differentiates). A problem with scenarios rolls out each
    task in each (one flat axis, task-major: row i·S + s is task i in scenario s)."""
    refs = problem.reference(p)
    if x0 is None:  # the stance is the design's, the same for every task: solved once, outside the batch
        x0 = initial_state(problem.robot, p, guess)[0]
    if problem.disturbances is None:
        return jax.vmap(lambda ref: simulate(problem, p, guess, ref, x0))(refs)
    S = problem.n_scenarios
    refs = jax.tree_util.tree_map(lambda a: jnp.repeat(a, S, axis=0), refs)
    worlds = jax.tree_util.tree_map(lambda a: jnp.tile(a, (len(problem.tasks),) + (1,) * (a.ndim - 1)),
                                    problem.disturbances)
    return jax.vmap(lambda ref, w: simulate(problem, p, guess, ref, x0, w))(refs, worlds)


rollouts = jax.jit(simulate_all)  # compiled once per problem structure (robot, horizon, controller, number of tasks)
