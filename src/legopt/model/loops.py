"""Planar closed kinematic chains (paper §III-B, eq. 3–4), built from the tree.

A loop is cut at one joint: its two sites must coincide. Walking from each site up to
the bodies' common ancestor gives a chain of planar link vectors ℓ·(cos, sin)(α) whose
absolute angles are sums of hinge angles plus constant offsets, α = Θq + θ (Θ binary).
The closure is the paper's

    f_CKC(q, p) = [cos(Θq + θ)ᵀ; sin(Θq + θ)ᵀ] ℓ(p) = 0  ∈ R²,

where a link walked backwards gets θ += π. Because f is a sum of rotated constant
vectors its derivatives are closed-form: J = ∂f/∂q and J̇u = −Σ ℓ (cos, sin)(α)(Θu)².
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import NamedTuple

import jax.numpy as jnp
import numpy as np
from jax.scipy.linalg import cho_factor, cho_solve

from . import spatial as sp
from .tree import PITCH_AXIS, Geometry, Topology


@dataclass(frozen=True)
class LoopTerms:
    """Static description of one loop as eq. 3 terms."""

    theta_rows: np.ndarray  # (n_terms, nj) the binary Θ over hinge coordinates
    is_site: tuple[bool, ...]  # term's polar comes from a site (True) or a joint placement (False)
    index: tuple[int, ...]  # site or body index of the term's polar (ℓ, β, y)
    sign: np.ndarray  # (n_terms,) +1 along branch a, −1 along branch b


def _chain(topo: Topology, site: int, stop: int, sign: float, terms: list):
    """Terms from `site` up to the common ancestor `stop`, angles in the leg's planar frame."""
    body = topo.site_bodies[site]
    path = topo.ancestors(body)
    path = path[: path.index(stop)]  # bodies strictly below the common ancestor
    for j in path:
        if tuple(topo.axes[j]) != PITCH_AXIS:
            raise ValueError(f"loop through non-planar joint {topo.joint_names[j - 1]}")

    def theta_row(frame):
        # Absolute planar angle of `frame` in the leg frame: all pitch hinges above it.
        row = np.zeros(topo.nj)
        for j in topo.ancestors(frame):
            if j == 0 or tuple(topo.axes[j]) != PITCH_AXIS:
                break
            row[j - 1] = 1.0
        return row

    terms.append((theta_row(body), True, site, sign))
    for j in path:
        terms.append((theta_row(topo.parents[j]), False, j, sign))


@lru_cache(maxsize=None)
def loop_terms(topo: Topology) -> tuple[LoopTerms, ...]:
    out = []
    for loop in topo.loops:
        ba, bb = topo.site_bodies[loop.site_a], topo.site_bodies[loop.site_b]
        common = next(i for i in topo.ancestors(ba) if i in topo.ancestors(bb))
        terms: list = []
        _chain(topo, loop.site_a, common, 1.0, terms)
        _chain(topo, loop.site_b, common, -1.0, terms)
        rows, is_site, index, sign = zip(*terms)
        out.append(LoopTerms(np.stack(rows), tuple(is_site), tuple(index), np.array(sign)))
    return tuple(out)


class _Padded(NamedTuple):
    """All loops' terms in one padded set (L loops × T terms), so each quantity is one op for all loops."""

    theta_rows: np.ndarray  # (L, T, nj)
    polar_index: np.ndarray  # (L, T) row of the term's polar in [site_polar; joint_polar]
    offset: np.ndarray  # (L, T) π for a link walked backwards (lengths stay positive, as in eq. 3)
    used: np.ndarray  # (L, T) 1 for a real term, 0 for padding (ℓ = 0)


@lru_cache(maxsize=None)
def _padded(topo: Topology) -> _Padded:
    terms = loop_terms(topo)
    L, T, ns = len(terms), max((len(t.sign) for t in terms), default=0), len(topo.site_names)
    out = _Padded(np.zeros((L, T, topo.nj)), np.zeros((L, T), int), np.zeros((L, T)), np.zeros((L, T)))
    for k, t in enumerate(terms):
        n = len(t.sign)
        out.theta_rows[k, :n] = t.theta_rows
        out.polar_index[k, :n] = [i if site else ns + i for site, i in zip(t.is_site, t.index)]
        out.offset[k, :n] = np.where(t.sign < 0, np.pi, 0.0)
        out.used[k, :n] = 1.0
    return out


def _terms(topo: Topology, geom: Geometry, q):
    """Absolute angles α = Θq + θ and lengths ℓ of every term, (L, T) each."""
    pad = _padded(topo)
    polar = sp.rows(jnp.concatenate([geom.site_polar, geom.joint_polar]), pad.polar_index)
    alpha = jnp.einsum("ltj,j->lt", pad.theta_rows, q[7:]) + polar[..., 1] + pad.offset
    return alpha, polar[..., 0] * pad.used


def closure(topo: Topology, geom: Geometry, q):
    """f_CKC for every loop, (n_loops, 2), in metres: the gap between its sites in the leg's (x, z) plane."""
    alpha, ell = _terms(topo, geom, q)
    return jnp.stack([jnp.sum(jnp.cos(alpha) * ell, -1), jnp.sum(jnp.sin(alpha) * ell, -1)], -1)


def loop_jacobian(topo: Topology, geom: Geometry, q):
    """J_CKC, (2·n_loops, nv): rows (x, z) of each loop; the base columns are zero."""
    alpha, ell = _terms(topo, geom, q)
    Th = _padded(topo).theta_rows
    rows = jnp.stack([jnp.einsum("lt,ltj->lj", -jnp.sin(alpha) * ell, Th),
                      jnp.einsum("lt,ltj->lj", jnp.cos(alpha) * ell, Th)], 1).reshape(-1, topo.nj)
    return jnp.concatenate([jnp.zeros((rows.shape[0], 6)), rows], axis=1)


def loop_bias(topo: Topology, geom: Geometry, q, u):
    """J̇_CKC u, (2·n_loops,)."""
    alpha, ell = _terms(topo, geom, q)
    rate2 = jnp.einsum("ltj,j->lt", _padded(topo).theta_rows, u[6:]) ** 2
    return -jnp.stack([jnp.sum(jnp.cos(alpha) * ell * rate2, -1), jnp.sum(jnp.sin(alpha) * ell * rate2, -1)], 1).reshape(-1)


def baumgarte_rhs(topo: Topology, geom: Geometry, q, u, h: float, jdu_weight: float = 0.5):
    """w of the stabilised acceleration form J u̇ = −c·J̇u − 2α J u − β² f (eq. 4 with Baumgarte,
    paper §V-A; Siciliano & Khatib eq. 2.110), with the gains of a step h of semi-implicit Euler.

    That integrator moves q with u_{k+1}, the velocity of the step's midpoint, so c = ½, 2α = 1/h
    and β² = 1/h² make f(q_{k+1}) = O(h³): the step closes the loop it starts from (continuous-time
    Baumgarte, c = 1 with fixed α, β, let the chains open by ~1 mm at a power trot).
    """
    J = loop_jacobian(topo, geom, q)
    f = closure(topo, geom, q).reshape(-1)
    rate = 1.0 / h  # 2α = β = 1/h
    return -jdu_weight * loop_bias(topo, geom, q, u) - rate * (J @ u) - rate**2 * f


def project(topo: Topology, geom: Geometry, q):
    """Post-stabilisation: one Gauss–Newton step of the closures, q ← q − J⁺ f(q) (minimum norm).

    The Baumgarte rows keep f(q_{k+1}) = O(h³); this removes the rest (residual O(f²)), so the
    chains stay closed to ~1e-9 m over a whole run. The base columns of J_CKC are zero.
    """
    if not topo.loops:
        return q
    J = loop_jacobian(topo, geom, q)[:, 6:]
    f = closure(topo, geom, q).reshape(-1)
    # J Jᵀ is symmetric positive definite (the chains are independent): Cholesky, not LU,
    # whose pivoting took ~80 more small XLA operations per step, in each pass.
    return q.at[7:].add(-J.T @ cho_solve(cho_factor(J @ J.T), f))


def consistent_state(topo: Topology, geom: Geometry, q, u):
    """A measured state mapped onto the rigid-loop manifold: q ← q − J⁺ f (`project`), u ← u − J⁺ J u.

    A simulator with soft loop constraints (MuJoCo's connect equalities) leaves small closure
    gaps f and gap rates J u (~0.1 mm, ~mm/s); Baumgarte gains of 1/h² turn them into large
    accelerations where a chain passes near its singular pose. A real robot does not measure its
    passive joints either: it computes them from the actuated encoders through the closures.
    This is the minimum-norm version over all hinges (well conditioned where the passive-joint
    Jacobian alone is not).
    """
    if not topo.loops:
        return q, u
    q = project(topo, geom, q)
    J = loop_jacobian(topo, geom, q)[:, 6:]
    return q, u.at[6:].add(-J.T @ jnp.linalg.solve(J @ J.T, J @ u[6:]))


def condition_numbers(topo: Topology, geom: Geometry, q):
    """Condition number σ_max/σ_min of each loop's 2×nv Jacobian (closed form via the 2×2 Gram matrix)."""
    return _cond_2rows(loop_jacobian(topo, geom, q).reshape(len(topo.loops), 2, topo.nv))


def _cond_2rows(Jk):
    """σ_max/σ_min of 2×n matrices (…, 2, n) in closed form (eigenvalues of the 2×2 Gram matrix)."""
    G = Jk @ jnp.swapaxes(Jk, -1, -2)
    tr, det = G[..., 0, 0] + G[..., 1, 1], G[..., 0, 0] * G[..., 1, 1] - G[..., 0, 1] * G[..., 1, 0]
    disc = jnp.sqrt(jnp.maximum(tr * tr - 4.0 * det, 1e-300))  # floor: a finite slope at κ = 1
    lam_max = 0.5 * (tr + disc)
    return lam_max / jnp.sqrt(jnp.maximum(det, 1e-300))  # √(λmax/λmin) with λmin = det/λmax: no cancellation


@lru_cache(maxsize=None)
def passive_columns(topo: Topology) -> tuple[tuple[int, int], ...]:
    """Per loop, the two hinge columns it must solve for: its unactuated joints not claimed by an earlier loop.

    (Dog V3: the upper five-bar solves K and C, the lower four-bar P and E.)
    """
    claimed: set[int] = set()
    out = []
    for t, lp in zip(loop_terms(topo), topo.loops):
        joints = [j for j in range(topo.nj) if t.theta_rows[:, j].any() and not topo.actuated[j + 1] and j not in claimed]
        if len(joints) != 2:
            raise ValueError(f"loop {lp.name}: expected 2 passive joints to solve for, found {len(joints)}")
        claimed.update(joints)
        out.append((6 + joints[0], 6 + joints[1]))
    return tuple(out)


def passive_condition_numbers(topo: Topology, geom: Geometry, q):
    """Condition number of each loop's 2×2 Jacobian w.r.t. the passive joints it solves for.

    It diverges where the actuated joints lose control of the chain: dead points (a crank
    and coupler collinear) and flat parallelograms. The full J_CKC stays well conditioned at
    a dead point (its actuated columns keep it full rank), so the barrier uses this one.
    """
    if not topo.loops:
        return jnp.zeros((0,))
    J = loop_jacobian(topo, geom, q).reshape(len(topo.loops), 2, topo.nv)
    cols = np.array(passive_columns(topo))  # (L, 2)
    return _cond_2rows(J[np.arange(len(cols))[:, None, None], np.arange(2)[None, :, None], cols[:, None, :]])
