"""An optimization run from its folder: start it, resume it, write its result.

`start` creates the folder (store.py) from a RunConfig and optimizes; `optimize` runs or
resumes the folder's own configuration to its end. Both take an objective (default: the
closed-loop rollout objective of the configuration), so the driver can be tested on any
function with the objective's interface.
"""

from __future__ import annotations

import shutil

import numpy as np

from ..errors import LegoptError
from ..export import export_design
from ..progress import first_use, silent
from ..sim.initial_state import solve_initial_state
from ..sim.rollout import check_horizon
from ..sim.tasks import gait_for, horizon_problem
from ..sim.tasks import names as task_names
from .config import RunConfig, load_config, run_config
from .journal import Journal
from .lbfgs import _iteration_record, _print_iteration, _projected_inf, _summary, run
from .objective import spec_objective
from .store import RunError, RunStore


class OptimizationError(LegoptError):
    """The optimization cannot start (e.g. its initial design is refused)."""


def check(cfg: RunConfig, objective=None):
    """Everything that can refuse a run before it starts, raising a one-line error: bounds, the fixed
    set, the horizon, a linkage that cannot close. Returns the objective."""
    cfg.robot.check_bounds(cfg.p0)
    check_horizon(cfg.robot.topology, cfg.spec.steps, len(cfg.spec.tasks))
    obj = objective if objective is not None else spec_objective(cfg.robot, cfg.spec, cfg.p0, cfg.fixed)
    if cfg.options.method != "lbfgs" and len(obj.free) < 2:  # the cma package samples 2 or more dimensions
        raise OptimizationError(f"--method {cfg.options.method} needs 2 or more free parameters, and {cfg.robot.name} "
                                f"has {len(obj.free)} ({', '.join(obj.free)}): use --method lbfgs")
    if cfg.spec.scenarios and cfg.options.task_workers > 1:
        raise OptimizationError(f"--task-workers {cfg.options.task_workers} shares an evaluation's tasks, and the "
                                f"{len(cfg.spec.scenarios)} scenarios' slip penalty and worst case are taken over all "
                                f"of them: run with scenarios on one process (--task-workers 1)")
    why = horizon_problem(cfg.spec.tasks, cfg.spec.steps, cfg.spec.gait or gait_for(cfg.robot), robot=cfg.robot)
    if why:
        raise OptimizationError(f"{why}; optimize over more steps, or over --tasks stand")
    solve_initial_state(cfg.robot, cfg.p0)
    return obj


def optimize(store: RunStore, progress=silent, objective=None) -> dict:
    """Run (or resume) the optimization of a run folder to its end; returns result.json's content."""
    if store.result is not None:
        progress(f"{store.path}: already finished ({store.result['status']})")
        return store.result
    with store.lock():
        store.check_config()  # a config.json edited since the run started is refused
        return _optimize(store, progress, objective)


def _optimize(store: RunStore, progress, objective) -> dict:
    cfg = load_config(store.config, str(store.path / "config.json"))
    obj = objective if objective is not None else spec_objective(cfg.robot, cfg.spec, cfg.p0, cfg.fixed)
    if objective is None and cfg.options.task_workers > 1:
        from .split import SplitObjective

        obj = SplitObjective(obj, cfg.options.task_workers)
        try:
            return _run(store, cfg, obj, progress)
        finally:
            obj.close()
    return _run(store, cfg, obj, progress)


def _run(store: RunStore, cfg, obj, progress) -> dict:
    store.repair()  # a kill may have torn the last journal line
    guard = None
    if cfg.options.refuse_falls:
        from .guard import FallGuard

        progress("MuJoCo: the initial design on every task (trial points that fall where it stands are refused)")
        guard = FallGuard(cfg.robot, cfg.spec, cfg.p0, progress)
    fun = Journal(obj, cfg.options, store, progress, guard)
    logged = store.iterations()
    if fun.journal:
        progress(f"{store.path}: resuming — replaying {len(fun.journal)} journaled evaluations")
    robot, method = cfg.robot, cfg.options.method
    z0 = fun.z_of(cfg.p0[[robot.names.index(n) for n in obj.free]])
    what = (f"the batched rollout of a CMA-ES generation ({len(cfg.spec.tasks)} tasks × {cfg.spec.steps} steps)"
            if method != "lbfgs" else
            f"the rollout and its {cfg.options.mode}-mode gradient ({len(cfg.spec.tasks)} tasks × {cfg.spec.steps} steps)")
    with first_use(progress if not fun.journal else silent, what):
        first = fun.values([z0])[0] if method != "lbfgs" else fun.record(z0)
    if first["status"] != "ok":
        raise OptimizationError(f"the initial design is refused: {first['reason']}")
    cma_best = None
    if method != "lbfgs":  # a global search first (optimize/cmaes.py); its best starts L-BFGS-B
        from .cmaes import search

        progress(f"CMA-ES: {cfg.options.generations} generations, σ {cfg.options.sigma:g} of each range")
        cma_best = search(fun, first, cfg.options, progress)
        z0 = np.asarray(cma_best["z"])
    if method == "cma":
        return _finish(store, cfg, fun, first, cma_best, None)

    last_z = []

    def log(k, rec):
        it = _iteration_record(k, fun, rec)
        # the step from the previous iterate, in range-scaled variables (1 = a parameter's whole range)
        it["step_scaled"] = float(np.linalg.norm(np.subtract(rec["z"], last_z[-1]))) if last_z else None
        last_z.append(rec["z"])
        if k >= len(logged):  # replayed iterations are already in the log
            store.append_iteration(it)
        _print_iteration(progress, it, fun.records[0]["wall_s"])

    out = run(fun, z0, cfg.options, log, progress)
    return _finish(store, cfg, fun, first, out.final, out)


def _finish(store: RunStore, cfg, fun: Journal, first, final, out) -> dict:
    """result.json, design.json and the exports of the run's final record (`out`: L-BFGS-B's outcome;
    None for CMA-ES alone, whose final record has no gradient)."""
    obj, progress = fun.obj, fun.progress
    if fun.replayed < len(fun.journal):
        raise RunError(f"{store.path}: the optimizer finished after {fun.replayed} of the journal's "
                       f"{len(fun.journal)} evaluations: the journal belongs to a different run")
    robot, opt = cfg.robot, cfg.options
    if out is None:
        status, success, message, iterations, restarts, pg = "generations", True, \
            f"CMA-ES: {opt.generations} generations", 0, 0, None
    else:
        status = "converged" if out.success else ("max_iter" if out.iterations >= opt.max_iter else "stopped")
        success, message, iterations, restarts = out.success, out.message, out.iterations, out.restarts
        pg = _projected_inf(final, fun)
    result = {
        "status": status, "success": success, "message": message, "method": opt.method,
        "iterations": iterations, "restarts": restarts, "evaluations": len(fun.records),
        "cma_evaluations": sum(r.get("phase") == "cma" for r in fun.records),
        "rejected": sum(r["status"] != "ok" for r in fun.records), "elapsed_s": fun.elapsed(),
        "projected_grad_scaled_inf": pg, "gtol_met": pg is not None and pg <= opt.gtol,
        "robot": robot.name, "metric": cfg.spec.metric, "free": list(obj.free), "fixed": sorted(cfg.fixed),
        "steps": cfg.spec.steps, "tasks": list(task_names(cfg.spec.tasks)),
        "initial": _summary(first), "final": _summary(final),
    }
    p = np.array([final["params"][n] for n in robot.names])
    store.write_result(result, {"robot": robot.name, "params": final["params"]}, export_design(robot, p),
                       robot.urdf(p) if robot.urdf is not None else None)
    progress(f"{store.path}: {status} after {iterations} iterations, {len(fun.records)} evaluations "
             f"({result['rejected']} rejected): L {first['L']:.6g} → {final['L']:.6g}")
    return result


def start(out, cfg: RunConfig, progress=silent, objective=None) -> dict:
    """Create the run folder `out` and optimize.

    Everything that can refuse the run (`check`) does so before the folder exists; a run that fails
    or is interrupted before it has journaled a single evaluation leaves no folder either (nothing
    computed is lost; a retry starts clean). Once an evaluation is journaled the folder stays:
    `--resume` continues it.
    """
    check(cfg, objective)
    store = RunStore.create(out, run_config(cfg, out))
    try:  # (objective None: _optimize makes it, on worker processes with Options.task_workers > 1)
        return optimize(store, progress, objective)
    except BaseException as e:
        if isinstance(e, OptimizationError) or not store.evaluations():
            shutil.rmtree(store.path, ignore_errors=True)  # only the refused first evaluation, or nothing
        raise
