"""The per-step record of a run, one type for both engines: our simulator's rollout
(sim/rollout.py, built inside its scan) and the MuJoCo loop (validate/loop.py, stacked from its
samples). Every consumer — the metrics, the tracking figures, the report's plots and animation,
a saved trace — reads the same fields. Leading axis: control step k = 0…N−1; q, u are the state
the controller saw at t_k = k·h.

Where the engines differ, each field says what each one records; our simulator's contacts are
rigid and its torques within their limits, so there the applied quantities are the controller's.
"""

from __future__ import annotations

from typing import NamedTuple

import jax


class Record(NamedTuple):
    t: jax.Array  # (N,) controller time k·h, s
    time_engine: jax.Array  # (N,) the engine's own clock at the sample: k·h ours, MuJoCo's (on its dt grid)
    q: jax.Array  # (N, nq) MuJoCo qpos convention
    u: jax.Array  # (N, nv) MuJoCo qvel convention
    tau: jax.Array  # (N, nτ) applied torques (MuJoCo: the controller's, clipped to the MJCF's limits)
    tau_cmd: jax.Array  # (N, nτ) the controller's torques
    udot: jax.Array  # (N, nv) the controller's u̇* (ours: the step taken)
    lam: jax.Array  # (N, n_feet, 3) the controller's contact forces on the feet, world frame
    grf: jax.Array  # (N, n_feet, 3) the ground's forces on the feet (MuJoCo: measured, mean over the substeps)
    contact: jax.Array  # (N, n_feet) planned contact flags
    base_ref: jax.Array  # (N, 3) planner base position reference
    base_vel_ref: jax.Array  # (N, 3)
    feet_pos: jax.Array  # (N, n_feet, 3) foot sites (sphere centres), world
    feet_ref: jax.Array  # (N, n_feet, 3)
    loop_residual: jax.Array  # (N,) closed chains' gap: max |f_CKC| ours, largest connect-site gap MuJoCo's, m
    loop_cond: jax.Array  # (N, n_loops) condition number of each loop's passive-joint Jacobian
    range_violation: jax.Array  # (N,) how far a hinge lies outside its range, rad (0: within)
    qp_primal: jax.Array  # (N,) QP primal residual
    qp_dual: jax.Array  # (N,) QP dual residual
    qp_iterations: jax.Array  # (N,) interior-point iterations the QP needed
