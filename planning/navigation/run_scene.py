"""Closed-loop run scenes: planning scene, overhead image, ground truth and guidance (YAML).

Frame: the planning world frame of :mod:`planning.paths.scene` (x, y on the ground, metres). Layout
(read with ``yaml.safe_load``; unknown keys are errors)::

    description: a slalom through three poles       # optional
    start: [0.0, 0.0]                               # pelvis start (m)
    goal: [12.0, 0.0]                               # goal (m)
    bounds: {x_min: -1.0, x_max: 13.0, y_min: -1.5, y_max: 1.5}
    robot_radius_m: 0.25                            # pelvis disc (m)
    image:                                          # overhead camera image
      file: slalom.png                              # relative to this YAML file
      metres_per_pixel: 0.015
      origin_m: [-1.0, -1.5]                        # world x, y of the bottom-left corner
      contrast: dark                                # optional: dark, bright or either (default)
      obstacle_rgb: [200, 40, 30]                   # optional: obstacle colour (colour model)
    obstacles:                                      # ground truth: scoring only, never planning
      - [2.0, 0.0, 0.1]                             # x, y, radius (or {x: .., y: .., r: ..})
    speed_mps: 0.6                                  # cruise speed
    timeout_s: 40.0                                 # simulated time limit (s)
    goal_tolerance_m: 0.3                           # optional, default 0.3
    guidance:                                       # optional
      law: apf_plan                                 # apf (default), apf_plan, slalom or
                                                    #   margin_path
      min_forward_speed_mps: 0.6                    # vx clip range, default [0, speed_mps]
      max_forward_speed_mps: 0.6
      max_lateral_speed_mps: 0.15                   # |vy| clip, default 0.15
      slow_down_radius_m: 0.0                       # slow down near the goal (all laws)
      apf:                                          # apf, apf_plan: the APF potential
        attractive_gain_per_s: 1.0                  #   (planning.paths.apf.ApfConfig fields)
        attractive_switch_distance_m: 1.0
        repulsive_gain_m4_per_s: 0.05
        repulsive_influence_m: 1.0
      feedforward_scale: 1.0                        # apf_plan, slalom: tracking gains
      lateral_gain_per_s: 0.5                       #   (planning.navigation.guidance.TrackingGains)
      preview_s: 0.0
      correction_gain_m4_per_s: 0.002
      correction_influence_m: 0.2
      amplitude_m: 0.5                              # slalom: distance of the path from a pole
      first_side: left                              # slalom: pass the first pole on its left
      margins_m: [0.2, 0.15, 0.1, 0.05]             # margin_path: planning.paths.margin_plan
      cross_track_gain_per_s: 0.4                   # margin_path: following gains
      max_turn_rate_radps: 0.5                      #   (guidance.PathFollowingGains,
                                                    #   with preview_s, correction_*)

The laws are those of :mod:`planning.navigation.guidance`; a key of another law is an error. The
``margin_path`` law follows the plan of :mod:`planning.paths.margin_plan` by arc length; its forward
speed range must include 0 (``min_forward_speed_mps`` <= 0), so that the scaled command can walk
the path in every direction. The start and goal are checked against the ground-truth obstacles
here and against the detected ones by :meth:`RunScene.planning_scene`.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from planning.errors import PlanningInputError
from planning.navigation.guidance import GuidanceConfig, PathFollowingGains, TrackingGains
from planning.paths.apf import ApfConfig
from planning.paths.margin_plan import MarginPlanConfig
from planning.paths.scene import Scene, load_scene_document, read_scene_yaml
from planning.perception.calibration import PixelCalibration
from planning.perception.obstacle_detection import DetectedObstacle, DetectionConfig

LAWS = ("apf", "apf_plan", "slalom", "margin_path")
_REQUIRED = ("start", "goal", "bounds", "robot_radius_m", "image", "obstacles", "speed_mps",
             "timeout_s")  # fmt: skip
_OPTIONAL = ("description", "goal_tolerance_m", "guidance")
_IMAGE_KEYS = ("file", "metres_per_pixel", "origin_m")
_IMAGE_OPTIONAL = ("contrast", "obstacle_rgb")
_POTENTIAL_KEYS = ("attractive_gain_per_s", "attractive_switch_distance_m",
                   "repulsive_gain_m4_per_s", "repulsive_influence_m")  # fmt: skip
_TRACKING_KEYS = ("feedforward_scale", "lateral_gain_per_s", "preview_s",
                  "correction_gain_m4_per_s", "correction_influence_m")  # fmt: skip
_SLALOM_KEYS = ("amplitude_m", "first_side")
_FOLLOWING_KEYS = ("cross_track_gain_per_s", "preview_s", "max_turn_rate_radps",
                   "correction_gain_m4_per_s", "correction_influence_m")  # fmt: skip
_MARGIN_KEYS = ("margins_m", *_FOLLOWING_KEYS)
_LAW_KEYS = {
    "apf": ("apf",),
    "apf_plan": ("apf", *_TRACKING_KEYS),
    "slalom": (*_TRACKING_KEYS, *_SLALOM_KEYS),
    "margin_path": _MARGIN_KEYS,
}
_COMMON_KEYS = ("law", "min_forward_speed_mps", "max_forward_speed_mps", "max_lateral_speed_mps",
                "slow_down_radius_m")  # fmt: skip
_GUIDANCE_KEYS = tuple(dict.fromkeys((*_COMMON_KEYS, "apf", *_TRACKING_KEYS,
                                      *_SLALOM_KEYS, *_MARGIN_KEYS)))  # fmt: skip
_SIDES = {"left": 1, "right": -1}


@dataclass(frozen=True)
class SlalomSettings:
    """The slalom law's settings; the course itself is fitted to the detected poles.

    Attributes:
        amplitude_m: Lateral distance of the cosine path from each pole centre (m).
        first_side: +1 passes the first pole on its left (larger y), -1 on its right.
    """

    amplitude_m: float
    first_side: int


@dataclass(frozen=True)
class RunScene:
    """A validated run scene (module docstring).

    Attributes:
        path: The YAML file.
        description: Free text.
        truth: Start, goal, bounds, robot radius and the ground-truth obstacles.
        image_path: The overhead image.
        calibration: Its pixel-to-metre calibration.
        timeout_s: Simulated time limit (s).
        law: ``"apf"``, ``"apf_plan"`` or ``"slalom"`` (:mod:`planning.navigation.guidance`).
        guidance: Guidance parameters (cruise speed, clip ranges, goal tolerance, APF gains);
            the clip range is not yet narrowed to the gait library's.
        tracking: The tracking gains (``apf_plan`` and ``slalom``).
        slalom: The slalom settings, or None for the other laws.
        detection: How the obstacles look in the image (contrast or colour model).
        margin_plan: The margin planner's settings (``margin_path``), or None.
        following: The path-following gains (``margin_path``).
    """

    path: Path
    description: str
    truth: Scene
    image_path: Path
    calibration: PixelCalibration
    timeout_s: float
    law: str
    guidance: GuidanceConfig
    tracking: TrackingGains
    slalom: SlalomSettings | None
    detection: DetectionConfig = DetectionConfig()
    margin_plan: MarginPlanConfig | None = None
    following: PathFollowingGains = field(default_factory=PathFollowingGains)

    def planning_scene(self, detected: Sequence[DetectedObstacle]) -> Scene:
        """The scene the planner sees: the truth's start, goal and bounds, detected obstacles.

        Raises:
            PlanningInputError: The start or goal lies inside a detected obstacle inflated by
                the robot radius.
        """
        truth = self.truth
        try:
            return Scene(
                start=truth.start,
                goal=truth.goal,
                obstacles=tuple((o.x_m, o.y_m, o.radius_m) for o in detected),
                robot_radius_m=truth.robot_radius_m,
                bounds=truth.bounds,
            )
        except PlanningInputError as error:
            raise PlanningInputError(f"with the detected obstacles: {error}") from None


def load_run_scene(path: str | os.PathLike[str]) -> RunScene:
    """Read and validate a run scene (module docstring).

    Raises:
        PlanningInputError: An unreadable or malformed file, a missing or unknown key, or a
            bad value; the message names the file and the value.
    """
    file_path = Path(path)
    document = read_scene_yaml(file_path)
    try:
        return _run_scene(file_path, document)
    except PlanningInputError as error:
        raise PlanningInputError(f"scene file {file_path}: {error}") from None


def _run_scene(file_path: Path, document: Any) -> RunScene:
    _check_keys("the scene", document, _REQUIRED, _OPTIONAL)
    truth = load_scene_document(
        {key: document[key] for key in ("start", "goal", "bounds", "robot_radius_m", "obstacles")}
    )
    if not truth.obstacles:
        raise PlanningInputError("obstacles must list at least one ground-truth obstacle")
    image = document["image"]
    _check_keys("image", image, _IMAGE_KEYS, _IMAGE_OPTIONAL)
    if not isinstance(image["file"], str) or not image["file"]:
        raise PlanningInputError(f"image.file must be a file name, got {image['file']!r}")
    origin = _number_list("image.origin_m", image["origin_m"], 2)
    calibration = PixelCalibration(_number("image.metres_per_pixel", image["metres_per_pixel"]),
                                   (origin[0], origin[1]))  # fmt: skip
    detection = _detection(image)
    speed = _number("speed_mps", document["speed_mps"])
    timeout = _number("timeout_s", document["timeout_s"])
    tolerance = _number("goal_tolerance_m", document.get("goal_tolerance_m", 0.3))
    for name, value in (("speed_mps", speed), ("timeout_s", timeout),
                        ("goal_tolerance_m", tolerance)):  # fmt: skip
        if value <= 0.0:
            raise PlanningInputError(f"{name} must be > 0, got {value}")
    settings = document.get("guidance") or {}
    _check_keys("guidance", settings, (), _GUIDANCE_KEYS)
    law = settings.get("law", "apf")
    if law not in LAWS:
        raise PlanningInputError(f"guidance.law must be one of {list(LAWS)}, got {law!r}")
    misplaced = sorted(set(settings) - {*_COMMON_KEYS, *_LAW_KEYS[law]})
    if misplaced:
        raise PlanningInputError(f"guidance keys {misplaced} do not apply to the {law} law")
    not_numbers = ("law", "first_side", "margins_m", "apf")
    numbers = {key: _number(f"guidance.{key}", settings[key])
               for key in settings if key not in not_numbers}  # fmt: skip
    apf_settings = settings.get("apf") or {}
    _check_keys("guidance.apf", apf_settings, (), _POTENTIAL_KEYS)
    apf = ApfConfig(**{key: _number(f"guidance.apf.{key}", value)
                       for key, value in apf_settings.items()})  # fmt: skip
    low = numbers.pop("min_forward_speed_mps", 0.0)
    high = numbers.pop("max_forward_speed_mps", speed)
    if not low <= speed <= high:
        raise PlanningInputError(
            f"speed_mps {speed} is outside guidance.min/max_forward_speed_mps [{low}, {high}]"
        )
    margin_plan, following, tracking = None, PathFollowingGains(), TrackingGains()
    if law == "margin_path":
        if low > 0.0:
            raise PlanningInputError(
                f"guidance.min_forward_speed_mps must be <= 0 for the margin_path law (it walks "
                f"the path in every direction), got {low}"
            )
        following = PathFollowingGains(**{k: numbers.pop(k) for k in _FOLLOWING_KEYS
                                          if k in numbers})  # fmt: skip
        margins = settings.get("margins_m", list(MarginPlanConfig().margins_m))
        if not isinstance(margins, list):
            raise PlanningInputError(
                f"guidance.margins_m must be a list of numbers, got {margins!r}"
            )
        margin_plan = MarginPlanConfig(
            margins_m=tuple(_number("guidance.margins_m", m) for m in margins)
        )
    else:
        tracking = TrackingGains(**{k: numbers.pop(k) for k in _TRACKING_KEYS if k in numbers})
    slalom = None
    if law == "slalom":
        side = settings.get("first_side", "left")
        if side not in _SIDES:
            raise PlanningInputError(f"guidance.first_side must be left or right, got {side!r}")
        if "amplitude_m" not in numbers:
            raise PlanningInputError("guidance.amplitude_m is required by the slalom law")
        amplitude = numbers.pop("amplitude_m")
        if amplitude <= 0.0:
            raise PlanningInputError(f"guidance.amplitude_m must be > 0, got {amplitude}")
        slalom = SlalomSettings(amplitude, _SIDES[side])
    guidance = GuidanceConfig(
        cruise_speed_mps=speed,
        forward_speed_range_mps=(low, high),
        goal_tolerance_m=tolerance,
        apf=apf,
        **numbers,
    )
    description = document.get("description", "")
    if not isinstance(description, str):
        raise PlanningInputError(f"description must be text, got {description!r}")
    return RunScene(
        path=file_path,
        description=description,
        truth=truth,
        image_path=file_path.parent / image["file"],
        calibration=calibration,
        timeout_s=timeout,
        law=law,
        guidance=guidance,
        tracking=tracking,
        slalom=slalom,
        detection=detection,
        margin_plan=margin_plan,
        following=following,
    )


def _detection(image: dict) -> DetectionConfig:
    """The detector's configuration from the image block's optional look keys."""
    rgb = image.get("obstacle_rgb")
    if rgb is not None and not (
        isinstance(rgb, list) and len(rgb) == 3 and all(type(c) is int for c in rgb)
    ):
        raise PlanningInputError(f"image.obstacle_rgb must be a list of 3 integers, got {rgb!r}")
    try:
        return DetectionConfig(
            contrast=image.get("contrast", "either"),
            obstacle_rgb=None if rgb is None else (rgb[0], rgb[1], rgb[2]),
        )
    except PlanningInputError as error:
        raise PlanningInputError(f"image.{error}") from None


def _check_keys(where: str, mapping: Any, required: Sequence[str], optional: Sequence[str]) -> None:
    if not isinstance(mapping, dict):
        raise PlanningInputError(f"{where} must be a mapping, got {mapping!r}")
    keys = set(map(str, mapping))
    unknown = sorted(keys - set(required) - set(optional))
    missing = [key for key in required if key not in keys]
    if unknown:
        raise PlanningInputError(f"{where} has unknown keys {unknown}")
    if missing:
        raise PlanningInputError(f"{where} is missing keys {missing}")


def _number(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise PlanningInputError(f"{name} must be a number, got {value!r}")
    if not math.isfinite(value):
        raise PlanningInputError(f"{name} must be finite, got {value!r}")
    return float(value)


def _number_list(name: str, value: Any, count: int) -> list[float]:
    if not isinstance(value, list) or len(value) != count:
        raise PlanningInputError(f"{name} must be a list of {count} numbers, got {value!r}")
    return [_number(name, item) for item in value]


def obstacle_array(obstacles: Sequence[DetectedObstacle]) -> np.ndarray:
    """Detected obstacles as an (M, 3) array: x, y, radius (m)."""
    return np.array([(o.x_m, o.y_m, o.radius_m) for o in obstacles], dtype=float).reshape(-1, 3)
