"""The whole-body controller keeps both robots on their feet and on their references.

CI runs ~100-step rollouts with a short settling phase, so that swing phases (and the
closed chains of Dog V3 under load) are exercised; the full 508-step horizon of every
Table II design and task is the `slow` tier.
"""

from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import pytest
import qpsolvers

from legopt.control import planner as pl
from legopt.control.qp import solve_qp
from legopt.control.step import controller
from legopt.control.wbc import WBCConfig, assemble
from legopt.designs import get_robot
from legopt.errors import DesignError, InfeasibleDesignError
from legopt.model import dynamics as dyn
from legopt.model import spatial as sp
from legopt.sim import tasks as tk
from legopt.sim.evaluate import evaluate
from legopt.sim.problem import problem
from legopt.sim.initial_state import initial_state
from legopt.sim.record import Record
from legopt.sim.tasks import TASKS

SHORT_GAIT = pl.GaitConfig(settle_time=0.1, ramp_time=0.4)
WBC = WBCConfig()


def check_tracking(res, speeds=True):
    for task, d in res["tasks"].items():
        tr = d["tracking"]
        assert tr["finite"], task
        assert tr["height_error_max_m"] <= 0.02, task
        assert tr["roll_pitch_max_deg"] <= 5.0, task
        assert tr["stance_drift_max_m"] <= 0.005, task
        assert tr["loop_residual_max_m"] <= 1e-4, task
        assert tr["torque_max_Nm"] <= 60.0 + 1e-6, task
        assert tr["friction_violation_N"] <= 1e-3, task
        assert tr["swing_force_max_N"] <= 1e-6, task
        assert tr["qp_failure"] is None, (task, tr["qp_failure"])
        if speeds and "stride_speed_error_max_m_s" in tr:
            assert tr["stride_speed_error_max_m_s"] <= tr["stride_speed_tolerance_m_s"], task


@pytest.mark.parametrize("name,preset", [("dog-v2", None), ("dog-v3", "V3-PQ")])
def test_short_rollouts_all_tasks(name, preset):
    robot = get_robot(name)
    p = robot.vector(robot.presets[preset]) if preset else robot.defaults()
    res = evaluate(problem(robot, steps=100, gait=SHORT_GAIT), p)
    check_tracking(res, speeds=False)
    trot = res["tasks"]["nominal-trot"]
    contact = np.asarray(res["trajectories"].contact[list(TASKS).index("nominal-trot")])
    assert (contact == 0).any(), "the short rollout must contain swing phases"
    assert trot["metrics"]["smav"] > 0 and np.isfinite(trot["metrics"]["pq"])


def controller_qps(robot, p, n=4, seed=0):
    """QPs of the controller at perturbed stance states with stance and swing feet."""
    rng = np.random.default_rng(seed)
    topo, geom = robot.topology, robot.build(p)
    q0, _ = initial_state(robot, jnp.asarray(p), jnp.asarray(robot.initial_guess(p)))
    pb = problem(robot, ("nominal-trot",))
    spec = jax.tree_util.tree_map(lambda a: a[0], pb.refs)
    ctrl = controller(pb, geom, spec, jnp.asarray(q0[:3]))
    out = []
    for k in range(n):
        q = np.asarray(q0).copy()
        q[7:] += 0.03 * rng.normal(size=topo.nj)
        u = 0.3 * rng.normal(size=topo.nv)
        D = dyn.dynamics(topo, geom, jnp.asarray(q), jnp.asarray(u))
        base = pl.base_reference(0.9, spec, pl.GaitConfig(), jnp.asarray(q0[:3]))
        contact = jnp.array([[0.0, 1.0, 1.0, 0.0], [1.0, 0.0, 0.0, 1.0], [1.0, 1.0, 1.0, 1.0]][k % 3])  # trot, stand
        tg = pl.Targets(base, D.feet_pos + 0.01 * rng.normal(size=(4, 3)), jnp.zeros((4, 3)), jnp.zeros((4, 3)), contact,
                        jnp.zeros(4))
        R = sp.quat_to_rot(jnp.asarray(q[3:7]))
        out.append(assemble(ctrl, jnp.asarray(q), jnp.asarray(u), D, R, tg))
    return out


SOLO8 = str(Path(__file__).resolve().parents[1] / "robots" / "zoo" / "solo8.toml")


@pytest.mark.parametrize("name,preset", [("dog-v2", None), ("dog-v3", "V3-SMAV"), (SOLO8, None)],
                         ids=["dog-v2", "dog-v3", "solo8"])
def test_controller_qp_matches_independent_solver(name, preset):
    robot = get_robot(name)
    p = robot.vector(robot.presets[preset]) if preset else robot.defaults()
    for qp in controller_qps(robot, p):
        Q, c, A, b, G, l = (np.asarray(a) for a in qp)
        assert np.linalg.matrix_rank(A) == A.shape[0]  # what the interior point's null-space method needs
        ref = qpsolvers.solve_qp(Q, c, G, l, A, b, solver="clarabel", tol_gap_abs=1e-12, tol_gap_rel=1e-12,
                                 tol_feas=1e-12)  # (at 1e-10 its solution of Dog V3's QP is off by 1.7e-3: measured)
        assert ref is not None
        sol = solve_qp(qp, iterations=40, kappa=1e-11)
        scale = max(1.0, np.abs(ref).max())
        assert np.abs(np.asarray(sol.z) - ref).max() <= 1e-6 * scale
        # the controller's own relaxed barrier (kappa) stays close to the exact optimum
        sol_ctrl = solve_qp(qp, iterations=WBC.qp_iterations, kappa=WBC.qp_kappa)
        assert float(sol_ctrl.primal_residual) <= 1e-8
        assert np.abs(np.asarray(sol_ctrl.z) - ref).max() <= 1e-2 * scale


def test_planar_legs_get_a_slack_along_their_normal():
    """Solo-8's legs turn about y alone: each stance foot may slip along y (one slack each), so four feet
    on the ground do not overdetermine the base's lateral motion; Dog V2's legs have a hip roll: no slack."""
    solo, dog = get_robot(SOLO8), get_robot("dog-v2")
    assert [abs(a[1]) if a else None for a in solo.topology.plane_normals] == [1.0] * 4
    assert dog.topology.plane_normals == (None,) * 4
    for robot, slack in ((solo, 4), (dog, 0)):
        topo = robot.topology
        qp = controller_qps(robot, robot.defaults(), n=1)[0]
        assert qp.Q.shape[0] == topo.nv + topo.nu_act + 3 * len(topo.feet) + 2 * len(topo.loops) + slack


def test_qp_failure_is_reported_not_silent():
    """A design whose hind leg fails on CROUCHED TROT: the first bad QP step is named."""
    robot = get_robot("dog-v3")
    res = evaluate(problem(robot, ("crouched-trot",), 120), robot.vector(robot.presets["paper:V3-SMAV+"]))
    fail = res["tasks"]["crouched-trot"]["tracking"]["qp_failure"]
    # (the window brackets the failure inside the trot; its exact step is one rounding path's)
    assert fail is not None and 60 < fail["step"] < 120 and fail["primal_residual"] > 1e-6


def test_unknown_task_is_refused_by_name():
    from legopt.cli import main

    with pytest.raises(ValueError, match="stand, crouched-trot, nominal-trot, power-trot"):
        tk.task("gallop")
    assert main(["simulate", "--robot", "dog-v2", "--task", "gallop"]) == 2


def test_infeasible_design_refused_before_simulation():
    robot = get_robot("dog-v3")
    with pytest.raises(InfeasibleDesignError, match="upper_five_bar"):
        evaluate(problem(robot, steps=10), robot.vector({"a1": 0.02, "a5": 0.05}))
    with pytest.raises(DesignError):
        evaluate(problem(robot, steps=10), np.full(10, 9.0))


def test_simulate_cli_writes_mujoco_convention_npz(tmp_path, capsys):
    from legopt.cli import main

    out = tmp_path / "traj.npz"
    # 120 steps: the horizon of test_qp_failure's rollout, compiled once
    assert main(["simulate", "--robot", "dog-v3", "--task", "stand", "--steps", "120", "--save", str(out)]) == 0
    d = np.load(out)
    assert set(d.files) == set(Record._fields)  # the record validate --save writes too
    assert d["loop_cond"].shape == (120, 4) and np.all(d["loop_cond"] >= 1.0)  # Dog V3's four closed chains
    assert d["q"].shape == (120, 27) and d["u"].shape == (120, 26) and d["tau"].shape == (120, 12)
    assert d["feet_pos"].shape == (120, 4, 3)
    assert np.allclose(np.linalg.norm(d["q"][:, 3:7], axis=1), 1.0)  # qpos quaternion (w, x, y, z)
    assert (tmp_path / "traj.png").stat().st_size > 10_000


@pytest.mark.slow
@pytest.mark.parametrize("name,preset", [("dog-v2", None), ("dog-v3", "V3-SMAV+"), ("dog-v3", "V3-SMAV"),
                                         ("dog-v3", "V3-PQ"), ("dog-v3", "V3-PZR+")])
def test_full_horizon_all_tasks(name, preset):
    robot = get_robot(name)
    p = robot.vector(robot.presets[preset]) if preset else robot.defaults()
    check_tracking(evaluate(problem(robot), p))
