"""Gaits and tasks as data (issue 20): contact schedules of every gait, the turning and bouncing base
references, task files and their refusals, and the gaits run under the WBC in our simulator
(MuJoCo: tests/test_validate.py's budget is spent on Table I; docs/results.md has every gait in
MuJoCo)."""

import json
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from helpers import assert_one_line_error
from legopt.cli import main
from legopt.control import planner as pl
from legopt.designs import get_robot
from legopt.errors import ConfigError
from legopt.sim import tasks as tk
from legopt.sim.evaluate import evaluate
from legopt.sim.problem import problem

GAITS_FILE = Path(__file__).parent.parent / "tasks" / "gaits.toml"
CFG = pl.GaitConfig()


def schedule(task, strides=5, n=40000):
    """Contact flags and swing phases over whole strides after the settle."""
    ref = tk.reference(task)
    ts = CFG.settle_time + jnp.arange(n) * (strides * float(ref.stride_period) / n)
    c, s = jax.vmap(lambda t: pl.contact_schedule(t, ref, CFG))(ts)
    keep = np.ones(n, bool)
    return np.asarray(c)[keep], np.asarray(s)[keep], ref


def test_gait_contact_schedules():
    c, _, ref = schedule(tk.Task("w", None, 0.3, "walk", 1.0))
    assert c.sum(1).min() == 3 and c.sum(1).max() == 4  # at least three feet down, always
    np.testing.assert_allclose(c.mean(0), float(ref.duty_factor), atol=1e-3)
    starts = [np.argmax(np.diff(c[:, f]) < 0) for f in range(4)]  # first lift-off of each foot
    order = np.argsort(starts).tolist()
    order = order[order.index(2):] + order[:order.index(2)]
    assert order == [2, 0, 3, 1]  # the lateral sequence HL, FL, HR, FR (after a hind foot, the front of its side)
    c, _, _ = schedule(tk.Task("p", None, 0.4, "pace", 1.0))
    assert np.array_equal(c[:, 0], c[:, 2]) and np.array_equal(c[:, 1], c[:, 3])  # same-side pairs
    assert np.all((1 - c[:, 0]) * (1 - c[:, 1]) == 0)
    c, _, _ = schedule(tk.Task("b", None, 0.4, "bound", 1.0))
    assert np.array_equal(c[:, 0], c[:, 1]) and np.array_equal(c[:, 2], c[:, 3])  # front pair, hind pair
    c, _, ref = schedule(tk.Task("k", None, 0.3, "pronk", 1.0))
    assert all(np.array_equal(c[:, 0], c[:, f]) for f in range(4)) and c.sum(1).min() == 0  # flight
    np.testing.assert_allclose((c.sum(1) == 0).mean(), 1 - float(ref.duty_factor), atol=1e-3)


def test_gallop_schedule():
    """The transverse gallop: four beats FR, FL, HR, HL (MIT Cheetah's offsets), each foot down 0.4 of the
    stride, one flight of a tenth of it, a single foot down for 0.4 of it; its base reference stays level."""
    c, _, ref = schedule(tk.Task("g", None, 0.4, "gallop", 1.0))
    np.testing.assert_allclose(c.mean(0), 0.4, atol=1e-3)
    downs = [np.argmax(np.diff(c[:, f]) > 0) for f in range(4)]  # first touchdown of each foot
    order = np.argsort(downs).tolist()
    order = order[order.index(1):] + order[:order.index(1)]
    assert order == [1, 0, 3, 2]  # FR, FL, HR, HL
    # 0, 1, 2, 3 feet down for 0.1, 0.4, 0.3, 0.2 of the stride (FL alone, then the flight, then HR alone)
    np.testing.assert_allclose(np.bincount(c.sum(1).astype(int), minlength=5) / len(c), [0.1, 0.4, 0.3, 0.2, 0.0],
                               atol=2e-3)
    assert float(ref.bounce) == 0.0


def _derivatives(f, t, eps=1e-6):
    return (f(t + eps) - f(t - eps)) / (2 * eps)


@pytest.mark.parametrize("yaw_rate, lateral", [(0.5, 0.0), (0.0, 0.2), (-0.8, 0.1)])
def test_turning_reference_is_consistent(yaw_rate, lateral):
    """The base reference's velocity and acceleration are the time derivatives of its position and
    velocity, its heading rate that of its heading, and its velocity points along the heading."""
    ref = tk.reference(tk.Task("t", None, 0.4, "trot", 1.0, lateral_speed=lateral, yaw_rate=yaw_rate))
    base0 = jnp.array([0.1, -0.2, 0.48])
    br = jax.jit(lambda t: pl.base_reference(t, ref, CFG, base0))
    for t in (0.7, 1.1, 2.0, 3.9):
        b = br(t)
        np.testing.assert_allclose(_derivatives(lambda s: br(s).pos, t), b.vel, atol=1e-7)
        np.testing.assert_allclose(_derivatives(lambda s: br(s).vel, t), b.acc, atol=1e-6)
        np.testing.assert_allclose(_derivatives(lambda s: br(s).rpy, t), b.omega, atol=1e-7)
        psi = float(b.rpy[2])
        body = np.array([[np.cos(psi), np.sin(psi)], [-np.sin(psi), np.cos(psi)]]) @ np.asarray(b.vel[:2])
        np.testing.assert_allclose(body / np.linalg.norm(body), np.array([0.4, lateral]) / np.hypot(0.4, lateral),
                                   atol=1e-12)
    late = br(4.0)  # after the ramp: the commanded yaw rate
    np.testing.assert_allclose(late.omega[2], yaw_rate, atol=1e-12)


def test_straight_reference_is_unchanged():
    """With no turn and no lateral speed the path is x = V τ exactly (Table I's runs stay bit for bit)."""
    ref = tk.reference("nominal-trot")
    b = pl.base_reference(2.3, ref, CFG, jnp.array([0.0, 0.0, 0.48]))
    T, tv = CFG.ramp_time, 2.3 - CFG.settle_time
    assert float(b.pos[0]) == 0.4 * (T * 0.5 + (tv - T)) and float(b.pos[1]) == 0.0 and float(b.rpy[2]) == 0.0


@pytest.mark.parametrize("gait, kw, flights", [("pronk", {}, 1), ("flying-trot", {}, 2),
                                               ("bound", {"duty_factor": 0.4}, 2)])
def test_bounce_profile_is_ballistic(gait, kw, flights):
    """A gait with flights (a pronk's one a stride; a flying trot's, or any two-beat gait's below duty ½,
    two): the height offset is C¹, falls freely exactly while no foot is down, has zero stride mean, and
    leaves the ground at the speed its flight needs; its velocity and acceleration are its derivatives."""
    ref = tk.reference(tk.Task("k", None, 0.0 if gait == "pronk" else 0.8, gait, 1.0, **kw))
    assert float(ref.bounce) == flights
    T, d = float(ref.stride_period), float(ref.duty_factor)
    t0 = CFG.settle_time + 3 * T  # after the fade-in: full amplitude
    ts = t0 + (np.arange(2000) + 0.5) / 2000 * T  # (between the phases' boundaries, which rounding may move)
    z, vz, az = (np.asarray(a) for a in jax.vmap(lambda t: pl.bounce_profile(t, ref, CFG))(jnp.asarray(ts)))
    c = np.asarray(jax.vmap(lambda t: pl.contact_schedule(t, ref, CFG)[0])(jnp.asarray(ts)))
    flight = c.sum(axis=1) == 0
    np.testing.assert_allclose(flight.mean(), 1 - flights * d, atol=1e-3)
    np.testing.assert_allclose(az[flight], -9.81)
    assert np.all(az[~flight] > 0)
    assert abs(z.mean()) < 1e-6 and np.abs(np.diff(z)).max() < 1e-3 and np.abs(np.diff(vz)).max() < 0.01
    np.testing.assert_allclose(vz[np.argmax(flight)], 0.5 * 9.81 * (T / flights - d * T), rtol=1e-2)  # take-off speed
    f = jax.jit(lambda t: pl.bounce_profile(t, ref, CFG))
    for t in ts[5::400]:
        np.testing.assert_allclose(_derivatives(lambda s: f(s)[0], t), f(t)[1], atol=1e-7)


def test_only_gaits_whose_groups_leave_a_gap_fly():
    """`flights`: a trot, pace or bound flies twice a stride below duty ½ and not at it; a walk never (its
    three feet down); a stand and a jump's stride never."""
    from legopt.sim import gaits

    assert [gaits.flights(g, d) for g, d in (("trot", 0.6), ("trot", 0.5), ("trot", 0.45), ("pace", 0.3),
                                              ("walk", 0.75), ("pronk", 0.8), ("stand", 0.5), ("jump", 0.5),
                                              ("gallop", 0.4))] \
        == [0, 0, 2, 2, 0, 1, 0, 0, 0]  # (the gallop's one flight follows no group's stance: MPC-carried)


def test_gaits_file_loads():
    ts = tk.load(GAITS_FILE)
    assert [t.gait for t in ts] == ["walk", "trot", "pace", "bound", "pronk", "trot"]
    assert ts[-1].yaw_rate > 0 and all(t.height is None and t.steps == tk.N for t in ts)


@pytest.mark.parametrize("body, culprit", [
    ('[[task]]\nname = "a"\ngait = "canter"\n', "unknown gait 'canter'"),
    ('[[task]]\nname = "a"\ngait = "walk"\nduty_factor = 0.6\n', "walk needs duty_factor ≥ 0.75"),
    ('[[task]]\nname = "a"\ngait = "trot"\nduty_factor = 1.2\n', "duty_factor = 1.2 must lie in (0, 1)"),
    ('[[task]]\nname = "a"\ngait = "trot"\nspeed = nan\n', "speed = nan is not a finite number"),
    ('[[task]]\nname = "a"\ngait = "trot"\nyaw_rate = inf\n', "yaw_rate = inf is not a finite number"),
    ('[[task]]\nname = "a"\ngait = "trot"\nspeeed = 0.3\n', "unknown key(s) speeed"),
    ('[[task]]\nname = "a"\ngait = "stand"\nspeed = 0.3\n', "a stand cannot move"),
    ('[[task]]\nname = "a"\ngait = "trot"\n[[task]]\nname = "b"\ngait = "trot"\nduration = 2.0\n',
     "different durations"),
    ('[[task]]\nname = "a"\ngait = "trot"\n[[task]]\nname = "a"\ngait = "walk"\n', "a given twice"),
    ('[[tasks]]\nname = "a"\n', "unknown key(s) tasks"),
])
def test_bad_task_files_are_refused(tmp_path, capsys, body, culprit):
    f = tmp_path / "tasks.toml"
    f.write_text(body)
    with pytest.raises(ConfigError, match=None) as e:
        tk.load(f)
    assert culprit in str(e.value)
    assert_one_line_error(main, ["evaluate", "--robot", "dog-v2", "--tasks", str(f), "--steps", "5"], capsys, culprit)


def test_task_file_cli(tmp_path, capsys):
    """simulate picks a task of a file; evaluate runs them all; unknown names are one line."""
    assert main(["simulate", "--robot", "dog-v2", "--tasks", str(GAITS_FILE), "--task", "walk", "--steps", "120",
                 "--json"]) == 0  # (120 steps: test_validate's Dog V2 rollout, compiled once)
    d = json.loads(capsys.readouterr().out)
    assert d["task"] == "walk" and d["steps"] == 120 and d["tracking"]["finite"]
    assert_one_line_error(main, ["simulate", "--robot", "dog-v2", "--tasks", str(GAITS_FILE), "--task", "gallop"],
                          capsys, "no task 'gallop'")
    assert_one_line_error(main, ["simulate", "--robot", "dog-v2", "--task", "gallop"], capsys, "unknown task 'gallop'")
    assert main(["validate", "--robot", "dog-v2", "--tasks", str(GAITS_FILE), "--task", "all", "--steps", "40",
                 "--json"]) == 0  # MuJoCo, every task of the file
    d = json.loads(capsys.readouterr().out)
    assert list(d["tasks"]) == [t.name for t in tk.load(GAITS_FILE)] and not any(r["fell"] for r in d["tasks"].values())


@pytest.fixture(scope="module")
def dog_v2_gaits():
    """Dog V2 on walk, pace and the turning trot, the whole 508 steps (one batch of rollouts)."""
    ts = {t.name: t for t in tk.load(GAITS_FILE)}
    robot = get_robot("dog-v2")
    res = evaluate(problem(robot, (ts["walk"], ts["pace"], ts["turning-trot"], ts["trot"])), robot.defaults())
    res.pop("trajectories")
    return res["tasks"]


@pytest.mark.parametrize("name, height_tol", [("walk", 2e-3), ("turning-trot", 2e-3), ("pace", 6e-3)])
def test_gaits_track(dog_v2_gaits, name, height_tol):
    """Walk and the turning trot within the trot's tolerances; pace within 6 mm of height (two same-side
    point feet hold the body with a 0.5 s stride: measured 5.1 mm, during the first strides)."""
    f = dog_v2_gaits[name]["tracking"]
    assert f["finite"] and f["qp_failure"] is None
    assert f["height_error_max_m"] < height_tol and f["roll_pitch_max_deg"] < 1.0
    assert f["stride_speed_error_max_m_s"] <= f["stride_speed_tolerance_m_s"]
    assert f["stance_drift_max_m"] < 1e-3 and f["torque_max_Nm"] <= 60.0 + 1e-9
    if name == "turning-trot":
        assert f["heading_error_max_deg"] < 1.0


def test_run_file_takes_a_task_file_and_control_parameters(tmp_path):
    """A run file's tasks = "FILE" (relative to it) and control = [...] resolve to the file's Tasks and a
    robot with those parameters; config.json round-trips both."""
    from legopt.optimize.config import RunConfig, load_config, run_config
    from legopt.optimize.run_file import read_run_file, resolve

    (tmp_path / "t.toml").write_text('[[task]]\nname = "w"\ngait = "walk"\nspeed = 0.2\n')
    f = tmp_path / "run.toml"
    f.write_text('robot = "dog-v2"\ntasks = "t.toml"\ncontrol = ["stride_period", "w_torque"]\nout = "r"\n')
    cfg = resolve(read_run_file(f))
    assert [t.name for t in cfg.spec.tasks] == ["w"] and cfg.robot.control == ("stride_period", "w_torque")
    assert cfg.p0[-2] == 1.0  # the walk's stride, the default of its stride_period
    back = load_config(json.loads(json.dumps(run_config(cfg, tmp_path))), str(tmp_path / "config.json"))
    assert isinstance(back, RunConfig) and back.spec == cfg.spec and back.robot is cfg.robot
    np.testing.assert_array_equal(back.p0, cfg.p0)


def test_jump_reference():
    """A jump's base reference is C¹ with its rate and acceleration the time derivatives of its height,
    ballistic (z̈ = −g) exactly while every foot is off the ground, and its apex the task's jump_height
    above the stance height; no foot lifts but in the flight."""
    t = tk.Task("j", None, 0.0, "jump", 1.0, jump_height=0.12)
    ref = tk.reference(t)
    base0 = jnp.array([0.0, 0.0, 0.48])
    br = jax.jit(lambda s: pl.base_reference(s, ref, CFG, base0))
    ts = jnp.linspace(0.0, 3.0, 30001)
    b = jax.vmap(br)(ts)
    z, vz, az = (np.asarray(a)[:, 2] for a in (b.pos, b.vel, b.acc))
    dt = float(ts[1] - ts[0])
    np.testing.assert_allclose(np.diff(z) / dt, 0.5 * (vz[1:] + vz[:-1]), atol=2e-3)  # (a jump in z̈ at the push)
    assert np.abs(np.diff(vz)).max() < 20 * dt  # ż continuous: |z̈| ≤ 20 m/s²
    c, _ = jax.vmap(lambda s: pl.contact_schedule(s, ref, CFG))(ts)
    c = np.asarray(c)
    flight = c.sum(1) == 0
    assert np.all((c.sum(1) == 0) | (c.sum(1) == 4)) and flight.any()
    np.testing.assert_allclose(az[flight], -9.81, atol=1e-12)
    np.testing.assert_allclose(z.max() - 0.48, 0.12, atol=1e-6)
    np.testing.assert_allclose(z[-1], 0.48, atol=1e-12)  # standing again
    H = 0.12 - tk.JUMP_EXTENSION
    np.testing.assert_allclose(flight.sum() * dt, 2 * np.sqrt(2 * H / 9.81), atol=2 * dt)
    np.testing.assert_allclose(float(pl.swing_time(ref)), 2 * np.sqrt(2 * H / 9.81), rtol=1e-12)


def test_forward_jump_reference():
    """A forward jump's base travels jump_distance along x, its horizontal rate and acceleration the time
    derivatives of its position, constant through the flight (ballistic), still before the push-off and
    after the landing; its height is the vertical jump's. Its feet, planned through the flight from where
    they took off, land jump_distance ahead of it."""
    t = tk.Task("j", None, 0.0, "jump", 1.0, jump_height=0.1, jump_distance=0.3)
    ref, up = tk.reference(t), tk.reference(tk.Task("j", None, 0.0, "jump", 1.0, jump_height=0.1))
    base0 = jnp.array([0.0, 0.0, 0.48])
    ts = jnp.linspace(0.0, 3.0, 30001)
    b, b_up = (jax.vmap(lambda s: pl.base_reference(s, r, CFG, base0))(ts) for r in (ref, up))
    x, vx, ax = (np.asarray(a)[:, 0] for a in (b.pos, b.vel, b.acc))
    dt = float(ts[1] - ts[0])
    smooth = np.abs(np.diff(ax)) < 1e-3  # (ẍ steps at the push-off's and the landing's ends)
    np.testing.assert_allclose(np.diff(x) / dt, 0.5 * (vx[1:] + vx[:-1]), atol=1e-5)
    np.testing.assert_allclose((np.diff(vx) / dt)[smooth], 0.5 * (ax[1:] + ax[:-1])[smooth], atol=1e-6)
    assert np.abs(np.diff(vx)).max() < 10 * dt  # ẋ continuous
    flight = np.asarray(jax.vmap(lambda s: pl.contact_schedule(s, ref, CFG)[0])(ts)).sum(1) == 0
    np.testing.assert_allclose(ax[flight], 0.0, atol=1e-12)
    np.testing.assert_allclose(np.ptp(vx[flight]), 0.0, atol=1e-12)
    np.testing.assert_allclose(x[-1], 0.3, atol=1e-12)
    assert x[ts < 0.75].max() == 0.0
    np.testing.assert_allclose(np.asarray(b.pos)[:, 2], np.asarray(b_up.pos)[:, 2], atol=1e-15)
    # the planner's feet through the whole jump, each put on its target's next sample
    feet0 = jnp.array([[0.3, 0.1, 0.02], [0.3, -0.1, 0.02], [-0.3, 0.1, 0.02], [-0.3, -0.1, 0.02]])
    c = type("C", (), {"ref": ref, "gait": CFG, "base0": base0, "h": 0.0083})()  # (control.step.Controller's fields)
    @jax.jit
    def step(state, feet, t):
        bt = pl.base_reference(t, ref, CFG, base0)
        state, tg = pl.plan(c, state, t, bt.vel, feet0.at[:, 2].set(0.48) + bt.pos - base0, feet)
        return state, tg.feet_pos + 0.0083 * tg.feet_vel + 0.0083**2 * tg.feet_acc  # its next sample: a foot that tracks

    state, feet = pl.planner_init(feet0), feet0
    for k in range(int(3.0 / 0.0083)):
        state, feet = step(state, feet, k * 0.0083)
    np.testing.assert_allclose(np.asarray(feet[:, 0] - feet0[:, 0]), 0.3, atol=1e-9)


@pytest.mark.parametrize("kw, culprit", [
    (dict(gait="jump"), "a jump needs jump_height > 0"),
    (dict(gait="trot", jump_height=0.1), "is for gait"),
    (dict(gait="jump", jump_height=0.1, speed=0.3), "a jump cannot move"),
    (dict(gait="trot", jump_distance=0.3), "jump_distance = 0.3 m is for a jump"),
    (dict(gait="jump", jump_height=0.1, jump_distance=-0.2), "forward, at most 2 m"),
])
def test_bad_jumps(kw, culprit):
    with pytest.raises(ConfigError, match=culprit):
        tk.Task(**{"name": "j", "height": None, "speed": 0.0, "weight": 1.0, **kw})


def test_jump_must_clear_the_take_off_and_fit():
    with pytest.raises(ConfigError, match="not above the take-off"):
        tk.reference(tk.Task("j", None, 0.0, "jump", 1.0, jump_height=0.03))
    with pytest.raises(ConfigError, match="ends at"):
        tk.reference(tk.Task("j", None, 0.0, "jump", 1.0, jump_height=0.12, duration=1.0))
