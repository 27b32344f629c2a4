"""Shared test utilities: random designs and states, MuJoCo reference quantities, central differences."""

from __future__ import annotations

import mujoco
import numpy as np

from legopt.cli import main
from legopt.designs import get_robot
from legopt.designs.dog_v3 import PRESETS
from legopt.errors import InfeasibleDesignError


def random_designs(robot, n: int, seed: int = 0):
    """`n` random feasible designs within bounds, around the robot's presets (±20 %)."""
    rng = np.random.default_rng(seed)
    lo, hi = robot.bounds()
    centres = [robot.vector(v) for v in robot.presets.values()] or [robot.defaults()]
    out = []
    while len(out) < n:
        c = centres[len(out) % len(centres)]
        p = np.clip(c * rng.uniform(0.8, 1.2, size=c.shape) + (c == 0) * rng.uniform(0, 0.02, size=c.shape), lo, hi)
        try:
            robot.initial_guess(p)
        except InfeasibleDesignError:
            continue
        out.append(p)
    return out


def random_state(topo, rng):
    q = np.concatenate([rng.normal(size=3), rng.normal(size=4), rng.uniform(-np.pi, np.pi, size=topo.nj)])
    q[3:7] /= np.linalg.norm(q[3:7])
    return q, rng.normal(size=topo.nv)


def mujoco_reference(model, data, topo, q, u):
    """M, h, foot positions, foot Jacobians and J̇u from MuJoCo's C engine."""
    data.qpos[:] = q
    data.qvel[:] = u
    mujoco.mj_forward(model, data)
    M = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, M)
    J, Jd, pos = [], [], []
    for s in topo.feet:
        sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, topo.site_names[s])
        jp, jdp = np.zeros((3, model.nv)), np.zeros((3, model.nv))
        mujoco.mj_jacSite(model, data, jp, None, sid)
        mujoco.mj_jacDot(model, data, jdp, None, data.site_xpos[sid], model.site_bodyid[sid])
        J.append(jp)
        Jd.append(jdp @ u)
        pos.append(data.site_xpos[sid].copy())
    return M, data.qfrc_bias.copy(), np.array(pos), np.array(J), np.array(Jd)


ROBOT_NAMES = ("dog-v2", "dog-v2-femur", "dog-v3")
V3 = get_robot("dog-v3")
V3_PRESETS = PRESETS


def central_difference(f, x, step):
    """Central differences of f at x (a scalar or 1-D array): f's shape plus, for an array x,
    one trailing axis over x's entries."""
    x = np.asarray(x, dtype=float)
    if x.ndim == 0:
        return (np.asarray(f(x + step)) - np.asarray(f(x - step))) / (2 * step)
    cols = []
    for e in np.eye(x.size):
        cols.append((np.asarray(f(x + step * e)) - np.asarray(f(x - step * e))) / (2 * step))
    return np.stack(cols, axis=-1)


def assert_one_line_error(main, argv, capsys, culprit: str) -> str:
    """`legopt argv` fails as the CLI contract says: exit code 2, one line on stderr naming `culprit`."""
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and culprit in err, err
    return err


def _files(root):
    return sorted(p.relative_to(root) for p in root.rglob("*"))


def refused(argv, tmp_path, capsys, names=None, started=False):
    """Run the command; assert exit 2, one line on stderr (naming `names`), nothing new under tmp_path.
    `started`: the work had begun, so its progress lines may precede the one line."""
    before = _files(tmp_path)
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2, (argv, err)
    lines = err.strip().splitlines()
    if started:
        lines = [line for line in lines if line.startswith("legopt ") or "Traceback" in line]
    assert len(lines) == 1 and "Traceback" not in err, (argv, err)
    for name in [names] if isinstance(names, str) else names or ():
        assert name in lines[0], (argv, lines[0])
    assert _files(tmp_path) == before, (argv, "left files behind")
    return lines[0]


def urdf_mass(path) -> float:
    """A URDF's <inertial> masses summed from its XML (not through MuJoCo): what a robot's mass must be."""
    import xml.etree.ElementTree as ET

    return sum(float(m.get("value")) for m in ET.parse(path).getroot().findall("link/inertial/mass"))
