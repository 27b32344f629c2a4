"""optimize --refuse-falls (optimize/guard.py): trial points that fall in MuJoCo where the start stands
are refused, and the design a run returns stands there."""

import json
from pathlib import Path

from helpers import refused
from legopt.cli import main

SMAV_OPTIMUM = Path(__file__).parent.parent / "docs" / "results" / "runs" / "V2-femur-SMAV" / "design.json"
# 300 steps (2.5 s) of the power trot: the stock femur (p1 = 280 mm) falls in MuJoCo at 1.7 s, the
# SMAV optimum (119 mm) runs it through, and PZR asks for a longer femur (docs/results.md)
RUN = ["optimize", "--robot", "dog-v2-femur", "--metric", "pzr", "--tasks", "power-trot", "--steps", "300",
       "--init", str(SMAV_OPTIMUM)]


def test_refuse_falls_keeps_the_design_standing_in_mujoco(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(RUN + ["--max-iter", "2", "--refuse-falls", "--out", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert json.loads((out / "config.json").read_text())["options"]["refuse_falls"] is True
    recs = [json.loads(line) for line in (out / "evaluations.jsonl").read_text().splitlines()]
    falls = [r for r in recs if r["status"] == "rejected" and "falls in MuJoCo on power-trot" in r["reason"]]
    assert falls and all("where the initial design stands" in r["reason"] for r in falls)
    assert d["final"]["L"] < d["initial"]["L"]  # PZR still goes down, over designs that stand

    def stands(params) -> bool:
        f = tmp_path / "d.json"
        f.write_text(json.dumps({"robot": "dog-v2-femur", "params": params}))
        code = main(["validate", "--robot", "dog-v2-femur", "--design", str(f), "--task", "power-trot",
                     "--steps", "300", "--json"])
        fell = json.loads(capsys.readouterr().out)["tasks"]["power-trot"]["fell"]
        assert code == (3 if fell else 0)  # validate's exit status says a fall
        return not fell

    # the guard's verdict is the validation loop's: the returned design stands, the first refused one falls
    assert stands(d["final"]["params"]) and not stands(falls[0]["params"])
    # a resume replays the refusals from the journal (the same path, the same end)
    (out / "result.json").unlink()
    assert main(RUN + ["--out", str(out), "--resume", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["final"] == d["final"]


def test_refuse_falls_is_true_or_false(tmp_path, capsys):
    f = tmp_path / "run.toml"
    f.write_text(f'robot = "dog-v2-femur"\nout = "{tmp_path / "r"}"\n[optimizer]\nrefuse_falls = "yes"\n')
    refused(["optimize", "--config", str(f)], tmp_path, capsys, "optimizer.refuse_falls must be true or false")
