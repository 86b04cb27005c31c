"""Exception types raised by the planning package on bad input."""

from __future__ import annotations


class PlanningInputError(ValueError):
    """Raised when a scene, a path, an image or a parameter cannot be used.

    The message always names the offending value so that a CLI can print it on one line.
    """


class NoPathError(PlanningInputError):
    """Raised when the goal cannot be reached from the start (e.g. by A* on a blocked grid)."""
