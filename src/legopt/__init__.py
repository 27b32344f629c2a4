"""legopt — control-aware design optimization of legged robots.

Importing legopt configures JAX once for every entry point (CLI, tests, benchmarks, scripts):
float64, because derivatives are checked to 1e-9 against MuJoCo and finite differences, and a
persistent compilation cache, so that a rollout compiles once per machine
(JAX_COMPILATION_CACHE_DIR, default ~/.cache/legopt/jax).
"""

import os
from pathlib import Path

import jax

jax.config.update("jax_enable_x64", True)
jax.config.update("jax_compilation_cache_dir",
                  os.environ.get("JAX_COMPILATION_CACHE_DIR", str(Path.home() / ".cache" / "legopt" / "jax")))
jax.config.update("jax_persistent_cache_min_compile_time_secs", 1.0)

__version__ = "0.1.0"
