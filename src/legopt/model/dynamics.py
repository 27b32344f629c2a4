"""Floating-base rigid-body dynamics in JAX: FK, site Jacobians, J̇u, CRBA, RNEA.

Recursions run in body coordinates (Featherstone, RBDA ch. 5–6). The base velocity
u[:6] = (v_world, ω_body) is MuJoCo's free-joint convention, so the base "joint" has
the q-dependent motion subspace S₀ = [[0, I], [Rᵀ, 0]] (rows ω; v), and its bias
acceleration c₀ = (0, −ω × v_body) comes from differentiating v_body = Rᵀ v_world.
The Python loops over bodies unroll at trace time (static topology).
"""

from __future__ import annotations

from typing import NamedTuple

import jax.numpy as jnp
import numpy as np

from . import spatial as sp
from .tree import Geometry, Topology, joint_positions, site_positions_local

GRAVITY = 9.81


class Kinematics(NamedTuple):
    R: jnp.ndarray  # (nb, 3, 3) body orientations in the world
    p: jnp.ndarray  # (nb, 3) body origins in the world
    X: tuple  # per body, 6x6 transform parent → body (X[0] unused)
    S0: jnp.ndarray  # (6, 6) motion subspace of the base
    v: tuple  # per body, spatial velocity (body coordinates)
    a_bias: tuple  # per body, spatial acceleration at u̇ = 0, no gravity


def _hinge(topo: Topology, i: int):
    return jnp.concatenate([jnp.asarray(topo.axes[i]), jnp.zeros(3)])


def kinematics(topo: Topology, geom: Geometry, q, u=None) -> Kinematics:
    """Positions, transforms, velocities and bias accelerations of every body."""
    nv = topo.nv
    u = jnp.zeros(nv) if u is None else u
    r_joint = joint_positions(geom)
    R0 = sp.quat_to_rot(q[3:7] / jnp.linalg.norm(q[3:7]))
    S0 = jnp.block([[jnp.zeros((3, 3)), jnp.eye(3)], [R0.T, jnp.zeros((3, 3))]])
    v0 = S0 @ u[:6]
    a0 = jnp.concatenate([jnp.zeros(3), -jnp.cross(v0[:3], v0[3:])])

    Rs, ps, Xs, vs, accs = [R0], [q[:3]], [jnp.eye(6)], [v0], [a0]
    for i in range(1, topo.nb):
        lam = topo.parents[i]
        Rrel = sp.rot_axis(topo.axes[i], q[6 + i])
        X = sp.xform(Rrel.T, r_joint[i])
        s = _hinge(topo, i)
        qd = u[5 + i]
        vi = X @ vs[lam] + s * qd
        Rs.append(Rs[lam] @ Rrel)
        ps.append(ps[lam] + Rs[lam] @ r_joint[i])
        Xs.append(X)
        vs.append(vi)
        accs.append(X @ accs[lam] + sp.crm(vi) @ (s * qd))
    return Kinematics(jnp.stack(Rs), jnp.stack(ps), tuple(Xs), S0, tuple(vs), tuple(accs))


def site_positions(topo: Topology, geom: Geometry, q, kin: Kinematics | None = None):
    """World positions of all sites, (ns, 3)."""
    kin = kinematics(topo, geom, q) if kin is None else kin
    b = jnp.array(topo.site_bodies)
    r = site_positions_local(geom)
    return kin.p[b] + jnp.einsum("sij,sj->si", kin.R[b], r)


def site_jacobians(topo: Topology, geom: Geometry, kin: Kinematics, sites):
    """World-frame translational Jacobians (k, 3, nv) of the given site indices.

    Column by column in the world (no body Jacobians): the base's linear velocity moves the
    site 1:1, its body-frame ω by −[x − p₀]× R₀, and each ancestor hinge j by a_j × (x − p_j)
    with a_j its world axis. All columns go in with one scatter.
    """
    r = site_positions_local(geom)
    axes = jnp.asarray(np.array(topo.axes, dtype=float))
    rows, cols, vals = [], [], []
    for k, s in enumerate(sites):
        b = topo.site_bodies[s]
        x = kin.p[b] + kin.R[b] @ r[s]
        anc = np.array(topo.ancestors(b)[:-1], dtype=int)  # hinged ancestors, the base excluded
        base = jnp.concatenate([jnp.eye(3), -sp.skew(x - kin.p[0]) @ kin.R[0]], axis=1)  # (3, 6)
        a = jnp.einsum("jab,jb->ja", kin.R[anc], axes[anc])  # (n_anc, 3) world hinge axes
        hinge = jnp.cross(a, x - kin.p[anc]).T  # (3, n_anc)
        dof = np.concatenate([np.arange(6), 5 + anc])
        rows.append(np.repeat(3 * k + np.arange(3), len(dof)))
        cols.append(np.tile(dof, 3))
        vals.append(jnp.concatenate([base, hinge], axis=1).reshape(-1))
    idx = (np.concatenate(rows), np.concatenate(cols))
    J = jnp.zeros((3 * len(sites), topo.nv)).at[idx].set(jnp.concatenate(vals), unique_indices=True)
    return J.reshape(len(sites), 3, topo.nv)


def site_bias_accelerations(topo: Topology, geom: Geometry, kin: Kinematics, sites):
    """J̇u of the given sites, (k, 3): their world acceleration at u̇ = 0."""
    r = site_positions_local(geom)
    out = []
    for s in sites:
        b = topo.site_bodies[s]
        w, v = kin.v[b][:3], kin.v[b][3:]
        al, a = kin.a_bias[b][:3], kin.a_bias[b][3:]
        out.append(kin.R[b] @ (a + jnp.cross(al, r[s]) + jnp.cross(w, v + jnp.cross(w, r[s]))))
    return jnp.stack(out)


def _inertias(topo: Topology, geom: Geometry):
    return [sp.spatial_inertia(geom.mass[i], geom.com[i], geom.inertia[i]) for i in range(topo.nb)]


def rnea(topo: Topology, geom: Geometry, q, u, udot, gravity: bool = True, kin: Kinematics | None = None):
    """Inverse dynamics: generalized forces M(q)u̇ + h(q,u) (gravity optional)."""
    kin = kinematics(topo, geom, q, u) if kin is None else kin
    I = _inertias(topo, geom)
    R0 = kin.R[0]
    # Gravity enters as a fictitious upward acceleration of the base (Featherstone's trick).
    g = jnp.concatenate([jnp.zeros(3), R0.T @ jnp.array([0.0, 0.0, GRAVITY])]) if gravity else jnp.zeros(6)
    a = [kin.a_bias[0] + kin.S0 @ udot[:6] + g]
    for i in range(1, topo.nb):
        # a_bias[i] − X a_bias[λ] is the velocity-product term v_i × S_i q̇_i of the recursion.
        lam = topo.parents[i]
        a.append(kin.X[i] @ a[lam] + (kin.a_bias[i] - kin.X[i] @ kin.a_bias[lam]) + _hinge(topo, i) * udot[5 + i])
    f = [I[i] @ a[i] + sp.crf(kin.v[i]) @ (I[i] @ kin.v[i]) for i in range(topo.nb)]
    tau = [None] * topo.nb
    for i in range(topo.nb - 1, 0, -1):
        tau[i] = _hinge(topo, i) @ f[i]
        f[topo.parents[i]] = f[topo.parents[i]] + kin.X[i].T @ f[i]
    return jnp.concatenate([kin.S0.T @ f[0], jnp.stack(tau[1:])])


def bias_forces(topo: Topology, geom: Geometry, q, u, kin: Kinematics | None = None):
    """h(q, u): Coriolis, centrifugal and gravity forces (MuJoCo's qfrc_bias)."""
    return rnea(topo, geom, q, u, jnp.zeros(topo.nv), gravity=True, kin=kin)


def mass_matrix(topo: Topology, geom: Geometry, q, kin: Kinematics | None = None):
    """M(q) by the composite-rigid-body algorithm."""
    kin = kinematics(topo, geom, q) if kin is None else kin
    Ic = _inertias(topo, geom)
    for i in range(topo.nb - 1, 0, -1):
        Ic[topo.parents[i]] = Ic[topo.parents[i]] + kin.X[i].T @ Ic[i] @ kin.X[i]

    def dofs(i):
        return slice(0, 6) if i == 0 else slice(5 + i, 6 + i)

    def subspace(i):
        return kin.S0 if i == 0 else _hinge(topo, i)[:, None]

    # Blocks (j, i) for each body i and each of its ancestors j, gathered and set in one scatter
    # (one .at[].set per block made ~170 full-matrix updates, costly in the adjoint).
    rows, cols, vals = [], [], []

    def put(j, i, blk):
        rj, ci = np.arange(topo.nv)[dofs(j)], np.arange(topo.nv)[dofs(i)]
        rows.append(np.repeat(rj, len(ci)))
        cols.append(np.tile(ci, len(rj)))
        vals.append(blk.reshape(-1))

    for i in range(topo.nb):
        F = Ic[i] @ subspace(i)
        put(i, i, subspace(i).T @ F)
        j = i
        while topo.parents[j] >= 0:
            F = kin.X[j].T @ F
            j = topo.parents[j]
            blk = subspace(j).T @ F
            put(j, i, blk)
            put(i, j, blk.T)
    idx = (np.concatenate(rows), np.concatenate(cols))
    return jnp.zeros((topo.nv, topo.nv)).at[idx].set(jnp.concatenate(vals), unique_indices=True)


def integrate(q, u, dt):
    """q ⊕ dt·u: world-frame translation, body-frame rotation on the quaternion, hinges additive."""
    quat = sp.quat_mul(q[3:7], sp.quat_exp(u[3:6] * dt))
    return jnp.concatenate([q[:3] + dt * u[:3], quat / jnp.linalg.norm(quat), q[7:] + dt * u[6:]])


class Dynamics(NamedTuple):
    """Everything the controller needs at one state."""

    M: jnp.ndarray  # (nv, nv)
    h: jnp.ndarray  # (nv,)
    feet_pos: jnp.ndarray  # (4, 3)
    feet_vel: jnp.ndarray  # (4, 3)
    J_feet: jnp.ndarray  # (4, 3, nv)
    Jdu_feet: jnp.ndarray  # (4, 3)


def dynamics(topo: Topology, geom: Geometry, q, u) -> Dynamics:
    kin = kinematics(topo, geom, q, u)
    J = site_jacobians(topo, geom, kin, topo.feet)
    return Dynamics(
        M=mass_matrix(topo, geom, q, kin),
        h=bias_forces(topo, geom, q, u, kin),
        feet_pos=site_positions(topo, geom, q, kin)[jnp.array(topo.feet)],
        feet_vel=J @ u,
        J_feet=J,
        Jdu_feet=site_bias_accelerations(topo, geom, kin, topo.feet),
    )
