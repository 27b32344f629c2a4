"""The centroidal MPC (issue 31, control/mpc.py): its rigid body from the design's mass matrix against
MuJoCo's bodies, its plan at rest (static equilibrium) and the sense of its corrections, exact design
gradients through it against central differences, Table I's problems compiled without it, and the
bound and pronk of tasks/dynamic.toml through the command line in our simulator and in MuJoCo."""

import json
from pathlib import Path

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from helpers import assert_one_line_error, central_difference
from legopt.cli import main
from legopt.control import mpc as mp
from legopt.control import planner as pl
from legopt.control.step import controller, initial_state as control_state
from legopt.designs import get_robot
from legopt.errors import ConfigError
from legopt.model import dynamics as dyn
from legopt.model import spatial as sp
from legopt.model.mjcf import to_mjcf
from legopt.optimize.objective import ObjectiveSpec, spec_objective
from legopt.sim import tasks as tk
from legopt.sim.initial_state import initial_state
from legopt.sim.problem import problem

DYNAMIC = Path(__file__).parent.parent / "tasks" / "dynamic.toml"


def _stance(name):
    robot = get_robot(name)
    p = jnp.asarray(robot.defaults())
    q0, u0 = initial_state(robot, p, jnp.asarray(robot.initial_guess(p)))
    return robot, p, q0, u0


@pytest.mark.parametrize("name", ["dog-v2", "dog-v3"])
def test_centroid_is_mujocos(name, rng):
    """Mass, CoM and inertia about the CoM read from M's base block equal the sums over MuJoCo's
    bodies (parallel-axis theorem on its xipos, ximat, body_inertia) at random poses."""
    robot = get_robot(name)
    topo, geom = robot.topology, robot.build(robot.defaults())
    model = mujoco.MjModel.from_xml_string(to_mjcf(topo, geom))
    data = mujoco.MjData(model)
    f = jax.jit(lambda q: mp.centroid(dyn.mass_matrix(topo, geom, q), sp.quat_to_rot(q[3:7])))
    for _ in range(3):
        q = np.concatenate([rng.normal(size=3), rng.normal(size=4), rng.uniform(-1, 1, size=topo.nj)])
        q[3:7] /= np.linalg.norm(q[3:7])
        data.qpos[:] = q
        mujoco.mj_forward(model, data)
        m = model.body_mass[1:].sum()
        c = (model.body_mass[1:, None] * data.xipos[1:]).sum(0) / m
        inertia = np.zeros((3, 3))
        for b in range(1, model.nbody):
            Rb, d = data.ximat[b].reshape(3, 3), data.xipos[b] - c
            inertia += Rb @ np.diag(model.body_inertia[b]) @ Rb.T + model.body_mass[b] * (d @ d * np.eye(3) - np.outer(d, d))
        R = data.xmat[1].reshape(3, 3)
        b = f(jnp.asarray(q))
        np.testing.assert_allclose(float(b.mass), m, rtol=1e-12)
        np.testing.assert_allclose(q[:3] + R @ np.asarray(b.com), c, atol=1e-12)
        np.testing.assert_allclose(R @ np.asarray(b.inertia) @ R.T, inertia, atol=1e-11)


def _plan(robot, p, q, u, q0, task="bound-0.4"):
    prob = problem(robot, tk.load(DYNAMIC))
    ref = jax.tree_util.tree_map(lambda a: a[prob.index(task)], prob.refs)
    topo, geom = robot.topology, robot.build(p)
    ctrl = controller(prob, geom, ref, q0[:3])
    feet0 = dyn.site_positions(topo, geom, q0)[jnp.array(topo.feet)]
    st = control_state(ctrl, feet0)
    D = dyn.dynamics(topo, geom, q, u)._replace(feet_pos=feet0)
    R = sp.quat_to_rot(q[3:7])
    _, tg = pl.plan(ctrl, st.planner, 0.0, u[:3], q[:3] + ctrl.hips @ R.T, feet0)
    return mp.solve(ctrl, D, q, u, 0.0, tg), feet0, mp.centroid(D.M, R)


def test_plan_at_rest_is_static_equilibrium():
    """At rest where the reference stands, the four feet carry the weight and no moment about the CoM
    (to the plan's regularization), inside their friction pyramids."""
    robot, p, q0, u0 = _stance("dog-v2")
    plan, feet, b = _plan(robot, p, q0, u0, q0)
    f = np.asarray(plan.forces)
    w = float(b.mass) * 9.81
    np.testing.assert_allclose(f.sum(0), [0.0, 0.0, w], atol=1e-3 * w)
    com = np.asarray(q0[:3]) + np.asarray(b.com)  # (level base)
    moment = np.cross(np.asarray(feet) - com, f).sum(0)
    assert np.abs(moment).max() < 0.5, moment  # N m, against the weight's 210 N at 0.3 m lever arms
    assert np.all(np.abs(f[:, :2]) <= 0.7 * f[:, 2:]) and np.all(plan.on == 1.0)


@pytest.mark.parametrize("where, value, check", [
    (1, 0.05, lambda f: f[:, 1].sum() < -1.0),  # the CoM 5 cm to the left: pushed right
    (0, 0.05, lambda f: f[:, 0].sum() < -1.0),  # ahead of the reference: held back
    (2, -0.02, lambda f: f[:, 2].sum() > 9.81 * 21.48 + 5.0),  # low: lifted
])
def test_plan_corrects_the_base(where, value, check):
    robot, p, q0, u0 = _stance("dog-v2")
    plan, _, _ = _plan(robot, p, q0.at[where].add(value), u0, q0)
    assert check(np.asarray(plan.forces)), np.asarray(plan.forces)


def test_plan_corrects_the_attitude():
    """Nose down (pitch +): the front feet push harder; rolled left side up: the right feet do."""
    robot, p, q0, u0 = _stance("dog-v2")
    rest, _, _ = _plan(robot, p, q0, u0, q0)
    s = np.sin(0.026)
    nose_down, _, _ = _plan(robot, p, q0.at[3:7].set(jnp.array([np.cos(0.026), 0.0, s, 0.0])), u0, q0)
    rolled, _, _ = _plan(robot, p, q0.at[3:7].set(jnp.array([np.cos(0.026), s, 0.0, 0.0])), u0, q0)
    dz = np.asarray(nose_down.forces - rest.forces)[:, 2]
    assert dz[:2].min() > 0.5 and dz[2:].max() < -0.5, dz  # FL, FR up; HL, HR down
    dz = np.asarray(rolled.forces - rest.forces)[:, 2]
    assert dz[[1, 3]].min() > 0.2 and dz[[0, 2]].max() < -0.2, dz  # FR, HR up; FL, HL down


def test_table_one_compiles_without_the_mpc():
    """Only a task that asks for it brings the MPC into the rollout (the heuristic planner's rollouts
    and Table II's results stay as they were: scripts/recheck_runs.py)."""
    assert problem(get_robot("dog-v2")).mpc is None
    assert problem(get_robot("dog-v2"), tk.load(DYNAMIC)).mpc == mp.MPCConfig()
    with pytest.raises(ConfigError, match="unknown planner 'mcp'"):
        tk.Task("b", None, 0.4, "bound", 1.0, planner="mcp")


def test_gradient_through_the_mpc_matches_central_differences():
    """Exact gradients (reverse and forward) of a bound's PZR w.r.t. Dog V2's lengths, through the
    MPC's plans and the WBC's tracking of them, equal central differences (a reduced horizon: 0.2 s
    of the bound after the settle, 21 re-plans)."""
    robot = get_robot("dog-v2")
    bound = next(t for t in tk.load(DYNAMIC) if t.name == "bound-0.4")
    spec = ObjectiveSpec(metric="pzr", tasks=(bound,), steps=84)
    p = robot.defaults()
    obj = spec_objective(robot, spec, p)
    x = p[:2]
    _, _, g_rev = obj.value_and_grad(np.asarray(p), "reverse")
    _, _, g_fwd = obj.value_and_grad(np.asarray(p), "forward")
    fd = central_difference(lambda z: obj.value(np.concatenate([z, p[2:]]))[0], x, 1e-6)
    np.testing.assert_allclose(g_fwd, g_rev, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(g_rev[:2], fd, rtol=1e-5, atol=1e-7 * np.abs(fd).max())
    assert np.all(np.abs(fd) > 0)


def test_bound_and_pronk_in_both_engines(capsys):
    """`legopt evaluate` and `legopt validate` on tasks/dynamic.toml as the README shows them: Dog V2
    bounds, pronks, flying trots and jumps (up, and 0.2 m forward) under the MPC in our simulator (the bound, the jump in MuJoCo too) without falling, the bound's
    pitch and stride speed tracked (the heuristic planner pitched it 8.4° in ours, missed its speed by
    0.28 m/s), the jump's apex within 10 % of its target."""
    assert main(["evaluate", "--robot", "dog-v2", "--tasks", str(DYNAMIC), "--json"]) == 0
    ev = json.loads(capsys.readouterr().out)["tasks"]
    for name in ("bound-0.2", "bound-0.4", "pronk-0.15", "pronk-0.3", "jump"):
        f = ev[name]["tracking"]
        assert f["finite"] and f["qp_failure"] is None, name
        assert f["height_error_max_m"] < 0.02, (name, f["height_error_max_m"])
    for name in ("bound-0.2", "bound-0.4", "pronk-0.15"):
        assert ev[name]["tracking"]["roll_pitch_max_deg"] < 3.0, name
    assert ev["bound-0.4"]["tracking"]["stride_speed_error_max_m_s"] < 0.055  # (0.050 measured: docs/results.md)
    jump = ev["jump"]["tracking"]
    assert abs(jump["jump_height_error"]) < 0.1 and jump["flight_time_s"] > 0.1  # apex within 10 % of 0.08 m
    jump = ev["jump-forward"]["tracking"]  # 0.2 m forward, 0.08 m up
    assert abs(jump["jump_height_error"]) < 0.1 and abs(jump["jump_distance_error"]) < 0.05
    assert jump["roll_pitch_max_deg"] < 3.0 and jump["stance_drift_max_m"] < 5e-3
    assert ev["pronk-0.3"]["tracking"]["roll_pitch_max_deg"] < 5.0  # a flight's swing pitches it: docs/results.md
    for name in ("flying-trot-0.8", "flying-trot-1.2"):  # two 25 ms flights a stride, their base ballistic
        f = ev[name]["tracking"]
        assert f["finite"] and f["qp_failure"] is None and f["roll_pitch_max_deg"] < 3.0, name
        assert f["height_error_max_m"] < 0.025 and f["stride_speed_error_max_m_s"] < 0.03, name
        assert f["flight_fraction"] == pytest.approx(f["flight_fraction_planned"], abs=0.01), name
    assert main(["validate", "--robot", "dog-v2", "--tasks", str(DYNAMIC), "--task", "bound-0.4", "--json"]) == 0
    v = json.loads(capsys.readouterr().out)["tasks"]["bound-0.4"]
    assert not v["fell"] and v["tracking"]["roll_pitch_max_deg"] < 5.0
    assert main(["validate", "--robot", "dog-v2", "--tasks", str(DYNAMIC), "--task", "jump", "--json"]) == 0
    v = json.loads(capsys.readouterr().out)["tasks"]["jump"]
    assert not v["fell"] and abs(v["tracking"]["jump_height_error"]) < 0.1


def test_gallop_through_the_command(tmp_path, capsys):
    """`legopt simulate` on tasks/gallop.toml: Dog V2's first gallop strides under the MPC (150 steps: the
    0.5 s settle, then 0.75 s of the ramp), the ground's measured forces putting the feet down in the
    gallop's order FR, FL, HR, HL and lifting all four in its flight. (Over the whole 4.2 s task its base
    climbs 55 mm above its reference, the knees at their torque limit, and in MuJoCo it counts as fallen:
    docs/results.md.)"""
    out = tmp_path / "gallop.npz"
    assert main(["simulate", "--robot", "dog-v2", "--tasks", str(DYNAMIC.parent / "gallop.toml"), "--task", "gallop-0.4",
                 "--steps", "150", "--save", str(out), "--json"]) == 0
    f = json.loads(capsys.readouterr().out)["tracking"]
    assert f["finite"] and f["qp_failure"] is None and f["height_error_max_m"] < 0.05 and f["roll_pitch_max_deg"] < 3.0
    d = np.load(out)
    down = d["grf"][..., 2] > 1e-6  # N: the ground holds the foot (a swing foot's force is round-off, 5e-13 N)
    assert np.array_equal(down, d["contact"] > 0.5)  # every planned footfall and lift-off, as the forces show
    late = down[int(0.5 / (d["t"][1] - d["t"][0])) + 1:]  # after the settle
    touch = np.argsort([int(np.argmax(np.diff(late[:, k].astype(int)) > 0)) for k in range(4)]).tolist()
    touch = touch[touch.index(1):] + touch[:touch.index(1)]  # (a cycle: from FR's touchdown)
    assert touch == [1, 0, 3, 2] and (late.sum(1) == 0).any()  # FR, FL, HR, HL; a flight


@pytest.mark.parametrize("body, culprit", [
    ('gait = "bound"\nspeed = 0.4\nplanner = "mcp"', "unknown planner 'mcp'"),
    ('gait = "jump"', "a jump needs jump_height > 0"),
    ('gait = "jump"\njump_height = 0.03', "not above the take-off"),
    ('gait = "trot"\njump_distance = 0.3', "jump_distance = 0.3 m is for a jump"),
    ('gait = "jump"\njump_height = 0.1\njump_distance = -0.2', "forward, at most 2 m"),
    ('gait = "jump"\njump_height = 0.1\njump_distance = 2.5', "forward, at most 2 m"),
])
def test_bad_dynamic_tasks_through_the_command(tmp_path, capsys, body, culprit):
    """A task file with a bad planner or jump: one line naming it, exit code 2, before any rollout."""
    f = tmp_path / "tasks.toml"
    f.write_text('[[task]]\nname = "t"\n' + body + "\n")
    assert_one_line_error(main, ["evaluate", "--robot", "dog-v2", "--tasks", str(f)], capsys, culprit)
