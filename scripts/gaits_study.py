"""Every gait of tasks/gaits.toml on Dog V2 and the default Dog V3, in our simulator and in MuJoCo
(issue 20): metrics, tracking figures, falls; JSON for docs/results.md and a markdown table.

    python scripts/gaits_study.py [--tasks tasks/gaits.toml] [--out docs/results/gaits.json]
"""
import argparse
import json
import time

import legopt  # noqa: F401
from legopt.designs import get_robot
from legopt.files import strict
from legopt.sim import tasks as tk
from legopt.sim.evaluate import evaluate
from legopt.sim.problem import problem
from legopt.validate.loop import validate

ROBOTS = ("dog-v2", "dog-v3")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tasks", default="tasks/gaits.toml")
    ap.add_argument("--out", default="docs/results/gaits.json")
    args = ap.parse_args()
    ts = tk.load(args.tasks)
    out = {}
    for name in ROBOTS:
        r = get_robot(name)
        prob = problem(r, ts)
        ev = evaluate(prob, r.defaults())
        ev.pop("trajectories")
        out[name] = {"legopt": ev["tasks"], "mujoco": {}}
        for t in ts:
            t0 = time.perf_counter()
            v = validate(prob, r.defaults(), t.name).to_dict()
            out[name]["mujoco"][t.name] = {k: v[k] for k in ("fell", "fall_time", "cause", "metrics", "tracking")}
            print(f"{name} {t.name}: MuJoCo {'fell: ' + v['cause'] if v['fell'] else 'no fall'} "
                  f"({time.perf_counter() - t0:.0f} s)", flush=True)
    with open(args.out, "w") as f:
        json.dump(strict(out), f, indent=1)
    print(table(out))


def table(out) -> str:
    head = ("| robot | gait | engine | PZR (W) | height err (mm) | roll/pitch (°) | stride speed err / tol (m/s) "
            "| heading err (°) | τ max (N m) | stance drift (mm) | fell |")
    rows = [head, "|" + " --- |" * 11]
    for robot, v in out.items():
        for task in v["legopt"]:
            for eng in ("legopt", "mujoco"):
                x = v[eng][task]
                f, m = x["tracking"], x["metrics"]
                dv = f.get("stride_speed_error_max_m_s")
                rows.append(
                    f"| {robot} | {task} | {eng} | {m['pzr']:.2f} | {f['height_error_max_m'] * 1e3:.1f} | "
                    f"{f['roll_pitch_max_deg']:.2f} | "
                    + (f"{dv:.3f} / {f['stride_speed_tolerance_m_s']:.2f}" if dv is not None else "–")
                    + f" | {f.get('heading_error_max_deg', 0):.2f} | {f['torque_max_Nm']:.1f} | "
                    f"{f['stance_drift_max_m'] * 1e3:.1f} | "
                    + (f"at {x['fall_time']:.2f} s: {x['cause'].split(';')[0]}" if x.get("fell") else "no")
                    + " |")
    return "\n".join(rows)


if __name__ == "__main__":
    main()
