"""`legopt optimize --config run.toml`: the file's keys checked, the command line winning, the run
folder keeping the resolved configuration, and the task weights of the file in the objective."""

from __future__ import annotations

import json

import numpy as np
import pytest

from helpers import assert_one_line_error
from legopt.cli import main
from legopt.designs import get_robot
from legopt.optimize.objective import ObjectiveSpec, spec_objective
from legopt.sim.evaluate import evaluate
from legopt.sim.problem import problem

RUN = """
robot = "dog-v2-femur"
metric = "pzr"
steps = 100
tasks = ["nominal-trot"]
out = "runs/a"

[optimizer]
max_iter = 5
ftol = 1e-5
"""


def test_file_and_command_line_combine(tmp_path, capsys):
    f = tmp_path / "run.toml"
    f.write_text(RUN)
    assert main(["optimize", "--config", str(f), "--max-iter", "1", "--metric", "smav", "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    cfg = json.loads((tmp_path / "runs" / "a" / "config.json").read_text())  # out: relative to the file
    assert cfg["options"]["max_iter"] == 1 and res["iterations"] <= 1  # the command line wins …
    assert cfg["options"]["ftol"] == 1e-5 and cfg["spec"]["steps"] == 100  # … over what it does not give
    assert cfg["spec"]["metric"] == "smav" and cfg["spec"]["tasks"] == ["nominal-trot"]
    # resuming with the same file is fine; an option that differs from the run is named and refused
    assert main(["optimize", "--config", str(f), "--resume", "--max-iter", "1", "--metric", "smav"]) == 0
    capsys.readouterr()
    f.write_text(RUN.replace("ftol = 1e-5", "ftol = 1e-3"))
    assert main(["optimize", "--config", str(f), "--resume", "--max-iter", "1", "--metric", "smav"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "[optimizer] ftol = 0.001 (the run has 1e-05)" in err


@pytest.mark.parametrize("text, culprit", [
    ('robot = "dog-v2-femur"\nout = "r"\nmetirc = "smav"\n', "unknown key(s) metirc"),
    ('robot = "dog-v2-femur"\nout = "r"\nsteps = "many"\n', "steps must be a whole number"),
    ('robot = "dog-v2-femur"\nout = "r"\nsteps = 0\n', "steps must be ≥ 1"),
    ('robot = "dog-v2-femur"\nout = "r"\n[optimizer]\nmax_iters = 3\n', "[optimizer]: unknown key(s) max_iters"),
    ('robot = "dog-v2-femur"\nout = "r"\n[optimizer]\ngtol = nan\n', "optimizer.gtol must be a finite number"),
    ('robot = "dog-v2-femur"\nout = "r"\n[barrier]\nthreshold = true\n', "barrier.threshold must be a finite number"),
    ('robot = "dog-v2-femur"\nout = "r"\ntasks = ["stand"]\n[weights]\nstand = 1\npower-trot = 1\n',
     "not among the run's tasks: power-trot"),
    ('robot = "dog-v2-femur"\nout = "r"\ntasks = ["stand"]\n[weights]\nstand = -1\n', "weight of task stand"),
    ('robot = "dog-v2-femur"\nout = "r"\ntasks = ["moonwalk"]\n', "unknown task 'moonwalk'"),
    ('robot = "dog-v2-femur"\n', "needs a run folder"),
    ('robot = "dog-v2-femur"\nout = "r\n', "is not TOML"),
])
def test_bad_run_files_are_one_line(tmp_path, capsys, text, culprit):
    f = tmp_path / "run.toml"
    f.write_text(text)
    assert_one_line_error(main, ["optimize", "--config", str(f)], capsys, culprit)
    assert not (tmp_path / "r").exists()


def test_task_weights_enter_the_objective():
    """L with weights (w1, w2) is their mean of the per-task losses: checked against two one-task runs."""
    robot = get_robot("dog-v2-femur")
    p = robot.defaults()
    # 320 steps, stand and nominal trot: the rollouts of test_report's run, compiled once
    both = spec_objective(robot, ObjectiveSpec(metric="smav", steps=320, tasks=("stand", "nominal-trot"),
                                               weights=(3.0, 1.0)), p)
    per_task = evaluate(problem(robot, ("stand", "nominal-trot"), 320), p)["tasks"]
    one = [per_task[t]["metrics"]["smav"] for t in ("stand", "nominal-trot")]  # (the femur has no loops: no barrier)
    assert np.isclose(both.value(p)[0], (3 * one[0] + one[1]) / 4, rtol=1e-10)  # other compilations (vmap widths, modes) round otherwise
