"""N legs (issue 29): a hexapod written for the tests (tests/robots/hexapod.xml and its robot file)
loads, stands and walks a tripod gait in both engines, through the `legopt` command as a user runs
it. Legs and feet are counted from the robot; Table I's trot is, on six legs, the tripod (gaits.py).

Measured (2026-12-21, full 508 steps): all four tasks tracked in our simulator (height error
≤ 0.07 mm) and in MuJoCo (≤ 0.97 mm, roll and pitch ≤ 0.36°), SMAV 48.1 / 49.4 N²m² at NOMINAL TROT."""

import json
from pathlib import Path

import numpy as np
import pytest

from legopt import metrics as mt
from legopt.cli import main
from legopt.sim import gaits
from legopt.sim import tasks as tk

HEXAPOD = str(Path(__file__).parent / "robots" / "hexapod.toml")
STEPS = "300"  # 2.5 s: the 0.5 s settle, then three tripod strides of 0.52 s (at the hexapod's scale)
TRIPODS = ((0, 3, 4), (1, 2, 5))  # L1 R2 L3 against R1 L2 R3


def _json(capsys):
    return json.loads(capsys.readouterr().out)


def test_the_gaits_hold_for_any_number_of_pairs():
    assert gaits.gait("trot").phase_offsets(4) == (0.0, 0.5, 0.5, 0.0)  # the diagonals
    assert gaits.gait("walk").phase_offsets(4) == (0.75, 0.25, 0.0, 0.5)  # HL, FL, HR, FR
    six = gaits.gait("trot").phase_offsets(6)
    assert {six[i] for i in TRIPODS[0]} == {0.0} and {six[i] for i in TRIPODS[1]} == {0.5}
    wave = gaits.gait("walk").phase_offsets(6)
    assert len(set(wave)) == 6  # a wave: one foot at a time


def test_hexapod_loads_with_its_six_legs(capsys):
    assert main(["info", "--robot", HEXAPOD, "--json"]) == 0
    d = _json(capsys)
    assert d["dof_per_leg"] == {leg: 3 for leg in ("L1", "R1", "L2", "R2", "L3", "R3")}
    assert d["nv"] == 24 and d["actuators"] == 18


def test_hexapod_stands_and_trots_in_our_simulator(capsys):
    assert main(["evaluate", "--robot", HEXAPOD, "--steps", STEPS, "--json"]) == 0
    d = _json(capsys)
    assert d["status"] == "tracked" and set(d["tasks"]) == set(tk.TASKS), d["status_reason"]
    for name, t in d["tasks"].items():
        assert t["tracking"]["height_error_max_m"] <= 2e-3 and t["tracking"]["roll_pitch_max_deg"] <= 2.0, name
        assert t["tracking"]["stance_height_error_max_m"] <= 1e-4, name
    assert all(d["weighted"][k] > 0 for k in ("smav", "pzr"))


def test_hexapod_walks_a_tripod(tmp_path, capsys):
    out = tmp_path / "hex.npz"
    assert main(["simulate", "--robot", HEXAPOD, "--task", "nominal-trot", "--steps", STEPS, "--save", str(out),
                 "--json"]) == 0
    d = _json(capsys)
    assert d["status"] == "tracked", d["status_reason"]
    c = np.load(out)["contact"] > 0.5  # (steps, 6) planned contact, feet in the robot file's order
    assert c.shape == (int(STEPS), 6)
    for group in TRIPODS:  # each tripod's feet step together
        assert (c[:, group] == c[:, group[:1]]).all()
    a, b = c[:, TRIPODS[0][0]], c[:, TRIPODS[1][0]]
    assert (a | b).all()  # one tripod is always down
    assert (~a).any() and (~b).any()  # and each lifts
    assert d["metrics"]["cost_of_transport"] > 0  # it travels


def test_hexapod_trots_in_mujoco(capsys):
    assert main(["validate", "--robot", HEXAPOD, "--task", "all", "--steps", STEPS, "--json"]) == 0
    d = _json(capsys)
    assert d["status"] == "tracked", d["status_reason"]
    for name, r in d["tasks"].items():
        assert not r["fell"], (name, r["cause"])
        assert r["tracking"]["height_error_max_m"] <= 5e-3 and r["tracking"]["roll_pitch_max_deg"] <= 2.0, name
        assert all(np.isfinite(r["metrics"][k]) for k in mt.PAPER), name


@pytest.mark.slow
def test_hexapod_full_horizon_in_both_engines(capsys):
    assert main(["evaluate", "--robot", HEXAPOD, "--json"]) == 0
    assert _json(capsys)["status"] == "tracked"
    assert main(["validate", "--robot", HEXAPOD, "--task", "all", "--json"]) == 0
    assert _json(capsys)["status"] == "tracked"


@pytest.mark.parametrize("edit, message", [
    (lambda s: s.replace(', "R3_foot"]', "]"), "left-right pairs"),
    (lambda s: s.replace(', "R3"]', "]"), "6 feet and 5 legs"),
    (lambda s: s.replace('legs = ["L1", "R1", "L2", "R2", "L3", "R3"]', ""), "give legs"),
])
def test_a_robot_file_with_unpaired_feet_is_refused(tmp_path, capsys, edit, message):
    src = Path(HEXAPOD)
    f = tmp_path / "hexapod.toml"
    f.write_text(edit(src.read_text()).replace('model = "hexapod.xml"', f'model = "{src.parent / "hexapod.xml"}"'))
    assert main(["info", "--robot", str(f)]) == 2
    assert message in capsys.readouterr().err
