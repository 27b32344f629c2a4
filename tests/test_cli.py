import json
import subprocess
import sys

import mujoco

from legopt.cli import main


def test_info_json(capsys):
    assert main(["info", "--robot", "dog-v3", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["nq"] == 27 and d["nv"] == 26 and d["actuators"] == 12 and len(d["loops"]) == 4
    assert d["closure_residual_m"] <= 1e-10
    assert set(d["bounds"]) == {"a1", "a2", "a3", "a4", "a5", "xi", "b1", "b2", "b3", "b4"}


def test_export_loads_in_mujoco(tmp_path, capsys):
    design = tmp_path / "d.json"
    design.write_text(json.dumps({"robot": "dog-v2", "params": {"p1": 0.25}}))
    out = tmp_path / "v2.xml"
    assert main(["export", "--robot", "dog-v2", "--design", str(design), "--out", str(out)]) == 0
    m = mujoco.MjModel.from_xml_string(out.read_text())
    assert m.nu == 12 and m.nkey == 1


def test_infeasible_design_is_one_line_exit_2(tmp_path):
    design = tmp_path / "bad.json"
    design.write_text(json.dumps({"robot": "dog-v3", "params": {"a1": 0.02, "a5": 0.05}}))
    r = subprocess.run([sys.executable, "-m", "legopt.cli", "info", "--design", str(design)],
                       capture_output=True, text=True)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "upper_five_bar" in lines[0] and "a1" in lines[0]


def test_unknown_robot_exit_2(capsys):
    assert main(["info", "--robot", "cat"]) == 2
    assert "valid robots: dog-v2, dog-v2-femur, dog-v3" in capsys.readouterr().err
