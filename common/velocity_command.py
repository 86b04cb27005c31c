"""The walking command that planners issue and controllers follow.

A velocity command is ``(vx, vy, yaw rate)`` in the robot's heading frame (x forward, y left,
yaw rate about world z, counter-clockwise positive; m/s and rad/s). It lives here, below both
``planning`` and ``control``, so that guidance laws and the walking controller exchange one
record.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


class CommandError(ValueError):
    """A malformed velocity command, schedule or push."""


@dataclass(frozen=True)
class VelocityCommand:
    """Desired heading-frame velocity and turning rate.

    Attributes:
        vx_mps: Forward speed (m/s).
        vy_mps: Leftward speed (m/s).
        yaw_rate_radps: Turning rate about world z, counter-clockwise positive (rad/s).

    Raises:
        CommandError: A component is not finite.

    >>> VelocityCommand(0.5).as_array().tolist()
    [0.5, 0.0, 0.0]
    """

    vx_mps: float = 0.0
    vy_mps: float = 0.0
    yaw_rate_radps: float = 0.0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.vx_mps) and math.isfinite(self.vy_mps)
                and math.isfinite(self.yaw_rate_radps)):  # fmt: skip
            raise CommandError(f"velocity command {self} is not finite")

    def as_array(self) -> np.ndarray:
        """``[vx_mps, vy_mps, yaw_rate_radps]`` as a NumPy array (the ``velocity_command`` port)."""
        return np.array([self.vx_mps, self.vy_mps, self.yaw_rate_radps], dtype=float)
