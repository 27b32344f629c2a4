"""Exact design gradients through the closed-loop rollout (issue: direct sensitivity and adjoint).

CI uses a reduced horizon (100 steps, trotting from 0.1 s so that swing phases and loaded
closed chains are inside it) over all four tasks; every metric is checked at once through
the Jacobian of the loss vector (L_smav, L_pq, L_pzr). The full horizon is the slow tier.

FD conditioning: a component is judged well conditioned when central differences with
steps h and 2h agree to 1e-5 relative to the gradient's scale; those components must match
AD to 1e-4 relative, plus FD's own uncertainty there, |FD(h) − FD(2h)| relative: a component
a twentieth of the scale may carry FD noise of the tolerance's size (measured over 4 × 508
steps: PQ's ∂/∂ξ at paper:V3-PZR, 106.4768 by AD, 106.4762 / 106.4657 / 106.4710 / 106.4730 by
FD at h = 5e-9, 1e-8, 2e-8, 4e-8, scattered about AD, none converging elsewhere).

Dog V3 is checked at the paper's optimized designs: the Table II initial designs drive the
lower pantograph within ~1° of flat while trotting (passive-joint κ ≈ 2000), where the loss
is so stiff that FD itself is meaningless (NaN for 1e-5 perturbations of b1…b4).
"""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from helpers import central_difference
from legopt.control import planner as pl
from legopt.designs import get_robot
from legopt import metrics as mt
from legopt.optimize.objective import FD_STEP, ObjectiveSpec, design_losses, spec_objective

SHORT = ObjectiveSpec(steps=100, gait=pl.GaitConfig(settle_time=0.1, ramp_time=0.4))


def setup(name, preset, spec=SHORT):
    robot = get_robot(name)
    p = robot.vector(robot.presets[preset]) if preset else robot.defaults()
    guess = jnp.asarray(robot.initial_guess(p))
    pb, barrier = spec.problem(robot), spec.condition_barrier
    paper = jnp.array([list(mt.METRICS).index(k) for k in mt.PAPER])  # (a stand's cost of transport is undefined)
    f = lambda x: design_losses(pb, barrier, x, guess)[0][paper]  # noqa: E731
    return robot, p, f


def central(f, p, step):
    return central_difference(lambda x: f(jnp.asarray(x)), p, step)


def check_against_fd(J_ad, f, p, step=FD_STEP):
    fd1, fd2 = central(f, p, step), central(f, p, 2 * step)
    scale = np.abs(fd1).max(axis=1, keepdims=True)
    well = np.abs(fd1 - fd2) <= 1e-5 * scale
    assert well.mean() >= 0.8, f"FD badly conditioned for most components: {np.abs(fd1 - fd2) / scale}"
    denom = np.maximum(np.abs(fd1), 1e-3 * scale)
    rel = np.abs(J_ad - fd1) / denom
    over = (rel - np.abs(fd1 - fd2) / denom)[well]
    assert over.max() <= 1e-4, f"AD vs FD relative error {rel.max(axis=0)} (FD's own {(np.abs(fd1 - fd2) / denom).max(axis=0)})"
    return rel, well


# The femur's Jacobian is the slow tier: in CI its forward mode meets FD in
# test_initial_state_sensitivity_matters, and its three modes agree in test_objective_modes_and_fixed_parameters.
@pytest.mark.parametrize("name,preset", [pytest.param("dog-v2-femur", None, marks=pytest.mark.slow),
                                         ("dog-v3", "paper:V3-SMAV")])
def test_forward_equals_reverse_equals_fd(name, preset):
    robot, p, f = setup(name, preset)
    fj = jax.jit(f)
    J_fwd = np.asarray(jax.jit(jax.jacfwd(f))(jnp.asarray(p)))
    J_rev = np.asarray(jax.jit(jax.jacrev(f))(jnp.asarray(p)))
    assert J_fwd.shape == (3, len(p))
    assert np.abs(J_fwd - J_rev).max() <= 1e-8 * np.abs(J_fwd).max()
    check_against_fd(J_fwd, fj, p)


@pytest.mark.slow  # (CI: Dog V3's gradient at paper:V3-SMAV, above)
def test_plus_set_gradient_is_exact():
    """At a "+" design (T and H coaxial, a2 = 0) the 8 free components match FD too.

    CROUCHED TROT is left out: this design's hind leg fails on it in our simulator (see docs).
    """
    spec = ObjectiveSpec(steps=100, gait=SHORT.gait, tasks=("stand", "nominal-trot", "power-trot"))
    robot, p, f = setup("dog-v3", "paper:V3-SMAV+", spec)
    free = [i for i, n in enumerate(robot.names) if n not in ("a2", "xi")]
    fj = jax.jit(f)
    J = np.asarray(jax.jit(jax.jacfwd(f))(jnp.asarray(p)))
    sub = lambda x: fj(jnp.asarray(p).at[np.array(free)].set(x))  # noqa: E731
    check_against_fd(J[:, free], sub, p[free])


def test_initial_state_sensitivity_matters():
    """Cutting s0 = dx0/dp (eq. 9) makes the gradient wrong; with it, it matches FD."""
    robot = get_robot("dog-v2-femur")
    p = robot.defaults()
    guess = jnp.asarray(robot.initial_guess(p))
    pb, barrier = SHORT.problem(robot), SHORT.condition_barrier
    f_s0 = lambda x: design_losses(pb, barrier, x, guess)[0][0]  # noqa: E731  (SMAV)
    f_cut = lambda x: design_losses(pb, barrier, x, guess, s0=False)[0][0]  # noqa: E731
    fd = central(jax.jit(f_s0), p, FD_STEP)
    g_s0 = np.asarray(jax.jit(jax.jacfwd(f_s0))(jnp.asarray(p)))
    g_cut = np.asarray(jax.jit(jax.jacfwd(f_cut))(jnp.asarray(p)))
    assert np.abs(g_s0 - fd).max() <= 1e-4 * np.abs(fd).max()
    assert np.abs(g_cut - fd).max() >= 1e-2 * np.abs(fd).max()


def test_objective_modes_and_fixed_parameters():
    robot = get_robot("dog-v2-femur")
    spec = ObjectiveSpec(metric="pzr", steps=80, tasks=("stand", "nominal-trot"))  # test_batch's: compiled once
    obj = spec_objective(robot, spec, robot.defaults())
    v_r, aux, g_r = obj.value_and_grad(robot.defaults(), "reverse")
    v_f, _, g_f = obj.value_and_grad(robot.defaults(), "forward")
    v_d, _, g_d = obj.value_and_grad(robot.defaults(), "fd")
    assert v_r == pytest.approx(v_f, rel=1e-10) == pytest.approx(v_d, rel=1e-10)  # other compilations (vmap widths, modes) round otherwise
    assert aux["pzr"] == pytest.approx(v_r)  # no loops → no barrier
    assert np.allclose(g_r, g_f, rtol=1e-8) and np.allclose(g_r, g_d, rtol=1e-4)
    with pytest.raises(ValueError, match="valid: forward, reverse, fd"):
        obj.value_and_grad(robot.defaults(), "adjoint")


# Over 508 steps the loss is rugged on a 1e-6…1e-5 scale in a1, a2, a3, a5 (docs/performance.md:
# the sensitivity explodes at POWER TROT's lift-offs), so FD at FD_STEP = 1e-5 measures a secant
# across the ripples, not the derivative. Below that scale the loss is smooth: measured at
# paper:V3-SMAV, central FD with h = 1e-8 and 2e-8 agree for all 30 components (h vs 2h within
# 1e-5) and match AD to ≤ 7.8e-6 relative (h = 1e-7: 60 % well conditioned; 1e-6: up to 5e-2 off).
# Round-off at 1e-8 is ε·L/h ≈ 1e-5 against gradients of 1e4–1e5.
# (That was with the foot control of e5940e6. With today's, paper:V3-SMAV's upper five-bar nears a
# dead point at the end of a POWER TROT stance (loops open 5e-5 m, a stance foot 0.22 mm: the
# optimizer would refuse it), and FD there is off by up to 6.6e-4 in ξ; the check runs at paper:V3-PZR,
# which stays regular (passive κ ≤ 2.8, loops ≤ 2e-8 m, stance feet ≤ 0.05 mm; measured).)
FULL_HORIZON_FD_STEP = 1e-8
FULL_HORIZON_DESIGN = "paper:V3-PZR"


@pytest.mark.slow
def test_full_horizon_gradient():
    robot, p, f = setup("dog-v3", FULL_HORIZON_DESIGN, ObjectiveSpec())
    J = np.asarray(jax.jit(jax.jacfwd(f))(jnp.asarray(p)))
    J_rev = np.asarray(jax.jit(jax.jacrev(f))(jnp.asarray(p)))
    assert np.abs(J - J_rev).max() <= 1e-8 * np.abs(J).max()
    rel, well = check_against_fd(J, jax.jit(f), p, FULL_HORIZON_FD_STEP)
    assert well.all()


def test_cost_of_transport_gradient_is_exact():
    """Cost of transport is one registry entry and exact like the paper's metrics: its work, the
    robot's mass and the distance travelled all move with the design (Dog V2's femur, a short trot).
    A task set where no task travels is refused by name; one with a stand counts only the trots."""
    robot = get_robot("dog-v2-femur")
    p = robot.defaults()
    spec = ObjectiveSpec(metric="cost_of_transport", steps=100, tasks=("nominal-trot",), gait=SHORT.gait)
    obj = spec_objective(robot, spec, p)
    v_r, aux, g_r = obj.value_and_grad(p, "reverse")
    v_d, _, g_d = obj.value_and_grad(p, "fd")
    assert np.isfinite(v_r) and v_r > 0 and aux["cost_of_transport"] == pytest.approx(v_r)
    assert v_d == pytest.approx(v_r, rel=1e-10)
    assert np.abs(g_r).min() > 0 and np.allclose(g_r, g_d, rtol=1e-4)
    # beside a stand (which still runs and must track), the same value and gradient: the stand's undefined
    # CoT spills no NaN into either
    both = spec_objective(robot, ObjectiveSpec(metric="cost_of_transport", steps=100, tasks=("stand", "nominal-trot"),
                                               gait=SHORT.gait), p)
    v_b, _, g_b = both.value_and_grad(p, "reverse")
    assert v_b == pytest.approx(v_r, rel=1e-12) and np.allclose(g_b, g_r, rtol=1e-10, atol=0)
    with pytest.raises(ValueError, match="needs a task that travels; the tasks stand have speed 0"):
        spec_objective(robot, ObjectiveSpec(metric="cost_of_transport", steps=100, tasks=("stand",)), p)


@pytest.mark.slow
def test_objective_fixed_subset_dog_v3():
    """The '+' runs' objective (a2 = ξ fixed): the adjoint on the full vector, restricted to the
    free parameters, equals the forward mode on the free ones, and FD."""
    robot = get_robot("dog-v3")
    p = robot.vector(robot.presets["paper:V3-SMAV+"])
    spec = ObjectiveSpec(metric="pq", steps=40, tasks=("stand",))
    obj = spec_objective(robot, spec, p, ("a2", "xi"))
    x = p[[robot.names.index(n) for n in obj.free]]
    assert obj.free == ("a1", "a3", "a4", "a5", "b1", "b2", "b3", "b4")
    v_r, _, g_r = obj.value_and_grad(x, "reverse")
    v_f, _, g_f = obj.value_and_grad(x, "forward")
    v_d, _, g_d = obj.value_and_grad(x, "fd")
    assert v_r == pytest.approx(v_f, rel=1e-10)  # other compilations (vmap widths, modes) round otherwise
    assert np.allclose(g_r, g_f, rtol=1e-8, atol=1e-10 * np.abs(g_r).max())
    assert np.allclose(g_r, g_d, rtol=1e-4, atol=1e-4 * np.abs(g_r).max())
