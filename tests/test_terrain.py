"""Sloping ground (issue 32, deliverable 1 for planes): the ground frame and its turned gravity
(sim/terrain.py) against MuJoCo's turned plane, the tasks of tasks/slopes.toml through the command
line in both engines, and exact gradients on a slope."""

import json
from pathlib import Path

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from helpers import assert_one_line_error, mujoco_reference, random_state
from legopt.cli import main
from legopt.control import planner as pl
from legopt.designs import get_robot
from legopt.errors import ConfigError
from legopt.export import export_design
from legopt.model import dynamics as dyn
from legopt.model import spatial as sp
from legopt.optimize.objective import FD_STEP
from legopt.sim import tasks as tk
from legopt.sim import terrain
from legopt.sim.evaluate import evaluate
from legopt.sim.problem import problem

SLOPES = Path(__file__).parent.parent / "tasks" / "slopes.toml"
ROBOTS = Path(__file__).parent.parent / "robots"


@pytest.mark.parametrize("slope, cross", [(10.0, 0.0), (-10.0, 0.0), (0.0, 10.0), (12.0, -7.0)])
def test_ground_frame(slope, cross, rng):
    """R_WG is a rotation whose x axis rises by `slope` and whose y axis rises by `cross_slope` (with no
    slope); its quaternion is the same turn; gravity keeps its size; to_ground undoes to_world."""
    R = terrain.rotation(slope, cross)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-15)
    assert np.linalg.det(R) == pytest.approx(1.0)
    np.testing.assert_allclose(np.asarray(sp.quat_to_rot(jnp.asarray(terrain.quaternion(slope, cross)))), R, atol=1e-15)
    assert np.degrees(np.arcsin(R[2, 0])) == pytest.approx(slope)
    if slope == 0.0:
        assert np.degrees(np.arcsin(R[2, 1])) == pytest.approx(cross)
    g = terrain.gravity(slope, cross)
    assert np.linalg.norm(g) == pytest.approx(dyn.GRAVITY) and g[2] < 0
    topo = get_robot("dog-v2").topology
    q, u = random_state(topo, rng)
    q2, u2 = terrain.to_ground(terrain.to_world(q, slope, cross), u, slope, cross)
    np.testing.assert_allclose(q2, q, atol=1e-14)
    np.testing.assert_array_equal(u2[3:], u[3:])  # the base's angular velocity is in its own frame
    np.testing.assert_array_equal(terrain.gravity(), [0.0, 0.0, -dyn.GRAVITY])


@pytest.mark.parametrize("slope, cross", [(10.0, 0.0), (-8.0, 12.0)])
def test_turned_gravity_is_mujocos_turned_world(slope, cross, rng):
    """Our dynamics in the ground frame under g_G equal MuJoCo's in the world of the exported, turned
    scene (the state mapped by to_ground): the feet, and the bias forces with the base's linear rows
    turned by R_WG (generalised forces of a world-frame velocity)."""
    robot = get_robot("dog-v3")
    p = robot.defaults()
    topo, geom = robot.topology, robot.build(p)
    m = mujoco.MjModel.from_xml_string(export_design(robot, p, tk.Task("t", None, 0.0, "stand", 1.0, slope=slope,
                                                                       cross_slope=cross)))
    d = mujoco.MjData(m)
    R = terrain.rotation(slope, cross)
    f = jax.jit(lambda q, u: dyn.dynamics(topo, geom, q, u, jnp.asarray(terrain.gravity(slope, cross))))
    for _ in range(3):
        q, u = random_state(topo, rng)
        qw, uw = terrain.to_world(q, slope, cross), u.copy()
        uw[:3] = R @ u[:3]
        M, h, pos, _, _ = mujoco_reference(m, d, topo, qw, uw)
        D = f(jnp.asarray(q), jnp.asarray(u))
        np.testing.assert_allclose(np.asarray(D.feet_pos), pos @ R, atol=1e-12)
        hG = np.asarray(D.h)
        np.testing.assert_allclose(np.concatenate([R @ hG[:3], hG[3:]]), h, atol=1e-9)
        np.testing.assert_allclose(np.asarray(D.M)[6:, 6:], M[6:, 6:], atol=1e-9)
    # and the scene's home pose stands on the turned plane: every foot sphere touches it
    mujoco.mj_resetDataKeyframe(m, d, 0)
    mujoco.mj_kinematics(m, d)
    feet = d.site_xpos[[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, topo.site_names[i]) for i in topo.feet]]
    np.testing.assert_allclose(feet @ R[:, 2], topo.foot_radius, atol=1e-9)


def test_too_steep_is_refused(tmp_path, capsys):
    with pytest.raises(ConfigError, match="task up: slope = 40° is steeper than ±30°"):
        tk.Task("up", None, 0.4, "trot", 1.0, slope=40.0)
    with pytest.raises(ConfigError, match="task both: slope 25° and cross_slope -25° make a plane 34.8° steep"):
        tk.Task("both", None, 0.4, "trot", 1.0, slope=25.0, cross_slope=-25.0)
    assert terrain.tilt(10.0, 10.0) == pytest.approx(14.106, abs=1e-3)
    f = tmp_path / "steep.toml"
    f.write_text('[[task]]\nname = "wall"\ngait = "trot"\ncross_slope = -31\n')
    assert_one_line_error(main, ["evaluate", "--robot", "dog-v2", "--tasks", str(f), "--steps", "5"], capsys,
                          "task wall: cross_slope = -31°")
    f.write_text('[[task]]\nname = "hill"\ngait = "trot"\nslope = "steep"\n')
    assert_one_line_error(main, ["evaluate", "--robot", "dog-v2", "--tasks", str(f), "--steps", "5"], capsys,
                          "task hill: slope = 'steep' is not a finite number")


def test_flat_reference_is_unturned():
    """On the flat the planner's lean is exactly zero and gravity exactly (0, 0, −g): Table I's
    runs stay bit for bit (its committed results recheck: scripts/recheck_runs.py)."""
    ref = tk.reference("nominal-trot")
    np.testing.assert_array_equal(np.asarray(ref.gravity), [0.0, 0.0, -dyn.GRAVITY])
    np.testing.assert_array_equal(np.asarray(pl.plumb(ref)), [0.0, 0.0])


def test_lean_reference_is_consistent():
    """On a slope the base reference leans uphill of the plumb offset over the settle, and its
    velocity and acceleration are still the derivatives of its position."""
    t = tk.load(SLOPES)[0]
    ref, cfg, base0 = tk.reference(t), pl.GaitConfig(), jnp.array([0.0, 0.0, 0.48])
    lean = 0.48 * np.tan(np.radians(10.0))
    np.testing.assert_allclose(np.asarray(pl.plumb(ref)), [-lean, 0.0], atol=1e-15)
    br = jax.jit(lambda s: pl.base_reference(s, ref, cfg, base0))
    np.testing.assert_allclose(np.asarray(br(cfg.settle_time).pos[:2]), [lean, 0.0], atol=1e-15)
    eps = 1e-6
    for s in (0.1, 0.3, 0.7):
        np.testing.assert_allclose((br(s + eps).pos - br(s - eps).pos) / (2 * eps), br(s).vel, atol=1e-7)
        np.testing.assert_allclose((br(s + eps).vel - br(s - eps).vel) / (2 * eps), br(s).acc, atol=1e-6)


def _tracked(f, height_tol=2.5e-3):
    assert f["finite"] and f["qp_failure"] is None, f
    assert f["height_error_max_m"] < height_tol and f["roll_pitch_max_deg"] < 1.0, f
    assert f["stance_drift_max_m"] < 1e-3, f


@pytest.fixture(scope="module")
def dog_v2_slopes():
    """Dog V2 on tasks/slopes.toml in our simulator, the whole horizon (one batch: Table I's compiled
    rollout)."""
    robot = get_robot("dog-v2")
    res = evaluate(problem(robot, SLOPES), robot.defaults())
    res.pop("trajectories")
    return res


def test_dog_v2_on_slopes_in_our_simulator(dog_v2_slopes):
    """Dog V2 trots 10° up, down and across a slope and stands on a compound one: height within
    2.5 mm, level to the plane within 1°, every trot at its speed; uphill it works harder than downhill
    (PZR, positive power, against gravity)."""
    res = dog_v2_slopes
    for name, r in res["tasks"].items():
        _tracked(r["tracking"])
        if name != "slope-stand":
            f = r["tracking"]
            assert f["stride_speed_error_max_m_s"] <= f["stride_speed_tolerance_m_s"], (name, f)
    assert res["tasks"]["uphill-trot"]["metrics"]["pzr"] > 1.3 * res["tasks"]["downhill-trot"]["metrics"]["pzr"]
    # the positive work up a slope pays at least for the lift (from rest): CoT ≥ sin θ
    assert res["tasks"]["uphill-trot"]["metrics"]["cost_of_transport"] >= np.sin(np.radians(10.0))


def test_slopes_through_the_command_line_in_both_engines(dog_v2_slopes, tmp_path, capsys):
    """`legopt export`, `simulate` and `validate --task all` on tasks/slopes.toml: the scene's plane
    turned as the task says; in MuJoCo the whole horizon, every task without a fall, its metrics within
    20 % of our simulator's."""
    xml = tmp_path / "uphill.xml"
    assert main(["export", "--robot", "dog-v2", "--tasks", str(SLOPES), "--task", "uphill-trot", "--out", str(xml),
                 "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["slope_deg"] == 10.0
    m = mujoco.MjModel.from_xml_path(str(xml))
    np.testing.assert_allclose(m.geom_quat[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "ground")],
                               terrain.quaternion(10.0), atol=1e-15)
    assert main(["simulate", "--robot", "dog-v2", "--tasks", str(SLOPES), "--task", "cross-slope-trot", "--steps",
                 "120", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["task"] == "cross-slope-trot" and d["tracking"]["finite"]
    assert main(["validate", "--robot", "dog-v2", "--tasks", str(SLOPES), "--task", "all", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert list(d["tasks"]) == [t.name for t in tk.load(SLOPES)]
    ours = dog_v2_slopes["tasks"]
    for name, r in d["tasks"].items():
        assert not r["fell"] and r["simulated"] == pytest.approx(508 * tk.H), (name, r["cause"])
        assert r["tracking"]["height_error_max_m"] < 3e-3 and r["tracking"]["roll_pitch_max_deg"] < 1.0, name
        assert r["metrics"]["smav"] == pytest.approx(ours[name]["metrics"]["smav"], rel=0.2), name
    assert d["tasks"]["uphill-trot"]["metrics"]["cost_of_transport"] >= np.sin(np.radians(10.0))


@pytest.mark.slow
@pytest.mark.parametrize("robot", ["go2", "solo12"])
def test_zoo_on_slopes_in_both_engines(robot, capsys):
    """Go2 and Solo-12 on the same slopes, the whole horizon, in both engines (docs/results.md)."""
    path = str(ROBOTS / f"{robot}.toml")
    assert main(["evaluate", "--robot", path, "--tasks", str(SLOPES), "--json"]) == 0
    for r in json.loads(capsys.readouterr().out)["tasks"].values():
        _tracked(r["tracking"], 1e-3)
    assert main(["validate", "--robot", path, "--tasks", str(SLOPES), "--task", "all", "--json"]) == 0
    for r in json.loads(capsys.readouterr().out)["tasks"].values():
        assert not r["fell"] and r["tracking"]["height_error_max_m"] < 2e-3


def test_gradient_on_a_slope_is_exact():
    """d(SMAV, PQ, PZR)/dp on the four slope tasks (Dog V3 at paper:V3-SMAV, the reduced horizon of
    tests/test_gradients.py) equals central differences: gravity's turn and the lean are constants, the
    plumb footholds smooth in the state. (The reduced horizon's 0.1 s settle makes the lean a hard
    shove, and the FD of FD_STEP misses d PQ / d a1 by its truncation error, 8e-4 relative; a quarter
    of the step meets AD to 4e-5, as the FD limit must.)"""
    from test_gradients import SHORT, check_against_fd, setup

    spec = type(SHORT)(steps=SHORT.steps, gait=SHORT.gait, tasks=tk.load(SLOPES))
    robot, p, f = setup("dog-v3", "paper:V3-SMAV", spec)
    J = np.asarray(jax.jit(jax.jacfwd(f))(jnp.asarray(p)))
    check_against_fd(J, jax.jit(f), p, FD_STEP / 4)


def test_optimize_on_a_slope(tmp_path, capsys):
    """`legopt optimize --tasks FILE` on a slope task: the femur run goes downhill in L and its run
    folder records the slope (100 steps: tests/test_optimize.py's compiled objective)."""
    f = tmp_path / "uphill.toml"
    f.write_text('[[task]]\nname = "uphill-trot"\ngait = "trot"\nspeed = 0.4\nslope = 10.0\n')
    out = tmp_path / "run"
    assert main(["optimize", "--robot", "dog-v2-femur", "--metric", "smav", "--tasks", str(f), "--steps", "100",
                 "--max-iter", "2", "--out", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["final"]["L"] < d["initial"]["L"]
    spec = json.loads((out / "config.json").read_text())["spec"]
    assert spec["tasks"][0]["slope"] == 10.0
