"""Sim-to-sim validation: the same planner and QP whole-body controller drive the exported
MJCF in MuJoCo (soft contacts with friction, loops as `connect` equalities, implicit
integration), the paper's ODE check (§VI) with today's simulator.

Loop (zero-order hold at the controller's rate h = 8.3 ms):

    for k = 0, 1, …:   t_k = k·h
        read MuJoCo's qpos, qvel (they are exactly our q, u: free joint first, hinges in tree order)
        τ_k, planner state ← the jitted planner + WBC of `sim.rollout.simulate` at (q, u, t_k)
        d.ctrl ← clip(τ_k, ±60 N m);  mj_step n_k times

Timing: h/dt is not an integer for dt = 2 ms (4.15), so step k holds its torque for the
substeps whose start time, rounded to the MuJoCo grid, falls in [t_k, t_{k+1}):
n_k = round((k+1)h/dt) − round(kh/dt) (4 or 5 at dt = 2 ms). MuJoCo's d.time at sample k is
then round(kh/dt)·dt, within dt/2 of the controller's t_k = k·h, and the offset never
accumulates (it is recorded as `time_mujoco`). The controller keeps t_k = k·h so the gait
schedule and base reference are exactly those of our simulator.

MuJoCo model adjustments (`ModelTuning`, applied to the loaded MjModel; mjcf.py is left as is)
are documented there.

Measured (NOMINAL TROT, 4.2 s, dt = 2 ms, implicitfast): Dog V2 and five of the six paper
optima trot with height error ≤ 0.8 mm, loop gaps ≤ 0.05 mm and SMAV/PQ/PZR within 3–15 % of
our simulator. paper:V3-PQ trots too but its loops open by up to 4.5 mm in violent hind swings
(our own simulator diverges on it at 0.7 s). The Table II *initial* V3 designs are exact-
parallelogram pantographs (b1 = b3, b2 = b4) that pass their change point (all four pivots in
line, where the linkage may continue as an anti-parallelogram) in every hind swing. Exported
bare, MuJoCo's linkage takes the other branch there (HL at t = 2.06 s: knee + ankle angle, zero
on the parallelogram branch, reaches 1.5 rad by 2.5 s) and the robot falls at 2.3–2.6 s. Exported
with the redundant link a builder adds (`designs.base.Guide`, a tendon equality), all four run
all four tasks: height error < 1 mm, loop gaps ≤ 0.06 mm (`ModelTuning.guides` switches it).
A falling run's `cause` names the worst near-singular loop (`_singularity_note`).
"""

from __future__ import annotations

import csv
import json
import time
from dataclasses import dataclass, field, fields
from functools import lru_cache
from pathlib import Path
from types import SimpleNamespace
from typing import Callable, Mapping

import jax
import jax.numpy as jnp
import mujoco
import numpy as np

from .. import metrics as mt
from ..control import planner as pl
from ..control.planner import GaitConfig
from ..control.wbc import WBCConfig
from ..designs.base import Robot
from ..errors import LegoptError
from ..model import loops
from ..model.mjcf import export_design
from ..sim.evaluate import SETTLE_CHECK, qp_converged, stride_speeds
from ..sim.rollout import H, N, control_step, hip_offsets, project_loops, task_params

INTEGRATORS = {
    "euler": mujoco.mjtIntegrator.mjINT_EULER,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
    "rk4": mujoco.mjtIntegrator.mjINT_RK4,
}


class ValidationError(LegoptError, ValueError):
    """Bad validation settings (integrator, time step, duration, task)."""


@dataclass(frozen=True)
class ModelTuning:
    """Changes made to the loaded MjModel (None: keep what mjcf.py exported).

    eq_solimp: impedance of every equality — the loop-closure `connect`s and the guides. MuJoCo's default
    (0.9, 0.95, …) makes them soft springs: the hind linkages carry ~10² N through levers of
    5–8 cm, and the loops opened by 3–7 mm within 50 ms (measured, V3-PQ and paper:V3-SMAV),
    after which the WBC — which assumes rigid loops and corrects f with Baumgarte gains 1/h² —
    had no feasible QP at t = 25 ms. 0.9999 (MuJoCo's maximum) makes them nearly hard.
    eq_timeconst_steps: their solref time constant in time steps (critically damped); 2 is
    MuJoCo's stable minimum. With d ≈ 1 what remains of the gap is position drift of the
    first-order integrator (q += dt·v on a curved constraint), which this time constant
    pulls back: measured at dt = 2 ms, 4.2 s, paper Table II optima: max gap 0.04–0.17 mm with
    the default 0.02 s, 0.01–0.04 mm with 2·dt.
    foot_solref / foot_solimp / friction: the foot–ground contact, set on the foot geoms and
    the ground alike (MuJoCo mixes a pair's solref/solimp by solmix, friction by max). Kept as
    exported by default: the feet sink 1.5–3 mm under the robot's weight, and stiffer contacts
    (solref 5 ms, solimp 0.99) did not keep V3-PQ from falling before it had its guide (measured).
    guides: whether the redundant links of exact parallelograms (`designs.base.Guide`, exported
    as tendon equalities) act. Off, the Table II initial V3 designs leave the parallelogram
    branch at their pantograph's change point and fall (measured; see the module doc) — kept
    as a switch to show exactly that.
    """

    eq_solimp: tuple | None = (0.9999, 0.9999, 0.001, 0.5, 2.0)
    eq_timeconst_steps: float | None = 2.0
    foot_solref: tuple | None = None
    foot_solimp: tuple | None = None
    friction: float | None = None
    guides: bool = True


@dataclass(frozen=True)
class FallCriteria:
    """When a run counts as a fall (then it stops and reports why)."""

    height_tol: float = 0.05  # |z − z_ref| after `settle`, m
    height_tol_early: float = 0.10  # before `settle` (the start-up transient), m
    settle: float = SETTLE_CHECK  # s
    roll_pitch_max_deg: float = 30.0
    # A QP whose equality residual is this large did not find a force distribution at all
    # (the state left what the controller can handle); smaller misses are only recorded.
    qp_primal_max: float = 1e-3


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
    metrics: dict  # smav, pq, pzr from MuJoCo's applied torques and joint velocities
    tracking: dict
    wall_time_s: float
    traces: dict = field(repr=False)  # per control step, numpy arrays (see `validate`)

    def to_dict(self, traces: bool = False) -> dict:
        out = {f.name: getattr(self, f.name) for f in fields(self) if f.name != "traces"}
        if traces:
            out["traces"] = {k: np.asarray(v).tolist() for k, v in self.traces.items()}
        return out


# --------------------------------------------------------------------------- controller


def loop_consistent(topo, geom, q, u):
    """The measured state mapped onto the rigid-loop manifold the controller models.

    MuJoCo's connect equalities are soft, so its q, u leave small closure gaps f and gap
    rates J u (~0.1 mm, ~mm/s). The WBC corrects them with Baumgarte gains 1/h², and where a
    hind pantograph passes near its singular (flat) pose a tiny gap asks for a huge
    acceleration. A real robot does not measure its passive joints either: it computes them
    from the actuated encoders through the closures. We do the minimum-norm version over all
    hinges (well conditioned where the passive-joint Jacobian alone is not):
    q ← q − J⁺ f (one Gauss–Newton step, as `project_loops`), u ← u − J⁺ J u.
    """
    if not topo.loops:
        return q, u
    q = project_loops(topo, geom, q)
    J = loops.loop_jacobian(topo, geom, q)[:, 6:]
    return q, u.at[6:].add(-J.T @ jnp.linalg.solve(J @ J.T, J @ u[6:]))


@lru_cache(maxsize=None)
def controller_fn(robot: Robot, wbc: WBCConfig, gait: GaitConfig, consistent: bool = False):
    """Jitted (p, base0, q, u, t, planner_state, TaskParams) → (τ, planner_state, diagnostics).

    One step of exactly what `simulate` does inside its scan (after `loop_consistent` when
    `consistent`). The design p is an argument (not closed over) so every design of a robot
    reuses one compilation.
    """
    topo = robot.topology

    def step(p, base0, q, u, t, ps, task):
        geom = robot.build(p)
        if consistent:
            q, u = loop_consistent(topo, geom, q, u)
        spec = pl.TaskSpec("task", task.height, task.velocity, 0.0, task.trot)
        _, tg, out, ps = control_step(topo, geom, wbc, gait, spec, hip_offsets(topo, geom), base0, q, u, t, ps)
        diag = {
            "contact": tg.contact, "base_ref": tg.base.pos, "base_vel_ref": tg.base.vel,
            "lam_planned": out.lam_feet, "feet_ref": tg.feet_pos,
            "qp_primal": out.sol.primal_residual, "qp_dual": out.sol.dual_residual,
            # how close each loop is to its singular pose (passive-joint Jacobian), for diagnosis
            "loop_cond": loops.passive_condition_numbers(topo, geom, q),
        }
        return out.tau, ps, diag

    return jax.jit(step)


# --------------------------------------------------------------------------- MuJoCo model


def load_model(xml: str, dt: float, integrator: str, tuning: ModelTuning = ModelTuning()) -> mujoco.MjModel:
    if integrator not in INTEGRATORS:
        raise ValidationError(f"unknown integrator {integrator!r}; valid: {', '.join(INTEGRATORS)}")
    if not (0.0 < dt <= H):
        raise ValidationError(f"time step dt = {dt} s must lie in (0, {H}] s")
    m = mujoco.MjModel.from_xml_string(xml)
    m.opt.timestep = dt
    m.opt.integrator = INTEGRATORS[integrator]
    feet = _foot_geoms(m)
    ground = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "ground")
    for g in [*feet, ground]:
        if tuning.foot_solref is not None:
            m.geom_solref[g] = tuning.foot_solref
        if tuning.foot_solimp is not None:
            m.geom_solimp[g] = tuning.foot_solimp
        if tuning.friction is not None:
            m.geom_friction[g, 0] = tuning.friction
    if tuning.eq_timeconst_steps is not None:
        m.eq_solref[:] = (tuning.eq_timeconst_steps * dt, 1.0)
    if tuning.eq_solimp is not None:
        m.eq_solimp[:] = tuning.eq_solimp
    if not tuning.guides:
        m.eq_active0[m.eq_type == mujoco.mjtEq.mjEQ_TENDON] = 0
    return m


def _foot_geoms(m) -> list[int]:
    """Foot sphere geoms: every geom that can collide, except the ground (mjcf.py's convention)."""
    ground = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "ground")
    return [g for g in range(m.ngeom) if g != ground and (m.geom_contype[g] or m.geom_conaffinity[g])]


def _actuator_map(m, topo) -> np.ndarray:
    """a → index into τ (topo.actuated_dofs order) for each MuJoCo actuator a, checked by dof."""
    dof_of_act = [int(m.jnt_dofadr[m.actuator_trnid[a, 0]]) for a in range(m.nu)]
    dofs = list(topo.actuated_dofs)
    if sorted(dof_of_act) != sorted(dofs):
        raise ValidationError(f"MJCF actuators drive dofs {dof_of_act}, the controller {dofs}")
    return np.array([dofs.index(k) for k in dof_of_act])


def _connect_sites(m) -> np.ndarray:
    """(n_loops, 2) site ids of the site-based connect equalities."""
    rows = [(m.eq_obj1id[e], m.eq_obj2id[e]) for e in range(m.neq)
            if m.eq_type[e] == mujoco.mjtEq.mjEQ_CONNECT and m.eq_objtype[e] == mujoco.mjtObj.mjOBJ_SITE]
    return np.array(rows, dtype=int).reshape(-1, 2)


def _foot_forces(m, d, foot_index: dict) -> np.ndarray:
    """Ground reaction force on each foot (4, 3), world frame, summed over its contacts."""
    out = np.zeros((4, 3))
    f6 = np.zeros(6)
    for i in range(d.ncon):
        c = d.contact[i]
        # mj_contactForce gives the force geom1 exerts on geom2 in the contact frame (rows of
        # `frame`: normal from geom1 to geom2, then the tangents)
        if c.geom2 in foot_index:
            foot, sign = foot_index[c.geom2], 1.0
        elif c.geom1 in foot_index:
            foot, sign = foot_index[c.geom1], -1.0
        else:
            continue
        mujoco.mj_contactForce(m, d, i, f6)
        out[foot] += sign * (c.frame.reshape(3, 3).T @ f6[:3])
    return out


def _roll_pitch_deg(quat) -> np.ndarray:
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, quat)
    R = R.reshape(3, 3)
    return np.degrees([np.arctan2(R[2, 1], R[2, 2]), np.arcsin(np.clip(-R[2, 0], -1.0, 1.0))])


def _warnings(d) -> np.ndarray:
    return np.array([w.number for w in d.warning])


def _substeps(k: int, dt: float) -> int:
    """MuJoCo steps that hold control k: round((k+1)h/dt) − round(kh/dt) (see module doc)."""
    r = lambda x: int(np.floor(x + 0.5))  # noqa: E731  (not banker's rounding)
    return r((k + 1) * H / dt) - r(k * H / dt)


# --------------------------------------------------------------------------- the loop


def validate(robot: Robot, p, task: str = "nominal-trot", duration: float | None = None, dt: float = 0.002,
             integrator: str = "implicitfast", wbc: WBCConfig = WBCConfig(), gait: GaitConfig = GaitConfig(),
             tuning: ModelTuning = ModelTuning(), fall: FallCriteria = FallCriteria(),
             perturb: Callable | None = None, qvel_offset=None, loop_consistent_state: bool = False) -> ValidationResult:
    """Run design p on `task` in MuJoCo under our planner + WBC; metrics, tracking, traces.

    duration: simulated seconds (default N·h = 508 steps, the task length).
    perturb(model, data, t): called before each control step (e.g. to set d.xfrc_applied).
    qvel_offset: added to the home keyframe's qvel (an initial kick).
    loop_consistent_state: the controller sees the measured state mapped onto closed loops
    (`loop_consistent`); recorded traces and metrics are MuJoCo's own q, u either way. Off by
    default: with stiff connects (ModelTuning) it changed no outcome measured (V3 presets,
    4.2 s), and the raw measured state is the plainer test of the controller.
    A fall (see FallCriteria) stops the run; the result says when and why, with the metrics
    and figures of the steps completed. Infeasible designs raise InfeasibleDesignError.
    """
    wall0 = time.perf_counter()
    try:
        spec = pl.task(task)
    except ValueError as e:
        raise ValidationError(str(e)) from None
    steps = N if duration is None else int(round(duration / H))
    if steps < 1:
        raise ValidationError(f"duration {duration} s is shorter than one control step ({H} s)")
    p = np.asarray(p, dtype=float)
    topo = robot.topology
    m = load_model(export_design(robot, p), dt, integrator, tuning)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, "home"))
    if qvel_offset is not None:
        d.qvel[:] += np.asarray(qvel_offset, dtype=float)
    mujoco.mj_forward(m, d)

    act = _actuator_map(m, topo)
    tau_lim = m.actuator_ctrlrange[:, 1][np.argsort(act)]  # per τ entry (±60 N m from the MJCF)
    feet = _foot_geoms(m)
    foot_site = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, topo.site_names[s]) for s in topo.feet]
    foot_index = {mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, topo.site_names[s]): i for i, s in enumerate(topo.feet)}
    assert set(foot_index) == set(feet), "every foot site has its collision sphere"
    cs = _connect_sites(m)

    ctrl = controller_fn(robot, wbc, gait, loop_consistent_state)
    base0 = jnp.asarray(d.qpos[:3].copy())
    ps = pl.planner_init(jnp.asarray(d.site_xpos[foot_site].copy()))
    tp = task_params(task)
    pj = jnp.asarray(p)
    warn0 = _warnings(d)

    rec = {k: [] for k in ("t", "time_mujoco", "qpos", "qvel", "tau", "tau_cmd", "contact", "grf", "lam_planned",
                           "base_ref", "base_vel_ref", "feet_pos", "feet_ref", "loop_violation", "qp_primal", "qp_dual",
                           "loop_cond")}
    fell, fall_time, cause = False, None, None
    for k in range(steps):
        t = k * H
        if perturb is not None:
            perturb(m, d, t)
            mujoco.mj_kinematics(m, d)
        # the sample: state, feet and loop gaps now (site_xpos is current: see the end of the loop)
        q, u = d.qpos.copy(), d.qvel.copy()
        feet_now = d.site_xpos[foot_site].copy()
        viol = np.linalg.norm(d.site_xpos[cs[:, 0]] - d.site_xpos[cs[:, 1]], axis=1).max() if len(cs) else 0.0
        if not (np.isfinite(q).all() and np.isfinite(u).all()):
            fell, fall_time, cause = True, t, f"MuJoCo state became non-finite at t = {t:.3f} s"
            break
        tau, ps, diag = ctrl(pj, base0, jnp.asarray(q), jnp.asarray(u), t, ps, tp)
        tau, diag = np.asarray(tau), {kk: np.asarray(v) for kk, v in diag.items()}
        why = _fall_check(q, diag, tau, t, fall)
        if why:
            fell, fall_time, cause = True, t, why
            break
        applied = np.clip(tau, -tau_lim, tau_lim)
        d.ctrl[:] = applied[act]
        grf = np.zeros((4, 3))
        n = _substeps(k, dt)
        for _ in range(n):
            mujoco.mj_step(m, d)
            grf += _foot_forces(m, d, foot_index) / n  # the force of each substep (efc of its start)
        mujoco.mj_kinematics(m, d)  # site_xpos of the new state (mj_step leaves the pre-step ones)
        for name, v in (("t", t), ("time_mujoco", d.time - n * dt), ("qpos", q), ("qvel", u), ("tau", applied),
                        ("tau_cmd", tau), ("grf", grf), ("loop_violation", viol), ("feet_pos", feet_now)):
            rec[name].append(v)
        for name in ("contact", "lam_planned", "base_ref", "base_vel_ref", "feet_ref", "qp_primal", "qp_dual", "loop_cond"):
            rec[name].append(diag[name])
        new = _warnings(d) - warn0
        if new.any():
            names = ", ".join(f"{mujoco.mjtWarning(i).name} ×{c}" for i, c in enumerate(new) if c)
            fell, fall_time, cause = True, t + H, f"MuJoCo warning {names} during t = {t:.3f}…{t + H:.3f} s"
            break

    nk = len(rec["t"])
    nq, nv, nt = topo.nq, topo.nv, topo.nu_act
    empty = {"qpos": (nq,), "qvel": (nv,), "tau": (nt,), "tau_cmd": (nt,), "contact": (4,), "grf": (4, 3),
             "lam_planned": (4, 3), "base_ref": (3,), "base_vel_ref": (3,), "feet_pos": (4, 3), "feet_ref": (4, 3),
             "loop_cond": (len(topo.loops),)}
    traces = {kk: np.asarray(v, dtype=float).reshape((nk, *empty.get(kk, ()))) for kk, v in rec.items()}
    traces["tau_limit"] = tau_lim
    traces["foot_radius"] = np.array(topo.foot_radius)
    if fell and len(topo.loops) and nk:
        cause += _singularity_note(traces, [lp.name for lp in topo.loops])
    return ValidationResult(
        robot=robot.name, params=dict(zip(robot.names, map(float, p))), task=task, dt=dt, integrator=integrator,
        duration=steps * H, simulated=nk * H, fell=fell, fall_time=fall_time, cause=cause,
        metrics=_metrics(traces, topo.actuated_dofs), tracking=_tracking(traces, spec, gait),
        wall_time_s=time.perf_counter() - wall0, traces=traces,
    )


LOOP_SINGULAR_KAPPA = 100.0  # passive-joint condition number beyond which a loop is "near singular"


def _singularity_note(tr: dict, loop_names) -> str:
    """Why a linkage robot may have fallen: the worst near-singular pose of its loops, if any.

    Measured on the Table II initial V3 designs: their exact-parallelogram pantographs go flat
    (κ > 10³) in hind swings, and there MuJoCo's linkage can leave the parallelogram branch.
    """
    kap = tr["loop_cond"]
    k, j = np.unravel_index(np.argmax(kap), kap.shape)
    if not kap[k, j] > LOOP_SINGULAR_KAPPA:
        return ""
    return f"; before it, loop {loop_names[j]} passed near its singular pose (κ = {kap[k, j]:.0f} at t = {tr['t'][k]:.3f} s)"


def _fall_check(q, diag, tau, t, fall: FallCriteria) -> str | None:
    """A human-readable reason if the measured state or the controller says the robot fell."""
    z, zr = q[2], float(diag["base_ref"][2])
    tol = fall.height_tol if t >= fall.settle - 1e-9 else fall.height_tol_early
    if abs(z - zr) > tol:
        return f"base height {z:.3f} m left {zr:.3f} ± {tol:.2f} m at t = {t:.3f} s"
    rp = _roll_pitch_deg(q[3:7])
    if np.abs(rp).max() > fall.roll_pitch_max_deg:
        which = "roll" if abs(rp[0]) >= abs(rp[1]) else "pitch"
        return f"{which} {rp[0] if which == 'roll' else rp[1]:.1f}° beyond ±{fall.roll_pitch_max_deg:g}° at t = {t:.3f} s"
    if not np.isfinite(tau).all():
        return f"controller returned non-finite torques at t = {t:.3f} s"
    pr = float(diag["qp_primal"])
    if not np.isfinite(pr) or pr > fall.qp_primal_max:
        return f"WBC QP failed (primal residual {pr:.2e}) at t = {t:.3f} s"
    return None


# --------------------------------------------------------------------------- figures


def _metrics(tr: dict, actuated_dofs) -> dict:
    """SMAV, PQ, PZR exactly as metrics.py, from the applied τ and MuJoCo's qvel, per control step."""
    if len(tr["t"]) < 2:
        return {k: float("nan") for k in mt.METRICS}
    return {k: float(v) for k, v in mt.all_metrics(jnp.asarray(tr["qvel"]), jnp.asarray(tr["tau"]), actuated_dofs).items()}


def _tracking(tr: dict, spec: pl.TaskSpec, gait: GaitConfig) -> dict:
    nk = len(tr["t"])
    if nk == 0:
        return {}
    q, t = tr["qpos"], tr["t"]
    k0 = min(int(round(SETTLE_CHECK / H)), nk - 1)
    rp = np.array([_roll_pitch_deg(qq[3:7]) for qq in q])
    sat = np.abs(tr["tau_cmd"]) >= 0.99 * tr["tau_limit"]  # at the QP's bound or clipped
    pr, du = tr["qp_primal"], tr["qp_dual"]
    bad = ~qp_converged(pr, du)
    stance = tr["contact"] > 0.5
    out = {
        "height_error_max_m": float(np.abs(q[k0:, 2] - tr["base_ref"][k0:, 2]).max()),
        "roll_pitch_max_deg": float(np.abs(rp).max()),
        "loop_violation_max_m": float(tr["loop_violation"].max()),
        "loop_condition_max": float(tr["loop_cond"].max(initial=0.0)),
        "torque_max_Nm": float(np.abs(tr["tau"]).max()),
        "torque_saturation_fraction": float(sat.any(axis=1).mean()),  # control steps with a motor at its limit
        "grf_swing_max_N": float(np.linalg.norm(tr["grf"], axis=-1)[~stance].max(initial=0.0)),
        "qp_primal_residual_max": float(np.nanmax(pr)),
        "qp_failures": int(bad.sum()),
        "qp_failure": ({"step": int(np.argmax(bad)), "t": float(t[np.argmax(bad)]),
                        "primal_residual": float(pr[np.argmax(bad)]), "dual_residual": float(du[np.argmax(bad)])}
                       if bad.any() else None),
        "time_offset_max_s": float(np.abs(tr["time_mujoco"] - t).max()),
        # how deep the foot spheres sink into the soft ground (site = sphere centre)
        "foot_penetration_max_m": float(np.maximum(tr["foot_radius"] - tr["feet_pos"][..., 2], 0.0).max()),
    }
    if spec.trot:
        strides = stride_speeds(SimpleNamespace(t=t, q=q, base_ref=tr["base_ref"]), gait, H)
        if strides:
            out["stride_speed_m_s"] = [round(v, 4) for v, _, _ in strides]
            out["stride_speed_ref_m_s"] = [round(v, 4) for _, v, _ in strides]
            out["stride_speed_error_max_m_s"] = float(max(abs(v - vr) for v, vr, _ in strides))
    return out


def save_npz(result: ValidationResult, path) -> Path:
    """Per-step traces (t, qpos, qvel, tau, contact, grf, base_ref, loop_violation, …) and a JSON summary."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, **result.traces, summary=np.array(json.dumps(result.to_dict())))
    return path


def stride_integrands(result: ValidationResult, gait: GaitConfig = GaitConfig(), actuated_dofs=None) -> dict:
    """Per-step integrands of SMAV, PQ, PZR over the last whole stride after the velocity ramp.

    With π = u ∘ Sᵀτ (actuated joints): SMAV ‖τ‖², PQ (1ᵀπ)² − ‖π‖², PZR 1ᵀ⌊π⌋⁺ (metrics.py),
    so each metric is the time mean of its integrand. phase runs 0…1 over the stride, whose
    start is on the gait's grid (settle_time + n·stride_period), so designs line up.
    """
    tr = result.traces
    t = tr["t"]
    if actuated_dofs is None:
        from ..designs import get_robot

        actuated_dofs = get_robot(result.robot).topology.actuated_dofs
    first = gait.settle_time + gait.ramp_time  # trotting at the full speed from here on
    T = gait.stride_period
    # strides sit on the gait's grid [settle + nT, settle + (n+1)T); take the last one whose
    # samples were all simulated (samples i … j−1)
    n = int(np.floor((len(t) * H - gait.settle_time) / T + 1e-9)) - 1
    while n >= 0 and int(round((gait.settle_time + (n + 1) * T) / H)) > len(t):
        n -= 1
    start = gait.settle_time + n * T
    if n < 0 or start < first - 1e-9:
        raise ValidationError(f"{result.robot}: no whole stride after t = {first:.2f} s in {len(t) * H:.2f} s "
                              f"simulated{' (it fell)' if result.fell else ''}")
    i, j = int(round(start / H)), int(round((start + T) / H))
    pi = np.asarray(mt.power(tr["qvel"][i:j], tr["tau"][i:j], actuated_dofs))
    return {
        "t": t[i:j], "phase": (t[i:j] - start) / T,
        "smav": np.sum(tr["tau"][i:j] ** 2, axis=-1),
        "pq": np.sum(pi, axis=-1) ** 2 - np.sum(pi**2, axis=-1),
        "pzr": np.sum(np.maximum(pi, 0.0), axis=-1),
    }


def stride_plot(results_by_label: Mapping[str, ValidationResult], out_png, gait: GaitConfig = GaitConfig()) -> tuple[Path, Path]:
    """The paper's Fig. 6: SMAV (log y), PQ, PZR integrands over one NOMINAL TROT stride, one line
    per design; PNG plus a CSV beside it (label, phase, t, smav, pq, pzr)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure  # no pyplot: no global backend is touched

    out_png = Path(out_png)
    out_png.parent.mkdir(parents=True, exist_ok=True)
    data = {lab: stride_integrands(r, gait) for lab, r in results_by_label.items()}
    fig = Figure(figsize=(13, 3.8))
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, 3)
    titles = {"smav": "SMAV integrand ‖τ‖² [N² m²]", "pq": "PQ integrand (Σπ)² − ‖π‖² [W²]", "pzr": "PZR integrand Σ⌊π⌋⁺ [W]"}
    for ax, key in zip(axes, ("smav", "pq", "pzr")):
        for lab, s in data.items():
            ax.plot(s["phase"], s[key], label=lab, lw=1.3)
        ax.set_title(titles[key], fontsize=10)
        ax.set_xlabel("stride phase")
        ax.grid(alpha=0.3)
    axes[0].set_yscale("log")
    axes[0].legend(fontsize=8)
    fig.suptitle("NOMINAL TROT in MuJoCo, one stride")
    fig.tight_layout()
    fig.savefig(out_png, dpi=130)
    out_csv = out_png.with_suffix(".csv")
    with open(out_csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["label", "phase", "t", "smav", "pq", "pzr"])
        for lab, s in data.items():
            for r in range(len(s["t"])):
                w.writerow([lab, f"{s['phase'][r]:.6f}", f"{s['t'][r]:.6f}"] + [f"{s[k][r]:.10g}" for k in ("smav", "pq", "pzr")])
    return out_png, out_csv
