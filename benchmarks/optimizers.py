"""The same objective minimized three ways under equal wall-time budgets: L-BFGS-B on the exact
(adjoint) gradient — legopt's optimizer —, L-BFGS-B on central differences (the paper's method,
`--mode fd`), and CMA-ES (the `cma` package, each population evaluated in one batched rollout,
`Objective.many`). Best objective so far against rollouts and against wall time; JSON and a plot.

    pip install 'legopt[bench]'     # cma
    python benchmarks/optimizers.py [--budget 150] [--problems V3-SMAV+,V3-PZR]

Rollouts counted: an exact-gradient evaluation is one rollout (forward and adjoint), an FD
evaluation 1 + 2·n_free, a CMA-ES candidate one. Compilation is done before the clocks start.
Refused points (the journal's rules: chains that cannot close, a failed QP, a chain that opened, a
foot off the ground) count as spent evaluations; CMA-ES gets them as the worst value of their
generation plus |that value|.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

import legopt  # noqa: E402,F401
from legopt.optimize import run  # noqa: E402
from legopt.optimize.config import Options  # noqa: E402
from legopt.optimize.journal import rejection  # noqa: E402
from legopt.optimize.objective import make_objective  # noqa: E402
from legopt.optimize.run_file import resolve  # noqa: E402
from legopt.optimize.run import OptimizationError  # noqa: E402
from legopt.optimize.store import RunStore  # noqa: E402

NOTES: dict[str, str] = {}  # why a method made no progress
BEST: dict[str, dict] = {}  # CMA-ES's best design of each problem (free parameters), to validate it

PROBLEMS = {
    "V3-SMAV+": {"robot": "dog-v3", "metric": "smav", "init": "V3-SMAV+", "fix": ("a2", "xi")},
    "V3-PZR": {"robot": "dog-v3", "metric": "pzr", "init": "V3-PZR"},
}
LIMITS = (Options.max_loop_gap, Options.max_stance_error)


class BudgetSpent(Exception):
    pass


class Budgeted:
    """The objective, refusing to start an evaluation once `budget` seconds have passed."""

    def __init__(self, obj, budget):
        self.obj, self.budget, self.t0 = obj, budget, time.perf_counter()

    def __getattr__(self, name):
        return getattr(self.obj, name)

    def value_and_grad(self, x, mode="reverse"):
        if time.perf_counter() - self.t0 > self.budget:
            raise BudgetSpent
        return self.obj.value_and_grad(x, mode)


def _trace(records, per_eval):
    best, out, t, n = np.inf, [], 0.0, 0
    for r in records:
        t += r["wall_s"]
        n += per_eval
        if r["status"] == "ok":
            best = min(best, r["L"])
        out.append((n, t, best if np.isfinite(best) else None))
    return out


def lbfgs(name, entries, mode, budget):
    cfg = resolve({**entries, "options": {"mode": mode, "max_iter": 1000}})
    obj = make_objective(cfg.robot, cfg.spec, cfg.p0, cfg.fixed)
    x0 = cfg.p0[[cfg.robot.names.index(n) for n in obj.free]]
    obj.value_and_grad(x0, "reverse")  # compiled (or loaded) before the clock starts
    obj.value(x0)
    folder = Path(tempfile.mkdtemp()) / name
    try:
        try:
            run.start(folder, cfg, lambda m: None, Budgeted(obj, budget))
        except BudgetSpent:
            pass
        except OptimizationError as e:  # e.g. FD at a design so close to failing that a perturbed rollout fails
            NOTES[f"{name}, {mode}"] = str(e)
            return []
        records = RunStore(folder).evaluations()
    finally:
        shutil.rmtree(folder.parent, ignore_errors=True)
    return _trace(records, 1 if mode == "reverse" else 1 + 2 * len(obj.free))


def cmaes(entries, budget, seed=1, sigma=0.1):
    import cma

    cfg = resolve(entries)
    obj = make_objective(cfg.robot, cfg.spec, cfg.p0, cfg.fixed)
    idx = [cfg.robot.names.index(n) for n in obj.free]
    lo, hi = (b[idx] for b in cfg.robot.bounds())
    z0 = (cfg.p0[idx] - lo) / (hi - lo)
    es = cma.CMAEvolutionStrategy(z0, sigma, {"bounds": [0, 1], "seed": seed, "verbose": -9})
    obj.many(lo + np.array(es.ask()) * (hi - lo))  # compiled before the clock starts (a throwaway generation)
    es = cma.CMAEvolutionStrategy(z0, sigma, {"bounds": [0, 1], "seed": seed, "verbose": -9})
    out, best, n, t0 = [], np.inf, 0, time.perf_counter()
    while time.perf_counter() - t0 < budget:
        Z = es.ask()
        t_gen = time.perf_counter()
        res = obj.many(lo + np.array(Z) * (hi - lo))
        dt = (time.perf_counter() - t_gen) / len(Z)
        vals = [None if ("error" in r or rejection(r["aux"], r["L"], np.zeros(1), LIMITS)) else r["L"] for r in res]
        ok = [v for v in vals if v is not None]
        worst = max(ok) if ok else (out[-1][2] if out and out[-1][2] is not None else 1.0)
        es.tell(Z, [v if v is not None else worst + abs(worst) for v in vals])
        for z, v in zip(Z, vals):
            n += 1
            if v is not None and v < best:
                best = v
                BEST[f"CMA-ES at {entries['init']}"] = dict(zip(obj.free, map(float, lo + np.asarray(z) * (hi - lo))))
            out.append((n, (out[-1][1] if out else 0.0) + dt, best if np.isfinite(best) else None))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--budget", type=float, default=150.0, help="wall seconds per method and problem")
    ap.add_argument("--problems", default="V3-SMAV+,V3-PZR")
    ap.add_argument("--methods", default="exact,fd,cma", help="comma list of exact, fd, cma")
    ap.add_argument("--json", default=str(ROOT / "docs" / "benchmarks" / "optimizers.json"))
    ap.add_argument("--png", default=str(ROOT / "docs" / "benchmarks" / "optimizers.png"))
    args = ap.parse_args()
    results = {}
    for prob in args.problems.split(","):
        e = PROBLEMS[prob]
        results[prob] = {}
        chosen = args.methods.split(",")
        for key, method, f in (("exact", "L-BFGS, exact gradient", lambda: lbfgs(prob, e, "reverse", args.budget)),
                               ("fd", "L-BFGS, central differences", lambda: lbfgs(prob, e, "fd", args.budget)),
                               ("cma", "CMA-ES", lambda: cmaes(e, args.budget))):
            if key not in chosen:
                continue
            trace = f()
            results[prob][method] = trace
            last = trace[-1] if trace else (0, 0.0, None)
            print(f"{prob:9s} {method:28s} rollouts {last[0]:5d}  {last[1]:6.1f} s  best {last[2]}", flush=True)
    summary = {}
    for prob, methods in results.items():
        cma_best = methods["CMA-ES"][-1][2] if methods.get("CMA-ES") else None
        ex = methods.get("L-BFGS, exact gradient", [])
        reach = next(((n, t) for n, t, b in ex if b is not None and cma_best is not None and b <= cma_best), None)
        summary[prob] = {
            "best": {m: (tr[-1][2] if tr else None) for m, tr in methods.items()},
            "rollouts": {m: (tr[-1][0] if tr else 0) for m, tr in methods.items()},
            "exact_reaches_cma_best_at": None if reach is None else {"rollouts": reach[0], "wall_s": reach[1]},
            "cma_rollouts_to_its_best": next((n for n, t, b in methods.get("CMA-ES", []) if b == cma_best), None),
        }
    out = {"budget_s": args.budget, "cores": os.cpu_count(), "summary": summary, "notes": NOTES, "cma_best_designs": BEST,
           "traces": {p: {m: [list(r) for r in tr] for m, tr in ms.items()} for p, ms in results.items()}}
    Path(args.json).write_text(json.dumps(out, indent=1) + "\n")
    print(json.dumps({"summary": summary, "notes": NOTES}, indent=2))
    _plot(results, args.png)


def _plot(results, png):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11, 3.6 * len(results)))
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(results), 2, squeeze=False)
    for row, (prob, methods) in zip(axes, results.items()):
        for m, tr in methods.items():
            tr = [r for r in tr if r[2] is not None]
            if not tr:
                continue
            n, t, b = zip(*tr)
            row[0].step(n, b, where="post", label=m)
            row[1].step(t, b, where="post", label=m)
        row[0].set_xscale("log")
        row[0].set_xlabel("rollouts")
        row[1].set_xlabel("wall time (s)")
        for a in row:
            a.set_ylabel(f"{prob}: best L")
            a.grid(alpha=0.3)
        row[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main()
