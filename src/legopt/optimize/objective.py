"""The design objective L(p) (paper eq. 11) and its gradient in three modes.

    L(p) = Σ_t w_t · loss_t(p) / Σ_t w_t  +  μ_m · barrier(1/κ(J_CKC) along the rollouts)

with loss_t the chosen metric m (SMAV, −PQ or PZR) of task t's closed-loop rollout and
μ_m = barrier_weight · scale_m (metrics.Metric.scale, metrics.condition_barrier).

* ``forward`` — `jax.jacfwd`: the paper's direct sensitivity analysis (eq. 12), one
  tangent per free parameter pushed through x0(p) (eq. 9) and all N steps;
* ``reverse`` — `jax.grad`: the adjoint, one backward sweep whatever n_p is;
* ``fd`` — double-sided central differences, the paper's method: 2·n_p rollouts (one-sided of
  second order for a parameter within a step of its bound). The
  step is FD_STEP = 1e-5 (m or rad) per parameter: the rollout is accurate to ~1e-12, so
  truncation (∝ step²) and round-off (∝ 1e-12 / step) balance near 1e-5 for lengths of
  0.05–0.4 m on short horizons. Over the full 508 steps the loss is rugged on a 1e-6…1e-5
  scale in the upper five-bar lengths (docs/performance.md), and FD at this step is a secant
  across the ripples — as the paper's FD gradient was; it converges to AD below 1e-7
  (tests/test_gradients.py: test_full_horizon_gradient at 1e-8).

All modes see exactly the same L. The stance guess of Newton's method is computed on
the host from p and is not differentiated (the root is, by the implicit function theorem).

The compiled functions take the metric as a one-hot weight on the loss vector and the
full parameter vector, so one compilation (per robot, horizon, controller) serves every
metric and every fixed subset — the six Table II runs of Dog V3 compile once.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property, partial

import jax
import jax.numpy as jnp
import numpy as np

from .. import metrics as mt
from ..control import planner as pl
from ..control.qp import converged
from ..control.wbc import WBCConfig
from ..designs.base import Robot
from ..errors import ConfigError, DesignError
from ..model.dynamics import GRAVITY
from ..sim import scenarios as sc
from ..sim import tasks as tk
from ..sim.evaluate import context
from ..sim.initial_state import initial_state, solve_initial_state
from ..sim.problem import Problem, Robust, problem
from ..sim.rollout import check_horizon, simulate, simulate_all

MODES = ("forward", "reverse", "fd")
FD_STEP = 1e-5
# (design, task) pairs one batched rollout may hold. A large batch deadlocked XLA:CPU on 2 cores
# (issue 28; measured at 4 tasks: the Dog V2 femur finished 220 pairs and hung at 224, Dog V3 92 and
# 96): jaxlib 0.10's LAPACK kernels split a batch over the worker pool once pairs × m² ≥ 200 000 (the
# QP's m × m triangular solve: m = 30 and 46) and block a pool thread each while they wait. legopt
# runs the pool on one thread, where they never split (legopt/__init__.py); this bound keeps a
# process whose JAX started before legopt was imported safe too, up to m = 79. At 32 pairs (8
# designs of 4 tasks) batching has stopped paying anyway (docs/performance.md: 0.71 of the
# single-design cost per design at 8, 0.80 at 4).
MAX_ROLLOUTS = 32


@dataclass(frozen=True)
class ObjectiveSpec:
    """What is optimized: metric, tasks and their weights (None: Table I's), horizon, barrier, controller."""

    metric: str = "smav"
    tasks: tuple = tk.DEFAULT  # Table I names, or sim.tasks.Task (a task file's; dicts are read as Tasks)
    weights: tuple[float, ...] | None = None
    steps: int = tk.N
    barrier: bool = True
    cond_threshold: float = 50.0  # κ(J_CKC) above which the barrier acts
    cond_max: float = 500.0  # where the (unrelaxed) barrier would be infinite
    barrier_weight: float = 1.0  # μ, relative to the metric's scale (metrics.Metric.scale)
    barrier_delta: float = 1e-3  # relaxation width δ of the log-barrier, in units of 1/κ
    wbc: WBCConfig = field(default_factory=WBCConfig)
    gait: pl.GaitConfig | None = None  # None: the robot's (sim.tasks.gait_for: Table I's at the dogs' scale)
    # Scenarios (sim/scenarios.py): names of the standard set or Scenarios (dicts read as such), each task
    # rolled out in each; () the nominal world alone. L takes their weighted mean or smooth worst case.
    scenarios: tuple = ()
    scenario_weights: tuple[float, ...] | None = None
    robust: str = "mean"
    robust_temperature: float = 0.05
    slip_weight: float = 0.0  # × the metric's scale × the scenarios' slip penalty (sim/scenarios.slip_penalty)

    def __post_init__(self):
        mt.metric(self.metric)
        object.__setattr__(self, "scenarios", sc.read(self.scenarios))
        Robust(self.robust, self.robust_temperature, slip_weight=self.slip_weight)  # checked
        items = tuple(tk.Task(**t) if isinstance(t, dict) else t for t in self.tasks)
        object.__setattr__(self, "tasks", items)
        tk.tasks(self.tasks)
        if self.weights is not None:
            w = self.weights
            if len(w) != len(self.tasks):
                raise ConfigError(f"{len(w)} weights for {len(self.tasks)} tasks ({', '.join(tk.names(self.tasks))})")
            for name, v in zip(tk.names(self.tasks), w):
                if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                    raise ConfigError(f"the weight of task {name} must be a finite number ≥ 0, got {v!r}")
            if not sum(w) > 0:
                raise ConfigError("the task weights sum to zero: nothing to optimize")
        if isinstance(self.steps, bool) or not isinstance(self.steps, int) or self.steps < 1:
            raise ConfigError(f"steps must be a whole number ≥ 1, got {self.steps!r}")
        for name in ("cond_threshold", "cond_max", "barrier_weight", "barrier_delta"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                raise ConfigError(f"{name} must be a finite number ≥ 0, got {v!r}")
        if not 1.0 <= self.cond_threshold < self.cond_max:
            raise ConfigError(f"need 1 ≤ cond_threshold < cond_max, got {self.cond_threshold:g} and {self.cond_max:g}")

    def problem(self, robot: Robot) -> Problem:
        """The Problem this spec poses for `robot` (its tasks at the robot's scale, weights, horizon,
        gait and controller)."""
        pb = problem(robot, self.tasks, self.steps, self.weights, self.gait, self.wbc)
        if not self.scenarios:
            return pb
        return pb.with_scenarios(self.scenarios, self.scenario_weights, self.robust, self.robust_temperature,
                                 self.slip_weight)

    @property
    def condition_barrier(self) -> Barrier:
        return Barrier(self.barrier, self.cond_threshold, self.cond_max, self.barrier_weight, self.barrier_delta)


@dataclass(frozen=True)
class Barrier:
    """The closed chains' condition-number barrier of L (metrics.condition_barrier): static settings."""

    on: bool = True
    cond_threshold: float = 50.0
    cond_max: float = 500.0
    weight: float = 1.0  # μ, relative to the metric's scale
    delta: float = 1e-3


def task_weights(spec: ObjectiveSpec) -> tuple[float, ...]:
    """The weight of each of the spec's tasks in L (Table I's unless the spec sets its own)."""
    return tuple(map(float, spec.weights)) if spec.weights is not None else tk.weights(spec.tasks)


def design_losses(problem: Problem, barrier: Barrier, p, guess, s0: bool = True):
    """The loss of every metric (metrics.METRICS, barrier included) and the parts, as pure JAX.

    One rollout serves all the metrics, so a Jacobian of this vector checks them at once.
    `s0=False` cuts the initial-state sensitivity (x0 treated as a constant): only for
    showing that eq. 9 matters.
    """
    x0 = None if s0 else jax.lax.stop_gradient(initial_state(problem.robot, p, guess)[0])
    return losses_of(problem, barrier, simulate_all(problem, p, guess, x0), p)


def losses_of(problem: Problem, barrier: Barrier, trajs, p):
    """design_losses from the rollouts of the problem's tasks (Record fields with a leading task axis;
    with scenarios, task-major rows of each task in each scenario, which `robust` folds per task)."""
    topo = problem.robot.topology
    names = tuple(mt.METRICS)
    ctx = context(problem, p)
    per_task = jax.vmap(lambda tr: jnp.stack([mt.METRICS[n].value(tr, ctx) for n in names]))(trajs)
    ground, calm = problem.refs, None
    if problem.disturbances is not None:
        T, S = len(problem.tasks), problem.n_scenarios
        per_task = sc.aggregate(per_task.reshape(T, S, -1), problem.scenario_weights, _senses(),
                                problem.robust.mode, problem.robust.temperature)
        ground = jax.tree_util.tree_map(lambda a: jnp.repeat(a, S, axis=0), ground)
        # a stance foot off the ground is the controller's failure in the world it plans for; where a
        # scenario pushes it, loads it or delays it, feet land late or early: checked in the calm ones only
        calm = jnp.tile(sc.calm(problem.disturbances), T)
    weighted = mt.weighted(mt.shares(problem.weights, problem.moving), per_task)  # one entry per metric
    cond = jnp.zeros(())
    if barrier.on and topo.loops:
        cond = mt.condition_barrier(trajs.loop_cond, barrier.cond_threshold, barrier.cond_max, barrier.weight,
                                    barrier.delta)
    aux = {**dict(zip(names, weighted)), "barrier": cond,  # × Metric.scale in L
           "cond_max": jnp.max(trajs.loop_cond, initial=0.0),
           # worst QP residuals over all steps and tasks: the optimizer rejects a non-converged rollout
           "qp_primal_max": jnp.max(trajs.qp_primal), "qp_dual_max": jnp.max(trajs.qp_dual),
           # and one the controller did not carry out: chains that opened, a stance foot off the ground
           "loop_residual_max": jnp.max(trajs.loop_residual),
           "joint_range_violation_max": jnp.max(trajs.range_violation),
           "stance_height_error_max": stance_height_error(trajs, ground, calm)}
    slip = jnp.zeros(())
    if problem.disturbances is not None:  # and where a scenario's stance feet would slip or pull on the ground
        T, S = len(problem.tasks), problem.n_scenarios
        mu = jnp.tile(problem.disturbances.friction, T)
        normals = sc.ground_normals(trajs.feet_pos, ground.rough, ground.rough_span)
        aux["friction_excess_max"] = jnp.max(sc.friction_demand(trajs.grf, trajs.contact, normals) - mu)
        per_row = jax.vmap(sc.slip_penalty, (0, 0, 0, None, 0))(trajs.grf, trajs.contact, mu, ctx.mass * GRAVITY, normals)
        slip = problem.weights @ (per_row.reshape(T, S) @ problem.scenario_weights) / jnp.sum(problem.weights)
        aux["slip"] = slip
        slip = problem.robust.slip_weight * slip
    return _senses() * weighted + _scales() * (cond + slip), aux


def _senses():
    return jnp.array([m.sense for m in mt.METRICS.values()])


def _scales():
    return jnp.array([m.scale for m in mt.METRICS.values()])


def batch_losses(problem: Problem, barrier: Barrier, P, guesses):
    """design_losses of B designs P (B, n_p) at once, as (B, n_metrics) losses and aux of (B,) arrays.

    The rollouts run on one flat vmap axis of the B·T (design, task) pairs: a vmap over designs of
    the vmap over tasks, under grad, crashes XLA's compiler (algebraic simplifier RET_CHECK, measured
    on jax 0.10; issue 19), and one axis is what batches best anyway.
    """
    B, T = P.shape[0], len(problem.tasks)
    S = problem.n_scenarios or 1  # with scenarios, each (design, task) pair in each: B·T·S rows
    check_horizon(problem.robot.topology, problem.steps, B * T * S)
    refs = jax.vmap(problem.reference)(P)  # (B, T, …): p sets control numbers
    flat_refs = jax.tree_util.tree_map(lambda a: jnp.repeat(a.reshape(B * T, *a.shape[2:]), S, axis=0), refs)
    # row i = (design i // (T·S), task i // S % T, scenario i % S)
    rows = (jnp.repeat(P, T * S, axis=0), jnp.repeat(guesses, T * S, axis=0), flat_refs)
    if problem.disturbances is None:
        trajs = jax.vmap(lambda p, g, ref: simulate(problem, p, g, ref))(*rows)
    else:
        worlds = jax.tree_util.tree_map(lambda a: jnp.tile(a, (B * T,) + (1,) * (a.ndim - 1)), problem.disturbances)
        trajs = jax.vmap(lambda p, g, ref, w: simulate(problem, p, g, ref, None, w))(*rows, worlds)
    per_design = jax.tree_util.tree_map(lambda a: a.reshape(B, T * S, *a.shape[1:]), trajs)
    return jax.vmap(lambda tr, p: losses_of(problem, barrier, tr, p))(per_design, P)


def stance_height_error(trajs, refs, rows=None):
    """Worst height of a stance foot off the ground under it (all tasks and steps; `rows` (T,) bool: of
    those rollouts only), m: its height at the start (the flat ground it stood on) and the rise of the
    task's ground under it (refs: the tasks' Reference rows, (T, …): stairs and rough ground)."""
    f = trajs.feet_pos  # (T, N, n_feet, 3); each task's rows over its steps and feet
    s = jax.tree_util.tree_map(lambda a: a[:, None, None], (refs.stairs, refs.rough, refs.rough_span))  # (None stays None)
    step = pl.terrain_height(f[..., :2], *s) - pl.terrain_height(f[..., :1, :, :2], *s)
    on = trajs.contact > 0.5
    if rows is not None:
        on = on & rows[:, None, None]
    return jnp.max(jnp.where(on, jnp.abs(f[..., 2] - f[..., :1, :, 2] - step), 0.0))


def metric_weights(metric: str):
    """One-hot weight selecting `metric`'s loss from the vector of design_losses."""
    return jnp.asarray(np.eye(len(mt.METRICS))[list(mt.METRICS).index(mt.metric(metric).name)])


def select(losses, w):
    """w @ losses for a one-hot w, where a metric the run leaves undefined (NaN: a stand's cost of
    transport) does not spill into the chosen one."""
    return jnp.where(w > 0, losses, 0.0) @ w


# Compiled once per problem structure and barrier (JAX's own cache: the Problem's static fields and
# the barrier are its key); w selects the metric at run time, so the six Table II runs of Dog V3
# compile once.
def _weighted(problem, barrier, p, w, guess):
    losses, aux = design_losses(problem, barrier, p, guess)
    return select(losses, w), aux


_value = jax.jit(_weighted, static_argnums=(1,))
_value_and_grad = jax.jit(jax.value_and_grad(_weighted, argnums=2, has_aux=True), static_argnums=(1,))


def _part_weighted(problem, barrier, p, w, guess, parts):
    # a share of L: parts = (a, b) scale the weighted metrics and the barrier of these tasks, so
    # that shares over a partition of the tasks sum to L (optimize/split.py)
    _, aux = design_losses(problem, barrier, p, guess)
    weighted = jnp.stack([aux[n] for n in mt.METRICS])
    share = jnp.where(parts[0] > 0, parts[0] * _senses() * weighted, 0.0)  # no task here counts: no part of L
    return select(share + parts[1] * _scales() * aux["barrier"], w), aux


_part_value_and_grad = jax.jit(jax.value_and_grad(_part_weighted, argnums=2, has_aux=True), static_argnums=(1,))


def _batch_weighted(problem, barrier, P, w, guesses):
    losses, aux = batch_losses(problem, barrier, P, guesses)
    return jax.vmap(select, (0, None))(losses, w), aux


def _batch_summed(problem, barrier, P, w, guesses):
    # the designs are independent, so the gradient of the sum holds each design's own gradient
    values, aux = _batch_weighted(problem, barrier, P, w, guesses)
    return jnp.sum(values), (values, aux)


_batch_value = jax.jit(_batch_weighted, static_argnums=(1,))
_batch_value_and_grad = jax.jit(jax.value_and_grad(_batch_summed, argnums=2, has_aux=True), static_argnums=(1,))


@partial(jax.jit, static_argnums=(1,))
def _forward(problem, barrier, x, base, idx, w, guess):
    # the loss rides along as aux, so the primal is computed once beside the n_free tangents
    def fx(x):
        val, aux = _weighted(problem, barrier, base.at[idx].set(x), w, guess)
        return val, (val, aux)

    g, (val, aux) = jax.jacfwd(fx, has_aux=True)(x)
    return (val, aux), g


@dataclass(frozen=True, eq=False)
class Objective:
    """L of `metric` on `problem`, restricted to the free parameters of a design."""

    problem: Problem
    metric: str
    barrier: Barrier
    base: np.ndarray  # full parameter vector holding the fixed values
    fixed: frozenset = frozenset()

    @property
    def robot(self) -> Robot:
        return self.problem.robot

    @property
    def free(self) -> tuple[str, ...]:
        return tuple(n for n in self.robot.names if n not in self.fixed)

    @cached_property
    def _free_idx(self):
        return np.array([self.robot.names.index(n) for n in self.free])

    def full(self, x):
        """Full parameter vector from the free ones (works on JAX tracers and numpy)."""
        return jnp.asarray(self.base, dtype=float).at[self._free_idx].set(x)

    @cached_property
    def _w(self):
        return metric_weights(self.metric)

    def guess(self, x):
        """Host side: check the design (bounds, closure, assembly mode) and return Newton's start."""
        p = np.asarray(self.full(np.asarray(x, dtype=float)))
        solve_initial_state(self.robot, p)
        return jnp.asarray(self.robot.initial_guess(p))

    def value(self, x) -> tuple[float, dict]:
        val, aux = _value(self.problem, self.barrier, self.full(jnp.asarray(x, dtype=float)), self._w, self.guess(x))
        return float(val), {k: float(v) for k, v in aux.items()}

    def fd_gradient(self, x, step: float = FD_STEP):
        """(L, aux, dL/dx, schemes, failures) by finite differences of `step`: central where x ± step lies
        inside the bounds, else one-sided of second order, (−3L(x) + 4L(x ± step) − L(x ± 2 step)) / (±2 step).
        schemes[name] says which ("central", "forward" or "backward"); failures[name] why a component is
        not finite (a perturbed rollout that is not, or whose QP stopped converging)."""
        x = np.asarray(x, dtype=float)
        lo, hi = (b[self._free_idx] for b in self.robot.bounds())
        val, aux = self.value(x)
        g, schemes, failures = np.zeros_like(x), {}, {}
        for i, name in enumerate(self.free):
            e = np.zeros_like(x)
            e[i] = step

            def at(k):  # L at x + k·e, noting why it is not to be trusted
                v, a = self.value(x + k * e)
                if not np.isfinite(v) or not converged(a["qp_primal_max"], a["qp_dual_max"]):
                    failures[name] = (f"the rollout at {name} {'+' if k > 0 else '−'} {abs(k) * step:g} "
                                      + ("is not finite" if not np.isfinite(v) else
                                         f"has a QP that stopped converging (primal residual {a['qp_primal_max']:.1e})"))
                return v

            if x[i] - step >= lo[i] and x[i] + step <= hi[i]:
                schemes[name] = "central"
                g[i] = (at(1) - at(-1)) / (2 * step)
            else:
                sign = 1.0 if x[i] + 2 * step <= hi[i] else -1.0
                if not lo[i] <= x[i] + sign * 2 * step <= hi[i]:
                    raise DesignError(f"parameter {name}: its range [{lo[i]:g}, {hi[i]:g}] is narrower than "
                                      f"two finite-difference steps of {step:g}")
                schemes[name] = "forward" if sign > 0 else "backward"
                g[i] = (-3 * val + 4 * at(sign) - at(2 * sign)) / (2 * sign * step)
        return val, aux, g, schemes, failures

    def value_and_grad(self, x, mode: str = "reverse"):
        """(L, aux, dL/dx) with dL/dx over the free parameters, in the given mode."""
        x = np.asarray(x, dtype=float)
        if mode == "reverse":  # the adjoint costs the same for all n_p: differentiate the full vector
            (val, aux), g = _value_and_grad(self.problem, self.barrier, self.full(jnp.asarray(x)), self._w, self.guess(x))
            g = np.asarray(g)[self._free_idx]
        elif mode == "forward":
            (val, aux), g = _forward(self.problem, self.barrier, jnp.asarray(x), jnp.asarray(self.base, dtype=float),
                                     jnp.asarray(self._free_idx), self._w, self.guess(x))
        elif mode == "fd":
            return self.fd_gradient(x)[:3]
        else:
            raise ConfigError(f"unknown gradient mode {mode!r}; valid: {', '.join(MODES)}")
        return float(val), {k: float(v) for k, v in aux.items()}, np.asarray(g)


    def many(self, X, grad: bool = False) -> list[dict]:
        """L of every row of X (B, n_free) in one batched rollout (`batch_losses`), and with `grad`
        dL/dx of each by one reverse sweep. Each row gets {"L", "aux"(, "grad")}, or {"error"} for a
        design the model refuses at its stance (it does not stop the others)."""
        from ..errors import InfeasibleDesignError

        X = np.atleast_2d(np.asarray(X, dtype=float))
        rows, errors = [], {}
        for i, x in enumerate(X):
            try:
                rows.append((np.asarray(self.full(x)), np.asarray(self.guess(x))))
            except InfeasibleDesignError as e:
                errors[i] = str(e)
                rows.append(None)
        ok = [r for r in rows if r is not None]
        if not ok:
            return [{"error": errors[i]} for i in range(len(X))]
        rows = [r if r is not None else ok[0] for r in rows]  # a stand-in keeps the batch's shape
        P, G = np.stack([r[0] for r in rows]), np.stack([r[1] for r in rows])
        # At most MAX_ROLLOUTS (design, task) pairs a call (XLA:CPU deadlocks on large ones: see MAX_ROLLOUTS);
        # a longer batch goes in chunks of one size (the last padded), so it compiles once.
        T = len(self.problem.tasks) * (self.problem.n_scenarios or 1)  # rollouts per design
        size = len(X) if len(X) * T <= MAX_ROLLOUTS else max(1, MAX_ROLLOUTS // T)
        parts = []
        for i in range(0, len(X), size):
            pad = max(0, i + size - len(X))
            Pc, Gc = (np.concatenate([A[i:i + size], np.repeat(A[:1], pad, axis=0)]) for A in (P, G))
            if grad:
                (_, (v, a)), g = _batch_value_and_grad(self.problem, self.barrier, jnp.asarray(Pc), self._w, jnp.asarray(Gc))
                g = np.asarray(g)[:, self._free_idx]
            else:
                (v, a), g = _batch_value(self.problem, self.barrier, jnp.asarray(Pc), self._w, jnp.asarray(Gc)), None
            n = size - pad
            parts.append((np.asarray(v)[:n], {k: np.asarray(x)[:n] for k, x in a.items()}, None if g is None else g[:n]))
        vals = np.concatenate([pt[0] for pt in parts])
        aux = {k: np.concatenate([pt[1][k] for pt in parts]) for k in parts[0][1]}
        if grad:
            g = np.concatenate([pt[2] for pt in parts])
        out = []
        for i in range(len(X)):
            if i in errors:
                out.append({"error": errors[i]})
                continue
            rec = {"L": float(vals[i]), "aux": {k: float(v[i]) for k, v in aux.items()}}
            if grad:
                rec["grad"] = g[i]
            out.append(rec)
        return out


def make_objective(problem: Problem, metric: str, p, fixed=(), barrier: Barrier = Barrier()) -> Objective:
    """The Objective of `metric` on `problem` from design p, the parameters `fixed` held at p's values."""
    robot = problem.robot
    fixed = frozenset(fixed)
    m = mt.metric(metric)
    if m.travels and not np.asarray(problem.moving).any():
        raise ConfigError(f"metric {metric} needs a task that travels; the tasks {', '.join(problem.names)} "
                          f"have speed 0: add one that moves")
    if m.motors and robot.build(np.asarray(p, dtype=float)).drive is None:
        raise ConfigError(f"metric {metric} needs the robot's motors, and {robot.name} has ideal torque sources: "
                          f"give its robot file's [actuators.motor] (docs/robots.md)")
    unknown = sorted(fixed - set(robot.names))
    if unknown:
        raise DesignError(f"cannot fix unknown parameter(s) {', '.join(unknown)}; valid: {', '.join(robot.names)}")
    if fixed >= set(robot.names):
        raise DesignError(f"every parameter of {robot.name} is fixed ({', '.join(robot.names)}): nothing to optimize")
    return Objective(problem, metric, barrier, np.asarray(p, dtype=float), fixed)


def spec_objective(robot: Robot, spec: ObjectiveSpec, p, fixed=()) -> Objective:
    """The Objective a run's ObjectiveSpec (its config.json record) describes for `robot`."""
    return make_objective(spec.problem(robot), spec.metric, p, fixed, spec.condition_barrier)
