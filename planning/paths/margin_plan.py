"""Shortest path that keeps a safety margin from the obstacles: the crowded-field planner.

Frame and units: the scene's world frame, metres. The planner grows every obstacle of the
scene (for the closed loop: the obstacles detected in the image, never the ground truth) by
the robot radius plus a margin and takes the exact shortest path around the grown discs
(:func:`planning.paths.shortest_path.shortest_path`, the tangent visibility graph). Such a path is
a chain of straight tangent segments and arcs of the grown circles, so its heading is
continuous and its curvature is at most ``1 / (r + robot radius + margin)`` for the smallest
obstacle radius r it wraps: a path a walking controller can follow at a speed bounded by its
turn rate. Its gap to every obstacle is the margin, which absorbs the tracking error of the
walk and the detection error of the obstacles.

The margins are tried in the given order (largest first); a smaller one is used only when the
larger leaves no path inside the scene bounds or puts the start or goal inside a grown disc,
and every refused margin is reported with its reason in :attr:`MarginPlan.refused`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from planning.errors import NoPathError, PlanningInputError
from planning.paths.path_geometry import min_clearance_m
from planning.paths.scene import Scene
from planning.paths.shortest_path import ExactPathConfig, shortest_path


@dataclass(frozen=True)
class MarginPlanConfig:
    """Settings of :func:`plan_with_margin`.

    Attributes:
        margins_m: Gaps to keep between the robot disc and every obstacle, tried in this
            (strictly decreasing) order; each >= 0 (m).
        arc_step_rad: Angular spacing of the points that sample the arcs of the path
            (radians); fine enough that the polyline's heading changes by at most this much
            at a vertex.
    """

    margins_m: tuple[float, ...] = (0.2, 0.15, 0.1, 0.05)
    arc_step_rad: float = math.radians(1.0)

    def __post_init__(self) -> None:
        margins = tuple(self.margins_m)
        if not margins:
            raise PlanningInputError("margins_m must list at least one margin")
        for margin in margins:
            if isinstance(margin, bool) or not isinstance(margin, (int, float)):
                raise PlanningInputError(f"margins_m must be numbers, got {margin!r}")
            if not (math.isfinite(margin) and margin >= 0.0):
                raise PlanningInputError(f"margins_m must be finite and >= 0, got {margin}")
        if any(b >= a for a, b in zip(margins[:-1], margins[1:], strict=True)):
            raise PlanningInputError(f"margins_m must be strictly decreasing, got {list(margins)}")
        if not (math.isfinite(self.arc_step_rad) and 0.0 < self.arc_step_rad <= math.pi / 4):
            raise PlanningInputError(f"arc_step_rad must be in (0, pi/4], got {self.arc_step_rad}")
        object.__setattr__(self, "margins_m", tuple(float(m) for m in margins))


@dataclass(frozen=True)
class MarginPlan:
    """Outcome of :func:`plan_with_margin`.

    Attributes:
        path_m: Waypoints (N, 2) from the start to the goal, world frame (m).
        length_m: Path length (m).
        margin_m: The margin the path keeps (the first of the config's margins that gave a
            path) (m).
        clearance_m: Smallest gap between the robot disc along the path and the scene's
            obstacles (m): the margin less at most the sagitta ``R (1 - cos(arc_step / 2))``
            by which a chord of a sampled arc of grown radius R cuts into it.
        refused: (margin in m, reason) of every larger margin that gave no path.
    """

    path_m: np.ndarray
    length_m: float
    margin_m: float
    clearance_m: float
    refused: tuple[tuple[float, str], ...]


def plan_with_margin(scene: Scene, config: MarginPlanConfig | None = None) -> MarginPlan:
    """The shortest path around ``scene``'s obstacles grown by the robot radius and a margin.

    Args:
        scene: Start, goal, bounds, obstacles and robot radius.
        config: The margins to try and the arc sampling.

    Returns:
        The plan with the largest margin that gives a path inside the bounds.

    Raises:
        NoPathError: No margin of the config gives a path inside the bounds; the message
            lists each margin's reason.
    """
    config = config or MarginPlanConfig()
    exact = ExactPathConfig(arc_step_rad=config.arc_step_rad)
    refused: list[tuple[float, str]] = []
    for margin_m in config.margins_m:
        try:
            grown = Scene(
                start=scene.start,
                goal=scene.goal,
                obstacles=scene.obstacles,
                robot_radius_m=scene.robot_radius_m + margin_m,
                bounds=scene.bounds,
            )
        except PlanningInputError as error:  # the start or goal within the margin
            refused.append((margin_m, str(error)))
            continue
        try:
            path = shortest_path(grown, config=exact)
        except NoPathError as error:
            refused.append((margin_m, str(error)))
            continue
        if not path.within_bounds:
            refused.append((margin_m, "the shortest path leaves the scene bounds"))
            continue
        clearance_m = min_clearance_m(path.path_m, scene.obstacle_array, scene.robot_radius_m)
        return MarginPlan(path.path_m, path.length_m, margin_m, clearance_m, tuple(refused))
    reasons = "; ".join(f"margin {m} m: {reason}" for m, reason in refused)
    raise NoPathError(f"no path keeps any of the margins {list(config.margins_m)} m ({reasons})")
