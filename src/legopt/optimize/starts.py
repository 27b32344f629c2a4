"""Multi-start: K initial designs for K L-BFGS runs (`legopt optimize --starts K`).

The optima sit on feasibility edges and depend on the path (docs/results.md), so one run is one
sample. Starts are drawn as a Latin hypercube over the free parameters' bounds, or as
perturbations of the given design (a normal step of `spread` × each range), the fixed parameters
kept. A draw the model refuses is redrawn: first a stance that cannot be assembled (cheap, on the
host), then — all candidates in one batched rollout (`Objective.many`) — a rollout whose QP fails
or that the controller did not carry out (the journal's rules), so no start is wasted.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InfeasibleDesignError, LegoptError
from .journal import rejection

METHODS = ("lhs", "perturb")


class StartsError(LegoptError):
    """No K feasible starts could be drawn."""


@dataclass(frozen=True)
class Draw:
    """How starts are drawn: a Latin hypercube ("lhs") or a perturbation ("perturb") of `spread` × each range."""

    method: str = "lhs"
    seed: int = 0
    spread: float = 0.1


def _draw(robot, free_idx, base, n, draw: Draw, rng):
    lo, hi = robot.bounds()
    P = np.repeat(base[None], n, axis=0)
    spread = draw.spread
    if draw.method == "lhs":
        from scipy.stats import qmc

        u = qmc.LatinHypercube(d=len(free_idx), seed=rng).random(n)
        P[:, free_idx] = lo[free_idx] + u * (hi - lo)[free_idx]
    else:
        P[:, free_idx] = np.clip(base[free_idx] + rng.normal(0.0, spread, (n, len(free_idx))) * (hi - lo)[free_idx],
                                 lo[free_idx], hi[free_idx])
    return P


def draw_starts(obj, k: int, draw: Draw = Draw(), limits=(1e-4, 1e-4), max_rounds: int = 20) -> tuple[np.ndarray, dict]:
    """K full parameter vectors the model accepts, for the objective `obj` (its robot, spec and
    fixed set; `obj.base` is the design perturbed), and how many draws were refused and why."""
    from ..sim.initial_state import solve_initial_state

    if draw.method not in METHODS:
        raise StartsError(f"unknown start method {draw.method!r}; valid: {', '.join(METHODS)}")
    robot, rng = obj.robot, np.random.default_rng(draw.seed)
    free_idx = np.array([robot.names.index(n) for n in obj.free])
    starts, refused = [], {"stance": 0, "rollout": 0}
    for _ in range(max_rounds):
        cands = []
        for p in _draw(robot, free_idx, np.asarray(obj.base, dtype=float), 2 * (k - len(starts)), draw, rng):
            try:
                solve_initial_state(robot, p)
                cands.append(p)
            except InfeasibleDesignError:
                refused["stance"] += 1
        if cands:
            for p, r in zip(cands, obj.many(np.array(cands)[:, free_idx])):
                why = r.get("error") or rejection(r["aux"], r["L"], np.zeros(1), limits)
                if why:
                    refused["rollout"] += 1
                elif len(starts) < k:
                    starts.append(p)
        if len(starts) == k:
            return np.array(starts), refused
    raise StartsError(f"drew only {len(starts)} of {k} starts the model accepts in {max_rounds} rounds "
                      f"(refused: {refused['stance']} stances, {refused['rollout']} rollouts); "
                      f"try --start-method perturb")


def spread_of(values) -> dict:
    """The spread of the optima's objective values."""
    v = np.asarray([x for x in values if x is not None], dtype=float)
    if not len(v):
        return {}
    return {"best": float(v.min()), "median": float(np.median(v)), "worst": float(v.max()), "std": float(v.std()),
            "relative_range": float((v.max() - v.min()) / max(abs(v.min()), 1e-12))}
