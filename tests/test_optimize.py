"""L-BFGS-B driver, results store and resume (issue: design optimization).

Most tests drive the real driver and store with an analytic stand-in for the rollout
objective (fast, exact), handed to the driver as its objective; one runs the real closed-loop
objective on a reduced horizon and checks that a killed-and-resumed run ends exactly where an
uninterrupted one does.
"""

import csv
import io
import json

import numpy as np
import pytest

from legopt.cli import main
from legopt.designs import get_robot
from legopt.errors import ConfigError, InfeasibleDesignError
from legopt.optimize import run
from legopt.optimize.config import Options, RunConfig, load_config, run_config
from legopt.optimize.objective import ObjectiveSpec, spec_objective
from legopt.optimize.store import EVALS, FROZEN, RunError, RunStore

V2F = get_robot("dog-v2-femur")
V3 = get_robot("dog-v3")
SPEC = ObjectiveSpec(metric="smav", steps=100, tasks=("nominal-trot",))  # the sweep tests' objective: compiled once


def config(p0=None, options=Options(), spec=SPEC, robot=V2F, fixed=()):
    return RunConfig(robot, robot.defaults() if p0 is None else p0, spec, fixed, options)


class Bowl:
    """L(p1) = 100 + 1e4 (p1 − 0.17)², refused (like a linkage that cannot close) below p1 = 0.12.

    `dies_at`: the call (0-based) at which it is killed (KeyboardInterrupt), like a Ctrl-C."""

    robot, free = V2F, ("p1",)

    def __init__(self, optimum=0.17, dies_at=None, spike=False):
        self.optimum, self.dies_at, self.spike, self.calls = optimum, dies_at, spike, 0

    def full(self, x):
        return np.asarray(x, dtype=float)

    def value_and_grad(self, x, mode):
        if self.calls == self.dies_at:
            raise KeyboardInterrupt
        self.calls += 1
        p1 = float(x[0])
        if p1 < 0.12:
            raise InfeasibleDesignError(f"p1 = {p1:.3f} m: stand-in for a loop that cannot close", params=("p1",))
        L = 100 + 1e4 * (p1 - self.optimum) ** 2
        g = 2e4 * (p1 - self.optimum)
        if self.spike and abs(p1 - 0.28) < 1e-9:  # a gradient spike at the start, as at a near-singular linkage
            g *= 1e6
        aux = {"smav": L, "pq": -L, "pzr": 1.0, "barrier": 0.0, "cond_max": 0.0, "qp_primal_max": 0.0, "qp_dual_max": 0.0}
        return L, aux, np.array([g])


class Killed:
    """A real objective killed (KeyboardInterrupt) at its `dies_at`-th evaluation."""

    def __init__(self, obj, dies_at):
        self.obj, self.dies_at, self.calls = obj, dies_at, 0
        self.robot, self.free, self.full = obj.robot, obj.free, obj.full

    def value_and_grad(self, x, mode):
        if self.calls == self.dies_at:
            raise KeyboardInterrupt
        self.calls += 1
        return self.obj.value_and_grad(x, mode)


def quiet(msg):
    pass


def test_converges_and_rejects_infeasible_trial_points(tmp_path):
    res = run.start(tmp_path / "run", config(), progress=quiet, objective=Bowl())
    assert res["success"] and res["status"] == "converged" and res["iterations"] <= 40
    assert res["final"]["params"]["p1"] == pytest.approx(0.17, abs=1e-4)
    store = RunStore.open(tmp_path / "run")
    evals = store.evaluations()
    rejected = [e for e in evals if e["status"] == "rejected"]
    # the first step of L-BFGS-B runs to the bound p1 = 0.05, which is refused and backtracked
    assert rejected and "cannot close" in rejected[0]["reason"] and all(e["L"] is None for e in rejected)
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
    for f in (tmp_path / "run").iterdir():  # strict JSON everywhere (no NaN for the refused points)
        if f.suffix in (".json", ".jsonl"):
            for line in f.read_text().splitlines() if f.suffix == ".jsonl" else [f.read_text()]:
                json.loads(line, parse_constant=lambda c: pytest.fail(f"{f.name} holds {c}"))


def _first_backtracks(evals, iterates):
    """(iterate, refused trial point, next trial point) in p1 for each line search that backtracked
    after its first trial point was refused (the next point lies between the two)."""
    at = {json.dumps(i["params"]) for i in iterates}
    p = lambda e: e["params"]["p1"]  # noqa: E731
    return [(p(a), p(b), p(c)) for a, b, c in zip(evals, evals[1:], evals[2:])
            if a["status"] == "ok" and json.dumps(a["params"]) in at and b["status"] == "rejected"
            and min(p(a), p(b)) < p(c) < max(p(a), p(b))]


def test_refused_trial_points_backtrack_by_refused_step(tmp_path):
    """After a refused trial point the line search goes θ = refused_step of the way there: the refused
    point is answered with the quadratic along the step that has the iterate's value and slope and
    its minimum at θ (journal.py), so the Moré–Thuente interpolation lands on θ exactly, on any
    rounding path. On a bowl whose optimum lies past a failure boundary the run converges to the
    boundary. (Whether the old policy, refused_step None, happens to stop abnormally on this bowl
    is one CPU's rounding path — it converges on some — so only the step it takes is compared.)"""
    res = run.start(tmp_path / "new", config(), progress=quiet, objective=Bowl(optimum=0.10))
    store = RunStore.open(tmp_path / "new")
    evals = store.evaluations()
    assert evals[1]["status"] == "rejected"  # the first step runs to the bound p1 = 0.05
    backtracks = _first_backtracks(evals, store.iterations())
    assert len(backtracks) >= 2
    for p0, refused, nxt in backtracks:  # every one of them, not only the first
        assert nxt - p0 == pytest.approx(0.2 * (refused - p0), rel=1e-9)
    # (not res["success"]: with the optimum past a boundary the gradient never vanishes, and which
    # stopping test fires first is a rounding path; where it stops is what the policy guarantees)
    assert res["iterations"] < 40 and res["final"]["params"]["p1"] == pytest.approx(0.12, abs=1e-5)
    run.start(tmp_path / "old", config(options=Options(refused_step=None)), progress=quiet,
              objective=Bowl(optimum=0.10))
    old = RunStore.open(tmp_path / "old")
    p0, refused, nxt = _first_backtracks(old.evaluations(), old.iterations())[0]
    assert abs((nxt - p0) / (refused - p0) - 0.2) > 1e-2  # f(z0) + 1 with a zero gradient: not θ
    with pytest.raises(ConfigError, match="refused_step"):
        Options(refused_step=0.5)


def test_resume_after_kill_equals_uninterrupted(tmp_path):
    full = run.start(tmp_path / "a", config(), progress=quiet, objective=Bowl())
    n_full = len(RunStore(tmp_path / "a").evaluations())
    with pytest.raises(KeyboardInterrupt):  # killed while computing the 4th evaluation
        run.start(tmp_path / "b", config(), progress=quiet, objective=Bowl(dies_at=3))
    store = RunStore.open(tmp_path / "b")
    assert len(store.evaluations()) == 3 and store.result is None
    with open(tmp_path / "b" / EVALS, "a") as f:
        f.write('{"n": 3, "z": [0.1')  # and the kill tore the line being written
    bowl = Bowl()
    resumed = run.optimize(store, progress=quiet, objective=bowl)
    assert bowl.calls == n_full - 3  # the journal answered the first three
    assert resumed["final"] == full["final"] and resumed["iterations"] == full["iterations"]
    strip = lambda its: [{k: v for k, v in i.items() if k not in ("elapsed_s", "wall_s")} for i in its]  # noqa: E731 (wall time differs)
    assert strip(store.iterations()) == strip(RunStore(tmp_path / "a").iterations())
    # the journal (each line checked against its checksum on reading) and the design, byte for byte
    assert strip(store.evaluations()) == strip(RunStore(tmp_path / "a").evaluations())
    for name in ("design.json", "design.xml"):
        assert (tmp_path / "b" / name).read_bytes() == (tmp_path / "a" / name).read_bytes()


def test_resume_refuses_a_changed_config(tmp_path):
    with pytest.raises(KeyboardInterrupt):
        run.start(tmp_path / "r", config(), progress=quiet, objective=Bowl(dies_at=2))
    cfg = json.loads((tmp_path / "r" / "config.json").read_text())
    cfg["init"]["params"]["p1"] = 0.3
    cfg["spec"]["metric"] = "pq"
    (tmp_path / "r" / "config.json").write_text(json.dumps(cfg))
    with pytest.raises(RunError, match=r"changed since the run started \(init.params.p1 \(0.28 → 0.3\); "
                                       r"spec.metric \(\"smav\" → \"pq\"\)\)"):
        run.optimize(RunStore.open(tmp_path / "r"), progress=quiet, objective=Bowl())
    # a folder written before the frozen copy existed: the replay still catches the change
    (tmp_path / "r" / FROZEN).unlink()
    with pytest.raises(RunError, match="resume diverged at evaluation 0"):
        run.optimize(RunStore.open(tmp_path / "r"), progress=quiet, objective=Bowl())


def test_bad_run_folders(tmp_path):
    with pytest.raises(RunError, match="has no config.json"):
        RunStore.open(tmp_path)
    with pytest.raises(RunError, match="is not a folder"):
        RunStore.open(tmp_path / "nope")
    (tmp_path / "x").mkdir()
    (tmp_path / "x" / "config.json").write_text('{"robot": "dog-v3"}')
    with pytest.raises(RunError, match="not a legopt run config"):
        RunStore.open(tmp_path / "x")
    cfg = run_config(config())
    cfg["spec"]["wbc"]["kp_typo"] = 1.0
    with pytest.raises(RunError, match="spec.wbc: unknown key.*kp_typo"):
        load_config(cfg)
    assert main(["table", str(tmp_path)]) == 2
    assert main(["optimize", "--resume", "--out", str(tmp_path / "nope")]) == 2


def test_config_round_trip():
    cfg = json.loads(json.dumps(run_config(config(robot=V3, fixed=("a2", "xi"), options=Options(max_iter=7)))))
    back = load_config(cfg)
    assert back.robot is V3 and np.array_equal(back.p0, V3.defaults()) and back.spec == SPEC
    assert back.fixed == ("a2", "xi") and back.options.max_iter == 7
    del cfg["options"]["refused_step"]  # a folder written before the option existed: the old rejection value
    assert load_config(cfg).options.refused_step is None
    # keys earlier versions wrote, now derived: accepted where they equal what is derived, refused otherwise
    cfg["spec"]["wbc"] |= {"loop_alpha": 0.5 / 0.0083, "loop_beta": 1.0 / 0.0083, "tau_max": 60.0}
    assert load_config(cfg).spec == SPEC
    cfg["spec"]["wbc"]["tau_max"] = 40.0
    with pytest.raises(RunError, match="tau_max = 40.0 differs from dog-v3's torque limits"):
        load_config(cfg)


def test_infeasible_init_is_refused_before_any_iteration(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"robot": "dog-v3", "params": {"a1": 0.02, "a5": 0.05}}))
    assert main(["optimize", "--init", str(bad), "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert "upper_five_bar cannot close" in err and "a1" in err
    assert not (tmp_path / "run").exists()
    assert main(["optimize", "--init", "V3-NOPE", "--out", str(tmp_path / "run")]) == 2
    assert "presets: V3-SMAV+" in capsys.readouterr().err


def test_real_rollout_objective_resume(tmp_path):
    """The closed-loop objective (Dog V2 femur, 100 steps of NOMINAL TROT): kill after 3
    evaluations, resume, and end on exactly the uninterrupted run's design."""
    cfg = config(options=Options(max_iter=3))
    full = run.start(tmp_path / "a", cfg, progress=quiet)
    assert full["final"]["L"] < full["initial"]["L"]  # it improves SMAV
    with pytest.raises(KeyboardInterrupt):
        run.start(tmp_path / "b", cfg, progress=quiet, objective=Killed(spec_objective(V2F, SPEC, V2F.defaults()), 3))
    resumed = run.optimize(RunStore.open(tmp_path / "b"), progress=quiet)
    assert resumed["final"]["params"] == full["final"]["params"] and resumed["final"]["L"] == full["final"]["L"]
    # CLI on the finished runs: the table and the drawing
    assert main(["table", str(tmp_path / "a"), "--json"]) == 0
    assert main(["draw", str(tmp_path / "a"), str(tmp_path / "b"), "--out", str(tmp_path / "fig5.png")]) == 0
    assert (tmp_path / "fig5.png").stat().st_size > 10_000


def test_refused_starts_leave_no_folder(tmp_path, capsys):
    with pytest.raises(run.OptimizationError, match="initial design is refused: p1 = 0.100 m"):
        run.start(tmp_path / "r", config(V2F.vector({"p1": 0.1})), progress=quiet, objective=Bowl())
    assert not (tmp_path / "r").exists()
    with pytest.raises(KeyboardInterrupt):  # interrupted before a single evaluation was journaled
        run.start(tmp_path / "k", config(), progress=quiet, objective=Bowl(dies_at=0))
    assert not (tmp_path / "k").exists()
    assert main(["optimize", "--robot", "dog-v2-femur", "--fix", "a2", "--out", str(tmp_path / "f")]) == 2
    assert "cannot fix unknown parameter(s) a2; valid: p1" in capsys.readouterr().err
    assert not (tmp_path / "f").exists()


def test_cli_table_of_a_run_and_busy_folder(tmp_path, capsys):
    folder = tmp_path / "run"
    res = run.start(folder, config(spec=ObjectiveSpec(), p0=V2F.vector({"p1": 0.28})), progress=quiet, objective=Bowl())
    assert main(["optimize", "--out", str(folder), "--resume", "--json"]) == 0  # finished: returns the result
    assert json.loads(capsys.readouterr().out)["final"] == res["final"]
    assert main(["table", str(folder)]) == 0
    text = capsys.readouterr().out
    assert "280.0 → 170.0" in text and "SMAV 221.0 → 100.0" in text and "4 tasks × 508" in text, text
    assert main(["table", str(folder), "--csv"]) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))  # initial and optimized in columns of their own
    p1 = next(r for r in rows if r["quantity"] == "p1")
    assert (p1["run"], p1["robot"], p1["unit"]) == ("run", "dog-v2-femur", "m")
    assert float(p1["initial"]) == pytest.approx(0.28) and float(p1["optimized"]) == pytest.approx(0.17, abs=1e-4)
    with RunStore(folder).lock():
        with pytest.raises(RunError, match="in use by another legopt process"):
            with RunStore(folder).lock():
                pass


def test_restart_from_a_better_discarded_trial_point(tmp_path):
    """A gradient spike at the start (as at a near-singular linkage) makes every Armijo test fail;
    the better trial points the line search saw are not lost: L-BFGS-B restarts from the best."""
    res = run.start(tmp_path / "run", config(), progress=quiet, objective=Bowl(spike=True))
    assert res["restarts"] >= 1 and res["final"]["params"]["p1"] == pytest.approx(0.17, abs=1e-4)
    its = RunStore(tmp_path / "run").iterations()
    assert all(b["L"] <= a["L"] for a, b in zip(its, its[1:])) and len(its) == res["iterations"] + 1


class Opens(Bowl):
    """Its chains open (as at a dead point the controller does not carry a linkage through) for p1 < 0.15."""

    def value_and_grad(self, x, mode):
        L, aux, g = super().value_and_grad(x, mode)
        return L, {**aux, "loop_residual_max": 2e-2 if float(x[0]) < 0.15 else 1e-9,
                   "stance_height_error_max": 0.0}, g


def test_rollouts_the_controller_did_not_carry_out_are_refused(tmp_path):
    res = run.start(tmp_path / "run", config(), progress=quiet, objective=Opens(optimum=0.10))
    evals = RunStore.open(tmp_path / "run").evaluations()
    opened = [e for e in evals if e["status"] == "rejected" and "closed chain opened by 20 mm" in e.get("reason", "")]
    assert opened and res["final"]["params"]["p1"] == pytest.approx(0.15, abs=1e-4)  # the boundary
    # folders written before the option existed do not check it (they reproduce as they ran)
    old = run.start(tmp_path / "old", config(options=Options(max_loop_gap=None)), progress=quiet,
                    objective=Opens(optimum=0.10))
    assert old["final"]["params"]["p1"] < 0.15


class Wells:
    """Two wells over Dog V3's a1 and a3 (the rest fixed at the defaults), in range-scaled z: a narrow
    one at the start, L ≈ 90, and a wide one across the box, L ≈ 70, where a local method from the
    start cannot see it. `many` is the batched rollout's stand-in (values only); `dies_at` kills the
    `dies_at`-th batch (a Ctrl-C in the middle of CMA-ES)."""

    robot, free = V3, ("a1", "a3")
    START, NARROW, WIDE = np.array([0.14, 0.43]), np.array([0.15, 0.45]), np.array([0.75, 0.7])

    def __init__(self, dies_at=None):
        lo, hi = V3.bounds()
        self.idx = [V3.names.index(n) for n in self.free]
        self.lo, self.span = lo[self.idx], (hi - lo)[self.idx]
        self.dies_at, self.batches, self.calls = dies_at, 0, 0

    def p0(self):
        p = V3.defaults()
        p[self.idx] = self.lo + self.START * self.span
        return p

    def full(self, x):
        p = self.p0()
        p[self.idx] = x
        return p

    def _value(self, x):
        z = (np.asarray(x) - self.lo) / self.span
        a, b = np.exp(-np.sum((z - self.NARROW) ** 2) / 0.005), np.exp(-np.sum((z - self.WIDE) ** 2) / 0.1)
        L = 100 - 10 * a - 30 * b
        gz = 10 * a * 2 * (z - self.NARROW) / 0.005 + 30 * b * 2 * (z - self.WIDE) / 0.1
        aux = {"smav": L, "pq": -L, "pzr": 1.0, "barrier": 0.0, "cond_max": 0.0, "qp_primal_max": 0.0,
               "qp_dual_max": 0.0}
        return L, aux, gz / self.span

    def value_and_grad(self, x, mode):
        self.calls += 1
        return self._value(x)

    def many(self, X):
        if self.batches == self.dies_at:
            raise KeyboardInterrupt
        self.batches += 1
        return [dict(zip(("L", "aux"), self._value(x)[:2])) for x in X]


CMA = Options(method="cma+lbfgs", generations=12, sigma=0.2)
FIXED = tuple(n for n in V3.names if n not in Wells.free)


def test_cma_then_lbfgs_finds_the_well_lbfgs_alone_cannot(tmp_path):
    """L-BFGS-B from the start stays in the narrow well; CMA-ES finds the wide one and L-BFGS-B
    polishes its best design to the well's bottom (a gradient that vanishes)."""
    w = Wells()
    local = run.start(tmp_path / "lbfgs", config(w.p0(), robot=V3, fixed=FIXED), progress=quiet, objective=Wells())
    both = run.start(tmp_path / "cma", config(w.p0(), CMA, robot=V3, fixed=FIXED), progress=quiet, objective=Wells())
    assert local["final"]["L"] > 89.0 and local["method"] == "lbfgs"
    assert both["final"]["L"] < 70.01 and both["method"] == "cma+lbfgs" and both["gtol_met"]
    assert both["cma_evaluations"] > 12 and both["evaluations"] > both["cma_evaluations"]
    evals = RunStore(tmp_path / "cma").evaluations()
    assert all(e["grad"] is None for e in evals if e.get("phase") == "cma")
    alone = run.start(tmp_path / "alone", config(w.p0(), Options(method="cma", generations=12, sigma=0.2), robot=V3,
                                                 fixed=FIXED), progress=quiet, objective=Wells())
    assert alone["status"] == "generations" and alone["iterations"] == 0 and alone["final"]["L"] < 71.0
    assert alone["projected_grad_scaled_inf"] is None  # CMA-ES alone has no gradient to report


def test_cma_run_killed_and_resumed_retraces_its_generations(tmp_path):
    w = Wells()
    cfg = config(w.p0(), CMA, robot=V3, fixed=FIXED)
    full = run.start(tmp_path / "a", cfg, progress=quiet, objective=Wells())
    with pytest.raises(KeyboardInterrupt):  # killed in the middle of the 6th generation
        run.start(tmp_path / "b", cfg, progress=quiet, objective=Wells(dies_at=6))
    again = Wells()
    resumed = run.optimize(RunStore.open(tmp_path / "b"), progress=quiet, objective=again)
    assert resumed["final"] == full["final"] and again.batches == 12 + 1 - 6  # the journal answered the rest
    strip = lambda evs: [{k: v for k, v in e.items() if k != "wall_s"} for e in evs]  # noqa: E731
    assert strip(RunStore(tmp_path / "b").evaluations()) == strip(RunStore(tmp_path / "a").evaluations())


def test_cma_needs_two_free_parameters(tmp_path, capsys):
    """Through the command line: Dog V2's femur study has one; refused in one line, no folder left."""
    from helpers import assert_one_line_error

    assert_one_line_error(main, ["optimize", "--robot", "dog-v2-femur", "--method", "cma", "--steps", "100",
                                 "--out", str(tmp_path / "run")], capsys, "needs 2 or more free parameters")
    assert not (tmp_path / "run").exists()


@pytest.mark.slow
def test_cma_then_lbfgs_through_the_cli_on_dog_v3(tmp_path, capsys):
    """`legopt optimize --method cma+lbfgs` on the real rollout (Dog V3 at V3-PZR, a reduced horizon):
    the run folder holds both phases, and the result is no worse than CMA-ES's best."""
    out = tmp_path / "run"
    assert main(["optimize", "--robot", "dog-v3", "--init", "V3-PZR", "--metric", "pzr", "--tasks", "stand,nominal-trot",
                 "--steps", "100", "--method", "cma+lbfgs", "--generations", "2", "--max-iter", "1",
                 "--out", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    evals = RunStore(out).evaluations()
    cma = [e for e in evals if e.get("phase") == "cma" and e["status"] == "ok"]
    assert d["method"] == "cma+lbfgs" and d["cma_evaluations"] == 1 + 2 * 10  # the start, two generations of 10
    assert d["final"]["L"] <= min(e["L"] for e in cma)


def test_a_refused_point_says_whether_its_rollout_diverged_or_only_its_gradient():
    """The journal's reason tells a diverged rollout (a non-finite L: Dog V3's bound study, docs/results.md)
    from a non-finite gradient at a finite L, and passes a good point."""
    from legopt.optimize.journal import rejection

    aux = {"qp_primal_max": 1e-12, "qp_dual_max": 1e-12}
    assert rejection(aux, float("nan"), np.zeros(2), (None, None)) == "the rollout diverged: a non-finite objective"
    assert rejection(aux, 1.0, np.array([0.0, np.inf]), (None, None)) == "a non-finite gradient at a finite objective"
    assert rejection(aux, 1.0, np.zeros(2), (None, None)) is None
