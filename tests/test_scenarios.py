"""The robustness check in MuJoCo (issue 32): disturbances and model mismatch change MuJoCo's world as
they say (validate/scenarios.py) and `legopt validate --scenarios` states falls and the metrics' spread."""

import json

import mujoco
import numpy as np
import pytest

from helpers import assert_one_line_error
from legopt.cli import main
from legopt.designs import get_robot
from legopt.errors import ConfigError
from legopt.export import export_design
from legopt.model.tree import joint_positions, total_mass
from legopt.sim.problem import problem
from legopt.validate import scenarios as S
from legopt.validate.loop import validate


def _model(robot, p):
    m = mujoco.MjModel.from_xml_string(export_design(robot, p))
    return m, mujoco.MjData(m)


def _com_and_inertia(m, d):
    """The whole robot's mass, centre of mass and rotational inertia about it at the home pose."""
    mujoco.mj_resetDataKeyframe(m, d, 0)
    mujoco.mj_forward(m, d)
    M = m.body_mass[1:].sum()
    c = (m.body_mass[1:, None] * d.xipos[1:]).sum(0) / M
    I = np.zeros((3, 3))
    for b in range(1, m.nbody):
        R = d.ximat[b].reshape(3, 3)
        r = d.xipos[b] - c
        I += R @ np.diag(m.body_inertia[b]) @ R.T + m.body_mass[b] * (r @ r * np.eye(3) - np.outer(r, r))
    return M, c, I


def test_payload_and_trunk_mass_change_the_model_as_stated():
    """A payload of 10 % at half the hips' length ahead adds that mass at that point (the whole robot's
    mass, centre of mass and inertia as a point mass there would make them); the trunk's ×1.2 scales its
    mass and inertia; the friction reaches every colliding geom."""
    robot = get_robot("dog-v2")
    p = robot.defaults()
    m0, d0 = _model(robot, p)
    M0, c0, I0 = _com_and_inertia(m0, d0)
    m, d = _model(robot, p)
    S.apply(m, d, S.BY_NAME["payload-10-front"], robot, p)
    M, c, I = _com_and_inertia(m, d)
    geom = robot.build(p)
    mp = 0.1 * float(total_mass(geom))
    x = 0.5 * np.abs(np.asarray(joint_positions(geom))[np.array(robot.topology.hip_bodies), 0]).max()
    mujoco.mj_forward(m0, d0)
    r = d0.xpos[1] + d0.xmat[1].reshape(3, 3) @ np.array([x, 0.0, 0.0])
    assert M == pytest.approx(M0 + mp, rel=1e-12)
    np.testing.assert_allclose(c, (M0 * c0 + mp * r) / M, atol=1e-12)
    shift = lambda mass, v: mass * (v @ v * np.eye(3) - np.outer(v, v))  # noqa: E731
    np.testing.assert_allclose(I, I0 + shift(M0, c0 - c) + shift(mp, r - c), atol=1e-10)
    m, d = _model(robot, p)
    S.apply(m, d, S.Scenario("x", base_mass=1.2, friction=0.4), robot, p)
    assert m.body_mass[1] == pytest.approx(1.2 * m0.body_mass[1])
    np.testing.assert_allclose(m.body_inertia[1], 1.2 * m0.body_inertia[1])
    colliding = m.geom_contype + m.geom_conaffinity > 0
    assert colliding.sum() == 5 and np.all(m.geom_friction[colliding, 0] == 0.4)


def test_push_is_the_stated_impulse():
    """A push applies the robot's mass × Δv over PUSH_STEPS control steps from its time, in the
    ground's plane (turned with a slope), and nothing before or after."""
    robot = get_robot("dog-v2")
    m, d = _model(robot, robot.defaults())
    h, mass = 0.0083, float(total_mass(robot.build(robot.defaults())))
    push = S.Push(S.Scenario("p", push=(2.0, 0.3, 90.0)), mass, h, slope=10.0)
    impulse = np.zeros(3)
    for k in range(400):
        push(m, d, k * h)
        impulse += d.xfrc_applied[1, :3] * h
        assert not d.xfrc_applied[1, 3:].any()
    np.testing.assert_allclose(impulse, [0.0, mass * 0.3, 0.0], atol=1e-12)  # to the left: y, unturned by a pitch


def test_latency_applies_the_earlier_torque():
    """With a delay of two steps the torque applied at step k is the one computed at k − 2."""
    robot = get_robot("dog-v2")
    pb = problem(robot, ("nominal-trot",), 40)
    r = validate(pb, robot.defaults(), 0, scenario=S.Scenario("late", latency=2))
    lim = r.tau_limit
    np.testing.assert_array_equal(r.traces.tau[2:], np.clip(r.traces.tau_cmd[:-2], -lim, lim))
    np.testing.assert_array_equal(r.traces.tau[:2], np.clip(r.traces.tau_cmd[[0, 0]], -lim, lim))


def test_bad_scenarios_are_refused(capsys):
    with pytest.raises(ConfigError, match="scenario s: friction = 0 must lie in"):
        S.Scenario("s", friction=0.0)
    assert_one_line_error(main, ["validate", "--robot", "dog-v2", "--steps", "5", "--scenarios", "push-up"], capsys,
                          "unknown scenario(s) push-up")


def test_scenarios_through_the_command_line(capsys):
    """`legopt validate --scenarios`: the nominal world and the named ones, the whole horizon. Dog V2
    keeps its feet under a 0.3 m/s push and a 10 % payload, falls under a 2-step delay (measured: base
    43 mm high at 1.66 s), and the summary counts that fall and spans the metrics of the others."""
    assert main(["validate", "--robot", "dog-v2", "--task", "nominal-trot", "--scenarios",
                 "push-left-0.3,payload-10,latency-2", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    runs, s = d["scenarios"]["nominal-trot"], d["robustness"]["nominal-trot"]
    assert list(runs) == ["nominal", "push-left-0.3", "payload-10", "latency-2"]
    assert runs["nominal"] == d["tasks"]["nominal-trot"] and d["status"] == "tracked"
    assert not runs["push-left-0.3"]["fell"] and not runs["payload-10"]["fell"] and runs["latency-2"]["fell"]
    assert s["falls"] == 1 and s["fell"] == ["latency-2"] and s["scenarios"] == 4
    vals = [runs[n]["metrics"]["smav"] for n in ("nominal", "push-left-0.3", "payload-10")]
    assert s["smav"]["min"] == min(vals) and s["smav"]["max"] == max(vals)
    assert s["smav"]["spread"] == pytest.approx((max(vals) - min(vals)) / vals[0])
