"""Evaluate a design on tasks (Table I by default): metrics per task and weighted, and the
tracking figures that say whether the controller really did its job.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np

from .. import metrics as mt
from ..control import planner as pl
from ..control.wbc import WBCConfig
from ..designs.base import Robot
from ..errors import ConfigError
from ..model.tree import total_mass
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


def evaluate(robot: Robot, p, steps: int | None = None, tasks=tk.DEFAULT, wbc: WBCConfig = WBCConfig(),
             gait: pl.GaitConfig | None = None, h: float = tk.H) -> dict:
    """Metrics and tracking figures of design p on `tasks` (names or Tasks, all vmapped in one compiled
    rollout), at the robot's scale (sim/tasks.py; `gait` None: the robot's; steps None: the tasks')."""
    p = np.asarray(p, dtype=float)
    tasks = tk.tasks(tasks, robot)
    steps = tk.horizon(tasks, steps)
    gait = tk.gait_for(robot) if gait is None else gait
    w = tk.weights(tasks)
    if not sum(w) > 0:  # checked before the rollout; one task alone is its own weighted figure
        if len(tasks) > 1:
            raise ConfigError(f"the weights of the tasks {', '.join(tk.names(tasks))} are all 0: nothing to weigh "
                              f"the metrics by (give a task a weight > 0)")
        w = (1.0,)
    solve_initial_state(robot, p)  # raises InfeasibleDesignError before any simulation
    guess = jnp.asarray(robot.initial_guess(p))
    refs = tk.reference(tasks, robot, gait, p, wbc)
    trajs = rollouts(robot, jnp.asarray(p), guess, refs, steps, wbc, gait, h)
    topo = robot.topology
    mass = float(total_mass(robot.build(p)))
    per_task = {}
    for i, spec in enumerate(tasks):
        name = spec.name
        tr = jax.tree_util.tree_map(lambda a: a[i], trajs)
        m = {k: float(v) for k, v in mt.all_metrics(tr.u, tr.tau, topo.actuated_dofs).items()}
        dist = float(tr.q[-1, 0] - tr.q[0, 0])
        cot = float(mt.cost_of_transport(tr.u, tr.tau, topo.actuated_dofs, mass, dist, h))
        m["cost_of_transport"] = cot if np.isfinite(cot) else None
        if m["cost_of_transport"] is None:
            m["cost_of_transport_reason"] = f"the base moved {dist * 1e3:.1f} mm forward: no transport to divide by"
        m["peak_torque_Nm"] = float(mt.peak_torque(tr.tau))
        figures = tracking(tr, spec, gait, wbc.mu, h, tk.task("nominal-trot", robot).speed,
                           stride_period=float(refs.stride_period[i]))
        figures["qp_iterations_mean"] = float(np.asarray(tr.qp_iterations).mean())
        figures["qp_iterations_max"] = int(np.asarray(tr.qp_iterations).max())
        why = diverged(tr, h)
        status, reason = ("diverged", why) if why else outcome(figures)  # (why: with the step and time)
        per_task[name] = {"status": status, "status_reason": reason, "metrics": explain(m, why),
                          "tracking": explain(figures, why)}
    weighted = {k: sum(wi * per_task[t.name]["metrics"][k] for wi, t in zip(w, tasks)) / sum(w) for k in mt.METRICS}
    sick = [t.name for t in tasks if any(f"{k}_reason" in per_task[t.name]["metrics"] for k in mt.METRICS)]
    weighted = explain(weighted, f"the metrics of {', '.join(sick)} are not finite" if sick else "")
    failed = [(n, t) for n, t in per_task.items() if t["status"] != "tracked"]
    return {"robot": robot.name, "params": dict(zip(robot.names, map(float, p))), "steps": steps,
            "status": failed[0][1]["status"] if failed else "tracked",
            "status_reason": "; ".join(f"{n} {t['status']}: {t['status_reason']}" for n, t in failed),
            "tasks": per_task, "weighted": weighted, "trajectories": trajs}
