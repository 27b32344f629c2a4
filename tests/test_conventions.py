"""Dog V3 conventions (designs/dog_v3.py `Convention`): what the paper leaves open, as named variants."""

import json

import mujoco
import numpy as np
import pytest

from legopt.cli import main
from legopt.designs import DOG_V3, get_robot
from legopt.designs.dog_v3 import M0, Convention, hind_leg_geometry
from legopt.errors import DesignError, InfeasibleDesignError
from legopt.model import dynamics as dyn
from legopt.sim.initial_state import solve_initial_state


def test_names_round_trip_and_the_default_is_dog_v3():
    assert get_robot("dog-v3:levers=front,mass=links") is DOG_V3  # only what differs names a variant
    r = get_robot("dog-v3:lower=crossed,xi=backward-up")
    assert r.name == "dog-v3:xi=backward-up,lower=crossed" and get_robot(r.name) is r
    assert r.presets == DOG_V3.presets and r.names == DOG_V3.names


@pytest.mark.parametrize("name, culprit", [("dog-v3:xi=sideways", "xi='sideways'"),
                                           ("dog-v3:spring=on", "spring=on"), ("dog-v3:lower", "lower")])
def test_a_bad_convention_names_the_culprit(name, culprit, capsys):
    with pytest.raises(DesignError, match="valid|expected") as e:
        get_robot(name)
    assert culprit in str(e.value)
    assert main(["info", "--robot", name]) == 2  # the command: one line, exit 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and culprit in err[0]


def test_xi_readings_are_the_default_at_another_angle():
    """ξ's zero and sense only re-map the angle: forward-down at ξ is the default at −ξ, backward-up
    at π − ξ, backward-down at π + ξ (the ground link H→T, and nothing else, moves)."""
    p = DOG_V3.vector(DOG_V3.presets["V3-PQ"])
    xi = DOG_V3.names.index("xi")
    for reading, angle in (("forward-down", -p[xi]), ("backward-up", np.pi - p[xi]), ("backward-down", np.pi + p[xi])):
        q = p.copy()
        q[xi] = angle
        a, b = get_robot(f"dog-v3:xi={reading}").build(p), DOG_V3.build(q)
        crank = DOG_V3.topology.body_names.index("HL_crank")
        ta, tb = (np.array([g.joint_polar[crank, 0] * np.cos(g.joint_polar[crank, 1]),
                            g.joint_polar[crank, 0] * np.sin(g.joint_polar[crank, 1])]) for g in (a, b))
        np.testing.assert_allclose(ta, tb, atol=1e-12)
        np.testing.assert_allclose(np.asarray(a.site_polar), np.asarray(b.site_polar), atol=0)


def test_lever_side_and_mass_placement():
    p = DOG_V3.vector(DOG_V3.presets["V3-SMAV"])
    ankle = lambda conv: hind_leg_geometry("HL", p, conv)[1][1][1]  # noqa: E731 — the ankle lever's angle in the foot frame
    assert float(ankle(Convention(levers="back"))) == pytest.approx(float(ankle(Convention())) - np.pi)
    assert float(ankle(Convention(levers="inline"))) == pytest.approx(np.pi / 2)  # −π/2 + π: along the foot, up
    for mass in ("links", "fixed", "hip"):
        bodies = hind_leg_geometry("HL", p, Convention(mass=mass))[0]
        assert float(sum(b.mass for b in bodies)) == pytest.approx(M0, abs=1e-5)  # the leg keeps M0 (+ the HAA link's 1e-6 kg)
    # "fixed": each centre of mass where it is at the default design, not at the current link's middle
    short = p.copy()
    short[DOG_V3.names.index("a3")] = 0.15
    femur = lambda conv: float(hind_leg_geometry("HL", short, conv)[0][1].com[2])  # noqa: E731
    assert femur(Convention()) == pytest.approx(-0.075) and femur(Convention(mass="fixed")) == pytest.approx(-0.10)


def _modes(robot, p):
    geom = robot.build(p)
    q0 = np.asarray(solve_initial_state(robot, p).q0)
    kin = dyn.kinematics(robot.topology, geom, q0)
    return robot.assembly_modes(robot.topology, np.asarray(kin.p), np.asarray(dyn.site_positions(robot.topology, geom, q0, kin)))


def test_crossed_modes_assemble_on_the_other_branch():
    p = DOG_V3.vector(DOG_V3.presets["V3-SMAV"])
    default, crossed = _modes(DOG_V3, p), _modes(get_robot("dog-v3:upper=crossed"), p)
    for leg in ("HL", "HR"):
        assert crossed[f"{leg}_upper_five_bar"] == -default[f"{leg}_upper_five_bar"]
        assert crossed[f"{leg}_lower_four_bar"] == default[f"{leg}_lower_four_bar"]
    # a crossed pantograph turns the foot up: with it V3-SMAV's foot reaches 0.435 m below the hip, not 0.46
    with pytest.raises(InfeasibleDesignError):
        solve_initial_state(get_robot("dog-v3:lower=crossed"), p)


def test_cli_exports_a_convention_that_mujoco_assembles(tmp_path, capsys):
    """`legopt export --robot dog-v3:…`: the MJCF names the convention and its keyframe closes every loop."""
    name = "dog-v3:xi=backward-down,upper=crossed,levers=inline,mass=hip"
    out = tmp_path / "v3.xml"
    assert main(["export", "--robot", name, "--design", "paper:V3-SMAV", "--out", str(out)]) == 0
    m = mujoco.MjModel.from_xml_string(out.read_text())
    assert f'model="{name}"' in out.read_text()
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    mujoco.mj_forward(m, d)
    site = lambda n: d.site_xpos[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, n)]  # noqa: E731
    for leg in ("HL", "HR"):  # each loop's cut: the coupler's end on its lever's tip
        assert np.linalg.norm(site(f"{leg}_upper_coupler_end") - site(f"{leg}_knee_lever")) < 1e-8
        assert np.linalg.norm(site(f"{leg}_lower_coupler_end") - site(f"{leg}_ankle_lever")) < 1e-8
    capsys.readouterr()
    assert main(["info", "--robot", name, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["closure_residual_m"] <= 1e-10
