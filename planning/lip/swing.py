"""Swing-foot trajectory from lift-off to touch-down (world frame, metres, seconds).

Horizontal position and yaw follow the quintic minimum-jerk blend
``s(u) = 10 u^3 - 15 u^4 + 6 u^5`` of the normalised time ``u = t / T`` (``s`` goes 0 -> 1 with
zero first and second derivatives at both ends). The height rises with the same quintic from
the lift-off height to the apex over the first half of the swing and descends with it to the
touch-down height over the second half, so velocity and acceleration are zero at lift-off, at
the apex and at touch-down. The apex is ``clearance_m`` above the higher of the two ground
heights, i.e. above the edge of the higher tread on stairs, and is reached at mid-swing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray


def quintic_blend(u: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Return ``s(u)`` and ``ds/du`` of the minimum-jerk blend for ``u`` in [0, 1].

    >>> s, ds = quintic_blend([0.0, 0.5, 1.0])
    >>> s.tolist(), ds.tolist()
    ([0.0, 0.5, 1.0], [0.0, 1.875, 0.0])
    """
    x = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
    return x**3 * (10.0 - 15.0 * x + 6.0 * x**2), 30.0 * x**2 * (1.0 - x) ** 2


def wrap_angle_rad(angle_rad: float) -> float:
    """Wrap an angle to [-pi, pi), radians.

    >>> round(wrap_angle_rad(3 * math.pi / 2), 12) == round(-math.pi / 2, 12)
    True
    """
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi


@dataclass(frozen=True)
class SwingTrajectory:
    """Swing of one foot during one support phase.

    Attributes:
        start_m: Lift-off position (x, y, z), world, metres.
        end_m: Touch-down position (x, y, z), world, metres.
        start_yaw_rad: Foot yaw at lift-off, radians.
        end_yaw_rad: Foot yaw at touch-down, radians (the shorter way round is taken).
        duration_s: Swing duration (the support time), seconds.
        clearance_m: Apex height above the higher of the two end heights, metres (>= 0).
    """

    start_m: tuple[float, float, float]
    end_m: tuple[float, float, float]
    start_yaw_rad: float
    end_yaw_rad: float
    duration_s: float
    clearance_m: float

    @property
    def apex_height_m(self) -> float:
        """World height of the apex, metres."""
        return max(self.start_m[2], self.end_m[2]) + self.clearance_m

    def state(
        self, elapsed_s: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        """Return position (..., 3) m, velocity (..., 3) m/s and yaw (...) rad at ``elapsed_s``.

        Args:
            elapsed_s: Time since lift-off, seconds; clipped to [0, duration_s].
        """
        u = np.clip(np.asarray(elapsed_s, dtype=float) / self.duration_s, 0.0, 1.0)
        start = np.asarray(self.start_m, dtype=float)
        delta = np.asarray(self.end_m, dtype=float) - start
        s, ds = quintic_blend(u)
        position = start + s[..., None] * delta
        velocity = (ds / self.duration_s)[..., None] * delta

        rising = u < 0.5
        half_u = np.where(rising, 2.0 * u, 2.0 * u - 1.0)
        half_s, half_ds = quintic_blend(half_u)
        z_from = np.where(rising, self.start_m[2], self.apex_height_m)
        z_to = np.where(rising, self.apex_height_m, self.end_m[2])
        position[..., 2] = z_from + (z_to - z_from) * half_s
        velocity[..., 2] = (z_to - z_from) * half_ds * 2.0 / self.duration_s

        turn = wrap_angle_rad(self.end_yaw_rad - self.start_yaw_rad)
        return position, velocity, self.start_yaw_rad + turn * s
