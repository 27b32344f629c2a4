"""One control step, planner then whole-body QP: the step our simulator and the MuJoCo
validation loop share.

`Controller` bundles what the step needs besides the measured state (MJX's model pattern: a
dataclass pytree, static structure plus arrays): the tree and the controller's settings as
static fields, the design's geometry and the task's reference as arrays. The planner and the
WBC read their settings from it.
"""

from __future__ import annotations

from dataclasses import dataclass

import jax
import jax.numpy as jnp

from ..model import dynamics as dyn
from ..model import spatial as sp
from ..model.tree import Geometry, Topology, joint_positions
from . import planner as pl
from .wbc import WBCConfig, control


@dataclass(frozen=True)
class Controller:
    topo: Topology  # static
    wbc: WBCConfig  # static
    gait: pl.GaitConfig  # static
    h: float  # static: the control period, s
    geom: Geometry
    hips: jax.Array  # (n_feet, 3) hip (HAA) joint positions in the base frame, per foot (Raibert footholds)
    base0: jax.Array  # (3,) initial base position, the anchor of the open-loop base reference
    ref: pl.Reference


jax.tree_util.register_dataclass(Controller, data_fields=["geom", "hips", "base0", "ref"],
                                 meta_fields=["topo", "wbc", "gait", "h"])


def controller(problem, geom: Geometry, ref: pl.Reference, base0) -> Controller:
    """The Controller of one task of `problem` (sim.problem.Problem: its robot's topology, WBC and
    gait settings and step h) for the design of geometry `geom`, its base starting at base0."""
    topo = problem.robot.topology
    hips = joint_positions(geom)[jnp.array(topo.hip_bodies)]
    return Controller(topo, problem.wbc, problem.gait, problem.h, geom, hips, jnp.asarray(base0), ref)


def control_step(c: Controller, q, u, t, ps: pl.PlannerState):
    """Planner then WBC at the measured state (q, u), time t: (dynamics, targets, WBC output, planner state)."""
    D = dyn.dynamics(c.topo, c.geom, q, u, c.ref.gravity)
    R = sp.quat_to_rot(q[3:7])
    hips = q[:3] + c.hips @ R.T
    ps, tg = pl.plan(c, ps, t, u[:3], hips, D.feet_pos)
    return D, tg, control(c, q, u, D, R, tg), ps
