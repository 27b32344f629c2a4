"""L-BFGS-B design optimization (paper §V-A) on the exact gradient: the driver.

SciPy's L-BFGS-B (Byrd–Lu–Nocedal–Zhu) minimises f(z) = L(x(z)) / |L(x0)| in range-scaled
variables z ∈ [0, 1]ⁿ (journal.py). Stopping (documented tolerances, `config.Options`): SciPy's
relative reduction test (f_k − f_{k+1}) / max(|f_k|, |f_{k+1}|, 1) ≤ ftol — f is ≈ 1 at the
start, so ftol is a relative change of L — or the projected-gradient test
max_i |proj ∇_z f|_i ≤ gtol — a change of L by gtol·|L0| across a parameter's whole range; at
most max_iter iterations.

When L-BFGS-B stops while a trial point it discarded is better by more than ftol — its
Armijo test compares with the slope at the iterate, which a chain passing near a dead point
makes huge (measured: the Table II initial designs, whose exact-parallelogram pantographs go
flat mid-swing, have |∇L| ~ 10⁷ and a 17 %-better point 0.17 away was refused) — it is
restarted from that point with a fresh memory, at most max_restarts times; the restart point
is logged as the next iteration.
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np
from scipy.optimize import minimize as scipy_minimize

from .. import metrics as mt
from .config import Options
from .journal import Journal


class Outcome(NamedTuple):
    final: dict  # the journal record of the optimized design (an accepted point)
    success: bool
    message: str
    iterations: int
    restarts: int


def _summary(rec: dict) -> dict:
    aux = rec.get("aux", {})
    return {"params": rec["params"], "L": rec["L"],
            **{k: aux.get(k) for k in (*mt.METRICS, "barrier", "cond_max")},
            **{k: aux[k] for k in ("slip", "friction_excess_max") if k in aux}}  # with scenarios


def projected_gradient(z, gz):
    """SciPy's projected gradient on the box [0, 1]: each component clipped by the distance to its bound."""
    return np.where(gz < 0, np.maximum(z - 1.0, gz), np.minimum(z, gz))


def _projected_inf(rec: dict, fun: Journal) -> float:
    gz = np.asarray(rec["grad"]) * fun.span / fun.scale
    return float(np.abs(projected_gradient(np.asarray(rec["z"]), gz)).max(initial=0.0))


def _iteration_record(k: int, fun: Journal, rec: dict) -> dict:
    g = np.asarray(rec["grad"])
    return {"iter": k, **_summary(rec), "grad_norm": float(np.linalg.norm(g)),  # physical units (m, rad)
            "grad_norm_scaled": float(np.linalg.norm(g * fun.span / fun.scale)),
            "projected_grad_scaled_inf": _projected_inf(rec, fun),
            "evaluations": len(fun.records), "rejected": sum(r["status"] != "ok" for r in fun.records),
            "elapsed_s": fun.elapsed()}


def _print_iteration(progress, it: dict, first_wall_s: float = 0.0):
    # seconds per evaluation after the first (which includes compiling)
    n = it["evaluations"]
    each = f", {(it['elapsed_s'] - first_wall_s) / (n - 1):.1f} s each" if n > 1 else ""
    step = "" if it.get("step_scaled") is None else f"  step {it['step_scaled']:.3g}"
    progress(f"  it {it['iter']:3d}  L {it['L']:.6g}  |proj g| {it['projected_grad_scaled_inf']:.2e}{step}  "
             f"{mt.line(it)}  κmax {it['cond_max']:.0f}  "
             f"evals {n} ({it['rejected']} refused{each})  {it['elapsed_s']:.0f} s")


def run(fun: Journal, z0, options: Options, log: Callable[[int, dict], None], progress) -> Outcome:
    """Minimise the journaled objective from z0; `log(k, record)` is told each iterate (k = 0: z0)."""
    first = fun.record(z0)
    fun.origin = z0
    iteration = [0]
    log(0, first)

    def callback(intermediate_result):
        iteration[0] += 1
        fun.origin = np.array(intermediate_result.x)
        log(iteration[0], fun.record(fun.origin))

    z_start, restarts = z0, 0
    while True:
        res = scipy_minimize(fun, z_start, jac=True, method="L-BFGS-B", bounds=[(0.0, 1.0)] * len(z0),
                             callback=callback,
                             options={"maxiter": options.max_iter - iteration[0], "ftol": options.ftol,
                                      "gtol": options.gtol, "maxcor": options.maxcor, "maxls": options.maxls})
        final = fun.record(res.x)
        if final["status"] != "ok":  # never report a refused point: fall back to the last accepted iterate
            final = fun.record(fun.origin)
        # (CMA-ES's records, before, have no gradient: an iterate must, so they are not candidates)
        best = min((r for r in fun.records if r["status"] == "ok" and r["grad"] is not None), key=lambda r: r["L"])
        gain = (final["L"] - best["L"]) / max(abs(final["L"]), abs(best["L"]), fun.scale)
        if gain <= options.ftol or restarts >= options.max_restarts or iteration[0] >= options.max_iter:
            break
        # A line search discarded a clearly better trial point (its Armijo test used a slope made huge
        # by a near-singular chain): restart L-BFGS-B there, with a fresh memory, as the next iterate.
        restarts += 1
        progress(f"    restart {restarts} from evaluation {best['n']} (L {best['L']:.6g}; L-BFGS-B ended at "
                 f"{final['L']:.6g}: {res.message})")
        z_start = np.asarray(best["z"])
        iteration[0] += 1
        fun.origin = z_start
        log(iteration[0], best)
    return Outcome(final, bool(res.success), str(res.message), iteration[0], restarts)
