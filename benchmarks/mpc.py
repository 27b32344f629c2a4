"""What the centroidal MPC costs (issue 31): the objective's value and value + reverse gradient over
the same tasks with the heuristic planner and with the MPC (`planner = "mpc"` on every task), all
compiled in one process and called in turn, round after round; the ratios are measured in this run.

Two task sets: Table I's four tasks (the paper's objective, as if it asked for the MPC), and the bound
and pronk of tasks/dynamic.toml.

    python benchmarks/mpc.py [--robot dog-v3] [--steps 254] [--repeat 7] [--out docs/benchmarks/mpc.json]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import time

import jax
import jax.numpy as jnp
import numpy as np

from legopt import metrics as mt
from legopt.designs import get_robot
from legopt.optimize.objective import ObjectiveSpec, design_losses
from legopt.sim import tasks as tk


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--robot", default="dog-v3")
    ap.add_argument("--steps", type=int, default=254)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--out", default="docs/benchmarks/mpc.json")
    args = ap.parse_args()

    robot = get_robot(args.robot)
    p = jnp.asarray(robot.defaults())
    guess = jnp.asarray(robot.initial_guess(np.asarray(p)))
    sets = {"table-1": tk.tasks(tk.DEFAULT), "dynamic": tk.load("tasks/dynamic.toml")}
    compiled = {}
    for name, ts in sets.items():
        for planner in ("heuristic", "mpc"):
            spec = ObjectiveSpec(metric="smav", tasks=tuple(dataclasses.replace(t, planner=planner) for t in ts),
                                 steps=args.steps)
            problem, barrier, which = spec.problem(robot), spec.condition_barrier, list(mt.METRICS).index("smav")
            f = lambda x, pb=problem, br=barrier: design_losses(pb, br, x, guess)[0][which]  # noqa: E731
            t0 = time.perf_counter()
            compiled[(name, planner, "value")] = jax.jit(f).lower(p).compile()
            compiled[(name, planner, "gradient")] = jax.jit(jax.value_and_grad(f)).lower(p).compile()
            print(f"compiled {name} / {planner} in {time.perf_counter() - t0:.0f} s", flush=True)
    times = {k: [] for k in compiled}
    for _ in range(args.repeat):
        for k, c in compiled.items():
            t0 = time.perf_counter()
            jax.block_until_ready(c(p))
            times[k].append(time.perf_counter() - t0)
    ms = {k: float(np.median(v)) / args.steps * 1e3 for k, v in times.items()}  # per step, all tasks vmapped

    res = {"machine": {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count(),
                       "jax": jax.__version__, "backend": jax.default_backend()},
           "robot": args.robot, "steps": args.steps, "repeat": args.repeat,
           "unit": "ms per step, the set's tasks vmapped, medians", "sets": {}}
    print(f"{args.robot}, {args.steps} steps, medians of {args.repeat} rounds, ms per step")
    for name, ts in sets.items():
        row = {"tasks": [t.name for t in ts]}
        for what in ("value", "gradient"):
            h, m = ms[(name, "heuristic", what)], ms[(name, "mpc", what)]
            row[what] = {"heuristic_ms": h, "mpc_ms": m, "ratio": m / h}
            print(f"  {name:8s} {what:8s} heuristic {h:7.3f}  mpc {m:7.3f}  ratio {m / h:5.2f}")
        res["sets"][name] = row
    with open(args.out, "w") as fh:
        json.dump(res, fh, indent=1)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
