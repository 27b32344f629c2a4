"""L-BFGS-B driver, results store and resume (issue: design optimization).

Most tests drive the real driver and store with an analytic stand-in for the rollout
objective (fast, exact); one runs the real closed-loop objective on a reduced horizon
and checks that a killed-and-resumed run ends exactly where an uninterrupted one does.
"""

import json

import numpy as np
import pytest

from legopt.cli import main
from legopt.control import planner as pl
from legopt.designs import get_robot
from legopt.errors import DesignError, InfeasibleDesignError
from legopt.optimize import lbfgs
from legopt.optimize.objective import ObjectiveSpec
from legopt.optimize.store import EVALS, ITERS, RunError, RunStore

V2F = get_robot("dog-v2-femur")
V3 = get_robot("dog-v3")
SPEC = ObjectiveSpec(metric="smav", steps=100, tasks=("nominal-trot",),
                     gait=pl.GaitConfig(settle_time=0.1, ramp_time=0.4))


class Bowl:
    """L(p1) = 100 + 1e4 (p1 − 0.17)², refused (like a linkage that cannot close) below p1 = 0.12."""

    def __init__(self, robot, spec, base, fixed=()):
        self.robot, self.spec, self.base, self.free, self.calls = robot, spec, np.asarray(base), ("p1",), 0

    def full(self, x):
        return np.asarray(x, dtype=float)

    def value_and_grad(self, x, mode):
        self.calls += 1
        p1 = float(x[0])
        if p1 < 0.12:
            raise InfeasibleDesignError(f"p1 = {p1:.3f} m: stand-in for a loop that cannot close", params=("p1",))
        L = 100 + 1e4 * (p1 - 0.17) ** 2
        aux = {"smav": L, "pq": -L, "pzr": 1.0, "barrier": 0.0, "cond_max": 0.0, "qp_primal_max": 0.0, "qp_dual_max": 0.0}
        return L, aux, np.array([2e4 * (p1 - 0.17)])


@pytest.fixture
def bowl(monkeypatch):
    made = []

    def make(robot, spec, p, fixed=()):
        made.append(Bowl(robot, spec, p, fixed))
        return made[-1]

    monkeypatch.setattr(lbfgs, "make_objective", make)
    return made


def quiet(msg):
    pass


def test_converges_and_rejects_infeasible_trial_points(tmp_path, bowl):
    res = lbfgs.start(tmp_path / "run", V2F, V2F.defaults(), SPEC, progress=quiet)
    assert res["success"] and res["status"] == "converged" and res["iterations"] <= 40
    assert res["final"]["params"]["p1"] == pytest.approx(0.17, abs=1e-4)
    store = RunStore.open(tmp_path / "run")
    evals = store.evaluations()
    rejected = [e for e in evals if e["status"] == "rejected"]
    # the first step of L-BFGS-B runs to the bound p1 = 0.05, which is refused and backtracked
    assert rejected and "cannot close" in rejected[0]["reason"] and all(np.isnan(e["L"]) for e in rejected)
    its = store.iterations()
    assert [i["iter"] for i in its] == list(range(len(its))) and len(its) == res["iterations"] + 1
    ok = {json.dumps(e["params"]) for e in evals if e["status"] == "ok"}
    assert all(json.dumps(i["params"]) in ok for i in its)  # every iterate is an accepted point
    assert all(b["L"] <= a["L"] for a, b in zip(its, its[1:]))  # and L only descends
    assert res["gtol_met"] or res["message"].startswith("CONVERGENCE: REL")
    for key in ("L", "grad_norm", "params", "smav", "pq", "pzr", "elapsed_s"):
        assert key in its[-1]
    assert json.loads((tmp_path / "run" / "design.json").read_text())["params"]["p1"] == res["final"]["params"]["p1"]
    assert "<mujoco" in (tmp_path / "run" / "design.xml").read_text()


class Edge(Bowl):
    """Its optimum p1 = 0.10 lies beyond the refusal at 0.12: the best design is on a failure boundary."""

    def value_and_grad(self, x, mode):
        L, aux, g = super().value_and_grad(x, mode)
        p1 = float(x[0])
        L = 100 + 1e4 * (p1 - 0.10) ** 2
        return L, {**aux, "smav": L, "pq": -L}, np.array([2e4 * (p1 - 0.10)])


def test_refused_trial_points_backtrack_by_refused_step(tmp_path, monkeypatch):
    """After a refused trial point the line search goes θ = refused_step of the way there (not
    ~3e-4 of it, as with the old value f(z0) + 1), so a run whose optimum sits on a failure boundary
    converges to the boundary; with the old policy (refused_step None, the folders written before)
    it stops abnormally."""
    monkeypatch.setattr(lbfgs, "make_objective", lambda robot, spec, p, fixed=(): Edge(robot, spec, p, fixed))
    res = lbfgs.start(tmp_path / "new", V2F, V2F.defaults(), SPEC, progress=quiet)
    evals = RunStore.open(tmp_path / "new").evaluations()
    p = [e["params"]["p1"] for e in evals]
    assert evals[1]["status"] == "rejected"  # the first step runs to the bound p1 = 0.05
    assert p[2] - p[0] == pytest.approx(0.2 * (p[1] - p[0]), rel=1e-9)
    assert res["success"] and res["iterations"] <= 40
    assert res["final"]["params"]["p1"] == pytest.approx(0.12, abs=1e-5)
    old = lbfgs.start(tmp_path / "old", V2F, V2F.defaults(), SPEC, options=lbfgs.Options(refused_step=None), progress=quiet)
    assert not old["success"]
    with pytest.raises(DesignError, match="refused_step"):
        lbfgs.Options(refused_step=0.5)


def test_resume_after_kill_equals_uninterrupted(tmp_path, bowl, monkeypatch):
    full = lbfgs.start(tmp_path / "a", V2F, V2F.defaults(), SPEC, progress=quiet)
    n_full = len(RunStore(tmp_path / "a").evaluations())

    real = Bowl.value_and_grad

    def dies_at_4th(self, x, mode):
        if self.calls == 3:
            raise KeyboardInterrupt  # killed while computing the 4th evaluation
        return real(self, x, mode)

    monkeypatch.setattr(Bowl, "value_and_grad", dies_at_4th)
    with pytest.raises(KeyboardInterrupt):
        lbfgs.start(tmp_path / "b", V2F, V2F.defaults(), SPEC, progress=quiet)
    store = RunStore.open(tmp_path / "b")
    assert len(store.evaluations()) == 3 and store.result is None
    with open(tmp_path / "b" / EVALS, "a") as f:
        f.write('{"n": 3, "z": [0.1')  # and the kill tore the line being written
    monkeypatch.setattr(Bowl, "value_and_grad", real)
    resumed = lbfgs.optimize(store, progress=quiet)
    assert bowl[-1].calls == n_full - 3  # the journal answered the first three
    assert resumed["final"] == full["final"] and resumed["iterations"] == full["iterations"]
    strip = lambda its: [{k: v for k, v in i.items() if k != "elapsed_s"} for i in its]  # noqa: E731 (wall time differs)
    assert strip(store.iterations()) == strip(RunStore(tmp_path / "a").iterations())


def test_resume_refuses_a_changed_config(tmp_path, bowl, monkeypatch):
    real = Bowl.value_and_grad
    monkeypatch.setattr(Bowl, "value_and_grad",
                        lambda self, x, m: (_ for _ in ()).throw(KeyboardInterrupt) if self.calls == 2 else real(self, x, m))
    with pytest.raises(KeyboardInterrupt):
        lbfgs.start(tmp_path / "r", V2F, V2F.defaults(), SPEC, progress=quiet)
    monkeypatch.setattr(Bowl, "value_and_grad", real)
    cfg = json.loads((tmp_path / "r" / "config.json").read_text())
    cfg["init"]["params"]["p1"] = 0.3
    (tmp_path / "r" / "config.json").write_text(json.dumps(cfg))
    with pytest.raises(RunError, match="resume diverged at evaluation 0"):
        lbfgs.optimize(RunStore.open(tmp_path / "r"), progress=quiet)


def test_bad_run_folders(tmp_path):
    with pytest.raises(RunError, match="has no config.json"):
        RunStore.open(tmp_path)
    with pytest.raises(RunError, match="is not a folder"):
        RunStore.open(tmp_path / "nope")
    (tmp_path / "x").mkdir()
    (tmp_path / "x" / "config.json").write_text('{"robot": "dog-v3"}')
    with pytest.raises(RunError, match="not a legopt run config"):
        RunStore.open(tmp_path / "x")
    cfg = lbfgs.run_config(V2F, V2F.defaults(), SPEC)
    cfg["spec"]["wbc"]["kp_typo"] = 1.0
    with pytest.raises(RunError, match="spec.wbc: unknown key.*kp_typo"):
        lbfgs.load_config(cfg)
    assert main(["table", str(tmp_path)]) == 2
    assert main(["optimize", "--resume", "--out", str(tmp_path / "nope")]) == 2


def test_config_round_trip():
    cfg = json.loads(json.dumps(lbfgs.run_config(V3, V3.defaults(), SPEC, ("a2", "xi"), lbfgs.Options(max_iter=7))))
    robot, p0, spec, fixed, options = lbfgs.load_config(cfg)
    assert robot is V3 and np.array_equal(p0, V3.defaults()) and spec == SPEC
    assert fixed == ("a2", "xi") and options.max_iter == 7
    del cfg["options"]["refused_step"]  # a folder written before the option existed: the old rejection value
    assert lbfgs.load_config(cfg)[4].refused_step is None


def test_infeasible_init_is_refused_before_any_iteration(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"robot": "dog-v3", "params": {"a1": 0.02, "a5": 0.05}}))
    assert main(["optimize", "--init", str(bad), "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert "upper_five_bar cannot close" in err and "a1" in err
    assert not (tmp_path / "run").exists()
    assert main(["optimize", "--init", "V3-NOPE", "--out", str(tmp_path / "run")]) == 2
    assert "presets: V3-SMAV+" in capsys.readouterr().err


def test_real_rollout_objective_resume(tmp_path, monkeypatch):
    """The closed-loop objective (Dog V2 femur, 100 steps of NOMINAL TROT): kill after 3
    evaluations, resume, and end on exactly the uninterrupted run's design."""
    opts = lbfgs.Options(max_iter=3)
    full = lbfgs.start(tmp_path / "a", V2F, V2F.defaults(), SPEC, options=opts, progress=quiet)
    assert full["final"]["L"] < full["initial"]["L"]  # it improves SMAV
    real = lbfgs._Journaled._compute
    count = {"n": 0}

    def killed(self, z):
        if count["n"] == 3:
            raise KeyboardInterrupt
        count["n"] += 1
        return real(self, z)

    monkeypatch.setattr(lbfgs._Journaled, "_compute", killed)
    with pytest.raises(KeyboardInterrupt):
        lbfgs.start(tmp_path / "b", V2F, V2F.defaults(), SPEC, options=opts, progress=quiet)
    monkeypatch.setattr(lbfgs._Journaled, "_compute", real)
    resumed = lbfgs.optimize(RunStore.open(tmp_path / "b"), progress=quiet)
    assert resumed["final"]["params"] == full["final"]["params"] and resumed["final"]["L"] == full["final"]["L"]
    # CLI on the finished runs: the table and the drawing
    assert main(["table", str(tmp_path / "a"), "--json"]) == 0
    assert main(["draw", str(tmp_path / "a"), str(tmp_path / "b"), "--out", str(tmp_path / "fig5.png")]) == 0
    assert (tmp_path / "fig5.png").stat().st_size > 10_000


def test_refused_starts_leave_no_folder(tmp_path, bowl, capsys):
    with pytest.raises(lbfgs.OptimizationError, match="initial design is refused: p1 = 0.100 m"):
        lbfgs.start(tmp_path / "r", V2F, V2F.vector({"p1": 0.1}), SPEC, progress=quiet)
    assert not (tmp_path / "r").exists()
    from legopt.optimize import objective

    bowl_make = lbfgs.make_objective
    lbfgs.make_objective = objective.make_objective  # the real check of fixed names
    try:
        assert main(["optimize", "--robot", "dog-v2-femur", "--fix", "a2", "--out", str(tmp_path / "f")]) == 2
    finally:
        lbfgs.make_objective = bowl_make
    assert "cannot fix unknown parameter(s) a2; valid: p1" in capsys.readouterr().err
    assert not (tmp_path / "f").exists()


def test_cli_optimize_table_and_busy_folder(tmp_path, bowl, capsys):
    run = str(tmp_path / "run")
    assert main(["optimize", "--robot", "dog-v2-femur", "--init", "initial", "--out", run, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "converged" and out["final"]["params"]["p1"] == pytest.approx(0.17, abs=1e-4)
    assert main(["optimize", "--out", run, "--resume", "--json"]) == 0  # finished: returns the result
    assert json.loads(capsys.readouterr().out)["final"] == out["final"]
    assert main(["table", run]) == 0
    text = capsys.readouterr().out
    assert "280.0 → 170.0" in text and "SMAV 221.0 → 100.0" in text and "4 tasks × 508" in text, text
    assert main(["table", run, "--csv"]) == 0
    assert capsys.readouterr().out.splitlines()[0] == ",run"
    with RunStore(run).lock():
        with pytest.raises(RunError, match="in use by another legopt process"):
            with RunStore(run).lock():
                pass


def test_restart_from_a_better_discarded_trial_point(tmp_path, bowl, monkeypatch):
    """A gradient spike at the start (as at a near-singular linkage) makes every Armijo test fail;
    the better trial points the line search saw are not lost: L-BFGS-B restarts from the best."""
    real = Bowl.value_and_grad

    def spiky(self, x, mode):
        L, aux, g = real(self, x, mode)
        return L, aux, (g * 1e6 if abs(float(x[0]) - 0.28) < 1e-9 else g)

    monkeypatch.setattr(Bowl, "value_and_grad", spiky)
    res = lbfgs.start(tmp_path / "run", V2F, V2F.defaults(), SPEC, progress=quiet)
    assert res["restarts"] >= 1 and res["final"]["params"]["p1"] == pytest.approx(0.17, abs=1e-4)
    its = RunStore(tmp_path / "run").iterations()
    assert all(b["L"] <= a["L"] for a, b in zip(its, its[1:])) and len(its) == res["iterations"] + 1
