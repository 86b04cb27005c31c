"""CoM height over uneven ground: step-boundary heights and the constraint plane per phase.

Rule (world frame, metres): at the touch-down of footstep ``n`` the CoM is ``zc`` above the
mean ground height of footsteps ``n - 1`` and ``n`` (at t = 0, ``zc`` above the initial
ground). During phase ``n`` the CoM moves on a plane that is exactly ``zc`` above the stance
foot at the foot (so the 3D-LIP time constant ``Tc = sqrt(zc / g)`` holds in every phase) and
whose slopes ``(kx, ky)`` make it pass through the CoM's start point (continuity) and its
end point at the next boundary height. On flat ground the slopes are zero.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from planning.lip.feasibility import InfeasiblePlanError
from planning.lip.pendulum import ConstraintPlane

_TOLERANCE_M = 1e-9


def boundary_com_heights_m(
    ground_heights_m: Sequence[float], com_height_m: float
) -> NDArray[np.float64]:
    """Return the CoM heights at the N + 1 step boundaries, world, metres.

    Args:
        ground_heights_m: Ground heights of footsteps -1, 0, ..., N (N + 2 values), metres.
        com_height_m: ``zc``, metres.

    >>> boundary_com_heights_m([0.0, 0.0, 0.1, 0.2], 0.85).round(3).tolist()
    [0.85, 0.9, 1.0]
    """
    ground = np.asarray(ground_heights_m, dtype=float)
    return com_height_m + 0.5 * (ground[:-1] + ground[1:])


def phase_plane(
    *,
    phase_index: int,
    pivot_xy_m: ArrayLike,
    pivot_ground_m: float,
    com_height_m: float,
    start_m: ArrayLike,
    end_m: ArrayLike,
) -> ConstraintPlane:
    """Return the constraint plane of one phase (see the module rule).

    Args:
        phase_index: Phase number, for the error message.
        pivot_xy_m: Stance foot, world xy, metres.
        pivot_ground_m: Ground height under the stance foot, metres.
        com_height_m: ``zc``, metres.
        start_m: CoM (x, y, z) at the phase start, metres.
        end_m: CoM (x, y) at the phase end and the required height there, metres.

    Raises:
        InfeasiblePlanError: If no plane through the pivot height meets both points, i.e. the
            ground height changes while the CoM does not move across the stance foot.
    """
    pivot = np.asarray(pivot_xy_m, dtype=float)
    start, end = np.asarray(start_m, dtype=float), np.asarray(end_m, dtype=float)
    height_m = pivot_ground_m + com_height_m
    offsets = np.array([start[:2] - pivot, end[:2] - pivot])
    rises = np.array([start[2] - height_m, end[2] - height_m])
    slopes = np.linalg.lstsq(offsets, rises, rcond=None)[0]
    mismatch_m = float(np.max(np.abs(offsets @ slopes - rises)))
    if mismatch_m > _TOLERANCE_M:
        raise InfeasiblePlanError(
            f"phase n={phase_index}: the CoM cannot follow the ground height change "
            f"(plane mismatch {mismatch_m:.3f} m); step forward when changing height"
        )
    return ConstraintPlane((float(pivot[0]), float(pivot[1])), height_m, *map(float, slopes))
