"""QP benchmark: one whole-body-controller QP of Dog V3 (at its stance state, two feet in swing),
solved alone, with 10 forward tangents (jacfwd) and with a reverse gradient, best of repeats.

    python benchmarks/qp.py [--repeat 5] [--out docs/benchmarks/qp.json]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

from legopt.control import planner as pl
from legopt.control.qp import QP, solve_qp
from legopt.control.step import controller
from legopt.control.wbc import WBCConfig, assemble
from legopt.designs import get_robot
from legopt.model import dynamics as dyn
from legopt.model import spatial as sp
from legopt.sim import tasks as tk
from legopt.sim.initial_state import initial_state
from legopt.sim.problem import problem


def controller_qp(robot, p):
    topo, geom = robot.topology, robot.build(p)
    q, u = initial_state(robot, jnp.asarray(p), jnp.asarray(robot.initial_guess(p)))
    D = dyn.dynamics(topo, geom, q, u)
    ref = tk.reference("nominal-trot")
    base = pl.base_reference(0.9, ref, pl.GaitConfig(), q[:3])
    tg = pl.Targets(base, D.feet_pos + 0.01, jnp.zeros((4, 3)), jnp.zeros((4, 3)), jnp.array([1.0, 0.0, 0.0, 1.0]),
                    jnp.zeros(4))
    c = controller(problem(robot, "nominal-trot", gait=pl.GaitConfig(), wbc=WBCConfig()), geom, ref, q[:3])
    return assemble(c, q, u, D, sp.quat_to_rot(q[3:7]), tg)


def best_ms(f, *a, repeat=5, n=50):
    jax.block_until_ready(f(*a))
    best = np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(n):
            out = f(*a)
        jax.block_until_ready(out)
        best = min(best, (time.perf_counter() - t) / n)
    return 1e3 * best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--out", default="docs/benchmarks/qp.json")
    args = ap.parse_args()
    robot = get_robot("dog-v3")
    qp = controller_qp(robot, robot.vector(robot.presets["paper:V3-SMAV"]))
    cfg = WBCConfig()
    P = jnp.asarray(np.random.default_rng(0).standard_normal((10, qp.c.shape[0])))

    def z_of(t, Q, c, A, b, G, l):  # data as arguments, so XLA cannot fold the factorisations
        return solve_qp(QP(Q, c + t @ P, A, b, G, l), iterations=cfg.qp_iterations, kappa=cfg.qp_kappa).z

    solve = jax.jit(lambda *a: solve_qp(QP(*a), iterations=cfg.qp_iterations, kappa=cfg.qp_kappa))
    sol = solve(*qp)
    out = {
        "date": time.strftime("%Y-%m-%d %H:%M"), "machine": platform.processor() or platform.machine(),
        "jax": jax.__version__, "n": int(qp.Q.shape[0]), "m": int(qp.A.shape[0]), "p": int(qp.G.shape[0]),
        "iterations": float(sol.iterations),
        "solve_ms": best_ms(solve, *qp, repeat=args.repeat),
        "jacfwd_10_tangents_ms": best_ms(jax.jit(jax.jacfwd(z_of)), jnp.zeros(10), *qp, repeat=args.repeat),
        "grad_ms": best_ms(jax.jit(jax.grad(lambda t, *a: jnp.sum(z_of(t, *a) ** 2))), jnp.zeros(10), *qp,
                           repeat=args.repeat),
    }
    print(f"QP n={out['n']} (m={out['m']}, p={out['p']}), {out['iterations']:.0f} iterations: solve {out['solve_ms']:.3f} ms, "
          f"jacfwd (10 tangents) {out['jacfwd_10_tangents_ms']:.3f} ms, grad {out['grad_ms']:.3f} ms")
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
