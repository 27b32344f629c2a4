"""Metrics on hand-built trajectories equal hand-computed values."""

import jax.numpy as jnp
import numpy as np
import pytest

from legopt import metrics as mt

# 3 steps, nv = 4 (say), actuated dofs 1 and 3
ACT = (1, 3)
U = jnp.array([[9.0, 1.0, 9.0, 2.0], [9.0, -1.0, 9.0, 3.0], [9.0, 2.0, 9.0, -1.0]])
TAU = jnp.array([[5.0, 5.0], [2.0, 1.0], [3.0, 4.0]])


def test_smav_skips_first_step_and_averages_over_n():
    # k = 1, 2: ‖τ‖² = 5, 25 → (5 + 25) / 3
    assert float(mt.smav(TAU)) == pytest.approx(30.0 / 3)


def test_power_pq_pzr():
    pi = np.asarray(mt.power(U, TAU, ACT))
    assert np.allclose(pi, [[5.0, 10.0], [-2.0, 3.0], [6.0, -4.0]])
    # PQ: k=1: (1)² − (4 + 9) = −12 ; k=2: (2)² − (36 + 16) = −48 → −60 / 3
    assert float(mt.pq(U, TAU, ACT)) == pytest.approx(-20.0)
    # PZR: k=1: 3 ; k=2: 6 → 9 / 3
    assert float(mt.pzr(U, TAU, ACT)) == pytest.approx(3.0)
    assert float(mt.loss("pq", U, TAU, ACT)) == pytest.approx(20.0)
    assert float(mt.loss("pzr", U, TAU, ACT)) == pytest.approx(3.0)


def test_cost_of_transport_and_peak():
    # positive work: (5 + 10 + 3 + 6) · h ; weight 10 kg, distance 2 m
    h = 0.01
    cot = float(mt.cost_of_transport(U, TAU, ACT, 10.0, 2.0, h, gravity=10.0))
    assert cot == pytest.approx(24 * h / (10 * 10 * 2))
    assert np.isnan(float(mt.cost_of_transport(U, TAU, ACT, 10.0, 0.0, h)))
    assert float(mt.peak_torque(TAU)) == 5.0


def test_unknown_metric():
    with pytest.raises(ValueError, match="valid: smav, pq, pzr"):
        mt.loss("energy", U, TAU, ACT)
