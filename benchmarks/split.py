"""Value + reverse gradient of one Dog V3 design (paper:V3-PZR, 4 tasks × 508 steps) in one
process against the four tasks split over two worker processes (optimize/split.py), timed in
turn, round after round, in one run: minimum and median of each, their ratio, and how far the two
values and gradients differ.

    python benchmarks/split.py [--rounds 7] [--json docs/benchmarks/split.json]

Target (issue 19): ≤ 1.2 s wall using both cores.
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

import legopt  # noqa: E402,F401
from legopt.designs import get_robot  # noqa: E402
from legopt.optimize.objective import ObjectiveSpec, spec_objective  # noqa: E402
from legopt.optimize.split import SplitObjective  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--json", default=str(ROOT / "docs" / "benchmarks" / "split.json"))
    args = ap.parse_args()
    robot = get_robot("dog-v3")
    p = robot.vector(robot.presets["paper:V3-PZR"])
    obj = spec_objective(robot, ObjectiveSpec(metric="pzr"), p)
    split = SplitObjective(obj, args.workers)
    try:
        t0 = time.perf_counter()
        one = obj.value_and_grad(p)
        compile_one = time.perf_counter() - t0
        t0 = time.perf_counter()
        two = split.value_and_grad(p)
        compile_two = time.perf_counter() - t0
        times = {"one process": [], f"{args.workers} workers": []}
        for _ in range(args.rounds):
            for name, f in (("one process", obj), (f"{args.workers} workers", split)):
                t0 = time.perf_counter()
                f.value_and_grad(p)
                times[name].append(time.perf_counter() - t0)
    finally:
        split.close()
    stats = {k: {"min_s": min(v), "median_s": float(np.median(v))} for k, v in times.items()}
    a, b = stats["one process"], stats[f"{args.workers} workers"]
    out = {"cores": os.cpu_count(), "workers": args.workers, "design": "paper:V3-PZR", "tasks": 4, "steps": 508,
           "first_call_s": {"one process": compile_one, f"{args.workers} workers": compile_two},
           "timings": stats, "speedup_min": a["min_s"] / b["min_s"], "speedup_median": a["median_s"] / b["median_s"],
           "value_rel_diff": abs(one[0] - two[0]) / abs(one[0]),
           "grad_rel_diff": float(np.abs(one[2] - two[2]).max() / np.abs(one[2]).max()),
           "target_s": 1.2, "met": b["min_s"] <= 1.2}
    Path(args.json).write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
