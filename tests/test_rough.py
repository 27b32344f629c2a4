"""Rough ground (issue 32, deliverable 1 for a heightfield): the field the planner sees against MuJoCo's
hfield, the base's reference over it, the refusals, tasks/rough.toml through the command line in both
engines, and exact gradients over it."""

import json
from dataclasses import replace
from pathlib import Path

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from helpers import assert_one_line_error
from legopt.cli import main
from legopt.control import planner as pl
from legopt.control.wbc import WBCConfig, friction_pyramid
from legopt.designs import get_robot
from legopt.errors import ConfigError
from legopt.optimize.objective import FD_STEP
from legopt.sim import tasks as tk
from legopt.sim import terrain
from legopt.sim.evaluate import evaluate
from legopt.sim.problem import problem

ROUGH = Path(__file__).parent.parent / "tasks" / "rough.toml"
ROBOTS = Path(__file__).parent.parent / "robots"


def _rough(height=0.015, wavelength=0.8, seed=1, at=0.5, **kw):
    return tk.Task("r", None, 0.4, "trot", 1.0, rough_height=height, rough_wavelength=wavelength, rough_seed=seed,
                   rough_at=at, **kw)


def test_the_field_is_mujocos_hfield(tmp_path, capsys):
    """`legopt export` of a rough task holds the hfield ground_rough; cast down onto at random points, it
    is the planner's field to within its triangles' sag (≤ Σ a k² step² / 8, under 0.1 mm here), and
    exactly the start's flat ground before rough_at."""
    xml = tmp_path / "rough.xml"
    assert main(["export", "--robot", "dog-v2", "--tasks", str(ROUGH), "--task", "rough-trot", "--out", str(xml)]) == 0
    capsys.readouterr()
    m = mujoco.MjModel.from_xml_path(str(xml))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    ref = tk.reference(tk.load(ROUGH)[0], get_robot("dog-v2"))
    modes = np.asarray(ref.rough)
    sag = float(np.sum(modes[:, 0] * (modes[:, 1] ** 2 + modes[:, 2] ** 2)) * terrain.HFIELD_STEP ** 2 / 8)
    assert sag < 1e-4
    rng = np.random.default_rng(0)
    for x, y in zip(rng.uniform(-0.9, 2.5, 60), rng.uniform(0.25, 0.9, 60) * rng.choice([-1, 1], 60)):
        geomid = np.zeros(1, np.int32)
        dist = mujoco.mj_ray(m, d, np.array([x, y, 1.0]), np.array([0.0, 0.0, -1.0]), None, 1, -1, geomid)
        assert mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, geomid[0]) == "ground_rough"  # beside the robot
        h = float(pl.terrain_height(jnp.array([x, y]), ref.stairs, ref.rough, ref.rough_span))
        assert 1.0 - dist == pytest.approx(h, abs=sag + 1e-8), (x, y)
        if x < 0.5:
            assert h == 0.0


def test_field_and_base_reference():
    """The field's RMS is its rough_height (away from the fade), it is exactly 0 on flat tasks; over it the
    base rises by the mean ground under the corners of Dog V2's hips (±0.3 m, ±0.1 m), level, and its
    velocity and acceleration references are the derivatives of its position (a turning path too)."""
    robot = get_robot("dog-v2")
    t = _rough(0.02)
    x, y = np.linspace(3.0, 23.0, 801), np.linspace(-10.0, 10.0, 801)
    assert np.sqrt(np.mean(terrain.rough_grid(t, x, y) ** 2)) == pytest.approx(0.02, rel=0.1)
    flat = tk.reference(tk.task("nominal-trot"), robot)
    xy = jnp.asarray(np.random.default_rng(1).uniform(-5, 5, (50, 2)))
    assert float(jnp.abs(pl.terrain_height(xy, flat.stairs, flat.rough, flat.rough_span)).max()) == 0.0
    cfg, base0 = tk.gait_for(robot), jnp.array([0.0, 0.0, 0.48])
    for task in (t, replace(t, yaw_rate=0.3)):
        ref = tk.reference(task, robot)
        np.testing.assert_allclose(np.asarray(ref.rough_span), [0.5, 0.8, 0.3, 0.1], atol=1e-12)
        br = jax.jit(lambda s: pl.base_reference(s, ref, cfg, base0))
        eps = 1e-6
        for s in np.linspace(1.0, 4.0, 13):
            b = br(s)
            np.testing.assert_allclose((br(s + eps).pos - br(s - eps).pos) / (2 * eps), b.vel, atol=1e-7)
            np.testing.assert_allclose((br(s + eps).vel - br(s - eps).vel) / (2 * eps), b.acc, atol=1e-5)
            assert float(jnp.abs(b.rpy[:2]).max()) == 0.0
        b = br(4.0)
        c, s = np.cos(float(b.rpy[2])), np.sin(float(b.rpy[2]))
        corners = [[float(b.pos[0]) + c * dx - s * dy, float(b.pos[1]) + s * dx + c * dy]
                   for dx, dy in ((0.3, 0.1), (0.3, -0.1), (-0.3, 0.1), (-0.3, -0.1))]
        mean = float(jnp.mean(pl.rough_height(jnp.asarray(corners), ref.rough, ref.rough_span)))
        assert float(b.pos[2]) - 0.48 == pytest.approx(mean, abs=1e-12)


def test_rough_normal():
    """The friction pyramid's normal is the field's: (−∂h/∂x, −∂h/∂y, 1) normalised, the gradient of
    `rough_height` (fade included), here by central differences; exactly +z on a flat task, where the
    pyramid is the flat one."""
    robot = get_robot("dog-v2")
    ref = tk.reference(_rough(0.02, 0.5), robot)
    xy = np.random.default_rng(2).uniform([0.0, -1.0], [3.0, 1.0], (64, 2))  # across the fade too
    e = 1e-6 * np.eye(2)
    grad = np.stack([(np.asarray(pl.rough_height(jnp.asarray(xy + d), ref.rough, ref.rough_span))
                      - np.asarray(pl.rough_height(jnp.asarray(xy - d), ref.rough, ref.rough_span))) / 2e-6 for d in e], axis=1)
    n = np.concatenate([-grad, np.ones((64, 1))], axis=1)
    np.testing.assert_allclose(pl.rough_normal(jnp.asarray(xy), ref.rough, ref.rough_span),
                               n / np.linalg.norm(n, axis=1, keepdims=True), atol=1e-9)
    xy = jnp.asarray(xy)
    still = ref.rough.at[:, 0].set(0.0)  # a flat task's row in a set with rough ground: amplitudes 0
    np.testing.assert_array_equal(np.abs(pl.rough_normal(xy, still, ref.rough_span)), np.tile([0.0, 0.0, 1.0], (64, 1)))
    mu = WBCConfig().mu
    np.testing.assert_array_equal(np.abs(friction_pyramid(jnp.array([0.0, 0.0, 1.0]), mu)),
                                  [[1, 0, mu], [1, 0, mu], [0, 1, mu], [0, 1, mu], [0, 0, 1]])


def test_bad_rough_ground_is_refused(tmp_path, capsys):
    with pytest.raises(ConfigError, match=r"task r: rough_height = 0.2 m \(RMS\) must lie in \(0, 0.1\] m"):
        _rough(0.2)
    with pytest.raises(ConfigError, match="task r: rough_wavelength = 0.1 m must be ≥ 0.2 m"):
        _rough(wavelength=0.1)
    with pytest.raises(ConfigError, match="task r: rough_seed = -1 must be a whole number ≥ 0"):
        _rough(seed=-1)
    with pytest.raises(ConfigError, match="task r: rough ground lies on the flat: give it no slope"):
        _rough(slope=5.0)
    with pytest.raises(ConfigError, match=r"task r: rough_height 0.08 m at rough_wavelength 0.4 m \(seed 1\) is .*° "
                                          r"steep somewhere, steeper than 30°"):
        _rough(0.08, 0.4)
    with pytest.raises(ConfigError, match="task r: rough_at = 0.3 m puts rough ground under or behind dog-v2's front feet"):
        problem(get_robot("dog-v2"), (_rough(at=0.3),))
    f = tmp_path / "bad.toml"
    f.write_text('[[task]]\nname = "rocks"\ngait = "trot"\nrough_height = "high"\n')
    assert_one_line_error(main, ["evaluate", "--robot", "dog-v2", "--tasks", str(f), "--steps", "5"], capsys,
                          "task rocks: rough_height = 'high' is not a finite number")
    f.write_text('[[task]]\nname = "rocks"\ngait = "trot"\nrough_height = 0.01\nrough_at = 0.2\n')
    assert_one_line_error(main, ["validate", "--robot", "dog-v2", "--tasks", str(f), "--steps", "5"], capsys,
                          "task rocks: rough_at = 0.2 m puts rough ground under or behind dog-v2's front feet")


def test_rough_ground_through_the_command_line_in_both_engines(tmp_path, capsys):
    """`evaluate` and `validate --task all --save` on tasks/rough.toml (a trot and a walk over 1.5 cm RMS,
    8.7° and 9.5° at their steepest): in both engines Dog V2 runs the whole horizon tracked, every stance
    foot on the ground under it (ours: 0.15 mm, a held foot lands where the planner's ground is; MuJoCo:
    on the hfield, in its soft contact, 5 mm), the base on the field's mean under its hips, and stance
    feet over more than 1.5 cm of its heights."""
    assert main(["evaluate", "--robot", "dog-v2", "--tasks", str(ROUGH), "--json"]) == 0
    for name, r in json.loads(capsys.readouterr().out)["tasks"].items():
        f = r["tracking"]
        assert r["status"] == "tracked" and f["stance_height_error_max_m"] < 1.5e-4, (name, f)
        assert f["height_error_max_m"] < 2e-3 and f["roll_pitch_max_deg"] < 0.5, (name, f)
    assert main(["validate", "--robot", "dog-v2", "--tasks", str(ROUGH), "--task", "all", "--json",
                 "--save", str(tmp_path / "mj.npz")]) == 0
    d = json.loads(capsys.readouterr().out)
    robot = get_robot("dog-v2")
    for task in tk.load(ROUGH):
        r = d["tasks"][task.name]
        assert not r["fell"] and r["simulated"] == pytest.approx(508 * tk.H), (task.name, r["cause"])
        f = r["tracking"]
        assert f["height_error_max_m"] < 2e-3 and f["roll_pitch_max_deg"] < 1.0 and f["stance_height_error_max_m"] < 5e-3
        tr = np.load(tmp_path / f"mj_{task.name}.npz")
        ref = tk.reference(task, robot)
        ground = np.asarray(pl.terrain_height(jnp.asarray(tr["feet_pos"][..., :2]), ref.stairs, ref.rough, ref.rough_span))
        stood = ground[tr["contact"] > 0.5]
        assert np.ptp(stood) > 0.015, (stood.min(), stood.max())


@pytest.mark.slow
@pytest.mark.parametrize("robot", ["go2", "solo12"])
def test_zoo_on_rough_ground_in_both_engines(robot, tmp_path, capsys):
    """The Go2 and Solo-12 trot and walk over tasks/rough.toml at their scale (the height and the
    wavelength × k, the speed × √k: scripts/rough.py), the whole horizon, in both engines, tracked."""
    path = str(ROBOTS / f"{robot}.toml")
    k = get_robot(path).nominal_height / tk.REFERENCE_HEIGHT
    f = tmp_path / "rough.toml"
    f.write_text("".join(f'[[task]]\nname = "{t.name}"\ngait = "{t.gait}"\nspeed = {t.speed * k ** 0.5:.4f}\n'
                         f'rough_height = {t.rough_height * k:.5f}\nrough_wavelength = {t.rough_wavelength * k:.4f}\n'
                         f'rough_seed = {t.rough_seed}\n' for t in tk.load(ROUGH)))
    assert main(["evaluate", "--robot", path, "--tasks", str(f), "--json"]) == 0
    for r in json.loads(capsys.readouterr().out)["tasks"].values():
        assert r["status"] == "tracked" and r["tracking"]["stance_height_error_max_m"] < 1.5e-4
    assert main(["validate", "--robot", path, "--tasks", str(f), "--task", "all", "--json"]) == 0
    for r in json.loads(capsys.readouterr().out)["tasks"].values():
        assert not r["fell"] and r["tracking"]["height_error_max_m"] < 3e-3
        assert r["tracking"]["stance_height_error_max_m"] < 5e-3


def test_gradient_over_rough_ground_is_exact():
    """d(SMAV, PQ, PZR)/dp over rough ground (1.5 cm RMS, 0.5 m waves, fading in just ahead of the front
    feet) for Dog V3 at paper:V3-SMAV on tests/test_gradients.py's reduced horizon, trots over two fields
    whose feet stand on it, equals central differences: the field is smooth, so is the objective."""
    from test_gradients import SHORT, check_against_fd, setup

    tasks = tuple(tk.Task(n, None, 0.5, g, 1.0, rough_height=0.015, rough_wavelength=0.5, rough_seed=s, rough_at=0.32)
                  for n, g, s in (("trot-3", "trot", 3), ("trot-4", "trot", 4)))
    spec = type(SHORT)(steps=SHORT.steps, gait=SHORT.gait, tasks=tasks)
    robot, p, f = setup("dog-v3", "paper:V3-SMAV", spec)
    pb = spec.problem(robot)
    res = evaluate(pb, p)
    assert all(r["status"] == "tracked" for r in res["tasks"].values()), res["tasks"]
    tr = res["trajectories"]
    assert pb.refs.stairs is None and pb.refs.jump is None  # (none in this set: not traced)
    g = np.asarray(pl.terrain_height(tr.feet_pos[..., :2], None, pb.refs.rough[:, None, None],
                                     pb.refs.rough_span[:, None, None, :]))
    assert (np.abs(g) * (np.asarray(tr.contact) > 0.5)).max(axis=(1, 2)).min() > 2e-3  # feet on the field
    # every stance foot's ground force inside the friction pyramid on the field's normal under it (the WBC's
    # inequality; the interior point keeps it strict), though not inside the flat pyramid's
    n = np.asarray(pl.rough_normal(jnp.asarray(tr.feet_pos[..., :2]), pb.refs.rough[:, None, None],
                                   pb.refs.rough_span[:, None, None, :]))
    rows = np.asarray(friction_pyramid(jnp.asarray(n), WBCConfig().mu))  # (T, N, feet, 5, 3)
    down = np.asarray(tr.contact) > 0.5
    assert np.einsum("...kl,...l->...k", rows, np.asarray(tr.grf))[down].max() < 0.0
    tilt = np.degrees(np.arccos(n[..., 2][down]))
    assert tilt.max() > 5.0, tilt.max()  # (the field tilts the pyramids)
    J = np.asarray(jax.jit(jax.jacfwd(f))(jnp.asarray(p)))
    check_against_fd(J, jax.jit(f), p, FD_STEP)


def test_friction_checks_on_the_field_s_normal():
    """The scenarios' friction demand and slip penalty read a force against the ground's normal under the
    foot: a force along a tilted normal needs no friction, one along +z there needs tan(tilt); with +z
    normals they equal the flat ground's exactly; through a vmap, with None for flat ground, as the objective calls them."""
    from legopt.sim import scenarios as sc

    tilt = np.radians(20.0)
    n = jnp.array([[[-np.sin(tilt), 0.0, np.cos(tilt)]]])  # (N = 1, one foot, 3)
    down = jnp.ones((1, 1))
    assert float(sc.friction_demand(300.0 * n, down, n)) == pytest.approx(0.0, abs=1e-12)
    up = jnp.array([[[0.0, 0.0, 300.0]]])
    assert float(sc.friction_demand(up, down, n)) == pytest.approx(np.tan(tilt), rel=1e-12)
    assert float(sc.slip_penalty(up, down, 0.3, 300.0, n)) > 0.0 == float(sc.slip_penalty(up, down, 0.3, 300.0))
    f = jnp.asarray(np.random.default_rng(3).normal([0, 0, 100], 30, (5, 4, 3)))
    z, on = jnp.tile(jnp.array([0.0, 0.0, 1.0]), (5, 4, 1)), jnp.ones((5, 4))
    assert float(sc.friction_demand(f, on, z)) == float(sc.friction_demand(f, on))
    assert float(sc.slip_penalty(f, on, 0.2, 50.0, z)) == float(sc.slip_penalty(f, on, 0.2, 50.0))
    both = jax.vmap(sc.slip_penalty, (0, 0, 0, None, 0))
    np.testing.assert_array_equal(both(f[None], on[None], jnp.array([0.2]), 50.0, None),
                                  both(f[None], on[None], jnp.array([0.2]), 50.0, z[None]))
