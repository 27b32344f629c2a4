"""jax.jacfwd w.r.t. the design p of M, h, foot Jacobians and x0 equals central differences."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from helpers import central_difference, random_state
from legopt.designs import get_robot
from legopt.model import dynamics as dyn
from legopt.sim.initial_state import initial_state, solve_initial_state

EPS = 1e-6
REL = 1e-6


def rel_err(ad, fd):
    return np.abs(ad - fd).max() / max(np.abs(fd).max(), 1e-8)


@pytest.mark.parametrize("name,preset", [("dog-v2", None), ("dog-v2-femur", None), ("dog-v3", "V3-SMAV"), ("dog-v3", "V3-PQ+")])
def test_dynamics_design_jacobian(name, preset, rng):
    robot = get_robot(name)
    topo = robot.topology
    p = robot.vector(robot.presets[preset]) if preset else robot.defaults()
    q, u = (jnp.asarray(a) for a in random_state(topo, rng))

    @jax.jit
    def quantities(p):
        D = dyn.dynamics(topo, robot.build(p), q, u)
        return D.M, D.h, D.J_feet, D.Jdu_feet

    ad = jax.jacfwd(quantities)(jnp.asarray(p))
    for k, label in enumerate(("M", "h", "J", "J̇u")):
        fd = central_difference(lambda x: quantities(jnp.asarray(x))[k], p, EPS)
        assert rel_err(np.asarray(ad[k]), fd) <= REL, f"{name} d{label}/dp"


@pytest.mark.parametrize("name,preset", [("dog-v2-femur", None), ("dog-v3", "V3-SMAV"), ("dog-v3", "V3-PZR+")])
def test_initial_state_sensitivity(name, preset):
    """s0 = dx0/dp by the implicit function theorem (eq. 9), forward and reverse, against FD."""
    robot = get_robot(name)
    p = robot.vector(robot.presets[preset]) if preset else robot.defaults()
    guess = jnp.asarray(robot.initial_guess(p))
    x0 = jax.jit(lambda p: initial_state(robot, p, guess)[0])
    s0 = np.asarray(jax.jacfwd(x0)(jnp.asarray(p)))
    fd = central_difference(lambda x: x0(jnp.asarray(x)), p, EPS)
    assert rel_err(s0, fd) <= REL
    assert np.abs(np.asarray(jax.jacrev(x0)(jnp.asarray(p))) - s0).max() <= 1e-10
    assert np.abs(s0).max() > 1e-3  # the stance pose really moves with the design
    # the solution it differentiates is the checked one
    assert np.abs(np.asarray(x0(jnp.asarray(p))) - solve_initial_state(robot, p).q0).max() < 1e-12
