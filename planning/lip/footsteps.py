"""Footstep placement from the step-parameter table, walk primitives with turning, and p*.

World frame: x forward at zero heading, y to the left, z up; metres, radians. Footstep 0 is
the initial support foot; footstep ``n`` (``n >= 1``) is placed by table row ``n``. Feet
alternate, so footstep ``n`` is on the side of the first support foot when ``n`` is even.

Turning: the paper rotates step ``n`` by ``s_theta^(n)`` measured from the world x axis. Here
the table stores the *increment* ``s_theta`` of each step, and the rotation uses the footstep
heading ``theta^(n) = theta^(0) + sum_{k<=n} s_theta^(k)``; with the paper's absolute angles
the two readings coincide. The final heading is therefore ``theta^(0) + sum(s_theta)``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from planning.lip.pendulum import StepHyperbolics, lip_state, walk_primitive_velocity

Side = Literal["left", "right"]


def rotation(angle_rad: float) -> NDArray[np.float64]:
    """Return the 2x2 rotation matrix of ``angle_rad`` (counter-clockwise about +z)."""
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[c, -s], [s, c]])


def footstep_side(index: int, first_support: Side) -> Side:
    """Return the side of footstep ``index`` when footstep 0 is on ``first_support``."""
    other: Side = "left" if first_support == "right" else "right"
    return first_support if index % 2 == 0 else other


def lateral_sign(side: Side) -> float:
    """Return +1 for a left foot and -1 for a right foot (the sign of its y offset)."""
    return 1.0 if side == "left" else -1.0


@dataclass(frozen=True)
class StepRow:
    """One row of the step-parameter table (the paper's walking parameters).

    Attributes:
        sx_m: Step length ``s_x`` along the heading of this footstep, metres.
        sy_m: Step width ``s_y`` across the heading, metres (>= 0; the side sets the sign).
        s_theta_rad: Heading increment of this footstep, radians, counter-clockwise.
        ground_height_m: World height of the ground under this footstep, metres.
    """

    sx_m: float
    sy_m: float
    s_theta_rad: float
    ground_height_m: float


def footstep_headings_rad(rows: Sequence[StepRow], initial_heading_rad: float) -> NDArray:
    """Return the headings of footsteps 0..N, radians: the cumulative sum of ``s_theta``."""
    increments = [0.0] + [row.s_theta_rad for row in rows]
    return initial_heading_rad + np.cumsum(increments)


def step_offset_m(row: StepRow, heading_rad: float, side: Side) -> NDArray[np.float64]:
    """Return the world xy displacement from the previous footstep to one on ``side``.

    ``R(theta) [s_x, +-s_y]``, the sign being + for a left foot.
    """
    return rotation(heading_rad) @ np.array([row.sx_m, lateral_sign(side) * row.sy_m])


def reference_footsteps_m(
    rows: Sequence[StepRow],
    initial_foot_xy_m: ArrayLike,
    initial_heading_rad: float,
    first_support: Side,
) -> NDArray[np.float64]:
    """Return the reference footsteps ``p^(0..N)`` (world xy, metres), shape (N + 1, 2).

    ``p^(n) = p^(n-1) + R(theta^(n)) [s_x^(n), -(-1)^n s_y^(n)]`` for a right first support
    (``+(-1)^n`` for a left one), as in the paper.
    """
    headings = footstep_headings_rad(rows, initial_heading_rad)
    steps = [np.asarray(initial_foot_xy_m, dtype=float)]
    for n, row in enumerate(rows, start=1):
        side = footstep_side(n, first_support)
        steps.append(steps[-1] + step_offset_m(row, float(headings[n]), side))
    return np.array(steps)


@dataclass(frozen=True)
class WalkTarget:
    """End state of the rotated walk primitive of one support phase, world frame.

    Attributes:
        position_m: ``x^d = p^(n) + R(theta^(n+1)) [xbar, ybar]``, world xy, metres.
        velocity_mps: ``v^d = R(theta^(n+1)) [vxbar, vybar]``, world xy, m/s.
        primitive_end_m: ``(xbar, ybar)`` in the frame of footstep ``n + 1``, metres.
        primitive_velocity_mps: ``(vxbar, vybar)`` in that frame, m/s.
        heading_rad: ``theta^(n+1)``, the rotation of the primitive, radians.
    """

    position_m: NDArray[np.float64]
    velocity_mps: NDArray[np.float64]
    primitive_end_m: NDArray[np.float64]
    primitive_velocity_mps: NDArray[np.float64]
    heading_rad: float

    def start_state(self, foot_xy_m: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Return the primitive's start state about ``foot_xy_m`` (world xy; m and m/s).

        By symmetry it is ``(-xbar, ybar)`` with velocity ``(vxbar, -vybar)``, rotated.
        """
        turn = rotation(self.heading_rad)
        mirror = np.array([-1.0, 1.0])
        position = np.asarray(foot_xy_m, dtype=float) + turn @ (mirror * self.primitive_end_m)
        return position, turn @ (-mirror * self.primitive_velocity_mps)


def walk_target(
    reference_foot_xy_m: ArrayLike,
    next_row: StepRow,
    next_heading_rad: float,
    next_side: Side,
    constants: StepHyperbolics,
) -> WalkTarget:
    """Return the target state at the end of support phase ``n``.

    The walk primitive of phase ``n`` is set by the next row: ``xbar = s_x^(n+1) / 2`` and
    ``ybar = +-s_y^(n+1) / 2`` toward the next foot, rotated by the next heading, so that it
    ends half-way between footsteps ``n`` and ``n + 1``.

    Args:
        reference_foot_xy_m: Reference footstep ``p^(n)``, world xy, metres.
        next_row: Table row ``n + 1``.
        next_heading_rad: Heading ``theta^(n+1)``, radians.
        next_side: Side of footstep ``n + 1``.
        constants: Support-phase constants.
    """
    end = np.array([next_row.sx_m / 2.0, lateral_sign(next_side) * next_row.sy_m / 2.0])
    end_velocity = walk_primitive_velocity(end, constants)
    turn = rotation(next_heading_rad)
    return WalkTarget(
        position_m=np.asarray(reference_foot_xy_m, dtype=float) + turn @ end,
        velocity_mps=turn @ end_velocity,
        primitive_end_m=end,
        primitive_velocity_mps=end_velocity,
        heading_rad=next_heading_rad,
    )


def terminal_state(
    com_position_m: ArrayLike,
    com_velocity_mps: ArrayLike,
    foot_m: ArrayLike,
    constants: StepHyperbolics,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Return the CoM state (world, m and m/s) after one support time on the pivot ``foot_m``.

    ``[x_f, v_f] = [[C, Tc S], [S / Tc, C]] [x_i, v_i] + [1 - C, -S / Tc] p*`` per axis.
    """
    foot = np.asarray(foot_m, dtype=float)
    relative, velocity = lip_state(
        np.asarray(com_position_m, dtype=float) - foot,
        com_velocity_mps,
        constants.support_time_s,
        constants.tc_s,
    )
    return relative + foot, velocity


def foot_placement_cost(
    foot_m: ArrayLike,
    com_position_m: ArrayLike,
    com_velocity_mps: ArrayLike,
    target: WalkTarget,
    constants: StepHyperbolics,
    weight_position: float,
    weight_velocity: float,
) -> NDArray[np.float64]:
    """Return ``N = a (x^d - x_f)^2 + b (v^d - v_f)^2`` per axis for the pivot ``foot_m``.

    Args:
        foot_m: Candidate foot placement ``p*``, world xy, metres.
        com_position_m: CoM position at the start of the phase, world xy, metres.
        com_velocity_mps: CoM velocity at the start of the phase, world xy, m/s.
        target: Walk-primitive target of the phase.
        constants: Support-phase constants.
        weight_position: ``a`` (> 0), 1/m^2 up to a common scale.
        weight_velocity: ``b`` (> 0), s^2/m^2 up to a common scale.
    """
    final_x, final_v = terminal_state(com_position_m, com_velocity_mps, foot_m, constants)
    return (
        weight_position * (target.position_m - final_x) ** 2
        + weight_velocity * (target.velocity_mps - final_v) ** 2
    )


def modified_foot_placement(
    com_position_m: ArrayLike,
    com_velocity_mps: ArrayLike,
    target: WalkTarget,
    constants: StepHyperbolics,
    weight_position: float,
    weight_velocity: float,
) -> NDArray[np.float64]:
    """Return the foot placement ``p*`` (world xy, metres) that minimises ``N`` on each axis.

    From ``dN/dp* = 0``: ``p* = -a (C - 1) / D (x^d - C x_i - Tc S v_i)
    - b S / (Tc D) (v^d - S / Tc x_i - C v_i)`` with ``D = a (C - 1)^2 + b (S / Tc)^2``.
    Arguments as in :func:`foot_placement_cost`.
    """
    x_i = np.asarray(com_position_m, dtype=float)
    v_i = np.asarray(com_velocity_mps, dtype=float)
    c, s, tc = constants.cosh, constants.sinh, constants.tc_s
    a, b = weight_position, weight_velocity
    d = a * (c - 1.0) ** 2 + b * (s / tc) ** 2
    position_error = target.position_m - c * x_i - tc * s * v_i
    velocity_error = target.velocity_mps - s / tc * x_i - c * v_i
    return -a * (c - 1.0) / d * position_error - b * s / (tc * d) * velocity_error
