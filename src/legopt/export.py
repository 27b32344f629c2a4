"""A design's MJCF: its tree (`model.mjcf.to_mjcf`), the solved stance pose as keyframe `home`,
and the redundant links of its exact parallelograms (the robot's `guides` hook).

A job above the simulator (it runs the stance solve), used by `legopt export`, by every
optimization run (its design.xml) and by the MuJoCo validation.
"""

from __future__ import annotations

import numpy as np

from .designs.base import Robot
from .model.mjcf import to_mjcf
from .sim import terrain
from .sim.tasks import H
from .sim.initial_state import solve_initial_state


def export_design(robot: Robot, p, task=None) -> str:
    """MJCF of design p with keyframe `home` at its solved standing state (and its guides, if any), on
    the ground of `task` (sim.tasks.Task; None: flat): a sloping plane turned, the standing state turned
    onto it, the stairs' boxes or rough ground's hfield (sim/terrain.py)."""
    p = np.asarray(p, dtype=float)
    report = solve_initial_state(robot, p)
    guides = robot.guides(p) if robot.guides is not None else ()
    slope, cross = (0.0, 0.0) if task is None else (task.slope, task.cross_slope)
    if slope == 0.0 and cross == 0.0:
        duration = 0.0 if task is None else task.steps * H
        return to_mjcf(robot.topology, robot.build(p), home_qpos=report.q0, guides=guides,
                       ground_z=0.0 if task is None else terrain.plane_height(task, duration),
                       steps=() if task is None else terrain.boxes(task),
                       hfield=terrain.hfield(task, duration) if task is not None and task.rough_height else None)
    return to_mjcf(robot.topology, robot.build(p), home_qpos=terrain.to_world(report.q0, slope, cross),
                   guides=guides, ground_quat=terrain.quaternion(slope, cross))
