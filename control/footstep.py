"""Footsteps on a known terrain: the coming step's height, and where the foot lands so that
it rests on one tread.

A foot rests on its two sole contact points; on stairs a footstep whose points straddle a
riser pitches the foot over the edge. :func:`plan_footstep` moves the predicted footstep
along the walking direction by the least distance that puts both points, with a margin, on
one level of the terrain, and gives that level's height above the stance foot.

On treads shorter than a step and the sole together, one step at a time cannot keep the
speed: the footsteps must alternate long steps (onto the next tread) and short ones (on the
same tread), and a short step that comes late leaves the robot too fast for the next riser.
:func:`plan_footsteps` chooses the next few footsteps together, on a grid of level positions
along the walking direction, by the speeds they make: the 3D-LIP's sagittal motion (a
pendulum of constant height over each footstep in turn, the centre of mass from its
estimated state) gives each planned stance's mean speed, and the plan is the sequence of
the least squared speed errors plus a small cost on step lengths away from the nominal one.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from cassie_model.parameters import SOLE_LENGTH_M

SOLE_HALF_LENGTH_M = SOLE_LENGTH_M / 2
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
        gait_step_height: the step height a step's gait is looked up at: ``"half_rise"``,
            half the swing foot's rise from the tread it lifts off to the one it lands on
            (the periodic staircase gait whose swing foot rises as much), or
            ``"landing"``, the landing tread's height above the stance foot (the periodic
            staircase gait that lands as high).
        retarget_unreachable: where the swing leg cannot reach its footstep's tread within
            ``max_pitch_offset_rad``, during the step, the footstep moves to the level
            position nearest the middle of what it can reach (the step height it was looked up
            at is kept): a foot landing short of or past its tread would land on a riser.
        plan_steps: footsteps planned together where the terrain ahead is not flat
            (:func:`plan_footsteps`); 0 keeps the one-step move of :func:`plan_footstep`.
        plan_min_step_m, plan_max_step_m: shortest and longest planned step, from the
            stance foot's midpoint to the footstep's along the walking direction (m).
        plan_resolution_m: spacing of the planned positions along the walking direction
            (m).
        plan_speed_weight: cost of the plan's speed errors, per (m/s)^2.
        plan_step_weight_per_m2: cost of a planned step's length away from the nominal one
            (the speed to walk at times the step time), per m^2.
        plan_tolerance_m: how far from its planned position a footstep may land (m), within
            its tread.
        plan_speed_bin_mps: of the planned sequences that reach one footstep at speeds
            within this of each other, only the cheapest is planned on (m/s).
        plan_pivot_m: where the plan's pendulum pivots, ahead (+) of the sole's midpoint
            along the walking direction (m): the gaits' centre of mass swings over a point
            about 2 cm behind it (at 0.3 m/s it goes from 0.079 m behind the midpoint at
            touchdown to 0.041 m ahead of it at the next, at one speed).
        plan_gait_speed: look a planned step's gait up at the speed whose own step is the
            planned one (step length over step time), so that its swing leg reaches the
            footstep; ``False`` keeps the speed the regulation walks at.
        plan_min_passing_speed_mps: the least speed at which the plan's pendulum passes
            over its pivot in each planned stance (m/s; below it, the cost of
            :data:`PLAN_SLOW_WEIGHT`).
        plan_replan_period_s: the plan is made again this often during a step, from the
            estimated state (s; 0: once, at the step's start): the pendulum's error grows
            about fourfold over a step.
    """

    half_length_m: float = SOLE_HALF_LENGTH_M
    margin_m: float = 0.03
    max_shift_m: float = 0.12
    resolution_m: float = 0.005
    level_tolerance_m: float = 1e-3
    max_pitch_offset_rad: float = 0.1
    aim_inside_m: float = 0.05
    retarget_unreachable: bool = True
    gait_step_height: str = "half_rise"
    plan_steps: int = 0
    plan_min_step_m: float = -0.05
    plan_max_step_m: float = 0.4
    plan_resolution_m: float = 0.01
    plan_speed_weight: float = 1.0
    plan_step_weight_per_m2: float = 0.0
    plan_placement_weight_per_m2: float = 4.0
    plan_reach_m: float = 0.08
    plan_tolerance_m: float = 0.03
    plan_speed_bin_mps: float = 0.05
    plan_pivot_m: float = -0.02
    plan_gait_speed: bool = False
    plan_replan_period_s: float = 0.1
    plan_min_passing_speed_mps: float = 0.2

    def __post_init__(self) -> None:
        if self.gait_step_height not in ("half_rise", "landing"):
            raise ValueError(f"gait_step_height {self.gait_step_height!r}: not 'half_rise' "
                             "or 'landing'")  # fmt: skip
        if self.plan_steps < 0 or self.plan_resolution_m <= 0.0 or not (
                self.plan_min_step_m < self.plan_max_step_m):  # fmt: skip
            raise ValueError(f"footstep plan: plan_steps {self.plan_steps} must be >= 0, "
                             f"plan_resolution_m {self.plan_resolution_m} > 0 and "
                             f"plan_min_step_m {self.plan_min_step_m} < plan_max_step_m "
                             f"{self.plan_max_step_m}")  # fmt: skip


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


PLAN_SPEED_SPAN_MPS = 1.0
"""Planned sequences this much faster or slower than the speed to walk at share the end bins
of the speed (m/s): they are all far from it."""

PLAN_BEYOND_REACH_WEIGHT_PER_M2 = 1e3
"""Cost of a planned footstep's distance beyond ``plan_reach_m`` from the regulation's, per
m^2: large against the speed errors' (a footstep out of reach is planned only where none
is in reach)."""

PLAN_SLOW_WEIGHT = 100.0
"""Cost of the pendulum passing its pivot slower than ``plan_min_passing_speed_mps``, per
(m/s)^2: large against the speed errors' (the robot near a stall is at the mercy of any
error)."""

PLAN_MAX_SEQUENCES = 2000
"""The cheapest this many planned sequences are planned on at each footstep."""


@dataclass(frozen=True)
class FootstepPlan:
    """Footsteps planned together (:func:`plan_footsteps`).

    Attributes:
        xy_W: (n, 2) the footsteps' midpoints, in the order they are stepped (m, world x-y).
        step_height_m: (n,) each footstep's terrain height less the stance foot's (m).
        speed_mps: (n,) the 3D-LIP's mean speed along the walking direction in the stance on
            each footstep (m/s).
        range_m: how far the first footstep may move back (<= 0) and ahead (>= 0) along the
            walking direction and stay on its level (m; :func:`plan_footstep`).
    """

    xy_W: np.ndarray
    step_height_m: np.ndarray
    speed_mps: np.ndarray
    range_m: tuple[float, float]


def _levels(height_m: HeightMap, centres_xy_W: np.ndarray, direction: np.ndarray,
            config: FootstepConfig) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Whether a sole centred at each point rests on one level, and that level's height."""
    reach = config.half_length_m + config.margin_m
    sole = np.arange(-reach, reach + 0.5 * config.resolution_m, config.resolution_m)
    points = centres_xy_W[:, None, :] + sole[None, :, None] * direction
    heights = np.asarray(height_m(points[..., 0], points[..., 1]), dtype=float)
    return np.ptp(heights, axis=1) <= config.level_tolerance_m, heights.max(axis=1)


def terrain_is_level(height_m: HeightMap, stance_xy_W: np.ndarray, direction_xy_W: np.ndarray,
                     lateral_xy_W: np.ndarray, config: FootstepConfig) -> bool:  # fmt: skip
    """Whether the terrain is at the stance foot's height wherever the plan could put a
    footstep (from ``plan_min_step_m`` behind to ``plan_steps`` longest steps ahead of the
    stance foot, with the sole's reach, on the stance foot's and the other foot's line).

    Args:
        height_m: the known terrain.
        stance_xy_W: the stance foot's midpoint (m, world x-y).
        direction_xy_W: the walking direction (world x-y, any length).
        lateral_xy_W: the swing foot's line from the stance foot's (m, world x-y).
        config: the plan's reach.

    >>> flat = lambda x, y: np.zeros_like(np.asarray(x, dtype=float))
    >>> terrain_is_level(flat, np.zeros(2), np.array([1.0, 0]), np.array([0, 0.2]),
    ...                  FootstepConfig())
    True
    """
    direction = np.asarray(direction_xy_W, dtype=float)
    direction = direction / np.linalg.norm(direction)
    reach = config.half_length_m + config.margin_m
    along = np.arange(min(config.plan_min_step_m, 0.0) - reach,
                      config.plan_steps * config.plan_max_step_m + reach + config.resolution_m,
                      config.resolution_m)  # fmt: skip
    stance = np.asarray(stance_xy_W, dtype=float)
    line = stance + along[:, None] * direction
    points = np.concatenate([line, line + np.asarray(lateral_xy_W, dtype=float)])
    heights = np.asarray(height_m(points[:, 0], points[:, 1]), dtype=float)
    stance_height = float(height_m(*stance))
    return bool(np.all(np.abs(heights - stance_height) <= config.level_tolerance_m))


def plan_footsteps(
    height_m: HeightMap,
    stance_xy_W: np.ndarray,
    direction_xy_W: np.ndarray,
    lateral_xy_W: np.ndarray,
    com_m: float,
    com_velocity_mps: float,
    remaining_s: float,
    speed_mps: float,
    step_time_s: float,
    tc_s: float,
    config: FootstepConfig = FootstepConfig(),
    feedback_m_per_mps: float = 0.0,
) -> FootstepPlan | None:
    """The next ``config.plan_steps`` footsteps, chosen together by the speeds they make
    (module docstring).

    Each footstep lies on the grid ``stance + k * plan_resolution_m`` along the walking
    direction, its step from the footstep before within ``[plan_min_step_m,
    plan_max_step_m]``, its sole on one level (:func:`plan_footstep`'s test); the footsteps
    alternate between the swing foot's line (the first) and the stance foot's. The cost of a
    sequence is ``a (sum_k (v_k - speed)^2 + (v_end - speed)^2) + w sum_k (s_k - speed T)^2``,
    ``v_k`` the 3D-LIP's mean speed over the stance on footstep ``k``, ``v_end`` its speed at
    the end of the last, ``s_k`` the step length onto footstep ``k``, ``a`` the
    ``plan_speed_weight`` and ``w`` the ``plan_step_weight_per_m2``. Sequences are extended
    one footstep at a time, keeping the cheapest of those that reach one footstep at about
    one speed (``plan_speed_bin_mps``).

    Args:
        height_m: the known terrain.
        stance_xy_W: the stance foot's midpoint (m, world x-y).
        direction_xy_W: the walking direction (world x-y, any length).
        lateral_xy_W: the swing foot's line from the stance foot's (m, world x-y).
        com_m: the centre of mass ahead of the stance foot along the walking direction now
            (m).
        com_velocity_mps: its velocity along the walking direction now (m/s).
        remaining_s: time to this step's touchdown (s).
        speed_mps: the speed to walk at (m/s).
        step_time_s: the step time of the planned steps (s).
        tc_s: the 3D-LIP's time constant ``sqrt(z / g)`` (s).
        config: foot size, margins, step bounds and weights.
        feedback_m_per_mps: how much further ahead the speed regulation puts the foot per
            m/s of speed above ``speed_mps`` at touchdown (m per m/s).

    Returns:
        The plan, or None if no sequence of level footsteps fits the step bounds (or
        ``plan_steps`` is 0).

    On stairs of 0.3 m treads from x = 1 m, the robot at 0.35 m/s with its stance foot
    0.3 m before the first riser and the centre of mass 0.079 m behind it (a flat gait's
    touchdown at 0.3 m/s), the plan makes two steps on the floor, a long one onto the first
    tread (0.26 m) and a short one beside it:

    >>> stairs = lambda x, y: np.clip(np.floor((np.asarray(x) - 1.0) / 0.3) + 1, 0, 5) * 0.1
    >>> plan = plan_footsteps(stairs, np.array([0.7, 0.0]), np.array([1.0, 0.0]),
    ...                       np.array([0.0, 0.2]), -0.079, 0.35, 0.4, 0.3, 0.4, 0.294,
    ...                       FootstepConfig(plan_steps=4), 0.34)
    >>> [round(float(x), 2) for x in plan.xy_W[:, 0]], plan.step_height_m.round(2).tolist()
    ([0.85, 0.86, 1.12, 1.17], [0.0, 0.0, 0.1, 0.1])
    """
    direction = np.asarray(direction_xy_W, dtype=float)
    direction = direction / np.linalg.norm(direction)
    stance = np.asarray(stance_xy_W, dtype=float)
    lateral = np.asarray(lateral_xy_W, dtype=float)
    n = config.plan_steps
    if n < 1:
        return None
    r = config.plan_resolution_m
    lo = int(math.ceil(config.plan_min_step_m / r - 1e-9))
    hi = int(math.floor(config.plan_max_step_m / r + 1e-9))
    steps = np.arange(lo, hi + 1)
    grid = np.arange(min(lo, 0) * n, hi * n + 1)  # positions ahead of the stance foot, in r
    along = grid * r
    level, height = {}, {}
    for line in (0, 1):  # 0: the swing foot's line, 1: the stance foot's
        centres = stance + along[:, None] * direction + (lateral if line == 0 else 0.0)
        level[line], height[line] = _levels(height_m, centres, direction, config)
    stance_height = float(height_m(*stance))
    c, s = math.cosh(remaining_s / tc_s), math.sinh(remaining_s / tc_s)
    pivot = config.plan_pivot_m
    com_pivot = com_m - pivot
    velocity = np.array([com_pivot / tc_s * s + com_velocity_mps * c])
    # the centre of mass at touchdown ahead of the stance foot
    com_abs = np.array([com_pivot * c + com_velocity_mps * tc_s * s + pivot])
    cT, sT = math.cosh(step_time_s / tc_s), math.sinh(step_time_s / tc_s)
    positions = np.zeros((1, 0), dtype=int)  # grid indices of each sequence's footsteps
    last = np.zeros(1, dtype=int)
    cost = np.zeros(1)
    speeds = np.zeros((1, 0))
    nominal_m = speed_mps * step_time_s
    offset = -grid[0]
    for k in range(n):
        candidate = (last[:, None] + steps[None, :]).ravel()
        parent = np.repeat(np.arange(len(last)), len(steps))
        keep = level[k % 2][candidate + offset]
        candidate, parent = candidate[keep], parent[keep]
        if len(candidate) == 0:
            return None
        x0 = com_abs[parent] - candidate * r - pivot  # the centre of mass from the pivot
        v0 = velocity[parent]
        x1 = x0 * cT + v0 * tc_s * sT
        mean_speed = (x1 - x0) / step_time_s
        step_m = (candidate - last[parent]) * r
        # where the regulation puts the foot: the periodic pendulum's footstep half a
        # nominal step ahead of the centre of mass, moved by the speed error at touchdown
        regulated = (com_abs[parent] + 0.5 * nominal_m - pivot
                     + feedback_m_per_mps * (velocity[parent] - speed_mps))  # fmt: skip
        away = candidate * r - regulated
        beyond = np.maximum(np.abs(away) - config.plan_reach_m, 0.0)
        # the speed over the pivot (0: the centre of mass falls back before it)
        over = np.where(x0 < 0.0, np.sqrt(np.maximum(v0**2 - (x0 / tc_s) ** 2, 0.0)), v0)
        slow = np.maximum(config.plan_min_passing_speed_mps - over, 0.0)
        cost = (cost[parent] + config.plan_speed_weight * (mean_speed - speed_mps) ** 2
                + PLAN_SLOW_WEIGHT * slow**2
                + config.plan_step_weight_per_m2 * (step_m - nominal_m) ** 2
                + config.plan_placement_weight_per_m2 * away**2
                + PLAN_BEYOND_REACH_WEIGHT_PER_M2 * beyond**2)  # fmt: skip
        velocity = x0 / tc_s * sT + v0 * cT
        com_abs = x1 + candidate * r + pivot
        positions = np.column_stack([positions[parent], candidate])
        speeds = np.column_stack([speeds[parent], mean_speed])
        last = candidate
        # of the sequences that end on one footstep at about one speed, the cheapest
        bins = np.round(np.clip(velocity - speed_mps, -PLAN_SPEED_SPAN_MPS, PLAN_SPEED_SPAN_MPS)
                        / config.plan_speed_bin_mps)  # fmt: skip
        order = np.lexsort((cost, bins, candidate))
        first = np.ones(len(order), dtype=bool)
        first[1:] = (np.diff(candidate[order]) != 0) | (np.diff(bins[order]) != 0)
        kept = order[first]
        kept = kept[np.argsort(cost[kept], kind="stable")[:PLAN_MAX_SEQUENCES]]
        cost, velocity, com_abs = cost[kept], velocity[kept], com_abs[kept]
        positions, speeds, last = positions[kept], speeds[kept], last[kept]
    cost = cost + config.plan_speed_weight * (velocity - speed_mps) ** 2  # at the plan's end
    best = int(np.argmin(cost))
    chosen = positions[best]
    lines = np.arange(n) % 2
    xy = (stance + (chosen * r)[:, None] * direction
          + np.where(lines[:, None] == 0, lateral, 0.0))  # fmt: skip
    heights = np.array([height[line][i + offset] for line, i in zip(lines, chosen, strict=True)])
    first = level[0]
    i = int(chosen[0]) + offset
    same = first & (np.abs(height[0] - height[0][i]) <= config.level_tolerance_m)
    a = b = i
    while a > 0 and same[a - 1]:
        a -= 1
    while b < len(grid) - 1 and same[b + 1]:
        b += 1
    return FootstepPlan(xy, heights - stance_height, speeds[best],
                        (float((a - i) * r), float((b - i) * r)))
