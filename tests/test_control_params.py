"""Control parameters as design variables (issue 20, sim/control.py): exact gradients with respect to
the stride period, duty factor, swing height, Raibert gain and a WBC task weight against central
differences on a reduced horizon, in all three modes; and the CLI and run folders carrying them."""

import json

import numpy as np
import pytest

from helpers import assert_one_line_error, central_difference
from legopt.cli import main
from legopt.control import planner as pl
from legopt.designs import get_robot
from legopt.errors import ConfigError
from legopt.optimize.objective import ObjectiveSpec, spec_objective
from legopt.sim import control as ctl

CONTROL = ("stride_period", "duty_factor", "swing_height", "raibert_gain", "w_swing")
SPEC = ObjectiveSpec(steps=100, tasks=("stand", "nominal-trot"), gait=pl.GaitConfig(settle_time=0.1, ramp_time=0.4))


def test_control_parameters_extend_the_robot():
    base = get_robot("dog-v2")
    robot = ctl.with_control(base, CONTROL, SPEC.tasks, SPEC.gait)
    assert robot.names == base.names + CONTROL and robot.control == CONTROL and robot.mechanical is base
    assert ctl.with_control(base, CONTROL, SPEC.tasks, SPEC.gait) is robot  # one object: one compilation
    p = robot.defaults()
    np.testing.assert_array_equal(p[-5:], [SPEC.gait.stride_period, SPEC.gait.duty_factor, SPEC.gait.swing_height,
                                           SPEC.gait.raibert_gain, 1.0])
    # at their defaults the control parameters change nothing: value, every metric, and the gradient
    # with respect to the mechanics (the compiled objectives are the gradient test's)
    La, aux_a, ga = spec_objective(base, SPEC, base.defaults()).value_and_grad(base.defaults())
    Lb, aux_b, gb = spec_objective(robot, SPEC, p, fixed=CONTROL).value_and_grad(p[:-5])
    # equal in exact arithmetic; constants and traced parameters compile to different programs
    np.testing.assert_allclose([Lb, *(aux_b[k] for k in ("smav", "pq", "pzr"))],
                               [La, *(aux_a[k] for k in ("smav", "pq", "pzr"))], rtol=1e-12, atol=0)
    np.testing.assert_allclose(gb, ga, rtol=1e-10, atol=0)


@pytest.mark.parametrize("names, culprit", [
    (("stride",), "unknown control parameter 'stride'"),
    (("power-trot.stride_period",), "no task 'power-trot' in the set"),
    (("stand.w_swing",), "the WBC weights apply to every task"),
])
def test_bad_control_parameters(names, culprit):
    with pytest.raises(ConfigError, match=culprit.replace("(", r"\(")):
        ctl.with_control(get_robot("dog-v2"), names, SPEC.tasks)


def test_control_gradients_match_central_differences():
    """All three metrics' gradients (reverse and forward) w.r.t. the control parameters equal central
    differences; the contact flags do not move for steps this small (a switch would need to cross a step)."""
    robot = ctl.with_control(get_robot("dog-v2"), CONTROL, SPEC.tasks, SPEC.gait)
    p = robot.defaults()
    obj = spec_objective(robot, SPEC, p, fixed=robot.mechanical.names)
    assert obj.free == CONTROL
    x = p[-5:]
    # one set of central differences serves the three metrics: L is each one's value (−PQ for PQ;
    # Dog V2 has no closed chains, so no barrier)
    sense = {"smav": 1.0, "pq": -1.0, "pzr": 1.0}
    aux_fd = central_difference(lambda z: np.array([s * obj.value(z)[1][m] for m, s in sense.items()]), x, 1e-6)
    for fd, metric in zip(aux_fd, sense):
        o = spec_objective(robot, ObjectiveSpec(**{**SPEC.__dict__, "metric": metric}), p, robot.mechanical.names)
        _, _, g_rev = o.value_and_grad(x, "reverse")
        _, _, g_fwd = o.value_and_grad(x, "forward")
        np.testing.assert_allclose(g_fwd, g_rev, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(g_rev, fd, rtol=2e-5, atol=1e-7 * np.abs(fd).max())
        assert np.all(np.abs(g_rev) > 0), metric  # every parameter moves the metric


def test_codesign_run_folder(tmp_path, capsys):
    """optimize --control writes the control parameters into config.json and design.json; evaluate on that
    design.json appends them again without --control; --resume with another --control is refused."""
    out = tmp_path / "run"
    argv = ["optimize", "--robot", "dog-v2", "--metric", "pzr", "--tasks", "nominal-trot", "--steps", "90",
            "--control", "stride_period,swing_height", "--max-iter", "1", "--out", str(out), "--json"]
    assert main(argv) == 0
    capsys.readouterr()
    cfg = json.loads((out / "config.json").read_text())
    design = json.loads((out / "design.json").read_text())
    assert cfg["control"] == ["stride_period", "swing_height"] and "stride_period" in design["params"]
    assert main(["evaluate", "--robot", "dog-v2", "--design", str(out / "design.json"), "--tasks", "nominal-trot",
                 "--steps", "90", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["params"]["stride_period"] == design["params"]["stride_period"]
    assert_one_line_error(main, argv[:-3] + ["--control", "raibert_gain", "--out", str(out), "--resume"], capsys,
                          "--control raibert_gain")
