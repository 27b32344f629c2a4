"""Scenarios in our simulator (issue 32): the plant takes the disturbed world (sim/plant.py), a task's
scenarios roll out as one batch, the objective takes their mean or smooth worst case and penalises
slips, and its exact gradient equals central finite differences."""

import json
from types import SimpleNamespace

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from helpers import assert_one_line_error
from legopt.cli import main
from legopt.designs import get_robot
from legopt.errors import ConfigError
from legopt.export import export_design
from legopt.model import dynamics as dyn
from legopt.optimize.objective import ObjectiveSpec, spec_objective
from legopt.optimize.run_file import parse
from legopt.sim import plant
from legopt.sim import scenarios as sc
from legopt.sim.problem import problem
from legopt.sim.rollout import rollouts
from legopt.validate import scenarios as mj_scenarios

V2 = get_robot("dog-v2")
# early enough for a reduced horizon: a shove to the left at 0.1 s, a loaded trunk, a delay, a heavy trunk
SHORT = (sc.Scenario("nominal"), sc.Scenario("shove", push=(0.1, 0.4, 90.0)),
         sc.Scenario("loaded", payload=(0.2, 0.5, 0.2)), sc.Scenario("late", latency=2),
         sc.Scenario("heavy-icy", base_mass=1.2, friction=0.3))


def _rollouts(pb, robot=V2, p=None):
    p = robot.defaults() if p is None else p
    return rollouts(pb, jnp.asarray(p), jnp.asarray(robot.initial_guess(p)))


def test_plant_in_the_nominal_world_is_the_controllers_model():
    """With the trunk as designed, no push and no delay, the plant's own forward dynamics give the
    WBC's step: the same rollout to round-off (and the scenarios are task-major rows)."""
    pb = problem(V2, ("stand", "nominal-trot"), 90)
    a, b = _rollouts(pb), _rollouts(pb.with_scenarios(SHORT))
    assert b.q.shape[0] == 2 * len(SHORT)
    for i in range(2):
        n = jax.tree_util.tree_map(lambda x: x[i * len(SHORT)], b)
        np.testing.assert_allclose(n.q, a.q[i], atol=1e-12)
        np.testing.assert_allclose(n.tau, a.tau[i], atol=1e-8)
        np.testing.assert_allclose(n.grf, a.grf[i], atol=1e-8)
    # the others differ from it, each as it says
    late = jax.tree_util.tree_map(lambda x: x[1 * len(SHORT) + 3], b)
    np.testing.assert_array_equal(late.tau[2:], late.tau_cmd[:-2])  # the torque of two steps before
    np.testing.assert_array_equal(late.tau[:2], late.tau_cmd[np.array([0, 0])])  # the first until then
    for s in (1, 2, 4):
        assert np.abs(np.asarray(b.q[len(SHORT) + s, :, :3]) - np.asarray(a.q[1][:, :3])).max() > 1e-3


def test_plant_geometry_is_mujocos_scenario_model():
    """The plant's trunk under a payload and a mass error is the one MuJoCo's scenario builds (an
    independent implementation, on the exported MJCF): mass, centre of mass and inertia."""
    p = V2.defaults()
    world = sc.Scenario("w", payload=(0.2, 0.5, -0.3), base_mass=0.8)
    geom = sc.plant_geometry(V2.build(p), jax.tree_util.tree_map(lambda a: a[0], sc.disturbance((world,), 0.0083, 0.7)),
                             V2.topology.hip_bodies)
    m = mujoco.MjModel.from_xml_string(export_design(V2, p))
    d = mujoco.MjData(m)
    mj_scenarios.apply(m, d, world, V2, p)
    b = mj_scenarios.base_body(m)
    assert float(geom.mass[0]) == pytest.approx(m.body_mass[b], rel=1e-12)
    np.testing.assert_allclose(geom.com[0], m.body_ipos[b], atol=1e-12)
    np.testing.assert_allclose(geom.inertia[0], mj_scenarios._inertia_tensor(m, b), atol=1e-12)


def test_push_is_mujocos_force_at_the_trunks_centre_of_mass():
    """The push's generalized force equals MuJoCo's for the same force at the trunk's centre of mass
    (mj_applyFT), at a tilted, turning state; and the plant's answer to it keeps the stance feet held:
    M Δu̇ − Jᵀ Δλ = that force, J Δu̇ = 0."""
    p = V2.defaults()
    m = mujoco.MjModel.from_xml_string(export_design(V2, p))
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    rng = np.random.default_rng(1)
    quat = np.array([1.0, 0.1, -0.2, 0.3])
    d.qpos[3:7] = quat / np.linalg.norm(quat)
    d.qvel[:] = rng.normal(size=m.nv)
    mujoco.mj_forward(m, d)
    f = np.array([30.0, -50.0, 10.0])
    qfrc = np.zeros(m.nv)
    b = mj_scenarios.base_body(m)
    mujoco.mj_applyFT(m, d, f, np.zeros(3), d.xipos[b], b, qfrc)
    q = jnp.asarray(d.qpos)
    np.testing.assert_allclose(plant.push_forces(q, jnp.asarray(m.body_ipos[b]), jnp.asarray(f)), qfrc[:6], atol=1e-12)
    # the plant's response at V2's stance state, all feet down
    pb = problem(V2, ("stand",), 5)
    geom = V2.build(p)
    topo, world = V2.topology, jax.tree_util.tree_map(lambda a: a[0], sc.disturbance(SHORT[:1], pb.h))
    pt = plant.Plant(pb, geom, world, None)
    q0, u0 = jnp.asarray(d.qpos), jnp.asarray(d.qvel)
    D = dyn.dynamics(topo, geom, q0, u0)
    tau = jnp.zeros(topo.nu_act)
    tg = SimpleNamespace(feet_pos=D.feet_pos, contact=jnp.ones(4))
    a0, l0 = plant.acceleration(pt, q0, u0, tau, jnp.zeros(3), tg)
    a1, l1 = plant.acceleration(pt, q0, u0, tau, jnp.asarray(f), tg)
    J = D.J_feet.reshape(12, -1)
    gen = jnp.pad(plant.push_forces(q0, geom.com[0], jnp.asarray(f)), (0, topo.nv - 6))
    np.testing.assert_allclose(D.M @ (a1 - a0) - J.T @ (l1 - l0).reshape(-1), gen, atol=1e-9)
    np.testing.assert_allclose(J @ (a1 - a0), 0.0, atol=1e-9)


@pytest.mark.parametrize("mode", ["mean", "worst"])
def test_scenario_gradient_equals_central_differences(mode):
    """The exact gradient of L over the scenarios (their mean, or the smooth worst case, with the slip
    penalty on: the shove makes a stance foot pull on the ground) equals central FD."""
    spec = ObjectiveSpec(metric="smav", tasks=("nominal-trot",), steps=40, scenarios=SHORT, robust=mode,
                         slip_weight=100.0)
    obj = spec_objective(V2, spec, V2.defaults())
    x = V2.defaults()
    value, aux, g = obj.value_and_grad(x)
    assert aux["slip"] > 0 and aux["friction_excess_max"] > 0  # the penalty acts: its derivative is checked
    fd = obj.fd_gradient(x)[2]
    np.testing.assert_allclose(g, fd, rtol=1e-6)
    # the worst case lies between the mean and the largest scenario's value
    per = [spec_objective(V2, ObjectiveSpec(metric="smav", tasks=("nominal-trot",), steps=40, scenarios=(s,)),
                          x).value(x)[1]["smav"] for s in SHORT]
    if mode == "worst":
        assert np.mean(per) < aux["smav"] <= max(per) + 1e-9
    else:
        assert aux["smav"] == pytest.approx(np.mean(per), rel=1e-12)


def test_dog_v3_scenario_gradient_equals_central_differences():
    """Through the closed chains: Dog V3's PZR in the worst of the scenarios, exact against central FD
    at a step of 2e-6 (the hind levers' b are strongly curved: FD's truncation is 1e-5 relative at 1e-5)."""
    robot = get_robot("dog-v3")
    spec = ObjectiveSpec(metric="pzr", tasks=("nominal-trot",), steps=40, scenarios=SHORT, robust="worst")
    obj = spec_objective(robot, spec, robot.defaults())
    x = robot.defaults()[[robot.names.index(n) for n in obj.free]]
    _, _, g = obj.value_and_grad(x)
    fd = obj.fd_gradient(x, 2e-6)[2]
    assert np.abs(g - fd).max() <= 2e-6 * np.abs(fd).max()


def test_scenarios_are_checked():
    with pytest.raises(ConfigError, match="scenario s: push must be three numbers"):
        sc.Scenario("s", push=(1.0, 0.3))
    with pytest.raises(ConfigError, match="scenario s: payload = 'x' is not a finite number"):
        sc.Scenario("s", payload=(0.1, "x", 0.0))
    with pytest.raises(ConfigError, match="scenario\\(s\\) a given twice"):
        sc.read([sc.Scenario("a"), {"name": "a"}])
    with pytest.raises(ConfigError, match="unknown key\\(s\\) mass"):
        sc.read([{"name": "b", "mass": 2.0}])
    with pytest.raises(ConfigError, match="robust = 'max'"):
        ObjectiveSpec(scenarios=("nominal",), robust="max")
    with pytest.raises(ConfigError, match="scenario weights"):
        problem(V2, ("stand",), 5).with_scenarios(SHORT[:2], weights=[1.0, -1.0])
    out = parse({"scenarios": ["latency-1"], "scenario": [{"name": "shove", "push": [1.0, 0.5, 90.0]}],
                 "robust": "worst", "slip_weight": 10.0}, None, "run.toml")
    assert [s.name for s in out["scenarios"]] == ["latency-1", "shove"] and out["scenarios"][1].push == (1.0, 0.5, 90.0)
    with pytest.raises(ConfigError, match="run.toml: scenario shove: push must be three numbers"):
        parse({"scenario": [{"name": "shove", "push": [1.0]}]}, None, "run.toml")


def test_scenarios_through_the_command_line(capsys, tmp_path):
    """`legopt evaluate --scenarios`: each scenario's figures, slips named, the tasks' figures those of
    the nominal world; `optimize --scenarios` keeps them in its run folder and resumes with them."""
    assert main(["evaluate", "--robot", "dog-v2", "--steps", "40", "--tasks", "nominal-trot",
                 "--scenarios", "nominal,friction-0.3,payload-20", "--robust", "worst", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    worlds = d["scenarios"]
    assert list(worlds) == ["nominal", "friction-0.3", "payload-20"]
    assert worlds["nominal"]["tasks"]["nominal-trot"]["metrics"] == d["tasks"]["nominal-trot"]["metrics"]
    assert worlds["payload-20"]["weighted"]["smav"] > worlds["nominal"]["weighted"]["smav"]
    for w in worlds.values():
        t = w["tasks"]["nominal-trot"]
        assert t["slips"] == (t["friction_demand"] > (0.3 if w is worlds["friction-0.3"] else 0.7))
    vals = [w["weighted"]["smav"] for w in worlds.values()]
    assert np.mean(vals) < d["robust"]["weighted"]["smav"] <= max(vals) and d["robust"]["mode"] == "worst"
    assert_one_line_error(main, ["evaluate", "--robot", "dog-v2", "--steps", "5", "--robust", "worst"], capsys,
                          "give --scenarios with them")
    assert_one_line_error(main, ["evaluate", "--robot", "dog-v2", "--steps", "5", "--scenarios", "shove"], capsys,
                          "unknown scenario(s) shove")
    out = tmp_path / "run"
    args = ["optimize", "--robot", "dog-v2", "--steps", "30", "--tasks", "stand", "--scenarios", "nominal,payload-20",
            "--max-iter", "1", "--out", str(out), "--json"]
    assert main(args) == 0
    r = json.loads(capsys.readouterr().out)
    cfg = json.loads((out / "config.json").read_text())
    assert [s["name"] for s in cfg["spec"]["scenarios"]] == ["nominal", "payload-20"]
    assert r["final"]["friction_excess_max"] < 0 and r["final"]["slip"] == 0  # no foot slips in either world
    assert_one_line_error(main, ["optimize", "--out", str(out), "--resume", "--scenarios", "nominal"], capsys,
                          "--scenarios")


def test_a_batch_of_designs_in_the_scenarios_is_each_design_alone():
    """Objective.many rolls B designs × T tasks × S scenarios on one axis: each design's L and gradient
    are its own (value_and_grad), to round-off."""
    spec = ObjectiveSpec(metric="smav", tasks=("stand", "nominal-trot"), steps=30, scenarios=SHORT[:3],
                         robust="worst", slip_weight=10.0)
    obj = spec_objective(V2, spec, V2.defaults())
    X = np.array([[0.26], [0.3]])
    rows = obj.many(X, grad=True)
    for x, r in zip(X, rows):
        v, aux, g = obj.value_and_grad(x)
        assert r["L"] == pytest.approx(v, rel=1e-10) and r["aux"]["slip"] == pytest.approx(aux["slip"], abs=1e-14)
        np.testing.assert_allclose(r["grad"], g, rtol=1e-8)
