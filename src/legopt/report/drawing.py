"""Drawings of a hind leg at its stance pose (the paper's Fig. 5): initial vs optimized.

Generic over the kinematic tree: every link is drawn from its joint to its children's joints
and to its sites, in the leg's sagittal (x–z) plane, relative to the hip. Closed chains
appear closed because their two `connect` sites coincide at the solved stance.
"""

from __future__ import annotations

import numpy as np

from ..errors import DesignError
from ..model import dynamics as dyn
from ..sim.initial_state import solve_initial_state


def leg_segments(robot, p, leg: str = "HL"):
    """[(name, (x0, z0), (x1, z1))] of `leg`'s links at the stance pose, hip at the origin, m."""
    topo = robot.topology
    geom = robot.build(np.asarray(p, dtype=float))
    q0 = np.asarray(solve_initial_state(robot, p).q0)
    kin = dyn.kinematics(topo, geom, q0)
    body_p = np.asarray(kin.p)
    site_p = np.asarray(dyn.site_positions(topo, geom, q0, kin))
    if leg not in topo.legs:
        raise DesignError(f"robot {robot.name} has no leg {leg!r}; valid: {', '.join(topo.legs)}")
    legs = topo.leg_bodies(leg)
    hip = body_p[legs[0]]
    xz = lambda v: (float(v[0] - hip[0]), float(v[2] - hip[2]))  # noqa: E731
    segs = []
    for i in legs:
        for c in legs:
            if topo.parents[c] == i:
                segs.append((topo.body_names[i], xz(body_p[i]), xz(body_p[c])))
        for s, b in enumerate(topo.site_bodies):
            if b == i:
                segs.append((topo.body_names[i], xz(body_p[i]), xz(site_p[s])))
    return [s for s in segs if s[1] != s[2]]  # drop zero-length links (coincident joints)


def draw_legs(panels, path, leg="HL") -> None:
    """One panel per (title, robot, p_initial, p_optimized): initial dashed grey, optimized solid;
    `leg` names the leg drawn, or one leg per panel. `path`: a file name or a binary file object."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(panels), figsize=(3.2 * len(panels), 4.2), squeeze=False)
    legs = [leg] * len(panels) if isinstance(leg, str) else list(leg)
    for ax, (title, robot, p_init, p_opt), leg in zip(axes[0], panels, legs):
        lowest = 0.0
        for p, style in ((p_init, dict(color="0.6", ls="--", lw=1.5)), (p_opt, dict(color="C0", lw=2.2))):
            for _, a, b in leg_segments(robot, p, leg):
                ax.plot([a[0], b[0]], [a[1], b[1]], marker="o", ms=3, **style)
                lowest = min(lowest, a[1], b[1])
        ax.plot([], [], color="0.6", ls="--", label="initial")
        ax.plot([], [], color="C0", label="optimized")
        ax.axhline(lowest, color="k", lw=0.8)  # the ground under the stance foot
        ax.set_title(title, fontsize=10)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("z below hip (m)")
    axes[0][0].legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130, format="png")
    plt.close(fig)
