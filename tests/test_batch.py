"""Batched evaluation (`Objective.many`): B designs on one flat (design, task) vmap axis give each
design's own value and reverse gradient, to round-off, and a design the model refuses does not
stop the others."""

from __future__ import annotations

import numpy as np

from legopt.designs import get_robot
from legopt.optimize.objective import ObjectiveSpec, spec_objective


def test_many_equals_one_by_one():
    robot = get_robot("dog-v2-femur")
    spec = ObjectiveSpec(metric="pzr", steps=80, tasks=("stand", "nominal-trot"))
    obj = spec_objective(robot, spec, robot.defaults())
    X = np.array([[0.28], [0.05], [0.20], [0.15]])  # the second: femur + shank cannot reach the stance depth
    values = obj.many(X)
    both = obj.many(X, grad=True)
    assert "cannot reach the stance depth" in values[1]["error"] and "error" in both[1]
    for i in (0, 2, 3):
        L, aux, g = obj.value_and_grad(X[i])
        # a batch and one design are different compilations, which round otherwise
        assert abs(values[i]["L"] - L) <= 1e-10 * abs(L) and abs(both[i]["L"] - L) <= 1e-10 * abs(L)
        assert np.allclose(both[i]["grad"], g, rtol=1e-9, atol=0)
        assert all(abs(values[i]["aux"][k] - aux[k]) <= 1e-12 * max(abs(aux[k]), 1.0) for k in ("smav", "pq", "pzr"))
