"""Performance measures of a rollout (paper §V-B, eq. 14–16), as time means (docs/design.md).

With π_k = u_k ∘ Sᵀτ_k the power tuple (only actuated joints contribute), over k = 1…N−1:

    SMAV = (1/N) Σ ‖τ_k‖²                    [N² m²]   minimised
    PQ   = (1/N) Σ (1ᵀπ_k)² − ‖π_k‖²          [W²]      maximised (its loss is −PQ)
    PZR  = (1/N) Σ 1ᵀ⌊π_k⌋⁺                   [W]       minimised

The paper prints a factor h/N, but its Table II values and units are time averages.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import jax.numpy as jnp

from .errors import ConfigError


def power(u, tau, actuated_dofs):
    """π = u ∘ Sᵀτ restricted to the actuated joints, (N, nτ)."""
    return u[..., jnp.array(actuated_dofs)] * tau


def _smav_integrand(u, tau, actuated_dofs):
    return jnp.sum(tau**2, axis=-1)


def _pq_integrand(u, tau, actuated_dofs):
    pi = power(u, tau, actuated_dofs)
    return jnp.sum(pi, axis=-1) ** 2 - jnp.sum(pi**2, axis=-1)


def _pzr_integrand(u, tau, actuated_dofs):
    return jnp.sum(jnp.maximum(power(u, tau, actuated_dofs), 0.0), axis=-1)


@dataclass(frozen=True)
class Metric:
    name: str
    label: str
    unit: str
    sense: float  # +1: minimised; −1: maximised (its loss is −value)
    scale: float  # Dog V2's value in the paper's Table II, so that one barrier weight means the same push for every metric
    integrand: Callable  # (u (N, nv), τ (N, nτ), actuated dofs) → (N,) per-step value; the metric is its mean


# A new metric is one entry here: the objective, the CLI's choices and the tables read this registry.
METRICS = {
    "smav": Metric("smav", "SMAV", "N²m²", 1.0, 1000.0, _smav_integrand),
    "pq": Metric("pq", "PQ", "W²", -1.0, 1000.0, _pq_integrand),
    "pzr": Metric("pzr", "PZR", "W", 1.0, 25.0, _pzr_integrand),
}


def metric(name: str) -> Metric:
    try:
        return METRICS[name]
    except (KeyError, TypeError):
        raise ConfigError(f"unknown metric {name!r}; valid: {', '.join(METRICS)}") from None


def integrands(u, tau, actuated_dofs) -> dict:
    """Per-step integrands of every metric, (N,) each: each metric is the mean of its integrand."""
    return {name: m.integrand(u, tau, actuated_dofs) for name, m in METRICS.items()}


def mean(integrand):
    """(1/N) Σ_{k=1}^{N−1} of a per-step integrand (the first step, the initial state, is skipped)."""
    return jnp.sum(integrand[1:]) / integrand.shape[0]


def value(name: str, u, tau, actuated_dofs):
    return mean(metric(name).integrand(u, tau, actuated_dofs))


def smav(tau):
    return mean(_smav_integrand(None, tau, None))


def pq(u, tau, actuated_dofs):
    return value("pq", u, tau, actuated_dofs)


def pzr(u, tau, actuated_dofs):
    return value("pzr", u, tau, actuated_dofs)


def all_metrics(u, tau, actuated_dofs) -> dict:
    return {name: mean(v) for name, v in integrands(u, tau, actuated_dofs).items()}


def loss(name: str, u, tau, actuated_dofs):
    """The quantity to minimise for metric `name` (PQ is maximised)."""
    return metric(name).sense * value(name, u, tau, actuated_dofs)


def cost_of_transport(u, tau, actuated_dofs, mass, distance, h, gravity=9.81):
    """Positive mechanical work per weight and distance travelled (nan when standing still)."""
    work = jnp.sum(jnp.maximum(power(u, tau, actuated_dofs), 0.0)) * h
    return jnp.where(jnp.abs(distance) > 1e-3, work / (mass * gravity * jnp.abs(distance)), jnp.nan)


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
