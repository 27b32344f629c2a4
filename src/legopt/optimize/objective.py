"""The design objective L(p) (paper eq. 11) and its gradient in three modes.

    L(p) = Σ_t w_t · loss_t(p) / Σ_t w_t  +  μ_m · barrier(1/κ(J_CKC) along the rollouts)

with loss_t the chosen metric m (SMAV, −PQ or PZR) of task t's closed-loop rollout and
μ_m = barrier_weight · METRIC_SCALE[m] (metrics.condition_barrier).

* ``forward`` — `jax.jacfwd`: the paper's direct sensitivity analysis (eq. 12), one
  tangent per free parameter pushed through x0(p) (eq. 9) and all N steps;
* ``reverse`` — `jax.grad`: the adjoint, one backward sweep whatever n_p is;
* ``fd`` — double-sided central differences, the paper's method: 2·n_p rollouts. The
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

from dataclasses import dataclass, field, replace
from functools import cached_property, lru_cache

import jax
import jax.numpy as jnp
import numpy as np

from .. import metrics as mt
from ..control import planner as pl
from ..control.wbc import WBCConfig
from ..designs.base import Robot
from ..sim.evaluate import TASKS, WEIGHTS
from ..sim.initial_state import solve_initial_state
from ..sim.rollout import N, simulate, task_params

MODES = ("forward", "reverse", "fd")
# The barrier's weight is given relative to each metric's scale — Dog V2's values in the paper's
# Table II (1183 N²m², −427 W², 24 W) — so one μ means the same push whichever metric is optimized.
METRIC_SCALE = {"smav": 1000.0, "pq": 1000.0, "pzr": 25.0}
FD_STEP = 1e-5


@dataclass(frozen=True)
class ObjectiveSpec:
    """What is optimized: metric, tasks (weights of Table I), horizon, barrier, controller."""

    metric: str = "smav"
    tasks: tuple[str, ...] = TASKS
    steps: int = N
    barrier: bool = True
    cond_threshold: float = 50.0  # κ(J_CKC) above which the barrier acts
    cond_max: float = 500.0  # where the (unrelaxed) barrier would be infinite
    barrier_weight: float = 1.0  # μ, relative to the metric's scale (METRIC_SCALE)
    barrier_delta: float = 1e-3  # relaxation width δ of the log-barrier, in units of 1/κ
    wbc: WBCConfig = field(default_factory=WBCConfig)
    gait: pl.GaitConfig = field(default_factory=pl.GaitConfig)

    def __post_init__(self):
        if self.metric not in mt.METRICS:
            raise ValueError(f"unknown metric {self.metric!r}; valid: {', '.join(mt.METRICS)}")
        bad = [t for t in self.tasks if t not in TASKS]
        if bad:
            raise ValueError(f"unknown task(s) {', '.join(bad)}; valid: {', '.join(TASKS)}")


def design_losses(robot: Robot, spec: ObjectiveSpec, p, guess, s0: bool = True):
    """The loss of every metric, (L_smav, L_pq, L_pzr) (barrier included), and the parts, as pure JAX.

    One rollout serves all three metrics, so a Jacobian of this vector checks them at once.
    `s0=False` cuts the initial-state sensitivity (x0 treated as a constant): only for
    showing that eq. 9 matters.
    """
    topo = robot.topology
    if s0:
        sim = lambda task: simulate(robot, p, guess, task, spec.steps, spec.wbc, spec.gait)  # noqa: E731
    else:
        from ..sim import initial_state as ist

        q0 = jax.lax.stop_gradient(ist.initial_state(robot, p, guess)[0])
        sim = lambda task: simulate(robot, p, guess, task, spec.steps, spec.wbc, spec.gait, x0=q0)  # noqa: E731
    trajs = jax.vmap(sim)(task_params(list(spec.tasks)))
    w = jnp.array([WEIGHTS[t] for t in spec.tasks])
    w = w / jnp.sum(w)
    per_task = jax.vmap(lambda u, tau: jnp.stack([mt.smav(tau), mt.pq(u, tau, topo.actuated_dofs),
                                                    mt.pzr(u, tau, topo.actuated_dofs)]))(trajs.u, trajs.tau)
    weighted = w @ per_task  # (smav, pq, pzr)
    barrier = jnp.zeros(())
    if spec.barrier and topo.loops:
        barrier = mt.condition_barrier(trajs.loop_cond, spec.cond_threshold, spec.cond_max,
                                       spec.barrier_weight, spec.barrier_delta)
    aux = {"smav": weighted[0], "pq": weighted[1], "pzr": weighted[2], "barrier": barrier,  # × METRIC_SCALE in L
           "cond_max": jnp.max(trajs.loop_cond, initial=0.0),
           # worst QP residuals over all steps and tasks: the optimizer rejects a non-converged rollout
           "qp_primal_max": jnp.max(trajs.qp_primal), "qp_dual_max": jnp.max(trajs.qp_dual)}
    scale = jnp.array([METRIC_SCALE[m] for m in mt.METRICS])
    return jnp.stack([weighted[0], -weighted[1], weighted[2]]) + scale * barrier, aux


def design_loss(robot: Robot, spec: ObjectiveSpec, p, guess, s0: bool = True):
    """L(p) of spec.metric and its parts (weighted metrics, barrier)."""
    losses, aux = design_losses(robot, spec, p, guess, s0)
    return losses[mt.METRICS.index(spec.metric)], aux


def metric_weights(metric: str):
    """One-hot weight selecting `metric`'s loss from the vector of design_losses."""
    return jnp.asarray(np.eye(len(mt.METRICS))[mt.METRICS.index(metric)])


@lru_cache(maxsize=None)
def _compiled(robot: Robot, spec: ObjectiveSpec):
    """value, reverse and forward functions of (p or x, …, w, guess), jitted once per robot and spec
    (spec.metric is normalised away by the caller: w selects the metric at run time)."""

    def f(p, w, guess):
        losses, aux = design_losses(robot, spec, p, guess)
        return w @ losses, aux

    def forward(x, base, idx, w, guess):
        # the loss rides along as aux, so the primal is computed once beside the n_free tangents
        def fx(x):
            val, aux = f(base.at[idx].set(x), w, guess)
            return val, (val, aux)

        g, (val, aux) = jax.jacfwd(fx, has_aux=True)(x)
        return (val, aux), g

    return jax.jit(f), jax.jit(jax.value_and_grad(f, has_aux=True)), jax.jit(forward)


@dataclass(frozen=True, eq=False)
class Objective:
    """L restricted to the free parameters of a design."""

    robot: Robot
    spec: ObjectiveSpec
    base: np.ndarray  # full parameter vector holding the fixed values
    fixed: frozenset = frozenset()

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
    def _fns(self):
        return _compiled(self.robot, replace(self.spec, metric=mt.METRICS[0]))

    @cached_property
    def _w(self):
        return metric_weights(self.spec.metric)

    def guess(self, x):
        """Host side: check the design (bounds, closure, assembly mode) and return Newton's start."""
        p = np.asarray(self.full(np.asarray(x, dtype=float)))
        solve_initial_state(self.robot, p)
        return jnp.asarray(self.robot.initial_guess(p))

    def value(self, x) -> tuple[float, dict]:
        val, aux = self._fns[0](self.full(jnp.asarray(x, dtype=float)), self._w, self.guess(x))
        return float(val), {k: float(v) for k, v in aux.items()}

    def value_and_grad(self, x, mode: str = "reverse"):
        """(L, aux, dL/dx) with dL/dx over the free parameters, in the given mode."""
        x = np.asarray(x, dtype=float)
        if mode == "reverse":  # the adjoint costs the same for all n_p: differentiate the full vector
            (val, aux), g = self._fns[1](self.full(jnp.asarray(x)), self._w, self.guess(x))
            g = np.asarray(g)[self._free_idx]
        elif mode == "forward":
            (val, aux), g = self._fns[2](jnp.asarray(x), jnp.asarray(self.base, dtype=float),
                                         jnp.asarray(self._free_idx), self._w, self.guess(x))
        elif mode == "fd":
            val, aux = self.value(x)
            g = np.zeros_like(x)
            for i in range(len(x)):
                e = np.zeros_like(x)
                e[i] = FD_STEP
                g[i] = (self.value(x + e)[0] - self.value(x - e)[0]) / (2 * FD_STEP)
            return float(val), aux, g
        else:
            raise ValueError(f"unknown gradient mode {mode!r}; valid: {', '.join(MODES)}")
        return float(val), {k: float(v) for k, v in aux.items()}, np.asarray(g)


def make_objective(robot: Robot, spec: ObjectiveSpec, p, fixed=()) -> Objective:
    fixed = frozenset(fixed)
    unknown = sorted(fixed - set(robot.names))
    if unknown:
        from ..errors import DesignError

        raise DesignError(f"cannot fix unknown parameter(s) {', '.join(unknown)}; valid: {', '.join(robot.names)}")
    return Objective(robot, spec, np.asarray(p, dtype=float), fixed)
