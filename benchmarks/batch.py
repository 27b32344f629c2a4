"""Throughput of batched evaluation (`Objective.many`: B designs on one flat (design, task) vmap
axis) against batch size, for the value and for value + reverse gradient, in one process (worker
processes: benchmarks/sweep.py).

    python benchmarks/batch.py [--steps 127] [--sizes 1,2,4,8] [--json docs/benchmarks/batch.json]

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
from legopt.optimize.objective import ObjectiveSpec, make_objective  # noqa: E402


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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=127)
    ap.add_argument("--sizes", default="1,2,4,8")
    ap.add_argument("--json", default=str(ROOT / "docs" / "benchmarks" / "batch.json"))
    args = ap.parse_args()
    robot = get_robot("dog-v3")
    spec = ObjectiveSpec(metric="smav", steps=args.steps)
    obj = make_objective(robot, spec, robot.defaults())
    sizes = [int(s) for s in args.sizes.split(",")]
    X = designs(robot, max(sizes))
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
           "single_value_s": single_v, "single_value_and_grad_s": single_g, "batches": rows}
    Path(args.json).write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps({k: v for k, v in out.items() if k != "batches"}, indent=2))


if __name__ == "__main__":
    main()
