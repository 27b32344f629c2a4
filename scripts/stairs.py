"""Stairs in both engines (issue 32): Dog V2, Dog V3, Go2 and Solo-12 on three steps up and three down
of growing rise, each robot at its scale (k = its stance height / 0.48 m: rise 4…10 cm × k, tread
0.3 m × k, the trot at 0.35 m/s × √k, the first riser 0.1 m ahead of its front feet), and Dog V2 and
Dog V3 on tasks/stairs.toml, in our simulator and in MuJoCo (one box per step, real contacts), 508
steps each.

    python scripts/stairs.py [--out docs/results/terrain]

Writes stairs.json (every run's metrics, tracking figures and falls) and stairs.md (the tables of
docs/results.md).
"""

import argparse
import json
import math
from pathlib import Path

from slopes import ROBOTS, both_engines, table

from legopt.designs import get_robot
from legopt.files import strict
from legopt.sim import tasks as tk

ROOT = Path(__file__).resolve().parent.parent
RISES = (0.04, 0.06, 0.08, 0.10)  # m at Table I's scale


def rise_tasks(robot):
    """Up and down three steps at each rise, in sets of four (Table I's compiled batch size)."""
    k = robot.nominal_height / tk.REFERENCE_HEIGHT
    at = float(tk.hips_x(robot).max()) + 0.1
    ts = [tk.Task(f"{'up' if s > 0 else 'down'}-{abs(s) * 100:.1f}cm", None, 0.35 * math.sqrt(k), "trot", 1.0,
                  stairs_rise=round(s, 4), stairs_run=round(0.3 * k, 4), stairs_count=3, stairs_at=round(at, 4))
          for r in RISES for s in (r * k, -r * k)]
    return [tuple(ts[i:i + 4]) for i in range(0, len(ts), 4)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "docs/results/terrain"))
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    results = {"stairs.toml": {}, "rises": {}}
    for name, key in ROBOTS.items():
        robot = get_robot(key)
        if name in ("dog-v2", "dog-v3"):
            results["stairs.toml"][name] = both_engines(robot, tk.load(ROOT / "tasks/stairs.toml"))
        results["rises"][name] = {}
        for ts in rise_tasks(robot):
            runs = both_engines(robot, ts)
            for t in ts:
                runs[t.name]["stairs"] = {"rise_m": t.stairs_rise, "run_m": t.stairs_run, "count": t.stairs_count,
                                          "at_m": t.stairs_at, "speed_m_s": t.speed}
            results["rises"][name].update(runs)
        (out / "stairs.json").write_text(json.dumps(strict(results), indent=1, allow_nan=False) + "\n")
    md = ["## tasks/stairs.toml (three 5 cm steps up, three down, 0.3 m treads, 0.35 m/s), 508 steps\n",
          table(results["stairs.toml"]),
          "\n## Three steps up and down of growing rise, each robot at its scale (task: rise in cm)\n",
          table(results["rises"])]
    (out / "stairs.md").write_text("".join(md))
    print(f"wrote {out / 'stairs.json'} and {out / 'stairs.md'}")


if __name__ == "__main__":
    main()
