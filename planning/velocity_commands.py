"""Turn a planned path into piecewise-constant walking commands and the 8-direction code.

Frame: every command is in the robot's *heading frame* (x forward, y left, yaw rate about z
up). With ``face_path=False`` (default) the heading stays at ``initial_heading_rad``, so with the
default heading 0 the heading frame is the world frame and (vx, vy) is the world velocity; the
robot walks forwards, sideways or diagonally without turning (yaw rate 0). With
``face_path=True`` the robot turns in place (vx = vy = 0, |yaw rate| = ``max_yaw_rate_radps``)
to face each segment, then walks straight forward along it.

The path is first simplified (Ramer-Douglas-Peucker, ``simplify_tolerance_m``). A segment's
speed is its length over its duration when timestamps are given (e.g. from APF), else
``cruise_speed_mps``; it is then clipped to [min_speed_mps, max_speed_mps] and the duration is
recomputed so the geometry is kept.

The 8-direction encoding (as in the gait-library paper) gives each segment a code in {-1, 0, 1}
per heading-frame axis: the direction of (vx, vy) is rounded to the nearest multiple of 45 deg,
e.g. forward = (1, 0), forward-left = (1, 1), right = (0, -1); standing or turning = (0, 0).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from planning.errors import PlanningInputError
from planning.path_geometry import as_path, simplify_path_indices


@dataclass(frozen=True)
class VelocityCommandConfig:
    """Command generation parameters.

    Attributes:
        cruise_speed_mps: Speed used when the path has no timestamps (m/s).
        min_speed_mps: Lower end of the speed range (m/s).
        max_speed_mps: Upper end of the speed range (m/s).
        simplify_tolerance_m: Path simplification tolerance (m).
        face_path: Turn in place to face each segment instead of keeping the heading.
        max_yaw_rate_radps: Turning rate of the in-place turns (rad/s).
        initial_heading_rad: Heading at the start, from the world x axis (rad).
    """

    cruise_speed_mps: float = 0.5
    min_speed_mps: float = 0.0
    max_speed_mps: float = 1.0
    simplify_tolerance_m: float = 0.05
    face_path: bool = False
    max_yaw_rate_radps: float = 1.0
    initial_heading_rad: float = 0.0

    def __post_init__(self) -> None:
        if not 0.0 <= self.min_speed_mps <= self.max_speed_mps or self.max_speed_mps <= 0.0:
            raise PlanningInputError(
                f"need 0 <= min_speed_mps <= max_speed_mps and max_speed_mps > 0, got "
                f"{self.min_speed_mps}, {self.max_speed_mps}"
            )
        if not self.min_speed_mps <= self.cruise_speed_mps <= self.max_speed_mps:
            raise PlanningInputError(
                f"cruise_speed_mps {self.cruise_speed_mps} is outside "
                f"[{self.min_speed_mps}, {self.max_speed_mps}]"
            )
        if self.cruise_speed_mps <= 0.0 or self.max_yaw_rate_radps <= 0.0:
            raise PlanningInputError("cruise_speed_mps and max_yaw_rate_radps must be > 0")
        if self.simplify_tolerance_m < 0.0:
            raise PlanningInputError(
                f"simplify_tolerance_m must be >= 0, got {self.simplify_tolerance_m}"
            )


@dataclass(frozen=True)
class VelocitySegment:
    """A constant command held for ``duration_s``.

    Attributes:
        duration_s: How long the command is held (s).
        vx_mps: Forward velocity in the heading frame (m/s).
        vy_mps: Leftward velocity in the heading frame (m/s).
        yaw_rate_radps: Heading rate, counter-clockwise positive (rad/s).
        heading_rad: Heading at the start of the segment, from the world x axis (rad).
    """

    duration_s: float
    vx_mps: float
    vy_mps: float
    yaw_rate_radps: float
    heading_rad: float

    @property
    def direction_code(self) -> tuple[int, int]:
        """8-direction code of (vx, vy); see :func:`direction_code`."""
        return direction_code(self.vx_mps, self.vy_mps)


def direction_code(vx_mps: float, vy_mps: float, *, still_mps: float = 1e-9) -> tuple[int, int]:
    """Round the direction of (vx, vy) to the nearest of 8 directions, as {-1, 0, 1} per axis.

    >>> direction_code(1.0, 0.3), direction_code(0.5, 0.6), direction_code(-0.1, -1.0)
    ((1, 0), (1, 1), (0, -1))
    >>> direction_code(0.0, 0.0)
    (0, 0)
    """
    if math.hypot(vx_mps, vy_mps) <= still_mps:
        return (0, 0)
    sector = round(math.atan2(vy_mps, vx_mps) / (math.pi / 4)) % 8
    angle = sector * math.pi / 4
    return (int(round(math.cos(angle))), int(round(math.sin(angle))))


def path_to_velocity_commands(
    path_m: np.ndarray,
    *,
    times_s: np.ndarray | None = None,
    config: VelocityCommandConfig | None = None,
) -> list[VelocitySegment]:
    """Commands that walk the (simplified) path; see the module docstring for the frames.

    Args:
        path_m: Waypoints (x, y), shape (N, 2), world frame, metres.
        times_s: Optional timestamps of the waypoints, shape (N,), strictly increasing (s).
        config: Parameters; defaults to ``VelocityCommandConfig()``.

    Returns:
        The commands in order; empty for a path of one point.

    Raises:
        PlanningInputError: On a malformed path or timestamps.
    """
    config = config or VelocityCommandConfig()
    path = as_path(path_m)
    times = None if times_s is None else np.asarray(times_s, dtype=float)
    if times is not None:
        if times.shape != (len(path),) or np.any(np.diff(times) <= 0.0):
            raise PlanningInputError(
                f"times_s must be strictly increasing with shape ({len(path)},), "
                f"got shape {times.shape}"
            )
    keep = simplify_path_indices(path, config.simplify_tolerance_m)
    heading = config.initial_heading_rad
    segments: list[VelocitySegment] = []
    for first, last in zip(keep[:-1], keep[1:], strict=True):
        step = path[last] - path[first]
        length_m = float(np.linalg.norm(step))
        if length_m == 0.0:
            continue
        speed = config.cruise_speed_mps
        if times is not None:
            speed = length_m / float(times[last] - times[first])
        speed = min(max(speed, config.min_speed_mps), config.max_speed_mps)
        world_direction = math.atan2(step[1], step[0])
        if config.face_path:
            turn = math.remainder(world_direction - heading, 2 * math.pi)
            if abs(turn) > 1e-9:
                rate = math.copysign(config.max_yaw_rate_radps, turn)
                segments.append(VelocitySegment(abs(turn) / abs(rate), 0.0, 0.0, rate, heading))
                heading = world_direction
        relative = world_direction - heading
        segments.append(
            VelocitySegment(
                duration_s=length_m / speed,
                vx_mps=speed * math.cos(relative),
                vy_mps=speed * math.sin(relative),
                yaw_rate_radps=0.0,
                heading_rad=heading,
            )
        )
    return segments


def format_command_table(segments: Sequence[VelocitySegment]) -> str:
    """Text table of the commands with their 8-direction codes (one row per segment)."""
    lines = [
        f"{'seg':>4} {'duration_s':>10} {'vx_mps':>7} {'vy_mps':>7} {'yaw_radps':>9} "
        f"{'dir_x':>5} {'dir_y':>5}"
    ]
    for index, segment in enumerate(segments):
        code_x, code_y = segment.direction_code
        lines.append(
            f"{index:>4} {segment.duration_s:>10.3f} {segment.vx_mps:>7.3f} "
            f"{segment.vy_mps:>7.3f} {segment.yaw_rate_radps:>9.3f} {code_x:>5d} {code_y:>5d}"
        )
    return "\n".join(lines)
