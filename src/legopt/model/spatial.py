"""Spatial algebra (Featherstone, *Rigid Body Dynamics Algorithms*, ch. 2).

Spatial vectors are ordered (angular; linear). A transform ``X`` from frame A to
frame B is the 6x6 matrix [[E, 0], [-E r×, E]], where E rotates A-coordinates into
B-coordinates and r is B's origin expressed in A.
"""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
from jax import lax


def rows(x, idx):
    """x[idx] for a static, in-range index array `idx` (numpy; any shape) along x's first axis, as one
    gather (or a slice, for a run of consecutive rows). `x[idx]` itself adds JAX's wrap of negative
    indices (an add and a select per gather): a tenth of a rollout step's equations went to them, and a
    step is traced under every transform (model/dynamics.py's recursions index by level)."""
    idx = np.asarray(idx)
    if isinstance(x, np.ndarray):
        return x[idx]
    if idx.ndim == 1 and idx.size and np.array_equal(idx, idx[0] + np.arange(idx.size)):
        return lax.slice_in_dim(x, int(idx[0]), int(idx[0]) + idx.size)
    dn = lax.GatherDimensionNumbers(offset_dims=tuple(range(idx.ndim, idx.ndim + x.ndim - 1)),
                                    collapsed_slice_dims=(0,), start_index_map=(0,))
    return lax.gather(x, idx.astype(np.int32)[..., None], dn, (1,) + x.shape[1:],
                      mode=lax.GatherScatterMode.PROMISE_IN_BOUNDS)


# [e_k]× for the unit vectors: [v]× = Σ_k v_k [e_k]× (entries ±v_k or 0, exactly)
_SKEW = -np.einsum("ijk->kij", np.array([[[(i - j) * (j - k) * (k - i) / 2 for k in range(3)] for j in range(3)]
                                         for i in range(3)]))


def skew(v):
    """[v]× such that skew(v) @ w == cross(v, w); batched over leading axes, (…, 3) → (…, 3, 3). One
    contraction with a constant (a stack of slices was 20 equations, and a step takes eight)."""
    return jnp.einsum("...k,kij->...ij", v, _SKEW)


def rot_axis(axis, angle):
    """Rotation matrices of `angle` (…) about the unit vectors `axis` (…, 3) (Rodrigues)."""
    k = skew(jnp.asarray(axis, dtype=jnp.result_type(angle, float)))
    angle = jnp.asarray(angle)[..., None, None]
    return jnp.eye(3) + jnp.sin(angle) * k + (1.0 - jnp.cos(angle)) * (k @ k)


def xform(E, r):
    """Plücker motion transforms (…, 6, 6) for rotations E (A→B coordinates) and translations r (in A)."""
    z = jnp.zeros_like(E)
    return jnp.concatenate([jnp.concatenate([E, z], -1), jnp.concatenate([-E @ skew(r), E], -1)], -2)


def cross_motion(v, m):
    """v × m for spatial motion vectors (…, 6)."""
    w, lin = v[..., :3], v[..., 3:]
    return jnp.concatenate([jnp.cross(w, m[..., :3]), jnp.cross(lin, m[..., :3]) + jnp.cross(w, m[..., 3:])], -1)


def cross_force(v, f):
    """v ×* f for a spatial velocity v and force f (…, 6)."""
    w, lin = v[..., :3], v[..., 3:]
    return jnp.concatenate([jnp.cross(w, f[..., :3]) + jnp.cross(lin, f[..., 3:]), jnp.cross(w, f[..., 3:])], -1)


def spatial_inertia(mass, com, inertia_com):
    """6x6 spatial inertias (…, 6, 6) at the body origins from mass (…), centre of mass (…, 3)
    and rotational inertia about it (…, 3, 3)."""
    c = skew(com)
    ct = jnp.swapaxes(c, -1, -2)
    m = jnp.asarray(mass)[..., None, None]
    top = jnp.concatenate([inertia_com + m * c @ ct, m * c], -1)
    return jnp.concatenate([top, jnp.concatenate([m * ct, m * jnp.eye(3)], -1)], -2)


def quat_to_rot(quat):
    """Rotation matrix of a unit quaternion (w, x, y, z) — MuJoCo's convention: 1 − 2(y² + z²) …
    on the diagonal, 2(xy − wz) … off it, as whole arrays (a rollout traces this in every step)."""
    w, v = quat[0], quat[1:]
    s = v * v
    diag = 1 - 2 * (jnp.roll(s, -1) + jnp.roll(s, 1))  # y² + z², z² + x², x² + y²
    return jnp.where(np.eye(3, dtype=bool), jnp.diag(diag), 2 * (v[:, None] * v[None, :] + w * skew(v)))


def quat_mul(a, b):
    """Hamilton product a ⊗ b of quaternions (w, x, y, z)."""
    aw, av = a[0], a[1:]
    bw, bv = b[0], b[1:]
    return jnp.concatenate([jnp.array([aw * bw - av @ bv]), aw * bv + bw * av + jnp.cross(av, bv)])


def quat_exp(rotvec):
    """Unit quaternion of the rotation vector `rotvec` (smooth at zero, so it differentiates there)."""
    theta2 = rotvec @ rotvec
    small = theta2 < 1e-12
    theta = jnp.sqrt(jnp.where(small, 1.0, theta2))
    half = 0.5 * theta
    # sin(θ/2)/θ → 1/2 - θ²/48 as θ → 0
    s = jnp.where(small, 0.5 - theta2 / 48.0, jnp.sin(half) / theta)
    c = jnp.where(small, 1.0 - theta2 / 8.0, jnp.cos(half))
    return jnp.concatenate([jnp.array([c]), s * rotvec])


def rot_to_rpy(R):
    """Roll, pitch, yaw (x-y-z extrinsic, R = Rz Ry Rx) of a rotation matrix."""
    roll = jnp.arctan2(R[2, 1], R[2, 2])
    pitch = jnp.arcsin(jnp.clip(-R[2, 0], -1.0, 1.0))
    yaw = jnp.arctan2(R[1, 0], R[0, 0])
    return jnp.array([roll, pitch, yaw])
