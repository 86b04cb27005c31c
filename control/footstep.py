"""Footsteps on a known terrain: the coming step's height, and a shift that keeps the foot on
one tread.

A foot rests on its two sole contact points; on stairs a footstep whose points straddle a
riser pitches the foot over the edge. :func:`plan_footstep` moves the predicted footstep
along the walking direction by the least distance that puts both points, with a margin, on
one level of the terrain, and gives that level's height above the stance foot.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from cassie_model.parameters import TOE_CONTACT_POINTS_M

SOLE_HALF_LENGTH_M = float(np.linalg.norm(TOE_CONTACT_POINTS_M["toe_front"]
                                          - TOE_CONTACT_POINTS_M["toe_rear"])) / 2  # fmt: skip
"""Half the distance between a foot's two sole contact points (m)."""

HeightMap = Callable[[np.ndarray, np.ndarray], np.ndarray]
"""``height_m(x_m, y_m)``: terrain height (m) at world points, on arrays (e.g.
:meth:`control.terrain.Terrain.height_m`)."""


RANGE_SEARCH_M = 0.5
"""How far past the largest move the level of a footstep is followed (m)."""


@dataclass(frozen=True)
class FootstepConfig:
    """Where a foot may land.

    Attributes:
        half_length_m: half the distance between the sole's contact points along the foot
            (m).
        margin_m: clearance kept between a contact point and a riser (m).
        max_shift_m: largest move of the footstep, either way along the walking direction
            (m).
        resolution_m: spacing of the shifts tried and of the samples along the sole (m).
        level_tolerance_m: heights closer than this count as one level (m).
        max_pitch_offset_rad: largest swing leg pitch offset that reaches a moved footstep
            (rad).
        aim_inside_m: where a footstep would leave its tread, it is aimed this far inside
            the tread's usable part (m; at most half of it), against the error of the
            touchdown prediction.
    """

    half_length_m: float = SOLE_HALF_LENGTH_M
    margin_m: float = 0.03
    max_shift_m: float = 0.12
    resolution_m: float = 0.005
    level_tolerance_m: float = 1e-3
    max_pitch_offset_rad: float = 0.1
    aim_inside_m: float = 0.05


@dataclass(frozen=True)
class Footstep:
    """A planned footstep.

    Attributes:
        xy_W: the footstep's midpoint (m, world x-y).
        shift_m: move of the footstep along the walking direction (m, + ahead).
        step_height_m: terrain height at the footstep less that at the stance foot (m).
        level: whether the whole sole, with its margins, rests on one level.
        range_m: how far the footstep may move back (<= 0) and ahead (>= 0) along the
            walking direction and stay on that level (m; searched up to
            :data:`RANGE_SEARCH_M` past ``max_shift_m``).
    """

    xy_W: np.ndarray
    shift_m: float
    step_height_m: float
    level: bool
    range_m: tuple[float, float]


def plan_footstep(
    height_m: HeightMap,
    stance_xy_W: np.ndarray,
    footstep_xy_W: np.ndarray,
    direction_xy_W: np.ndarray,
    config: FootstepConfig = FootstepConfig(),
) -> Footstep:
    """The footstep nearest the predicted one whose sole rests on one level, and how far it
    may move along the walking direction and stay on that level.

    Args:
        height_m: the known terrain.
        stance_xy_W: the stance foot's midpoint (m, world x-y).
        footstep_xy_W: the predicted midpoint of the coming footstep (m, world x-y).
        direction_xy_W: the walking direction (world x-y, any length), along which the foot
            lies and is moved.
        config: foot size, margins and search range.

    Returns:
        The least move (the one ahead on a tie) within ``max_shift_m`` that puts the sole on
        one level, or no move (``level`` False) if none does.

    >>> step = lambda x, y: np.where(np.asarray(x) >= 1.0, 0.1, 0.0)
    >>> plan = plan_footstep(step, np.array([0.8, 0.0]), np.array([1.02, 0.0]), np.array([1, 0]))
    >>> round(plan.shift_m, 3), round(plan.step_height_m, 3), plan.level
    (0.1, 0.1, True)
    >>> [round(x, 3) for x in plan.range_m]  # from 1.12 m ahead: the level goes on
    [0.0, 0.52]
    """
    direction = np.asarray(direction_xy_W, dtype=float)
    direction = direction / np.linalg.norm(direction)
    predicted = np.asarray(footstep_xy_W, dtype=float)
    reach = config.half_length_m + config.margin_m
    sole = np.arange(-reach, reach + 0.5 * config.resolution_m, config.resolution_m)
    span = config.max_shift_m + RANGE_SEARCH_M
    count = int(round(span / config.resolution_m))
    offsets = np.arange(-count, count + 1) * config.resolution_m
    centres = predicted + offsets[:, None] * direction
    points = centres[:, None, :] + sole[None, :, None] * direction
    heights = np.asarray(height_m(points[..., 0], points[..., 1]), dtype=float)
    flat = np.ptp(heights, axis=1) <= config.level_tolerance_m
    stance_height = float(height_m(*np.asarray(stance_xy_W, dtype=float)))
    allowed = flat & (np.abs(offsets) <= config.max_shift_m + 1e-12)
    if not allowed.any():
        return Footstep(predicted, 0.0, float(height_m(*predicted)) - stance_height, False,
                        (0.0, 0.0))  # fmt: skip
    candidates = np.flatnonzero(allowed)
    best = int(candidates[np.lexsort((-offsets[candidates], np.abs(offsets[candidates])))[0]])
    level = heights[best].max()
    same = flat & (np.abs(heights.max(axis=1) - level) <= config.level_tolerance_m)
    lo = hi = best
    while lo > 0 and same[lo - 1]:
        lo -= 1
    while hi < len(offsets) - 1 and same[hi + 1]:
        hi += 1
    return Footstep(
        centres[best],
        float(offsets[best]),
        float(level) - stance_height,
        True,
        (float(offsets[lo] - offsets[best]), float(offsets[hi] - offsets[best])),
    )
