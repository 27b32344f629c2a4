"""Performance measures of a rollout (paper §V-B, eq. 14–16), as time means (docs/design.md), and
the registry that names them: a new metric is one entry of METRICS.

With π_k = u_k ∘ Sᵀτ_k the power tuple (only actuated joints contribute), over k = 1…N−1:

    SMAV = (1/N) Σ ‖τ_k‖²                    [N² m²]   minimised
    PQ   = (1/N) Σ (1ᵀπ_k)² − ‖π_k‖²          [W²]      maximised (its loss is −PQ)
    PZR  = (1/N) Σ 1ᵀ⌊π_k⌋⁺                   [W]       minimised
    CoT  = h Σ 1ᵀ⌊π_k⌋⁺ / (m g |Δx|)          [1]       minimised (the positive work per weight and
                                                        distance; undefined for a run that does not travel)

and, for a robot with motors (model/drive.py: P_k = Σ_j k_t I ω_m + R I², the battery's power):

    CoTₑ  = h Σ P_k / (m g |Δx|),  CoTₑ⁺ = h Σ ⌊P_k⌋⁺ / (m g |Δx|)   with and without regeneration
    Eₑ    = h Σ P_k / |Δx|                    [J/m]     electrical energy per distance
    Imax  = max |I|                           [A]       peak winding current
    τrms  = max_j √((1/N) Σ τ_jk²)             [N m]     the hottest joint's RMS torque (any robot)

The paper prints a factor h/N, but its Table II values and units are time averages.

A weighted figure is the tasks' weighted mean; one that needs travel (CoT and the electrical ones)
leaves out the tasks that stand, which still run, must track, and are refused when they do not
(`shares`): an objective of CoT over Table I is the trots' CoT with the stand held to its job.

A metric sees a rollout's per-step records (`rec`: q, u, τ, contact, … with a leading step axis,
sim.record.Record, of either engine) and the `Context` of the run: what it needs of the
robot (its actuated joints, its mass) and of the time grid.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, NamedTuple

import jax.numpy as jnp

from .errors import ConfigError
from .model import drive as dr
from .model.drive import Drive
from .model.dynamics import GRAVITY  # m/s² (the dynamics' own: one value of g)
# m: a run whose base travels less than this has no cost of transport. At 1 mm (before) an in-place
# trot that drifted a few mm got a CoT of 34 (the zoo's A1, CROUCHED TROT): work divided by noise.
# 5 cm is less than a tenth of what a trotting task covers after its ramp, and more than any drift.
MIN_TRAVEL = 0.05


class Context(NamedTuple):
    """What a metric knows of a run besides its records."""

    actuated_dofs: tuple  # velocity index of each τ entry
    mass: float  # the robot's total mass, kg (a JAX scalar inside a traced design)
    h: float  # control step, s
    drive: Drive | None = None  # the motors (model/drive.py); None: ideal torque sources, no electrical metrics


def power(u, tau, actuated_dofs):
    """π = u ∘ Sᵀτ restricted to the actuated joints, (N, nτ)."""
    return u[..., jnp.array(actuated_dofs)] * tau


def mean(integrand):
    """(1/N) Σ_{k=1}^{N−1} of a per-step integrand (the first step, the initial state, is skipped)."""
    return jnp.sum(integrand[1:]) / integrand.shape[0]


def smav_integrand(rec, ctx: Context):
    return jnp.sum(rec.tau**2, axis=-1)


def pq_integrand(rec, ctx: Context):
    pi = power(rec.u, rec.tau, ctx.actuated_dofs)
    return jnp.sum(pi, axis=-1) ** 2 - jnp.sum(pi**2, axis=-1)


def pzr_integrand(rec, ctx: Context):
    return jnp.sum(jnp.maximum(power(rec.u, rec.tau, ctx.actuated_dofs), 0.0), axis=-1)


def travel(rec):
    """How far the base moved forward (along x) over the run, m."""
    return rec.q[-1, 0] - rec.q[0, 0]


def cost_of_transport(rec, ctx: Context):
    work = jnp.sum(jnp.maximum(power(rec.u, rec.tau, ctx.actuated_dofs), 0.0)) * ctx.h
    d = jnp.abs(travel(rec))
    # the safe denominator keeps the derivative of a run that stands finite (it is then not selected)
    return jnp.where(d > MIN_TRAVEL, work / (ctx.mass * GRAVITY * jnp.maximum(d, MIN_TRAVEL)), jnp.nan)


def _no_travel(rec, ctx: Context) -> str:
    return (f"the base moved {float(travel(rec)) * 1e3:.1f} mm forward (less than {MIN_TRAVEL * 1e3:.0f} mm): "
            f"no transport to divide by")


def bus_power(rec, ctx: Context):
    """What the battery gives, Σ over the motors of k_t I ω_m + R I² (model/drive.py), (N,) W."""
    return jnp.sum(dr.electrical_power(ctx.drive, rec.tau, rec.u[..., jnp.array(ctx.actuated_dofs)]), axis=-1)


def _per_distance(regen: bool, per_weight: bool):
    """Electrical energy over the run per distance travelled (J/m), or per weight and distance (a cost of
    transport): with regeneration the bus's net energy (a braking motor charges the battery, or feeds the
    others), without it only what the bus draws (regenerated power is burnt in the driver)."""
    def value(rec, ctx: Context):
        if ctx.drive is None:
            return jnp.nan
        P = bus_power(rec, ctx)
        energy = jnp.sum(P if regen else jnp.maximum(P, 0.0)) * ctx.h
        d = jnp.abs(travel(rec))
        per = ctx.mass * GRAVITY * jnp.maximum(d, MIN_TRAVEL) if per_weight else jnp.maximum(d, MIN_TRAVEL)
        return jnp.where(d > MIN_TRAVEL, energy / per, jnp.nan)
    return value


def _no_motors_or_travel(rec, ctx: Context) -> str:
    return _no_motors(rec, ctx) if ctx.drive is None else _no_travel(rec, ctx)


def peak_current(rec, ctx: Context):
    """The largest winding current of any motor over the run, A."""
    if ctx.drive is None:
        return jnp.nan
    return jnp.max(jnp.abs(dr.current(ctx.drive, rec.tau)))


def _no_motors(rec, ctx: Context) -> str:
    return "no motor model: give the robot file's [actuators.motor] (docs/robots.md)"


def rms_torque(rec, ctx: Context):
    """The hottest joint's RMS torque over steps 1…N−1 (a motor's copper loss goes with τ²), N m."""
    return jnp.sqrt(jnp.max(jnp.sum(rec.tau[1:] ** 2, axis=0) / rec.tau.shape[0]))


@dataclass(frozen=True)
class Metric:
    name: str
    label: str
    unit: str
    sense: float  # +1: minimised; −1: maximised (its loss is −value)
    scale: float  # Dog V2's value (Table II's where it has one), so that one barrier weight means the same push for every metric
    value: Callable  # (rec, Context) → the run's scalar value
    integrand: Callable | None = None  # (rec, Context) → (N,) per step, where the value is its `mean` (the report plots it)
    fmt: str = ".1f"  # how a table prints it
    paper: bool = True  # one of the paper's Table II
    undefined: Callable | None = None  # (rec, Context) → why the value is not finite for this run (it can be, without a fault)
    travels: bool = False  # defined only for a task that travels (an objective of it refuses one that stands)
    motors: bool = False  # defined only for a robot with motors (an objective of it refuses ideal actuators)


def _mean_of(integrand) -> Callable:
    return lambda rec, ctx: mean(integrand(rec, ctx))


# A new metric is one entry here: the objective, the CLI's choices, the tables and the report read this registry.
METRICS = {
    "smav": Metric("smav", "SMAV", "N²m²", 1.0, 1000.0, _mean_of(smav_integrand), smav_integrand),
    "pq": Metric("pq", "PQ", "W²", -1.0, 1000.0, _mean_of(pq_integrand), pq_integrand),
    "pzr": Metric("pzr", "PZR", "W", 1.0, 25.0, _mean_of(pzr_integrand), pzr_integrand, fmt=".2f"),
    "cost_of_transport": Metric("cost_of_transport", "CoT", "1", 1.0, 0.1, cost_of_transport, fmt=".3f",
                                paper=False, undefined=_no_travel, travels=True),
    "cot_elec": Metric("cot_elec", "CoTₑ", "1", 1.0, 0.3, _per_distance(True, True), fmt=".3f", paper=False,
                       undefined=_no_motors_or_travel, travels=True, motors=True),
    "cot_elec_noregen": Metric("cot_elec_noregen", "CoTₑ⁺", "1", 1.0, 0.3, _per_distance(False, True), fmt=".3f",
                               paper=False, undefined=_no_motors_or_travel, travels=True, motors=True),
    "energy_elec": Metric("energy_elec", "Eₑ", "J/m", 1.0, 30.0, _per_distance(True, False), fmt=".2f", paper=False,
                          undefined=_no_motors_or_travel, travels=True, motors=True),
    "peak_current": Metric("peak_current", "Imax", "A", 1.0, 10.0, peak_current, fmt=".2f", paper=False,
                           undefined=_no_motors, motors=True),
    "rms_torque": Metric("rms_torque", "τrms", "N m", 1.0, 10.0, rms_torque, fmt=".2f", paper=False),
}
PAPER = tuple(n for n, m in METRICS.items() if m.paper)  # the paper's Table II, in its order


def shares(weights, moving):
    """(n_metrics, n_tasks): each task's share of each metric's weighted figure, from the tasks'
    weights and whether each travels (`moving`, bool): a metric that needs travel counts only the
    tasks that do; each row sums to 1, or is all 0 where no task counts. Pure JAX (traced weights)."""
    travels = jnp.array([m.travels for m in METRICS.values()])
    w = jnp.where(travels[:, None] & ~jnp.asarray(moving)[None, :], 0.0, jnp.asarray(weights, dtype=float)[None, :])
    total = jnp.sum(w, axis=1, keepdims=True)
    return w / jnp.where(total > 0, total, 1.0)


def counted(names, weights, moving) -> dict:
    """Host side of `shares`: per metric, the (task name, share) pairs it counts, in task order."""
    S = shares(weights, moving)
    return {k: [(n, float(s)) for n, s in zip(names, row) if s > 0] for k, row in zip(METRICS, S.tolist())}


def weighted(share, per_task):
    """Each metric's weighted figure (n_metrics,) from `shares` and the per-task values (n_tasks,
    n_metrics); NaN where no task counts. A task left out (a stand's undefined CoT) spills nothing."""
    values = jnp.sum(share * jnp.where(share.T > 0, per_task, 0.0).T, axis=1)
    return jnp.where(jnp.sum(share, axis=1) > 0, values, jnp.nan)


def metric(name: str) -> Metric:
    try:
        return METRICS[name]
    except (KeyError, TypeError):
        raise ConfigError(f"unknown metric {name!r}; valid: {', '.join(METRICS)}") from None


def integrands(rec, ctx: Context) -> dict:
    """Per-step integrands, (N,) each, of the metrics that are time means of one."""
    return {name: m.integrand(rec, ctx) for name, m in METRICS.items() if m.integrand is not None}


def text(name: str, v) -> str:
    """A metric's value as a table prints it ("–" where it is missing or undefined)."""
    return format(v, METRICS[name].fmt) if v is not None and math.isfinite(v) else "–"


def line(values: dict) -> str:
    """The metrics among `values` (name → value) as one line, `label value` each; an undefined one is left out."""
    return "  ".join(f"{m.label} {text(k, values[k])}" for k, m in METRICS.items()
                     if values.get(k) is not None and math.isfinite(values[k]))


def peak_torque(tau):
    return jnp.max(jnp.abs(tau))


def relaxed_log_barrier(h, mu, delta):
    """Relaxed log-barrier of h ≥ 0 (Grandia et al. 2019, eq. 9): −μ ln h, quadratic below δ."""
    safe = jnp.maximum(h, delta)
    quad = mu * (0.5 * ((h - 2.0 * delta) / delta) ** 2 - 0.5 - jnp.log(delta))
    return jnp.where(h > delta, -mu * jnp.log(safe), quad)


def condition_barrier(cond, threshold, cond_max, mu, delta):
    """Penalty on closed-chain condition numbers κ above `threshold`, growing as they near `cond_max`.

    It acts on the reciprocal ρ = 1/κ = σ_min/σ_max, the chain's distance to singularity, which
    varies smoothly (like an angle) through a near-flat linkage, where κ itself spikes as 1/ρ and
    its slope as 1/ρ²: a barrier in κ made the gradient of a design that passes near a dead point
    10⁸ and stalled L-BFGS (measured at the Table II initial designs). The relaxed log-barrier of
    h = ρ − 1/cond_max (δ in units of ρ) minus its tangent at ρ = 1/threshold: zero with zero
    slope for κ ≤ threshold, convex and C¹ above, finite (quadratic) for κ → ∞, so a line search
    that strays there is pushed back rather than broken. Mean over steps and loops.
    """
    if cond.size == 0:
        return jnp.zeros(())
    rho = 1.0 / cond
    h = rho - 1.0 / cond_max
    h0 = 1.0 / threshold - 1.0 / cond_max
    b = relaxed_log_barrier(h, mu, delta) - relaxed_log_barrier(jnp.asarray(h0), mu, delta) + mu / h0 * (h - h0)
    return jnp.mean(jnp.where(cond > threshold, b, 0.0))
