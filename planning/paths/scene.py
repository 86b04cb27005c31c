"""Planar planning scene shared by the APF and A* planners, and its YAML loader.

Frame: a fixed world frame on the ground, x and y in metres (z up, viewed from above).
"""

from __future__ import annotations

import functools
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from planning.errors import PlanningInputError

Point = tuple[float, float]
Circle = tuple[float, float, float]
Bounds = tuple[float, float, float, float]

_SCENE_KEYS = frozenset({"start", "goal", "obstacles", "robot_radius_m", "bounds"})
_BOUND_KEYS = ("x_min", "x_max", "y_min", "y_max")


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


def load_scene(*, path: str | os.PathLike[str]) -> Scene:
    """Load a scene from a YAML file read with ``yaml.safe_load``.

    Expected layout (metres)::

        start: [0.0, 0.0]
        goal: [5.0, 0.0]
        robot_radius_m: 0.3
        bounds: {x_min: -1.0, x_max: 6.0, y_min: -3.0, y_max: 3.0}
        obstacles:
          - [2.5, 0.0, 0.5]       # x, y, radius
          - {x: 4.0, y: 1.0, r: 0.3}

    Args:
        path: YAML file.

    Returns:
        The validated scene.

    Raises:
        PlanningInputError: If the file cannot be read or parsed, a key is missing or unknown,
            or a value is invalid (see :class:`Scene`).
    """
    file_path = Path(path)
    document = read_scene_yaml(file_path)
    if not isinstance(document, dict):
        raise PlanningInputError(f"scene file {file_path} must hold a mapping, got {document!r}")
    try:
        return load_scene_document(document)
    except PlanningInputError as error:
        raise PlanningInputError(f"scene file {file_path}: {error}") from None


def read_scene_yaml(file_path: Path) -> Any:
    """The YAML document of a scene file (``yaml.safe_load``).

    Raises:
        PlanningInputError: The file cannot be read, or is not YAML (one line naming it).
    """
    try:
        return yaml.safe_load(file_path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as error:
        raise PlanningInputError(f"cannot read scene file {file_path}: {error}") from None
    except yaml.YAMLError as error:
        first = str(error).splitlines()[0]
        raise PlanningInputError(f"scene file {file_path} is not valid YAML: {first}") from None


def load_scene_document(document: dict[str, Any]) -> Scene:
    """A scene from an already parsed YAML mapping (the layout of :func:`load_scene`).

    Raises:
        PlanningInputError: A missing or unknown key, or an invalid value.
    """
    unknown = sorted(set(map(str, document)) - _SCENE_KEYS)
    missing = sorted(_SCENE_KEYS - set(map(str, document)))
    if unknown:
        raise PlanningInputError(f"unknown keys {unknown}")
    if missing:
        raise PlanningInputError(f"missing keys {missing}")
    obstacles = document["obstacles"]
    if obstacles is None:
        obstacles = []
    if not isinstance(obstacles, list):
        raise PlanningInputError(f"obstacles must be a list, got {obstacles!r}")
    bounds = document["bounds"]
    if isinstance(bounds, dict):
        if sorted(map(str, bounds)) != sorted(_BOUND_KEYS):
            raise PlanningInputError(
                f"bounds must have exactly the keys {_BOUND_KEYS}, got {bounds}"
            )
        bounds = [bounds[key] for key in _BOUND_KEYS]
    return Scene(
        start=document["start"],
        goal=document["goal"],
        obstacles=tuple(_obstacle_entry(index, entry) for index, entry in enumerate(obstacles)),
        robot_radius_m=document["robot_radius_m"],
        bounds=bounds,
    )


def _obstacle_entry(index: int, entry: Any) -> Any:
    if isinstance(entry, dict):
        if sorted(map(str, entry)) != ["r", "x", "y"]:
            raise PlanningInputError(f"obstacle {index} must have keys x, y, r; got {entry}")
        return (entry["x"], entry["y"], entry["r"])
    return entry


def _finite(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise PlanningInputError(f"{name} must be a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number):
        raise PlanningInputError(f"{name} must be finite, got {value!r}")
    return number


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
