"""Sim-to-sim validation: the same planner and QP whole-body controller drive the exported
MJCF in MuJoCo (soft contacts with friction, loops as `connect` equalities, implicit
integration), the paper's ODE check (§VI) with today's simulator.

Loop (zero-order hold at the controller's rate h = 8.3 ms):

    for k = 0, 1, …:   t_k = k·h
        read MuJoCo's qpos, qvel (they are exactly our q, u: free joint first, hinges in tree order;
            on a slope mapped into the ground's frame, where our simulator runs: sim/terrain.py)
        τ_k, planner state ← `control.step.control_step`, the step of our simulator, at (q, u, t_k)
        d.ctrl ← clip(τ_k, ±torque limit, or the motors' torque–speed lines at qvel);  mj_step n_k times
        (a drive's Coulomb friction as qfrc_applied before each substep)

Timing: h/dt is not an integer for dt = 2 ms (4.15), so step k holds its torque for the
substeps whose start time, rounded to the MuJoCo grid, falls in [t_k, t_{k+1}):
n_k = round((k+1)h/dt) − round(kh/dt) (4 or 5 at dt = 2 ms). MuJoCo's d.time at sample k is
then round(kh/dt)·dt, within dt/2 of the controller's t_k = k·h, and the offset never
accumulates (it is recorded as the Record's `time_engine`). The controller keeps t_k = k·h so the gait
schedule and base reference are exactly those of our simulator.

MuJoCo model adjustments (`model.ModelTuning`, applied to the loaded MjModel; the exported MJCF
is left as is) are documented there.

Measured (NOMINAL TROT, 4.2 s, dt = 2 ms, implicitfast): Dog V2 and five of the six paper
optima trot with height error ≤ 0.8 mm, loop gaps ≤ 0.05 mm and SMAV/PQ/PZR within 3–15 % of
our simulator. paper:V3-PQ trots too but its loops open by up to 4.5 mm in violent hind swings
(our own simulator diverges on it at 0.7 s). The Table II *initial* V3 designs are exact-
parallelogram pantographs (b1 = b3, b2 = b4) that pass their change point (all four pivots in
line, where the linkage may continue as an anti-parallelogram) in every hind swing. Exported
bare, MuJoCo's linkage takes the other branch there (HL at t = 2.06 s: knee + ankle angle, zero
on the parallelogram branch, reaches 1.5 rad by 2.5 s) and the robot falls at 2.3–2.6 s. Exported
with the redundant link a builder adds (`model.tree.Guide`, a tendon equality), all four run
all four tasks: height error < 1 mm, loop gaps ≤ 0.06 mm (`ModelTuning.guides` switches it).
A falling run's `cause` names the worst near-singular loop (`_singularity_note`).
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass, field, fields
from functools import partial
from pathlib import Path
from typing import Callable

import jax
import jax.numpy as jnp
import mujoco
import numpy as np

from .. import metrics as mt
from ..control import planner as pl
from ..control.planner import GaitConfig
from ..control.qp import converged
from ..control.step import Controller, control_step, controller, initial_state as control_state
from ..export import export_design
from ..files import atomic, strict
from ..model import loops
from ..model.drive import FRICTION_SPEED
from ..model.dynamics import torque_bounds
from ..model.tree import total_mass
from ..sim import terrain
from ..sim.evaluate import context
from ..sim.problem import Problem
from ..sim.record import Record
from ..sim.tracking import FALL_HEIGHT_M, FALL_ROLL_PITCH_DEG, SETTLE_CHECK, roll_pitch_deg, tracking
from . import scenarios as sc
from .scenarios import Scenario
from .model import ModelTuning, ValidationError, actuator_map, connect_sites, foot_forces, foot_geoms, load_model, warnings


@dataclass(frozen=True)
class FallCriteria:
    """When a run counts as a fall (then it stops and reports why)."""

    height_tol: float = FALL_HEIGHT_M  # |z − z_ref| after `settle`, m
    height_tol_early: float = 0.10  # before `settle` (the start-up transient), m
    settle: float = SETTLE_CHECK  # s
    roll_pitch_max_deg: float = FALL_ROLL_PITCH_DEG
    # A QP whose equality residual is this large did not find a force distribution at all
    # (the state left what the controller can handle); smaller misses are only recorded.
    qp_primal_max: float = 1e-3


@dataclass(frozen=True)
class Settings:
    """How MuJoCo runs and judges a design (the controller, the tasks and the horizon are the Problem's)."""

    dt: float = 0.002  # MuJoCo time step, s
    integrator: str = "implicitfast"
    tuning: ModelTuning = ModelTuning()
    fall: FallCriteria = FallCriteria()
    # the controller sees the measured state mapped onto closed loops (`model.loops.consistent_state`);
    # recorded traces and metrics are MuJoCo's own q, u either way. Off by default: with stiff connects
    # (ModelTuning) it changed no outcome measured (V3 presets, 4.2 s), and the raw measured state is
    # the plainer test of the controller.
    loop_consistent_state: bool = False


@dataclass(frozen=True)
class ValidationResult:
    robot: str
    params: dict
    task: str
    dt: float
    integrator: str
    duration: float  # requested simulated time, s
    simulated: float  # simulated time actually completed, s
    fell: bool
    fall_time: float | None
    cause: str | None
    metrics: dict  # smav, pq, pzr from MuJoCo's applied torques and joint velocities (None: too short)
    tracking: dict
    wall_time_s: float
    traces: Record = field(repr=False)
    tau_limit: np.ndarray = field(repr=False, default=None)  # per τ entry, from the MJCF
    foot_radius: float = 0.0
    actuated_dofs: tuple[int, ...] = ()  # velocity index of each τ entry
    gait: GaitConfig = GaitConfig()  # the gait the planner ran (its stride grid places Fig. 6's stride)

    def to_dict(self) -> dict:
        skip = ("traces", "tau_limit", "actuated_dofs", "gait")
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name not in skip}


# --------------------------------------------------------------------------- controller


@partial(jax.jit, static_argnames=("consistent", "replan"))
def _control(ctrl: Controller, q, u, t, ps, consistent: bool, replan: bool = True):
    """One step of exactly what `simulate` does inside its scan (after the loop-consistent state
    mapping when `consistent`): (τ, planner state, diagnostics). The controller bundle is an
    argument, so every design of a robot reuses one compilation."""
    if consistent:
        q, u = loops.consistent_state(ctrl.topo, ctrl.geom, q, u)
    _, tg, out, ps = control_step(ctrl, q, u, t, ps, replan)
    diag = {
        "contact": tg.contact, "base_ref": tg.base.pos, "base_vel_ref": tg.base.vel, "udot": out.udot,
        "lam": out.lam_feet, "feet_ref": tg.feet_pos, "range_violation": ctrl.topo.range_violation(q),
        "qp_primal": out.sol.primal_residual, "qp_dual": out.sol.dual_residual, "qp_iterations": out.sol.iterations,
        # how close each loop is to its singular pose (passive-joint Jacobian), for diagnosis
        "loop_cond": loops.passive_condition_numbers(ctrl.topo, ctrl.geom, q),
    }
    return out.tau, ps, diag


# --------------------------------------------------------------------------- the loop


def _substeps(k: int, dt: float, h: float) -> int:
    """MuJoCo steps that hold control k: round((k+1)h/dt) − round(kh/dt) (see module doc)."""
    r = lambda x: int(np.floor(x + 0.5))  # noqa: E731  (not banker's rounding)
    return r((k + 1) * h / dt) - r(k * h / dt)


def validate(problem: Problem, p, task=0, settings: Settings = Settings(), perturb: Callable | None = None,
             qvel_offset=None, scenario: Scenario | None = None) -> ValidationResult:
    """Run design p on task `task` (a name or an index) of `problem` in MuJoCo under our planner + WBC,
    over the problem's horizon; metrics, tracking, traces.

    perturb(model, data, t): called before each control step (e.g. to set d.xfrc_applied).
    qvel_offset: added to the home keyframe's qvel (an initial kick).
    scenario: a disturbance or model mismatch of MuJoCo's world (validate/scenarios.py; the controller
    keeps the nominal one): a push, a payload, the friction, the trunk's mass, a control delay.
    A fall (see FallCriteria) stops the run; the result says when and why, with the metrics
    and figures of the steps completed. Infeasible designs raise InfeasibleDesignError.
    """
    wall0 = time.perf_counter()
    problem = problem.subset((task,))
    spec, steps, s, h = problem.tasks[0], problem.steps, settings, problem.h
    if not (isinstance(s.dt, (int, float)) and 0.0 < s.dt <= h):
        raise ValidationError(f"time step dt = {s.dt} s must lie in (0, {h}] s")
    robot = problem.robot
    p = np.asarray(p, dtype=float)
    topo = robot.topology
    ground = (spec.slope, spec.cross_slope)  # the world's plane; the controller runs in its frame (sim/terrain.py)
    R = terrain.rotation(*ground)
    m = load_model(export_design(robot, p, spec), s.dt, s.integrator, s.tuning)
    d = mujoco.MjData(m)
    if scenario is not None:
        sc.apply(m, d, scenario, robot, p)
        if scenario.push is not None:
            if perturb is not None:
                raise ValidationError(f"scenario {scenario.name} pushes the base: give no perturb beside it")
            perturb = sc.Push(scenario, float(total_mass(robot.build(jnp.asarray(p)))), h, *ground)
    lag = 0 if scenario is None else scenario.latency
    mujoco.mj_resetDataKeyframe(m, d, mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, "home"))
    if qvel_offset is not None:
        d.qvel[:] += np.asarray(qvel_offset, dtype=float)
    mujoco.mj_forward(m, d)

    act = actuator_map(m, topo)
    tau_lim = m.actuator_ctrlrange[:, 1][np.argsort(act)]  # per τ entry (the MJCF's limits)
    foot_site = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, topo.site_names[i]) for i in topo.feet]
    foot_index = {mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, topo.site_names[i]): k for k, i in enumerate(topo.feet)}
    assert set(foot_index) == set(foot_geoms(m)), "every foot site has its collision sphere"
    cs = connect_sites(m)

    pj = jnp.asarray(p)
    ref = jax.tree_util.tree_map(lambda a: a[0], problem.reference(pj))
    ctrl = controller(problem, robot.build(pj), ref, jnp.asarray(terrain.to_ground(d.qpos, d.qvel, *ground)[0][:3]))
    ps = control_state(ctrl, jnp.asarray(d.site_xpos[foot_site] @ R))
    warn0 = warnings(d)
    drv, dofs = ctrl.geom.drive, np.asarray(topo.actuated_dofs)
    coulomb = None if drv is None or not np.any(np.asarray(drv.friction)) else np.asarray(drv.friction)
    bounds = jax.jit(partial(torque_bounds, topo, ctrl.geom))  # one compiled call a step, not a dozen eager ops

    stairs = None if problem.refs.stairs is None else jnp.asarray(np.asarray(problem.refs.stairs)[0])
    pitch_ref = None  # over stairs the base pitches with them: a fall is a pitch away from the reference's
    if stairs is not None and float(stairs[2]) > 0:
        pitch_ref = jax.jit(lambda x: jnp.degrees(pl.stairs_pose(x, 0.0 * x, 0.0 * x, stairs)[1][0]))
    rows: list[Record] = []
    delayed: list[np.ndarray] = []
    fell, fall_time, cause = False, None, None
    for k in range(steps):
        t = k * h
        if perturb is not None:
            perturb(m, d, t)
            mujoco.mj_kinematics(m, d)
        # the sample: state, feet and loop gaps now (site_xpos is current: see the end of the loop)
        q, u = terrain.to_ground(d.qpos, d.qvel, *ground)
        feet_now = d.site_xpos[foot_site] @ R
        gap = np.linalg.norm(d.site_xpos[cs[:, 0]] - d.site_xpos[cs[:, 1]], axis=1).max() if len(cs) else 0.0
        if not (np.isfinite(q).all() and np.isfinite(u).all()):
            fell, fall_time, cause = True, t, f"MuJoCo state became non-finite at t = {t:.3f} s"
            break
        replan = ctrl.mpc is None or k % ctrl.mpc.every == 0  # the MPC's rate, as in our rollout
        tau, ps, diag = _control(ctrl, jnp.asarray(q), jnp.asarray(u), t, ps, consistent=s.loop_consistent_state,
                                 replan=replan)
        tau, diag = np.asarray(tau), {kk: np.asarray(v) for kk, v in diag.items()}
        why = _fall_check(q, diag, tau, t, s.fall, float(pitch_ref(diag["base_ref"][0])) if pitch_ref else 0.0)
        if why:
            fell, fall_time, cause = True, t, why
            break
        cmd = tau  # what the controller commands now (recorded as tau_cmd)
        if lag:  # a control delay: the torque of the state `lag` steps ago (the first one until then)
            delayed.append(tau)
            tau = delayed[max(0, len(delayed) - 1 - lag)]
        if drv is None:
            applied = np.clip(tau, -tau_lim, tau_lim)
        else:  # the torque–speed lines at MuJoCo's speeds, as in the WBC's QP
            applied = np.clip(tau, *(np.asarray(b) for b in bounds(jnp.asarray(u))))
        d.ctrl[:] = applied[act]
        grf = np.zeros((len(topo.feet), 3))
        n = _substeps(k, s.dt, h)
        for _ in range(n):
            if coulomb is not None:  # the drives' Coulomb friction, the law of our dynamics (model/drive.py)
                d.qfrc_applied[dofs] = -coulomb * np.tanh(d.qvel[dofs] / FRICTION_SPEED)
            mujoco.mj_step(m, d)
            grf += foot_forces(m, d, foot_index) @ R / n  # the force of each substep (efc of its start)
        mujoco.mj_kinematics(m, d)  # site_xpos of the new state (mj_step leaves the pre-step ones)
        rows.append(Record(t=t, time_engine=d.time - n * s.dt, q=q, u=u, tau=applied, tau_cmd=cmd, grf=grf,
                          feet_pos=feet_now, loop_residual=gap, **diag))
        new = warnings(d) - warn0
        if new.any():
            names = ", ".join(f"{mujoco.mjtWarning(i).name} ×{c}" for i, c in enumerate(new) if c)
            fell, fall_time, cause = True, t + h, f"MuJoCo warning {names} during t = {t:.3f}…{t + h:.3f} s"
            break

    traces = _stack(rows, topo)
    if fell and len(topo.loops) and len(rows):
        cause += _singularity_note(traces, [lp.name for lp in topo.loops])
    return ValidationResult(
        robot=robot.name, params=dict(zip(robot.names, map(float, p))), task=spec.name, dt=s.dt, integrator=s.integrator,
        duration=steps * h, simulated=len(rows) * h, fell=fell, fall_time=fall_time, cause=cause,
        metrics=_metrics(traces, problem, pj),
        tracking=_tracking(traces, problem, tau_lim, topo.foot_radius, float(ref.stride_period)),
        wall_time_s=time.perf_counter() - wall0, traces=traces, tau_limit=tau_lim, foot_radius=topo.foot_radius,
        actuated_dofs=topo.actuated_dofs, gait=problem.gait,
    )


def _stack(rows: list[Record], topo) -> Record:
    """The per-step rows as one Record of arrays (empty arrays of the right shapes if none)."""
    if rows:
        return Record(*(np.asarray(np.stack([np.asarray(v, dtype=float) for v in col])) for col in zip(*rows)))
    nf = len(topo.feet)
    shapes = {"q": (topo.nq,), "u": (topo.nv,), "tau": (topo.nu_act,), "tau_cmd": (topo.nu_act,), "udot": (topo.nv,),
              "contact": (nf,),
              "grf": (nf, 3), "lam": (nf, 3), "base_ref": (3,), "base_vel_ref": (3,), "feet_pos": (nf, 3),
              "feet_ref": (nf, 3), "loop_cond": (len(topo.loops),)}
    return Record(*(np.zeros((0, *shapes.get(f, ()))) for f in Record._fields))


LOOP_SINGULAR_KAPPA = 100.0  # passive-joint condition number beyond which a loop is "near singular"


def _singularity_note(tr: Record, loop_names) -> str:
    """Why a linkage robot may have fallen: the worst near-singular pose of its loops, if any.

    Measured on the Table II initial V3 designs: their exact-parallelogram pantographs go flat
    (κ > 10³) in hind swings, and there MuJoCo's linkage can leave the parallelogram branch.
    """
    kap = tr.loop_cond
    k, j = np.unravel_index(np.argmax(kap), kap.shape)
    if not kap[k, j] > LOOP_SINGULAR_KAPPA:
        return ""
    return f"; before it, loop {loop_names[j]} passed near its singular pose (κ = {kap[k, j]:.0f} at t = {tr.t[k]:.3f} s)"


def _fall_check(q, diag, tau, t, fall: FallCriteria, pitch_ref: float = 0.0) -> str | None:
    """A human-readable reason if the measured state or the controller says the robot fell (roll and
    pitch from the reference's: level, but over stairs pitch_ref degrees)."""
    z, zr = q[2], float(diag["base_ref"][2])
    tol = fall.height_tol if t >= fall.settle - 1e-9 else fall.height_tol_early
    if abs(z - zr) > tol:
        return f"base height {z:.3f} m left {zr:.3f} ± {tol:.2f} m at t = {t:.3f} s"
    rp = roll_pitch_deg(q[None])[0] - np.array([0.0, pitch_ref])
    if np.abs(rp).max() > fall.roll_pitch_max_deg:
        which = "roll" if abs(rp[0]) >= abs(rp[1]) else "pitch"
        off = "" if which == "roll" or not pitch_ref else f" from the stairs' {pitch_ref:.1f}°"
        return (f"{which} {rp[0] if which == 'roll' else rp[1]:.1f}°{off} beyond ±{fall.roll_pitch_max_deg:g}° "
                f"at t = {t:.3f} s")
    if not np.isfinite(tau).all():
        return f"controller returned non-finite torques at t = {t:.3f} s"
    pr = float(diag["qp_primal"])
    if not np.isfinite(pr) or pr > fall.qp_primal_max:
        return f"WBC QP failed (primal residual {pr:.2e}) at t = {t:.3f} s"
    return None


# --------------------------------------------------------------------------- figures


def _metrics(tr: Record, problem: Problem, p) -> dict:
    """Every registered metric exactly as metrics.py computes it in our simulator, from the applied τ
    and MuJoCo's qpos, qvel, per control step (None, with its reason, where a run leaves it undefined)."""
    if len(tr.t) < 2:
        return {**{k: None for k in mt.METRICS}, "reason": f"{len(tr.t)} control step(s) completed: no mean to take"}
    rec, ctx = jax.tree_util.tree_map(jnp.asarray, tr), context(problem, p)
    out = {}
    for k, metric in mt.METRICS.items():
        v = float(metric.value(rec, ctx))
        out[k] = v if math.isfinite(v) else None
        if out[k] is None and metric.undefined is not None:
            out[f"{k}_reason"] = metric.undefined(rec, ctx)
    return out


def _tracking(tr: Record, problem: Problem, tau_lim, foot_radius: float, stride_period: float | None = None) -> dict:
    """The shared tracking figures (sim.tracking) and MuJoCo's own: saturation, measured swing
    forces, QP failures, the time offset, how deep the feet sink."""
    if len(tr.t) == 0:
        return {}
    out = tracking(tr, problem, 0, stride_period)
    bad = ~converged(tr.qp_primal, tr.qp_dual)
    stance = tr.contact > 0.5
    out.update({
        "torque_saturation_fraction": float((np.abs(tr.tau_cmd) >= 0.99 * tau_lim).any(axis=1).mean()),
        "grf_swing_max_N": float(np.linalg.norm(tr.grf, axis=-1)[~stance].max(initial=0.0)),
        "qp_failures": int(bad.sum()),
        "time_offset_max_s": float(np.abs(tr.time_engine - tr.t).max()),
        # how deep the foot spheres sink into the soft ground (site = sphere centre), the tread or the rough ground under them
        "foot_penetration_max_m": float(np.maximum(foot_radius - tr.feet_pos[..., 2] + np.asarray(pl.terrain_height(
            jnp.asarray(tr.feet_pos[..., :2]), *jax.tree_util.tree_map(
                lambda a: jnp.asarray(a)[0], (problem.refs.stairs, problem.refs.rough, problem.refs.rough_span)))), 0.0).max()),
    })
    return out


def save_npz(result: ValidationResult, path) -> Path:
    """Per-step traces (the Record fields) and a JSON summary, written atomically."""
    path = Path(path)
    with atomic(path) as tmp:
        with open(tmp, "wb") as f:  # a file object: numpy appends no second ".npz"
            np.savez_compressed(f, **result.traces._asdict(), tau_limit=result.tau_limit,
                                summary=np.array(json.dumps(strict(result.to_dict()), allow_nan=False)))
    return path
