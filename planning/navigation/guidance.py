"""Reactive guidance: a walking command from the robot's planar position and heading.

Frames and units: positions and world velocities are in the planning world frame (x, y on the
ground, z up; metres, m/s). A command is in the robot's *heading frame* (x forward, y left;
m/s) with a yaw rate (rad/s, counter-clockwise). The heading is held: the yaw rate is 0 (the
walking controller keeps the heading it started with), and the world velocity is rotated into
the heading frame by the measured yaw.

Four laws, all evaluated afresh at every sample of the run from the current state:

* **apf** (:func:`apf_velocity_W`, reactive): the descent direction ``-grad U / |grad U|`` of
  the potential of :mod:`planning.paths.apf` (conic-quadratic attraction to the goal, repulsion from
  the obstacles detected in the image) at the robot's position, times the cruise speed;
  slowed linearly within ``slow_down_radius_m`` of the goal and zero within
  ``goal_tolerance_m``.
* **apf_plan** and **slalom** (:func:`tracking_velocity_W`): a constant forward speed vx and a
  lateral velocity that tracks a reference path y_ref(x) (a :class:`LateralReference`),
  ``vy = c_ff vx dy_ref/dx + k_y (y_ref(x') - y)`` with both terms read a preview distance
  ahead, ``x' = x + vx T_p``, plus the lateral part of the APF repulsion of the detected
  obstacles (its own small gain and influence) as a correction (vx is left to the goal
  approach below, so a pole does not stop or reverse the walk). For ``apf_plan`` the
  reference is the path the APF planner (:func:`planning.paths.apf.plan_apf`, with its local-minimum
  escape) plans offline around the detected obstacles (:class:`PathReference`). For
  ``slalom`` it is the gait-library paper's slalom through a row of poles at spacing s
  (:class:`SlalomCourse`): the cosine path that passes each pole at distance A on alternate
  sides, whose feed-forward is the paper's law
  ``vy = vx * A * pi / s * cos(pi * (x - x_0) / s)`` (x_0 half a spacing before the first
  pole). The walking controller's lateral response is neither exact nor instantaneous
  (docs/benchmarks.md, "Closed-loop planning"), hence the feed-forward scale c_ff, the
  position feedback k_y and the preview T_p. Near the goal vx falls with the x distance left
  to the goal's x (:func:`goal_approach_factor`, within ``slow_down_radius_m``) and turns
  backward past it, and at or past the goal's x the lateral reference is the goal's y, so a
  robot that comes up beside the goal stops and closes on it instead of walking on.

* **margin_path** (:func:`path_following_velocity_W`): a path followed by arc length in any
  direction (an :class:`ArcLengthPath`, the shortest path that keeps a margin from the detected
  obstacles, :mod:`planning.paths.margin_plan`): a speed along the path's tangent read a preview
  ahead, slowed where the path bends (a bound on the rate at which the commanded direction
  turns) and over the last stretch before the goal, a pull toward the nearest point of the
  path, and the part of the APF repulsion of the detected obstacles normal to the path. The
  path need not be monotone in x: it may turn sideways or back.

:func:`heading_command` then rotates the world velocity into the heading frame and clips vx to
``forward_speed_range_mps`` (the gait library's range, or the part of it the controller walks
well) and vy to ``+-max_lateral_speed_mps``; for ``margin_path``,
:func:`scaled_heading_command` scales the whole velocity into those ranges instead, keeping
its direction, so that a sideways stretch of the path is walked slower rather than cut across.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from cassie_model.coordinates import heading_rotation
from common.velocity_command import VelocityCommand
from planning.errors import PlanningInputError, require_numbers
from planning.paths.apf import ApfConfig, attractive_gradient, obstacle_gaps_m, repulsive_descent
from planning.paths.path_geometry import (
    as_path,
    cumulative_lengths_m,
    project_onto_path,
    vertex_curvatures_per_m,
)


@dataclass(frozen=True)
class GuidanceConfig:
    """Parameters shared by both laws.

    Attributes:
        cruise_speed_mps: Speed away from the goal (m/s); the slalom's constant vx.
        forward_speed_range_mps: Clip range of the forward command vx (m/s).
        max_lateral_speed_mps: Clip bound of the lateral command |vy| (m/s).
        goal_tolerance_m: Within this distance of the goal the command is zero (m).
        slow_down_radius_m: The APF speed falls linearly to 0 at the goal within this
            distance; 0 keeps the cruise speed up to the goal tolerance. The tracking laws'
            forward speed falls linearly to 0 at the goal's x within this x distance (at
            least the goal tolerance) and turns backward past it
            (:func:`goal_approach_factor`) (m).
        apf: The potential field of the ``apf`` law and of the ``apf_plan`` law's planner
            (attraction zeta and d*, repulsion eta and Q*; :class:`planning.paths.apf.ApfConfig`).
        min_gap_m: The repulsion is evaluated at no smaller gap than this, so a robot that
            touches an obstacle still gets a finite command (m).
    """

    cruise_speed_mps: float = 0.6
    forward_speed_range_mps: tuple[float, float] = (0.0, 1.0)
    max_lateral_speed_mps: float = 0.15
    goal_tolerance_m: float = 0.3
    slow_down_radius_m: float = 0.0
    apf: ApfConfig = field(default_factory=ApfConfig)
    min_gap_m: float = 0.02

    def __post_init__(self) -> None:
        low, high = (float(v) for v in self.forward_speed_range_mps)
        if not (math.isfinite(low) and math.isfinite(high) and low <= high):
            raise PlanningInputError(
                f"forward_speed_range_mps must be (low, high) with low <= high, "
                f"got {self.forward_speed_range_mps}"
            )
        positive = ("cruise_speed_mps", "max_lateral_speed_mps", "goal_tolerance_m", "min_gap_m")
        require_numbers(self, positive, positive=True)
        require_numbers(self, ["slow_down_radius_m"], positive=False)


@dataclass(frozen=True)
class TrackingGains:
    """Gains of the reference-tracking laws (``apf_plan``, ``slalom``).

    Attributes:
        feedforward_scale: c_ff, the factor on the reference's slope feed-forward (1 is the
            paper's slalom law).
        lateral_gain_per_s: k_y of the lateral position feedback (1/s).
        preview_s: The reference is read this far ahead, at ``x + vx * preview_s``, to make
            up for the lag of the walking controller's lateral response (s).
        correction_gain_m4_per_s: eta of the APF repulsion whose lateral part is added as a
            correction (m^4/s).
        correction_influence_m: Q* of that repulsion (m).
    """

    feedforward_scale: float = 1.0
    lateral_gain_per_s: float = 0.5
    preview_s: float = 0.0
    correction_gain_m4_per_s: float = 0.002
    correction_influence_m: float = 0.2

    def __post_init__(self) -> None:
        names = ("feedforward_scale", "lateral_gain_per_s", "preview_s", "correction_gain_m4_per_s")
        require_numbers(self, names, positive=False)
        require_numbers(self, ["correction_influence_m"], positive=True)


@dataclass(frozen=True)
class PathFollowingGains:
    """Gains of the arc-length path-following law (``margin_path``).

    Attributes:
        cross_track_gain_per_s: k_n, the gain of the velocity toward the nearest point of the
            path (1/s).
        preview_s: The path's tangent is read this far ahead along the path, at
            ``s + v * preview_s``, to make up for the lag of the walking controller's
            response (s).
        max_turn_rate_radps: The speed along the path is at most this over the largest path
            curvature within the preview distance at the cruise speed, so that the commanded
            velocity turns no faster than this where the path bends (rad/s).
        correction_gain_m4_per_s: eta of the APF repulsion whose part normal to the path is
            added as a correction (m^4/s).
        correction_influence_m: Q* of that repulsion (m).
    """

    cross_track_gain_per_s: float = 0.4
    preview_s: float = 0.0
    max_turn_rate_radps: float = 0.5
    correction_gain_m4_per_s: float = 0.0005
    correction_influence_m: float = 0.15

    def __post_init__(self) -> None:
        names = ("cross_track_gain_per_s", "preview_s", "correction_gain_m4_per_s")
        require_numbers(self, names, positive=False)
        require_numbers(self, ["max_turn_rate_radps", "correction_influence_m"], positive=True)


class LateralReference(Protocol):
    """A reference path given as y(x) in the world frame (m)."""

    def reference_y_m(self, x_m: float) -> float:
        """y of the path at ``x_m`` (m)."""
        ...

    def reference_slope(self, x_m: float) -> float:
        """dy/dx of the path at ``x_m``."""
        ...


@dataclass(frozen=True)
class PathReference:
    """A planned path as y(x), for a robot that walks forward along x (e.g. an APF plan).

    Attributes:
        x_m: Increasing sample positions along x (m).
        y_m: Path y at those positions, smoothed (m).
        slope: dy/dx of the smoothed path.
    """

    x_m: np.ndarray
    y_m: np.ndarray
    slope: np.ndarray

    @classmethod
    def from_path(
        cls,
        path_m: np.ndarray,
        *,
        spacing_m: float = 0.05,
        smoothing_m: float = 1.0,
        max_backtrack_m: float = 0.05,
    ) -> PathReference:
        """Resample ``path_m`` (N, 2) on a regular x grid and smooth it (moving average).

        The smoothing (window ``smoothing_m`` along x; the ends are held) removes the kinks of
        a gradient-descent path that a walking robot cannot follow; it cuts corners, so check
        the clearance of the result. Points that step back in x by less than
        ``max_backtrack_m`` are dropped.

        Raises:
            PlanningInputError: The path turns back in x by more (it cannot be walked forward
                with the heading held), or is shorter than two samples.

        >>> ref = PathReference.from_path(np.array([[0.0, 0.0], [2.0, 1.0], [4.0, 2.0]]))
        >>> round(ref.reference_y_m(2.0), 6), round(ref.reference_slope(2.0), 6)
        (1.0, 0.5)
        """
        path = np.asarray(path_m, dtype=float).reshape(-1, 2)
        ahead = np.maximum.accumulate(path[:, 0])
        back = float(np.max(ahead - path[:, 0])) if len(path) else 0.0
        if back > max_backtrack_m:
            raise PlanningInputError(
                f"the planned path turns back {back:.2f} m in x; the forward-walking tracker "
                f"allows {max_backtrack_m} m"
            )
        keep = np.concatenate(([True], np.diff(ahead) > 0.0)) & (path[:, 0] >= ahead)
        path = path[keep]
        if len(path) < 2:
            raise PlanningInputError("the planned path has fewer than two points")
        x = np.arange(path[0, 0], path[-1, 0] + 1e-9, spacing_m)
        y = _moving_average(np.interp(x, path[:, 0], path[:, 1]), smoothing_m / spacing_m)
        slope = np.gradient(y, x) if len(x) > 1 else np.zeros_like(x)
        return cls(x, y, slope)

    def reference_y_m(self, x_m: float) -> float:
        """Path y at ``x_m``, held at its end values outside the sampled x range (m)."""
        return float(np.interp(x_m, self.x_m, self.y_m))

    def reference_slope(self, x_m: float) -> float:
        """Smoothed dy/dx at ``x_m``; 0 outside the sampled x range."""
        if not self.x_m[0] <= x_m <= self.x_m[-1]:
            return 0.0
        return float(np.interp(x_m, self.x_m, self.slope))


@dataclass(frozen=True)
class SlalomCourse:
    """The cosine path through a row of poles along world x.

    Attributes:
        first_pole_x_m: x of the first pole (m).
        spacing_m: Distance between neighbouring poles along x (m).
        pole_count: Number of poles.
        row_y_m: y of the row (m).
        amplitude_m: Lateral distance A of the path from each pole centre (m).
        first_side: +1 passes the first pole on its left (larger y), -1 on its right.
    """

    first_pole_x_m: float
    spacing_m: float
    pole_count: int
    row_y_m: float
    amplitude_m: float
    first_side: int

    def __post_init__(self) -> None:
        require_numbers(self, ("spacing_m", "amplitude_m"), positive=True)
        if self.first_side not in (1, -1):
            raise PlanningInputError(f"first_side must be +1 or -1, got {self.first_side}")

    @classmethod
    def from_poles(
        cls, poles_m: np.ndarray, *, amplitude_m: float, first_side: int
    ) -> SlalomCourse:
        """Fit the course to detected poles (x, y, radius; m): mean row y, mean spacing.

        Raises:
            PlanningInputError: Fewer than 2 poles, poles off the row by more than half the
                amplitude, or spacings that differ from their mean by more than 20 %.
        """
        poles = np.asarray(poles_m, dtype=float).reshape(-1, 3)
        if len(poles) < 2:
            raise PlanningInputError(f"a slalom needs at least 2 poles, {len(poles)} detected")
        poles = poles[np.argsort(poles[:, 0])]
        row_y = float(poles[:, 1].mean())
        off_row = float(np.abs(poles[:, 1] - row_y).max())
        if off_row > 0.5 * amplitude_m:
            raise PlanningInputError(
                f"the detected poles are not in a row along x: one is {off_row:.2f} m off the "
                f"row y = {row_y:.2f} m (allowed: half the amplitude, {0.5 * amplitude_m} m)"
            )
        gaps = np.diff(poles[:, 0])
        spacing = float(gaps.mean())
        if np.abs(gaps - spacing).max() > 0.2 * spacing:
            raise PlanningInputError(
                f"the detected poles are not evenly spaced: gaps {np.round(gaps, 2).tolist()} m"
            )
        return cls(float(poles[0, 0]), spacing, len(poles), row_y, float(amplitude_m), first_side)

    @property
    def x_range_m(self) -> tuple[float, float]:
        """x from half a spacing before the first pole to half a spacing after the last (m)."""
        half = 0.5 * self.spacing_m
        last = self.first_pole_x_m + (self.pole_count - 1) * self.spacing_m
        return (self.first_pole_x_m - half, last + half)

    def reference_y_m(self, x_m: float) -> float:
        """y of the cosine path at ``x_m``; the row's y outside :attr:`x_range_m` (m).

        >>> course = SlalomCourse(2.0, 4.0, 3, 0.0, 0.5, 1)
        >>> [round(course.reference_y_m(x), 9) for x in (0.0, 2.0, 4.0, 6.0, 10.0, 13.0)]
        [0.0, 0.5, 0.0, -0.5, 0.5, 0.0]
        """
        start, end = self.x_range_m
        if not start <= x_m <= end:
            return self.row_y_m
        phase = math.pi * (x_m - self.first_pole_x_m) / self.spacing_m
        return self.row_y_m + self.first_side * self.amplitude_m * math.cos(phase)

    def reference_slope(self, x_m: float) -> float:
        """dy/dx of the path at ``x_m``: ``+-A pi / s cos(pi (x - x_0) / s)``; 0 outside."""
        start, end = self.x_range_m
        if not start <= x_m <= end:
            return 0.0
        wave = math.pi / self.spacing_m
        return self.first_side * self.amplitude_m * wave * math.cos(wave * (x_m - start))


@dataclass(frozen=True)
class ArcLengthPath:
    """A planned path followed by arc length, in any direction (e.g. a margin plan).

    Attributes:
        points_m: Waypoints (N, 2), world frame, no two consecutive ones equal (m).
        s_m: Arc length of each waypoint from the first (m).
        curvature_per_m: Discrete curvature at each waypoint
            (:func:`planning.paths.path_geometry.vertex_curvatures_per_m`) (1/m).
    """

    points_m: np.ndarray
    s_m: np.ndarray
    curvature_per_m: np.ndarray

    @classmethod
    def from_path(cls, path_m: np.ndarray) -> ArcLengthPath:
        """The path of waypoints ``path_m`` (N, 2), repeated waypoints dropped.

        Raises:
            PlanningInputError: Fewer than two distinct waypoints.

        >>> path = ArcLengthPath.from_path(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 4.0]]))
        >>> path.length_m, path.tangent_at(1.0).tolist()
        (5.0, [0.6, 0.8])
        """
        path = as_path(path_m)
        keep = np.concatenate(([True], np.any(np.diff(path, axis=0) != 0.0, axis=1)))
        path = path[keep]
        if len(path) < 2:
            raise PlanningInputError("the planned path has fewer than two distinct points")
        return cls(path, cumulative_lengths_m(path), vertex_curvatures_per_m(path))

    @property
    def length_m(self) -> float:
        """Total length (m)."""
        return float(self.s_m[-1])

    def nearest(self, position_m: np.ndarray) -> tuple[float, np.ndarray]:
        """Arc length (m) and point (2,) of the path nearest to ``position_m``."""
        return project_onto_path(self.points_m, position_m)

    def tangent_at(self, s_m: float) -> np.ndarray:
        """Unit tangent (2,) of the segment at arc length ``s_m`` (clamped to the path)."""
        k = int(np.clip(np.searchsorted(self.s_m, s_m, side="right") - 1, 0, len(self.s_m) - 2))
        step = self.points_m[k + 1] - self.points_m[k]
        return step / np.linalg.norm(step)

    def max_curvature_per_m(self, from_m: float, to_m: float) -> float:
        """Largest curvature at the waypoints of the segments that arc lengths ``from_m`` to
        ``to_m`` (>= ``from_m``) touch, both ends of each segment included (1/m)."""
        first = max(int(np.searchsorted(self.s_m, from_m, side="right")) - 1, 0)
        last = min(int(np.searchsorted(self.s_m, to_m, side="left")), len(self.s_m) - 1)
        return float(self.curvature_per_m[first : max(last, first) + 1].max())


def repulsive_velocity_W(
    position_m: np.ndarray,
    obstacles_m: np.ndarray,
    robot_radius_m: float,
    *,
    gain_m4_per_s: float,
    influence_m: float,
    min_gap_m: float,
) -> np.ndarray:
    """``-grad U_rep`` of :mod:`planning.paths.apf` (m/s), each gap clamped at ``min_gap_m``.

    Args:
        position_m: Robot position (x, y), world frame (m).
        obstacles_m: Obstacles, shape (M, 3): centre x, centre y, radius (m).
        robot_radius_m: Robot disc radius (m).
        gain_m4_per_s: eta (m^4/s).
        influence_m: Q*, the gap beyond which an obstacle does not repel (m).
        min_gap_m: Smallest gap used, so a robot touching an obstacle gets a finite value (m).

    Returns:
        World velocity (2,), pointing away from the obstacles within the influence distance.

    >>> v = repulsive_velocity_W(np.array([1.0, 0.0]), np.array([[0.0, 0.0, 0.25]]), 0.25,
    ...                          gain_m4_per_s=0.1, influence_m=1.0, min_gap_m=0.01)
    >>> [round(float(c), 6) for c in v]  # 0.1 * (1/0.5 - 1) / 0.5**2 along +x
    [0.4, 0.0]
    """
    obstacles = np.asarray(obstacles_m, dtype=float).reshape(-1, 3)
    if len(obstacles) == 0:
        return np.zeros(2)
    gaps, normals = obstacle_gaps_m(np.asarray(position_m, dtype=float), obstacles, robot_radius_m)
    return repulsive_descent(np.maximum(gaps, min_gap_m), normals, gain_m4_per_s, influence_m)


def apf_velocity_W(
    position_m: np.ndarray,
    goal_m: np.ndarray,
    obstacles_m: np.ndarray,
    robot_radius_m: float,
    config: GuidanceConfig,
) -> np.ndarray:
    """The APF law (module docstring): world velocity (2,) in m/s.

    >>> config = GuidanceConfig(cruise_speed_mps=0.5)
    >>> apf_velocity_W(np.zeros(2), np.array([4.0, 0.0]), np.zeros((0, 3)), 0.2, config)
    array([0.5, 0. ])
    """
    position = np.asarray(position_m, dtype=float)
    goal = np.asarray(goal_m, dtype=float)
    distance_m = float(np.linalg.norm(goal - position))
    if distance_m <= config.goal_tolerance_m:
        return np.zeros(2)
    descent = -attractive_gradient(position, goal, config.apf) + repulsive_velocity_W(
        position,
        obstacles_m,
        robot_radius_m,
        gain_m4_per_s=config.apf.repulsive_gain_m4_per_s,
        influence_m=config.apf.repulsive_influence_m,
        min_gap_m=config.min_gap_m,
    )
    norm = float(np.linalg.norm(descent))
    if norm < 1e-12:
        return np.zeros(2)
    speed = config.cruise_speed_mps
    if config.slow_down_radius_m > 0.0:
        speed *= min(1.0, distance_m / config.slow_down_radius_m)
    return speed * descent / norm


def tracking_velocity_W(
    position_m: np.ndarray,
    goal_m: np.ndarray,
    reference: LateralReference,
    obstacles_m: np.ndarray,
    robot_radius_m: float,
    config: GuidanceConfig,
    gains: TrackingGains,
) -> np.ndarray:
    """The tracking law (module docstring): world velocity (2,) in m/s; zero at the goal.

    >>> course = SlalomCourse(2.0, 4.0, 3, 0.0, 0.5, 1)
    >>> config = GuidanceConfig(cruise_speed_mps=0.6)
    >>> v = tracking_velocity_W(np.zeros(2), np.array([12.0, 0.0]), course, np.zeros((0, 3)),
    ...                         0.2, config, TrackingGains())
    >>> [round(float(c), 4) for c in v]  # vy = 0.6 * 0.5 * pi / 4 at x_0
    [0.6, 0.2356]
    """
    x_m, y_m = (float(c) for c in position_m)
    goal_x_m, goal_y_m = (float(c) for c in goal_m)
    if math.hypot(goal_x_m - x_m, goal_y_m - y_m) <= config.goal_tolerance_m:
        return np.zeros(2)
    vx = config.cruise_speed_mps * goal_approach_factor(goal_x_m - x_m, config)
    x_ahead_m = x_m + vx * gains.preview_s
    if x_ahead_m < goal_x_m:
        y_ref_m = reference.reference_y_m(x_ahead_m)
        vy = gains.feedforward_scale * vx * reference.reference_slope(x_ahead_m)
    else:  # at or past the goal's x the reference is the goal itself
        y_ref_m, vy = goal_y_m, 0.0
    vy += gains.lateral_gain_per_s * (y_ref_m - y_m)
    correction = repulsive_velocity_W(
        np.array([x_m, y_m]),
        obstacles_m,
        robot_radius_m,
        gain_m4_per_s=gains.correction_gain_m4_per_s,
        influence_m=gains.correction_influence_m,
        min_gap_m=config.min_gap_m,
    )
    return np.array([vx, vy + correction[1]])


def path_following_velocity_W(
    position_m: np.ndarray,
    goal_m: np.ndarray,
    path: ArcLengthPath,
    obstacles_m: np.ndarray,
    robot_radius_m: float,
    config: GuidanceConfig,
    gains: PathFollowingGains,
) -> np.ndarray:
    """The path-following law (``margin_path``): world velocity (2,) in m/s; zero at the goal.

    With s the arc length of the path point nearest to the robot and f that point,
    ``v_W = v t(s + v T_p) + k_n (f - p) + (c . n) n``: a speed v along the tangent t read a
    preview ahead, a pull toward the path, and the part of the APF repulsion c of the
    detected obstacles normal to the path (n is t turned left). v is the cruise speed,
    at most ``max_turn_rate_radps`` over the largest curvature within the preview distance
    at the cruise speed, and falls linearly to 0 over the last ``slow_down_radius_m`` of the
    path. Past the path's end (s at its end) only the pull toward the goal is left.

    >>> path = ArcLengthPath.from_path(np.array([[0.0, 0.0], [0.0, 4.0]]))
    >>> v = path_following_velocity_W(np.array([0.1, 1.0]), np.array([0.0, 4.0]), path,
    ...                               np.zeros((0, 3)), 0.25, GuidanceConfig(cruise_speed_mps=0.3),
    ...                               PathFollowingGains(cross_track_gain_per_s=0.5))
    >>> [round(float(c), 6) for c in v]  # 0.3 along +y, 0.5 * 0.1 back toward the path
    [-0.05, 0.3]
    """
    position = np.asarray(position_m, dtype=float)
    goal = np.asarray(goal_m, dtype=float)
    if float(np.linalg.norm(goal - position)) <= config.goal_tolerance_m:
        return np.zeros(2)
    s_m, foot_m = path.nearest(position)
    speed = config.cruise_speed_mps
    if config.slow_down_radius_m > 0.0:
        speed *= min(1.0, (path.length_m - s_m) / config.slow_down_radius_m)
    window_m = config.cruise_speed_mps * gains.preview_s
    curvature = path.max_curvature_per_m(s_m, s_m + window_m)
    if curvature > 0.0:
        speed = min(speed, gains.max_turn_rate_radps / curvature)
    tangent = path.tangent_at(s_m + speed * gains.preview_s)
    normal = np.array([-tangent[1], tangent[0]])
    correction = repulsive_velocity_W(
        position,
        obstacles_m,
        robot_radius_m,
        gain_m4_per_s=gains.correction_gain_m4_per_s,
        influence_m=gains.correction_influence_m,
        min_gap_m=config.min_gap_m,
    )
    feedback = gains.cross_track_gain_per_s * (foot_m - position)
    return speed * tangent + feedback + float(correction @ normal) * normal


def goal_approach_factor(ahead_m: float, config: GuidanceConfig) -> float:
    """The tracking laws' forward-speed factor, from the x distance left to the goal (m).

    1 farther than the approach radius (``slow_down_radius_m``, at least the goal tolerance)
    from the goal's x, falling linearly to 0 at the goal's x and to -1 one radius past it: a
    robot that passes the goal's x beside the goal stops and walks back to it instead of
    walking on (the forward clip range bounds how fast it walks back).

    >>> config = GuidanceConfig(goal_tolerance_m=0.3, slow_down_radius_m=2.0)
    >>> [goal_approach_factor(d, config) for d in (5.0, 1.0, 0.0, -1.0, -5.0)]
    [1.0, 0.5, 0.0, -0.5, -1.0]
    """
    radius_m = max(config.slow_down_radius_m, config.goal_tolerance_m)
    return min(1.0, max(-1.0, ahead_m / radius_m))


def heading_command(
    velocity_W: np.ndarray, yaw_rad: float, config: GuidanceConfig
) -> VelocityCommand:
    """World velocity to a clipped heading-frame command with the heading held (yaw rate 0).

    Args:
        velocity_W: Desired velocity (2,), world frame (m/s).
        yaw_rad: Measured heading from the world x axis (rad).
        config: Clip ranges.

    Returns:
        The command; a zero velocity (the goal reached) gives the zero command (stepping in
        place) whatever the clip ranges.

    >>> command = heading_command(np.array([0.0, 0.3]), math.pi / 2, GuidanceConfig())
    >>> round(command.vx_mps, 9), round(command.vy_mps, 9)
    (0.3, 0.0)
    >>> heading_command(np.array([0.2, 0.4]), 0.0, GuidanceConfig(forward_speed_range_mps=(0.5, 1)))
    VelocityCommand(vx_mps=0.5, vy_mps=0.15, yaw_rate_radps=0.0)
    """
    if not np.any(velocity_W):
        return VelocityCommand(0.0, 0.0, 0.0)
    vx, vy = (float(c) for c in heading_rotation(yaw_rad) @ np.asarray(velocity_W, float))
    low, high = config.forward_speed_range_mps
    lateral = config.max_lateral_speed_mps
    return VelocityCommand(min(max(vx, low), high), min(max(vy, -lateral), lateral), 0.0)


def scaled_heading_command(
    velocity_W: np.ndarray, yaw_rad: float, config: GuidanceConfig
) -> VelocityCommand:
    """World velocity to a heading-frame command scaled down to the clip ranges (yaw rate 0).

    Unlike :func:`heading_command`, which clips each component, the whole velocity is scaled
    by the largest factor <= 1 that brings vx within ``forward_speed_range_mps`` and |vy|
    within ``max_lateral_speed_mps``, so the command keeps the direction asked for (a path
    that turns sideways is walked slower, not cut across). A range whose lower end is
    positive cannot be met by scaling; vx is then clipped to it.

    >>> scaled_heading_command(np.array([0.1, 0.4]), 0.0, GuidanceConfig(max_lateral_speed_mps=0.2))
    VelocityCommand(vx_mps=0.05, vy_mps=0.2, yaw_rate_radps=0.0)
    """
    if not np.any(velocity_W):
        return VelocityCommand(0.0, 0.0, 0.0)
    vx, vy = (float(c) for c in heading_rotation(yaw_rad) @ np.asarray(velocity_W, float))
    low, high = config.forward_speed_range_mps
    factor = 1.0
    if vx > high > 0.0:
        factor = high / vx
    elif vx < low < 0.0:
        factor = low / vx
    if abs(vy) > config.max_lateral_speed_mps:
        factor = min(factor, config.max_lateral_speed_mps / abs(vy))
    return VelocityCommand(min(max(factor * vx, low), high), factor * vy, 0.0)


@dataclass(frozen=True)
class Guidance:
    """A law with its scene: what the closed loop asks at every sample.

    Attributes:
        goal_m: Goal (x, y), world frame (m).
        obstacles_m: Detected obstacles, shape (M, 3): x, y, radius (m).
        robot_radius_m: Robot disc radius (m).
        config: Shared parameters.
        reference: The tracked reference path (``apf_plan``, ``slalom``), or None for the
            reactive ``apf`` law and ``margin_path``.
        gains: The tracking gains (used with ``reference``).
        path: The path followed by arc length (``margin_path``), or None.
        following: The path-following gains (used with ``path``).
    """

    goal_m: tuple[float, float]
    obstacles_m: np.ndarray
    robot_radius_m: float
    config: GuidanceConfig
    reference: LateralReference | None = None
    gains: TrackingGains = field(default_factory=TrackingGains)
    path: ArcLengthPath | None = None
    following: PathFollowingGains = field(default_factory=PathFollowingGains)

    def __post_init__(self) -> None:
        if self.reference is not None and self.path is not None:
            raise PlanningInputError(
                "a guidance tracks a reference y(x) or follows a path, not both"
            )

    def velocity_W(self, position_m: np.ndarray) -> np.ndarray:
        """Desired world velocity (2,) at ``position_m`` (m/s)."""
        goal = np.asarray(self.goal_m, dtype=float)
        if self.path is not None:
            return path_following_velocity_W(
                position_m,
                goal,
                self.path,
                self.obstacles_m,
                self.robot_radius_m,
                self.config,
                self.following,
            )
        if self.reference is None:
            return apf_velocity_W(
                position_m, goal, self.obstacles_m, self.robot_radius_m, self.config
            )
        return tracking_velocity_W(
            position_m,
            goal,
            self.reference,
            self.obstacles_m,
            self.robot_radius_m,
            self.config,
            self.gains,
        )

    def command(self, position_m: np.ndarray, yaw_rad: float) -> VelocityCommand:
        """Heading-frame command at ``position_m`` (m) and heading ``yaw_rad`` (rad): scaled
        into the clip ranges when following a path, clipped otherwise."""
        if self.path is not None:
            return scaled_heading_command(self.velocity_W(position_m), yaw_rad, self.config)
        return heading_command(self.velocity_W(position_m), yaw_rad, self.config)

    def reached(self, position_m: np.ndarray) -> bool:
        """Whether ``position_m`` is within the goal tolerance."""
        offset = np.asarray(position_m, dtype=float) - np.asarray(self.goal_m, dtype=float)
        return bool(np.linalg.norm(offset) <= self.config.goal_tolerance_m)


def _moving_average(values: np.ndarray, width_samples: float) -> np.ndarray:
    """Centred moving average over about ``width_samples`` samples (an odd number), the end
    values held."""
    half = int(round(width_samples / 2))
    width = 2 * half + 1
    padded = np.pad(values, (half, half), mode="edge")
    return np.convolve(padded, np.ones(width) / width, mode="valid")
