"""legopt — control-aware design optimization of legged robots.

Importing legopt configures JAX once for every entry point (CLI, tests, benchmarks, scripts):
float64, because derivatives are checked to 1e-9 against MuJoCo and finite differences, and a
persistent compilation cache, so that a rollout compiles once per machine
(JAX_COMPILATION_CACHE_DIR, default ~/.cache/legopt/jax), and one thread in XLA:CPU's pool (below).
"""

import os
import sys
from pathlib import Path

# One thread in XLA:CPU's worker pool, set before JAX makes its CPU client. With more, jaxlib 0.10's
# batched LAPACK kernels (QR, triangular solve) split a large batch over the pool and each blocks a
# pool thread while it waits for its pieces: two at once deadlocked on 2 cores (issue 28: a batch of
# 256 femur or 96 Dog V3 rollouts, `--starts 40`). With one thread jaxlib never splits
# (jaxlib/cpu/lapack_kernels.cc, GetLapackBatchChunkSize; fixed upstream after jax 0.11.0, jax#36927).
# legopt's parallelism is its processes (sweeps, TaskSplit, DesignPool), which inherit this.
os.environ.setdefault("PJRT_NPROC", "1")

# Without importing JAX (a worker process must reach its first line fast: optimize/workers.py), JAX reads
# these when it is imported; a JAX imported before legopt gets them as config updates.
_CONFIG = {"jax_enable_x64": True,
           "jax_compilation_cache_dir": os.environ.get("JAX_COMPILATION_CACHE_DIR",
                                                       str(Path.home() / ".cache" / "legopt" / "jax")),
           "jax_persistent_cache_min_compile_time_secs": 1.0}
if "jax" in sys.modules:
    for _k, _v in _CONFIG.items():
        sys.modules["jax"].config.update(_k, _v)
else:
    os.environ["JAX_ENABLE_X64"] = "1"
    os.environ["JAX_COMPILATION_CACHE_DIR"] = _CONFIG["jax_compilation_cache_dir"]
    os.environ.setdefault("JAX_PERSISTENT_CACHE_MIN_COMPILE_TIME_SECS", "1.0")

__version__ = "0.1.0"
