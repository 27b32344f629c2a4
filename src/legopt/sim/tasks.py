"""The tasks a design is judged on (paper Table I) and the time grid they run on.

A task is a name, a base height, a forward speed, a gait and a weight in the objective. Every
task runs N steps of h = 8.3 ms (paper §V-A); `Task.reference` is what the planner tracks.
A new task goes here (or, later, in a task file); nothing else in legopt lists tasks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import jax.numpy as jnp
import numpy as np

from ..control.planner import GaitConfig, Reference, contact_schedule
from ..errors import ConfigError

H = 0.0083  # control and integration step h, s
N = 508  # steps per task (4.2164 s)
GAITS = ("stand", "trot")


@dataclass(frozen=True)
class Task:
    name: str
    height: float  # base height reference after the ramp, m
    speed: float  # forward speed reference after the ramp, m/s
    gait: str  # "trot", or "stand": all feet stay in contact
    weight: float  # weight of the task in the objective

    def __post_init__(self):
        if self.gait not in GAITS:
            raise ConfigError(f"task {self.name}: unknown gait {self.gait!r}; valid: {', '.join(GAITS)}")
        for key in ("height", "speed", "weight"):
            v = getattr(self, key)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ConfigError(f"task {self.name}: {key} = {v!r} is not a finite number")
        if self.height <= 0 or self.weight < 0:
            raise ConfigError(f"task {self.name}: needs height > 0 and weight ≥ 0")

    @property
    def trot(self) -> bool:
        return self.gait == "trot"


TABLE_I = (
    Task("stand", 0.48, 0.0, "stand", 0.17),
    Task("crouched-trot", 0.42, 0.0, "trot", 0.07),
    Task("nominal-trot", 0.48, 0.4, "trot", 0.50),
    Task("power-trot", 0.48, 0.8, "trot", 0.26),
)
TASKS = {t.name: t for t in TABLE_I}
DEFAULT = tuple(TASKS)  # the objective's task set: all four of Table I


def task(name: str) -> Task:
    """The task called `name`; a ConfigError lists the valid names otherwise."""
    try:
        return TASKS[name]
    except (KeyError, TypeError):
        raise ConfigError(f"unknown task {name!r}; valid tasks: {', '.join(TASKS)}") from None


def tasks(names) -> tuple[Task, ...]:
    """Tasks by name, checked (an empty list is refused)."""
    out = tuple(task(n) for n in names)
    if not out:
        raise ConfigError(f"no task given; valid tasks: {', '.join(TASKS)}")
    return out


def reference(names) -> Reference:
    """The planner's Reference of one task name (scalars) or a sequence of names (stacked)."""
    single = isinstance(names, str)
    ts = (task(names),) if single else tasks(names)
    arr = lambda xs: jnp.asarray(xs[0] if single else xs, dtype=float)  # noqa: E731
    return Reference(arr([t.height for t in ts]), arr([t.speed for t in ts]), arr([float(t.trot) for t in ts]))


def weights(names) -> tuple[float, ...]:
    return tuple(task(n).weight for n in names)


def steps_of(duration: float, h: float = H) -> int:
    """Control steps in `duration` seconds (rounded)."""
    return int(round(duration / h))


def first_swing_step(gait: GaitConfig, h: float = H) -> int:
    """The first step (0-based) at which a trot has a foot in the air (after the settle phase)."""
    k = np.arange(int(np.ceil((gait.settle_time + gait.stride_period) / h)) + 1)
    contact, _ = contact_schedule(jnp.asarray(k * h)[:, None], Reference(1.0, 0.0, 1.0), gait)
    return int(k[np.argmax(np.asarray(contact).min(axis=-1) < 0.5)])


def horizon_problem(names, steps: int, gait: GaitConfig, h: float = H) -> str | None:
    """Why `steps` is too short for the trot tasks among `names` (no foot ever lifts), else None."""
    first = first_swing_step(gait, h)
    trots = [n for n in names if task(n).trot]
    if trots and steps <= first:
        return (f"{steps} steps end before the first foot lifts (step {first + 1}, t = {first * h:.3f} s, after the "
                f"{gait.settle_time:g} s settle): {', '.join(trots)} would only stand")
    return None
