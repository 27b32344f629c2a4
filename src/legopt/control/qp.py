"""Dense primal-dual interior-point QP solver in JAX, differentiable in both modes.

Solves

    minimize ½ zᵀQz + cᵀz   subject to   A z = b,   G z ≤ l

with Q symmetric positive definite (on the null space of A suffices) and A of
full row rank.

Method: Mehrotra's predictor-corrector primal-dual interior-point method
(S. Mehrotra, "On the implementation of a primal-dual interior point method",
SIAM J. Optim. 2(4), 1992; see also Nocedal & Wright, *Numerical Optimization*,
2nd ed., §16.6 and Alg. 14.3).  Each Newton step eliminates the slacks and
inequality multipliers (W = diag(nu/s)) and solves the reduced KKT system
[[Q + GᵀWG, Aᵀ], [A, 0]] by the null-space method (Nocedal & Wright §16.2):
Aᵀ = Y R with [Y Z] orthogonal is factored once per solve, because A does not
change between iterations, and each iteration then needs only the Cholesky
factor of the (n-m)×(n-m) reduced Hessian Zᵀ(Q + GᵀWG)Z, shared by predictor
and corrector.  With the controller's m close to n (58 variables, 46
equalities) this is ~3.5x faster than factoring H = Q + GᵀWG and the Schur
complement A H⁻¹ Aᵀ in every iteration; the iterates are the same.

The iteration runs at most a fixed number of times (a `while_loop`, so it jits,
vmaps and scans; it is never differentiated) and stops early once a full Newton
step moves nothing by more than 1e-10 relative: convergence is quadratic there,
so the remaining iterations would not change the result.  It deliberately stops
at the *relaxed* central point s∘nu = kappa instead of s∘nu = 0: the
complementarity target never goes below kappa.  The solution map is then
smooth, and its derivatives stay informative at active bounds (this is the idea
of OptNet / differentiable log-barrier layers: Amos & Kolter, "OptNet", ICML
2017).

Derivatives are given by the implicit function theorem on the relaxed KKT
conditions at the returned point,

    Q z + c + Aᵀy + Gᵀnu = 0,   A z − b = 0,   G z + s − l = 0,   s∘nu = kappa,

through a `jax.custom_jvp` rule whose tangent map is linear in the input
tangents (factors depend on the primal solution only), so JAX obtains reverse
mode by transposing it.  The iterations themselves are never differentiated.
"""

from __future__ import annotations

from functools import partial
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from jax.ad_checkpoint import checkpoint_name
from jax.scipy.linalg import cho_solve, solve_triangular

from ..errors import LegoptError

Array = jax.Array

_STEP_TO_BOUNDARY = 0.99
_STEP_TOL = 1e-10  # early stop: relative size of the last full Newton step
# The name of the solution and its factors in the derivative rule: a `jax.checkpoint` that
# saves it (rollout.simulate) differentiates the solve without rerunning its iterations.
SOLUTION_NAME = "qp_solution"


# A solve has converged when its equality residual is below PRIMAL_TOL; its dual residual may be
# 1e3 × larger, since it carries the relaxed barrier's κ (the controller's rollouts are judged so).
PRIMAL_TOL = 1e-6
DUAL_TOL = 1e-3


class QPError(LegoptError, RuntimeError):
    """The QP solution did not converge (or is not finite)."""


class QP(NamedTuple):
    """min ½zᵀQz + cᵀz  s.t.  Az = b,  Gz ≤ l."""

    Q: Array  # (n, n)
    c: Array  # (n,)
    A: Array  # (m, n)
    b: Array  # (m,)
    G: Array  # (p, n)
    l: Array  # (p,)


class QPSolution(NamedTuple):
    z: Array  # primal solution
    y: Array  # equality multipliers
    nu: Array  # inequality multipliers (> 0)
    s: Array  # inequality slacks (= l - G z up to primal_residual, > 0)
    primal_residual: Array  # scalar, max(|Az - b|, |Gz + s - l|) >= max(Gz - l, 0)
    dual_residual: Array  # scalar, |Qz + c + Aᵀy + Gᵀnu|_inf
    gap: Array  # scalar, mean(s*nu)  (≈ kappa at convergence, by design)
    complementarity: Array  # scalar, |s*nu - kappa|_inf: distance from the relaxed central point
    iterations: Array  # scalar, interior-point iterations run (float: it rides through the derivative rules)


class _Basis(NamedTuple):
    """Orthonormal split of R^n by the QR factorisation Aᵀ = Y R (Z spans null(A))."""

    Y: Array  # (n, m) range of Aᵀ
    Z: Array  # (n, n - m) null space of A
    R: Array  # (m, m) upper triangular
    ZQZ: Array  # Zᵀ Q Z
    GZ: Array  # G Z


class _Factors(NamedTuple):
    basis: _Basis
    w: Array  # W = diag(nu / s)
    L: Array  # chol(Zᵀ (Q + GᵀWG) Z)


def _basis(Q, A, G):
    m = A.shape[0]
    if m == 0:  # no equalities (control/mpc.py's QP): Z = I, and no n × n products to form
        n = Q.shape[0]
        return _Basis(jnp.zeros((n, 0), Q.dtype), jnp.eye(n, dtype=Q.dtype), jnp.zeros((0, 0), Q.dtype), Q, G)
    U, R = jnp.linalg.qr(A.T, mode="complete")
    Y, Z = U[:, :m], U[:, m:]
    return _Basis(Y, Z, R[:m], Z.T @ Q @ Z, G @ Z)


def _factor(basis, w):
    GZ = basis.GZ
    return _Factors(basis, w, jnp.linalg.cholesky(basis.ZQZ + (GZ.T * w) @ GZ))


def _solve_reduced(Q, G, f, r1, r2):
    """Solve [[H, Aᵀ], [A, 0]] [dz; dy] = [r1; r2], H = Q + GᵀWG, in the null space of A."""
    Y, Z, R = f.basis.Y, f.basis.Z, f.basis.R

    def H(v):
        return Q @ v + G.T @ (f.w * (G @ v))

    dz = Y @ solve_triangular(R, r2, trans="T")  # A dz = Rᵀ Yᵀ dz = r2
    dz = dz + Z @ cho_solve((f.L, True), Z.T @ (r1 - H(dz)))
    dy = solve_triangular(R, Y.T @ (r1 - H(dz)))
    return dz, dy


def _newton(Q, G, f, s, nu, r):
    """Newton step for  Q dz + Aᵀdy + Gᵀdnu = -r_d,  A dz = -r_p,
    G dz + ds = -r_i,  nu∘ds + s∘dnu = -r_c,  r = (r_d, r_p, r_i[, r_c]) (no r_c: 0)."""
    r_d, r_p, r_i, r_c = (*r, None)[:4]
    t = (nu / s) * r_i
    if r_c is not None:
        t = t - r_c / s
    dz, dy = _solve_reduced(Q, G, f, -r_d - G.T @ t, -r_p)
    ds = -r_i - G @ dz
    dnu = -(nu * ds) / s
    if r_c is not None:
        dnu = dnu - r_c / s
    return dz, dy, ds, dnu


def _max_step(x, dx):
    """Largest alpha in (0, inf] with x + alpha dx >= 0 (x > 0)."""
    neg = dx < 0
    return jnp.min(jnp.where(neg, -x / jnp.where(neg, dx, -1.0), jnp.inf), initial=jnp.inf)


def _mean(x):
    # p = 0 must not give NaN.
    return jnp.sum(x) / max(x.shape[-1], 1)


def _residuals(qp: QP, z, y, nu, s, kappa):
    Q, c, A, b, G, l = qp
    inf = partial(jnp.max, initial=0.0)
    primal = jnp.maximum(inf(jnp.abs(A @ z - b)), inf(jnp.abs(G @ z + s - l)))
    dual = inf(jnp.abs(Q @ z + c + A.T @ y + G.T @ nu))
    return primal, dual, _mean(s * nu), inf(jnp.abs(s * nu - kappa))


def _ipm(qp: QP, iterations, kappa):
    Q, c, A, b, G, l = qp
    p, dtype = G.shape[0], Q.dtype
    basis = _basis(Q, A, G)
    Z, GZ = basis.Z, basis.GZ

    # A does not change between iterations and every Newton step keeps A z = b, so the
    # iteration runs on z = z_p + Z w (z_p: the minimum-norm solution of A z = b): an
    # inequality-only QP in the n − m null-space coordinates, min ½wᵀ(ZᵀQZ)w + gᵀw s.t.
    # (GZ) w + s = l_r. Its iterates are those of the full null-space Newton step (same
    # algebra, on 12 instead of 58 variables for the controller's QPs).
    zp = basis.Y @ solve_triangular(basis.R, b, trans="T")
    g = Z.T @ (Q @ zp + c)
    lr = l - G @ zp

    def newton(L, s, nu, r_d, r_i, r_c):
        # (ZᵀQZ + GZᵀ W GZ) dw = −r_d − GZᵀ W (r_i − r_c/nu),  W = diag(nu/s)
        t = (nu * r_i - r_c) / s
        dw = cho_solve((L, True), -r_d - GZ.T @ t)
        ds = -r_i - GZ @ dw
        return dw, ds, -(nu * ds + r_c) / s

    def chol(w):
        return jnp.linalg.cholesky(basis.ZQZ + (GZ.T * w) @ GZ)

    # Start (as CVXOPT does) from the minimiser of ½zᵀQz + cᵀz + ½|Gz - l|² on
    # Az = b, whose s̃ = l - Gz0 and ñu = -s̃ are then made positive by
    # Mehrotra's shifts (Nocedal & Wright §14.2); unlike fixed s = nu = 1 this
    # is covariant with the problem's scale (forces in N, ...).
    w0 = cho_solve((chol(jnp.ones(p, dtype)), True), GZ.T @ lr - g)
    r0 = lr - GZ @ w0
    s0 = r0 + jnp.maximum(-1.5 * jnp.min(r0, initial=0.0), 0.0)
    nu0 = -r0 + jnp.maximum(1.5 * jnp.max(r0, initial=0.0), 0.0)
    gap0 = s0 @ nu0
    ok = gap0 > jnp.finfo(dtype).tiny  # false only if r0 == 0
    s0, nu0 = (
        jnp.where(ok, s0 + 0.5 * gap0 / jnp.where(ok, jnp.sum(nu0), 1.0), 1.0),
        jnp.where(ok, nu0 + 0.5 * gap0 / jnp.where(ok, jnp.sum(s0), 1.0), 1.0),
    )

    def body(state):
        k, _, w, nu, s = state
        r_d = basis.ZQZ @ w + g + GZ.T @ nu
        r_i = GZ @ w + s - lr
        L = chol(nu / s)
        sn = s * nu
        mu = _mean(sn)

        # Predictor: Newton step toward s∘nu = kappa (not 0), so the relaxed
        # central point is a fixed point of the whole iteration.
        _, ds_a, dnu_a = newton(L, s, nu, r_d, r_i, sn - kappa)
        a_aff = jnp.minimum(1.0, jnp.minimum(_max_step(s, ds_a), _max_step(nu, dnu_a)))
        mu_aff = _mean((s + a_aff * ds_a) * (nu + a_aff * dnu_a))
        excess = mu - kappa
        ratio = jnp.where(excess > 0, (mu_aff - kappa) / jnp.where(excess > 0, excess, 1.0), 0.0)
        sigma = jnp.clip(ratio, 0.0, 1.0) ** 3
        target = kappa + sigma * jnp.maximum(excess, 0.0)

        # Corrector: centring plus Mehrotra's second-order term, same factor.
        dw, ds, dnu = newton(L, s, nu, r_d, r_i, sn + ds_a * dnu_a - target)
        alpha = jnp.minimum(1.0, _STEP_TO_BOUNDARY * jnp.minimum(_max_step(s, ds), _max_step(nu, dnu)))
        new = (w + alpha * dw, nu + alpha * dnu, s + alpha * ds)

        # A breakdown (e.g. an infeasible problem driving W to overflow) keeps
        # the last finite iterate, whose residuals then report the failure.
        ok = jnp.all(jnp.array([jnp.all(jnp.isfinite(v)) for v in new]))
        # Converged: a full step that moved nothing by more than STEP_TOL (relative). Newton
        # converges quadratically here, so the iterate is then exact to round-off and the
        # remaining fixed iterations would not change it.
        step = jnp.max(jnp.array([jnp.max(jnp.abs(alpha * d), initial=0.0) / (1.0 + jnp.max(jnp.abs(v), initial=0.0))
                                  for d, v in ((dw, w), (dnu, nu), (ds, s))]))
        done = (~ok) | ((alpha == 1.0) & (step <= _STEP_TOL))
        return (k + 1, done, *(jnp.where(ok, v, v0) for v, v0 in zip(new, (w, nu, s))))

    state = (jnp.zeros((), jnp.int32), jnp.zeros((), bool), w0, nu0, s0)
    k, _, w, nu, s = jax.lax.while_loop(lambda st: (st[0] < iterations) & ~st[1], body, state)
    z = zp + Z @ w
    y = solve_triangular(basis.R, basis.Y.T @ -(Q @ z + c + G.T @ nu))  # Aᵀy = −(Qz + c + Gᵀnu)
    sol = QPSolution(z, y, nu, s, *_residuals(qp, z, y, nu, s, kappa), k.astype(dtype))
    return sol, basis


@partial(jax.custom_jvp, nondiff_argnums=(1, 2))
def _solve(qp: QP, iterations, kappa):
    return _ipm(qp, iterations, kappa)[0]


@_solve.defjvp
def _solve_jvp(iterations, kappa, primals, tangents):
    (qp,), ((dQ, dc, dA, db, dG, dl),) = primals, tangents
    Q, c, A, b, G, l = qp
    sol, basis = checkpoint_name(_ipm(qp, iterations, kappa), SOLUTION_NAME)
    z, y, nu, s = sol.z, sol.y, sol.nu, sol.s

    # Implicit function theorem: the linearised relaxed KKT system has the same
    # matrix as a Newton step at the solution (with nu∘ds + s∘dnu = 0).
    f = _factor(basis, nu / s)
    r_d = dQ @ z + dc + dA.T @ y + dG.T @ nu
    r_p = dA @ z - db
    r_i = dG @ z - dl
    dz, dy, ds, dnu = _newton(Q, G, f, s, nu, (r_d, r_p, r_i))
    # Eliminating s and nu leaves a system far worse conditioned than the full
    # KKT matrix (W spans ~kappa/s² to nu²/kappa), costing ~1e-10 relative
    # accuracy at kappa = 1e-6; one step of iterative refinement on the full
    # system recovers ~1e-15 and is still linear in the tangents.
    e_d = r_d + Q @ dz + A.T @ dy + G.T @ dnu
    e_p = r_p + A @ dz
    e_i = r_i + G @ dz + ds
    e_c = nu * ds + s * dnu
    corr = _newton(Q, G, f, s, nu, (e_d, e_p, e_i, e_c))
    dz, dy, ds, dnu = (v + dv for v, dv in zip((dz, dy, ds, dnu), corr))
    zero = jnp.zeros_like(sol.primal_residual)  # diagnostics carry no derivative
    return sol, QPSolution(dz, dy, dnu, ds, zero, zero, zero, zero, zero)


@partial(jax.jit, static_argnames=("iterations", "kappa"))
def solve_qp(qp: QP, *, iterations: int = 20, kappa: float = 1e-6) -> QPSolution:
    """Solve min ½zᵀQz + cᵀz s.t. Az = b, Gz ≤ l to the relaxed point s∘nu = kappa.

    Shapes: Q (n, n), c (n,), A (m, n), b (m,), G (p, n), l (p,); m or p may be 0.
    `iterations` is a static cap on the iteration count (the controller's QPs
    stop early after 9.7 iterations on average, at most 15, measured over the
    Dog V3 tasks; the count is returned in `iterations`); `kappa` is a static (hashable) barrier floor.
    The bias against the exact optimum is O(kappa / nu) for clearly active
    bounds, O(sqrt(kappa)) for degenerate ones (active with nu = 0).

    Differentiable (forward and reverse) w.r.t. all array arguments.  Check the
    residual fields (or call `check_solution`) before trusting the result; the
    derivatives of a failed (e.g. infeasible) solve are meaningless and may be
    non-finite.
    """
    dtype = jnp.result_type(float, *qp)
    Q, c, A, b, G, l = (jnp.asarray(x, dtype) for x in qp)
    # Only the symmetric part of Q defines the QP; the residuals and the
    # derivative w.r.t. Q must see the same matrix as the factorisation.
    Q = 0.5 * (Q + Q.T)
    return _solve(QP(Q, c, A, b, G, l), int(iterations), float(kappa))


def converged(primal, dual, primal_tol: float = PRIMAL_TOL, dual_tol: float = DUAL_TOL):
    """Elementwise (host side): finite residuals within the convergence thresholds."""
    primal, dual = np.asarray(primal), np.asarray(dual)
    return np.isfinite(primal) & np.isfinite(dual) & (primal <= primal_tol) & (dual <= dual_tol)


def check_solution(sol: QPSolution, tol: float = PRIMAL_TOL, dual_tol: float | None = None) -> None:
    """Host-side check; raises QPError naming the failing quantity (`dual_tol` defaults to `tol`).

    Works for a batch (vmapped) solution as well: the worst entry is reported.
    """
    dual_tol = tol if dual_tol is None else dual_tol
    for name in ("z", "y", "nu", "s"):
        v = np.asarray(getattr(sol, name))
        if not np.all(np.isfinite(v)):
            raise QPError(f"QP solution not finite: {name} contains NaN/inf")
    if not np.all(converged(sol.primal_residual, sol.dual_residual, tol, dual_tol)):
        for label, name, t in (("primal residual", "primal_residual", tol), ("dual residual", "dual_residual", dual_tol)):
            v = np.asarray(getattr(sol, name))
            if not np.all(np.isfinite(v)):
                raise QPError(f"QP not converged: {label} is not finite")
            if np.max(v) > t:
                raise QPError(f"QP not converged: {label} {float(np.max(v)):.1e} > {t:.0e}")
    worst = float(np.max(np.asarray(sol.complementarity), initial=0.0))
    if not np.isfinite(worst):
        raise QPError("QP not converged: complementarity residual |s*nu - kappa| is not finite")
    if worst > tol:
        raise QPError(f"QP not converged: complementarity residual |s*nu - kappa| {worst:.1e} > {tol:.0e}")
    if np.any(np.asarray(sol.s) < 0) or np.any(np.asarray(sol.nu) < 0):
        raise QPError("QP solution invalid: negative slack or multiplier")
