"""Exception types raised by the planning package on bad input, and the one check of a
configuration's numbers that raises them."""

from __future__ import annotations

import math
from collections.abc import Iterable


class PlanningInputError(ValueError):
    """Raised when a scene, a path, an image or a parameter cannot be used.

    The message always names the offending value so that a CLI can print it on one line.
    """


class NoPathError(PlanningInputError):
    """Raised when the goal cannot be reached from the start (e.g. by A* on a blocked grid)."""


def require_numbers(config: object, names: Iterable[str], *, positive: bool) -> None:
    """Check that each attribute ``names`` of ``config`` is a finite number, > 0 if
    ``positive`` else >= 0.

    Raises:
        PlanningInputError: naming the class, the attribute and its value.

    >>> from dataclasses import dataclass
    >>> @dataclass
    ... class Gains:
    ...     k_per_s: float = -1.0
    >>> require_numbers(Gains(), ["k_per_s"], positive=False)
    Traceback (most recent call last):
    ...
    planning.errors.PlanningInputError: Gains.k_per_s must be >= 0, got -1.0
    """
    for name in names:
        value = getattr(config, name)
        where = f"{type(config).__name__}.{name}"
        if (
            isinstance(value, bool)
            or not isinstance(value, (int, float))
            or not math.isfinite(value)
        ):
            raise PlanningInputError(f"{where} must be a finite number, got {value!r}")
        if (value <= 0.0) if positive else (value < 0.0):
            raise PlanningInputError(
                f"{where} must be {'> 0' if positive else '>= 0'}, got {value}"
            )
