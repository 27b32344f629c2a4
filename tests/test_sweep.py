"""`legopt sweep`: jobs on worker processes (and on a local Ray) end exactly where the same runs
made one by one end; a sweep resumes; a folder holding another run, or a bad sweep file, is
refused with one line, and the other jobs' results stay."""

from __future__ import annotations

import json
import shutil
from dataclasses import replace
from pathlib import Path

import pytest

from helpers import assert_one_line_error
from legopt.cli import main
from legopt.optimize.sweep import read_sweep, run_job, run_sweep

SWEEP = """
out = "res"
workers = 2

[defaults]
robot = "dog-v2-femur"
steps = 100
tasks = ["nominal-trot"]

[defaults.optimizer]
max_iter = 2

[grid]
metric = ["smav", "pzr"]
"""


def _final(d):
    r = d["result"]
    return r["final"]["params"], r["final"]["L"], r["evaluations"], r["iterations"]


@pytest.fixture(scope="module")
def sequential(tmp_path_factory):
    """The two jobs made one by one in this process: the reference."""
    here = tmp_path_factory.mktemp("seq")
    (here / "s.toml").write_text(SWEEP)
    jobs, _, _ = read_sweep(here / "s.toml")
    return {j.name: _final(run_job(j)) for j in jobs}


def test_workers_equal_one_by_one(tmp_path, sequential, capsys):
    f = tmp_path / "s.toml"
    f.write_text(SWEEP)
    assert main(["sweep", str(f), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [j["name"] for j in out["jobs"]] == ["smav", "pzr"] and all(j["status"] == "finished" for j in out["jobs"])
    jobs, _, _ = read_sweep(f)
    # bit for bit: the optimizer and the rollouts are deterministic, and every process here runs the same
    # compiled programs on the same machine (across machines this would need a tolerance)
    for j in jobs:
        assert _final(run_job(j)) == sequential[j.name]  # (the folder is finished: this reads it back)
    assert (tmp_path / "res" / "table.txt").read_text().count("→") >= 2
    summary = json.loads((tmp_path / "res" / "sweep.json").read_text())
    assert {j["name"]: j["status"] for j in summary["jobs"]} == {"smav": "finished", "pzr": "finished"}



def test_resume_after_kill_and_conflicting_folder(tmp_path, sequential, capsys):
    f = tmp_path / "s.toml"
    f.write_text(SWEEP)
    jobs, _, _ = read_sweep(f)
    run_sweep(jobs, workers=1)
    (tmp_path / "res" / "smav" / "result.json").unlink()  # killed before its end
    assert main(["sweep", str(f), "--workers", "1"]) == 0
    capsys.readouterr()
    assert _final(run_job(jobs[0])) == sequential["smav"]
    # the pzr folder now holds another run (edited ftol): that job is refused, smav is kept
    f.write_text(SWEEP.replace("max_iter = 2", "max_iter = 2\nftol = 1e-3"))
    assert main(["sweep", str(f), "--workers", "1"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "2 of 2 jobs failed" in err and "holds a different run" in err
    assert (tmp_path / "res" / "smav" / "result.json").exists()


@pytest.mark.parametrize("text, culprit", [
    ('workers = 2\n[[run]]\nname = "a"\n', "needs out"),
    ('out = "r"\n', "no job"),
    ('out = "r"\n[[run]]\nrobot = "dog-v2"\n', "needs a name"),
    ('out = "r"\n[[run]]\nname = "a"\nmetirc = "smav"\n', "unknown key(s) metirc"),
    ('out = "r"\n[grid]\nmetric = []\n', "non-empty list"),
    ('out = "r"\n[grid]\nspeed = [1]\n', "unknown key(s) speed"),
    ('out = "r"\n[[run]]\nname = "a"\n[[run]]\nname = "a"\n', "both called 'a'"),
    ('out = "r"\n[[run]]\nname = "a"\nrobot = "dog-v9"\n', "dog-v9"),
    ('out = "r"\nworkers = 0\n[[run]]\nname = "a"\n', "workers must be ≥ 1"),
])
def test_bad_sweep_files_are_one_line(tmp_path, capsys, text, culprit):
    f = tmp_path / "s.toml"
    f.write_text(text)
    assert_one_line_error(main, ["sweep", str(f)], capsys, culprit)
    assert not (tmp_path / "r").exists()


def test_two_jobs_on_a_local_ray_equal_local(tmp_path, sequential):
    pytest.importorskip("ray", reason="Ray is an optional extra (pip install 'legopt[ray]'; the test setup has it)")
    (tmp_path / "s.toml").write_text(SWEEP)
    jobs, _, _ = read_sweep(tmp_path / "s.toml")
    done = run_sweep([replace(j, out=str(Path(tmp_path) / "ray" / j.name)) for j in jobs], use_ray=True)
    assert [d["status"] for d in done] == ["finished", "finished"], done
    assert {d["name"]: _final(d) for d in done} == sequential


def test_multi_start(tmp_path, capsys):
    """--starts K: K feasible starts (Latin hypercube), K run folders, the spread; a resume redraws nothing."""
    args = ["optimize", "--robot", "dog-v2-femur", "--metric", "smav", "--steps", "100", "--tasks", "nominal-trot",
            "--max-iter", "1", "--starts", "2", "--out", str(tmp_path / "ms")]
    assert main(args + ["--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    robot_lo, robot_hi = 0.05, 0.51  # p1's bounds
    p1 = [s["initial"]["p1"] for s in d["starts"]]
    assert len(set(p1)) == 2 and all(robot_lo <= v <= robot_hi for v in p1)
    assert all(s["status"] == "finished" and s["L"] <= s["L0"] for s in d["starts"])
    assert d["spread"]["best"] == min(s["L"] for s in d["starts"]) and d["best"] in ("start-01", "start-02")
    for s in d["starts"]:
        cfg = json.loads((tmp_path / "ms" / s["name"] / "config.json").read_text())
        assert cfg["init"]["params"]["p1"] == s["initial"]["p1"]
    assert main(args) == 2 and "pass --resume" in capsys.readouterr().err
    assert main(args + ["--resume", "--start-method", "perturb", "--seed", "5", "--json"]) == 0
    again = json.loads(capsys.readouterr().out)
    assert (again["method"], again["seed"]) == ("lhs", 0)  # how the starts were drawn, not the resume's flags
    assert [s["initial"] for s in again["starts"]] == [s["initial"] for s in d["starts"]]
    assert [s["L"] for s in again["starts"]] == [s["L"] for s in d["starts"]]
    assert main(args[:-4] + ["--starts", "3", "--out", str(tmp_path / "ms"), "--resume"]) == 2
    assert "holds 2 starts" in capsys.readouterr().err

    # the report shows the best start, every start's outcome and the spread
    assert main(["report", str(tmp_path / "ms"), "--no-mujoco", "--out", str(tmp_path / "rep"), "--json"]) == 0
    rep = json.loads(capsys.readouterr().out)
    (name, run), = rep["runs"].items()
    assert name == f"ms/{d['best']}" and run["best_start"] == d["best"]
    assert {k: v["L"] for k, v in run["starts"].items()} == {s["name"]: s["L"] for s in d["starts"]}
    assert run["spread"] == d["spread"]
    page = (tmp_path / "rep" / "index.html").read_text()
    assert "Multi-start" in page and all(s["name"] in page for s in d["starts"])

    # a start that failed before its first evaluation has no folder: the report says so, and counts it
    shutil.copytree(tmp_path / "ms", tmp_path / "ms2")
    worse = max(d["starts"], key=lambda s: s["L"])["name"]
    shutil.rmtree(tmp_path / "ms2" / worse)
    index = json.loads((tmp_path / "ms2" / "starts.json").read_text())
    next(s for s in index["starts"] if s["name"] == worse).update(status="failed", error="the QP failed")
    (tmp_path / "ms2" / "starts.json").write_text(json.dumps(index))
    assert main(["report", str(tmp_path / "ms2"), "--no-mujoco", "--out", str(tmp_path / "rep2"), "--json"]) == 0
    capsys.readouterr()
    page = (tmp_path / "rep2" / "index.html").read_text()
    assert "2 starts" in page and "failed: the QP failed" in page and "1 of 2 starts have a value" in page
