"""The gaits a task can ask for: which feet step together (phase offsets), how long each is
down (duty factor) and the stride period, at the dogs' scale (0.48 m stance; sim/tasks.py scales
them to other robots like the trot).

Feet are ordered in pairs from the front, left first (FL, FR, HL, HR; a hexapod's L1, R1, L2, R2,
L3, R3); an offset is the fraction of a stride by which a foot's cycle leads. Each gait is a rule
of a foot's pair i (0 at the front) and side s (0 left, 1 right), so it holds for any number of
pairs: on four legs it gives the offsets below, on six the trot's rule is the tripod (L1, R2, L3
against R1, L2, R3) and the walk's a wave. The trot's numbers are GaitConfig's (planner.py, which
says why they are what they are); the others follow the animal gaits they are named after:

* walk  — four-beat lateral sequence HL, FL, HR, FR a quarter stride apart; a duty factor ≥ 0.75
          keeps at least three feet down (0.8: short four-foot phases at each hand-over);
* pace  — the left pair, then the right pair (same-side feet together), at a 0.5 s stride: a
          side's pair holds the body for a shorter time than a trot's diagonal (measured on Dog V2 at
          0.4 m/s: the trot's 0.707 s stride sags the base 30 mm and saturates the knees, 0.5 s 5 mm);
* bound — the front pair, then the hind pair, at a 0.3 s stride (docs/results.md: what fails);
* pronk — all four together, with a flight phase: the base follows a ballistic height profile
          (planner.bounce_profile), so a duty factor well above ½ keeps the flight short;
* flying-trot — the trot's diagonals at a duty factor below ½ (0.45, a 0.5 s stride), so each
          diagonal's lift-off comes before the other's touchdown: two short flights a stride, the
          base ballistic in each (`flights`; any trot, pace or bound with a duty factor below ½ flies so);
* gallop — the transverse gallop of MIT Cheetah's convex MPC (Di Carlo et al. 2018, its "galloping"
          offsets on their FR, FL, HR, HL order): touchdowns FR, FL a fifth of a stride apart, then HR,
          HL, each foot down 0.4 of a 0.3 s stride; four beats, one foot alone down for 0.4 of the
          stride, one flight (0.6–0.7 of it, 30 ms) that follows no group's stance, so the base's
          reference stays level and the MPC carries the body over it (a task of this gait wants
          planner = "mpc"; on six legs the middle pair between);
* jump  — a vertical jump: all four feet down but in one flight after a crouch and a push-off
          (planner.jump_profile), the base's apex `jump_height` above its stance height;
* stand — no foot lifts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

from ..errors import ConfigError


@dataclass(frozen=True)
class Gait:
    offset: Callable[[int, int, int], float]  # (pair i, side s, pairs n) → the foot's phase offset, strides
    duty_factor: float | None = None  # None: the trot's (GaitConfig.duty_factor)
    stride_period: float | None = None  # s at the dogs' scale; None: the trot's
    min_duty: float = 0.0  # a duty factor the gait needs at least (walk: three feet always down)
    groups: int = 2  # sets of feet that step in turn, a stride apart by 1/groups (a pronk's one)
    stepping: bool = True
    jump: bool = False  # one flight after a crouch (a task's jump_height), the feet down otherwise

    def phase_offsets(self, feet: int = 4) -> tuple[float, ...]:
        """The offsets of `feet` feet in pairs from the front, left first."""
        if feet < 2 or feet % 2:
            raise ConfigError(f"a gait needs the feet in left-right pairs, got {feet} feet")
        n = feet // 2
        return tuple(float(self.offset(k // 2, k % 2, n) % 1.0) for k in range(feet))


GAITS = {
    "stand": Gait(lambda i, s, n: 0.0, stepping=False),
    "jump": Gait(lambda i, s, n: 0.0, stepping=False, jump=True),
    # HL, FL, HR, FR a quarter stride apart on four legs: each side's feet from the hind one forward
    "walk": Gait(lambda i, s, n: s / 2 - (n - 1 - i) / (2 * n), duty_factor=0.8, stride_period=1.0, min_duty=0.75,
                 groups=4),
    "trot": Gait(lambda i, s, n: (i + s) / 2),  # the diagonals; on six legs the tripods
    "flying-trot": Gait(lambda i, s, n: (i + s) / 2, duty_factor=0.45, stride_period=0.5),
    "pace": Gait(lambda i, s, n: s / 2, stride_period=0.5),
    "bound": Gait(lambda i, s, n: i / 2, stride_period=0.3),
    "pronk": Gait(lambda i, s, n: 0.0, duty_factor=0.8, stride_period=0.5, groups=1),
    # touchdowns FR 0, FL 0.2, HR 0.7, HL 0.9 of a stride on four legs (Cheetah's offsets are lags, ours leads)
    "gallop": Gait(lambda i, s, n: -((1 - s) / 5 + 0.7 * i / max(n - 1, 1)), duty_factor=0.4, stride_period=0.3,
                   groups=4),
}


def gait(name: str) -> Gait:
    try:
        return GAITS[name]
    except (KeyError, TypeError):
        raise ConfigError(f"unknown gait {name!r}; valid: {', '.join(GAITS)}") from None


def flights(name: str, duty: float) -> int:
    """Flights a stride (every foot off the ground): one after each group's stance where the groups'
    stances do not overlap (groups × duty < 1): a pronk's one, a flying trot's two; 0 for the rest."""
    g = gait(name)
    return g.groups if g.stepping and g.groups * duty < 1.0 else 0


def check_duty(where: str, gait_name: str, duty: float) -> None:
    """A duty factor the gait can run: in (0, 1), and at least the gait's minimum (walk ≥ 0.75)."""
    g = gait(gait_name)
    if not (isinstance(duty, (int, float)) and math.isfinite(duty) and 0.0 < duty < 1.0):
        raise ConfigError(f"{where}: duty_factor = {duty!r} must lie in (0, 1)")
    if duty < g.min_duty:
        raise ConfigError(f"{where}: a {gait_name} needs duty_factor ≥ {g.min_duty:g} (at least three feet "
                          f"down at every instant), got {duty:g}")
