"""The robot as a stick figure over time, for the report's animation: every link drawn from its
joint to its children's joints and to its sites (feet, loop pivots), the trunk as the polygon of
the hips. Generic over the kinematic tree (like drawing.py); one forward kinematics serves our
simulator's trajectory and MuJoCo's trace, since both record q in MuJoCo's qpos convention.
"""

from __future__ import annotations

from functools import partial

import jax
import jax.numpy as jnp
import numpy as np

from ..model import dynamics as dyn

EVERY = 3  # draw every 3rd control step: 25 ms a frame, 40 frames a simulated second


def skeleton(topo) -> dict:
    """The figure's structure, the same for every frame: points are the bodies, then the sites.

    segments: index pairs (parent joint → child joint, body → its site), trunk: the hip points in
    order around the trunk, feet: the foot points. The base body's own origin is not drawn.
    """
    nb = topo.nb
    segs = [(topo.parents[b], b) for b in range(nb) if topo.parents[b] > 0]
    segs += [(topo.site_bodies[s], nb + s) for s in range(len(topo.site_bodies)) if topo.site_bodies[s] > 0]
    return {"segments": segs, "trunk": list(topo.hip_bodies), "feet": [nb + f for f in topo.feet],
            "legs": list(topo.legs)}


@partial(jax.jit, static_argnums=0)
def _points(topo, geom, q):
    def one(qk):
        kin = dyn.kinematics(topo, geom, qk)
        return jnp.concatenate([kin.p, dyn.site_positions(topo, geom, qk, kin)])

    return jax.vmap(one)(q)


def _trunk_order(hips: np.ndarray, idx: list[int]) -> list[int]:
    """The hip points in order around their centroid (in the x–y plane of the first frame)."""
    c = hips.mean(axis=0)
    ang = np.arctan2(hips[:, 1] - c[1], hips[:, 0] - c[0])
    return [idx[i] for i in np.argsort(ang)]


def frames(robot, p, q, every: int = EVERY) -> dict:
    """Stick-figure frames of the states q (K, nq): {'points': (F, P, 3) in mm, rounded, and the skeleton}."""
    topo = robot.topology
    q = np.asarray(q, dtype=float)[::every]
    if len(q) == 0:
        return {**skeleton(topo), "points": [], "dt": every}
    pts = np.asarray(_points(topo, robot.build(jnp.asarray(p, dtype=float)), jnp.asarray(q)))
    sk = skeleton(topo)
    sk["trunk"] = _trunk_order(pts[0, sk["trunk"]], sk["trunk"])
    # whole millimetres keep the page small (a clip of 4.2 s is ~50 kB) and are finer than a pixel
    return {**sk, "points": np.round(pts * 1e3).astype(int).tolist(), "every": every}
