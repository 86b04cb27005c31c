"""Exception types raised by the planning package on bad input, and the check of a
configuration's numbers that raises them (:func:`common.config.require_numbers`)."""

from __future__ import annotations

from collections.abc import Iterable

from common.config import ConfigError
from common.config import require_numbers as _require_numbers


class PlanningInputError(ConfigError):
    """Raised when a scene, a path, an image or a parameter cannot be used.

    The message always names the offending value so that a CLI can print it on one line.
    """


class NoPathError(PlanningInputError):
    """Raised when the goal cannot be reached from the start (e.g. by A* on a blocked grid)."""


def require_numbers(
    config: object, names: Iterable[str], *, positive: bool | None, where: str | None = None
) -> None:
    """:func:`common.config.require_numbers` raising :class:`PlanningInputError`: each
    attribute ``names`` of ``config`` is a finite number, > 0 if ``positive``, >= 0 if False,
    of any sign if None.

    >>> from dataclasses import dataclass
    >>> @dataclass
    ... class Gains:
    ...     k_per_s: float = -1.0
    >>> require_numbers(Gains(), ["k_per_s"], positive=False)
    Traceback (most recent call last):
    ...
    planning.errors.PlanningInputError: Gains.k_per_s must be >= 0, got -1.0
    """
    _require_numbers(config, names, positive=positive, error=PlanningInputError, where=where)
