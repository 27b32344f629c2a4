import numpy as np
import pytest

import legopt  # noqa: F401  (configures JAX before any test module creates an array: float64, compile cache)


@pytest.fixture
def rng():
    return np.random.default_rng(1234)


@pytest.fixture(autouse=True, scope="module")
def _release_compiled_functions():
    """Drop the compiled functions a test module made when it ends (the next module loads what it
    needs from the persistent cache in ~0.1 s each). Every loaded XLA:CPU executable holds memory
    mappings, and the whole suite in one process reached 61 887 of the kernel's default 65 530
    (vm.max_map_count), where XLA aborts loading the next one (measured)."""
    yield
    import jax

    jax.clear_caches()
