"""Rough ground in both engines (issue 32): Dog V2, Dog V3, Go2 and Solo-12 on tasks/rough.toml and on
growing roughness (RMS 1…4 cm), each robot at its scale (k = its stance height / 0.48 m: the height
and the wavelength × k, the speed × √k), in our simulator (the field's height under each foothold) and
in MuJoCo (the same field as an hfield, real contacts), 508 steps each.

    python scripts/rough.py [--out docs/results/terrain]

Writes rough.json (every run's metrics, tracking figures, falls and the field's steepest slope) and
rough.md (the table of docs/results.md).
"""

import argparse
import json
import math
from dataclasses import replace
from pathlib import Path

from slopes import ROBOTS, both_engines

from legopt.designs import get_robot
from legopt.files import strict
from legopt.sim import tasks as tk
from legopt.sim import terrain

ROOT = Path(__file__).resolve().parent.parent
HEIGHTS = (0.01, 0.02, 0.03, 0.04)  # m RMS at Table I's scale


def scaled(robot, ts):
    """Tasks at the robot's scale (module doc)."""
    k = robot.nominal_height / tk.REFERENCE_HEIGHT
    return tuple(replace(t, speed=round(t.speed * math.sqrt(k), 4), rough_height=round(t.rough_height * k, 5),
                         rough_wavelength=round(t.rough_wavelength * k, 4)) for t in ts)


def height_tasks():
    """The trot at 0.4 m/s over fields of each RMS height (0.8 m waves, seed 1), a set of four."""
    return tuple(tk.Task(f"rough-{h * 100:g}cm", None, 0.4, "trot", 1.0, rough_height=h, rough_wavelength=0.8,
                         rough_seed=1) for h in HEIGHTS)


def table(results) -> str:
    lines = ["| robot | task | RMS, steepest | ours: SMAV, PZR [W], stance foot off the ground [mm] | "
             "MuJoCo: SMAV, PZR [W], feet sunk [mm], stance slip [mm] |", "|---|---|---|---|---|"]
    for name, runs in results.items():
        for task, r in runs.items():
            o, m, g = r["ours"], r["mujoco"], r["rough"]
            ours = (f"{o['metrics']['smav']:.1f}, {o['metrics']['pzr']:.2f}, "
                    f"{o['tracking']['stance_height_error_max_m'] * 1e3:.2f}" if o["status"] == "tracked" else o["status"])
            mj = (f"FELL at {m['fall_time']:.2f} s ({m['cause']})" if m["fell"] else
                  f"{m['metrics']['smav']:.1f}, {m['metrics']['pzr']:.2f}, "
                  f"{m['tracking']['foot_penetration_max_m'] * 1e3:.1f}, {m['tracking']['stance_drift_max_m'] * 1e3:.1f}")
            lines.append(f"| {name} | {task} | {g['height_m'] * 1e3:.1f} mm, {g['steepest_deg']:.1f}° | {ours} | {mj} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "docs/results/terrain"))
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    results = {}
    for name, key in ROBOTS.items():
        robot = get_robot(key)
        results[name] = {}
        for ts in (scaled(robot, tk.load(ROOT / "tasks/rough.toml")), scaled(robot, height_tasks())):
            runs = both_engines(robot, ts)
            for t in ts:
                runs[t.name]["rough"] = {"height_m": t.rough_height, "wavelength_m": t.rough_wavelength,
                                         "seed": t.rough_seed, "speed_m_s": t.speed, "gait": t.gait,
                                         "steepest_deg": terrain.max_slope(t, t.steps * tk.H)}
            results[name].update(runs)
        (out / "rough.json").write_text(json.dumps(strict(results), indent=1, allow_nan=False) + "\n")
    md = ["## Rough ground: tasks/rough.toml and growing RMS height, each robot at its scale, 508 steps\n",
          table(results)]
    (out / "rough.md").write_text("".join(md))
    print(f"wrote {out / 'rough.json'} and {out / 'rough.md'}")


if __name__ == "__main__":
    main()
