"""Table II (the eight runs of examples/table2.toml) as one sweep on local worker processes: wall
time against the sequential compute the committed runs recorded, and whether every run ends
exactly where the committed one (made one by one) ended.

    python benchmarks/sweep.py [--workers 2] [--out /tmp/legopt-sweep] [--json docs/benchmarks/sweep.json]

The compile cache is whatever the machine has (say which in the JSON: a cold one adds ~30 s per
worker and robot). The target (issue 19): ≤ 9 min on this 2-core machine, from 18 min sequential.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

import legopt  # noqa: E402,F401
from legopt.optimize.store import RunStore  # noqa: E402
from legopt.optimize.sweep import read_sweep, run_sweep  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--file", default=str(ROOT / "examples" / "table2.toml"))
    ap.add_argument("--out", default="/tmp/legopt-sweep")
    ap.add_argument("--json", default=str(ROOT / "docs" / "benchmarks" / "sweep.json"))
    args = ap.parse_args()

    jobs, committed, _ = read_sweep(args.file)
    shutil.rmtree(args.out, ignore_errors=True)
    jobs = [replace(j, out=os.path.join(args.out, j.name)) for j in jobs]
    t0 = time.perf_counter()
    done = run_sweep(jobs, args.workers, progress=True)
    wall = time.perf_counter() - t0
    rows, sequential = [], 0.0
    for d in done:
        ref = RunStore(Path(committed) / d["name"]).result
        sequential += ref["elapsed_s"]
        if d["status"] != "finished":
            rows.append({"name": d["name"], "status": d["status"], "error": d.get("error")})
            continue
        got = d["result"]
        p_ref, p_got = (np.array(list(r["final"]["params"].values())) for r in (ref, got))
        rows.append({"name": d["name"], "status": got["status"], "iterations": got["iterations"],
                     "evaluations": got["evaluations"], "evaluation_s": got["elapsed_s"],
                     "same_path": got["evaluations"] == ref["evaluations"] and got["iterations"] == ref["iterations"],
                     "final_params_max_abs_diff": float(np.abs(p_got - p_ref).max()),
                     "final_L_rel_diff": abs(got["final"]["L"] - ref["final"]["L"]) / abs(ref["final"]["L"])})
    out = {"workers": args.workers, "cores": os.cpu_count(), "wall_s": wall,
           "committed_sequential_evaluation_s": sequential, "speedup_vs_sequential": sequential / wall,
           "target_wall_s": 540.0, "met": wall <= 540.0,
           "compile_cache": legopt.jax.config.jax_compilation_cache_dir, "runs": rows}
    Path(args.json).write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps({k: v for k, v in out.items() if k != "runs"}, indent=2))
    for r in rows:
        print(r)


if __name__ == "__main__":
    main()
