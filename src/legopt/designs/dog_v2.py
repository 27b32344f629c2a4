"""Dog V2: four two-link legs (paper §VI-A, Fig. 4 left; docs/design.md).

One design parameter, the hind femur length p1 (the paper optimizes the hind legs);
the shank is L0 − p1 and the front legs keep 0.28 / 0.28 m. Two mass variants:

* ``dog-v2`` — the Table II comparison baseline: "massless" actuators, all of M0 in
  the rods (uniform rods, m ℓ²/12 about the centre, radius 0.02 m);
* ``dog-v2-femur`` — the femur study: 52 % of M0 a point mass at each knee (its
  actuator), 48 % in the rods in proportion to their lengths.
"""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np

from ..errors import InfeasibleDesignError
from .base import Parameter, Robot
from .quadruped import (
    FOOT_RADIUS,
    L0,
    LEGS,
    NOMINAL_HEIGHT,
    assemble_geometry,
    assemble_topology,
    base_body,
    two_link_geometry,
    two_link_ik,
    two_link_template,
)

FRONT_FEMUR = 0.28
PARAMETERS = (Parameter("p1", 0.28, 0.05, 0.51, "m", "hind femur length (shank = L0 − p1)"),)


def _make(name: str, knee_fraction: float, description: str) -> Robot:
    topo = assemble_topology(name, {leg: two_link_template() for leg in LEGS})

    def build(p):
        p = jnp.asarray(p, dtype=float)
        bodies, sites = [base_body()], []
        for leg in LEGS:
            femur = robot.named(p)["p1"] if leg[0] == "H" else jnp.asarray(FRONT_FEMUR)
            b, s = two_link_geometry(leg, femur, knee_fraction)
            bodies += b
            sites += s
        return assemble_geometry(bodies, sites)

    def initial_guess(p):
        q = []
        for leg in LEGS:
            femur = float(robot.named(p)["p1"]) if leg[0] == "H" else FRONT_FEMUR
            try:
                phi_f, phi_s = two_link_ik(femur, L0 - femur, NOMINAL_HEIGHT - FOOT_RADIUS)
            except InfeasibleDesignError as e:
                raise InfeasibleDesignError(f"{leg}: {e} (parameter p1)", params=("p1",)) from None
            q += [0.0, phi_f + np.pi / 2, phi_s - phi_f]
        return np.array(q)

    robot = Robot(name, description, topo, PARAMETERS, build, initial_guess, NOMINAL_HEIGHT,
                  presets={"initial": {"p1": 0.28}})
    return robot


DOG_V2 = _make("dog-v2", 0.0, "Dog V2, Table II baseline: two-link legs, femur = shank = 0.28 m, massless actuators")
DOG_V2_FEMUR = _make("dog-v2-femur", 0.52, "Dog V2, femur study: two-link legs, 52 % of the leg mass at the knee")
