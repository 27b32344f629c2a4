"""The journaled objective that SciPy's L-BFGS-B calls: f(z) → (f, ∇f) in scaled variables,
memoised, appended to the run's journal before the optimizer sees it, replayed on resume, and
rejecting the trial points the model refuses.

Scaled variables: z_i = (x_i − lower_i) / (upper_i − lower_i) ∈ [0, 1] and f = L / |L(x0)|, so
that metres, radians and the metric's units do not skew the quasi-Newton model.

Trial points the model refuses are *rejected*, never a crash and never a silent NaN: a
linkage that cannot close (or flips its assembly mode) at the stance pose, a rollout whose
QP stopped converging or that the controller did not carry out (a closed chain that opened, a
stance foot that left the ground: `Options.max_loop_gap`, `max_stance_error`), a rollout that
diverged (a non-finite L), or a non-finite ∇L. Such a point z = z_k + Δ gets the value and
gradient of the quadratic along Δ that has the iterate's value and slope a = ∇f_kᵀΔ and its
minimum at θ = refused_step of the way:

    f(z) = f_k + a (1 − 1/(2θ)),      ∇f(z) = ∇f_k − a/(θ‖Δ‖²) Δ,

so it fails the Armijo test and the Moré–Thuente line search, whose cubic then is this
quadratic, backtracks to θ·Δ. (The earlier value f(z0) + 1 with a zero gradient made it
backtrack to ~3e-4 of a refused step, and V3-PZR crawled along a failure boundary for 40
iterations: docs/results.md.)

L-BFGS-B is deterministic, so on resume the optimizer retraces the journal: each trial point
must match the recorded one bit for bit, and is answered from the journal.
"""

from __future__ import annotations

import math
import time

import numpy as np

from ..control.qp import converged
from ..errors import InfeasibleDesignError
from .store import RunError, RunStore


def _finite(v):
    """A number for strict JSON: non-finite values become null."""
    return float(v) if v is not None and math.isfinite(v) else None


def rejection(aux: dict, value: float, grad, limits) -> str | None:
    if not np.isfinite(value):  # (`legopt evaluate` at the design names the step where it diverged, and why)
        return "the rollout diverged: a non-finite objective"
    if not np.all(np.isfinite(grad)):
        return "a non-finite gradient at a finite objective"
    if not converged(aux["qp_primal_max"], aux["qp_dual_max"]):
        return (f"the QP stopped converging in the rollout (primal residual {aux['qp_primal_max']:.2e}, "
                f"dual {aux['qp_dual_max']:.2e})")
    gap, stance = limits  # (an objective that does not report a figure is not judged on it)
    if gap is not None and aux.get("loop_residual_max", 0.0) > gap:
        return (f"a closed chain opened by {aux['loop_residual_max'] * 1e3:.3g} mm in the rollout (> {gap * 1e3:g} mm: "
                f"a dead point or change point the controller did not carry it through)")
    if aux.get("joint_range_violation_max", 0.0) > 1e-6:  # hinges hold their ranges (a URDF's, an MJCF's)
        return f"a hinge left its range by {aux['joint_range_violation_max']:.3g} rad in the rollout"
    if stance is not None and aux.get("stance_height_error_max", 0.0) > stance:
        return (f"a stance foot left the ground by {aux['stance_height_error_max'] * 1e3:.3g} mm in the rollout "
                f"(> {stance * 1e3:g} mm)")
    return None


class Journal:
    """SciPy's fun(z) → (f, ∇f): memoised, journaled, replayed on resume, rejecting bad points."""

    def __init__(self, obj, options, store: RunStore, progress, guard=None):
        """options: the run's `config.Options` (its gradient mode, refused_step and the rollout's limits)."""
        self.obj, self.mode, self.store, self.progress = obj, options.mode, store, progress
        self.refused_step, self.limits = options.refused_step, (options.max_loop_gap, options.max_stance_error)
        self.guard = guard  # p → why it is refused, or None (optimize/guard.py: falls in MuJoCo)
        self.origin = None  # the last iterate: where the current line search starts (set by _optimize)
        lo, hi = obj.robot.bounds()
        idx = [obj.robot.names.index(n) for n in obj.free]
        self.lo, self.hi = lo[idx], hi[idx]
        self.span = self.hi - self.lo
        self.journal = store.evaluations()
        self.replayed = 0
        self.records: list[dict] = []
        self.memo: dict[bytes, dict] = {}
        self.scale = None  # |L(x0)|, from the first record

    def x_of(self, z):
        return np.clip(self.lo + np.asarray(z, dtype=float) * self.span, self.lo, self.hi)

    def z_of(self, x):
        return (np.asarray(x, dtype=float) - self.lo) / self.span

    def _entry(self, n, z, x, figures, reason, **extra) -> dict:
        """A journal record: the point, and its figures (value, aux, gradient or None) or why it was refused."""
        value, aux, grad = figures
        rec = {"n": n, **extra, "z": [float(v) for v in z],
               "params": {m: float(v) for m, v in zip(self.obj.robot.names, np.asarray(self.obj.full(x)))}}
        if reason:  # strict JSON: a refused point's figures are null, and the reason says why
            rec.update(status="rejected", L=_finite(value), grad=None if grad is None else [_finite(g) for g in grad],
                       aux={k: _finite(v) for k, v in aux.items()}, reason=reason)
        else:
            rec.update(status="ok", L=float(value), grad=None if grad is None else [float(g) for g in grad], aux=aux)
        return rec

    def _compute(self, z) -> dict:
        x = self.x_of(z)
        t0 = time.perf_counter()
        try:
            value, aux, grad = self.obj.value_and_grad(x, self.mode)
            reason = rejection(aux, value, grad, self.limits) or self._guarded(x)
        except InfeasibleDesignError as e:
            value, aux, grad, reason = None, {}, None, str(e)
        rec = self._entry(len(self.records), z, x, (value, aux, grad), reason)
        rec["wall_s"] = time.perf_counter() - t0
        return rec

    def _guarded(self, x):
        return None if self.guard is None else self.guard(np.asarray(self.obj.full(x)))

    def record(self, z) -> dict:
        z = np.asarray(z, dtype=float)
        key = z.tobytes()
        if key in self.memo:
            return self.memo[key]
        n = len(self.records)
        if n < len(self.journal):  # resuming: the optimizer must retrace the recorded path
            rec = self.journal[n]
            if not np.array_equal(np.asarray(rec["z"], dtype=float), z):
                raise RunError(f"{self.store.path}: resume diverged at evaluation {n}: the optimizer asked for a "
                               f"different point than the journal holds (config or code changed since the run started)")
            self.replayed += 1
        else:
            rec = self._compute(z)
            self.store.append_evaluation(rec)
            if rec["status"] == "rejected":
                self.progress(f"    rejected trial point: {rec['reason']}")
        self.records.append(rec)
        self.memo[key] = rec
        if self.scale is None:  # floor of 1 in the metric's units keeps ftol/gtol meaningful if L0 ≈ 0
            self.scale = max(abs(rec["L"]), 1.0) if rec["status"] == "ok" else 1.0
        return rec

    def values(self, Z) -> list[dict]:
        """Records of the points Z (rows of z) by value alone, in one batched rollout (Objective.many):
        CMA-ES's generations (optimize/cmaes.py). Journaled and replayed like `record`'s, with no
        gradient (null) and never memoised for L-BFGS-B, which needs one."""
        Z = np.atleast_2d(np.asarray(Z, dtype=float))
        n = len(self.records)
        if n + len(Z) <= len(self.journal):  # resuming: the same seed asks for the same generation
            out = self.journal[n:n + len(Z)]
            if not all(np.array_equal(np.asarray(r["z"], dtype=float), z) for r, z in zip(out, Z)):
                raise RunError(f"{self.store.path}: resume diverged at evaluation {n}: CMA-ES asked for other points "
                               f"than the journal holds (config or code changed since the run started)")
            self.replayed += len(Z)
        else:
            X = [self.x_of(z) for z in Z]
            t0 = time.perf_counter()
            res = self.obj.many(np.array(X))
            each = (time.perf_counter() - t0) / len(Z)
            out = []
            for k, (z, x, r) in enumerate(zip(Z, X, res)):
                reason = r.get("error") or rejection(r["aux"], r["L"], np.zeros(1), self.limits) or self._guarded(x)
                rec = self._entry(n + k, z, x, (r.get("L"), r.get("aux", {}), None), reason, phase="cma")
                rec["wall_s"] = each
                self.store.append_evaluation(rec)
                out.append(rec)
        self.records.extend(out)
        if self.scale is None:
            self.scale = max(abs(out[0]["L"]), 1.0) if out[0]["status"] == "ok" else 1.0
        return out

    def _scaled(self, rec):
        return rec["L"] / self.scale, np.asarray(rec["grad"]) * self.span / self.scale

    def __call__(self, z):
        rec = self.record(z)
        if rec["status"] == "ok":
            return self._scaled(rec)
        if self.refused_step is not None and self.origin is not None:
            fk, gk = self._scaled(self.record(self.origin))
            d = np.asarray(z, dtype=float) - np.asarray(self.origin, dtype=float)
            a, theta = float(gk @ d), self.refused_step
            if a < 0.0:  # a descent step: the quadratic with its minimum at θ·d (module doc)
                return fk + a * (1.0 - 0.5 / theta), gk - a / (theta * float(d @ d)) * d
        # worse than every iterate: they only descend from f(z0)
        return self._scaled(self.records[0])[0] + 1.0, np.zeros(len(z))

    def elapsed(self) -> float:
        return float(sum(r["wall_s"] for r in self.records))
