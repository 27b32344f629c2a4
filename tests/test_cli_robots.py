"""A robot from a robot file through the command line, as a user runs it (issue 27): simulate and
validate run Table I at the robot's scale as evaluate and optimize do, and a run that diverges or
falls exits with code 3 and one line saying when and why (its JSON's status says the same)."""

from __future__ import annotations

import json
from pathlib import Path

from legopt.cli import NOT_TRACKED, main
from legopt.designs import get_robot
from legopt.sim import tasks as tk

from helpers import urdf_mass

GO2 = str(Path(__file__).resolve().parents[1] / "robots" / "go2.toml")
STEPS = "120"  # past the settle (0.5 s) where a fall counts, and past step 82, where the Go2 at Dog V2's size diverged


def _json(capsys):
    return json.loads(capsys.readouterr().out, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))


def test_simulate_and_validate_run_at_the_robots_scale(capsys):
    go2 = get_robot(GO2)
    stand = tk.task("stand", go2)
    assert stand.height == go2.nominal_height == 0.32  # (Table I's 0.48 m, scaled)
    assert main(["simulate", "--robot", GO2, "--task", "stand", "--steps", STEPS, "--json"]) == 0
    sim = _json(capsys)
    assert sim["status"] == "tracked" and sim["tracking"]["height_error_max_m"] < 1e-3
    assert main(["validate", "--robot", GO2, "--task", "stand", "--steps", STEPS, "--json"]) == 0
    val = _json(capsys)
    assert val["status"] == "tracked" and not val["tasks"]["stand"]["fell"]
    assert abs(val["tasks"]["stand"]["tracking"]["height_error_max_m"]) < 0.02


def test_a_run_that_does_not_track_exits_3(tmp_path, capsys):
    """The Go2 asked to stand at Dog V2's 0.48 m (a task file's numbers are absolute): its QP stops
    converging; simulate prints its figures, then one line, and exits 3."""
    f = tmp_path / "tall.toml"
    f.write_text('[[task]]\nname = "tall"\ngait = "stand"\nheight = 0.48\n')
    code = main(["simulate", "--robot", GO2, "--tasks", str(f), "--steps", STEPS, "--json"])
    captured = capsys.readouterr()
    d = json.loads(captured.out)
    assert code == NOT_TRACKED == 3 and d["status"] in ("diverged", "fell"), d.get("status")
    line = captured.err.strip().splitlines()[-1]
    assert line.startswith("legopt simulate: the simulation did not track: tall diverged: its ") and (
        "from step" in line or "at step" in line), line
    assert d["status_reason"] in line


def _go2_urdf(tmp_path, name, edit) -> Path:
    """The Go2's URDF with the link `name` edited by `edit(link)`."""
    import xml.etree.ElementTree as ET

    from legopt.designs.robot_file import model_of

    src = model_of(GO2)
    root = ET.parse(src).getroot()
    package = next(a for a in src.parents if a.name == "example-robot-data")
    for mesh in root.iter("mesh"):  # (the meshes stay where the package has them)
        mesh.set("filename", str(package / mesh.get("filename").removeprefix("package://example-robot-data/")))
    edit(next(link for link in root.findall("link") if link.get("name") == name))
    urdf = tmp_path / "go2.urdf"
    urdf.write_text(ET.tostring(root, encoding="unicode"))
    return urdf


def _robot_file(tmp_path, urdf, extra=""):
    f = tmp_path / "robot.toml"
    f.write_text(extra + Path(GO2).read_text().replace('"example-robot-data:robots/go2_description/urdf/go2.urdf"',
                                                       f'"{urdf}"'))
    return str(f)


def test_a_link_without_inertial_is_massless(tmp_path, capsys):
    """MuJoCo's URDF default gives such a link the mass of its collision geoms; legopt keeps the file's."""
    import xml.etree.ElementTree as ET

    def strip(link):
        link.remove(link.find("inertial"))
        c = ET.SubElement(link, "collision")
        ET.SubElement(ET.SubElement(c, "geometry"), "box", size="0.04 0.04 0.2")

    urdf = _go2_urdf(tmp_path, "FL_calf_rotor", strip)  # a link welded to the thigh
    robot = _robot_file(tmp_path, urdf)
    assert main(["info", "--robot", robot, "--json"]) == 0
    d = _json(capsys)
    assert abs(d["total_mass_kg"] - urdf_mass(urdf)) <= 1e-9 * urdf_mass(urdf)
    assert abs(d["file_mass_kg"] - d["total_mass_kg"]) <= 1e-9 * d["total_mass_kg"]
    thigh = d["body_masses_kg"]
    assert abs(thigh["FR_thigh"] - thigh["FL_thigh"] - 0.089) < 1e-12  # the rotor's mass, absent on the left
    extra = tmp_path / "geoms"
    extra.mkdir()
    assert main(["info", "--robot", _robot_file(extra, urdf, "inertia_from_geoms = true\n"), "--json"]) == 0
    assert _json(capsys)["total_mass_kg"] > urdf_mass(urdf) + 0.1  # the box's 0.32 L of MuJoCo's 1000 kg/m³


def test_an_inertia_mujoco_refuses_names_the_key_that_fixes_it(tmp_path, capsys):
    def lopsided(link):
        inertia = link.find("inertial/inertia")
        inertia.set("ixx", "1e-5"), inertia.set("iyy", "1e-5"), inertia.set("izz", "0.01")

    urdf = _go2_urdf(tmp_path, "FL_calf", lopsided)
    robot = _robot_file(tmp_path, urdf)
    assert main(["info", "--robot", robot]) == 2
    line = capsys.readouterr().err.strip()
    assert "\n" not in line and "does not compile: " in line and "A + B >= C" in line.replace("A+B>=C", "A + B >= C")
    assert "balance_inertia = true" in line
    fixed = tmp_path / "fixed"
    fixed.mkdir()
    assert main(["info", "--robot", _robot_file(fixed, urdf, "balance_inertia = true\n"), "--json"]) == 0
    capsys.readouterr()
