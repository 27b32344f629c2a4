"""One control step, planner then whole-body QP: the step our simulator and the MuJoCo
validation loop share.

`Controller` bundles what the step needs besides the measured state (MJX's model pattern: a
dataclass pytree, static structure plus arrays): the tree and the controller's settings as
static fields, the design's geometry and the task's reference as arrays. The planner and the
WBC read their settings from it.

A problem with a task that asks for the centroidal MPC (control/mpc.py) gives the Controller its
`mpc` settings; the controller's state is then the planner's and the MPC's last Plan (`MPCState`),
re-planned where the caller says (`replan`: every `mpc.every` steps), else the planner's alone.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import jax
import jax.numpy as jnp

from ..model import dynamics as dyn
from ..model import spatial as sp
from ..model.tree import Geometry, Topology, joint_positions
from . import mpc as mp
from . import planner as pl
from .wbc import WBCConfig, control


@dataclass(frozen=True)
class Controller:
    topo: Topology  # static
    wbc: WBCConfig  # static
    gait: pl.GaitConfig  # static
    h: float  # static: the control period, s
    mpc: mp.MPCConfig | None  # static: the centroidal MPC's settings (None: no task asks for it)
    geom: Geometry
    hips: jax.Array  # (n_feet, 3) hip (HAA) joint positions in the base frame, per foot (Raibert footholds)
    base0: jax.Array  # (3,) initial base position, the anchor of the open-loop base reference
    ref: pl.Reference


jax.tree_util.register_dataclass(Controller, data_fields=["geom", "hips", "base0", "ref"],
                                 meta_fields=["topo", "wbc", "gait", "h", "mpc"])


class MPCState(NamedTuple):
    planner: pl.PlannerState
    plan: mp.Plan


def controller(problem, geom: Geometry, ref: pl.Reference, base0) -> Controller:
    """The Controller of one task of `problem` (sim.problem.Problem: its robot's topology, WBC and
    gait settings and step h) for the design of geometry `geom`, its base starting at base0."""
    topo = problem.robot.topology
    hips = joint_positions(geom)[jnp.array(topo.hip_bodies)]
    return Controller(topo, problem.wbc, problem.gait, problem.h, problem.mpc, geom, hips, jnp.asarray(base0), ref)


def initial_state(c: Controller, feet_pos):
    """The controller's state before its first step, the feet standing at feet_pos."""
    ps = pl.planner_init(feet_pos)
    if c.mpc is None:
        return ps
    n = feet_pos.shape[0]
    return MPCState(ps, mp.Plan(jnp.zeros((n, 3), feet_pos.dtype), jnp.zeros(n, feet_pos.dtype)))


def control_step(c: Controller, q, u, t, state, replan: bool = True):
    """Planner (then the MPC, where `replan`) then WBC at the measured state (q, u), time t: (dynamics,
    targets, WBC output, the controller's state)."""
    D = dyn.dynamics(c.topo, c.geom, q, u, c.ref.gravity)
    R = sp.quat_to_rot(q[3:7])
    hips = q[:3] + c.hips @ R.T
    if c.mpc is None:
        ps, tg = pl.plan(c, state, t, u[:3], hips, D.feet_pos)
        return D, tg, control(c, q, u, D, R, tg), ps
    ps, tg = pl.plan(c, state.planner, t, u[:3], hips, D.feet_pos)
    plan = mp.solve(c, D, q, u, t, tg) if replan else state.plan
    tg = tg._replace(forces=plan.forces, forces_on=plan.on)
    return D, tg, control(c, q, u, D, R, tg), MPCState(ps, plan)
