"""L-BFGS-B design optimization (paper §V-A) on the exact gradient, resumable from its journal.

SciPy's L-BFGS-B (Byrd–Lu–Nocedal–Zhu) minimises L in *scaled* variables, so that metres,
radians and the metric's units do not skew the quasi-Newton model:

    z_i = (x_i − lower_i) / (upper_i − lower_i) ∈ [0, 1],      f(z) = L(x(z)) / |L(x0)|

Stopping (documented tolerances, `Options`): SciPy's relative reduction test
(f_k − f_{k+1}) / max(|f_k|, |f_{k+1}|, 1) ≤ ftol — f is ≈ 1 at the start, so ftol is a
relative change of L — or the projected-gradient test max_i |proj ∇_z f|_i ≤ gtol — a change of
L by gtol·|L0| across a parameter's whole range; at most max_iter iterations.

Trial points the model refuses are *rejected*, never a crash and never a silent NaN: a
linkage that cannot close (or flips its assembly mode) at the stance pose, a rollout whose
QP stopped converging, or a non-finite L or ∇L. Such a point z = z_k + Δ gets the value and
gradient of the quadratic along Δ that has the iterate's value and slope a = ∇f_kᵀΔ and its
minimum at θ = refused_step of the way:

    f(z) = f_k + a (1 − 1/(2θ)),      ∇f(z) = ∇f_k − a/(θ‖Δ‖²) Δ,

so it fails the Armijo test and the Moré–Thuente line search, whose cubic then is this
quadratic, backtracks to θ·Δ. (The earlier value f(z0) + 1 with a zero gradient made it
backtrack to ~3e-4 of a refused step, and V3-PZR crawled along a failure boundary for 40
iterations: docs/results.md.) The barrier on the closed chains' condition numbers is part of
L (objective.py).

When L-BFGS-B stops while a trial point it discarded is better by more than ftol — its
Armijo test compares with the slope at the iterate, which a chain passing near a dead point
makes huge (measured: the Table II initial designs, whose exact-parallelogram pantographs go
flat mid-swing, have |∇L| ~ 10⁷ and a 17 %-better point 0.17 away was refused) — it is
restarted from that point with a fresh memory, at most max_restarts times; the restart point
is logged as the next iteration.

Every evaluation is appended to the run's journal before the optimizer sees it. L-BFGS-B
is deterministic, so `--resume` re-runs it from x0 answering from the journal (each trial
point must match the recorded one bit for bit) and then continues live: the resumed run ends
exactly where an uninterrupted one does.
"""

from __future__ import annotations

import dataclasses
import shutil
import time
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from .. import __version__
from ..control.planner import GaitConfig
from ..control.wbc import WBCConfig
from ..designs import get_robot
from ..errors import DesignError, InfeasibleDesignError, LegoptError
from ..model.mjcf import export_design
from ..sim.evaluate import qp_converged
from .objective import MODES, ObjectiveSpec, make_objective
from .store import RunError, RunStore


class OptimizationError(LegoptError):
    """The optimization cannot start (e.g. its initial design is refused)."""


@dataclass(frozen=True)
class Options:
    max_iter: int = 40
    ftol: float = 1e-6  # relative reduction of L per iteration
    gtol: float = 1e-5  # projected gradient of L/|L0| per whole parameter range
    maxcor: int = 10  # L-BFGS memory pairs
    maxls: int = 20  # evaluations per line search
    max_restarts: int = 3  # restarts from a better point a line search discarded (see optimize)
    # where the line search goes after a refused trial point, as a fraction of its step (module doc);
    # None: the value f(z0) + 1 and a zero gradient, as in run folders written before this option
    refused_step: float | None = 0.2
    mode: str = "reverse"  # gradient mode (the adjoint: one backward sweep for any n_p)

    def __post_init__(self):
        if self.mode not in MODES:
            raise DesignError(f"unknown gradient mode {self.mode!r}; valid: {', '.join(MODES)}")
        if self.max_iter < 1:
            raise DesignError(f"max_iter must be ≥ 1, got {self.max_iter}")
        if self.refused_step is not None and not 0.0 < self.refused_step < 0.5:
            # θ ≥ 0.5 would give a refused point a value ≤ f_k, which the Armijo test could accept
            raise DesignError(f"refused_step must lie in (0, 0.5), got {self.refused_step}")


# -- configuration: everything a run needs, as JSON -------------------------------------------
def run_config(robot, p0, spec: ObjectiveSpec, fixed=(), options: Options = Options(), init_name=None) -> dict:
    spec_d = dataclasses.asdict(spec)
    return {
        "legopt_version": __version__,
        "robot": robot.name,
        "init": {"name": init_name, "params": {n: float(v) for n, v in zip(robot.names, p0)}},
        "fixed": sorted(fixed),
        "spec": {k: (list(v) if isinstance(v, tuple) else v) for k, v in spec_d.items()},
        "options": dataclasses.asdict(options),
    }


def _from_dict(cls, d: dict, where: str):
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(d) - names)
    if unknown:
        raise RunError(f"{where}: unknown key(s) {', '.join(unknown)}; valid: {', '.join(sorted(names))}")
    return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in d.items()})


def load_config(cfg: dict, where: str = "config.json"):
    """(robot, p0, spec, fixed, options) of a run config, every key checked."""
    known = {"format", "legopt_version", "robot", "init", "fixed", "spec", "options"}
    unknown = sorted(set(cfg) - known)
    if unknown:
        raise RunError(f"{where}: unknown key(s) {', '.join(unknown)}; valid: {', '.join(sorted(known))}")
    missing = [k for k in ("robot", "init", "spec") if k not in cfg]
    if missing:
        raise RunError(f"{where}: missing key(s) {', '.join(missing)}")
    robot = get_robot(cfg["robot"])
    p0 = robot.vector(cfg["init"]["params"])
    spec_d = dict(cfg["spec"])
    wbc = _from_dict(WBCConfig, spec_d.pop("wbc", {}), f"{where}: spec.wbc")
    gait = _from_dict(GaitConfig, spec_d.pop("gait", {}), f"{where}: spec.gait")
    spec = _from_dict(ObjectiveSpec, {**spec_d, "wbc": wbc, "gait": gait}, f"{where}: spec")
    options_d = dict(cfg.get("options", {}))
    options_d.setdefault("refused_step", None)  # folders written before the option existed
    options = _from_dict(Options, options_d, f"{where}: options")
    return robot, p0, spec, tuple(cfg.get("fixed", ())), options


# -- the journaled objective ---------------------------------------------------------------
def _rejection(aux: dict, value: float, grad) -> str | None:
    if not (np.isfinite(value) and np.all(np.isfinite(grad))):
        return "non-finite objective or gradient"
    if not qp_converged(aux["qp_primal_max"], aux["qp_dual_max"]):
        return (f"the QP stopped converging in the rollout (primal residual {aux['qp_primal_max']:.2e}, "
                f"dual {aux['qp_dual_max']:.2e})")
    return None


class _Journaled:
    """SciPy's fun(z) → (f, ∇f): memoised, journaled, replayed on resume, rejecting bad points."""

    def __init__(self, obj, mode, store: RunStore, progress, refused_step=None):
        self.obj, self.mode, self.store, self.progress = obj, mode, store, progress
        self.refused_step = refused_step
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

    def _compute(self, z) -> dict:
        x = self.x_of(z)
        t0 = time.perf_counter()
        rec = {"n": len(self.records), "z": [float(v) for v in z],
               "params": {n: float(v) for n, v in zip(self.obj.robot.names, np.asarray(self.obj.full(x)))}}
        try:
            value, aux, grad = self.obj.value_and_grad(x, self.mode)
            reason = _rejection(aux, value, grad)
        except InfeasibleDesignError as e:
            value, aux, grad, reason = float("nan"), {}, np.full(len(x), np.nan), str(e)
        rec.update(status="rejected" if reason else "ok", L=value, grad=[float(g) for g in grad],
                   aux=aux, wall_s=time.perf_counter() - t0)
        if reason:
            rec["reason"] = reason
        return rec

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
            self.scale = max(abs(rec["L"]), 1.0) if np.isfinite(rec["L"]) else 1.0
        return rec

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
        return self.records[0]["L"] / self.scale + 1.0, np.zeros(len(z))

    def elapsed(self) -> float:
        return float(sum(r["wall_s"] for r in self.records))


def _summary(rec: dict) -> dict:
    aux = rec.get("aux", {})
    return {"params": rec["params"], "L": rec["L"],
            **{k: aux.get(k) for k in ("smav", "pq", "pzr", "barrier", "cond_max")}}


def projected_gradient(z, gz):
    """SciPy's projected gradient on the box [0, 1]: each component clipped by the distance to its bound."""
    return np.where(gz < 0, np.maximum(z - 1.0, gz), np.minimum(z, gz))


def _projected_inf(rec: dict, fun: _Journaled) -> float:
    gz = np.asarray(rec["grad"]) * fun.span / fun.scale
    return float(np.abs(projected_gradient(np.asarray(rec["z"]), gz)).max(initial=0.0))


def _iteration_record(k: int, fun: _Journaled, rec: dict) -> dict:
    g = np.asarray(rec["grad"])
    return {"iter": k, **_summary(rec), "grad_norm": float(np.linalg.norm(g)),  # physical units (m, rad)
            "grad_norm_scaled": float(np.linalg.norm(g * fun.span / fun.scale)),
            "projected_grad_scaled_inf": _projected_inf(rec, fun),
            "evaluations": len(fun.records), "rejected": sum(r["status"] != "ok" for r in fun.records),
            "elapsed_s": fun.elapsed()}


def _print_iteration(progress, it: dict):
    progress(f"  it {it['iter']:3d}  L {it['L']:.6g}  |g| {it['grad_norm']:.3g}  SMAV {it['smav']:.1f}  "
             f"PQ {it['pq']:.1f}  PZR {it['pzr']:.2f}  κmax {it['cond_max']:.0f}  evals {it['evaluations']}  "
             f"{it['elapsed_s']:.0f} s")


def optimize(store: RunStore, progress=print) -> dict:
    """Run (or resume) the optimization of a run folder to its end; returns result.json's content."""
    if store.result is not None:
        progress(f"{store.path}: already finished ({store.result['status']})")
        return store.result
    with store.lock():
        return _optimize(store, progress)


def _optimize(store: RunStore, progress) -> dict:
    robot, p0, spec, fixed, options = load_config(store.config, str(store.path / "config.json"))
    obj = make_objective(robot, spec, p0, fixed)
    store.repair()  # a kill may have torn the last journal line
    fun = _Journaled(obj, options.mode, store, progress, options.refused_step)
    logged = store.iterations()
    if fun.journal:
        progress(f"{store.path}: resuming — replaying {len(fun.journal)} journaled evaluations")

    x0 = p0[[robot.names.index(n) for n in obj.free]]
    z0 = fun.z_of(x0)
    first = fun.record(z0)
    if first["status"] != "ok":
        raise OptimizationError(f"the initial design is refused: {first['reason']}")
    fun.origin = z0
    iteration = [0]

    def log(rec):
        it = _iteration_record(iteration[0], fun, rec)
        if iteration[0] >= len(logged):  # replayed iterations are already in the log
            store.append_iteration(it)
        _print_iteration(progress, it)

    log(first)

    def callback(intermediate_result):
        iteration[0] += 1
        fun.origin = np.array(intermediate_result.x)
        log(fun.record(fun.origin))

    z_start, restarts = z0, 0
    while True:
        res = minimize(fun, z_start, jac=True, method="L-BFGS-B", bounds=[(0.0, 1.0)] * len(z0), callback=callback,
                       options={"maxiter": options.max_iter - iteration[0], "ftol": options.ftol,
                                "gtol": options.gtol, "maxcor": options.maxcor, "maxls": options.maxls})
        final = fun.record(res.x)
        if final["status"] != "ok":  # never report a refused point: fall back to the last accepted iterate
            final = fun.record(fun.origin)
        best = min((r for r in fun.records if r["status"] == "ok"), key=lambda r: r["L"])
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
        log(best)
    if fun.replayed < len(fun.journal):
        raise RunError(f"{store.path}: the optimizer finished after {fun.replayed} of the journal's "
                       f"{len(fun.journal)} evaluations: the journal belongs to a different run")
    pg = _projected_inf(final, fun)
    status = "converged" if res.success else ("max_iter" if iteration[0] >= options.max_iter else "stopped")
    result = {
        "status": status, "success": bool(res.success), "message": str(res.message),
        "iterations": iteration[0], "restarts": restarts, "evaluations": len(fun.records),
        "rejected": sum(r["status"] != "ok" for r in fun.records), "elapsed_s": fun.elapsed(),
        "projected_grad_scaled_inf": pg, "gtol_met": pg <= options.gtol,
        "robot": robot.name, "metric": spec.metric, "free": list(obj.free), "fixed": sorted(fixed),
        "steps": spec.steps, "tasks": list(spec.tasks),
        "initial": _summary(first), "final": _summary(final),
    }
    p = np.array([final["params"][n] for n in robot.names])
    store.write_result(result, {"robot": robot.name, "params": final["params"]}, export_design(robot, p))
    progress(f"{store.path}: {status} after {iteration[0]} iterations, {len(fun.records)} evaluations "
             f"({result['rejected']} rejected): L {first['L']:.6g} → {final['L']:.6g}")
    return result


def start(out, robot, p0, spec: ObjectiveSpec, fixed=(), options: Options = Options(), init_name=None,
          progress=print) -> dict:
    """Create the run folder `out` and optimize. Everything that can refuse the run — bounds, an
    unknown fixed parameter, a linkage that cannot close, an initial rollout whose QP fails — does
    so before an iteration, and leaves no folder behind."""
    from ..sim.initial_state import solve_initial_state

    robot.check_bounds(p0)
    make_objective(robot, spec, p0, fixed)  # names every unknown fixed parameter
    solve_initial_state(robot, p0)  # a design that cannot close: a clear error before any folder
    store = RunStore.create(out, run_config(robot, p0, spec, fixed, options, init_name))
    try:
        return optimize(store, progress)
    except OptimizationError:
        shutil.rmtree(store.path)  # it holds only the refused initial evaluation
        raise
