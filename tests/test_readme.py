"""The README's claims that are code: its library example runs as written (the femur at 80 steps,
on the compilations of test_gradients' objective)."""

import re
from pathlib import Path

import numpy as np

README = Path(__file__).parent.parent / "README.md"


def test_the_library_example_runs():
    block = re.search(r"```python\n(.*?)```", README.read_text(), re.S).group(1)
    scope: dict = {}
    exec(compile(block, "README.md", "exec"), scope)
    res, L, aux, grad = scope["res"], scope["L"], scope["aux"], scope["grad"]
    assert res["status"] == "tracked" and set(res["tasks"]) == {"stand", "nominal-trot"}
    assert np.isfinite(L) and L == aux["pzr"] and grad.shape == (1,) and np.isfinite(grad).all()
    assert abs(res["weighted"]["pzr"] - L) <= 1e-10 * abs(L)  # the same figure, weighed on the host and in JAX
