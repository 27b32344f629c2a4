"""The stock Dog V2's PZR against the trot's stride period, per forward speed: a first control-only
study (issue 20). For each speed the stride period runs over a fine grid, and at every point the
exact derivative dPZR/dT (reverse mode, sim/control.py) is taken too. PZR(T) is piecewise smooth:
as T moves, a contact switch crosses a control step now and then and L jumps (the derivative is
that of the smooth piece), so the best period is the grid's minimum, not a root of the derivative;
the derivative says how the curve leans there.

    python scripts/stride_period_curve.py [--out docs/results/stride_period]
"""
import argparse
import json
import time
from pathlib import Path

import numpy as np

import legopt  # noqa: F401
from legopt.designs import get_robot
from legopt.files import strict
from legopt.optimize.objective import ObjectiveSpec, spec_objective
from legopt.sim import control as ctl
from legopt.sim import tasks as tk

SPEEDS = (0.2, 0.4, 0.6, 0.8)
PERIODS = tuple(sorted(set(np.round(np.arange(0.45, 1.101, 0.025), 3)) | {4.24 / 6}))  # and Table I's


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="docs/results/stride_period")
    ap.add_argument("--plot-only", action="store_true", help="redraw curve.png from curve.json")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.plot_only:
        return plot(json.loads((out / "curve.json").read_text())["rows"], out)
    base = get_robot("dog-v2")
    rows = []
    for v in SPEEDS:
        task = tk.Task(f"trot-{v:g}", 0.48, v, "trot", 1.0)
        spec = ObjectiveSpec(metric="pzr", tasks=(task,), barrier=False)
        robot = ctl.with_control(base, ("stride_period",), spec.tasks)
        p = robot.defaults()
        obj = spec_objective(robot, spec, p, fixed=base.names)
        curve = []
        for T in PERIODS:
            t0 = time.perf_counter()
            L, aux, g = obj.value_and_grad(np.array([T]), "reverse")
            curve.append({"stride_period": float(T), "pzr": L, "dpzr_dT": float(g[0]), "smav": aux["smav"], "pq": aux["pq"],
                          "wall_s": time.perf_counter() - t0})
            print(f"v {v:.1f} T {T:.3f}: PZR {L:.3f} W, dPZR/dT {g[0]:+.3f} W/s", flush=True)
        ok = [c for c in curve if np.isfinite(c["pzr"])]
        best = min(ok, key=lambda c: c["pzr"])
        rows.append({"speed": v, "curve": curve, "best": best["stride_period"], "pzr_best": best["pzr"],
                     "dpzr_dT_at_best": best["dpzr_dT"], "pzr_at_default": next(
                         c["pzr"] for c in curve if c["stride_period"] == 4.24 / 6),
                     "fails_from": min((c["stride_period"] for c in curve if not np.isfinite(c["pzr"])), default=None)})
        print(f"v {v:.1f}: best stride period {best['stride_period']:.3f} s (PZR {best['pzr']:.3f} W, "
              f"dPZR/dT there {best['dpzr_dT']:+.1f} W/s)", flush=True)
    (out / "curve.json").write_text(json.dumps(strict({"robot": "dog-v2", "metric": "pzr", "rows": rows}), indent=1))
    plot(rows, out)


def plot(rows, out: Path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for r in rows:
        T = [c["stride_period"] for c in r["curve"]]
        ax.plot(T, [np.nan if c["pzr"] is None else c["pzr"] for c in r["curve"]], ".-", label=f"{r['speed']:g} m/s")
        ax.plot([r["best"]], [r["pzr_best"]], "k*")
    ax.set_xlabel("stride period T [s]")
    ax.set_ylabel("PZR [W]")
    ax.axvline(4.24 / 6, color="0.6", lw=0.8, ls=":")
    ax.set_title("Dog V2, trot: PZR vs stride period\n(★ the best period; dotted: Table I's 0.707 s)", fontsize=10)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "curve.png", dpi=120)


if __name__ == "__main__":
    main()
