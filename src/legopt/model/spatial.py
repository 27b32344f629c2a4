"""Spatial algebra (Featherstone, *Rigid Body Dynamics Algorithms*, ch. 2).

Spatial vectors are ordered (angular; linear). A transform ``X`` from frame A to
frame B is the 6x6 matrix [[E, 0], [-E r×, E]], where E rotates A-coordinates into
B-coordinates and r is B's origin expressed in A.
"""

from __future__ import annotations

import jax.numpy as jnp


def skew(v):
    """[v]× such that skew(v) @ w == cross(v, w)."""
    x, y, z = v[0], v[1], v[2]
    o = jnp.zeros_like(x)
    return jnp.array([[o, -z, y], [z, o, -x], [-y, x, o]])


def rot_axis(axis, angle):
    """Rotation matrix of `angle` about the unit vector `axis` (Rodrigues)."""
    k = skew(jnp.asarray(axis, dtype=jnp.result_type(angle, float)))
    return jnp.eye(3) + jnp.sin(angle) * k + (1.0 - jnp.cos(angle)) * (k @ k)


def xform(E, r):
    """Plücker motion transform for rotation E (A→B coordinates) and translation r (in A)."""
    z = jnp.zeros((3, 3))
    return jnp.block([[E, z], [-E @ skew(r), E]])


def crm(v):
    """Motion cross product v×."""
    w, u = skew(v[:3]), skew(v[3:])
    return jnp.block([[w, jnp.zeros((3, 3))], [u, w]])


def crf(v):
    """Force cross product v×* = -crm(v)ᵀ."""
    return -crm(v).T


def spatial_inertia(mass, com, inertia_com):
    """6x6 spatial inertia at the body origin from mass, centre of mass and rotational inertia about it."""
    c = skew(com)
    return jnp.block([[inertia_com + mass * c @ c.T, mass * c], [mass * c.T, mass * jnp.eye(3)]])


def quat_to_rot(quat):
    """Rotation matrix of a unit quaternion (w, x, y, z) — MuJoCo's convention."""
    w, x, y, z = quat[0], quat[1], quat[2], quat[3]
    return jnp.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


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
