"""Designs that fall in MuJoCo are refused (Options.refuse_falls; issue 32).

Our simulator applies the controller's own contact forces, so a design can be tuned to what only it
carries: the paper's V3-PZR optimum, its gait freed with the mechanics, reaches 15.44 W in ours and
falls in MuJoCo's POWER TROT (docs/results.md). With the guard, every trial point the objective
accepts is run through the validation loop (validate/loop.py: the same planner and WBC on the
exported MJCF, soft contacts with friction, the run's tasks and horizon, the nominal world) on each
task where the *initial* design runs without a fall, and a fall there refuses the point like a
failed rollout (journal.py: the line search backs off; CMA-ES ranks it last). A task the start
already falls on is told, not held against the designs (the run would not start otherwise): the
guard keeps what stands standing, it does not make a falling task stand.

The fall is binary, so it refuses; it adds no gradient. Its price is a MuJoCo run per task and
trial point (0.8 s per trotting task of 508 steps on Dog V3; the guarded co-design in docs/results.md
took 13 s an evaluation against 1.6 s unguarded).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..validate.loop import validate


class FallGuard:
    """guard(p) → None where design p stands in MuJoCo on every task its start stands on, else why not."""

    def __init__(self, robot, spec, p0, progress):
        self.problem = replace(spec, scenarios=()).problem(robot)  # the nominal world: MuJoCo's own
        self.p0 = np.asarray(p0, dtype=float)
        start = {task: validate(self.problem, self.p0, task) for task in self.problem.names}
        self.tasks = tuple(t for t, r in start.items() if not r.fell)
        self.start_falls = {t: f"at t = {r.fall_time:.3f} s: {r.cause}" for t, r in start.items() if r.fell}
        for t, why in self.start_falls.items():
            progress(f"  the initial design falls in MuJoCo on {t} {why}: that task is not checked")
        if not self.tasks:
            progress("  the initial design falls in MuJoCo on every task: no trial point is refused for a fall")

    def __call__(self, p) -> str | None:
        p = np.asarray(p, dtype=float)
        if np.array_equal(p, self.p0):  # the start stands where it is checked, by construction
            return None
        for task in self.tasks:
            r = validate(self.problem, p, task)
            if r.fell:
                return f"falls in MuJoCo on {task} at t = {r.fall_time:.3f} s ({r.cause}), where the initial design stands"
        return None
