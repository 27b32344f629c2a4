import numpy as np
import pytest

import legopt  # noqa: F401  (configures JAX before any test module creates an array: float64, compile cache)


@pytest.fixture
def rng():
    return np.random.default_rng(1234)
