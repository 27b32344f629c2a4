"""The tasks a design is judged on (paper Table I) and the time grid they run on.

A task is a name, a base height, a forward speed, a gait and a weight in the objective. Every
task runs N steps of h = 8.3 ms (paper §V-A); `reference` turns tasks into what the planner
tracks. A new task goes here; nothing else in legopt lists tasks.

Table I is for the paper's dog (standing at 0.48 m). Another robot runs the same tasks at its
own scale (`for_robot`): heights scale with its stance height, speeds and times like a
Froude-similar animal (speed ∝ √length, stride period ∝ √length, swing height ∝ length,
the Raibert gain, a time, ∝ √length), and a robot file may set its own heights and speeds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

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
REFERENCE_HEIGHT = 0.48  # m: the stance height Table I was made for


def _scale(robot) -> float:
    return 1.0 if robot is None else robot.nominal_height / REFERENCE_HEIGHT


def for_robot(robot=None) -> dict[str, Task]:
    """Table I at the robot's scale (module doc), with the robot file's own heights and speeds."""
    if robot is None:
        return TASKS
    k = _scale(robot)
    unknown = sorted(set(robot.task_overrides) - set(TASKS))
    if unknown:
        raise ConfigError(f"robot {robot.name}: unknown task(s) {', '.join(unknown)} in its [tasks]; "
                          f"valid: {', '.join(TASKS)}")
    out = {}
    for t in TABLE_I:
        o = robot.task_overrides.get(t.name, {})
        out[t.name] = replace(t, height=o.get("height", t.height * k), speed=o.get("speed", t.speed * math.sqrt(k)))
    return out


def gait_for(robot=None, gait: GaitConfig = GaitConfig()) -> GaitConfig:
    """The gait at the robot's scale (module doc); the dogs of Table I keep `gait` as it is."""
    k = _scale(robot)
    if k == 1.0:
        return gait
    r = math.sqrt(k)
    return replace(gait, stride_period=gait.stride_period * r, swing_height=gait.swing_height * k,
                   raibert_gain=gait.raibert_gain * r)


def task(name: str, robot=None) -> Task:
    """The task called `name` (at the robot's scale); a ConfigError lists the valid names otherwise."""
    try:
        return for_robot(robot)[name]
    except (KeyError, TypeError):
        raise ConfigError(f"unknown task {name!r}; valid tasks: {', '.join(TASKS)}") from None


def tasks(names, robot=None) -> tuple[Task, ...]:
    """Tasks by name (at the robot's scale), checked (an empty list is refused)."""
    out = tuple(task(n, robot) for n in names)
    if not out:
        raise ConfigError(f"no task given; valid tasks: {', '.join(TASKS)}")
    return out


def reference(names, robot=None) -> Reference:
    """The planner's Reference of one task name (scalars) or a sequence of names (stacked), at the robot's scale."""
    single = isinstance(names, str)
    ts = (task(names, robot),) if single else tasks(names, robot)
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
