"""`legopt report`: the page of a small run, opened in headless Chromium (Debian's, installed by
`make test`) through Playwright — every section there, every image loaded, no console errors,
the figures and the animation not blank and the animation moving; a killed run and a running
one render too; the animation's stick figures are MuJoCo's own body and site positions."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from legopt.cli import main
from legopt.designs import get_robot
from legopt.export import export_design
from legopt.optimize.store import RunStore
from legopt.report import frames
from legopt.report.page import SECTIONS
from legopt.sim.initial_state import solve_initial_state

CHROMIUM = Path("/usr/bin/chromium")
# 320 steps: one whole NOMINAL TROT stride at full speed (settle 0.5 s + ramp 1 s, then 0.71 s strides)
STEPS = "320"


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """A small finished run: the femur study for SMAV, two tasks, two iterations."""
    folder = tmp_path_factory.mktemp("report") / "femur"
    assert main(["optimize", "--robot", "dog-v2-femur", "--metric", "smav", "--steps", STEPS,
                 "--tasks", "stand,nominal-trot", "--max-iter", "2", "--out", str(folder)]) == 0
    return folder


def _look(page: Path) -> dict:
    """What Chromium shows of the page (tests/browser.py, in a process of its own)."""
    if not CHROMIUM.exists():
        pytest.fail(f"{CHROMIUM} is missing: `make test` installs Debian's chromium (apt-get install chromium)")
    done = subprocess.run([sys.executable, str(Path(__file__).with_name("browser.py")), str(page)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout)


def test_report_in_headless_chromium(run, tmp_path, capsys):
    out = tmp_path / "rep"
    assert main(["report", str(run), "--out", str(out), "--scenarios", "payload-10,latency-2", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    worlds = summary["runs"]["femur"]["robustness"]  # each design in each disturbed world, every task
    assert {role: {t: set(w) for t, w in tasks.items()} for role, tasks in worlds.items()} == \
        {role: {t: {"payload-10", "latency-2"} for t in ("stand", "nominal-trot")} for role in ("initial", "optimized")}
    assert summary["runs"]["femur"]["state"] == "finished" and summary["runs"]["femur"]["missing"] == []
    index = out / "index.html"
    assert Path(summary["out"]).samefile(index)
    text = index.read_text()
    assert "http://" not in text and "https://" not in text  # works offline: nothing fetched
    seen = _look(index)
    assert seen["problems"] == []  # no console errors or warnings, no failed request
    assert set(seen["sections"]) == set(SECTIONS)
    alts = {i["alt"] for i in seen["images"]}
    assert {"convergence of femur", "leg drawings", "stride integrands of femur", "tracking of femur"} <= alts
    assert all(i["loaded"] and i["width"] > 100 and i["ink"] > 0.01 for i in seen["images"]), seen["images"]
    assert seen["missing_notes"] == 0
    for row in ("SMAV, legopt", "PQ, MuJoCo", "PZR, MuJoCo", "p1"):  # Table II in both engines
        assert row in seen["sections"]["comparison"]
    for world in ("nominal", "payload-10", "latency-2"):
        assert world in seen["sections"]["robustness"]
    # the animation: both designs in both engines on every task, drawn, and moving
    assert set(seen["canvas"]) == {f"{t}|{e}" for t in ("stand", "nominal-trot") for e in ("legopt", "MuJoCo")}
    assert all(v > 0.02 for v in seen["canvas"].values()), seen["canvas"]
    assert seen["moves"], "the animation does not move"
    assert all(set(c) == {"initial|legopt", "initial|MuJoCo", "optimized|legopt", "optimized|MuJoCo"}
               for c in seen["clips"]["femur"].values()) and set(seen["clips"]["femur"]) == {"stand", "nominal-trot"}


def test_killed_and_running_runs_render(run, tmp_path, capsys):
    killed = tmp_path / "killed"
    shutil.copytree(run, killed)
    for name in ("result.json", "design.json", "design.xml"):
        (killed / name).unlink()
    lines = (killed / "iterations.jsonl").read_text().splitlines()
    (killed / "iterations.jsonl").write_text("\n".join(lines[:2]) + "\n")
    with open(killed / "evaluations.jsonl", "a") as f:
        f.write('{"n": 99, "z": [0.')  # torn by the kill
    assert main(["report", str(killed), "--out", str(tmp_path / "rk"), "--no-mujoco", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)["runs"]["killed"]
    assert r["state"] == "stopped" and r["shown_as_optimized"] == "best so far (iteration 1)"
    assert any("--resume" in m for m in r["missing"]) and any("--no-mujoco" in m for m in r["missing"])
    text = (tmp_path / "rk" / "index.html").read_text()
    assert "stopped" in text and "best so far (iteration 1)" in text

    # a run going on now (another process holds its folder) that has logged nothing yet
    going = tmp_path / "going"
    going.mkdir()
    shutil.copy(run / "config.json", going / "config.json")
    with RunStore(going).lock():
        assert main(["report", str(going), "--out", str(tmp_path / "rg"), "--no-mujoco", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)["runs"]["going"]
    assert r["state"] == "running" and r["shown_as_optimized"] == "none yet"
    seen = _look(tmp_path / "rg" / "index.html")
    assert seen["problems"] == [] and seen["missing_notes"] >= 1 and "still running" in seen["sections"]["status"]


def test_bad_report_inputs_are_one_line(run, tmp_path, capsys):
    assert main(["report", str(tmp_path / "nothing"), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not a folder" in err
    assert not (tmp_path / "r").exists()
    assert main(["report", str(run), "--out", "/proc/report"]) == 2
    assert "cannot" in capsys.readouterr().err


def test_multi_start_folder_without_its_runs_is_one_line(tmp_path, capsys):
    ms = tmp_path / "ms"
    ms.mkdir()
    (ms / "starts.json").write_text(json.dumps({"k": 1, "method": "lhs", "seed": 0, "starts": [{"name": "start-01"}]}))
    assert main(["report", str(ms), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no start's run folder" in err and "start-01/config.json" in err
    (ms / "starts.json").write_text("{")
    assert main(["report", str(ms), "--out", str(tmp_path / "r")]) == 2
    assert "not a multi-start index" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()


def test_stick_figures_are_mujocos_bodies_and_sites():
    """The animation's points (our kinematics) equal MuJoCo's xpos and site_xpos on the exported MJCF."""
    robot = get_robot("dog-v3")
    p = robot.defaults()
    m = mujoco.MjModel.from_xml_string(export_design(robot, p))
    d = mujoco.MjData(m)
    rng = np.random.default_rng(7)
    q0 = np.asarray(solve_initial_state(robot, p).q0)
    qs = np.stack([q0 + np.concatenate([rng.normal(0, 0.05, 3), np.zeros(4), rng.normal(0, 0.1, len(q0) - 7)])
                   for _ in range(3)])
    topo = robot.topology
    got = np.asarray(frames.frames(robot, p, qs, every=1)["points"]) * 1e-3
    for k, q in enumerate(qs):
        d.qpos[:] = q
        mujoco.mj_kinematics(m, d)
        for b, name in enumerate(topo.body_names):
            if b:
                want = d.xpos[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)]
                assert np.abs(got[k, b] - want).max() <= 5e-4, name  # whole millimetres
        for s, name in enumerate(topo.site_names):
            want = d.site_xpos[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, name)]
            assert np.abs(got[k, topo.nb + s] - want).max() <= 5e-4, name
