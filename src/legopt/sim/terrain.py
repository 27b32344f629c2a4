"""The ground a task runs on: flat, a plane that rises along the task's heading by `slope` and to
its left by `cross_slope` (task fields, degrees), or stairs ahead (`stairs_*`).

Our simulator runs a task in its ground's own frame G (x along the heading in the plane, y to the
left in it, z its normal, the origin on it), where the plane is z = 0 as the flat ground is: the
stance feet are held on it, the friction pyramid stands on its normal, the planner's footholds and
swings lie on it, and the base's references are the ground's (height along the normal, level =
parallel to the plane: what a terrain-aligned quadruped controller keeps). Only gravity turns:

    R_WG = R_y(−slope) R_x(cross_slope),   g_G = R_WGᵀ (0, 0, −g).

MuJoCo gets the world as it is, a turned plane under (0, 0, −g) (model/mjcf.py) with the home pose
turned onto it; the validation loop maps its state into G (`to_ground`), so the two engines check
that equivalence instead of assuming it.

Stairs run along the heading on flat ground: `stairs_count` steps of `stairs_rise` (negative: down)
and depth `stairs_run`, the first riser `stairs_at` ahead of the base's start (and of the front
feet: sim/problem.py refuses it otherwise), the last tread a landing. Our simulator needs no contact
geometry for them (a stance foot is held where it lands); the planner puts each foothold on the
middle half of a tread, lifts the swing over the edge it crosses, and raises the base by the mean and
pitches it by the slope of the smoothed stairs under its front and hind hips (control/planner.py:
`ground_height`, `on_tread`, `stairs_pose`); MuJoCo gets one box per step (`boxes`). Treads much
shorter than the body make that pitch swing with every riser a hip crosses (on 0.1 m treads at
0.5 m/s, tests/test_stairs.py's reduced horizon, Dog V3's climb diverges; on 0.15 m it tracks). The
tread a swing aims at is chosen at its lift-off and held, so over stairs the objective is piecewise
smooth in the design: exact gradients between the designs at which a predicted foothold crosses an
edge, a jump at them.

Rough ground (`rough_height`, the RMS height, m; `rough_wavelength`, `rough_seed`, `rough_at`) is a
seeded smooth random field: ROUGH_MODES sinusoids of equal amplitude (their RMS the given height),
wavelengths drawn in [λ, 2λ], directions and phases uniform, faded in over one λ by a quintic from
`rough_at` ahead of the start (the feet start on the flat). Smooth in x and y, so the objective
stays smooth in the design over it (exact gradients, no edges). The planner puts each foothold on it,
lifts a swing `swing_height` above the higher of its ends and of the ground halfway, and raises the
base by the mean ground under the corners of its hips' rectangle, level (`control/planner.py`:
`rough_height`, `rough_pose`); MuJoCo gets the same field as an hfield sampled every HFIELD_STEP
(`hfield`; its triangles within 0.1 mm of the field at the roughness of tasks/rough.toml). The
friction pyramid stays on the plane's normal: the local normal tilts by the field's slope (stated
by `max_slope`, refused beyond MAX_SLOPE_DEG), which MuJoCo's contacts feel and ours do not.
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


MAX_RISE = 0.5  # m


def _numbers(t, keys) -> None:
    """Refuse a task whose `keys` are not finite numbers."""
    for key in keys:
        v = getattr(t, key)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ConfigError(f"task {t.name}: {key} = {v!r} is not a finite number")


def check_stairs(t) -> None:
    """Refuse stairs that are not numbers, have no depth or count, or share the task with another
    terrain or a path that leaves the heading (they run along it)."""
    where = f"task {t.name}"
    _numbers(t, ("stairs_rise", "stairs_run", "stairs_at"))
    if not t.stairs_rise:
        return
    c = t.stairs_count
    if isinstance(c, bool) or not isinstance(c, int) or not 1 <= c <= 50:
        raise ConfigError(f"{where}: stairs_count = {c!r} must be a whole number in 1…50")
    if abs(t.stairs_rise) > MAX_RISE:
        raise ConfigError(f"{where}: stairs_rise = {t.stairs_rise:g} m is higher than ±{MAX_RISE:g} m")
    if t.stairs_run < 0.05:
        raise ConfigError(f"{where}: stairs_run = {t.stairs_run:g} m must be ≥ 0.05 m")
    if t.stairs_at <= 0:
        raise ConfigError(f"{where}: stairs_at = {t.stairs_at:g} m must be > 0 (ahead of the start)")
    if t.slope or t.cross_slope or t.yaw_rate or t.lateral_speed:
        raise ConfigError(f"{where}: stairs run along the heading on flat ground: give them no slope, cross_slope, "
                          f"yaw_rate or lateral_speed")


def stairs(t, reach: float = 0.0) -> tuple[float, float, float, float, float]:
    """The planner's stairs row (rise, run, count, at, reach) of task t, reach the hips' half spacing
    along the body (the base's height follows the treads under both pairs); (0, 1, 0, 0, 0) without."""
    if not t.stairs_rise:
        return (0.0, 1.0, 0.0, 0.0, 0.0)
    return (float(t.stairs_rise), float(t.stairs_run), float(t.stairs_count), float(t.stairs_at), float(reach))


def boxes(t, width: float = 4.0, landing: float = 5.0) -> list[tuple[tuple, tuple]]:
    """MuJoCo's steps of task t: (centre, half-sizes) of one box per step above the plane. Going up the
    plane is the start's ground and box i the tread i + 1 steps high; going down the plane is the
    bottom, and the start's ground and every tread above it are boxes down to it."""
    rise, run, count, at, _ = stairs(t)
    n = int(count)
    if n == 0:
        return []
    tops = [(i + 1) * rise for i in range(n)]  # tread i (the last: the landing) and its x span
    spans = [(at + i * run, at + (i + 1) * run if i < n - 1 else at + i * run + landing) for i in range(n)]
    if rise < 0:  # down: the start's platform and the treads above the bottom, which is the plane
        bottom = n * rise
        tops, spans = [0.0] + tops[:-1], [(at - landing, at)] + spans[:-1]
    else:
        bottom = 0.0
    return [(((a + b) / 2, 0.0, (top + bottom) / 2), ((b - a) / 2, width / 2, (top - bottom) / 2))
            for top, (a, b) in zip(tops, spans)]


def plane_height(t, duration: float = 0.0) -> float:
    """The height of MuJoCo's plane: 0, the bottom of stairs going down, or just under rough ground's
    lowest point (its hfield covers the ground the task walks on)."""
    if t.rough_height:
        return float(hfield(t, duration)["pos"][2]) - 1e-3
    rise, _, count, _, _ = stairs(t)
    return min(0.0, rise * count)


# ------------------------------------------------------------------------- rough ground

ROUGH_MODES = 8   # sinusoids in a rough field (a fixed count: every task's row has one shape)
MAX_ROUGH = 0.1   # m, RMS height
HFIELD_STEP = 0.02  # m, MuJoCo's hfield grid


def check_rough(t, duration: float) -> None:
    """Refuse rough ground that is not numbers, too high, too short-waved, too steep (MAX_SLOPE_DEG
    anywhere), starting under the start, or sharing the task with a slope or stairs."""
    where = f"task {t.name}"
    _numbers(t, ("rough_height", "rough_wavelength", "rough_at"))
    if not t.rough_height:
        return
    if isinstance(t.rough_seed, bool) or not isinstance(t.rough_seed, int) or t.rough_seed < 0:
        raise ConfigError(f"{where}: rough_seed = {t.rough_seed!r} must be a whole number ≥ 0")
    if not 0 < t.rough_height <= MAX_ROUGH:
        raise ConfigError(f"{where}: rough_height = {t.rough_height:g} m (RMS) must lie in (0, {MAX_ROUGH:g}] m")
    if t.rough_wavelength < 0.2:
        raise ConfigError(f"{where}: rough_wavelength = {t.rough_wavelength:g} m must be ≥ 0.2 m (a foot is not a probe)")
    if t.rough_at <= 0:
        raise ConfigError(f"{where}: rough_at = {t.rough_at:g} m must be > 0 (ahead of the start)")
    if t.slope or t.cross_slope or t.stairs_rise:
        raise ConfigError(f"{where}: rough ground lies on the flat: give it no slope, cross_slope or stairs_rise")
    steepest = max_slope(t, duration)
    if steepest > MAX_SLOPE_DEG:
        raise ConfigError(f"{where}: rough_height {t.rough_height:g} m at rough_wavelength {t.rough_wavelength:g} m "
                          f"(seed {t.rough_seed}) is {steepest:.1f}° steep somewhere, steeper than {MAX_SLOPE_DEG:g}°: "
                          f"lower it or lengthen its waves")


def rough(t, hips=(0.0, 0.0)) -> tuple[list, tuple]:
    """The planner's rough rows of task t: its modes (ROUGH_MODES, 4) (amplitude, kx, ky, phase; zeros on
    the flat) and span (at, fade, reach, half width), hips = the hips' half spacings along and across
    the body (the base rises by the mean ground under that rectangle's corners: planner.rough_pose)."""
    if not t.rough_height:
        return [[0.0] * 4] * ROUGH_MODES, (0.0, 1.0, 0.0, 0.0)
    rng = np.random.default_rng(t.rough_seed)
    lam = t.rough_wavelength * 2.0 ** rng.uniform(0.0, 1.0, ROUGH_MODES)
    theta, phi = rng.uniform(0.0, 2 * math.pi, ROUGH_MODES), rng.uniform(0.0, 2 * math.pi, ROUGH_MODES)
    a = t.rough_height * math.sqrt(2.0 / ROUGH_MODES)  # Σ a²/2 = RMS²
    k = 2 * math.pi / lam
    modes = np.stack([np.full(ROUGH_MODES, a), k * np.cos(theta), k * np.sin(theta), phi], axis=1)
    return modes.tolist(), (float(t.rough_at), float(t.rough_wavelength), float(hips[0]), float(hips[1]))


def rough_grid(t, x, y) -> np.ndarray:
    """The rough ground of task t on the grid x (nx,) × y (ny,): heights (ny, nx), NumPy (the planner's
    `rough_height` in JAX is the same sum)."""
    modes, (at, fade, _, _) = rough(t)
    m = np.asarray(modes)
    X, Y = np.meshgrid(x, y)
    wave = np.sum(m[:, 0] * np.sin(X[..., None] * m[:, 1] + Y[..., None] * m[:, 2] + m[:, 3]), axis=-1)
    s = np.clip((X - at) / fade, 0.0, 1.0)
    return s ** 3 * (10 - 15 * s + 6 * s * s) * wave


def _region(t, duration: float) -> tuple[float, float, float, float]:
    """The ground task t can walk on in `duration` s, (x0, x1, y0, y1), m: a metre around its path's reach."""
    d = (abs(t.speed) + abs(t.lateral_speed)) * duration
    turns = bool(t.yaw_rate)
    back = d if (t.speed < 0 or turns) else 0.0
    side = d if (t.lateral_speed or turns) else 0.0
    return -1.0 - back, 1.0 + d, -1.0 - side, 1.0 + side


def max_slope(t, duration: float) -> float:
    """The steepest angle of task t's rough ground over the ground it can walk on in `duration` s, degrees."""
    x0, x1, y0, y1 = _region(t, duration)
    x, y = np.arange(x0, x1 + HFIELD_STEP, HFIELD_STEP / 2), np.arange(y0, y1 + HFIELD_STEP, HFIELD_STEP / 2)
    z = rough_grid(t, x, y)
    gy, gx = np.gradient(z, y, x)
    return float(np.degrees(np.arctan(np.hypot(gx, gy).max())))


def hfield(t, duration: float) -> dict:
    """MuJoCo's hfield of task t's rough ground over the ground it can walk on (`_region`): nrow × ncol
    heights every HFIELD_STEP (column j at x0 + j step, row i at y1 − i step: MuJoCo's rows run from +y), the
    geom's centre pos (its z the lowest height) and size (half extents, height range, base depth)."""
    x0, x1, y0, y1 = _region(t, duration)
    nx, ny = int(math.ceil((x1 - x0) / HFIELD_STEP)) + 1, int(math.ceil((y1 - y0) / HFIELD_STEP)) + 1
    x, y = x0 + HFIELD_STEP * np.arange(nx), y0 + HFIELD_STEP * np.arange(ny)
    z = rough_grid(t, x, y)
    lo, hi = float(z.min()), float(z.max())
    return {"nrow": ny, "ncol": nx, "elevation": z[::-1], "pos": ((x[0] + x[-1]) / 2, (y[0] + y[-1]) / 2, lo),
            "size": ((x[-1] - x[0]) / 2, (y[-1] - y[0]) / 2, max(hi - lo, 1e-6), 0.05)}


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
