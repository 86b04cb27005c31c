"""Scenes for planner tests and comparisons: two APF traps and seeded random scenes.

All coordinates are in the world frame, in metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from planning.paths.scene import Circle, Scene


def blocked_line_scene() -> Scene:
    """One obstacle exactly on the start-goal line.

    By symmetry the repulsion has no sideways component on that line, so plain gradient
    descent stops at the saddle point in front of the obstacle.
    """
    return Scene(
        start=(0.0, 0.0),
        goal=(8.0, 0.0),
        obstacles=((4.0, 0.0, 1.0),),
        robot_radius_m=0.25,
        bounds=(-2.0, 10.0, -5.0, 5.0),
    )


def u_pocket_scene() -> Scene:
    """A U-shaped pocket of overlapping circles that opens towards the start.

    The goal is behind the base of the U, so the attraction pulls the robot into the pocket,
    where attraction and repulsion balance at a true local minimum.
    """
    return Scene(
        start=(0.0, 0.3),
        goal=(8.0, 0.0),
        obstacles=u_pocket_circles(
            centre_m=(4.0, 0.0), heading_rad=0.0, depth_m=2.5, width_m=3.0, radius_m=0.35
        ),
        robot_radius_m=0.25,
        bounds=(-2.0, 10.0, -5.0, 5.0),
    )


def enclosed_goal_scene() -> Scene:
    """The goal inside a closed ring of 16 poles: no planner can reach it."""
    ring = tuple(
        (5.0 + 1.5 * math.cos(a), 1.5 * math.sin(a), 0.4)
        for a in np.linspace(0, 2 * np.pi, 17)[:-1]
    )
    return Scene(
        start=(0.0, 0.0),
        goal=(5.0, 0.0),
        obstacles=ring,
        robot_radius_m=0.25,
        bounds=(-2.0, 8.0, -4.0, 4.0),
    )


def u_pocket_circles(
    *,
    centre_m: tuple[float, float],
    heading_rad: float,
    depth_m: float,
    width_m: float,
    radius_m: float,
) -> tuple[Circle, ...]:
    """Circles along a U whose base is centred at ``centre_m``.

    Args:
        centre_m: Centre of the base of the U (metres).
        heading_rad: Direction from the opening to the base (radians, world frame).
        depth_m: Length of the two arms (metres).
        width_m: Distance between the arm centre lines (metres).
        radius_m: Circle radius; circles are spaced by ``radius_m`` so they overlap (metres).

    Returns:
        The circles as (x, y, r).
    """
    spacing = radius_m
    half = 0.5 * width_m
    base = [(0.0, y) for y in np.linspace(-half, half, max(2, math.ceil(width_m / spacing) + 1))]
    arm_x = np.linspace(-depth_m, 0.0, max(2, math.ceil(depth_m / spacing) + 1))[:-1]
    arms = [(x, side * half) for side in (-1.0, 1.0) for x in arm_x]
    cos_h, sin_h = math.cos(heading_rad), math.sin(heading_rad)
    return tuple(
        (
            float(centre_m[0] + cos_h * x - sin_h * y),
            float(centre_m[1] + sin_h * x + cos_h * y),
            float(radius_m),
        )
        for x, y in base + arms
    )


@dataclass(frozen=True)
class RandomSceneConfig:
    """Distribution of random scenes in a square workspace [0, size] x [0, size].

    Attributes:
        size_m: Side of the square workspace (m).
        robot_radius_m: Robot disc radius (m).
        obstacle_count_range: Inclusive range of the number of scattered circles.
        obstacle_radius_range_m: Range of scattered circle radii (m).
        border_margin_m: Free strip along the workspace border (m), so that every obstacle
            can be passed inside the bounds.
        endpoint_clearance_m: Minimum gap between the robot at start or goal and any obstacle (m).
        pocket_probability: Chance that a scene also holds a U-shaped pocket between start and
            goal that opens towards the start (an APF trap).
    """

    size_m: float = 10.0
    robot_radius_m: float = 0.25
    obstacle_count_range: tuple[int, int] = (3, 9)
    obstacle_radius_range_m: tuple[float, float] = (0.2, 0.8)
    border_margin_m: float = 1.2
    endpoint_clearance_m: float = 0.3
    pocket_probability: float = 0.3


def random_scene(rng: np.random.Generator, config: RandomSceneConfig | None = None) -> Scene:
    """Draw one scene; start on the left edge strip, goal on the right edge strip.

    The scene is not checked for reachability; callers that need a solvable scene keep
    drawing until their reference planner succeeds.

    Args:
        rng: Seeded generator; the same state gives the same scene.
        config: Scene distribution; defaults to ``RandomSceneConfig()``.
    """
    config = config or RandomSceneConfig()
    size = config.size_m
    start = (float(rng.uniform(0.3, 1.0)), float(rng.uniform(1.0, size - 1.0)))
    goal = (float(rng.uniform(size - 1.0, size - 0.3)), float(rng.uniform(1.0, size - 1.0)))
    circles: list[Circle] = []
    if rng.uniform() < config.pocket_probability:
        circles.extend(_random_pocket(rng, start, goal, config))
    low, high = config.obstacle_radius_range_m
    count = int(rng.integers(config.obstacle_count_range[0], config.obstacle_count_range[1] + 1))
    for _ in range(count):
        radius = float(rng.uniform(low, high))
        edge = config.border_margin_m + radius
        centre = rng.uniform(edge, size - edge, size=2)
        circles.append((float(centre[0]), float(centre[1]), radius))
    free = [c for c in circles if _clear_of(c, (start, goal), config)]
    return Scene(
        start=start,
        goal=goal,
        obstacles=tuple(free),
        robot_radius_m=config.robot_radius_m,
        bounds=(0.0, size, 0.0, size),
    )


def _random_pocket(
    rng: np.random.Generator,
    start: tuple[float, float],
    goal: tuple[float, float],
    config: RandomSceneConfig,
) -> tuple[Circle, ...]:
    start_a, goal_a = np.asarray(start), np.asarray(goal)
    heading = math.atan2(goal_a[1] - start_a[1], goal_a[0] - start_a[0])
    heading += float(rng.uniform(-0.4, 0.4))
    width = float(rng.uniform(1.6, 2.6))
    depth = float(rng.uniform(1.2, 2.2))
    centre = start_a + float(rng.uniform(0.55, 0.7)) * (goal_a - start_a)
    circles = u_pocket_circles(
        centre_m=(float(centre[0]), float(centre[1])),
        heading_rad=heading,
        depth_m=depth,
        width_m=width,
        radius_m=float(rng.uniform(0.25, 0.4)),
    )
    inside = all(
        config.border_margin_m + r <= v <= config.size_m - config.border_margin_m - r
        for x, y, r in circles
        for v in (x, y)
    )
    return circles if inside else ()


def _clear_of(
    circle: Circle, points: tuple[tuple[float, float], ...], config: RandomSceneConfig
) -> bool:
    x, y, r = circle
    limit = r + config.robot_radius_m + config.endpoint_clearance_m
    return all(math.hypot(px - x, py - y) > limit for px, py in points)
