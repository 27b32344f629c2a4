"""The bound and the pronk under the centroidal MPC (issue 31) on Dog V2, the default Dog V3, the Go2
and Solo-12, in our simulator and in MuJoCo, beside the heuristic planner on the same tasks: tracking
(height, roll/pitch, stride speed), torques, falls. Speeds are Froude-scaled to each robot (v √k, k
its stance height over the dogs' 0.48 m; its stride period scales as the gaits' do, sim/tasks.py), a
jump's height and distance by k.

    python scripts/dynamic_gaits.py [--tasks tasks/dynamic.toml] [--out docs/results/dynamic_gaits.json]
"""
import argparse
import dataclasses
import json
import math
import time

import legopt  # noqa: F401
from legopt.designs import get_robot
from legopt.files import strict
from legopt.sim import tasks as tk
from legopt.sim.evaluate import evaluate
from legopt.sim.problem import problem
from legopt.validate.loop import validate

ROBOTS = ("dog-v2", "dog-v3", "robots/go2.toml", "robots/solo12.toml")
KEEP = ("height_error_max_m", "roll_pitch_max_deg", "stride_speed_error_max_m_s", "stride_speed_tolerance_m_s",
        "torque_max_Nm", "finite", "jump_height_m", "jump_height_target_m", "jump_height_error", "flight_time_s",
        "flight_fraction", "flight_fraction_planned", "jump_distance_m", "jump_distance_error")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tasks", default="tasks/dynamic.toml")
    ap.add_argument("--out", default="docs/results/dynamic_gaits.json")
    args = ap.parse_args()
    out = {}
    for name in ROBOTS:
        r = get_robot(name)
        froude = math.sqrt(r.nominal_height / tk.REFERENCE_HEIGHT)
        for planner in ("mpc", "heuristic"):
            ts = tuple(dataclasses.replace(t, speed=round(t.speed * froude, 3), planner=planner,
                                           jump_height=round(t.jump_height * froude**2, 4),
                                           jump_distance=round(t.jump_distance * froude**2, 4))
                       for t in tk.load(args.tasks))
            prob = problem(r, ts)
            ev = evaluate(prob, r.defaults())
            row = out.setdefault(r.name, {})
            for t in ts:
                x = ev["tasks"][t.name]
                rec = {"speed": t.speed, "legopt": {k: x["tracking"].get(k) for k in KEEP} | {"pzr": x["metrics"]["pzr"]}}
                t0 = time.perf_counter()
                v = validate(prob, r.defaults(), t.name).to_dict()
                rec["mujoco"] = {k: v["tracking"].get(k) for k in KEEP} | {
                    "fell": v["fell"], "fall_time": v["fall_time"], "cause": v["cause"],
                    "pzr": (v["metrics"] or {}).get("pzr")}
                row.setdefault(t.name, {})[planner] = rec
                m, o = rec["mujoco"], rec["legopt"]
                print(f"{r.name} {t.name} ({t.speed} m/s) {planner}: ours pitch {o['roll_pitch_max_deg']:.2f}° "
                      f"speed err {o['stride_speed_error_max_m_s']} jump {o['jump_height_error']}; MuJoCo "
                      f"{'FELL at %.2f s' % m['fall_time'] if m['fell'] else 'no fall'}, pitch "
                      f"{m['roll_pitch_max_deg']:.2f}° speed err {m['stride_speed_error_max_m_s']} jump {m['jump_height_error']}"
                      f" ({time.perf_counter() - t0:.0f} s)", flush=True)
        with open(args.out, "w") as f:
            json.dump(strict(out), f, indent=1)
    print(table(out))


def _cell(x, key, scale=1.0, fmt="{:.2f}"):
    v = x.get(key)
    return "–" if v is None else fmt.format(v * scale)


def table(out) -> str:
    rows = ["| robot | task (m/s) | planner | height err (mm) ours / MuJoCo | roll/pitch (°) | stride speed err (m/s) "
            "| jump apex err | τ max (N m) | fell (MuJoCo) |", "|" + " --- |" * 9]
    for robot, tasks in out.items():
        for task, by in tasks.items():
            for planner, rec in by.items():
                o, m = rec["legopt"], rec["mujoco"]
                rows.append(
                    f"| {robot} | {task} ({rec['speed']:g}) | {planner} | {_cell(o, 'height_error_max_m', 1e3, '{:.1f}')} / "
                    f"{_cell(m, 'height_error_max_m', 1e3, '{:.1f}')} | {_cell(o, 'roll_pitch_max_deg')} / "
                    f"{_cell(m, 'roll_pitch_max_deg')} | {_cell(o, 'stride_speed_error_max_m_s', fmt='{:.3f}')} / "
                    f"{_cell(m, 'stride_speed_error_max_m_s', fmt='{:.3f}')} | {_cell(o, 'jump_height_error', 100, '{:+.1f} %')} / "
                    f"{_cell(m, 'jump_height_error', 100, '{:+.1f} %')} | {_cell(o, 'torque_max_Nm', fmt='{:.1f}')} / "
                    f"{_cell(m, 'torque_max_Nm', fmt='{:.1f}')} | "
                    + (f"at {m['fall_time']:.2f} s" if m["fell"] else "no") + " |")
    return "\n".join(rows)


if __name__ == "__main__":
    main()
