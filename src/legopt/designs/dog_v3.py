"""Dog V3: two-link front legs (as Dog V2 baseline) and three-segment hind legs driven
through two planar closed chains (paper §VI-B, Fig. 4 right; docs/design.md).

Hind leg, in its sagittal plane (H = hip at the origin):

* femur a3 (H→K) carries the lever b1 at +π/2 from its direction (pivot K);
* tibia b2 (K→P) carries the knee lever a4 at π from its direction;
* foot f = L0 − a3 − b2 (P→F) carries the lever b3 at +π/2 from its direction;
* crank a1 pivots at T = H + a2·(cos ξ, sin ξ), fixed in the leg frame (actuated);
* upper coupler a5 joins the crank tip C to the knee-lever tip D — the upper five-bar
  T–C–D–K–H–T (a four-bar when a2 = 0; a parallelogram when also a1 = a4, a3 = a5);
* lower coupler b4 joins the b1 tip E to the b3 tip G — the lower four-bar K–E–G–P
  (a pantograph keeping the foot parallel to the femur when b1 = b3, b2 = b4).

Actuated: HAA, H and T; the knee K, ankle P and both coupler joints are passive. Each
loop is cut at its coupler's far end (sites `*_coupler_end` ≡ `knee_lever` /
`ankle_lever`), leaving 7 hinges − 4 closure equations = 3 degrees of freedom.
Link masses are constant (femur 0.90, shank 0.60, foot 0.40, crank 0.10, upper coupler
0.20, lower coupler 0.17 kg); as in the paper, rotational inertias are computed once at
the default design and kept, while each centre of mass stays at its link's middle.

What the paper leaves open (ξ's zero and sense, the assembly modes, the side of the lower
levers, where the masses sit) is a `Convention`; ``dog-v3:xi=backward-down,lower=crossed``
names a variant (`variant`, `parse`), and plain ``dog-v3`` is the one above. The convention
study (scripts/conventions.py, docs/results.md) measures which of them fits Table II.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from functools import cache

import jax.numpy as jnp
import numpy as np

from ..errors import DesignError, InfeasibleDesignError
from ..model.tree import PITCH_AXIS, ROLL_AXIS, Guide, combine
from .base import Parameter, Robot
from .quadruped import (
    DOWN,
    FOOT_RADIUS,
    L0,
    LEGS,
    M0,
    NOMINAL_HEIGHT,
    BodyGeom,
    LegTemplate,
    assemble_geometry,
    assemble_topology,
    base_body,
    point_mass,
    haa_body,
    rod,
    two_link_geometry,
    two_link_ik,
    two_link_template,
)

MM = 1e-3
PARAMETERS = (
    Parameter("a1", 60 * MM, 0.02, 0.30, "m", "crank T→C"),
    Parameter("a2", 0.0, 0.0, 0.15, "m", "ground link H→T (0: T and H coaxial)"),
    Parameter("a3", 200 * MM, 0.08, 0.36, "m", "femur H→K"),
    Parameter("a4", 60 * MM, 0.02, 0.30, "m", "knee lever on the tibia, at π from it"),
    Parameter("a5", 200 * MM, 0.05, 0.40, "m", "upper coupler C→D"),
    Parameter("xi", 0.0, 0.0, 2 * np.pi, "rad", "direction of the ground link H→T from the leg's x-axis"),
    Parameter("b1", 50 * MM, 0.02, 0.30, "m", "lever on the femur at K, +π/2 from it"),
    Parameter("b2", 160 * MM, 0.05, 0.36, "m", "tibia K→P"),
    Parameter("b3", 50 * MM, 0.02, 0.30, "m", "lever on the foot at P, +π/2 from it"),
    Parameter("b4", 160 * MM, 0.05, 0.40, "m", "lower coupler E→G"),
)
NAMES = tuple(p.name for p in PARAMETERS)
MIN_FOOT = 0.02  # shortest admissible foot segment f = L0 − a3 − b2
PARALLELOGRAM_TOL = 1e-5  # opposite links equal to 0.01 mm (a machining tolerance): a parallelogram

# Initial designs of Table II (mm, rad), docs/design.md.
_TABLE = {
    "V3-SMAV+": (60, 0, 200, 60, 200, 0.0, 50, 160, 50, 160),
    "V3-PQ+": (60, 0, 200, 60, 200, 0.0, 50, 160, 50, 160),
    "V3-SMAV": (80, 40, 200, 70, 200, 5.9, 60, 160, 60, 160),
    "V3-PZR": (80, 40, 200, 70, 200, 5.9, 60, 160, 60, 160),
    "V3-PQ": (70, 50, 200, 70, 200, 3.8, 60, 160, 60, 160),
    "V3-PZR+": (70, 0, 200, 70, 200, 0.0, 60, 160, 60, 160),
}
# Optimized designs the paper reports in Table II (for comparison and as well-conditioned test designs:
# their loops stay far from singular, κ(J_CKC) < 10, where the initial designs' pantographs pass near flat).
_PAPER_OPTIMA = {
    "paper:V3-SMAV+": (51, 0, 203, 66, 197, 0.0, 42, 160, 63, 160),
    "paper:V3-SMAV": (63, 43, 195, 91, 207, 5.9, 40, 162, 88, 157),
    "paper:V3-PQ+": (53, 0, 204, 64, 198, 0.0, 34, 160, 75, 163),
    "paper:V3-PQ": (53, 34, 203, 85, 198, 3.8, 41, 160, 91, 159),
    "paper:V3-PZR+": (130, 0, 126, 188, 183, 0.0, 118, 205, 264, 205),
    "paper:V3-PZR": (124, 57, 167, 116, 171, 5.9, 86, 149, 159, 169),
}
PRESETS = {
    run: {n: (v if n == "xi" else v * MM) for n, v in zip(NAMES, vals)}
    for run, vals in (_TABLE | _PAPER_OPTIMA).items()
}

MASSES = {"femur": 0.90, "tibia": 0.60, "foot": 0.40, "crank": 0.10, "upper_coupler": 0.20, "lower_coupler": 0.17}
HIP_SHARE = 0.52  # mass="hip": the femur study's actuator share of M0 (docs/design.md), split between H and T


@dataclass(frozen=True)
class Convention:
    """One reading of what the paper leaves open about the hind leg (issue 34); the defaults are
    docs/design.md's.

    * xi: where ξ = 0 points, the leg's +x (forward) or −x (backward), and which way a positive ξ
      turns the ground link H→T, toward up or down (the paper: "the angle ξ with respect to the
      x-axis", its frame not drawn);
    * upper, lower: each chain's assembly mode at the stance pose, open (the branch nearest the
      parallelogram: crank parallel to the knee lever, foot parallel to the femur) or crossed;
    * levers: b1 (on the femur, pivot K) and b3 (on the foot, pivot P) at +π/2 (front), −π/2
      (back) or π (inline: along their link, toward its proximal joint) from their link;
    * mass: links (each centre of mass at its link's middle), fixed (each where it is at the
      default design: "inertial properties kept constant" read literally) or hip (52 % of M0 in
      the H and T actuators, on the hip, the rest in the links in proportion).
    """

    xi: str = "forward-up"
    upper: str = "open"
    lower: str = "open"
    levers: str = "front"
    mass: str = "links"

    def __post_init__(self):
        for f in fields(self):
            if getattr(self, f.name) not in OPTIONS[f.name]:
                raise DesignError(f"unknown Dog V3 convention {f.name}={getattr(self, f.name)!r}; valid: "
                                  f"{', '.join(OPTIONS[f.name])}")

    @classmethod
    def parse(cls, text: str) -> "Convention":
        """'xi=backward-down,lower=crossed' (any order; omitted keys keep the default)."""
        values = {}
        for item in filter(None, text.split(",")):
            key, eq, value = item.partition("=")
            if not eq or key.strip() not in OPTIONS:
                raise DesignError(f"bad Dog V3 convention {item!r}: expected key=value with key one of "
                                  f"{', '.join(OPTIONS)}")
            values[key.strip()] = value.strip()
        return cls(**values)

    @property
    def name(self) -> str:
        """The robot's name: dog-v3, or dog-v3:key=value,… listing what differs from the default."""
        changed = [f"{f.name}={getattr(self, f.name)}" for f in fields(self) if getattr(self, f.name) != f.default]
        return "dog-v3" + (":" + ",".join(changed) if changed else "")

    def xi_angle(self, xi):
        """The ground link's planar angle (CCW in x–z from +x, as `polar_to_xyz`) for the parameter ξ."""
        zero, sense = {"forward-up": (0.0, 1), "forward-down": (0.0, -1), "backward-up": (np.pi, -1),
                       "backward-down": (np.pi, 1)}[self.xi]
        return zero + sense * xi

    @property
    def lever(self) -> float:
        """Angle of b1 from the femur and of b3 from the foot."""
        return {"front": np.pi / 2, "back": -np.pi / 2, "inline": np.pi}[self.levers]


OPTIONS = {"xi": ("forward-up", "forward-down", "backward-up", "backward-down"), "upper": ("open", "crossed"),
           "lower": ("open", "crossed"), "levers": ("front", "back", "inline"), "mass": ("links", "fixed", "hip")}
DEFAULT = Convention()

HIND_TEMPLATE = LegTemplate(
    bodies=(
        ("hip", "HAA", "", ROLL_AXIS, True),
        ("femur", "H", "hip", PITCH_AXIS, True),
        ("tibia", "K", "femur", PITCH_AXIS, False),
        ("foot", "P", "tibia", PITCH_AXIS, False),
        ("lower_coupler", "E", "femur", PITCH_AXIS, False),
        ("crank", "T", "hip", PITCH_AXIS, True),
        ("upper_coupler", "C", "crank", PITCH_AXIS, False),
    ),
    sites=(
        ("knee_lever", "tibia"),
        ("ankle_lever", "foot"),
        ("foot", "foot"),
        ("upper_coupler_end", "upper_coupler"),
        ("lower_coupler_end", "lower_coupler"),
    ),
    loops=(
        ("upper_five_bar", "upper_coupler_end", "knee_lever", ("a1", "a2", "a3", "a4", "a5", "xi")),
        ("lower_four_bar", "lower_coupler_end", "ankle_lever", ("b1", "b2", "b3", "b4")),
    ),
    foot="foot",
)


def _topology(name: str):
    return assemble_topology(name, {leg: (two_link_template() if leg[0] == "F" else HIND_TEMPLATE) for leg in LEGS})



def _lengths(p):
    """The parameters by name (NumPy or JAX), plus the foot segment f = L0 − a3 − b2."""
    g = dict(zip(NAMES, (p[i] for i in range(len(NAMES)))))
    return g | {"f": L0 - g["a3"] - g["b2"]}


_REF = _lengths(np.array([p.default for p in PARAMETERS]))
_REF_LINK = {"femur": "a3", "tibia": "b2", "foot": "f", "crank": "a1", "upper_coupler": "a5", "lower_coupler": "b4"}


def _link(body: str, length, conv: Convention):
    """Constant mass and inertia (from the default design); the com at the current link's middle,
    or at the default design's (mass="fixed")."""
    m, _, inertia = rod(MASSES[body], _REF[_REF_LINK[body]])
    share = 1.0 - HIP_SHARE if conv.mass == "hip" else 1.0
    at = _REF[_REF_LINK[body]] if conv.mass == "fixed" else length
    return share * m, jnp.array([0.0, 0.0, -0.5]) * at, share * inertia


def _hip(leg: str, g, conv: Convention) -> BodyGeom:
    body = haa_body(leg)
    if conv.mass != "hip":
        return body
    xi = conv.xi_angle(g["xi"])
    T = g["a2"] * jnp.array([jnp.cos(xi), 0.0, jnp.sin(xi)])
    parts = [(body.mass, body.com, body.inertia), point_mass(HIP_SHARE * M0 / 2, jnp.zeros(3)),
             point_mass(HIP_SHARE * M0 / 2, T)]
    return BodyGeom(body.polar, *combine(*parts))


def hind_leg_geometry(leg: str, p, conv: Convention = DEFAULT):
    g = _lengths(p)
    lever = DOWN + conv.lever  # the lower levers' direction in their link's frame
    E = jnp.array([g["b1"] * jnp.cos(lever), -g["a3"] + g["b1"] * jnp.sin(lever)])  # in the femur frame (x, z)
    bodies = [
        _hip(leg, g, conv),
        BodyGeom((0.0, 0.0, 0.0), *_link("femur", g["a3"], conv)),
        BodyGeom((g["a3"], DOWN, 0.0), *_link("tibia", g["b2"], conv)),
        BodyGeom((g["b2"], DOWN, 0.0), *_link("foot", g["f"], conv)),
        BodyGeom((jnp.hypot(E[0], E[1]), jnp.arctan2(E[1], E[0]), 0.0), *_link("lower_coupler", g["b4"], conv)),
        BodyGeom((g["a2"], conv.xi_angle(g["xi"]), 0.0), *_link("crank", g["a1"], conv)),
        BodyGeom((g["a1"], DOWN, 0.0), *_link("upper_coupler", g["a5"], conv)),
    ]
    sites = [
        (g["a4"], DOWN + jnp.pi, 0.0),  # knee lever tip D
        (g["b3"], lever, 0.0),  # ankle lever tip G
        (g["f"], DOWN, 0.0),  # foot F
        (g["a5"], DOWN, 0.0),  # upper coupler end ≡ D
        (g["b4"], DOWN, 0.0),  # lower coupler end ≡ G
    ]
    return bodies, sites


def _builder(conv: Convention):
    def build(p):
        p = jnp.asarray(p, dtype=float)
        bodies, sites = [base_body()], []
        for leg in LEGS:
            b, s = two_link_geometry(leg, jnp.asarray(0.28), 0.0) if leg[0] == "F" else hind_leg_geometry(leg, p, conv)
            bodies += b
            sites += s
        return assemble_geometry(bodies, sites)

    return build



def _e(a):
    return np.array([np.cos(a), np.sin(a)])


def _angle(v):
    return float(np.arctan2(v[1], v[0]))


def _circle_point(c1, r1, c2, r2, near, loop, params, what, mode="open"):
    """The intersection of two circles closest to `near` (mode "open"), or the other one ("crossed")."""
    d = float(np.linalg.norm(c2 - c1))
    if not abs(r1 - r2) <= d <= r1 + r2:
        raise InfeasibleDesignError(
            f"{loop} cannot close at the stance pose: {what} = {d * 1e3:.1f} mm, but the links reach "
            f"only [{abs(r1 - r2) * 1e3:.1f}, {(r1 + r2) * 1e3:.1f}] mm (parameters {', '.join(params)})",
            loop=loop,
            params=params,
        )
    a = (r1**2 - r2**2 + d**2) / (2 * d)
    h = np.sqrt(max(r1**2 - a**2, 0.0))
    mid = c1 + a * (c2 - c1) / d
    perp = np.array([-(c2 - c1)[1], (c2 - c1)[0]]) / d
    cands = sorted([mid + h * perp, mid - h * perp], key=lambda x: np.linalg.norm(x - near))
    return cands[0] if mode == "open" else cands[1]


def _foot_under_hip(miss, x):
    """Hip and knee angles x that zero the foot's miss(x) (2 × 2 Newton, FD Jacobian, steps ≤ 0.1 rad
    so the branch cannot jump); where the chain cannot close on the way, the last good x (the stance
    solve takes it from there)."""
    for _ in range(60):
        m = miss(x)
        if np.abs(m).max() < 1e-10:
            break
        try:
            J = np.stack([(miss(x + d) - m) / 1e-7 for d in np.eye(2) * 1e-7], axis=1)
            step = np.linalg.solve(J, m)
            x_new = x - step * min(1.0, 0.1 / np.abs(step).max())
            miss(x_new)
        except (InfeasibleDesignError, np.linalg.LinAlgError):
            break
        x = x_new
    return x


def hind_leg_guess(p, leg: str = "HL", conv: Convention = DEFAULT):
    """Hinge angles (HAA, H, K, P, E, T, C) of the zigzag stance with the foot under the hip.

    Places femur and tibia by two-link inverse kinematics treating the foot as parallel to the
    femur (exact for an open pantograph; the stance solve corrects the rest), then, for a crossed
    lower chain (which turns the foot far from that), corrects the hip and knee angles by a few
    Newton steps on the foot's position through the lower chain. Each loop closes by intersecting circles,
    choosing the branch nearest the parallelogram configuration (or the other one, where the
    convention says "crossed"). The stance solve refines it.
    """
    g = {k: float(v) for k, v in _lengths(np.asarray(p, dtype=float)).items()}
    if g["f"] < MIN_FOOT:
        raise InfeasibleDesignError(
            f"{leg} foot segment f = L0 − a3 − b2 = {g['f'] * 1e3:.1f} mm is shorter than {MIN_FOOT * 1e3:.0f} mm "
            f"(parameters a3, b2)",
            loop=None,
            params=("a3", "b2"),
        )
    depth = NOMINAL_HEIGHT - FOOT_RADIUS
    try:
        phi_f, phi_t = two_link_ik(g["a3"] + g["f"], g["b2"], depth, knee_back=False)
    except InfeasibleDesignError:
        raise InfeasibleDesignError(
            f"{leg} leg cannot put its foot {depth * 1e3:.0f} mm below the hip with a3 + f = "
            f"{(g['a3'] + g['f']) * 1e3:.1f} mm and b2 = {g['b2'] * 1e3:.1f} mm (parameters a3, b2)",
            params=("a3", "b2"),
        ) from None
    lower, upper = f"{leg}_lower_four_bar", f"{leg}_upper_five_bar"

    def lower_chain(phi_f, phi_t):
        K = g["a3"] * _e(phi_f)
        P = K + g["b2"] * _e(phi_t)
        E = K + g["b1"] * _e(phi_f + conv.lever)
        G = _circle_point(P, g["b3"], E, g["b4"], P + g["b3"] * _e(phi_f + conv.lever), lower,
                          ("b1", "b2", "b3", "b4"), "|PE|", conv.lower)
        phi_foot = _angle(G - P) - conv.lever
        return K, P, E, G, phi_foot, P + g["f"] * _e(phi_foot) - np.array([0.0, -depth])

    if conv.lower == "crossed":
        phi_f, phi_t = _foot_under_hip(lambda x: lower_chain(*x)[-1], np.array([phi_f, phi_t]))
    K, P, E, G, phi_foot, _ = lower_chain(phi_f, phi_t)
    phi_lc = _angle(G - E)
    T = g["a2"] * _e(conv.xi_angle(g["xi"]))
    D = K + g["a4"] * _e(phi_t + np.pi)
    C = _circle_point(T, g["a1"], D, g["a5"], T + g["a1"] * _e(phi_t + np.pi), upper,
                      ("a1", "a2", "a3", "a4", "a5", "xi"), "|TD|", conv.upper)
    phi_c, phi_cd = _angle(C - T), _angle(D - C)
    return np.array([0.0, phi_f - DOWN, phi_t - phi_f, phi_foot - phi_t, phi_lc - phi_f, phi_c - DOWN, phi_cd - phi_c])


def _guesser(conv: Convention):
    def initial_guess(p):
        q = []
        for leg in LEGS:
            if leg[0] == "F":
                phi_f, phi_s = two_link_ik(0.28, L0 - 0.28, NOMINAL_HEIGHT - FOOT_RADIUS)
                q += [0.0, phi_f - DOWN, phi_s - phi_f]
            else:
                q += list(hind_leg_guess(p, leg, conv))
        return np.array(q)

    return initial_guess



def _guider(conv: Convention):
    def guides(p, tol: float = PARALLELOGRAM_TOL) -> tuple[Guide, ...]:
        """Redundant links of the hind legs' exact parallelograms (see `Guide`).

        Lower four-bar with b1 = b3, b2 = b4 (open mode): the foot stays parallel to the femur,
        q_K + q_P = const. With the levers in front of their links its change point (tibia ⟂
        femur) lies 12° of knee flexion from the stance pose of the Table II initial designs, so
        every hind swing passes it. Upper loop with a2 = 0, a1 = a4, a3 = a5 (open mode): the crank
        stays parallel to the knee lever, q_T − q_H − q_K = const (its change point, a straight or
        folded knee, is never reached; the guide is added for the same reason all the same). A
        crossed chain (an antiparallelogram) keeps no such relation and gets no guide.
        The tolerance is a switch, not a continuum: a four-bar just inside it whose b1 + b2 exceeds
        b3 + b4 cannot close in a band around the change point (≈ 2.4° at 1e-5 m) and is carried
        through it by the guide with a gap of that order; one just outside it gets no guide and,
        passing within microns of flat, may leave its branch in MuJoCo like a bare parallelogram.
        """
        g = _lengths(np.asarray(p, dtype=float))
        out = []
        for leg in (leg for leg in LEGS if leg[0] == "H"):
            if conv.lower == "open" and abs(g["b1"] - g["b3"]) <= tol and abs(g["b2"] - g["b4"]) <= tol:
                out.append(Guide(f"{leg}_lower_four_bar_guide", ((f"{leg}_K", 1.0), (f"{leg}_P", 1.0))))
            if (conv.upper == "open" and g["a2"] <= tol and abs(g["a1"] - g["a4"]) <= tol
                    and abs(g["a3"] - g["a5"]) <= tol):
                out.append(Guide(f"{leg}_upper_five_bar_guide", ((f"{leg}_T", 1.0), (f"{leg}_H", -1.0), (f"{leg}_K", -1.0))))
        return tuple(out)

    return guides



def assembly_modes(topo, body_p, site_p) -> dict[str, float]:
    """Branch sign of each hind-leg loop from the world positions of its points (the Robot hook).

    Upper five-bar: which side of T→D the crank tip C lies on; lower four-bar: which side of P→E
    the point G lies on.
    """

    def side(a, b, c):
        u, v = (b - a)[[0, 2]], (c - a)[[0, 2]]
        return float(np.sign(u[0] * v[1] - u[1] * v[0]))

    out = {}
    for leg in (leg for leg in LEGS if leg[0] == "H"):
        b = lambda n: np.asarray(body_p[topo.body_names.index(f"{leg}_{n}")])  # noqa: E731
        s = lambda n: np.asarray(site_p[topo.site_names.index(f"{leg}_{n}")])  # noqa: E731
        out[f"{leg}_upper_five_bar"] = side(b("crank"), s("knee_lever"), b("upper_coupler"))
        out[f"{leg}_lower_four_bar"] = side(b("foot"), b("lower_coupler"), s("ankle_lever"))
    return out


@cache  # one Robot per convention (jit caches key on the Robot): at most 144 of them
def variant(conv: Convention = DEFAULT) -> Robot:
    """Dog V3 under convention `conv`; the same parameters and presets, read that way."""
    what = "" if conv == DEFAULT else f" (convention {conv.name.partition(':')[2]})"
    return Robot(
        conv.name,
        "Dog V3: two-link front legs, three-segment hind legs with an upper five-bar and a lower four-bar" + what,
        _topology(conv.name),
        PARAMETERS,
        _builder(conv),
        _guesser(conv),
        NOMINAL_HEIGHT,
        presets=PRESETS,
        guides=_guider(conv),
        assembly_modes=assembly_modes,
    )


def parse(name: str) -> Robot:
    """The robot a name dog-v3:key=value,… names (see `Convention`)."""
    return variant(Convention.parse(name.partition(":")[2]))


DOG_V3 = variant(DEFAULT)
