"""Performance measures of a rollout (paper §V-B, eq. 14–16), as time means (DESIGN.md).

With π_k = u_k ∘ Sᵀτ_k the power tuple (only actuated joints contribute), over k = 1…N−1:

    SMAV = (1/N) Σ ‖τ_k‖²                    [N² m²]   minimised
    PQ   = (1/N) Σ (1ᵀπ_k)² − ‖π_k‖²          [W²]      maximised (its loss is −PQ)
    PZR  = (1/N) Σ 1ᵀ⌊π_k⌋⁺                   [W]       minimised

The paper prints a factor h/N, but its Table II values and units are time averages.
"""

from __future__ import annotations

import jax.numpy as jnp

METRICS = ("smav", "pq", "pzr")


def power(u, tau, actuated_dofs):
    """π = u ∘ Sᵀτ restricted to the actuated joints, (N, nτ)."""
    return u[..., jnp.array(actuated_dofs)] * tau


def smav(tau):
    N = tau.shape[0]
    return jnp.sum(tau[1:] ** 2) / N


def pq(u, tau, actuated_dofs):
    pi = power(u, tau, actuated_dofs)[1:]
    N = tau.shape[0]
    return jnp.sum(jnp.sum(pi, axis=-1) ** 2 - jnp.sum(pi**2, axis=-1)) / N


def pzr(u, tau, actuated_dofs):
    pi = power(u, tau, actuated_dofs)[1:]
    N = tau.shape[0]
    return jnp.sum(jnp.maximum(pi, 0.0)) / N


def all_metrics(u, tau, actuated_dofs) -> dict:
    return {"smav": smav(tau), "pq": pq(u, tau, actuated_dofs), "pzr": pzr(u, tau, actuated_dofs)}


def loss(name: str, u, tau, actuated_dofs):
    """The quantity to minimise for metric `name` (PQ is maximised)."""
    if name == "smav":
        return smav(tau)
    if name == "pq":
        return -pq(u, tau, actuated_dofs)
    if name == "pzr":
        return pzr(u, tau, actuated_dofs)
    raise ValueError(f"unknown metric {name!r}; valid: {', '.join(METRICS)}")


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
