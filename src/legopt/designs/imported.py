"""A robot's kinematic tree read from an MJCF or URDF model through MuJoCo's compiler, in
legopt's conventions (docs/design.md: MuJoCo's compiler is the one loader of both formats).

Before compiling, mesh geoms and mesh assets are dropped (dynamics needs the inertials only;
a missing mesh file is then no error, only a warning), static bodies are kept apart
(`fusestatic` off: a URDF's fixed foot links stay named bodies), and a root body without a
joint — every URDF's — gets a free joint. The compiled model is then read at q = 0:

* every body with one hinge becomes a legopt body whose origin is the hinge's anchor and whose
  frame is aligned with the base's at q = 0 (legopt frames carry no constant rotation: the
  joint axes, placements, centres of mass and inertias are re-expressed accordingly, which
  absorbs MuJoCo's body orientations, joint offsets and `ref`s while keeping q = MuJoCo's qpos);
* a body without a joint is welded to its nearest hinged ancestor: its mass joins that body's
  (parallel-axis theorem), and its origin becomes a site of that name (a URDF's foot link);
* site-based and body-based `connect` equalities become loops (two sites that must coincide),
  joint-tendon equalities become guides, a keyframe "home" the stance guess;
* a hinge driven by an actuator is actuated, with its torque bound from the actuator's (or the
  joint's) force range; a model with no actuator at all (a URDF) actuates every hinge, bounded by
  the joints' effort limits.
Anything else (ball or slide joints, a body with two joints, two robots) is refused by name.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from ..errors import DesignError
from ..model.tree import Guide, combine


class ModelWarning(UserWarning):
    """Something of the model file that legopt leaves out (e.g. mesh files it cannot find)."""


@dataclass(frozen=True)
class Attached:
    """A welded MuJoCo body's inertial, part of its owner's (it moves with its origin site)."""

    owner: int
    mass: float
    com: np.ndarray  # in the owner's frame
    inertia: np.ndarray
    site: int  # the site at its origin


@dataclass(frozen=True)
class ModelTree:
    """The model at q = 0 in legopt's conventions, NumPy arrays; body 0 is the base."""

    name: str
    body_names: tuple[str, ...]
    joint_names: tuple[str, ...]  # the hinge of each body 1..nb-1
    parents: tuple[int, ...]
    axes: tuple[tuple[float, float, float], ...]  # per body (body 0: zeros)
    actuated: tuple[bool, ...]  # per body
    torque_limits: dict  # joint name → |τ| bound (None: the model gives none)
    ranges: tuple[tuple[float, float], ...]  # per hinge, rad (±inf where the model sets no limit)
    placement: np.ndarray  # (nb, 3) joint origin in the parent's (aligned) frame
    mass: np.ndarray  # (nb,) each body's, with the inertials welded to it
    com: np.ndarray  # (nb, 3)
    inertia: np.ndarray  # (nb, 3, 3) about the com
    own: tuple  # (mass (nb,), com (nb, 3), inertia (nb, 3, 3)) of each body's own MuJoCo body
    attached: tuple[Attached, ...]  # the welded inertials
    rotation: dict  # MuJoCo body name → its frame's rotation at q = 0 (world ← body), for writing the model back
    links: tuple  # per MuJoCo body of the robot: (name, parent's name, legopt body or None, its origin site or None)
    path: Path  # the model file
    site_names: tuple[str, ...]
    site_bodies: tuple[int, ...]
    site_pos: np.ndarray  # (ns, 3) in the body's frame
    spheres: tuple  # every sphere geom of the robot: (body, centre in its frame, radius, the site at its MuJoCo
                    # body's origin or None): a foot's, centred on its site or off it (ANYmal's)
    loops: tuple[tuple[str, int, int], ...]  # (name, site_a, site_b)
    guides: tuple[Guide, ...]
    base_size: tuple[float, float, float]
    home: np.ndarray | None  # hinge angles of the keyframe "home", if any

    def body(self, name: str) -> int:
        return self.body_names.index(name)


def _snap(v, tol=1e-9):
    """Round near-zero and near-±1 components (axes read back through rotations)."""
    v = np.where(np.abs(v) < tol, 0.0, v)
    return np.where(np.abs(np.abs(v) - 1.0) < tol, np.sign(v), v)


def _missing_meshes(path: Path, spec) -> list[str]:
    """Mesh files the model names that are not on disk (a URDF's package:// paths are looked up in
    the folders above it, where the package lives)."""
    if path.suffix.lower() == ".urdf":
        import xml.etree.ElementTree as ET

        names = [e.get("filename", "") for e in ET.parse(path).getroot().iter("mesh")]
    else:
        names = [str(Path(spec.meshdir) / m.file) for m in spec.meshes if m.file]
    missing = []
    for name in filter(None, names):
        if name.startswith("package://"):
            package, _, rest = name[len("package://"):].partition("/")
            found = any((a / rest).exists() for a in path.resolve().parents if a.name == package)
        else:
            f = Path(name)
            found = (f if f.is_absolute() else path.parent / f).exists()
        if not found:
            missing.append(Path(name).name)
    return missing


def _spec(path: Path, balance_inertia: bool = False, inertia_from_geoms: bool = False) -> mujoco.MjSpec:
    try:
        spec = mujoco.MjSpec.from_file(str(path))
    except Exception as e:  # MuJoCo's parser: one line naming the file and what it says
        raise DesignError(f"model {path} does not load: {_reason(e)}") from None
    spec.compiler.fusestatic = False
    # Physics as the file gives it: MuJoCo's URDF default takes a link's mass from its collision geoms
    # when it has no <inertial> (ANYmal's base came out 81.5 kg for the file's 52.1 kg); here such a
    # link is massless, unless the robot file says inertia_from_geoms = true.
    if path.suffix.lower() == ".urdf" and not inertia_from_geoms:
        spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.compiler.balanceinertia = balance_inertia
    _positive_inertias(path, spec, balance_inertia)
    missing = _missing_meshes(path, spec)
    for mesh in list(spec.meshes):
        spec.delete(mesh)
    for geom in list(spec.geoms):
        if geom.type in (mujoco.mjtGeom.mjGEOM_MESH, mujoco.mjtGeom.mjGEOM_SDF, mujoco.mjtGeom.mjGEOM_HFIELD):
            spec.delete(geom)
    for hfield in list(spec.hfields):
        spec.delete(hfield)
    if missing:
        warnings.warn(f"{path.name}: {len(missing)} mesh file(s) not found ({', '.join(sorted(set(missing))[:3])}"
                      f"{', …' if len(set(missing)) > 3 else ''}): dynamics uses the inertials only, and the exported "
                      f"MJCF draws primitive shapes", ModelWarning, stacklevel=3)
    roots = [b for b in spec.worldbody.bodies]
    if len(roots) != 1:
        raise DesignError(f"model {path}: {len(roots)} bodies hang from the world ({', '.join(b.name for b in roots)}); "
                          f"legopt needs one robot, its base the only root")
    if not roots[0].joints:
        roots[0].add_freejoint()  # a URDF has no floating base
    return spec


def _positive_inertias(path: Path, spec, balance: bool):
    """A link's inertia matrix must be positive definite. Files ship placeholders that are not (Go1's,
    B1's, HyQ's root link: every entry 1e-6, products included, a rank-1 matrix): refused, naming every
    such link, unless balance_inertia = true, which keeps the diagonal (drops the products of inertia;
    the mass stays the file's) and tells so."""
    bad = []
    for b in spec.bodies:
        full = np.asarray(b.fullinertia, dtype=float)
        if not b.explicitinertial or not np.all(np.isfinite(full)):
            continue
        xx, yy, zz, xy, xz, yz = full
        if np.linalg.eigvalsh(np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]))[0] > 0:
            continue
        bad.append(b.name)
        if balance:
            b.fullinertia = [xx, yy, zz, 0.0, 0.0, 0.0]
    if not bad:
        return
    which = ", ".join(bad[:4]) + (f" and {len(bad) - 4} more" if len(bad) > 4 else "")
    if not balance:
        raise DesignError(f"model {path} does not compile: the inertia of link(s) {which} is not positive definite "
                          f"(MuJoCo: 'inertia must have positive eigenvalues'); set balance_inertia = true in the robot "
                          f"file to keep their diagonal (it changes the file's inertia, not its mass)")
    warnings.warn(f"{path.name}: balance_inertia: the products of inertia of {which} dropped (not positive definite)",
                  ModelWarning, stacklevel=4)


def _reason(e: Exception) -> str:
    """MuJoCo's whole message on one line (its last line alone names an element, not the cause)."""
    return "; ".join(line.strip() for line in str(e).strip().splitlines() if line.strip())


def file_mass(path) -> float | None:
    """The sum of a URDF's <inertial> masses, read from its XML (None for an MJCF, whose bodies may take
    their masses from their geoms by MuJoCo's rule)."""
    import xml.etree.ElementTree as ET

    path = Path(path)
    if path.suffix.lower() != ".urdf":
        return None
    return float(sum(float(m.get("value")) for m in ET.parse(path).getroot().findall("link/inertial/mass")))


def read_model(path, balance_inertia: bool = False, inertia_from_geoms: bool = False) -> ModelTree:
    """The ModelTree of an MJCF (.xml) or URDF (.urdf) file: its inertials as the file gives them (see
    _spec); balance_inertia lets MuJoCo raise an inertia that breaks the triangle inequality."""
    path = Path(path)
    if not path.is_file():
        raise DesignError(f"model file {path} not found")
    spec = _spec(path, balance_inertia, inertia_from_geoms)
    try:
        m = spec.compile()
    except Exception as e:
        why = _reason(e)
        fix = ("; set balance_inertia = true in the robot file to let MuJoCo balance it (it changes the file's "
               "inertia)") if "balanceinertia" in why and not balance_inertia else ""
        raise DesignError(f"model {path} does not compile: {why}{fix}") from None
    d = mujoco.MjData(m)
    root = next(b for b in range(1, m.nbody) if m.body_parentid[b] == 0)
    free = [j for j in range(m.njnt) if m.jnt_bodyid[j] == root]
    if len(free) != 1 or m.jnt_type[free[0]] != mujoco.mjtJoint.mjJNT_FREE:
        raise DesignError(f"model {path}: the root body {m.body(root).name} must have a free joint (or none) only")
    d.qpos[:] = 0.0
    d.qpos[m.jnt_qposadr[free[0]] + 3] = 1.0  # the base at the origin, level
    mujoco.mj_kinematics(m, d)

    owner, bodies, joints, parents, axes, origin = {root: 0}, [root], [], [-1], [(0.0, 0.0, 0.0)], [d.xpos[root].copy()]
    ranges = []
    for b in range(root + 1, m.nbody):
        par = m.body_parentid[b]
        if par not in owner:
            raise DesignError(f"model {path}: body {m.body(b).name} is not part of the robot under {m.body(root).name}")
        jnts = list(range(m.body_jntadr[b], m.body_jntadr[b] + m.body_jntnum[b]))
        if not jnts:
            owner[b] = owner[par]  # welded to its nearest hinged ancestor
            continue
        if len(jnts) > 1 or m.jnt_type[jnts[0]] != mujoco.mjtJoint.mjJNT_HINGE:
            kinds = ", ".join(mujoco.mjtJoint(m.jnt_type[j]).name[6:].lower() for j in jnts)
            raise DesignError(f"model {path}: body {m.body(b).name} has joint(s) {kinds}; legopt needs one hinge "
                              f"per moving body")
        j = jnts[0]
        owner[b] = len(bodies)
        bodies.append(b)
        joints.append(m.joint(j).name or f"{m.body(b).name}_joint")
        ranges.append(tuple(float(v) for v in m.jnt_range[j]) if m.jnt_limited[j] else (-np.inf, np.inf))
        parents.append(owner[par])
        axes.append(tuple(float(a) for a in _snap(d.xaxis[j])))
        origin.append(d.xanchor[j].copy())
    origin = np.array(origin)
    nb = len(bodies)
    placement = np.array([origin[i] - origin[parents[i]] if i else np.zeros(3) for i in range(nb)])

    # inertials: every MuJoCo body's, world-aligned, joined into its owner
    def inertial(b):
        R = d.ximat[b].reshape(3, 3)
        return float(m.body_mass[b]), d.xipos[b] - origin[owner[b]], R @ np.diag(m.body_inertia[b]) @ R.T

    own = [inertial(b) for b in bodies]
    welded = [b for b in range(root + 1, m.nbody) if m.body_jntnum[b] == 0 and m.body_mass[b] > 0]
    mass, com, inertia = np.zeros(nb), np.zeros((nb, 3)), np.zeros((nb, 3, 3))
    for i in range(nb):
        ps = [own[i]] * (own[i][0] > 0) + [inertial(b) for b in welded if owner[b] == i]
        if not ps:
            raise DesignError(f"model {path}: body {m.body(bodies[i]).name} has no mass (MuJoCo needs one on every "
                              f"moving body; give it an inertial" + ("" if inertia_from_geoms else
                              ", or set inertia_from_geoms = true in the robot file to take it from its geoms") + ")")
        mi, ci, Ii = combine(*ps)
        mass[i], com[i], inertia[i] = float(mi), np.asarray(ci), np.asarray(Ii)

    # sites: the model's own, and one at each welded body's origin (a URDF's foot link)
    site_names, site_bodies, site_pos = [], [], []
    for s in range(m.nsite):
        site_names.append(m.site(s).name or f"site{s}")
        site_bodies.append(owner[m.site_bodyid[s]])
        site_pos.append(d.site_xpos[s] - origin[owner[m.site_bodyid[s]]])
    origin_site = {}
    for b in range(root + 1, m.nbody):
        if m.body_jntnum[b] == 0:
            if m.body(b).name not in site_names:
                site_names.append(m.body(b).name)
                site_bodies.append(owner[b])
                site_pos.append(d.xpos[b] - origin[owner[b]])
            origin_site[b] = site_names.index(m.body(b).name)
    site_pos = np.array(site_pos).reshape(-1, 3)
    attached = tuple(Attached(owner[b], *inertial(b), origin_site[b]) for b in welded)
    hinged = {b: i for i, b in enumerate(bodies)}
    links = tuple((m.body(b).name, m.body(m.body_parentid[b]).name, hinged.get(b), origin_site.get(b))
                  for b in range(root, m.nbody))

    def site_at(body_mj, point_w, name):
        """A site on the owner of MuJoCo body `body_mj` at the world point (for body-based connects)."""
        site_names.append(name)
        site_bodies.append(owner[body_mj])
        return len(site_names) - 1, point_w - origin[owner[body_mj]]

    loops, extra = [], []
    for e in range(m.neq):
        if m.eq_type[e] != mujoco.mjtEq.mjEQ_CONNECT:
            continue
        name = m.equality(e).name or f"loop{e}"
        o1, o2 = int(m.eq_obj1id[e]), int(m.eq_obj2id[e])
        if m.eq_objtype[e] == mujoco.mjtObj.mjOBJ_SITE:
            loops.append((name, o1, o2))
            continue
        anchors = []
        for k, b in enumerate((o1, o2)):
            a = m.eq_data[e, 3 * k:3 * k + 3]
            i, pos = site_at(b, d.xpos[b] + d.xmat[b].reshape(3, 3) @ a, f"{name}_{'ab'[k]}")
            extra.append(pos)
            anchors.append(i)
        loops.append((name, *anchors))
    if extra:
        site_pos = np.concatenate([site_pos, np.array(extra)])

    guides = []
    for e in range(m.neq):
        if m.eq_type[e] == mujoco.mjtEq.mjEQ_TENDON and m.eq_obj2id[e] < 0:
            t = int(m.eq_obj1id[e])
            adr, num = m.tendon_adr[t], m.tendon_num[t]
            if all(m.wrap_type[k] == mujoco.mjtWrap.mjWRAP_JOINT for k in range(adr, adr + num)):
                guides.append(Guide(m.tendon(t).name or f"guide{t}",
                                    tuple((m.joint(int(m.wrap_objid[k])).name, float(m.wrap_prm[k]))
                                          for k in range(adr, adr + num))))

    # actuation and torque bounds
    driven = {}
    for a in range(m.nu):
        if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT:
            j = int(m.actuator_trnid[a, 0])
            gear = abs(float(m.actuator_gear[a, 0]))
            bound = None
            if m.actuator_forcelimited[a]:
                bound = float(np.max(np.abs(m.actuator_forcerange[a])))
            elif m.actuator_ctrllimited[a]:
                bound = gear * float(np.max(np.abs(m.actuator_ctrlrange[a])))
            driven[m.joint(j).name] = bound
    hinge_of = {m.joint(j).name: j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE}
    limits = {}
    for name in joints:
        if m.nu and name not in driven:
            continue
        j = hinge_of[name]
        bound = driven.get(name)
        if bound is None and m.jnt_actfrclimited[j]:
            bound = float(np.max(np.abs(m.jnt_actfrcrange[j])))
        limits[name] = bound
    actuated = (False, *(name in limits for name in joints))

    spheres = []
    for g in range(m.ngeom):
        if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_SPHERE and owner.get(m.geom_bodyid[g]) is not None:
            at = d.geom_xpos[g] - origin[owner[m.geom_bodyid[g]]]
            spheres.append((owner[m.geom_bodyid[g]], at, float(m.geom_size[g, 0]), origin_site.get(m.geom_bodyid[g])))
    boxes = [g for g in range(m.ngeom) if m.geom_bodyid[g] == root and m.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX]
    if boxes:
        base_size = tuple(float(2 * v) for v in m.geom_size[boxes[0]])
    else:  # the box of the base's mass and principal inertia
        ev = np.linalg.eigvalsh(inertia[0])
        base_size = tuple(float(np.sqrt(max(6.0 * (ev.sum() - 2 * e) / mass[0], 1e-6))) for e in ev)
    key = next((k for k in range(m.nkey) if m.key(k).name == "home"), None)
    home = None if key is None else np.asarray(m.key_qpos[key][7:]).copy()
    if home is not None and len(home) != nb - 1:
        home = None
    return ModelTree(
        name=m.body(root).name if not spec.modelname else spec.modelname,
        body_names=tuple(m.body(b).name for b in bodies), joint_names=tuple(joints), parents=tuple(parents),
        axes=tuple(axes), actuated=actuated, torque_limits=limits, ranges=tuple(ranges), placement=placement,
        mass=mass, com=com, inertia=inertia,
        own=(np.array([o[0] for o in own]), np.array([o[1] for o in own]), np.array([o[2] for o in own])),
        attached=attached, rotation={m.body(b).name: d.xmat[b].reshape(3, 3).copy() for b in range(root, m.nbody)},
        links=links, path=path,
        site_names=tuple(site_names), site_bodies=tuple(site_bodies),
        site_pos=site_pos, spheres=tuple(spheres), loops=tuple(loops), guides=tuple(guides), base_size=base_size,
        home=home,
    )
