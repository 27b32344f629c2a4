"""Cost of a rollout step: a robot read from a file against the built-in Dog V2 (issue 17: an
imported Go2 costs no more per step). Both objectives — value, and value + reverse gradient,
4 tasks × N steps — are compiled first, then timed in turn, round after round, in one process.

    python benchmarks/robots.py [--steps 508] [--repeat 7] [--robot robots/go2.toml] [--out docs/benchmarks/robots.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import jax
import numpy as np

from legopt.designs import get_robot
from legopt.optimize.objective import ObjectiveSpec, spec_objective
from legopt.sim.tasks import gait_for


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=508)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--robot", default="robots/go2.toml")
    ap.add_argument("--baseline", default="dog-v2")
    ap.add_argument("--out", default="docs/benchmarks/robots.json")
    args = ap.parse_args()
    robots = {name: get_robot(name) for name in (args.baseline, args.robot)}
    objs = {name: spec_objective(r, ObjectiveSpec(steps=args.steps, gait=gait_for(r)), r.defaults())
            for name, r in robots.items()}
    compile_s = {}
    for name, obj in objs.items():
        t0 = time.perf_counter()
        obj.value(robots[name].defaults())
        obj.value_and_grad(robots[name].defaults())
        compile_s[name] = time.perf_counter() - t0
    times = {(name, mode): [] for name in objs for mode in ("value", "value_and_grad")}
    for _ in range(args.repeat):
        for name, obj in objs.items():
            x = robots[name].defaults()
            for mode, call in (("value", obj.value), ("value_and_grad", obj.value_and_grad)):
                t0 = time.perf_counter()
                call(x)
                times[(name, mode)].append(time.perf_counter() - t0)
    step = {f"{name} {mode}": float(np.median(v)) / (4 * args.steps) * 1e3 for (name, mode), v in times.items()}
    res = {"machine": {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count(), "jax": jax.__version__},
           "steps": args.steps, "tasks": 4, "repeat": args.repeat, "unit": "ms per task-step, medians",
           "robots": {name: {"nv": r.topology.nv, "bodies": r.topology.nb, "loops": len(r.topology.loops)}
                      for name, r in robots.items()},
           "compile_s": compile_s, "step_ms": step,
           "ratio_value": step[f"{args.robot} value"] / step[f"{args.baseline} value"],
           "ratio_value_and_grad": step[f"{args.robot} value_and_grad"] / step[f"{args.baseline} value_and_grad"]}
    print(f"ms per task-step (4 tasks × {args.steps} steps, medians of {args.repeat}):")
    for k, v in step.items():
        print(f"  {k:40s} {v:.3f}")
    print(f"  {args.robot} / {args.baseline}: value {res['ratio_value']:.2f}, value + gradient {res['ratio_value_and_grad']:.2f}")
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(res, indent=2) + "\n")


if __name__ == "__main__":
    main()
