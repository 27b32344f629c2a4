"""Sloping ground in both engines (issue 32): Dog V2, Dog V3, Go2 and Solo-12 on tasks/slopes.toml
(10° up, down and across, a stand on a compound slope), and how steep a plane each climbs and
descends at the nominal trot's 0.4 m/s (5°…25°, uphill and downhill), in our simulator (the plane's
frame, gravity turned) and in MuJoCo (the plane itself turned, real contacts), 508 steps each.

    python scripts/slopes.py [--out docs/results/terrain]

Writes slopes.json (every run's metrics, tracking figures and falls) and slopes.md (the tables of
docs/results.md).
"""

import argparse
import json
from dataclasses import replace
from pathlib import Path

from legopt.designs import get_robot
from legopt.files import strict
from legopt.sim import tasks as tk
from legopt.sim.evaluate import evaluate
from legopt.sim.problem import problem
from legopt.validate.loop import validate

ROOT = Path(__file__).resolve().parent.parent
ROBOTS = {"dog-v2": "dog-v2", "dog-v3": "dog-v3", "go2": str(ROOT / "robots/go2.toml"),
          "solo12": str(ROOT / "robots/solo12.toml")}
ANGLES = (5.0, 10.0, 15.0, 20.0, 25.0)


def steepness_tasks():
    """Uphill and downhill trots at each angle, in sets of four (Table I's compiled batch size)."""
    trot = tk.Task("trot", None, 0.4, "trot", 1.0)
    ts = [replace(trot, name=f"{'up' if s > 0 else 'down'}-{abs(s):g}", slope=s) for a in ANGLES for s in (a, -a)]
    while len(ts) % 4:
        ts.append(replace(trot, name=f"flat-{len(ts)}"))
    return [tuple(ts[i:i + 4]) for i in range(0, len(ts), 4)]


def both_engines(robot, ts):
    p = robot.defaults()
    pb = problem(robot, ts)
    ours = evaluate(pb, p)
    ours.pop("trajectories")
    out = {}
    for i, t in enumerate(ts):
        r = ours["tasks"][t.name]
        mj = validate(pb, p, i)
        out[t.name] = {
            "slope_deg": t.slope, "cross_slope_deg": t.cross_slope,
            "ours": {"status": r["status"], "metrics": r["metrics"], "tracking": r["tracking"]},
            "mujoco": {"fell": mj.fell, "fall_time": mj.fall_time, "cause": mj.cause, "metrics": mj.metrics,
                       "tracking": mj.tracking},
        }
        print(f"{robot.name:8s} {t.name:18s} ours {r['status']:9s} mujoco {'FELL ' + mj.cause if mj.fell else 'ok'}",
              flush=True)
    return out


def _fmt(v, spec="{:.1f}"):
    return "–" if v is None else spec.format(v)


def table(results) -> str:
    lines = ["| robot | task | ours: SMAV, PZR [W], dz [mm] | MuJoCo: SMAV, PZR [W], dz [mm] |", "|---|---|---|---|"]
    for name, runs in results.items():
        for task, r in runs.items():
            o, m = r["ours"], r["mujoco"]
            ours = (f"{_fmt(o['metrics']['smav'])}, {_fmt(o['metrics']['pzr'], '{:.2f}')}, "
                    f"{_fmt(o['tracking'].get('height_error_max_m', None) and o['tracking']['height_error_max_m'] * 1e3, '{:.2f}')}"
                    if o["status"] == "tracked" else o["status"])
            mj = (f"FELL at {m['fall_time']:.2f} s" if m["fell"] else
                  f"{_fmt(m['metrics']['smav'])}, {_fmt(m['metrics']['pzr'], '{:.2f}')}, "
                  f"{m['tracking']['height_error_max_m'] * 1e3:.2f}")
            lines.append(f"| {name} | {task} | {ours} | {mj} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "docs/results/terrain"))
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    slopes = tk.load(ROOT / "tasks/slopes.toml")
    results = {"slopes": {}, "steepness": {}}
    for name, key in ROBOTS.items():
        robot = get_robot(key)
        results["slopes"][name] = both_engines(robot, slopes)
        results["steepness"][name] = {}
        for ts in steepness_tasks():
            results["steepness"][name].update(both_engines(robot, ts))
        (out / "slopes.json").write_text(json.dumps(strict(results), indent=1, allow_nan=False) + "\n")
    md = ["## tasks/slopes.toml, the defaults of each robot, 508 steps\n", table(results["slopes"]),
          "\n## The trot at 0.4 m/s up and down planes of growing slope\n", table(results["steepness"])]
    (out / "slopes.md").write_text("".join(md))
    print(f"wrote {out / 'slopes.json'} and {out / 'slopes.md'}")


if __name__ == "__main__":
    main()
