"""Gradient benchmark: Dog V3, n_p = 10, all four tasks × 508 steps (issue: exact design gradients).

Measures, in one process: compile times, the forward rollout (objective value), the
forward-mode (jacfwd) and reverse-mode (grad) gradients, the FD gradient (2·n_p rollouts),
their ratios, XLA's memory estimate of each compiled mode, and the time per QP solve.

    python benchmarks/gradient.py [--steps 508] [--repeat 5] [--out docs/benchmarks/gradient.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

from legopt import metrics as mt
from legopt.control.qp import QP, solve_qp
from legopt.control.wbc import WBCConfig
from legopt.designs import get_robot
from legopt.optimize.objective import FD_STEP, ObjectiveSpec, design_losses


def timed(f, *args, repeat=3):
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        jax.block_until_ready(f(*args))
        best = min(best, time.perf_counter() - t0)
    return best


def memory(compiled):
    try:
        m = compiled.memory_analysis()
        return int(m.temp_size_in_bytes + m.argument_size_in_bytes + m.output_size_in_bytes)
    except Exception:  # not every backend reports it
        return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=508)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--preset", default="paper:V3-PZR")  # regular in every task: FD is meaningful there
    ap.add_argument("--out", default="docs/benchmarks/gradient.json")
    args = ap.parse_args()

    robot = get_robot("dog-v3")
    p = jnp.asarray(robot.vector(robot.presets[args.preset]))
    guess = jnp.asarray(robot.initial_guess(np.asarray(p)))
    spec = ObjectiveSpec(metric="smav", steps=args.steps)
    problem, barrier, which = spec.problem(robot), spec.condition_barrier, list(mt.METRICS).index(spec.metric)
    f = lambda x: design_losses(problem, barrier, x, guess)[0][which]  # noqa: E731

    modes = {"value": f, "forward": lambda x: jax.jacfwd(f)(x), "reverse": jax.grad(f)}
    res = {"machine": {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count(),
                       "jax": jax.__version__, "backend": jax.default_backend()},
           "robot": "dog-v3", "preset": args.preset, "n_p": int(p.shape[0]), "tasks": 4, "steps": args.steps}
    compiled = {}
    for name, fn in modes.items():
        t0 = time.perf_counter()
        compiled[name] = jax.jit(fn).lower(p).compile()
        res[f"compile_{name}_s"] = time.perf_counter() - t0
        res[f"memory_{name}_bytes"] = memory(compiled[name])
    # The three modes are timed in turn, round after round, so the ratios compare calls made
    # under the same machine load (this shared machine drifts by ±30 % within minutes).
    times = {name: [] for name in modes}
    for _ in range(args.repeat):
        for name in modes:
            t0 = time.perf_counter()
            jax.block_until_ready(compiled[name](p))
            times[name].append(time.perf_counter() - t0)
    for key, name in (("forward_rollout", "value"), ("gradient_forward", "forward"), ("gradient_reverse", "reverse")):
        res[f"{key}_s"] = min(times[name])
        res[f"{key}_median_s"] = float(np.median(times[name]))

    def fd(x):
        out = []
        for i in range(x.shape[0]):
            e = jnp.zeros_like(x).at[i].set(FD_STEP)
            out.append((compiled["value"](x + e) - compiled["value"](x - e)) / (2 * FD_STEP))
        return jnp.stack(out)

    res["gradient_fd_s"] = timed(fd, p, repeat=1)
    g_f, g_r, g_d = (np.asarray(g) for g in (compiled["forward"](p), compiled["reverse"](p), fd(p)))
    res["forward_vs_reverse_max_rel"] = float(np.abs(g_f - g_r).max() / np.abs(g_r).max())
    res["ad_vs_fd_max_rel"] = float(np.abs(g_r - g_d).max() / np.abs(g_r).max())
    best_ad = min(res["gradient_forward_s"], res["gradient_reverse_s"])
    res["faster_ad_mode"] = "forward" if res["gradient_forward_s"] <= res["gradient_reverse_s"] else "reverse"
    res["ratio_gradient_over_forward"] = best_ad / res["forward_rollout_s"]
    res["ratio_fd_over_ad"] = res["gradient_fd_s"] / best_ad
    res["ratio_gradient_over_forward_medians"] = (res[f"gradient_{res['faster_ad_mode']}_median_s"]
                                                   / res["forward_rollout_median_s"])

    # time per QP solve, on a controller-sized problem batch (a quarter of a rollout step: step_costs.py)
    wbc = WBCConfig()
    rng = np.random.default_rng(0)
    n, m, k = 58, 46, 44
    B = 4
    Ms = rng.normal(size=(B, n, n))
    Q = jnp.asarray(Ms @ Ms.transpose(0, 2, 1) + n * np.eye(n))
    qp = (Q, jnp.asarray(rng.normal(size=(B, n))), jnp.asarray(rng.normal(size=(B, m, n))),
          jnp.asarray(rng.normal(size=(B, m))), jnp.asarray(rng.normal(size=(B, k, n))),
          jnp.asarray(rng.uniform(1, 2, size=(B, k))))
    solve = jax.jit(jax.vmap(lambda *a: solve_qp(QP(*a), iterations=wbc.qp_iterations, kappa=wbc.qp_kappa).z))
    jax.block_until_ready(solve(*qp))
    res["qp_solve_ms"] = timed(solve, *qp, repeat=5) / B * 1e3
    res["rollout_step_ms"] = res["forward_rollout_s"] / (4 * args.steps) * 1e3

    print(f"Dog V3 ({args.preset}), n_p = {res['n_p']}, 4 tasks × {args.steps} steps, {res['machine']}")
    rows = [("compile value / jacfwd / grad", f"{res['compile_value_s']:.1f} / {res['compile_forward_s']:.1f} / {res['compile_reverse_s']:.1f} s"),
            ("forward rollout (L), min / median", f"{res['forward_rollout_s']:.3f} / {res['forward_rollout_median_s']:.3f} s"),
            ("gradient, forward mode", f"{res['gradient_forward_s']:.3f} / {res['gradient_forward_median_s']:.3f} s"),
            ("gradient, reverse mode", f"{res['gradient_reverse_s']:.3f} / {res['gradient_reverse_median_s']:.3f} s"),
            ("gradient, central FD", f"{res['gradient_fd_s']:.3f} s"),
            ("gradient / forward (faster AD)", f"{res['ratio_gradient_over_forward']:.2f} ({res['faster_ad_mode']}; "
                                                f"medians {res['ratio_gradient_over_forward_medians']:.2f})"),
            ("FD / AD", f"{res['ratio_fd_over_ad']:.1f}"),
            ("memory value / fwd / rev", " / ".join(f"{(res[f'memory_{k}_bytes'] or 0) / 2**20:.0f} MiB" for k in modes)),
            ("QP solve (n=58, m=46, p=44)", f"{res['qp_solve_ms']:.3f} ms"),
            ("rollout step (per task)", f"{res['rollout_step_ms']:.3f} ms"),
            ("fwd vs rev / AD vs FD (max rel)", f"{res['forward_vs_reverse_max_rel']:.1e} / {res['ad_vs_fd_max_rel']:.1e}")]
    for k_, v in rows:
        print(f"  {k_:34s} {v}")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=2))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
