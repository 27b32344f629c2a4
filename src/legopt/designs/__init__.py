"""Built-in parametric robots: the registry every command's --robot chooses from."""

from functools import lru_cache
from pathlib import Path

from ..errors import DesignError
from .base import Design, Parameter, Robot, load_design, read_design_file, with_parameters
from .draft import draft
from .imported import file_mass
from .robot_file import load_robot_file
from .dog_v2 import DOG_V2, DOG_V2_FEMUR
from . import dog_v3
from .dog_v3 import DOG_V3
from .motors import DOG_MOTOR, with_motors

# the paper's dogs with a stated motor on every joint (designs/motors.py): the electrical metrics' case
DOG_V2_MOTORS = with_motors(DOG_V2, DOG_MOTOR, "dog-v2-motors", "Dog V2 (Table II baseline) with motors: "
                            "the Go2's motor behind a 16:1 gear on every joint (designs/motors.py)")
DOG_V3_MOTORS = with_motors(DOG_V3, DOG_MOTOR, "dog-v3-motors", "Dog V3 with motors: the Go2's motor behind "
                            "a 16:1 gear on every actuated joint (designs/motors.py)")
ROBOTS = {r.name: r for r in (DOG_V2, DOG_V2_FEMUR, DOG_V3, DOG_V2_MOTORS, DOG_V3_MOTORS)}
DEFAULT_ROBOT = "dog-v3"
VARIANTS = "dog-v3:key=value,… (another reading of the paper's Dog V3: docs/robots.md)"  # beside ROBOTS, for help
BASELINE_ROBOT = "dog-v2"  # the comparison baseline of Table II


def get_robot(name: str) -> Robot:
    """A built-in robot by name, or the robot a robot file (path/to/robot.toml) describes."""
    if isinstance(name, str) and name.endswith(".toml"):
        path = Path(name).resolve()
        if not path.is_file():
            raise DesignError(f"robot file {name} not found")
        return _robot_file(path, path.stat().st_mtime_ns)
    if isinstance(name, str) and name.startswith("dog-v3:"):
        return dog_v3.parse(name)  # Dog V3 under another reading of the paper (dog_v3.Convention)
    try:
        return ROBOTS[name]
    except (KeyError, TypeError):
        conventions = "; ".join(f"{k}={'|'.join(v)}" for k, v in dog_v3.OPTIONS.items())
        raise DesignError(f"unknown robot {name!r}; valid robots: {', '.join(ROBOTS)}, dog-v3:key=value,… "
                          f"(a Dog V3 convention: {conventions}), or a robot file (path/to/robot.toml)") from None


def robot_key(robot: Robot) -> tuple:
    """What names `robot` across processes (picklable): its name or robot file, and any parameters
    appended to it (control parameters); `from_key` makes the same robot again."""
    extra = robot.parameters[len(robot.mechanical.parameters):]
    return (robot.source or robot.name, extra)


def from_key(key: tuple) -> Robot:
    return with_parameters(get_robot(key[0]), key[1])


def model_file(robot: Robot) -> Path | None:
    """The model file (URDF or MJCF) of a robot from a robot file (None for a built-in)."""
    if not (robot.source or "").endswith(".toml"):
        return None
    from .robot_file import model_of

    return model_of(robot.source)


@lru_cache(maxsize=None)
def _robot_file(path: Path, mtime_ns: int) -> Robot:
    # one Robot per file version: compiled functions are cached per Robot (it is a static argument)
    return load_robot_file(path)


__all__ = ["ROBOTS", "VARIANTS", "DEFAULT_ROBOT", "BASELINE_ROBOT", "Design", "Parameter", "Robot", "get_robot", "load_design",
           "read_design_file", "robot_key", "from_key", "with_parameters", "model_file", "file_mass", "draft"]
