"""A robot from a robot file through the command line, as a user runs it (issue 27): simulate and
validate run Table I at the robot's scale as evaluate and optimize do, and a run that diverges or
falls exits with code 3 and one line saying when and why (its JSON's status says the same)."""

from __future__ import annotations

import json
from pathlib import Path

from legopt.cli import NOT_TRACKED, main
from legopt.designs import get_robot
from legopt.sim import tasks as tk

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
