"""`legopt robot init` (issue 27, item 1) through the command line: a drafted robot file that loads,
stands and holds the URDF's own mass; what it found and guessed, said; a model it cannot read as a
quadruped refused in one line; and the robot-file keys it relies on ([feet] offset, balance_inertia)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from legopt.cli import main
from legopt.designs.robot_file import load_robot_file, model_of

from helpers import refused, urdf_mass

R = "example-robot-data:robots/"
GO2 = R + "go2_description/urdf/go2.urdf"
ANYMAL_C = R + "anymal_c_simple_description/urdf/anymal.urdf"
HYQ = R + "hyq_description/robots/hyq_no_sensors.urdf"


def _init(capsys, model, out, *extra):
    assert main(["robot", "init", model, "--out", str(out), "--json", *extra]) == 0, capsys.readouterr().err
    return json.loads(capsys.readouterr().out)


def test_go2_drafted_stands_with_the_files_mass(tmp_path, capsys):
    d = _init(capsys, GO2, tmp_path / "go2.toml")
    robot = load_robot_file(tmp_path / "go2.toml")
    assert robot.topology.site_names[robot.topology.feet[0]] == "FL_foot" and robot.topology.legs == ("FL", "FR", "HL", "HR")
    assert [p.name for p in robot.parameters] == ["thigh_front", "calf_front", "thigh_hind", "calf_hind"]
    assert np.allclose(robot.defaults(), 0.213, atol=5e-4)  # the Go2's 0.213 m thigh and calf
    urdf = urdf_mass(model_of(tmp_path / "go2.toml"))
    assert abs(d["total_mass_kg"] - urdf) <= 1e-9 * urdf and d["stance_residual"] < 1e-9
    assert any("torque limits 23.7, 45.43" in line for line in d["found"])  # the URDF's efforts
    assert any(line.startswith("[feet] radius") for line in d["guessed"])  # its feet are meshes: a guess, said
    assert any("knees FL back" in line for line in d["guessed"])
    # the text a person reads says the same
    assert main(["robot", "init", GO2, "--out", str(tmp_path / "go2.toml"), "--force"]) == 0
    text = capsys.readouterr().out
    assert text.startswith(f"wrote {tmp_path / 'go2.toml'}: robot go2") and "guessed: [feet] radius" in text


def test_a_foot_sphere_off_its_frame_and_a_placeholder_inertia(tmp_path, capsys):
    """ANYmal C: its feet's spheres sit 22.5 mm above the foot frames ([feet] offset), and a link's inertia
    is not positive definite (balance_inertia = true, said); mass still the file's."""
    d = _init(capsys, ANYMAL_C, tmp_path / "anymal_c.toml")
    text = (tmp_path / "anymal_c.toml").read_text()
    assert "balance_inertia = true" in text and "offset = [0, 0, 0.0225]" in text and "radius = 0.03\n" in text
    assert any("hatch" in line for line in d["guessed"])
    robot = load_robot_file(tmp_path / "anymal_c.toml")
    urdf = urdf_mass(model_of(tmp_path / "anymal_c.toml"))
    assert abs(d["total_mass_kg"] - urdf) <= 1e-9 * urdf
    # the foot point is the sphere's centre: 22.5 mm above where the file's LF_FOOT frame is
    plain = tmp_path / "plain.toml"
    plain.write_text(text.replace("offset = [0, 0, 0.0225]\n", ""))
    foot = robot.topology.feet[0]

    def xz(r):  # the foot site in its body's x–z plane (site_polar: length, angle, y)
        length, angle, _ = np.asarray(r.build(r.defaults()).site_polar)[foot]
        return np.array([length * np.cos(angle), length * np.sin(angle)])

    assert np.allclose(xz(robot) - xz(load_robot_file(plain)), [0.0, 0.0225], atol=1e-12)


def test_knees_follow_the_joint_ranges(tmp_path, capsys):
    """HyQ's hind knees can only bend forward (range 0.35–2.44 rad): the draft says so and stands."""
    d = _init(capsys, HYQ, tmp_path / "hyq.toml")
    assert any("HL forward, HR forward" in line and "FL back" in line for line in d["guessed"])


def test_an_mjcf_too(tmp_path, capsys):
    """Dog V2's exported MJCF (sites for feet, actuators with force ranges) drafts a robot of its mass."""
    assert main(["export", "--robot", "dog-v2", "--out", str(tmp_path / "dog.xml")]) == 0
    capsys.readouterr()
    d = _init(capsys, str(tmp_path / "dog.xml"), tmp_path / "dog.toml")
    assert 'model = "dog.xml"' in (tmp_path / "dog.toml").read_text()  # relative to the robot file
    assert any("FL: FL_HAA → FL_HFE → FL_KFE → FL_foot" in line for line in d["found"])
    assert any("torque limits 60 N m" in line for line in d["found"]) and d["file_mass_kg"] is None
    assert main(["info", "--robot", "dog-v2", "--json"]) == 0
    assert abs(d["total_mass_kg"] - json.loads(capsys.readouterr().out)["total_mass_kg"]) < 1e-9


@pytest.mark.parametrize("model, culprit", [
    (R + "ur_description/urdf/ur5_robot.urdf", "1 limb(s) hang from the base (shoulder_link)"),
    (R + "b1_description/urdf/b1-z1.urdf", "5 limb(s) hang from the base"),
    (R + "quadruped_description/urdf/quadruped.urdf", "faces +x"),
    (R + "centauro_description/urdf/centauro.urdf", "branches at torso_2"),
])
def test_what_is_not_a_quadruped_gets_one_line(tmp_path, capsys, model, culprit):
    refused(["robot", "init", model, "--out", str(tmp_path / "x.toml")], tmp_path, capsys, culprit)


def test_an_existing_file_is_kept(tmp_path, capsys):
    f = tmp_path / "mine.toml"
    f.write_text("# my edits\n")
    refused(["robot", "init", GO2, "--out", str(f)], tmp_path, capsys, "--force")
    assert f.read_text() == "# my edits\n"


def test_a_non_positive_definite_inertia_names_its_links_and_the_key(tmp_path):
    from legopt.designs.imported import read_model
    from legopt.errors import DesignError

    with pytest.raises(DesignError, match=r"link\(s\) base_link, lf_foot, .* is not positive definite.*balance_inertia = true"):
        read_model(model_of_spec(HYQ, tmp_path))
    with pytest.warns(UserWarning, match="products of inertia of base_link"):
        tree = read_model(model_of_spec(HYQ, tmp_path), balance_inertia=True)
    path = model_of_spec(HYQ, tmp_path)
    assert abs(tree.mass.sum() - urdf_mass(path)) <= 1e-9 * urdf_mass(path)


def model_of_spec(spec, tmp_path):
    f = tmp_path / "r.toml"
    f.write_text(f'model = "{spec}"\n')
    return model_of(f)
