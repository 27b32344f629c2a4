"""The tasks a design is judged on (paper Table I by default, or a task file) and the time grid they run on.

A task is a gait (sim/gaits.py), a base height, a forward speed (and optionally a lateral speed
and a yaw rate), a duration and a weight in the objective, plus optional gait numbers of its own
(stride period, duty factor, swing height) and the ground it runs on (flat, a slope along and
across its heading, stairs or rough ground: sim/terrain.py). Every task runs on steps of h = 8.3 ms (paper §V-A),
N = 508 of them (4.2164 s) unless it says otherwise; `reference` turns tasks into what the
planner tracks. Table I lives here; other task sets are TOML files (`load`, tasks/gaits.toml).

Table I is for the paper's dog (standing at 0.48 m). Another robot runs the same tasks at its
own scale (`for_robot`): heights scale with its stance height, speeds and times like a
Froude-similar animal (speed ∝ √length, stride period ∝ √length, swing height ∝ length,
the Raibert gain, a time, ∝ √length), and a robot file may set its own heights and speeds.
A task file's numbers are absolute (SI units) and taken as they are; a task without a height
stands at the robot's stance height.
"""

from __future__ import annotations

import dataclasses
import math
import os
from dataclasses import dataclass, replace

import jax.numpy as jnp
import numpy as np

from ..control.planner import GaitConfig, Reference, contact_schedule
from ..errors import ConfigError
from ..model.dynamics import GRAVITY
from ..model.tree import joint_positions
from ..files import read_toml
from . import gaits, terrain

H = 0.0083  # control and integration step h, s
N = 508  # steps per task (4.2164 s)
GAITS = tuple(gaits.GAITS)


def _finite(where, key, v, positive=False):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ConfigError(f"{where}: {key} = {v!r} is not a finite number")
    if positive and v <= 0:
        raise ConfigError(f"{where}: {key} = {v!r} must be > 0")


@dataclass(frozen=True)
class Task:
    name: str
    height: float | None  # base height reference after the ramp, m (None: the robot's stance height)
    speed: float  # forward speed reference after the ramp, m/s (along the base's heading)
    gait: str  # sim/gaits.py: stand, walk, trot, pace, bound, pronk, jump
    weight: float  # weight of the task in the objective
    lateral_speed: float = 0.0  # m/s, to the base's left
    yaw_rate: float = 0.0  # rad/s (a turning gait: the path is an arc of radius speed / yaw_rate)
    duration: float | None = None  # s (None: N steps)
    stride_period: float | None = None  # the task's own gait numbers (None: the gait's, at the robot's scale)
    duty_factor: float | None = None
    swing_height: float | None = None
    slope: float = 0.0  # degrees: the ground rises along the heading (sim/terrain.py; negative: downhill)
    cross_slope: float = 0.0  # degrees: the ground rises to the base's left
    stairs_rise: float = 0.0  # m: each step of the stairs ahead (negative: down; 0: no stairs; sim/terrain.py)
    stairs_run: float = 0.3  # m: each tread's depth
    stairs_count: int = 1  # steps (1: a single step up or down)
    stairs_at: float = 0.5  # m: the first riser, ahead of the base's start along the heading
    rough_height: float = 0.0  # m: RMS height of rough ground (0: none; sim/terrain.py)
    rough_wavelength: float = 0.8  # m: its shortest wave (its waves lie in [λ, 2λ])
    rough_seed: int = 0  # which field
    rough_at: float = 0.5  # m: where it begins to fade in (over one wavelength), ahead of the start
    planner: str = "heuristic"  # "mpc": the WBC tracks a centroidal MPC's forces (control/mpc.py)
    jump_height: float = 0.0  # m: a jump's apex of the base above its stance height (gait "jump")
    jump_distance: float = 0.0  # m: how far a jump travels forward (0: a vertical jump)

    def __post_init__(self):
        where = f"task {self.name}"
        if not isinstance(self.name, str) or not self.name:
            raise ConfigError(f"a task needs a name (a non-empty string), got {self.name!r}")
        if self.planner not in PLANNERS:
            raise ConfigError(f"{where}: unknown planner {self.planner!r}; valid: {', '.join(PLANNERS)}")
        if self.gait not in gaits.GAITS:
            raise ConfigError(f"{where}: unknown gait {self.gait!r}; valid: {', '.join(GAITS)}")
        for key in ("speed", "weight", "lateral_speed", "yaw_rate", "slope", "cross_slope"):
            _finite(where, key, getattr(self, key))
        terrain.check(where, self.slope, self.cross_slope)
        terrain.check_stairs(self)
        for key in ("height", "duration", "stride_period", "swing_height"):
            if getattr(self, key) is not None:
                _finite(where, key, getattr(self, key), positive=True)
        if self.weight < 0:
            raise ConfigError(f"{where}: needs weight ≥ 0, got {self.weight:g}")
        if self.duty_factor is not None:
            gaits.check_duty(where, self.gait, self.duty_factor)
        if self.duration is not None and steps_of(self.duration) < 1:
            raise ConfigError(f"{where}: duration = {self.duration:g} s is shorter than one step ({H} s)")
        terrain.check_rough(self, self.steps * H)
        if not self.stepping and (self.speed or self.lateral_speed or self.yaw_rate):
            raise ConfigError(f"{where}: a {self.gait} cannot move (speed, lateral_speed and yaw_rate must be 0)")
        _finite(where, "jump_height", self.jump_height)
        _finite(where, "jump_distance", self.jump_distance)
        if self.jump_distance and not (self.jump_height > 0 and 0 < self.jump_distance <= MAX_JUMP_DISTANCE):
            raise ConfigError(f"{where}: jump_distance = {self.jump_distance:g} m is for a jump (gait \"jump\", "
                              f"jump_height > 0), forward, at most {MAX_JUMP_DISTANCE:g} m")
        if gaits.gait(self.gait).jump != (self.jump_height > 0):
            raise ConfigError(f"{where}: " + ("a jump needs jump_height > 0 (m, the base's apex above its stance height)"
                                              if self.gait == "jump" else
                                              f"jump_height = {self.jump_height:g} is for gait = \"jump\""))

    @property
    def stepping(self) -> bool:
        return gaits.gait(self.gait).stepping

    @property
    def steps(self) -> int:
        return N if self.duration is None else steps_of(self.duration)


# "heuristic": the base follows the planner's open-loop reference (control/planner.py); "mpc": the
# WBC also tracks the ground forces a convex centroidal MPC plans over the next 0.33 s (control/mpc.py)
PLANNERS = ("heuristic", "mpc")

# A jump at the dogs' scale (× k in length, √k in time, like the gaits): the crouch's depth and the
# take-off's extension, below and above the stance height, m, and the crouch's duration, s
# (control/planner.jump_profile). Dog V2's legs reach 0.10 m beyond its stance height.
JUMP_CROUCH, JUMP_EXTENSION, JUMP_CROUCH_TIME = 0.08, 0.04, 0.3
MAX_JUMP_DISTANCE = 2.0  # m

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


def hips_spacing(robot=None) -> tuple[float, float]:
    """Half the hips' spacing along and across the body at the robot's default design (Table I's dogs:
    0.3 and 0.1 m)."""
    if robot is None:
        return 0.3, 0.1
    r = np.asarray(joint_positions(robot.build(robot.defaults())))[list(robot.topology.hip_bodies)]
    return float(np.ptp(r[:, 0])) / 2, float(np.ptp(r[:, 1])) / 2


def hips_x(robot=None) -> np.ndarray:
    """The hips' x in the base frame at the robot's default design (None: Table I's dogs, ±0.3 m); the
    feet stand under them at the start (the stance pose)."""
    if robot is None:
        return np.array([0.3, 0.3, -0.3, -0.3])
    return np.asarray(joint_positions(robot.build(robot.defaults())))[list(robot.topology.hip_bodies), 0]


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


def task(name, robot=None) -> Task:
    """The task called `name` in Table I (at the robot's scale), or a Task as it is; a ConfigError lists
    the valid names otherwise."""
    if isinstance(name, Task):
        return name
    try:
        return for_robot(robot)[name]
    except (KeyError, TypeError):
        raise ConfigError(f"unknown task {name!r}; valid tasks: {', '.join(TASKS)} (or a task file)") from None


def tasks(items, robot=None) -> tuple[Task, ...]:
    """Tasks by name (at the robot's scale) or as Tasks, checked: an empty list, two tasks of one name,
    and tasks of different durations (they run as one batch of rollouts) are refused."""
    out = tuple(task(n, robot) for n in items)
    if not out:
        raise ConfigError(f"no task given; valid tasks: {', '.join(TASKS)} (or a task file)")
    names = [t.name for t in out]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise ConfigError(f"task(s) {', '.join(twice)} given twice")
    lengths = {t.steps for t in out}
    if len(lengths) > 1:
        raise ConfigError("tasks of different durations in one set: "
                          + ", ".join(f"{t.name} {t.steps * H:.4g} s" for t in out)
                          + "; they run as one batch: give them one duration")
    return out


def names(items) -> tuple[str, ...]:
    return tuple(t.name if isinstance(t, Task) else t for t in items)


def horizon(items, steps: int | None = None) -> int:
    """The steps every task of the set runs: `steps` where given (a reduced horizon), else the tasks'."""
    return steps if steps is not None else tasks(items)[0].steps


def planner_numbers(t: Task, robot=None, gait: GaitConfig | None = None) -> dict:
    """The gait numbers task t runs with: its own, else its gait's at the robot's scale, else the trot's."""
    gait = gait_for(robot) if gait is None else gait
    g = gaits.gait(t.gait)
    r = math.sqrt(_scale(robot))
    feet = 4 if robot is None else len(robot.topology.feet)
    trot = t.gait == "trot" and len(gait.phase_offsets) == feet  # (GaitConfig's are a quadruped's)
    return {
        "stride_period": t.stride_period or (g.stride_period * r if g.stride_period else gait.stride_period),
        "duty_factor": t.duty_factor or g.duty_factor or gait.duty_factor,
        "phase_offsets": tuple(gait.phase_offsets if trot else g.phase_offsets(feet)),
        "swing_height": t.swing_height or gait.swing_height,
        "raibert_gain": gait.raibert_gain,
    }


def reference(items, robot=None, gait: GaitConfig | None = None) -> Reference:
    """The planner's Reference of one task (name or Task: scalars) or a sequence of them (stacked), at
    the robot's scale (a Problem's control parameters enter at run time: sim/problem.py)."""
    single = isinstance(items, (str, Task))
    ts = (task(items, robot),) if single else tasks(items, robot)
    rows = []
    reach = float(np.ptp(hips_x(robot))) / 2 if any(t.stairs_rise for t in ts) else 0.0
    hips = hips_spacing(robot) if any(t.rough_height for t in ts) else (0.0, 0.0)
    for t in ts:
        n = planner_numbers(t, robot, gait)
        stance = REFERENCE_HEIGHT if robot is None else robot.nominal_height
        jump = _jump(t, robot)
        rows.append(dict(height=stance if t.height is None else t.height, velocity=t.speed, stepping=float(t.stepping),
                         lateral=t.lateral_speed, yaw_rate=t.yaw_rate, bounce=float(gaits.flights(t.gait, n["duty_factor"])),
                         wbc_scale=(1.0,) * 4, mpc=float(t.planner == "mpc"), jump=jump, gravity=tuple(terrain.gravity(t.slope, t.cross_slope)), stairs=terrain.stairs(t, reach),
                         **dict(zip(("rough", "rough_span"), terrain.rough(t, hips))), **n))
    arr = lambda k: jnp.asarray(rows[0][k] if single else [r[k] for r in rows], dtype=float)  # noqa: E731
    # what no task has is left out (None: the planner does not trace it; control/planner.Reference)
    absent = {"stairs": not any(t.stairs_rise for t in ts), "jump": not any(t.jump_height for t in ts),
              "rough": not any(t.rough_height for t in ts), "rough_span": not any(t.rough_height for t in ts)}
    return Reference(**{k: None if absent.get(k) else arr(k) for k in Reference._fields})


def _jump(t: Task, robot=None) -> tuple[float, float, float, float, float]:
    """The planner's jump row (flight rise H, crouch, extension, crouch time, distance) of task t at the robot's
    scale, checked: the apex must lie above the take-off and the jump end within the task's duration."""
    if not t.jump_height:
        return (0.0, 0.0, 0.0, 0.0, 0.0)
    k = _scale(robot)
    d, e, tc = JUMP_CROUCH * k, JUMP_EXTENSION * k, JUMP_CROUCH_TIME * math.sqrt(k)
    rise = t.jump_height - e
    if rise <= 0:
        raise ConfigError(f"task {t.name}: jump_height = {t.jump_height:g} m is not above the take-off, {e:.3f} m over "
                          f"the stance height at this robot's scale")
    v0 = math.sqrt(2 * GRAVITY * rise)
    tp = 2 * (d + e) / v0
    end = GaitConfig().settle_time + 2 * (tc + tp) + 2 * v0 / GRAVITY
    if end > t.steps * H:
        raise ConfigError(f"task {t.name}: its jump ends at {end:.2f} s, after the task's {t.steps * H:.2f} s")
    return (rise, d, e, tc, float(t.jump_distance))


def weights(items) -> tuple[float, ...]:
    return tuple(task(n).weight for n in items)


def steps_of(duration: float, h: float = H) -> int:
    """Control steps in `duration` seconds (rounded)."""
    return int(round(duration / h))


def first_swing_step(t: Task | str = "nominal-trot", gait: GaitConfig | None = None, h: float = H, robot=None) -> int:
    """The first step (0-based) at which task t has a foot in the air (after the settle phase); -1: never."""
    gait = gait_for(robot) if gait is None else gait
    ref = reference(t, robot, gait)
    if not float(ref.stepping):
        return -1
    k = np.arange(int(np.ceil((gait.settle_time + float(ref.stride_period)) / h)) + 1)
    contact, _ = contact_schedule(jnp.asarray(k * h)[:, None], ref, gait)
    return int(k[np.argmax(np.asarray(contact).min(axis=-1) < 0.5)])


def horizon_problem(items, steps: int, gait: GaitConfig, h: float = H, robot=None) -> str | None:
    """Why `steps` is too short for the stepping tasks among `items` (no foot ever lifts), else None."""
    ts = [task(n, robot) for n in items]
    late = [(t, first_swing_step(t, gait, h, robot)) for t in ts if t.stepping]
    late = [(t, k) for t, k in late if steps <= k]
    if late:
        first = min(k for _, k in late)
        return (f"{steps} steps end before the first foot lifts (step {first + 1}, t = {first * h:.3f} s, after the "
                f"{gait.settle_time:g} s settle): {', '.join(t.name for t, _ in late)} would only stand")
    return None


def task_set(given=None) -> tuple:
    """The tasks a command runs: None → Table I; a path (str, a .toml file) → that task file's Tasks;
    a sequence of names → those of Table I (checked)."""
    if given is None:
        return DEFAULT
    if isinstance(given, (str, os.PathLike)):
        return load(given)
    tasks(given)  # checked
    return tuple(given)


def load(path) -> tuple[Task, ...]:
    """The tasks of a task file (TOML: one [[task]] table per task, keys as Task's), every key checked."""
    data = read_toml(path, "task file", ConfigError)
    where = str(path)
    unknown = sorted(set(data) - {"task"})
    if unknown:
        raise ConfigError(f"{where}: unknown key(s) {', '.join(unknown)}; a task file holds [[task]] tables")
    entries = data.get("task")
    if not isinstance(entries, list) or not entries:
        raise ConfigError(f"{where}: no [[task]] table")
    fields = {f.name for f in dataclasses.fields(Task)}
    out = []
    for i, e in enumerate(entries, 1):
        name = e.get("name", f"#{i}")
        bad = sorted(set(e) - fields)
        if bad:
            raise ConfigError(f"{where}: task {name}: unknown key(s) {', '.join(bad)}; valid: {', '.join(sorted(fields))}")
        missing = [k for k in ("name", "gait") if k not in e]
        if missing:
            raise ConfigError(f"{where}: task {name}: missing key(s) {', '.join(missing)}")
        try:
            out.append(Task(**{"height": None, "speed": 0.0, "weight": 1.0, **e}))
        except ConfigError as err:
            raise ConfigError(f"{where}: {err}") from None
    return tasks(out)
