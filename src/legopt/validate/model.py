"""The MuJoCo side of the validation: the exported MJCF loaded and tuned (`ModelTuning`), and
what the loop reads off MuJoCo's model and data (feet, actuators, loop sites, contact forces).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..errors import LegoptError

INTEGRATORS = {
    "euler": mujoco.mjtIntegrator.mjINT_EULER,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
    "rk4": mujoco.mjtIntegrator.mjINT_RK4,
}


class ValidationError(LegoptError, ValueError):
    """Bad validation settings (integrator, time step, duration, task) or a run too short for a figure."""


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
    guides: whether the redundant links of exact parallelograms (`model.tree.Guide`, exported
    as tendon equalities) act. Off, the Table II initial V3 designs leave the parallelogram
    branch at their pantograph's change point and fall (measured; see validate/loop.py) — kept
    as a switch to show exactly that.
    noslip_iterations: MuJoCo's no-slip post-solver on the friction forces. Its soft friction
    otherwise lets a loaded foot creep at any tangential force, however far inside the cone:
    standing, the Go2's feet (whose controller squeezes the ground to spare its hip motors)
    splayed by 70 mm in 4.2 s and the base sank 19 mm; with 10 iterations 0.8 mm and 0.03 mm
    (measured). Real feet stick inside the friction cone; so do these.
    """

    eq_solimp: tuple | None = (0.9999, 0.9999, 0.001, 0.5, 2.0)
    eq_timeconst_steps: float | None = 2.0
    foot_solref: tuple | None = None
    foot_solimp: tuple | None = None
    friction: float | None = None
    guides: bool = True
    noslip_iterations: int = 10


def load_model(xml: str, dt: float, integrator: str, tuning: ModelTuning = ModelTuning()) -> mujoco.MjModel:
    if integrator not in INTEGRATORS:
        raise ValidationError(f"unknown integrator {integrator!r}; valid: {', '.join(INTEGRATORS)}")
    m = mujoco.MjModel.from_xml_string(xml)
    m.opt.timestep = dt
    m.opt.integrator = INTEGRATORS[integrator]
    for g in [*foot_geoms(m), *ground_geoms(m)]:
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
    m.opt.noslip_iterations = tuning.noslip_iterations
    return m


def ground_geoms(m) -> list[int]:
    """The ground: the plane and the stairs' boxes (mjcf.py names them ground, ground_step_i)."""
    return [g for g in range(m.ngeom) if (mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or "").startswith("ground")]


def foot_geoms(m) -> list[int]:
    """Foot sphere geoms: every geom that can collide, except the ground (mjcf.py's convention)."""
    ground = set(ground_geoms(m))
    return [g for g in range(m.ngeom) if g not in ground and (m.geom_contype[g] or m.geom_conaffinity[g])]


def actuator_map(m, topo) -> np.ndarray:
    """a → index into τ (topo.actuated_dofs order) for each MuJoCo actuator a, checked by dof."""
    dof_of_act = [int(m.jnt_dofadr[m.actuator_trnid[a, 0]]) for a in range(m.nu)]
    dofs = list(topo.actuated_dofs)
    if sorted(dof_of_act) != sorted(dofs):
        raise ValidationError(f"MJCF actuators drive dofs {dof_of_act}, the controller {dofs}")
    return np.array([dofs.index(k) for k in dof_of_act])


def connect_sites(m) -> np.ndarray:
    """(n_loops, 2) site ids of the site-based connect equalities."""
    rows = [(m.eq_obj1id[e], m.eq_obj2id[e]) for e in range(m.neq)
            if m.eq_type[e] == mujoco.mjtEq.mjEQ_CONNECT and m.eq_objtype[e] == mujoco.mjtObj.mjOBJ_SITE]
    return np.array(rows, dtype=int).reshape(-1, 2)


def foot_forces(m, d, foot_index: dict) -> np.ndarray:
    """Ground reaction force on each foot (n_feet, 3), world frame, summed over its contacts."""
    out = np.zeros((len(foot_index), 3))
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


def warnings(d) -> np.ndarray:
    """MuJoCo's warning counters, one per mjtWarning."""
    return np.array([w.number for w in d.warning])
