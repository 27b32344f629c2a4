"""Built-in parametric robots: the registry every command's --robot chooses from."""

from ..errors import DesignError
from .base import Design, Parameter, Robot, load_design, read_design_file
from .dog_v2 import DOG_V2, DOG_V2_FEMUR
from .dog_v3 import DOG_V3

ROBOTS = {r.name: r for r in (DOG_V2, DOG_V2_FEMUR, DOG_V3)}
DEFAULT_ROBOT = "dog-v3"
BASELINE_ROBOT = "dog-v2"  # the comparison baseline of Table II


def get_robot(name: str) -> Robot:
    try:
        return ROBOTS[name]
    except (KeyError, TypeError):
        raise DesignError(f"unknown robot {name!r}; valid robots: {', '.join(ROBOTS)}") from None


__all__ = ["ROBOTS", "DEFAULT_ROBOT", "BASELINE_ROBOT", "Design", "Parameter", "Robot", "get_robot", "load_design",
           "read_design_file"]
