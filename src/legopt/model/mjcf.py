"""MJCF export of any design, from the same tree that drives our dynamics.

Free-joint base, hinge joints in our body order (depth-first, so qpos/qvel match ours),
explicit inertials (geoms carry no mass), sphere point feet that alone collide and only
with the ground, closed loops as site-based `connect` equalities (site anchors follow
the bodies; body anchors would be frozen at compile time), the redundant links of exact
parallelograms (`designs.base.Guide`) as fixed tendons held at their standing length,
torque motors on the actuated hinges limited to the topology's torque limits (their drives' rotor
inertia, viscous friction and parallel spring as the joints' armature, damping, stiffness and springref:
model/drive.py), and a keyframe
`home` with the given standing state (`legopt.export` solves it for a design).

Guides are massless and kinematic (a real second coupler would add its mass), and like the
loops they keep MuJoCo's default softness here; `validate.model.ModelTuning` stiffens both.
"""

from __future__ import annotations

import numpy as np
from xml.sax.saxutils import quoteattr

from .tree import Geometry, Topology, joint_positions, site_positions_local

FRICTION = 0.7
TIMESTEP = 0.002


def _f(x) -> str:
    return " ".join(f"{float(v):.17g}" for v in np.atleast_1d(np.asarray(x, dtype=float)))


def to_mjcf(topo: Topology, geom: Geometry, home_qpos=None, timestep: float = TIMESTEP, guides=(),
            ground_quat=None, ground_z: float = 0.0, steps=(), hfield=None) -> str:
    """The MJCF of the tree; ground_quat (w, x, y, z): the ground plane turned so (a slope: sim/terrain.py;
    home_qpos is then already the world's); ground_z: the plane's height; steps: (centre, half-sizes) of
    boxes on it (stairs), named ground_step_i and colliding as the plane does; hfield: rough ground
    (sim/terrain.hfield's nrow, ncol, elevation, pos, size), the geom ground_rough."""
    r = np.asarray(joint_positions(geom))
    sites = np.asarray(site_positions_local(geom))
    mass, com, inertia = (np.asarray(a) for a in (geom.mass, geom.com, geom.inertia))
    children = {i: [j for j in range(topo.nb) if topo.parents[j] == i] for i in range(topo.nb)}
    foot_sites = set(topo.feet)
    lines: list[str] = []
    drives = {}  # body → its hinge's drive attributes (the Coulomb term is the validation loop's: model/drive.py)
    if geom.drive is not None:
        d = {k: np.asarray(v) for k, v in geom.drive._asdict().items()}
        for k, dof in enumerate(topo.actuated_dofs):
            drives[dof - 5] = (f' armature="{_f(d["gear"][k] ** 2 * d["rotor_inertia"][k])}" damping="{_f(d["damping"][k])}"'
                               f' stiffness="{_f(d["stiffness"][k])}" springref="{_f(d["rest"][k])}"')

    def inertial(i):
        I = inertia[i]
        full = [I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]]
        return f'<inertial pos="{_f(com[i])}" mass="{_f(mass[i])}" fullinertia="{_f(full)}"/>'

    def body(i, depth):
        pad = "  " * depth
        name = topo.body_names[i]
        pos = r[i] if i > 0 else [0.0, 0.0, 0.5]
        lines.append(f"{pad}<body name={quoteattr(name)} pos=\"{_f(pos)}\">")
        if i == 0:
            lines.append(f'{pad}  <freejoint name="root"/>')
            lines.append(f'{pad}  <geom name="torso" type="box" size="{_f(np.array(topo.base_size) / 2)}" rgba="0.3 0.4 0.6 1"/>')
        else:
            rng = topo.joint_ranges[i - 1] if topo.joint_ranges else (-np.inf, np.inf)
            limit = f' range="{_f(rng)}" limited="true"' if np.isfinite(rng).all() else ""
            lines.append(f'{pad}  <joint name={quoteattr(topo.joint_names[i - 1])} type="hinge" axis="{_f(topo.axes[i])}"'
                         f'{limit}{drives.get(i, "")}/>')
        lines.append(f"{pad}  {inertial(i)}")
        for j in children[i]:  # a capsule from this body's origin to each child joint (visual only)
            if i > 0 and np.linalg.norm(r[j]) > 1e-9:
                lines.append(f'{pad}  <geom type="capsule" size="0.015" fromto="0 0 0 {_f(r[j])}" rgba="0.7 0.7 0.7 1"/>')
        for s, b in enumerate(topo.site_bodies):
            if b != i:
                continue
            sname = topo.site_names[s]
            lines.append(f'{pad}  <site name={quoteattr(sname)} pos="{_f(sites[s])}" size="0.01"/>')
            if np.linalg.norm(sites[s]) > 1e-9:
                lines.append(f'{pad}  <geom type="capsule" size="0.012" fromto="0 0 0 {_f(sites[s])}" rgba="0.8 0.6 0.3 1"/>')
            if s in foot_sites:
                lines.append(
                    f'{pad}  <geom name={quoteattr(sname)} type="sphere" size="{_f(topo.foot_radius)}" pos="{_f(sites[s])}" '
                    f'contype="0" conaffinity="1" condim="3" friction="{FRICTION} 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>'
                )
        for j in children[i]:
            body(j, depth + 1)
        lines.append(f"{pad}</body>")

    body(0, 2)
    worldbody = "\n".join(lines)
    equality = "\n".join(
        f'    <connect name={quoteattr(lp.name)} site1={quoteattr(topo.site_names[lp.site_a])} '
        f'site2={quoteattr(topo.site_names[lp.site_b])}/>'
        for lp in topo.loops
    )
    tendons, guide_eqs = _guides(topo, guides, home_qpos)
    actuators = "\n".join(
        f'    <motor name={quoteattr(topo.joint_names[d - 6])} joint={quoteattr(topo.joint_names[d - 6])} '
        f'ctrlrange="{_f([-limit, limit])}" ctrllimited="true"/>'
        for d, limit in zip(topo.actuated_dofs, topo.torque_limits)
    )
    turn = "" if ground_quat is None else f' quat="{_f(ground_quat)}"'
    turn += "" if not ground_z else f' pos="0 0 {ground_z:.17g}"'
    boxes = "".join(f'    <geom name="ground_step_{i}" type="box" pos="{_f(c)}" size="{_f(hs)}" contype="1" conaffinity="1" '
                    f'condim="3" friction="{FRICTION} 0.005 0.0001" rgba="0.7 0.75 0.7 1"/>\n'
                    for i, (c, hs) in enumerate(steps))
    rough, asset = "", ""
    if hfield is not None:
        # MuJoCo rescales the elevation to [0, 1] and then by size[2]: the lowest point sits at pos z
        asset = (f'  <asset>\n    <hfield name="ground_rough" nrow="{hfield["nrow"]}" ncol="{hfield["ncol"]}" '
                 f'size="{_f(hfield["size"])}" elevation="{_f(np.ravel(hfield["elevation"]))}"/>\n  </asset>\n')
        rough = (f'    <geom name="ground_rough" type="hfield" hfield="ground_rough" pos="{_f(hfield["pos"])}" contype="1" '
                 f'conaffinity="1" condim="3" friction="{FRICTION} 0.005 0.0001" rgba="0.7 0.75 0.7 1"/>\n')
    key = ""
    if home_qpos is not None:
        key = f'  <keyframe>\n    <key name="home" qpos="{_f(home_qpos)}" qvel="{_f(np.zeros(topo.nv))}"/>\n  </keyframe>\n'
    return f"""<mujoco model={quoteattr(topo.name)}>
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <option timestep="{timestep:g}" integrator="implicitfast" gravity="0 0 -9.81" cone="pyramidal"/>
  <default>
    <geom contype="0" conaffinity="0"/>
  </default>
{asset}  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="ground" type="plane" size="0 0 0.05"{turn} contype="1" conaffinity="1" condim="3" friction="{FRICTION} 0.005 0.0001" rgba="0.8 0.85 0.8 1"/>
{boxes}{rough}{worldbody}
  </worldbody>
{tendons}  <equality>
{equality}{guide_eqs}
  </equality>
  <actuator>
{actuators}
  </actuator>
{key}</mujoco>
"""


def _guides(topo: Topology, guides, home_qpos) -> tuple[str, str]:
    """Fixed tendons Σ coef·q of the guides and the equalities holding them at the home pose's value."""
    if not guides:
        return "", ""
    if home_qpos is None:
        raise ValueError("guides need home_qpos: each is held at its value in the standing pose")
    qpos = np.asarray(home_qpos, dtype=float)
    if qpos.shape != (7 + len(topo.joint_names),):
        raise ValueError(f"home_qpos has shape {qpos.shape}, expected ({7 + len(topo.joint_names)},)")
    tendons, eqs = [], []
    for g in guides:
        unknown = [j for j, _ in g.joints if j not in topo.joint_names]
        if unknown:
            raise ValueError(f"guide {g.name}: unknown joint(s) {', '.join(unknown)}")
        # hinge j is body j + 1, whose qpos index is 7 + j (free joint first, one coordinate per hinge)
        length = sum(c * qpos[7 + topo.joint_names.index(j)] for j, c in g.joints)
        terms = "".join(f'<joint joint={quoteattr(j)} coef="{_f(c)}"/>' for j, c in g.joints)
        tendons.append(f"    <fixed name={quoteattr(g.name)}>{terms}</fixed>")
        # hinges carry no `ref` (qpos0 = 0): the tendon's reference length is 0 and polycoef[0] its held length
        eqs.append(f'\n    <tendon name={quoteattr(g.name)} tendon1={quoteattr(g.name)} polycoef="{_f([length, 0, 0, 0, 0])}"/>')
    return "  <tendon>\n" + "\n".join(tendons) + "\n  </tendon>\n", "".join(eqs)

