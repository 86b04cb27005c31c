"""Planar planning scene shared by the APF and A* planners, and its YAML file (:class:`SceneFile`).

Frame: a fixed world frame on the ground, x and y in metres (z up, viewed from above).
"""

from __future__ import annotations

import functools
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from common.config import check_number, load_config
from planning.errors import PlanningInputError

Point = tuple[float, float]
Circle = tuple[float, float, float]
Bounds = tuple[float, float, float, float]


@dataclass(frozen=True)
class Scene:
    """Start, goal and circular obstacles in the world frame.

    Attributes:
        start: Start position (x, y) in metres.
        goal: Goal position (x, y) in metres.
        obstacles: Circular obstacles as (centre x, centre y, radius), metres.
        robot_radius_m: Radius of the disc that bounds the robot footprint, metres.
        bounds: Workspace rectangle (x_min, x_max, y_min, y_max) in metres.

    Raises:
        PlanningInputError: On a non-finite number, a non-positive obstacle radius, a negative
            robot radius, empty bounds, or a start or goal outside the bounds or inside an
            obstacle inflated by the robot radius.
    """

    start: Point
    goal: Point
    obstacles: tuple[Circle, ...]
    robot_radius_m: float
    bounds: Bounds

    def __post_init__(self) -> None:
        object.__setattr__(self, "start", _point("start", self.start))
        object.__setattr__(self, "goal", _point("goal", self.goal))
        object.__setattr__(self, "obstacles", _circles(self.obstacles))
        object.__setattr__(self, "robot_radius_m", _finite("robot_radius_m", self.robot_radius_m))
        object.__setattr__(self, "bounds", _bounds(self.bounds))
        if self.robot_radius_m < 0.0:
            raise PlanningInputError(f"robot_radius_m must be >= 0, got {self.robot_radius_m}")
        for name in ("start", "goal"):
            self._check_free(name, getattr(self, name))

    @functools.cached_property
    def obstacle_array(self) -> np.ndarray:
        """Read-only float array of shape (N, 3): centre x, centre y, radius (metres)."""
        array = np.asarray(self.obstacles, dtype=float).reshape(-1, 3)
        array.flags.writeable = False
        return array

    def _check_free(self, name: str, point: Point) -> None:
        x_min, x_max, y_min, y_max = self.bounds
        if not (x_min <= point[0] <= x_max and y_min <= point[1] <= y_max):
            raise PlanningInputError(f"{name} {point} is outside the bounds {self.bounds}")
        for index, (cx, cy, radius) in enumerate(self.obstacles):
            gap_m = math.hypot(point[0] - cx, point[1] - cy) - radius - self.robot_radius_m
            if gap_m <= 0.0:
                raise PlanningInputError(
                    f"{name} {point} is inside obstacle {index} (x={cx}, y={cy}, r={radius}) "
                    f"inflated by the robot radius {self.robot_radius_m} m"
                )


@dataclass(frozen=True)
class SceneBounds:
    """The workspace rectangle of a scene file (metres, world frame)."""

    x_min: float
    x_max: float
    y_min: float
    y_max: float


@dataclass(frozen=True)
class SceneFile:
    """A scene file: its keys are these fields (read with ``yaml_load_typed``), metres::

        start: [0.0, 0.0]
        goal: [5.0, 0.0]
        robot_radius_m: 0.3
        bounds: {x_min: -1.0, x_max: 6.0, y_min: -3.0, y_max: 3.0}
        obstacles:
          - [2.5, 0.0, 0.5]       # x, y, radius

    Attributes:
        start, goal, robot_radius_m, obstacles: as in :class:`Scene`.
        bounds: The workspace rectangle.
        scene: The validated :class:`Scene` (built on construction).
    """

    start: tuple[float, ...]
    goal: tuple[float, ...]
    robot_radius_m: float
    bounds: SceneBounds
    obstacles: tuple[tuple[float, ...], ...]
    scene: Scene = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        box = self.bounds
        scene = Scene(start=self.start, goal=self.goal, obstacles=self.obstacles,
                      robot_radius_m=self.robot_radius_m,
                      bounds=(box.x_min, box.x_max, box.y_min, box.y_max))  # fmt: skip
        object.__setattr__(self, "scene", scene)


def load_scene(*, path: str | os.PathLike[str], allow_unknown: bool = False) -> Scene:
    """Load a scene from a YAML file (:class:`SceneFile`, UTF-8).

    Args:
        path: YAML file.
        allow_unknown: Ignore keys that are not a scene's (to read the scene of a larger file,
            e.g. a run scene); those it has are still checked.

    Returns:
        The validated scene.

    Raises:
        PlanningInputError: If the file cannot be read or parsed, a key is missing or unknown,
            or a value is invalid (see :class:`Scene`); one line naming the file.
    """
    return load_config(SceneFile, path=path, error=PlanningInputError, what="scene file",
                       allow_unknown=allow_unknown).scene  # fmt: skip


def _finite(name: str, value: Any) -> float:
    if isinstance(value, (np.integer, np.floating)):
        value = float(value)
    return check_number(name, value, positive=None, error=PlanningInputError)


def _numbers(name: str, value: Any, count: int) -> tuple[float, ...]:
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
        raise PlanningInputError(f"{name} must be a sequence of {count} numbers, got {value!r}")
    if len(value) != count:
        raise PlanningInputError(f"{name} must have {count} numbers, got {value!r}")
    return tuple(_finite(name, item) for item in value)


def _point(name: str, value: Any) -> Point:
    x, y = _numbers(name, value, 2)
    return (x, y)


def _circles(value: Any) -> tuple[Circle, ...]:
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
        raise PlanningInputError(f"obstacles must be a sequence of (x, y, r), got {value!r}")
    circles = []
    for index, entry in enumerate(value):
        x, y, radius = _numbers(f"obstacle {index}", entry, 3)
        if radius <= 0.0:
            raise PlanningInputError(f"obstacle {index} radius must be > 0, got {radius}")
        circles.append((x, y, radius))
    return tuple(circles)


def _bounds(value: Any) -> Bounds:
    x_min, x_max, y_min, y_max = _numbers("bounds", value, 4)
    if not (x_min < x_max and y_min < y_max):
        raise PlanningInputError(
            f"bounds must satisfy x_min < x_max and y_min < y_max, got {tuple(value)}"
        )
    return (x_min, x_max, y_min, y_max)
