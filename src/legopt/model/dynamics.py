"""Floating-base rigid-body dynamics in JAX: FK, body and site Jacobians, J̇u, M, h, RNEA.

Recursions run in body coordinates (Featherstone, RBDA ch. 5–6), one tree level at a time:
the bodies at depth d are a batch whose parents are all at depth d − 1, so a recursion costs
a few batched ops per level (Dog V3: 4 levels) instead of a few ops per body (20). The base
velocity u[:6] = (v_world, ω_body) is MuJoCo's free-joint convention, so the base "joint" has
the q-dependent motion subspace S₀ = [[0, I], [Rᵀ, 0]] (rows ω; v), and its bias
acceleration c₀ = (0, −ω × v_body) comes from differentiating v_body = Rᵀ v_world.

With the body Jacobians J_i (v_i = J_i u, body coordinates), the joint-space terms are sums
over bodies (RBDA §6.2; the CRBA and the RNEA's backward pass evaluate the same sums):

    M = Σ_i J_iᵀ I_i J_i,    h = Σ_i J_iᵀ (I_i a_i⁰ + v_i ×* I_i v_i),

a_i⁰ the acceleration of body i at u̇ = 0 under gravity. A body's Jacobian is kept in its
branch's columns only (the base and its leg, `_branch_columns`): the sums then cost a third of
the dense ones, which matters most in the adjoint. `rnea` keeps the recursive Newton–Euler
form, so it checks M and h independently.
"""

from __future__ import annotations

from functools import lru_cache
from typing import NamedTuple

import jax.numpy as jnp
import numpy as np

from . import drive
from . import spatial as sp
from .tree import Geometry, Topology, joint_positions, site_positions_local

GRAVITY = 9.81


class Kinematics(NamedTuple):
    R: jnp.ndarray  # (nb, 3, 3) body orientations in the world
    p: jnp.ndarray  # (nb, 3) body origins in the world
    X: jnp.ndarray  # (nb, 6, 6) transform parent → body (X[0] = I, unused)
    J: jnp.ndarray  # (nb, 6, width) body Jacobians in branch layout (_branch_columns), body coordinates
    v: jnp.ndarray  # (nb, 6) spatial velocities, body coordinates
    a_bias: jnp.ndarray  # (nb, 6) spatial accelerations at u̇ = 0, no gravity


class _Levels(NamedTuple):
    """The tree by depth: per level ≥ 1, its bodies and their parents' positions in the level above."""

    bodies: tuple[np.ndarray, ...]
    parents: tuple[np.ndarray, ...]  # their parents' body indices
    parent_slot: tuple[np.ndarray, ...]  # their parents' rows in the level above
    order: np.ndarray  # body i's row in the level-by-level concatenation


@lru_cache(maxsize=None)
def _levels(topo: Topology) -> _Levels:
    depth = [0]
    for i in range(1, topo.nb):
        depth.append(depth[topo.parents[i]] + 1)
    levels = [np.array([i for i in range(topo.nb) if depth[i] == d]) for d in range(max(depth) + 1)]
    slot = {int(b): k for lv in levels for k, b in enumerate(lv)}
    order = np.argsort(np.concatenate(levels))
    parents = tuple(np.asarray(topo.parents)[lv] for lv in levels[1:])
    return _Levels(tuple(levels[1:]), parents, tuple(np.array([slot[b] for b in par]) for par in parents), order)


@lru_cache(maxsize=None)
def _branch_columns(topo: Topology) -> np.ndarray:
    """(nb, 6 + n_max) velocity index of each column of a body's Jacobian, padded with nv.

    A body moves only with the base and the hinges of its own branch (the subtree of a
    child of the base: a leg), so its Jacobian keeps those columns only (branch-induced
    sparsity, RBDA §6.5): the base's 6, then its branch's hinges in tree order. A child
    of the base and its descendants share one layout, so the recursion J_i = X_i J_λ + s_i
    needs no re-indexing; the base's own Jacobian [S₀ 0] fits every layout.
    """
    roots = [i for i in range(1, topo.nb) if topo.parents[i] == 0]
    branch = {r: sorted(topo.subtree(r)) for r in roots}
    width = 6 + max((len(b) for b in branch.values()), default=0)
    cols = np.full((topo.nb, width), topo.nv)
    cols[:, :6] = np.arange(6)
    for i in range(1, topo.nb):
        members = next(b for b in branch.values() if i in b)
        cols[i, 6 : 6 + len(members)] = 5 + np.array(members)
    return cols


@lru_cache(maxsize=None)
def _hinge_constants(topo: Topology):
    """Per body: the hinge's motion subspace s = (axis; 0) (nb, 6), and s placed in its own
    column of the branch layout (nb, 6, width); row 0 (the base) is zero."""
    cols = _branch_columns(topo)
    s = np.zeros((topo.nb, 6))
    own = np.zeros((topo.nb, 6, cols.shape[1]))
    for i in range(1, topo.nb):
        s[i, :3] = topo.axes[i]
        own[i, :, list(cols[i]).index(5 + i)] = s[i]
    return s, own


def _rotations(topo: Topology, q):
    """Rotations parent → body (nb, 3, 3), all hinges at once."""
    return sp.rot_axis(np.array(topo.axes, dtype=float), jnp.concatenate([jnp.zeros(1), q[7:]]))


def _by_body(topo: Topology, per_level):
    """The rows of each level (the base's first), in body order."""
    return sp.rows(jnp.concatenate(per_level), _levels(topo).order)


def _poses(topo: Topology, Rrel, r_joint, q):
    """Orientations and origins of every body in the world, level by level (the base's first)."""
    R, p = [sp.quat_to_rot(q[3:7] / jnp.linalg.norm(q[3:7]))[None]], [q[None, :3]]
    for bodies, par in zip(_levels(topo).bodies, _levels(topo).parent_slot):
        Rp = sp.rows(R[-1], par)
        R.append(Rp @ sp.rows(Rrel, bodies))
        p.append(sp.rows(p[-1], par) + jnp.einsum("kij,kj->ki", Rp, sp.rows(r_joint, bodies)))
    return R, p


def poses(topo: Topology, geom: Geometry, q):
    """(R, p) of every body, as in `kinematics`, without its Jacobians: what positions need (the stance
    solve and the loop checks trace this many times, under jvp and vmap)."""
    return tuple(_by_body(topo, x) for x in _poses(topo, _rotations(topo, q), joint_positions(geom), q))


def kinematics(topo: Topology, geom: Geometry, q, u=None) -> Kinematics:
    """Positions, transforms, Jacobians, velocities and bias accelerations of every body (u = None: at
    rest, where the velocities and bias accelerations are exactly zero and are not traced)."""
    lv = _levels(topo)
    cols = _branch_columns(topo)
    s, own = _hinge_constants(topo)
    r_joint = joint_positions(geom)
    Rrel = _rotations(topo, q)
    X = sp.xform(jnp.swapaxes(Rrel, 1, 2), r_joint)  # Plücker transforms parent → body (nb, 6, 6)
    R, p = _poses(topo, Rrel, r_joint, q)
    S0 = jnp.block([[jnp.zeros((3, 3)), jnp.eye(3)], [R[0][0].T, jnp.zeros((3, 3))]])
    J = [jnp.concatenate([S0, jnp.zeros((6, cols.shape[1] - 6))], axis=1)[None]]
    for bodies, par in zip(lv.bodies, lv.parent_slot):
        J.append(sp.rows(X, bodies) @ sp.rows(J[-1], par) + own[bodies])
    if u is None:
        rest = jnp.zeros((topo.nb, 6))
        return Kinematics(*(_by_body(topo, x) for x in (R, p)), X, _by_body(topo, J), rest, rest)
    qd = jnp.concatenate([jnp.zeros(1), u[6:]])
    u_branch = sp.rows(jnp.concatenate([u, jnp.zeros(1)]), cols)  # (nb, width): u in each body's layout
    v0 = S0 @ u[:6]
    v, a = [v0[None]], [jnp.concatenate([jnp.zeros(3), -jnp.cross(v0[:3], v0[3:])])[None]]
    for bodies, par, Jb in zip(lv.bodies, lv.parent_slot, J[1:]):
        v.append(jnp.einsum("kij,kj->ki", Jb, sp.rows(u_branch, bodies)))
        # a_i = X_i a_λ + v_i × s_i q̇_i (the hinge's own rate: its velocity-product term)
        a.append(jnp.einsum("kij,kj->ki", sp.rows(X, bodies), sp.rows(a[-1], par))
                 + sp.cross_motion(v[-1], s[bodies] * sp.rows(qd, bodies)[:, None]))
    return Kinematics(*(_by_body(topo, x) for x in (R, p)), X, *(_by_body(topo, x) for x in (J, v, a)))


def _expand(topo: Topology, local, idx):
    """Sum the branch-layout entries `local` into velocity space at the static indices `idx`
    (both shaped alike; the padding index nv is dropped)."""
    out = jnp.zeros((topo.nv + 1,) * len(idx)).at[idx].add(local)
    return out[(slice(0, topo.nv),) * len(idx)]


def site_positions(topo: Topology, geom: Geometry, q, kin: Kinematics | None = None):
    """World positions of all sites, (ns, 3)."""
    R, p = poses(topo, geom, q) if kin is None else (kin.R, kin.p)
    b = np.array(topo.site_bodies)
    r = site_positions_local(geom)
    return sp.rows(p, b) + jnp.einsum("sij,sj->si", sp.rows(R, b), r)


def site_jacobians(topo: Topology, geom: Geometry, kin: Kinematics, sites):
    """World-frame translational Jacobians (k, 3, nv) of the given site indices.

    A site at r in body b moves with v_b + ω_b × r (body coordinates), turned into the world by R_b.
    """
    b = np.array([topo.site_bodies[s] for s in sites])
    r = sp.rows(site_positions_local(geom), np.array(sites))
    Jb = sp.rows(kin.J, b)
    local = sp.rows(kin.R, b) @ (Jb[:, 3:] - sp.skew(r) @ Jb[:, :3])  # (k, 3, width)
    cols = _branch_columns(topo)[b]
    k, n = len(sites), topo.nv
    out = jnp.zeros((k, 3, n + 1)).at[np.arange(k)[:, None, None], np.arange(3)[None, :, None], cols[:, None, :]].add(local)
    return out[:, :, :n]


def site_bias_accelerations(topo: Topology, geom: Geometry, kin: Kinematics, sites):
    """J̇u of the given sites, (k, 3): their world acceleration at u̇ = 0."""
    b = np.array([topo.site_bodies[s] for s in sites])
    r = sp.rows(site_positions_local(geom), np.array(sites))
    vb, ab = sp.rows(kin.v, b), sp.rows(kin.a_bias, b)
    w, v = vb[:, :3], vb[:, 3:]
    al, a = ab[:, :3], ab[:, 3:]
    acc = a + jnp.cross(al, r) + jnp.cross(w, v + jnp.cross(w, r))
    return jnp.einsum("kij,kj->ki", sp.rows(kin.R, b), acc)


def spatial_inertias(geom: Geometry):
    """(nb, 6, 6) spatial inertias at the body origins."""
    return sp.spatial_inertia(geom.mass, geom.com, geom.inertia)


def _up(gravity):
    """−g, the fictitious acceleration of Featherstone's trick: (0, 0, g) on the flat, else −`gravity`
    (a task's ground frame turns it: sim/terrain.py)."""
    return jnp.array([0.0, 0.0, GRAVITY]) if gravity is None else -jnp.asarray(gravity)


def _gravity(kin: Kinematics, gravity=None):
    """Gravity as a fictitious upward acceleration (Featherstone's trick), in each body's frame, (nb, 6)."""
    up = jnp.einsum("kji,j->ki", kin.R, _up(gravity))
    return jnp.concatenate([jnp.zeros_like(up), up], 1)


def rnea(topo: Topology, geom: Geometry, q, u, udot, gravity=True, kin: Kinematics | None = None):
    """Inverse dynamics M(q)u̇ + h(q,u) by the recursive Newton–Euler algorithm; gravity: True (down),
    False (none) or the vector g (3,)."""
    kin = kinematics(topo, geom, q, u) if kin is None else kin
    lv = _levels(topo)
    s, _ = _hinge_constants(topo)
    I = spatial_inertias(geom)
    R0 = kin.R[0]
    S0 = kin.J[0, :, :6]
    if gravity is False:
        g = jnp.zeros(6)
    else:
        g = jnp.concatenate([jnp.zeros(3), R0.T @ _up(None if gravity is True else gravity)])
    qdd = jnp.concatenate([jnp.zeros(1), udot[6:]])
    a = [(kin.a_bias[0] + S0 @ udot[:6] + g)[None]]
    for bodies, parents, par in zip(lv.bodies, lv.parents, lv.parent_slot):
        X = sp.rows(kin.X, bodies)
        # a_bias[i] − X a_bias[λ] is the velocity-product term v_i × S_i q̇_i of the recursion.
        vp = sp.rows(kin.a_bias, bodies) - jnp.einsum("kij,kj->ki", X, sp.rows(kin.a_bias, parents))
        a.append(jnp.einsum("kij,kj->ki", X, sp.rows(a[-1], par)) + vp + s[bodies] * sp.rows(qdd, bodies)[:, None])
    a = _by_body(topo, a)
    Iv = jnp.einsum("kij,kj->ki", I, kin.v)
    f = jnp.einsum("kij,kj->ki", I, a) + sp.cross_force(kin.v, Iv)
    # backward pass, deepest level first: f_λ += X_iᵀ f_i
    for bodies, parents in zip(reversed(lv.bodies), reversed(lv.parents)):
        f = f.at[parents].add(jnp.einsum("kji,kj->ki", sp.rows(kin.X, bodies), sp.rows(f, bodies)))
    tau = jnp.einsum("ki,ki->k", s[1:], f[1:])
    out = jnp.concatenate([S0.T @ f[0], tau])
    if geom.drive is not None:  # the reflected rotors, as in mass_matrix
        dofs = jnp.array(topo.actuated_dofs)
        out = out.at[dofs].add(drive.armature(geom.drive) * udot[dofs])
    return out


def bias_forces(topo: Topology, geom: Geometry, q, u, kin: Kinematics | None = None, gravity=None):
    """h(q, u): Coriolis, centrifugal and gravity forces (MuJoCo's qfrc_bias), Σ_i J_iᵀ f_i; gravity
    the vector g (None: (0, 0, −9.81))."""
    kin = kinematics(topo, geom, q, u) if kin is None else kin
    I = spatial_inertias(geom)
    Iv = jnp.einsum("kij,kj->ki", I, kin.v)
    f = jnp.einsum("kij,kj->ki", I, kin.a_bias + _gravity(kin, gravity)) + sp.cross_force(kin.v, Iv)
    return _expand(topo, jnp.einsum("kin,ki->kn", kin.J, f), (_branch_columns(topo),))


def mass_matrix(topo: Topology, geom: Geometry, q, kin: Kinematics | None = None):
    """M(q) = Σ_i J_iᵀ I_i J_i (the composite-rigid-body sum), each term in its branch layout."""
    kin = kinematics(topo, geom, q) if kin is None else kin
    K = jnp.swapaxes(kin.J, 1, 2) @ (spatial_inertias(geom) @ kin.J)  # (nb, width, width)
    cols = _branch_columns(topo)
    M = _expand(topo, K, (cols[:, :, None], cols[:, None, :]))
    if geom.drive is not None:  # the rotors, reflected through their gearboxes (MuJoCo's armature)
        dofs = jnp.array(topo.actuated_dofs)
        M = M.at[dofs, dofs].add(drive.armature(geom.drive))
    return M


def passive_forces(topo: Topology, geom: Geometry, q, u):
    """The drives' springs and friction as generalised forces (MuJoCo's qfrc_passive, plus the
    Coulomb term the validation loop applies), (nv,); zero for ideal actuators."""
    if geom.drive is None:
        return jnp.zeros(topo.nv)
    dofs = jnp.array(topo.actuated_dofs)
    return jnp.zeros(topo.nv).at[dofs].set(drive.passive_torque(geom.drive, q[dofs + 1], u[dofs]))


def torque_bounds(topo: Topology, geom: Geometry, u):
    """(lower, upper) torque of each actuated hinge at velocities u: the topology's flat limits, and
    within them the drives' torque–speed lines (model/drive.py), N m."""
    flat = jnp.asarray(topo.torque_limits, dtype=float)
    if geom.drive is None:
        return -flat, flat
    lo, hi = drive.torque_bounds(geom.drive, u[jnp.array(topo.actuated_dofs)])
    return jnp.maximum(lo, -flat), jnp.minimum(hi, flat)


def integrate(q, u, dt):
    """q ⊕ dt·u: world-frame translation, body-frame rotation on the quaternion, hinges additive."""
    quat = sp.quat_mul(q[3:7], sp.quat_exp(u[3:6] * dt))
    return jnp.concatenate([q[:3] + dt * u[:3], quat / jnp.linalg.norm(quat), q[7:] + dt * u[6:]])


class Dynamics(NamedTuple):
    """Everything the controller needs at one state."""

    M: jnp.ndarray  # (nv, nv), the drives' reflected rotor inertias included
    h: jnp.ndarray  # (nv,): bias forces less the drives' passive ones, h − τ_passive
    feet_pos: jnp.ndarray  # (4, 3)
    feet_vel: jnp.ndarray  # (4, 3)
    J_feet: jnp.ndarray  # (4, 3, nv)
    Jdu_feet: jnp.ndarray  # (4, 3)


def dynamics(topo: Topology, geom: Geometry, q, u, gravity=None) -> Dynamics:
    """The controller's dynamics at (q, u) under gravity g (None: (0, 0, −9.81); a task's ground frame
    turns it, sim/terrain.py)."""
    kin = kinematics(topo, geom, q, u)
    J = site_jacobians(topo, geom, kin, topo.feet)
    M = mass_matrix(topo, geom, q, kin)  # (traced in this order: a robot without drives compiles as before)
    h = bias_forces(topo, geom, q, u, kin, gravity)
    if geom.drive is not None:
        h = h - passive_forces(topo, geom, q, u)
    return Dynamics(
        M=M,
        h=h,
        feet_pos=sp.rows(site_positions(topo, geom, q, kin), np.array(topo.feet)),
        feet_vel=J @ u,
        J_feet=J,
        Jdu_feet=site_bias_accelerations(topo, geom, kin, topo.feet),
    )
