"""The ground a task runs on: flat, or a plane that rises along the task's heading by `slope` and to
its left by `cross_slope` (task fields, degrees).

Our simulator runs a task in its ground's own frame G (x along the heading in the plane, y to the
left in it, z its normal, the origin on it), where the plane is z = 0 as the flat ground is: the
stance feet are held on it, the friction pyramid stands on its normal, the planner's footholds and
swings lie on it, and the base's references are the ground's (height along the normal, level =
parallel to the plane: what a terrain-aligned quadruped controller keeps). Only gravity turns:

    R_WG = R_y(−slope) R_x(cross_slope),   g_G = R_WGᵀ (0, 0, −g).

MuJoCo gets the world as it is, a turned plane under (0, 0, −g) (model/mjcf.py) with the home pose
turned onto it; the validation loop maps its state into G (`to_ground`), so the two engines check
that equivalence instead of assuming it.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ConfigError
from ..model.dynamics import GRAVITY

MAX_SLOPE_DEG = 30.0  # steeper than any task here and near the friction angle atan(0.7) = 35°


def tilt(slope: float = 0.0, cross_slope: float = 0.0) -> float:
    """The plane's steepest angle, degrees (its normal's angle from the vertical)."""
    return math.degrees(math.acos(min(1.0, math.cos(math.radians(slope)) * math.cos(math.radians(cross_slope)))))


def check(where: str, slope: float, cross_slope: float) -> None:
    """Refuse a plane too steep to stand on: either angle, or the two together, beyond MAX_SLOPE_DEG."""
    for key, v in (("slope", slope), ("cross_slope", cross_slope)):
        if abs(v) > MAX_SLOPE_DEG:
            raise ConfigError(f"{where}: {key} = {v:g}° is steeper than ±{MAX_SLOPE_DEG:g}° "
                              f"(the feet's friction angle is atan(0.7) = 35°)")
    if tilt(slope, cross_slope) > MAX_SLOPE_DEG:
        raise ConfigError(f"{where}: slope {slope:g}° and cross_slope {cross_slope:g}° make a plane "
                          f"{tilt(slope, cross_slope):.1f}° steep, steeper than {MAX_SLOPE_DEG:g}°")


def rotation(slope: float = 0.0, cross_slope: float = 0.0) -> np.ndarray:
    """R_WG (3, 3): the ground frame's axes in the world, for angles in degrees."""
    s, c = math.radians(slope), math.radians(cross_slope)
    Ry = np.array([[math.cos(s), 0.0, -math.sin(s)], [0.0, 1.0, 0.0], [math.sin(s), 0.0, math.cos(s)]])
    Rx = np.array([[1.0, 0.0, 0.0], [0.0, math.cos(c), -math.sin(c)], [0.0, math.sin(c), math.cos(c)]])
    return Ry @ Rx


def quaternion(slope: float = 0.0, cross_slope: float = 0.0) -> np.ndarray:
    """R_WG as a unit quaternion (w, x, y, z), MuJoCo's order."""
    s, c = math.radians(slope), math.radians(cross_slope)
    qy = np.array([math.cos(-s / 2), 0.0, math.sin(-s / 2), 0.0])
    qx = np.array([math.cos(c / 2), math.sin(c / 2), 0.0, 0.0])
    return _mul(qy, qx)


def gravity(slope: float = 0.0, cross_slope: float = 0.0) -> np.ndarray:
    """g in the ground frame, (3,) m/s² (exactly (0, 0, −g) on the flat)."""
    if slope == 0.0 and cross_slope == 0.0:
        return np.array([0.0, 0.0, -GRAVITY])
    return rotation(slope, cross_slope).T @ np.array([0.0, 0.0, -GRAVITY])


def _mul(a, b):
    aw, av, bw, bv = a[0], np.asarray(a[1:]), b[0], np.asarray(b[1:])
    return np.concatenate([[aw * bw - av @ bv], aw * bv + bw * av + np.cross(av, bv)])


def _conj(a):
    return np.concatenate([a[:1], -np.asarray(a[1:])])


def to_world(qpos, slope: float = 0.0, cross_slope: float = 0.0) -> np.ndarray:
    """A ground-frame qpos (free joint first) in the world: position and orientation turned by R_WG."""
    qpos = np.array(qpos, dtype=float)
    qpos[:3] = rotation(slope, cross_slope) @ qpos[:3]
    qpos[3:7] = _mul(quaternion(slope, cross_slope), qpos[3:7])
    return qpos


def to_ground(qpos, qvel, slope: float = 0.0, cross_slope: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """A world qpos, qvel (MuJoCo's: the free joint's linear velocity in the world, its angular one in
    the body) in the ground frame: position, orientation and linear velocity turned by R_WGᵀ."""
    R, qr = rotation(slope, cross_slope), quaternion(slope, cross_slope)
    qpos, qvel = np.array(qpos, dtype=float), np.array(qvel, dtype=float)
    qpos[:3] = R.T @ qpos[:3]
    qpos[3:7] = _mul(_conj(qr), qpos[3:7])
    qvel[:3] = R.T @ qvel[:3]
    return qpos, qvel
