"""Throughput of batched evaluation (`Objective.many`: B designs on one flat (design, task) vmap
axis) against batch size, for the value and for value + reverse gradient, in one process; then
against worker count: `DesignPool`, W worker processes (spawned once, each with its compiled
objective) evaluating b designs each in one call, designs/s = W·b / wall time of the call.

    python benchmarks/batch.py [--steps 127] [--sizes 1,2,4,8] [--workers 1,2] [--per-worker 1,2,4]
                               [--json docs/benchmarks/batch.json]

Dog V3 at its default design perturbed within the bounds, the four tasks of Table I. Runs
unchanged on a GPU (JAX picks the device); the numbers in docs/performance.md say which machine.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

import jax  # noqa: E402

import legopt  # noqa: E402,F401
from legopt.designs import get_robot  # noqa: E402
from legopt.optimize.objective import ObjectiveSpec, spec_objective  # noqa: E402
from legopt.optimize.split import DesignPool  # noqa: E402


def designs(robot, n, seed=0):
    """n feasible designs near the default (steps of 2 % of each range)."""
    from legopt.errors import InfeasibleDesignError
    from legopt.sim.initial_state import solve_initial_state

    rng = np.random.default_rng(seed)
    lo, hi = robot.bounds()
    p0, out = robot.defaults(), []
    while len(out) < n:
        p = np.clip(p0 + rng.normal(0, 0.02, len(p0)) * (hi - lo), lo, hi)
        try:
            solve_initial_state(robot, p)
            out.append(p)
        except InfeasibleDesignError:
            pass
    return np.array(out)


def timed(f, repeats=3):
    f()  # compile (or load from the cache)
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return min(ts)


def over_workers(obj, X, workers, per_worker, repeats=3):
    """Rows of W workers × b designs each (`DesignPool`: W·b rows, b a worker): the wall time of one
    call, min over repeats after one call that compiles or loads."""
    rows = []
    for W in workers:
        with DesignPool(obj, W) as pool:
            for b in per_worker:
                for grad in (False, True):
                    t = timed(lambda n=W * b, grad=grad, pool=pool: pool.many(X[:n], grad=grad), repeats)
                    rows.append({"workers": W, "per_worker": b, "grad": grad, "wall_s": t, "designs_per_s": W * b / t})
                    print(rows[-1], flush=True)
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=127)
    ap.add_argument("--sizes", default="1,2,4,8")
    ap.add_argument("--workers", default="1,2", help="worker counts (empty: skip)")
    ap.add_argument("--per-worker", default="1,2,4", help="designs per worker and call")
    ap.add_argument("--json", default=str(ROOT / "docs" / "benchmarks" / "batch.json"))
    args = ap.parse_args()
    robot = get_robot("dog-v3")
    spec = ObjectiveSpec(metric="smav", steps=args.steps)
    obj = spec_objective(robot, spec, robot.defaults())
    sizes = [int(s) for s in args.sizes.split(",")]
    workers = [int(w) for w in args.workers.split(",") if w]
    per_worker = [int(b) for b in args.per_worker.split(",")]
    X = designs(robot, max(sizes + [max(workers or [1]) * max(per_worker)]))
    single_v = timed(lambda: obj.value(X[0]))
    single_g = timed(lambda: obj.value_and_grad(X[0]))
    rows = []
    for B in sizes:
        tv = timed(lambda: obj.many(X[:B]))
        tg = timed(lambda: obj.many(X[:B], grad=True))
        rows.append({"batch": B, "value_s": tv, "value_and_grad_s": tg,
                     "designs_per_s_value": B / tv, "designs_per_s_grad": B / tg,
                     "cost_per_design_vs_single_value": tv / B / single_v,
                     "cost_per_design_vs_single_grad": tg / B / single_g})
        print(rows[-1], flush=True)
    out = {"device": str(jax.devices()[0]), "cores": os.cpu_count(), "steps": args.steps, "tasks": 4,
           "single_value_s": single_v, "single_value_and_grad_s": single_g, "batches": rows,
           "workers": over_workers(obj, X, workers, per_worker) if workers else []}
    Path(args.json).write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps({k: v for k, v in out.items() if k not in ("batches", "workers")}, indent=2))


if __name__ == "__main__":
    main()
