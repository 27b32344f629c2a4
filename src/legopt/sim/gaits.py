"""The gaits a task can ask for: which feet step together (phase offsets), how long each is
down (duty factor) and the stride period, at the dogs' scale (0.48 m stance; sim/tasks.py scales
them to other robots like the trot).

Feet are ordered FL, FR, HL, HR; an offset is the fraction of a stride by which a foot's cycle
leads. The trot's numbers are GaitConfig's (planner.py, which says why they are what they are);
the others follow the animal gaits they are named after:

* walk  — four-beat lateral sequence HL, FL, HR, FR a quarter stride apart; a duty factor ≥ 0.75
          keeps at least three feet down (0.8: short four-foot phases at each hand-over);
* pace  — the left pair, then the right pair (same-side feet together), at a 0.5 s stride: a
          side's pair holds the body for a shorter time than a trot's diagonal (measured on Dog V2 at
          0.4 m/s: the trot's 0.707 s stride sags the base 30 mm and saturates the knees, 0.5 s 5 mm);
* bound — the front pair, then the hind pair, at a 0.3 s stride (docs/results.md: what fails);
* pronk — all four together, with a flight phase: the base follows a ballistic height profile
          (planner.bounce_profile), so a duty factor well above ½ keeps the flight short;
* stand — no foot lifts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import ConfigError


@dataclass(frozen=True)
class Gait:
    phase_offsets: tuple[float, float, float, float]
    duty_factor: float | None = None  # None: the trot's (GaitConfig.duty_factor)
    stride_period: float | None = None  # s at the dogs' scale; None: the trot's
    min_duty: float = 0.0  # a duty factor the gait needs at least (walk: three feet always down)
    flight: bool = False  # all feet leave the ground together: the base bounces
    stepping: bool = True


GAITS = {
    "stand": Gait((0.0, 0.0, 0.0, 0.0), stepping=False),
    "walk": Gait((0.75, 0.25, 0.0, 0.5), duty_factor=0.8, stride_period=1.0, min_duty=0.75),
    "trot": Gait((0.0, 0.5, 0.5, 0.0)),
    "pace": Gait((0.0, 0.5, 0.0, 0.5), stride_period=0.5),
    "bound": Gait((0.0, 0.0, 0.5, 0.5), stride_period=0.3),
    "pronk": Gait((0.0, 0.0, 0.0, 0.0), duty_factor=0.8, stride_period=0.5, flight=True),
}


def gait(name: str) -> Gait:
    try:
        return GAITS[name]
    except (KeyError, TypeError):
        raise ConfigError(f"unknown gait {name!r}; valid: {', '.join(GAITS)}") from None


def check_duty(where: str, gait_name: str, duty: float) -> None:
    """A duty factor the gait can run: in (0, 1), and at least the gait's minimum (walk ≥ 0.75)."""
    g = gait(gait_name)
    if not (isinstance(duty, (int, float)) and math.isfinite(duty) and 0.0 < duty < 1.0):
        raise ConfigError(f"{where}: duty_factor = {duty!r} must lie in (0, 1)")
    if duty < g.min_duty:
        raise ConfigError(f"{where}: a {gait_name} needs duty_factor ≥ {g.min_duty:g} (at least three feet "
                          f"down at every instant), got {duty:g}")
