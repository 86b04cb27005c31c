"""Pixel-to-metre calibration of an overhead camera image looking straight down.

Pixel coordinates follow OpenCV: u is the column and v the row, both continuous, with the centre
of pixel (row i, column j) at (u, v) = (j, i); v grows downwards. The world frame is the planning
frame seen from above: x along +u, y along -v (up in the image), metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from planning.errors import PlanningInputError


@dataclass(frozen=True)
class PixelCalibration:
    """Scale and placement of an overhead image in the world frame.

    Attributes:
        metres_per_pixel: Side of one square pixel on the ground (m/px).
        origin_m: World (x, y) of the bottom-left corner of the image (m).
    """

    metres_per_pixel: float
    origin_m: tuple[float, float] = (0.0, 0.0)

    def __post_init__(self) -> None:
        scale = self.metres_per_pixel
        if isinstance(scale, bool) or not isinstance(scale, (int, float)):
            raise PlanningInputError(f"metres_per_pixel must be a number, got {scale!r}")
        if not (math.isfinite(scale) and scale > 0.0):
            raise PlanningInputError(f"metres_per_pixel must be > 0 and finite, got {scale}")
        if len(self.origin_m) != 2 or not all(math.isfinite(float(c)) for c in self.origin_m):
            raise PlanningInputError(f"origin_m must be two finite numbers, got {self.origin_m}")

    def pixel_to_world(self, u_px: float, v_px: float, height_px: int) -> tuple[float, float]:
        """World (x, y) in metres of pixel coordinates (u, v) in an image ``height_px`` tall.

        >>> PixelCalibration(0.01, (1.0, 2.0)).pixel_to_world(-0.5, 99.5, 100)
        (1.0, 2.0)
        """
        x = self.origin_m[0] + (u_px + 0.5) * self.metres_per_pixel
        y = self.origin_m[1] + (height_px - 0.5 - v_px) * self.metres_per_pixel
        return (x, y)

    def world_to_pixel(self, x_m: float, y_m: float, height_px: int) -> tuple[float, float]:
        """Inverse of :meth:`pixel_to_world`: pixel coordinates (u, v) of world (x, y).

        >>> calibration = PixelCalibration(0.5, (1.0, -2.0))
        >>> calibration.world_to_pixel(*calibration.pixel_to_world(3, 4, 10), 10)
        (3.0, 4.0)
        """
        u = (x_m - self.origin_m[0]) / self.metres_per_pixel - 0.5
        v = height_px - 0.5 - (y_m - self.origin_m[1]) / self.metres_per_pixel
        return (u, v)
