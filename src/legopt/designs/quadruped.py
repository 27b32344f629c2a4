"""The dog body shared by Dog V2 and Dog V3 (docs/design.md, "Robots"), and leg-building blocks.

Frame: x forward, y left, z up. Body: 0.70 × 0.26 × 0.14 m box, 12 kg. Hips at
(±0.30, ±0.10, 0). Each leg starts with a hip ab/ad (HAA) hinge about x; its links then
live in the leg's sagittal plane, their main axis along −z of their own frame
(planar angle −π/2), so every leg hangs straight down at q = 0.
"""

from __future__ import annotations

from typing import NamedTuple

import jax.numpy as jnp
import numpy as np

from ..errors import InfeasibleDesignError
from ..model.tree import PITCH_AXIS, ROLL_AXIS, TINY_INERTIA, TINY_MASS, Geometry, Loop, Topology, combine

LEGS = ("FL", "FR", "HL", "HR")
BASE_MASS = 12.0
BASE_SIZE = (0.70, 0.26, 0.14)
HIP_X, HIP_Y = 0.30, 0.10
L0 = 0.56  # stretched leg length
M0 = 2.37  # leg mass below HAA
ROD_RADIUS = 0.02
FOOT_RADIUS = 0.02
NOMINAL_HEIGHT = 0.48
TORQUE_LIMIT = 60.0  # N m, every actuator
DOWN = -jnp.pi / 2  # planar angle of a link's main axis in its own frame


def hip_polar(leg: str):
    """Hip (HAA) placement on the base as (ℓ, β, y)."""
    return (HIP_X, 0.0 if leg[0] == "F" else float(np.pi), HIP_Y if leg[1] == "L" else -HIP_Y)


class LegTemplate(NamedTuple):
    """Static structure of one leg; parents name bodies of the same leg ("" = the base)."""

    bodies: tuple[tuple[str, str, str, tuple, bool], ...]  # (body, joint, parent, axis, actuated)
    sites: tuple[tuple[str, str], ...]  # (site, body)
    loops: tuple[tuple[str, str, str, tuple[str, ...]], ...]  # (loop, site_a, site_b, params)
    foot: str  # site name


class BodyGeom(NamedTuple):
    polar: tuple  # joint placement (ℓ, β, y) in the parent frame
    mass: object
    com: object  # (3,)
    inertia: object  # (3, 3) about the com


def rod(mass, length, radius=ROD_RADIUS):
    """Uniform solid cylinder along −z from the body origin: (mass, com, inertia about com)."""
    side = mass * (3 * radius**2 + length**2) / 12.0
    axial = mass * radius**2 / 2.0
    return mass, jnp.array([0.0, 0.0, -length / 2.0]), jnp.diag(jnp.array([side, side, axial]))


def point_mass(mass, pos):
    return mass, jnp.asarray(pos, dtype=float), jnp.zeros((3, 3))


def haa_body(leg: str) -> BodyGeom:
    """The hip ab/ad link: massless in docs/design.md; MuJoCo needs a negligible inertial."""
    return BodyGeom(hip_polar(leg), TINY_MASS, jnp.zeros(3), TINY_INERTIA * jnp.eye(3))


def assemble_topology(name: str, templates: dict[str, LegTemplate]) -> Topology:
    bodies, joints, parents, axes, actuated = ["base"], [], [-1], [(0.0, 0.0, 0.0)], [False]
    sites, site_bodies, feet, loops = [], [], [], []
    for leg in LEGS:
        t = templates[leg]
        for body, joint, parent, axis, act in t.bodies:
            parents.append(0 if parent == "" else bodies.index(f"{leg}_{parent}"))
            bodies.append(f"{leg}_{body}")
            joints.append(f"{leg}_{joint}")
            axes.append(tuple(float(a) for a in axis))
            actuated.append(act)
        for site, body in t.sites:
            sites.append(f"{leg}_{site}")
            site_bodies.append(bodies.index(f"{leg}_{body}"))
        feet.append(sites.index(f"{leg}_{t.foot}"))
        for lname, sa, sb, params in t.loops:
            loops.append(Loop(f"{leg}_{lname}", sites.index(f"{leg}_{sa}"), sites.index(f"{leg}_{sb}"), params))
    return Topology(
        name=name,
        body_names=tuple(bodies),
        joint_names=tuple(joints),
        parents=tuple(parents),
        axes=tuple(axes),
        actuated=tuple(actuated),
        site_names=tuple(sites),
        site_bodies=tuple(site_bodies),
        feet=tuple(feet),
        legs=LEGS,
        torque_limits=(TORQUE_LIMIT,) * sum(actuated),
        loops=tuple(loops),
        foot_radius=FOOT_RADIUS,
        base_size=BASE_SIZE,
    )


def base_body() -> BodyGeom:
    a, b, c = BASE_SIZE
    inertia = BASE_MASS / 12.0 * jnp.diag(jnp.array([b * b + c * c, a * a + c * c, a * a + b * b]))
    return BodyGeom((0.0, 0.0, 0.0), BASE_MASS, jnp.zeros(3), inertia)


def assemble_geometry(bodies: list[BodyGeom], sites: list[tuple]) -> Geometry:
    """Stack per-body and per-site geometry (in topology order) into the Geometry pytree."""
    f = lambda x: jnp.asarray(x, dtype=float)  # noqa: E731
    return Geometry(
        joint_polar=jnp.stack([jnp.stack([f(v) for v in b.polar]) for b in bodies]),
        mass=jnp.stack([f(b.mass) for b in bodies]),
        com=jnp.stack([f(b.com) for b in bodies]),
        inertia=jnp.stack([f(b.inertia) for b in bodies]),
        site_polar=jnp.stack([jnp.stack([f(v) for v in s]) for s in sites]),
    )


def two_link_template() -> LegTemplate:
    """HAA, HFE (hip), KFE (knee) — all actuated; point foot at the shank's end."""
    return LegTemplate(
        bodies=(
            ("hip", "HAA", "", ROLL_AXIS, True),
            ("thigh", "HFE", "hip", PITCH_AXIS, True),
            ("shank", "KFE", "thigh", PITCH_AXIS, True),
        ),
        sites=(("foot", "shank"),),
        loops=(),
        foot="foot",
    )


def two_link_geometry(leg: str, femur, knee_mass_fraction: float):
    """Bodies and sites of a two-link leg of length L0 and mass M0.

    A fraction of M0 sits as a point mass at the knee (its actuator); the rest is in the
    two rods in proportion to their lengths.
    """
    shank = L0 - femur
    m_rods = (1.0 - knee_mass_fraction) * M0
    thigh = rod(m_rods * femur / L0, femur)
    if knee_mass_fraction > 0:
        thigh = combine(thigh, point_mass(knee_mass_fraction * M0, jnp.array([0.0, 0.0, -1.0]) * femur))
    bodies = [
        haa_body(leg),
        BodyGeom((0.0, 0.0, 0.0), *thigh),
        BodyGeom((femur, DOWN, 0.0), *rod(m_rods * shank / L0, shank)),
    ]
    sites = [(shank, DOWN, 0.0)]
    return bodies, sites


def two_link_ik(femur: float, shank: float, depth: float, knee_back: bool = True):
    """Hip and knee angles putting the foot `depth` straight below the hip (knee behind by default)."""
    c = (femur**2 + shank**2 - depth**2) / (2 * femur * shank)
    if not -1.0 <= c <= 1.0:
        raise InfeasibleDesignError(
            f"two-link leg femur {femur:.4f} m + shank {shank:.4f} m cannot reach the stance depth {depth:.4f} m "
            f"with a bent knee (needs |femur − shank| < depth < femur + shank)", loop=None)
    knee_inner = np.arccos(c)  # interior angle at the knee
    alpha = np.arccos((femur**2 + depth**2 - shank**2) / (2 * femur * depth))  # femur off the vertical
    sign = -1.0 if knee_back else 1.0
    phi_femur = -np.pi / 2 + sign * alpha
    phi_shank = phi_femur - sign * (np.pi - knee_inner)
    return phi_femur, phi_shank
