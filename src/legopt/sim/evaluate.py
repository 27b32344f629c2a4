"""Evaluate a design on tasks (Table I by default): metrics per task and weighted, and the
tracking figures that say whether the controller really did its job.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np

from .. import metrics as mt
from ..model.tree import total_mass
from . import scenarios as scn
from . import tasks as tk
from .initial_state import solve_initial_state
from .rollout import rollouts
from .tracking import outcome, qp_failure, tracking


def diverged(tr, h: float = tk.H) -> str:
    """Why a rollout's figures may be non-finite: the first step whose state or torques are not finite,
    and the first step whose QP stopped converging ("" when neither happened)."""
    state = np.concatenate([np.asarray(tr.q), np.asarray(tr.u), np.asarray(tr.tau)], axis=1)
    parts = []
    bad = ~np.isfinite(state).all(axis=1)
    if bad.any():
        k = int(np.argmax(bad))
        parts.append(f"its state or torques are not finite from step {k} (t = {k * h:.3f} s)")
    failed = qp_failure(tr)
    if failed:
        parts.append(f"its QP stopped converging at step {failed['step']} (t = {failed['step'] * h:.3f} s)")
    return "; ".join(parts)


def explain(figures: dict, why: str) -> dict:
    """Beside each non-finite figure (null in JSON) its reason, as `<name>_reason` (strict JSON carries
    no NaN, and a null must say why)."""
    out = dict(figures)
    for k, v in figures.items():
        if isinstance(v, float) and not np.isfinite(v) and f"{k}_reason" not in figures:
            out[f"{k}_reason"] = why or "not finite (the rollout's figures overflowed)"
    return out


def context(problem, p) -> mt.Context:
    """What the metrics know of design p on `problem` besides its records (metrics.Context)."""
    robot = problem.robot
    geom = robot.build(p)
    return mt.Context(robot.topology.actuated_dofs, total_mass(geom), problem.h, geom.drive)


def _task_figures(tr, problem, i: int, ctx, stride_period: float) -> dict:
    """Metrics, tracking figures and status of one rollout of task i of `problem`."""
    why = diverged(tr, problem.h)
    m = {}
    for k, metric in mt.METRICS.items():
        v = float(metric.value(tr, ctx))
        m[k] = v
        if not np.isfinite(v) and not why and metric.undefined is not None:
            m[k], m[f"{k}_reason"] = None, metric.undefined(tr, ctx)
    m["peak_torque_Nm"] = float(mt.peak_torque(tr.tau))
    figures = tracking(tr, problem, i, stride_period)
    figures["qp_iterations_mean"] = float(np.asarray(tr.qp_iterations).mean())
    figures["qp_iterations_max"] = int(np.asarray(tr.qp_iterations).max())
    status, reason = ("diverged", why) if why else outcome(figures)  # (why: with the step and time)
    return {"status": status, "status_reason": reason, "metrics": explain(m, why), "tracking": explain(figures, why)}


def _weighted(problem, per_task: dict) -> dict:
    """Each metric's weighted figure over the tasks it counts (NaN with a reason where one is missing)."""
    weighted, sick = {}, {}
    for k, counted in mt.counted(problem.names, problem.weights, problem.moving).items():
        # the tasks k counts (a stand counts for no cost of transport); none of them: k is undefined for all
        vals = [per_task[n]["metrics"][k] for n, _ in counted]
        bad = [n for (n, _), v in zip(counted, vals) if v is None or not np.isfinite(v)] if counted else problem.names
        weighted[k] = float("nan") if bad else sum(s * v for (_, s), v in zip(counted, vals))
        if bad:
            sick[k] = f"not defined for {', '.join(bad)}" if all(
                f"{k}_reason" in per_task[n]["metrics"] and per_task[n]["status"] != "diverged" for n in bad) \
                else f"the metrics of {', '.join(bad)} are not finite"
    return {**weighted, **{f"{k}_reason": why for k, why in sick.items()}}


def evaluate(problem, p) -> dict:
    """Metrics and tracking figures of design p on every task of `problem` (all vmapped in one
    compiled rollout). With scenarios (sim/scenarios.py) the tasks' figures are the nominal world's
    (the "nominal" scenario's rollout, or one of its own), and "scenarios" holds each scenario's
    figures, the friction its stance feet need (scenarios.friction_demand) and whether that is more
    than its ground's ("slips": our contacts hold, a real ground's would not), and "robust" the
    weighted figures as the objective takes them (mean or smooth worst case)."""
    robot = problem.robot
    p = np.asarray(p, dtype=float)
    solve_initial_state(robot, p)  # raises InfeasibleDesignError before any simulation
    guess = jnp.asarray(robot.initial_guess(p))
    trajs = rollouts(problem, jnp.asarray(p), guess)
    refs = problem.reference(jnp.asarray(p))
    ctx = context(problem, jnp.asarray(p))
    S = problem.n_scenarios or 1
    rows = {(i, s): _task_figures(jax.tree_util.tree_map(lambda a: a[i * S + s], trajs), problem, i, ctx,
                                  float(refs.stride_period[i]))
            for i in range(len(problem.tasks)) for s in range(S)}
    names = [sc.name for sc in problem.scenarios]
    out_trajs, extra = trajs, {}
    if problem.disturbances is not None:
        rough, span = jax.tree_util.tree_map(lambda a: jnp.repeat(a, S, axis=0), (refs.rough, refs.rough_span))
        normals = scn.ground_normals(jnp.asarray(trajs.feet_pos), rough, span)
        demand = np.asarray(scn.friction_demand(trajs.grf, trajs.contact, normals)).reshape(len(problem.tasks), S)
        worlds = {}
        for s, name in enumerate(names):
            mu = float(problem.disturbances.friction[s])
            tasks = {}
            for i, t in enumerate(problem.names):
                r = dict(rows[i, s])
                need = float(demand[i, s])
                r["friction_demand"] = need if np.isfinite(need) else None
                if not np.isfinite(need):
                    r["friction_demand_reason"] = "a stance foot pulls on the ground (its normal force ≤ 0): it would lift"
                r["slips"] = bool(not need <= mu)  # (our contacts hold: where MuJoCo's would slip or lift)
                tasks[t] = r
            worlds[name] = {"tasks": tasks, "weighted": _weighted(problem, tasks), "friction": mu,
                            "falls": sum(r["status"] != "tracked" for r in tasks.values()),
                            "slips": sum(r["slips"] for r in tasks.values())}
        robust = _robust(problem, [[rows[i, s]["metrics"] for s in range(S)] for i in range(len(problem.tasks))])
        extra = {"scenarios": worlds, "robust": {"mode": problem.robust.mode, "temperature": problem.robust.temperature,
                                                 "weights": dict(zip(names, map(float, problem.scenario_weights))),
                                                 "weighted": robust}}
        if "nominal" in names:
            s = names.index("nominal")
            out_trajs = jax.tree_util.tree_map(lambda a: a[s::S], trajs)
            rows = {(i, 0): rows[i, s] for i in range(len(problem.tasks))}
        else:
            nominal = evaluate(problem.nominal, p)
            rows = {(i, 0): nominal["tasks"][n] for i, n in enumerate(problem.names)}
            out_trajs = nominal["trajectories"]
    per_task = {spec.name: rows[i, 0] for i, spec in enumerate(problem.tasks)}
    failed = [(n, t) for n, t in per_task.items() if t["status"] != "tracked"]
    return {"robot": robot.name, "params": dict(zip(robot.names, map(float, p))), "steps": problem.steps,
            "status": failed[0][1]["status"] if failed else "tracked",
            "status_reason": "; ".join(f"{n} {t['status']}: {t['status_reason']}" for n, t in failed),
            "tasks": per_task, "weighted": _weighted(problem, per_task), **extra, "trajectories": out_trajs}


def _robust(problem, metrics) -> dict:
    """The weighted metrics as the objective takes the scenarios (scenarios.aggregate, then the tasks'
    shares), from each (task, scenario)'s metrics; None where one is undefined."""
    names = tuple(mt.METRICS)
    vals = np.array([[[np.nan if m[k] is None else m[k] for k in names] for m in row] for row in metrics])
    senses = jnp.array([mt.METRICS[k].sense for k in names])
    per_task = scn.aggregate(jnp.asarray(vals), jnp.asarray(problem.scenario_weights), senses, problem.robust.mode,
                             problem.robust.temperature)
    w = np.asarray(mt.weighted(mt.shares(problem.weights, problem.moving), per_task))
    return {k: float(v) if np.isfinite(v) else None for k, v in zip(names, w)}
