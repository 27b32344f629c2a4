import os

# The suite compiles each of its ~60 rollout programs once (a fresh machine's cache is empty), and XLA's
# CPU backend at optimization level 0 compiles them in ~40 % less time (measured on Dog V2's rollout);
# what runs differs by rounding alone, which every test allows for. The command line, the benchmarks and
# the committed results use XLA's default. (Set here so that the CLI's subprocesses and workers get it.)
os.environ.setdefault("XLA_FLAGS", "--xla_backend_optimization_level=0")

import jax  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import legopt  # noqa: E402, F401  (configures JAX before any test module creates an array: float64, compile cache)

# Persist the small compilations too (under legopt's 1 s floor each test module that follows a clear
# below would compile its small programs again: the QP, the stance, the frames, ~0.1–1 s each).
jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.1)

# Loaded XLA:CPU executables hold memory mappings: the whole suite in one process reached 61 887 of
# the kernel's default 65 530 (vm.max_map_count), where XLA aborts loading the next one (measured).
MAX_MAPS = 30_000


def _maps() -> int:
    try:
        with open(f"/proc/{os.getpid()}/maps", "rb") as f:
            return sum(1 for _ in f)
    except OSError:  # not Linux: no count to read, so clear after every module
        return MAX_MAPS + 1


@pytest.fixture
def rng():
    return np.random.default_rng(1234)


@pytest.fixture(autouse=True)
def _release_compiled_functions():
    """Drop the compiled functions after a test if this process holds many mappings (what follows loads
    what it needs from the persistent cache in ~0.1 s each, but traces it again, which takes seconds
    for a rollout: so only when needed). After each test, not each module: a module of many large
    programs (test_scenarios_sim's batches of scenarios) crossed the kernel's limit within itself, and
    XLA aborted the worker (measured in a fresh clone's `make test`)."""
    yield
    if _maps() > MAX_MAPS:
        jax.clear_caches()


# The test files that take longest on a cold compile cache (measured), first, for pytest-xdist
# (`make test`: --dist loadfile --no-loadscope-reorder): it hands out files in this order, two to each
# process at the start (the 1st and 3rd to one, the 2nd and 4th to the other: so the 3rd is shorter
# than the 4th), then one to whichever is nearly done; the short files come last and fill the gaps.
LONGEST_FIRST = ("test_zoo", "test_imported", "test_gradients", "test_batch", "test_split", "test_control_params",
                 "test_report", "test_sweep", "test_validate", "test_terrain", "test_controller", "test_cli_contract",
                 "test_scenarios_sim", "test_mpc", "test_gaits", "test_run_file", "test_guard", "test_design_derivatives",
                 "test_optimize", "test_stairs", "test_rough", "test_scenarios", "test_dynamics_mujoco")


def pytest_collection_modifyitems(items):
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.stem, len(rank)))  # (stable: a file's tests keep their order)
