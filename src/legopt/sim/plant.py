"""The plant of a disturbed world: the robot's own forward dynamics under the torques it is given,
for the scenarios (sim/scenarios.py) in which the controller's model is no longer the world's.

In the nominal world our simulator takes the WBC's u̇* as the step (sim/rollout.py): its QP solves
the same dynamics with the same contact and loop rows, so the plant is the controller's model.
Under a scenario the trunk is heavier or lighter than the controller thinks, a push acts on it,
and the torques arrive late; the plant then solves the constrained dynamics itself,

    [ M    −Jᵀ ] [u̇]   [ Sᵀτ − h + J_pushᵀ f ]
    [ C J   Λ  ] [λ] = [ C w                 ],

J the feet's and the closed chains' rows, C the planned contact (a swing foot's row is λ_i = 0,
Λ = I − C there), w the WBC's own stabilised right-hand sides: stance feet stay on their holds,
the chains closed, as rigid contacts do. The contact forces λ are then the ground's answer to what
the torques did, which the friction check reads (scenarios.friction_demand). With the nominal
plant and no delay the solution is the QP's (tests/test_scenarios_sim.py).
"""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np

from ..model import dynamics as dyn
from ..model import loops
from ..model import spatial as sp
from ..model.tree import total_mass
from . import scenarios as sc

# Compliance of a planar leg's stance rows (m/s² per N): four such feet put four rows on the base's
# three lateral motions (control/wbc.py), which the WBC meets with a slack; here a small compliance.
PLANAR_COMPLIANCE = 1e-9


def push_forces(q, com, force):
    """Generalized force (nv-prefix of 6) of a ground-frame force at the trunk's centre of mass com
    (base frame): the base's velocity u[:3] is its origin's (world), u[3:6] its body rate."""
    R = sp.quat_to_rot(q[3:7])
    return jnp.concatenate([force, jnp.cross(com, R.T @ force)])


class Plant:
    """A scenario's plant inside one rollout: the design's trunk as the scenario changes it, its push
    and its delay (`world`: a row of scenarios.Disturbance), the controller's settings its rows share."""

    def __init__(self, problem, geom, world: sc.Disturbance, gravity):
        topo = problem.robot.topology
        self.topo, self.wbc, self.h, self.gravity, self.world = topo, problem.wbc, problem.h, gravity, world
        self.design = geom  # the controller's model: its torque bounds
        self.geom = sc.plant_geometry(geom, world, topo.hip_bodies)
        self.force = sc.push_force(world, total_mass(geom), problem.h)

    def delay(self, tau, late, k, u):
        """The torque applied at step k: the one computed `latency` steps ago (the first until then),
        clipped to the actuators' limits as MuJoCo clips it; and the updated queue of past torques."""
        late = jnp.where(k == 0, tau, late)  # (L, nτ): late[j] computed j + 1 steps ago
        lag = self.world.latency
        applied = jnp.where(lag == 0, tau, late[jnp.clip(lag - 1, 0, late.shape[0] - 1)])
        if self.design.drive is None:
            hi = jnp.asarray(self.topo.torque_limits, dtype=float)
            lo = -hi
        else:  # the torque–speed lines at the measured speeds, as the WBC bounds them
            lo, hi = dyn.torque_bounds(self.topo, self.design, u)
        return jnp.clip(applied, lo, hi), jnp.concatenate([tau[None], late[:-1]])

    def accelerate(self, q, u, tau, k, tg):
        """(u̇, λ_feet) of the step k from (q, u) under the applied torques tau (tg: the planner's targets)."""
        return acceleration(self, q, u, tau, jnp.where(sc.pushing(self.world, k), self.force, 0.0), tg)


def acceleration(pt: Plant, q, u, tau, f_push, tg):
    """(u̇, λ_feet (n_feet, 3)) of plant pt at (q, u) under torques tau and the push f_push (3,), its
    stance feet (tg.contact) held toward their targets (tg.feet_pos) as the WBC's rows say."""
    topo, geom, h = pt.topo, pt.geom, pt.h
    D = dyn.dynamics(topo, geom, q, u, pt.gravity)
    nv, nf, nl = topo.nv, len(topo.feet), 2 * len(topo.loops)
    nλ = 3 * nf
    c = jnp.repeat(tg.contact, 3)
    J = D.J_feet.reshape(nλ, nv)
    w = -0.5 * D.Jdu_feet - D.feet_vel / h - (D.feet_pos - tg.feet_pos) / (h * pt.wbc.stance_time_constant)
    planar = np.repeat([a is not None for a in topo.plane_normals], 3)
    soft = -PLANAR_COMPLIANCE * c * planar if planar.any() else jnp.zeros(nλ)
    rows = [jnp.concatenate([c[:, None] * J, jnp.diag(1.0 - c + soft)], axis=1)]
    rhs = [c * w.reshape(nλ)]
    Jt = [J.T]
    if nl:
        J_ckc = loops.loop_jacobian(topo, geom, q)
        rows = [jnp.pad(rows[0], ((0, 0), (0, nl))),
                jnp.concatenate([J_ckc, jnp.zeros((nl, nλ + nl))], axis=1)]
        rhs.append(loops.baumgarte_rhs(topo, geom, q, u, h, pt.wbc.loop_jdu))
        Jt.append(J_ckc.T)
    generalized = topo.selection().T @ tau - D.h + jnp.pad(push_forces(q, geom.com[0], f_push), (0, nv - 6))
    K = jnp.concatenate([jnp.concatenate([D.M, -jnp.concatenate(Jt, axis=1)], axis=1), *rows])
    x = jnp.linalg.solve(K, jnp.concatenate([generalized, *rhs]))
    return x[:nv], x[nv:nv + nλ].reshape(nf, 3)
