"""Where a rollout step's time goes, forward and backward: the marginal cost of each stage.

Each stage of the controller step (QP solve, dynamics, QP assembly, loop projection) is run
twice per step — the second copy on an input perturbed by 1e-14 relative so that XLA cannot
merge it, the two results averaged — and the objective's value and value + gradient are
timed against the unmodified step. The extra time is that stage's cost: in the value its
forward cost, in value + gradient its forward plus its share of the adjoint (recomputation
and transposes). Profiles attribute time unreliably here (thunks that wait on the thread
pool), so this measures wall time only, all variants compiled in one process and called
in turn, round after round.

    python benchmarks/step_costs.py [--steps 254] [--repeat 9] [--out docs/benchmarks/step_costs.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from contextlib import contextmanager

import jax
import jax.numpy as jnp
import numpy as np

from legopt import metrics as mt
from legopt.control import wbc
from legopt.designs import get_robot
from legopt.model import dynamics as dyn
from legopt.model import loops
from legopt.optimize.objective import ObjectiveSpec, design_losses

EPS = 1e-14


def _twice(f, perturb):
    """f evaluated at its arguments and at perturbed ones, outputs averaged (same value to ~1e-14)."""

    def g(*args, **kw):
        a, b = f(*args, **kw), f(*perturb(args), **kw)
        return jax.tree.map(lambda x, y: 0.5 * (x + y) if jnp.issubdtype(jnp.result_type(x), jnp.floating) else x, a, b)

    return g


# stage: (module, attribute, which argument to perturb[, which of its fields])
STAGES = {
    "qp_solve": (wbc, "solve_qp", 0, "c"),  # (QP(Q, c, …), …): perturb c
    "dynamics": (dyn, "dynamics", 2),  # (topo, geom, q, u): perturb q
    "assembly": (wbc, "assemble", 2),  # (controller, q, u, …): perturb u
    "loop_projection": (loops, "project", 2),  # (topo, geom, q)
}


@contextmanager
def doubled(stage):
    if stage is None:
        yield
        return
    module, name, i, *field = STAGES[stage]
    orig = getattr(module, name)

    def perturb(args):
        a = args[i]
        a = a._replace(**{field[0]: getattr(a, field[0]) * (1 + EPS)}) if field else a * (1 + EPS)
        return (*args[:i], a, *args[i + 1:])

    setattr(module, name, _twice(orig, perturb))
    try:
        yield
    finally:
        setattr(module, name, orig)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=254)
    ap.add_argument("--repeat", type=int, default=9)
    ap.add_argument("--preset", default="paper:V3-SMAV")
    ap.add_argument("--out", default="docs/benchmarks/step_costs.json")
    args = ap.parse_args()

    robot = get_robot("dog-v3")
    p = jnp.asarray(robot.vector(robot.presets[args.preset]))
    guess = jnp.asarray(robot.initial_guess(np.asarray(p)))
    spec = ObjectiveSpec(metric="smav", steps=args.steps)
    problem, barrier, which = spec.problem(robot), spec.condition_barrier, list(mt.METRICS).index(spec.metric)
    compiled = {}
    for stage in (None, *STAGES):
        with doubled(stage):
            f = lambda x: design_losses(problem, barrier, x, guess)[0][which]  # noqa: E731
            compiled[(stage, "value")] = jax.jit(f).lower(p).compile()
            compiled[(stage, "gradient")] = jax.jit(jax.value_and_grad(f)).lower(p).compile()
    times = {k: [] for k in compiled}
    for _ in range(args.repeat):
        for k, c in compiled.items():
            t0 = time.perf_counter()
            jax.block_until_ready(c(p))
            times[k].append(time.perf_counter() - t0)
    per_step = {k: float(np.median(v)) / args.steps * 1e3 for k, v in times.items()}  # ms, 4 tasks

    base_v, base_g = per_step[(None, "value")], per_step[(None, "gradient")]
    res = {"machine": {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count(),
                       "jax": jax.__version__, "backend": jax.default_backend()},
           "robot": "dog-v3", "preset": args.preset, "tasks": 4, "steps": args.steps, "repeat": args.repeat,
           "unit": "ms per step, four tasks vmapped, medians",
           "value_ms": base_v, "gradient_ms": base_g, "backward_ms": base_g - base_v, "stages": {}}
    print(f"Dog V3 ({args.preset}), 4 tasks × {args.steps} steps, medians of {args.repeat} rounds, ms per step")
    print(f"  {'':18s} {'forward':>8s} {'backward':>9s} {'backward / value':>17s}")
    print(f"  {'whole step':18s} {base_v:8.3f} {base_g - base_v:9.3f} {(base_g - base_v) / base_v:17.2f}")
    for stage in STAGES:
        fwd = per_step[(stage, "value")] - base_v
        bwd = per_step[(stage, "gradient")] - base_g - fwd
        res["stages"][stage] = {"forward_ms": fwd, "backward_ms": bwd,
                                "forward_share_of_value": fwd / base_v, "backward_share_of_value": bwd / base_v}
        print(f"  {stage:18s} {fwd:8.3f} {bwd:9.3f} {bwd / base_v:17.2f}")
    with open(args.out, "w") as fh:
        json.dump(res, fh, indent=1)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
