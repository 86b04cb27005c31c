"""Closed-loop run scenes: planning scene, overhead image, ground truth and guidance (YAML).

Frame: the planning world frame of :mod:`planning.paths.scene` (x, y on the ground, metres). Layout
(:class:`RunSceneFile`, read with ``yaml_load_typed``: the keys are its field names and those of
its sections; unknown keys and values of the wrong type are errors)::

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
      - [2.0, 0.0, 0.1]                             # x, y, radius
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

import os
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

import numpy as np

from common.config import load_config
from planning.errors import PlanningInputError, require_numbers
from planning.navigation.guidance import GuidanceConfig, PathFollowingGains, TrackingGains
from planning.paths.apf import ApfConfig
from planning.paths.margin_plan import MarginPlanConfig
from planning.paths.scene import Scene, SceneFile
from planning.perception.calibration import PixelCalibration
from planning.perception.obstacle_detection import DetectedObstacle, DetectionConfig

LAWS = ("apf", "apf_plan", "slalom", "margin_path")
_TRACKING_KEYS = tuple(f.name for f in fields(TrackingGains))
_FOLLOWING_KEYS = tuple(f.name for f in fields(PathFollowingGains))
_LAW_KEYS = {
    "apf": ("apf",),
    "apf_plan": ("apf", *_TRACKING_KEYS),
    "slalom": (*_TRACKING_KEYS, "amplitude_m", "first_side"),
    "margin_path": ("margins_m", *_FOLLOWING_KEYS),
}
_COMMON_KEYS = ("law", "min_forward_speed_mps", "max_forward_speed_mps", "max_lateral_speed_mps",
                "slow_down_radius_m")  # fmt: skip
_SIDES = {"left": 1, "right": -1}


@dataclass(frozen=True)
class ImageSettings:
    """The ``image`` section: the overhead camera image and how its obstacles look.

    Attributes:
        file: The image file, relative to the scene file.
        metres_per_pixel: Pixel size on the ground (m).
        origin_m: World x, y of the image's bottom-left corner (m).
        contrast: ``dark``, ``bright`` or ``either`` (:class:`DetectionConfig`).
        obstacle_rgb: The obstacles' colour (a colour model), or None.
    """

    file: str
    metres_per_pixel: float
    origin_m: tuple[float, ...]
    contrast: str = "either"
    obstacle_rgb: tuple[int, ...] | None = None

    def __post_init__(self) -> None:
        if not self.file:
            raise PlanningInputError(f"image.file must be a file name, got {self.file!r}")
        rgb = self.obstacle_rgb
        if rgb is not None and len(rgb) != 3:
            raise PlanningInputError(
                f"image.obstacle_rgb must be a list of 3 integers, got {rgb!r}"
            )

    def calibration(self) -> PixelCalibration:
        """The image's pixel-to-metre calibration."""
        return PixelCalibration(self.metres_per_pixel, self.origin_m)

    def detection(self) -> DetectionConfig:
        """The detector's configuration from the look keys."""
        try:
            return DetectionConfig(contrast=self.contrast, obstacle_rgb=self.obstacle_rgb)
        except PlanningInputError as error:
            raise PlanningInputError(f"image.{error}") from None


@dataclass(frozen=True)
class ApfPotential:
    """``guidance.apf``: the APF potential's gains (:class:`planning.paths.apf.ApfConfig`
    fields; None keeps its default)."""

    attractive_gain_per_s: float | None = None
    attractive_switch_distance_m: float | None = None
    repulsive_gain_m4_per_s: float | None = None
    repulsive_influence_m: float | None = None

    def config(self) -> ApfConfig:
        return ApfConfig(**{key: value for key, value in asdict(self).items() if value is not None})


@dataclass(frozen=True)
class GuidanceSettings:
    """The ``guidance`` section (module docstring); a key left out (None) takes its default,
    a key of another law is an error.

    Attributes:
        law: ``apf``, ``apf_plan``, ``slalom`` or ``margin_path``.
        min_forward_speed_mps, max_forward_speed_mps: The vx clip range (default
            ``[0, speed_mps]``).
        max_lateral_speed_mps, slow_down_radius_m: :class:`GuidanceConfig` fields.
        apf: The APF potential (``apf``, ``apf_plan``).
        feedforward_scale, lateral_gain_per_s, preview_s, correction_gain_m4_per_s,
            correction_influence_m: :class:`TrackingGains` (``apf_plan``, ``slalom``) or, with
            ``preview_s`` and ``correction_*``, :class:`PathFollowingGains` (``margin_path``).
        amplitude_m: The slalom's distance of the path from a pole (m), required by it.
        first_side: The slalom passes the first pole on its ``left`` (default) or ``right``.
        margins_m: The margin planner's margins (``margin_path``, :class:`MarginPlanConfig`).
        cross_track_gain_per_s, max_turn_rate_radps: :class:`PathFollowingGains`.
    """

    law: str = "apf"
    min_forward_speed_mps: float | None = None
    max_forward_speed_mps: float | None = None
    max_lateral_speed_mps: float | None = None
    slow_down_radius_m: float | None = None
    apf: ApfPotential | None = None
    feedforward_scale: float | None = None
    lateral_gain_per_s: float | None = None
    preview_s: float | None = None
    correction_gain_m4_per_s: float | None = None
    correction_influence_m: float | None = None
    amplitude_m: float | None = None
    first_side: str | None = None
    margins_m: tuple[float, ...] | None = None
    cross_track_gain_per_s: float | None = None
    max_turn_rate_radps: float | None = None

    def __post_init__(self) -> None:
        if self.law not in LAWS:
            raise PlanningInputError(f"guidance.law must be one of {list(LAWS)}, got {self.law!r}")
        misplaced = sorted(set(self.given()) - {*_COMMON_KEYS, *_LAW_KEYS[self.law]})
        if misplaced:
            raise PlanningInputError(
                f"guidance keys {misplaced} do not apply to the {self.law} law"
            )
        if self.first_side is not None and self.first_side not in _SIDES:
            raise PlanningInputError(
                f"guidance.first_side must be left or right, got {self.first_side!r}"
            )
        if self.law == "slalom" and self.amplitude_m is None:
            raise PlanningInputError("guidance.amplitude_m is required by the slalom law")
        if self.amplitude_m is not None:
            require_numbers(self, ["amplitude_m"], positive=True, where="guidance")

    def given(self, names: Sequence[str] | None = None) -> dict:
        """The keys given (not None) among ``names`` (default all), with their values."""
        names = [f.name for f in fields(self)] if names is None else names
        return {name: getattr(self, name) for name in names if getattr(self, name) is not None}


@dataclass(frozen=True)
class RunSceneFile(SceneFile):
    """A run scene file (module docstring): a scene file's keys and these.

    Attributes:
        image: The overhead image.
        speed_mps: Cruise speed (m/s).
        timeout_s: Simulated time limit (s).
        description: Free text.
        goal_tolerance_m: Distance from the goal that counts as reached (m).
        guidance: The guidance law and its parameters.
    """

    image: ImageSettings
    speed_mps: float
    timeout_s: float
    description: str = ""
    goal_tolerance_m: float = 0.3
    guidance: GuidanceSettings = field(default_factory=GuidanceSettings)

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.obstacles:
            raise PlanningInputError("obstacles must list at least one ground-truth obstacle")
        require_numbers(self, ("speed_mps", "timeout_s", "goal_tolerance_m"), positive=True,
                        where="")  # fmt: skip

    def run_scene(self, path: Path) -> RunScene:
        """The :class:`RunScene` of this file at ``path``.

        Raises:
            PlanningInputError: A value the guidance, the calibration or the detector refuse.
        """
        settings, speed = self.guidance, self.speed_mps
        law = settings.law
        low = settings.given(["min_forward_speed_mps"]).get("min_forward_speed_mps", 0.0)
        high = settings.given(["max_forward_speed_mps"]).get("max_forward_speed_mps", speed)
        if not low <= speed <= high:
            raise PlanningInputError(
                f"speed_mps {speed} is outside guidance.min/max_forward_speed_mps [{low}, {high}]"
            )
        margin_plan, following, tracking = None, PathFollowingGains(), TrackingGains()
        if law == "margin_path":
            if low > 0.0:
                raise PlanningInputError(
                    f"guidance.min_forward_speed_mps must be <= 0 for the margin_path law (it "
                    f"walks the path in every direction), got {low}"
                )
            following = PathFollowingGains(**settings.given(_FOLLOWING_KEYS))
            margins = settings.margins_m
            margin_plan = MarginPlanConfig() if margins is None else MarginPlanConfig(margins)
        else:
            tracking = TrackingGains(**settings.given(_TRACKING_KEYS))
        slalom = None
        if law == "slalom":
            side = _SIDES[settings.first_side or "left"]
            slalom = SlalomSettings(float(settings.amplitude_m), side)
        guidance = GuidanceConfig(
            cruise_speed_mps=speed,
            forward_speed_range_mps=(low, high),
            goal_tolerance_m=self.goal_tolerance_m,
            apf=(settings.apf or ApfPotential()).config(),
            **settings.given(["max_lateral_speed_mps", "slow_down_radius_m"]),
        )
        return RunScene(
            path=path,
            description=self.description,
            truth=self.scene,
            image_path=path.parent / self.image.file,
            calibration=self.image.calibration(),
            timeout_s=self.timeout_s,
            law=law,
            guidance=guidance,
            tracking=tracking,
            slalom=slalom,
            detection=self.image.detection(),
            margin_plan=margin_plan,
            following=following,
        )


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
    """Read and validate a run scene (:class:`RunSceneFile`, UTF-8).

    Raises:
        PlanningInputError: An unreadable or malformed file, a missing or unknown key, a
            value of the wrong type, or a bad value; the message names the file and the value.
    """
    file_path = Path(path)
    document = load_config(RunSceneFile, path=file_path, error=PlanningInputError,
                           what="scene file")  # fmt: skip
    try:
        return document.run_scene(file_path)
    except PlanningInputError as error:
        raise PlanningInputError(f"scene file {file_path}: {error}") from None


def obstacle_array(obstacles: Sequence[DetectedObstacle]) -> np.ndarray:
    """Detected obstacles as an (M, 3) array: x, y, radius (m)."""
    return np.array([(o.x_m, o.y_m, o.radius_m) for o in obstacles], dtype=float).reshape(-1, 3)
