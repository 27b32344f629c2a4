"""Calibration to the paper's baseline (issue 20): the planner and controller constants the paper
leaves open — stride period, duty factor, swing height, Raibert gain, the WBC's task weights —
under which the stock Dog V2's three weighted metrics (Table I's tasks, 508 steps) come closest to
the paper's Table II row (SMAV 1183 N²m², PQ −427 W², PZR 24 W).

The residual is r = ((SMAV − 1183)/1183, (PQ + 427)/1000, (PZR − 24)/24) (PQ's scale: the metric's,
metrics.Metric.scale), the cost ½‖r‖², inside sim/control.py's bounds. The metrics are piecewise
smooth in the constants (a contact switch that crosses a control step makes them jump), so a
trust-region least-squares solver on the exact Jacobian stalls at once (measured: 25 evaluations,
steps of ~1e-3, cost unchanged); instead a Latin hypercube of starts over the box is screened and
L-BFGS-B runs from the best few on the exact gradient of the cost (jax.grad through the rollouts).
Then the start and the best constants run in MuJoCo as well.

    python scripts/calibrate_baseline.py [--out docs/results/calibration.json] [--starts 48] [--polish 3]
"""
import argparse
import json
import time

import jax
import jax.numpy as jnp
import numpy as np
from scipy.optimize import minimize
from scipy.stats import qmc

import legopt  # noqa: F401
from legopt import metrics as mt
from legopt.designs import get_robot
from legopt.files import strict
from legopt.optimize.objective import ObjectiveSpec, design_losses
from legopt.sim import control as ctl
from legopt.sim import tasks as tk
from legopt.validate.loop import validate

PAPER = {"smav": 1183.0, "pq": -427.0, "pzr": 24.0}
SCALE = np.array([1183.0, 1000.0, 24.0])
CONSTANTS = ("stride_period", "duty_factor", "swing_height", "raibert_gain",
             "w_base_lin", "w_base_ang", "w_swing", "w_torque")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="docs/results/calibration.json")
    ap.add_argument("--starts", type=int, default=48)
    ap.add_argument("--polish", type=int, default=3)
    ap.add_argument("--max-iter", type=int, default=30)
    args = ap.parse_args()
    spec = ObjectiveSpec(barrier=False)
    base = get_robot("dog-v2")
    robot = ctl.with_control(base, CONSTANTS, spec.tasks, spec.gait)
    p0 = robot.defaults()
    n = len(base.names)
    guess = jnp.asarray(base.initial_guess(p0[:n]))
    lo, hi = robot.bounds()
    prob, barrier = spec.problem(robot), spec.condition_barrier
    paper = jnp.array([list(mt.METRICS).index(k) for k in mt.PAPER])  # (the stand has no cost of transport)

    @jax.jit
    def metrics(x):
        losses, _ = design_losses(prob, barrier, jnp.concatenate([jnp.asarray(p0[:n]), x]), guess)
        return losses[paper] * jnp.array([1.0, -1.0, 1.0])  # SMAV, PQ, PZR

    target = jnp.array([PAPER["smav"], PAPER["pq"], PAPER["pzr"]])

    def cost(x):
        return 0.5 * jnp.sum(((metrics(x) - target) / SCALE) ** 2)

    cost_and_grad = jax.jit(jax.value_and_grad(cost))
    log = []

    def record(x, phase):
        t0 = time.perf_counter()
        m = np.asarray(metrics(jnp.asarray(x)))
        c = float(0.5 * np.sum(((m - np.asarray(target)) / SCALE) ** 2))
        log.append({"phase": phase, "x": dict(zip(CONSTANTS, map(float, x))), "smav": float(m[0]), "pq": float(m[1]),
                    "pzr": float(m[2]), "cost": c if np.isfinite(c) else None})
        print(f"  {phase:8s} SMAV {m[0]:8.1f}  PQ {m[1]:8.1f}  PZR {m[2]:6.2f}  cost {c:.4f}  "
              f"({time.perf_counter() - t0:.1f} s)", flush=True)
        return c

    x0 = p0[n:]
    record(x0, "default")
    L, U = lo[n:], hi[n:]
    starts = qmc.scale(qmc.LatinHypercube(d=len(CONSTANTS), seed=0).random(args.starts), L, U)
    for x in starts:
        record(x, "screen")
    screened = sorted((e for e in log if e["cost"] is not None), key=lambda e: e["cost"])[:args.polish]
    fits = []
    span = U - L

    def fun(z):  # range-scaled variables, as optimize/ does
        c, g = cost_and_grad(jnp.asarray(L + z * span))
        c, g = float(c), np.asarray(g) * span
        return (c, g) if np.isfinite(c) and np.all(np.isfinite(g)) else (1e3, np.zeros_like(g))

    for e in screened:
        z0 = np.array([e["x"][c] for c in CONSTANTS])
        fit = minimize(fun, (z0 - L) / span, jac=True, method="L-BFGS-B", bounds=[(0, 1)] * len(CONSTANTS),
                       options={"maxiter": args.max_iter})
        record(L + fit.x * span, "polished")
        fits.append({"from": e["x"], "nit": int(fit.nit), "nfev": int(fit.nfev), "message": str(fit.message),
                     "cost": float(fit.fun)})
    best = min((e for e in log if e["cost"] is not None), key=lambda e: e["cost"])
    xb = np.array([best["x"][c] for c in CONSTANTS])
    out = {"paper": PAPER, "constants": CONSTANTS, "bounds": {c: [float(a), float(b)] for c, a, b in
                                                             zip(CONSTANTS, lo[n:], hi[n:])},
           "start": log[0], "best": best, "polish": fits, "evaluations": log, "mujoco": {}}
    for label, x in (("start", x0), ("best", xb)):
        p = np.concatenate([p0[:n], x])
        per_task, falls = {}, {}
        for task in tk.DEFAULT:
            r = validate(prob, p, task)
            per_task[task] = r.metrics
            if r.fell:
                falls[task] = r.cause
        w = dict(zip(tk.DEFAULT, tk.weights(tk.DEFAULT)))
        weighted = {k: sum(w[t] * per_task[t][k] for t in tk.DEFAULT) / sum(w.values()) for k in PAPER}
        out["mujoco"][label] = {"weighted": weighted, "falls": falls}
        print(f"MuJoCo, {label}: SMAV {weighted['smav']:.1f}  PQ {weighted['pq']:.1f}  PZR {weighted['pzr']:.2f}"
              f"  falls: {falls or 'none'}", flush=True)
    with open(args.out, "w") as f:
        json.dump(strict(out), f, indent=1)
    print("best:", {k: round(v, 4) for k, v in best["x"].items()})


if __name__ == "__main__":
    main()
