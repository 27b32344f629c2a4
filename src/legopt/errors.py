"""Errors a user can act on: each names its culprit (the CLI prints them as one line, exit code 2)."""


class LegoptError(Exception):
    """Base class of legopt's user-facing errors."""


class InfeasibleDesignError(LegoptError):
    """A design whose closed chains cannot close (or flip assembly mode) at the stance pose."""

    def __init__(self, message: str, loop: str | None = None, params: tuple[str, ...] = ()):
        super().__init__(message)
        self.loop = loop
        self.params = params


class DesignError(LegoptError, ValueError):
    """Unknown robot, unknown parameter, parameter out of bounds, malformed design file."""


class ConfigError(LegoptError, ValueError):
    """An unknown task, metric or option, or an option's value out of its range."""
