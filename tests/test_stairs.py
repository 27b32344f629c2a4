"""Stairs (issue 32, deliverable 1 for steps): the treads the planner sees against MuJoCo's boxes, the
refusals, tasks/stairs.toml through the command line in both engines, and exact gradients over risers."""

import json
from pathlib import Path

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from helpers import assert_one_line_error
from legopt.cli import main
from legopt.control import planner as pl
from legopt.designs import get_robot
from legopt.errors import ConfigError
from legopt.export import export_design
from legopt.sim import tasks as tk
from legopt.optimize.objective import FD_STEP
from legopt.sim import terrain
from legopt.sim.evaluate import evaluate
from legopt.sim.problem import problem

STAIRS = Path(__file__).parent.parent / "tasks" / "stairs.toml"
ROBOTS = Path(__file__).parent.parent / "robots"


def _stairs(rise, count=3, run=0.3, at=0.4, name="s"):
    return tk.Task(name, None, 0.3, "trot", 1.0, stairs_rise=rise, stairs_run=run, stairs_count=count, stairs_at=at)


def test_treads_and_their_smoothing():
    """ground_height is the staircase (flat before the first riser, the landing beyond the last);
    on_tread keeps a foothold a quarter run from every edge; the base's smoothed stairs meet the
    treads at their centres, are C² with the derivatives they return, and are exactly 0 on the flat."""
    s = jnp.asarray(terrain.stairs(_stairs(0.05)))
    x = jnp.array([0.0, 0.399, 0.401, 0.69, 0.71, 0.99, 1.01, 3.0])
    np.testing.assert_allclose(np.asarray(pl.ground_height(x, s)), [0, 0, 0.05, 0.05, 0.1, 0.1, 0.15, 0.15], atol=1e-15)
    np.testing.assert_array_equal(np.asarray(pl.tread_of(x, s)), [-1, -1, 0, 0, 1, 1, 2, 2])
    on = np.asarray(pl.on_tread(jnp.array([0.39, 0.41, 0.69, 5.0, -2.0]), jnp.array([0.0, 0.0, 0.0, 2.0, -1.0]), s))
    np.testing.assert_allclose(on, [0.475, 0.475, 0.625, 5.0, -2.0], atol=1e-15)
    centres = 0.4 + 0.3 * (np.arange(3) + 0.5)
    np.testing.assert_allclose(np.asarray(pl.smooth_stairs(jnp.asarray(centres), s)[0]), [0.05, 0.1, 0.15], atol=1e-15)
    f = jax.jit(lambda x: pl.smooth_stairs(x, s))
    eps = 1e-6
    for xi in np.linspace(0.2, 1.4, 25):
        h, dh, ddh = f(xi)
        assert (f(xi + eps)[0] - f(xi - eps)[0]) / (2 * eps) == pytest.approx(float(dh), abs=1e-7)
        assert (f(xi + eps)[1] - f(xi - eps)[1]) / (2 * eps) == pytest.approx(float(ddh), abs=1e-4)  # C², not C³, at a segment end
    flat = jnp.asarray(terrain.stairs(tk.task("nominal-trot")))
    assert all(float(jnp.abs(v).max()) == 0.0 for v in pl.smooth_stairs(x, flat))
    assert float(jnp.abs(pl.ground_height(x, flat)).max()) == 0.0


@pytest.mark.parametrize("rise", [0.05, -0.05])
def test_base_reference_over_stairs_is_consistent(rise):
    """Over stairs the base reference rises (falls) by the mean of the treads under Dog V2's hips and
    pitches nose up (down) by the slope between them; its velocities and accelerations, linear and
    angular, are still the derivatives of its position and pitch."""
    robot = get_robot("dog-v2")
    ref, cfg, base0 = tk.reference(_stairs(rise), robot), tk.gait_for(robot), jnp.array([0.0, 0.0, 0.48])
    assert float(ref.stairs[4]) == pytest.approx(0.3)
    br = jax.jit(lambda t: pl.base_reference(t, ref, cfg, base0))
    eps = 1e-6
    for t in np.linspace(1.0, 4.0, 13):
        b = br(t)
        np.testing.assert_allclose((br(t + eps).pos - br(t - eps).pos) / (2 * eps), b.vel, atol=1e-7)
        np.testing.assert_allclose((br(t + eps).vel - br(t - eps).vel) / (2 * eps), b.acc, atol=1e-5)
        np.testing.assert_allclose((br(t + eps).rpy - br(t - eps).rpy) / (2 * eps), b.omega, atol=1e-7)
        np.testing.assert_allclose((br(t + eps).omega - br(t - eps).omega) / (2 * eps), b.domega, atol=1e-5)
    x = float(br(4.0).pos[0])
    hf, hh = (float(pl.smooth_stairs(x + d, ref.stairs)[0]) for d in (0.3, -0.3))
    assert float(br(4.0).pos[2]) - 0.48 == pytest.approx(0.5 * (hf + hh), abs=1e-12)
    assert float(br(4.0).rpy[1]) == pytest.approx(-np.arctan((hf - hh) / 0.6), abs=1e-12)
    assert np.sign(float(br(3.0).rpy[1])) == -np.sign(rise)  # nose up the stairs, down them


@pytest.mark.parametrize("rise", [0.05, -0.05])
def test_mujoco_boxes_are_the_treads(rise):
    """The exported scene's ground, cast down onto at every x, is the planner's staircase (0 at the
    start), up and down."""
    t = _stairs(rise)
    robot = get_robot("dog-v2")
    m = mujoco.MjModel.from_xml_string(export_design(robot, robot.defaults(), t))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    s = jnp.asarray(terrain.stairs(t))
    for x in np.linspace(-1.0, 3.0, 81):
        if np.min(np.abs(x - (0.4 + 0.3 * np.arange(3)))) < 1e-6:
            continue  # right on a riser
        geomid = np.zeros(1, np.int32)
        dist = mujoco.mj_ray(m, d, np.array([x, 1.5, 1.0]), np.array([0.0, 0.0, -1.0]), None, 1, -1, geomid)
        assert mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, geomid[0]).startswith("ground")  # beside the robot
        assert 1.0 - dist == pytest.approx(float(pl.ground_height(x, s)), abs=1e-12), x


def test_bad_stairs_are_refused(tmp_path, capsys):
    with pytest.raises(ConfigError, match="task s: stairs_rise = 0.6 m is higher than ±0.5 m"):
        _stairs(0.6)
    with pytest.raises(ConfigError, match=r"task s: stairs_count = 0 must be a whole number in 1…50"):
        _stairs(0.05, count=0)
    with pytest.raises(ConfigError, match="task s: stairs run along the heading on flat ground"):
        tk.Task("s", None, 0.3, "trot", 1.0, slope=5.0, stairs_rise=0.05)
    with pytest.raises(ConfigError, match="task s: stairs_run = 0.01 m must be ≥ 0.05 m"):
        _stairs(0.05, run=0.01)
    # the first riser under Dog V2's front feet (x = 0.3 m): refused when the robot meets the task
    with pytest.raises(ConfigError, match="task s: stairs_at = 0.3 m puts the first riser under or behind dog-v2's"):
        problem(get_robot("dog-v2"), (_stairs(0.05, at=0.3),))
    f = tmp_path / "bad.toml"
    f.write_text('[[task]]\nname = "climb"\ngait = "trot"\nstairs_rise = 0.05\nstairs_count = 2.5\n')
    assert_one_line_error(main, ["evaluate", "--robot", "dog-v2", "--tasks", str(f), "--steps", "5"], capsys,
                          "task climb: stairs_count = 2.5 must be a whole number")
    f.write_text('[[task]]\nname = "climb"\ngait = "trot"\nstairs_rise = 0.05\nstairs_at = 0.2\n')
    assert_one_line_error(main, ["validate", "--robot", "dog-v2", "--tasks", str(f), "--steps", "5"], capsys,
                          "task climb: stairs_at = 0.2 m puts the first riser under or behind dog-v2's front feet")


def _on_treads(feet, contact, stairs, tol):
    """Every stance foot on the tread under it, within tol; the feet that stood on a tread (not the start's ground)."""
    clearance = np.abs(feet[..., 2] - feet[:1, :, 2] - np.asarray(pl.ground_height(jnp.asarray(feet[..., 0]), stairs)))
    stance = contact > 0.5
    assert clearance[stance].max() < tol, clearance[stance].max()
    return np.asarray(pl.ground_height(jnp.asarray(feet[..., 0]), stairs))[stance]


def test_stairs_through_the_command_line_in_both_engines(tmp_path, capsys):
    """`legopt export`, `simulate --save` and `validate --task all --save` on tasks/stairs.toml (three
    5 cm steps up, three down): the scene holds the boxes; in both engines Dog V2 runs the whole horizon
    tracked, every stance foot on the tread under it (ours: a held foot, within 0.1 mm as on the flat; MuJoCo: on its boxes, in
    its soft contact, 5 mm), the base raised or lowered with the stairs, and a foot of each pair on
    the second tread or beyond."""
    xml = tmp_path / "up.xml"
    assert main(["export", "--robot", "dog-v2", "--tasks", str(STAIRS), "--task", "stairs-up-trot", "--out", str(xml)]) == 0
    m = mujoco.MjModel.from_xml_path(str(xml))
    assert [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) for g in range(m.ngeom)][:4] == [
        "ground", "ground_step_0", "ground_step_1", "ground_step_2"]
    capsys.readouterr()
    tasks = tk.load(STAIRS)
    assert [t.stairs_rise for t in tasks] == [0.05, -0.05]
    robot = get_robot("dog-v2")
    for task in tasks:
        s = tk.reference(task, robot).stairs
        npz = tmp_path / f"{task.name}.npz"
        assert main(["simulate", "--robot", "dog-v2", "--tasks", str(STAIRS), "--task", task.name, "--json",
                     "--save", str(npz)]) == 0
        f = json.loads(capsys.readouterr().out)["tracking"]
        assert f["finite"] and f["height_error_max_m"] < 2e-3 and f["roll_pitch_max_deg"] < 0.5, f
        tr = np.load(npz)
        _walked_the_stairs(tr["q"], tr["feet_pos"], tr["contact"], s, 1e-4)
    assert main(["validate", "--robot", "dog-v2", "--tasks", str(STAIRS), "--task", "all", "--json",
                 "--save", str(tmp_path / "mj.npz")]) == 0
    d = json.loads(capsys.readouterr().out)
    for task in tasks:
        r = d["tasks"][task.name]
        assert not r["fell"] and r["simulated"] == pytest.approx(508 * tk.H), (task.name, r["cause"])
        assert r["tracking"]["height_error_max_m"] < 2e-3 and r["tracking"]["roll_pitch_max_deg"] < 1.0, task.name
        tr = np.load(tmp_path / f"mj_{task.name}.npz")
        _walked_the_stairs(tr["q"], tr["feet_pos"], tr["contact"], tk.reference(task, robot).stairs, 5e-3)


def _walked_the_stairs(q, feet, contact, stairs, tol):
    """Each stance foot within tol of the tread under it; the base's height change that of the smoothed
    stairs under its hips where it ends (to 1 cm: its x is measured, the reference's planned); front and hind pairs each with a stance on the second tread or beyond."""
    ground = np.asarray(pl.ground_height(jnp.asarray(feet[..., 0]), stairs))
    stance = contact > 0.5
    off = np.abs(feet[..., 2] - feet[:1, :, 2] - ground)[stance]
    assert off.max() < tol, off.max()
    x, reach = q[-1, 0], float(stairs[4])
    mean = 0.5 * float(pl.smooth_stairs(x + reach, stairs)[0] + pl.smooth_stairs(x - reach, stairs)[0])
    assert q[-1, 2] - q[0, 2] == pytest.approx(mean, abs=1e-2)  # x measured, not planned
    reached = np.abs(np.where(stance, ground, 0.0)).max(axis=0) >= 2 * abs(float(stairs[0])) - 1e-12
    assert reached[:2].any() and reached[2:].any(), reached


@pytest.mark.slow
@pytest.mark.parametrize("robot, rise, run", [("go2", 0.128, 0.25), ("solo12", 0.05, 0.15)])
def test_zoo_on_stairs_in_both_engines(robot, rise, run, tmp_path, capsys):
    """The Go2 up and down three steps of 0.3 × its leg length (tasks/go2-stairs.toml's), Solo-12 of a
    fifth of its stance height (docs/results.md), the whole horizon, in both engines: tracked, on their
    treads (the Go2 pitched 33° nose up or down by them)."""
    f = tmp_path / "stairs.toml"
    f.write_text("".join(f'[[task]]\nname = "{n}"\ngait = "trot"\nspeed = 0.3\nstairs_rise = {r}\n'
                         f'stairs_run = {run}\nstairs_count = 3\nstairs_at = 0.3\n' for n, r in (("up", rise), ("down", -rise))))
    path = str(ROBOTS / f"{robot}.toml")
    assert main(["evaluate", "--robot", path, "--tasks", str(f), "--json"]) == 0
    for r in json.loads(capsys.readouterr().out)["tasks"].values():
        assert r["tracking"]["height_error_max_m"] < 1e-3 and r["tracking"]["stance_height_error_max_m"] < 1e-4
    assert main(["validate", "--robot", path, "--tasks", str(f), "--task", "all", "--json"]) == 0
    for r in json.loads(capsys.readouterr().out)["tasks"].values():
        assert not r["fell"] and r["tracking"]["height_error_max_m"] < 2e-3
        assert r["tracking"]["stance_height_error_max_m"] < 5e-3


def test_gradient_over_risers_is_exact():
    """d(SMAV, PQ, PZR)/dp on three low steps (3 cm, 0.15 m treads) up and down just ahead of the front
    feet (Dog V3 at paper:V3-SMAV, tests/test_gradients.py's reduced horizon, in which the front feet
    climb them, tracked) equals central differences. Over stairs the objective is piecewise smooth: the tread a swing aims at is
    chosen at lift-off (where the predicted foothold lies) and held, so a design whose foothold crosses
    an edge jumps to the next tread; between such jumps (here: no probe of FD_STEP and 2 FD_STEP
    crosses one) the gradient is exact."""
    from test_gradients import SHORT, check_against_fd, setup

    tasks = tuple(tk.Task(n, None, 0.5, "trot", 1.0, stairs_rise=r, stairs_run=0.15, stairs_count=3, stairs_at=0.4)
                  for n, r in (("up", 0.03), ("down", -0.03)))
    spec = type(SHORT)(steps=SHORT.steps, gait=SHORT.gait, tasks=tasks)
    robot, p, f = setup("dog-v3", "paper:V3-SMAV", spec)
    pb = spec.problem(robot)
    res = evaluate(pb, p)
    assert all(r["status"] == "tracked" for r in res["tasks"].values()), res["tasks"]
    tr = res["trajectories"]
    on = np.abs(np.asarray(pl.ground_height(tr.feet_pos[..., 0], pb.refs.stairs[:, None, None, :])))
    assert ((on * (np.asarray(tr.contact) > 0.5)).max(axis=(1, 2)) >= 0.03 - 1e-12).all()  # feet up (down) them
    J = np.asarray(jax.jit(jax.jacfwd(f))(jnp.asarray(p)))
    check_against_fd(J, jax.jit(f), p, FD_STEP)


def test_a_fall_is_a_pitch_away_from_the_stairs():
    """MuJoCo's fall check takes the pitch from the reference's: a base 32° nose up on stairs that pitch
    it 30° stands; on the flat, or 31° off the stairs' pitch, it fell."""
    from legopt.validate.loop import FallCriteria, _fall_check

    th = np.radians(-32.0)  # nose up: a negative rotation about y
    q = np.zeros(19)
    q[2], q[3:7] = 0.5, [np.cos(th / 2), 0.0, np.sin(th / 2), 0.0]
    diag = {"base_ref": np.array([0.0, 0.0, 0.5]), "qp_primal": 0.0}
    tau, crit = np.zeros(12), FallCriteria()
    assert _fall_check(q, diag, tau, 1.0, crit, pitch_ref=-30.0) is None
    assert "pitch -32.0° beyond ±30°" in _fall_check(q, diag, tau, 1.0, crit)
    assert "pitch 31.0° from the stairs' -63.0° beyond" in _fall_check(q, diag, tau, 1.0, crit, pitch_ref=-63.0)
