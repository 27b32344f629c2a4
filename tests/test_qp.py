import warnings

import jax
import jax.numpy as jnp
import numpy as np
import pytest
import qpsolvers

from helpers import central_difference
from legopt.control.qp import QP, QPError, QPSolution, check_solution, solve_qp

ROBOT = (58, 46, 44)  # n, m, p of the whole-body controller's QP


def random_qp(seed, n, m, p, n_active, cond=1e2, scale=1.0):
    """Strictly convex feasible QP with a known, strictly complementary solution.

    z*, y*, nu* are drawn first (nu* > 0 on `n_active` rows, s* > 0 on the
    others), then c, b, l are chosen so that they satisfy the KKT conditions.
    """
    rng = np.random.default_rng(seed)
    U, _ = np.linalg.qr(rng.standard_normal((n, n)))
    Q = (U * np.logspace(0, np.log10(cond), n)) @ U.T
    A = rng.standard_normal((m, n))
    G = rng.standard_normal((p, n))
    z = scale * rng.standard_normal(n)
    y = scale * rng.standard_normal(m)
    nu = np.zeros(p)
    s = np.zeros(p)
    nu[:n_active] = scale * rng.uniform(0.5, 2.0, n_active)
    s[n_active:] = scale * rng.uniform(0.5, 2.0, p - n_active)
    c = -(Q @ z + A.T @ y + G.T @ nu)
    qp = dict(Q=Q, c=c, A=A, b=A @ z, G=G, l=G @ z + s)
    return qp, dict(z=z, y=y, nu=nu, s=s)


def clarabel(qp):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # dense -> sparse conversion notice
        return qpsolvers.solve_qp(
            qp["Q"], qp["c"], qp["G"], qp["l"], qp["A"], qp["b"], solver="clarabel",
            tol_gap_abs=1e-10, tol_gap_rel=1e-10, tol_feas=1e-10,  # reachable on any rounding path (1e-12 is not)
        )  # fmt: skip


def solve(qp, **kw):
    return solve_qp(QP(qp["Q"], qp["c"], qp["A"], qp["b"], qp["G"], qp["l"]), **kw)


# kappa = 1e-10 moves the solution by O(kappa / nu*) ~ 1e-10, far below the
# 1e-6 comparison tolerance; with the default kappa = 1e-6 the bias is ~1e-5
# (checked separately below).
@pytest.mark.parametrize(
    "n, m, p, n_active",
    [(6, 0, 4, 2), (12, 4, 0, 0), (30, 12, 24, 6), (*ROBOT, 8)],
)
def test_matches_clarabel(n, m, p, n_active):
    qp, exact = random_qp(n + m + p, n, m, p, n_active)
    sol = solve(qp, iterations=25, kappa=1e-10)
    check_solution(sol, tol=1e-9)
    z_ref = clarabel(qp)
    assert z_ref is not None
    assert np.max(np.abs(sol.z - z_ref)) <= 1e-6
    assert np.max(np.abs(sol.z - exact["z"])) <= 1e-8  # tighter than clarabel itself
    if n_active:
        assert np.sum(qp["G"] @ z_ref - qp["l"] > -1e-6) >= n_active  # several bounds active


def test_default_kappa_bias_and_centrality():
    qp, exact = random_qp(1, *ROBOT, 8)
    sol = solve(qp)  # kappa = 1e-6, 20 iterations
    check_solution(sol)
    np.testing.assert_allclose(sol.s * sol.nu, 1e-6, rtol=1e-8)
    assert float(sol.gap) == pytest.approx(1e-6, rel=1e-8)
    assert 1e-8 < np.max(np.abs(sol.z - exact["z"])) < 1e-4  # relaxed, not exact


@pytest.mark.parametrize("scale", [1e-2, 1e3])
def test_badly_scaled_converges_in_default_iterations(scale):
    # z, y, nu, s all scaled: the start point must follow the problem's units.
    qp, exact = random_qp(5, *ROBOT, 8, scale=scale)
    sol = solve(qp)
    check_solution(sol, tol=1e-9 * max(scale, 1.0))
    if scale > 1:  # the kappa bias is negligible here
        assert np.max(np.abs(sol.z - exact["z"])) <= 1e-9 * scale


def test_active_bounds_multipliers():
    qp, exact = random_qp(2, *ROBOT, 10)
    kappa = 1e-10
    sol = solve(qp, iterations=25, kappa=kappa)
    check_solution(sol, tol=1e-9)
    nu, s = np.asarray(sol.nu), np.asarray(sol.s)
    assert np.all(nu > 0) and np.all(s > 0)
    np.testing.assert_allclose(s * nu, kappa, rtol=1e-6)  # complementary
    np.testing.assert_allclose(s, qp["l"] - qp["G"] @ np.asarray(sol.z), atol=1e-12)
    active = exact["nu"] > 0
    np.testing.assert_allclose(nu[active], exact["nu"][active], rtol=1e-7)
    assert np.all(nu[~active] < 1e-9) and np.all(s[active] < 1e-9)
    np.testing.assert_allclose(sol.y, exact["y"], atol=1e-7)


# --- derivatives ----------------------------------------------------------

KAPPA = 1e-6
ITS = 20  # the default; converged to rounding level, so finite differences are clean


def _parametrised(qp, theta):
    """A QP whose Q, A, c, b, G, l all depend on the scalar theta."""
    n = qp["Q"].shape[0]
    rng = np.random.default_rng(7)
    dQ = rng.standard_normal((n, n)) / n
    dA = rng.standard_normal(qp["A"].shape) / n
    dG = rng.standard_normal(qp["G"].shape) / n
    return dict(
        Q=qp["Q"] + theta * (dQ @ dQ.T) + theta**2 * np.eye(n),
        A=qp["A"] + theta * dA,
        G=qp["G"] + jnp.sin(theta) * dG,
        c=qp["c"],
        b=qp["b"],
        l=qp["l"],
    )


def _rel_err(J, J_fd):
    return float(np.max(np.abs(J - J_fd)) / np.max(np.abs(J_fd)))


def test_jacfwd_matches_finite_differences():
    qp, _ = random_qp(3, *ROBOT, 8)
    n, m, p = ROBOT
    h = 1e-6

    def z_of_cbl(v):  # c, b and l stacked, so one jacfwd covers all three
        q = dict(qp, c=v[:n], b=v[n : n + m], l=v[n + m :])
        return solve(q, iterations=ITS, kappa=KAPPA).z

    v = jnp.concatenate([qp["c"], qp["b"], qp["l"]])
    J = jax.jacfwd(z_of_cbl)(v)
    J_fd = central_difference(lambda x: z_of_cbl(jnp.asarray(x)), v, h)
    for name, cols in (("c", slice(0, n)), ("b", slice(n, n + m)), ("l", slice(n + m, None))):
        assert _rel_err(J[:, cols], J_fd[:, cols]) <= 1e-6, name

    def sol_of_theta(theta):
        return solve(_parametrised(qp, theta), iterations=ITS, kappa=KAPPA)

    theta = 0.3
    tangent = jax.jacfwd(sol_of_theta)(theta)
    plus, minus = sol_of_theta(theta + h), sol_of_theta(theta - h)
    for field in ("z", "y", "nu", "s"):  # all tangents are consistent
        fd = (getattr(plus, field) - getattr(minus, field)) / (2 * h)
        assert _rel_err(getattr(tangent, field), fd) <= 1e-6, field


def test_grad_matches_jacfwd():
    qp, _ = random_qp(4, *ROBOT, 8)
    n, m, p = ROBOT
    P = np.random.default_rng(5).standard_normal((10, n + m + p))

    def loss(theta):  # 10 design parameters entering every QP datum
        d = theta @ P
        q = _parametrised(qp, theta[0])
        q = dict(q, c=q["c"] + d[:n], b=q["b"] + d[n : n + m], l=q["l"] + d[n + m :])
        sol = solve(q, iterations=ITS, kappa=KAPPA)
        return jnp.sum(sol.z**2) + jnp.sum(jnp.sin(sol.z)) + jnp.sum(sol.nu * sol.s)

    theta = jnp.linspace(0.1, 0.2, 10)
    g_rev = jax.grad(loss)(theta)
    g_fwd = jax.jacfwd(loss)(theta)
    assert np.max(np.abs(g_rev - g_fwd)) <= 1e-10 * np.max(np.abs(g_fwd))


# --- transformations --------------------------------------------------------


def test_vmap_matches_loop():
    qps = [random_qp(10 + i, 20, 6, 14, 4)[0] for i in range(4)]
    batch = {k: jnp.stack([q[k] for q in qps]) for k in qps[0]}
    sols = jax.vmap(lambda q: solve(q))(batch)
    check_solution(sols)
    for i, q in enumerate(qps):
        one = solve(q)
        for field in QPSolution._fields:
            np.testing.assert_allclose(getattr(sols, field)[i], getattr(one, field), rtol=1e-9, atol=1e-12)


def test_inside_scan_jit_and_derivatives():
    """A toy 'rollout': each step's QP depends on the previous solution."""
    qp, _ = random_qp(6, 10, 3, 8, 3)

    def rollout(theta):
        def step(x, _):
            sol = solve(dict(qp, c=qp["c"] + theta * x, l=qp["l"] + 0.1 * jnp.tanh(x[:8])))
            return sol.z, sol.primal_residual

        x, res = jax.lax.scan(step, jnp.zeros(10), None, length=5)
        return jnp.sum(x**2), res

    run = jax.jit(rollout)
    value, res = run(0.2)
    assert np.all(np.asarray(res) < 1e-9)
    g_rev = jax.jit(jax.grad(lambda t: rollout(t)[0]))(0.2)
    g_fwd = jax.jit(jax.jacfwd(lambda t: rollout(t)[0]))(0.2)
    h = 1e-6
    g_fd = (run(0.2 + h)[0] - run(0.2 - h)[0]) / (2 * h)
    assert abs(g_rev - g_fwd) <= 1e-10 * abs(g_fwd)
    assert abs(g_fwd - g_fd) <= 1e-6 * abs(g_fwd)


# --- failure reporting -------------------------------------------------------


def test_infeasible_is_reported():
    # z0 <= -1 and z0 >= 1, with one equality to keep m > 0
    sol = solve_qp(QP(
        jnp.eye(2), jnp.zeros(2), jnp.array([[0.0, 1.0]]), jnp.array([0.5]),
        jnp.array([[1.0, 0.0], [-1.0, 0.0]]), jnp.array([-1.0, -1.0]),
    ))  # fmt: skip
    for v in sol:
        assert np.all(np.isfinite(v))
    with pytest.raises(QPError, match="primal residual"):
        check_solution(sol)


def test_not_converged_and_nan_are_reported():
    qp, _ = random_qp(8, *ROBOT, 8)
    with pytest.raises(QPError, match="not converged"):
        check_solution(solve(qp, iterations=2))
    with pytest.raises(QPError, match="not finite"):
        check_solution(solve(dict(qp, c=np.full(ROBOT[0], np.nan))))
