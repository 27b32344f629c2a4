"""legopt — control-aware design optimization of legged robots."""

import jax

# Derivatives are checked to 1e-9 against MuJoCo and finite differences: float64 throughout.
jax.config.update("jax_enable_x64", True)

__version__ = "0.1.0"
