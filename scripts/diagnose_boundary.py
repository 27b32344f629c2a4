"""Why a run crawls: the smoothness of L near an iterate, and the failure boundary beside it.

    python scripts/diagnose_boundary.py [RUN] [--iterate K] [--evaluation N] [--task nominal-trot]

Defaults: docs/results/experiments/V3-PZR-before-refused-step (V3-PZR as run before the
optimizer's `refused_step`), iterate 28 and its rejected neighbour, evaluation 88 (docs/results.md,
"Why V3-PZR crawled"). Prints
  1. L along the projected steepest descent at iterate K: secant slope / adjoint slope per step;
  2. the bisection, on the segment from iterate K to evaluation N, of where the rollout of
     `task` stops being finite;
  3. around the failure, per control step: the passive-joint condition numbers, the passive joint
     speeds and the hind-left torques, for the last finite and the first failing design.
"""

import argparse
import json

import jax
import jax.numpy as jnp
import numpy as np

from legopt.model import loops
from legopt.optimize.config import load_config
from legopt.optimize.objective import spec_objective
from legopt.optimize.store import RunStore
from legopt.sim.problem import problem
from legopt.sim.rollout import simulate
from legopt.sim.tasks import H as DT


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run", nargs="?", default="docs/results/experiments/V3-PZR-before-refused-step")
    ap.add_argument("--iterate", type=int, default=28)
    ap.add_argument("--evaluation", type=int, default=88)
    ap.add_argument("--task", default="nominal-trot")
    ap.add_argument("--steps", type=int, default=120)
    args = ap.parse_args()

    store = RunStore.open(args.run)
    cfg = load_config(store.config, f"{args.run}/config.json")
    robot, spec = cfg.robot, cfg.spec
    its = {r["iter"]: r for r in store.iterations()}
    evals = store.evaluations()
    pa, pb = robot.vector(its[args.iterate]["params"]), robot.vector(evals[args.evaluation]["params"])
    print(f"evaluation {args.evaluation}: {evals[args.evaluation]['status']} {evals[args.evaluation].get('reason', '')}")

    # 1. smoothness along the projected steepest descent
    obj = spec_objective(robot, spec, pa)
    lo, hi = robot.bounds()
    v0, _, g = obj.value_and_grad(pa)
    gz = g * (hi - lo)
    z = (pa - lo) / (hi - lo)
    d = -gz
    d[((z <= 1e-9) & (d < 0)) | ((z >= 1 - 1e-9) & (d > 0))] = 0.0
    d /= np.linalg.norm(d)
    slope = gz @ d
    print(f"iterate {args.iterate}: L = {v0:.6f}, slope along the projected steepest descent {slope:.4g} per unit z")
    for h in (1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 3e-3, 1e-2):
        v, _ = obj.value(pa + h * d * (hi - lo))
        print(f"  step {h:7.0e}: L = {v:.9f}, secant / adjoint slope = {(v - v0) / h / slope:.6f}")

    # 2. bisection of the failure on the segment
    prob = problem(robot, args.task, args.steps, gait=spec.gait, wbc=spec.wbc)
    sim = jax.jit(lambda p, g: simulate(prob, p, g, jax.tree_util.tree_map(lambda a: a[0], prob.reference(p))))

    def rollout(t):
        p = pa + t * (pb - pa)
        return sim(jnp.asarray(p), jnp.asarray(robot.initial_guess(p)))

    def finite(tr):
        return bool(np.all(np.isfinite(np.asarray(tr.tau))))

    a, b = 0.0, 1.0
    if not finite(rollout(b)):
        for _ in range(12):
            m = 0.5 * (a + b)
            a, b = (m, b) if finite(rollout(m)) else (a, m)
        print(f"{args.task}, {args.steps} steps: finite up to {a:.4f} of the way, not from {b:.4f}")
    else:
        print(f"{args.task}, {args.steps} steps: finite along the whole segment")
        return

    # 3. the failure, step by step
    cols = [c for pair in loops.passive_columns(robot.topology) for c in pair]
    names = [lp.name for lp in robot.topology.loops]
    for t in (a, b):
        tr = rollout(t)
        tau, u, kappa = np.asarray(tr.tau), np.asarray(tr.u), np.asarray(tr.loop_cond)
        bad = np.flatnonzero((np.abs(tau) >= np.asarray(robot.topology.torque_limits) - 1e-6).any(axis=1))
        k0 = max(int(bad[0]) - 8, 0) if bad.size else args.steps - 12
        print(f"design at {t:.4f}: loops {names}, passive columns {cols}")
        for k in range(k0, min(k0 + 14, args.steps)):
            print(f"  step {k:3d} t {k * DT:.3f} s  κ {np.round(kappa[k], 1)}  passive speeds "
                  f"{np.round(u[k, cols], 1)}  τ_HL {np.round(tau[k, 6:9], 1)}")


if __name__ == "__main__":
    main()
