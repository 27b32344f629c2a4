"""The command-line contract (issue 16): every bad input gets one line on stderr and exit code 2,
no traceback, and nothing half-made is left behind; --json is strict JSON."""

import json
import subprocess
import sys

import pytest

from helpers import refused
from legopt import __version__
from legopt.cli import main
from legopt.control import planner as pl
from legopt.designs import get_robot
from legopt.optimize import run
from legopt.optimize.config import RunConfig
from legopt.optimize.objective import ObjectiveSpec

V3_ALL = "a1,a2,a3,a4,a5,xi,b1,b2,b3,b4"
DESIGNS = {  # bad design files: content → what the one line must name
    "abc": ('{"robot": "dog-v3", "params": {"a3": "abc"}}', 'a3 = "abc" is not a number'),
    "null": ('{"robot": "dog-v3", "params": {"a3": null}}', "a3 = null is not a number"),
    "list": ('{"robot": "dog-v3", "params": {"a3": [0.2]}}', "a3 = [0.2] is not a number"),
    "true": ('{"robot": "dog-v3", "params": {"a3": true}}', "a3 = true is not a number"),
    "string": ('{"robot": "dog-v3", "params": {"a3": "0.2"}}', 'a3 = "0.2" is not a number'),
    "nan": ('{"robot": "dog-v3", "params": {"a3": NaN}}', "a3 = nan is not a finite number"),
    "array": ("[1, 2]", "expected a JSON object"),
    "broken": ('{"robot": "dog-v3", "params": {', "cannot read design file"),
    "bounds": ('{"robot": "dog-v3", "params": {"a3": 0.5}}', "a3 = 0.5 m is out of bounds"),
    "typo": ('{"robot": "dog-v3", "parms": {}}', "unknown key(s) parms"),
}


@pytest.fixture
def bad(tmp_path):
    """Bad inputs on disk: design files, a non-UTF-8 file, a plain file where a folder is expected."""
    for name, (text, _) in DESIGNS.items():
        (tmp_path / f"{name}.json").write_text(text)
    (tmp_path / "latin1.json").write_bytes(b"\xff\xfe{\x00garbage")
    (tmp_path / "plain").write_text("not a folder")
    return tmp_path


def test_bad_option_values(tmp_path, capsys):
    out = str(tmp_path / "run")
    cases = [
        (["simulate", "--steps", "0"], "--steps"), (["simulate", "--steps", "-5"], "--steps"),
        (["evaluate", "--steps", "0"], "--steps"), (["gradient", "--steps", "-5"], "--steps"),
        (["optimize", "--steps", "0", "--out", out], "--steps"), (["validate", "--steps", "0"], "--steps"),
        (["table", "--steps", "x", "somewhere"], "--steps"),
        (["simulate", "--task", "moonwalk"], "moonwalk"), (["validate", "--task", "moonwalk"], "moonwalk"),
        (["evaluate", "--tasks", "stand,moonwalk"], "moonwalk"), (["optimize", "--tasks", "moonwalk", "--out", out], "moonwalk"),
        (["gradient", "--metric", "energy"], "energy"), (["optimize", "--metric", "energy", "--out", out], "energy"),
        (["gradient", "--mode", "adjoint"], "adjoint"), (["optimize", "--mode", "adjoint", "--out", out], "adjoint"),
        (["optimize", "--max-iter", "0", "--out", out], "--max-iter"),
        (["gradient", "--fd-step", "nan"], "--fd-step"), (["gradient", "--fix", " , "], "--fix"),
        (["validate", "--duration", "nan"], "--duration"), (["validate", "--duration", "inf"], "--duration"),
        (["validate", "--duration", "-1"], "--duration"), (["validate", "--duration", "0.001"], "shorter than one control step"),
        (["validate", "--steps", "10", "--duration", "1"], "--duration"), (["validate", "--dt", "0.01"], "dt = 0.01"),
        (["validate", "--out", str(tmp_path / "f.png")], "--stride-plot"),
        (["info", "--robot", "cat"], "valid robots: dog-v2"), (["optimize", "--robot", "cat", "--out", out], "cat"),
        (["gradient", "--fix", "zeta"], "cannot fix unknown parameter(s) zeta"),
        (["gradient", "--fix", V3_ALL], "nothing to optimize"),
        (["optimize", "--fix", V3_ALL, "--out", out], "nothing to optimize"),
        (["optimize", "--init", "V3-NOPE", "--out", out], "presets: V3-SMAV+"),
        (["optimize", "--steps", "60", "--out", out], "before the first foot lifts"),
        (["optimize", "--resume", "--out", out], "is not a folder"),
        (["table", str(tmp_path / "nope")], "is not a folder"), (["table", str(tmp_path)], "no config.json"),
        (["table", str(tmp_path), "--json", "--csv"], "not both"),
        (["info", "--bogus"], "unrecognized arguments"), ([], "command"),
    ]
    for argv, name in cases:
        refused(argv, tmp_path, capsys, name)


def test_bad_design_files(bad, capsys):
    for name, (_, says) in DESIGNS.items():
        f = str(bad / f"{name}.json")
        refused(["info", "--design", f], bad, capsys, [f, says])
        if name in ("array", "latin1", "broken"):
            refused(["validate", "--stride-plot", f, "--out", str(bad / "fig6.png")], bad, capsys, says)
    refused(["info", "--design", str(bad / "latin1.json")], bad, capsys, "is not UTF-8")
    refused(["validate", "--stride-plot", str(bad / "latin1.json"), "--out", str(bad / "f.png")], bad, capsys, "UTF-8")
    refused(["optimize", "--init", str(bad / "abc.json"), "--out", str(bad / "run")], bad, capsys, "is not a number")
    refused(["info", "--design", str(bad / "missing.json")], bad, capsys,
            [str(bad / "missing.json"), "no such design file, and not a preset of dog-v3", "V3-PZR"])
    refused(["info", "--design", str(bad)], bad, capsys, [str(bad), "is a folder, not a design file"])


def test_design_may_name_a_preset(capsys):
    """--design V3-PZR is the preset's design, as --init V3-PZR is for optimize."""
    robot = get_robot("dog-v3")
    assert main(["info", "--design", "paper:V3-PZR", "--json"]) == 0
    params = json.loads(capsys.readouterr().out)["params"]
    assert params == pytest.approx(dict(zip(robot.names, robot.vector(robot.presets["paper:V3-PZR"]))), abs=0)


def test_output_paths_are_checked_before_the_work(bad, capsys):
    """Unwritable outputs are refused at once (no simulation first), and leave no folder behind."""
    cases = [
        (["simulate", "--steps", "30", "--save", "/proc/traj.npz"], "/proc"),
        (["export", "--out", "/proc/x.xml"], "/proc"), (["export", "--out", str(bad)], "is a folder"),
        (["export", "--out", str(bad / "plain" / "x.xml")], "is not a folder"),
        (["validate", "--save", "/proc/v.npz"], "/proc"),
        (["validate", "--stride-plot", str(bad / "abc.json"), "--out", "/proc/f.png"], "/proc"),
        (["draw", str(bad), "--out", "/proc/f.png"], "/proc"),
        (["optimize", "--out", "/proc/run"], "/proc"), (["optimize", "--out", str(bad / "plain")], "not a folder"),
        (["optimize", "--out", str(bad / "plain" / "run")], "is not a folder"),
        # a new folder chain for an output is removed again when the command fails later
        (["export", "--robot", "dog-v3", "--design", str(bad / "bounds.json"), "--out", str(bad / "new" / "deep" / "x.xml")],
         "out of bounds"),
    ]
    for argv, name in cases:
        refused(argv, bad, capsys, name)


def test_version(capsys):
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"legopt {__version__}"


class _Bowl:
    """A stand-in objective (see test_optimize.Bowl)."""

    robot, free = get_robot("dog-v2-femur"), ("p1",)

    def full(self, x):
        return x

    def value_and_grad(self, x, mode):
        import numpy as np

        L = 100 + 1e4 * (float(x[0]) - 0.17) ** 2
        aux = {"smav": L, "pq": -L, "pzr": 1.0, "barrier": 0.0, "cond_max": 0.0, "qp_primal_max": 0.0, "qp_dual_max": 0.0}
        return L, aux, np.array([2e4 * (float(x[0]) - 0.17)])


def test_resume_refuses_conflicting_options_and_an_edited_config(tmp_path, capsys):
    robot = get_robot("dog-v2-femur")
    folder = tmp_path / "run"
    spec = ObjectiveSpec(steps=100, tasks=("nominal-trot",), gait=pl.GaitConfig(settle_time=0.1, ramp_time=0.4))
    run.start(folder, RunConfig(robot, robot.defaults(), spec), progress=lambda m: None, objective=_Bowl())
    (folder / "result.json").unlink()  # as if it had been killed before the end
    line = refused(["optimize", "--resume", "--out", str(folder), "--metric", "pq", "--steps", "200",
                    "--robot", "dog-v2-femur", "--fix", "p1"], tmp_path, capsys)
    for part in ("--metric pq (the run has smav)", "--steps 200 (the run has 100)", "--fix p1 (the run has )"):
        assert part in line, line
    assert "--robot" not in line  # the same as stored: no conflict
    cfg = json.loads((folder / "config.json").read_text())
    cfg["spec"]["metric"] = "pq"
    (folder / "config.json").write_text(json.dumps(cfg))
    refused(["optimize", "--resume", "--out", str(folder)], tmp_path, capsys, ['spec.metric ("smav" → "pq")', "restore it"])


def test_interrupt_is_one_line_and_leaves_no_folder(tmp_path, capsys, monkeypatch):
    from legopt.optimize.objective import Objective

    def interrupted(self, x, mode="reverse"):
        raise KeyboardInterrupt

    monkeypatch.setattr(Objective, "value_and_grad", interrupted)
    line = refused(["optimize", "--robot", "dog-v2-femur", "--steps", "100", "--tasks", "stand",
                    "--out", str(tmp_path / "a" / "run")], tmp_path, capsys, "interrupted", started=True)
    assert "--resume" not in line  # nothing was journaled, so there is nothing to resume


def test_strict_json_fd_at_a_bound_and_short_horizon_warning(tmp_path):
    """The default Dog V3 has a2 = ξ = 0 on their lower bounds: FD is one-sided there, and says so;
    a horizon that ends before the trot lifts a foot is warned about; the JSON has no NaN."""
    r = subprocess.run([sys.executable, "-m", "legopt.cli", "gradient", "--mode", "fd", "--steps", "8",
                        "--tasks", "stand,nominal-trot", "--json"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout, parse_constant=lambda c: pytest.fail(f"non-strict JSON: {c}"))
    assert d["fd"]["schemes"]["a2"] == d["fd"]["schemes"]["xi"] == "forward"
    assert d["fd"]["schemes"]["a3"] == "central" and d["fd"]["step"] == 1e-5
    assert all(abs(d["gradient"][n] - d["fd"]["gradient_at_2step"][n]) <= 1e-3 * abs(d["gradient"][n]) + 1e-6
               for n in d["gradient"]) and d["fd"]["disagree"] == []
    assert len(d["warnings"]) == 1 and "nominal-trot would only stand" in d["warnings"][0]
    assert r.stderr.strip().startswith("legopt gradient: warning: 8 steps end before the first foot lifts")
    r = subprocess.run([sys.executable, "-m", "legopt.cli", "evaluate", "--robot", "dog-v2", "--steps", "120",
                        "--tasks", "stand", "--json"], capture_output=True, text=True)  # (test_validate's horizon)
    assert r.returncode == 0, r.stderr
    m = json.loads(r.stdout, parse_constant=lambda c: pytest.fail(f"non-strict JSON: {c}"))["tasks"]["stand"]["metrics"]
    assert m["cost_of_transport"] is None and "no transport" in m["cost_of_transport_reason"]
