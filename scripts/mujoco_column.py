"""The MuJoCo column of Table II: weighted SMAV / PQ / PZR (Table I weights) in MuJoCo beside our
simulator's, per design, with falls. Reads the JSON of `legopt validate --task all --json`.

    python scripts/mujoco_column.py docs/results/mujoco docs/results/runs > docs/results/mujoco_column.md
"""

import json
import sys
from pathlib import Path

from legopt.sim.tasks import TASKS

WEIGHTS = {name: t.weight for name, t in TASKS.items()}

out_dir, runs = Path(sys.argv[1]), Path(sys.argv[2])
rows = ["| design | simulator: SMAV / PQ / PZR | MuJoCo: SMAV / PQ / PZR | MuJoCo ÷ simulator | falls in MuJoCo | max loop gap (mm) | max height error (mm) |",
        "| --- | --- | --- | --- | --- | --- | --- |"]
ORDER = ["Dog-V2", "V3-SMAV+", "V3-SMAV", "V3-PQ+", "V3-PQ", "V3-PZR+", "V3-PZR"]  # Table II's
for name in [n for n in ORDER if (out_dir / f"{n}.validate.json").exists()]:
    f = out_dir / f"{name}.validate.json"
    d = json.loads(f.read_text())
    tasks = d["tasks"]
    w = sum(WEIGHTS[t] for t in tasks)
    mj = {k: sum(WEIGHTS[t] * tasks[t]["metrics"][k] for t in tasks) / w for k in ("smav", "pq", "pzr")}
    if name == "Dog-V2":
        from legopt.designs import get_robot
        from legopt.sim.evaluate import evaluate
        from legopt.sim.problem import problem

        r = get_robot("dog-v2")
        ours = evaluate(problem(r), r.defaults())["weighted"]
    else:
        ours = json.loads((runs / name / "result.json").read_text())["final"]
    falls = [f"{t} at {v['fall_time']:.2f} s ({v['cause']})" for t, v in tasks.items() if v["fell"]]
    gap = max(v["tracking"].get("loop_residual_max_m", 0.0) for v in tasks.values()) * 1e3
    dz = max(v["tracking"].get("height_error_max_m", float("nan")) for v in tasks.values()) * 1e3
    ratio = " / ".join(f"{mj[k] / ours[k]:.2f}" for k in ("smav", "pq", "pzr"))
    rows.append(f"| {name} | {ours['smav']:.1f} / {ours['pq']:.1f} / {ours['pzr']:.2f} | {mj['smav']:.1f} / {mj['pq']:.1f} / "
                f"{mj['pzr']:.2f} | {ratio} | {'; '.join(falls) or 'none'} | {gap:.3f} | {dz:.1f} |")
print("\n".join(rows))
