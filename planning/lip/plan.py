"""The generated walking pattern (:class:`LipPlan`) and its sampling at any time.

World frame: x forward at zero heading, y left, z up; metres, seconds, radians. Support phase
``n`` lasts ``[n Tsup, (n + 1) Tsup]``; its stance foot is footstep ``n`` and its swing foot
travels from footstep ``n - 1`` (the initial swing foot for ``n = 0``) to footstep ``n + 1``.
At a boundary time the later phase is reported, except at the final time.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from planning.lip.footsteps import Side, WalkTarget
from planning.lip.pendulum import ConstraintPlane, lip_state
from planning.lip.scenario import Scenario
from planning.lip.swing import SwingTrajectory


@dataclass(frozen=True)
class Footstep:
    """One foothold.

    Attributes:
        index: Footstep number: 0 is the initial support foot, ``n`` is placed by table row
            ``n``, -1 is the foot lifted in the first phase.
        side: Left or right foot.
        reference_xy_m: Reference placement ``p^(n)`` from the table, world xy, metres.
        modified_xy_m: Placement used, ``p*`` (the reference for footsteps -1, 0 and N).
        ground_height_m: World height of the ground under the foot, metres.
        heading_rad: Foot yaw, radians, counter-clockwise from world x.
    """

    index: int
    side: Side
    reference_xy_m: tuple[float, float]
    modified_xy_m: tuple[float, float]
    ground_height_m: float
    heading_rad: float

    @property
    def position_m(self) -> NDArray[np.float64]:
        """Placement used, on the ground: (x, y, z), world, metres."""
        return np.array([*self.modified_xy_m, self.ground_height_m])

    @property
    def adjustment_m(self) -> float:
        """Horizontal distance from the reference to the modified placement, metres."""
        return float(np.hypot(*np.subtract(self.modified_xy_m, self.reference_xy_m)))


@dataclass(frozen=True)
class SupportPhase:
    """One single-support phase of the 3D-LIP.

    Attributes:
        index: Phase number ``n``; its stance foot is footstep ``n``.
        start_time_s: Phase start, seconds.
        duration_s: ``Tsup``, seconds.
        tc_s: LIP time constant, seconds.
        com_start_xy_m: CoM position at the phase start, world xy, metres.
        com_start_velocity_xy_mps: CoM velocity at the phase start, world xy, m/s.
        target: Walk-primitive end state aimed at (for ``n >= 1`` it set the stance foot).
        plane: Constraint plane of the CoM, about the stance foot.
        swing: Swing-foot trajectory of the phase.
    """

    index: int
    start_time_s: float
    duration_s: float
    tc_s: float
    com_start_xy_m: tuple[float, float]
    com_start_velocity_xy_mps: tuple[float, float]
    target: WalkTarget
    plane: ConstraintPlane
    swing: SwingTrajectory

    @property
    def end_time_s(self) -> float:
        """Phase end, seconds."""
        return self.start_time_s + self.duration_s

    def com_state(self, elapsed_s: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Return CoM position (3,) m and velocity (3,) m/s, world, ``elapsed_s`` into the phase.

        Horizontal: closed-form 3D-LIP about the stance foot; vertical: on :attr:`plane`.
        """
        pivot = np.asarray(self.plane.pivot_xy_m)
        relative, velocity = lip_state(
            np.asarray(self.com_start_xy_m) - pivot,
            self.com_start_velocity_xy_mps,
            elapsed_s,
            self.tc_s,
        )
        xy = relative + pivot
        position = np.array([*xy, float(self.plane.height_at(xy))])
        return position, np.array([*velocity, float(self.plane.rate_along(velocity))])


@dataclass(frozen=True)
class LipSample:
    """Everything a full-model stage needs at one instant (world frame).

    Attributes:
        time_s: Sample time, seconds.
        phase_index: Support phase ``n``.
        com_position_m: CoM (x, y, z), metres.
        com_velocity_mps: CoM velocity, m/s.
        stance_index: Footstep index of the stance foot (equals ``phase_index``).
        stance_side: Side of the stance foot.
        stance_foot_m: Stance foot (x, y, z), metres.
        stance_yaw_rad: Stance foot yaw, radians.
        swing_side: Side of the swing foot.
        swing_target_index: Footstep the swing foot lands on at the phase end.
        swing_foot_m: Swing foot (x, y, z), metres.
        swing_foot_velocity_mps: Swing foot velocity, m/s.
        swing_yaw_rad: Swing foot yaw, radians.
        ground_height_m: Ground height under the stance foot, metres.
    """

    time_s: float
    phase_index: int
    com_position_m: NDArray[np.float64]
    com_velocity_mps: NDArray[np.float64]
    stance_index: int
    stance_side: Side
    stance_foot_m: NDArray[np.float64]
    stance_yaw_rad: float
    swing_side: Side
    swing_target_index: int
    swing_foot_m: NDArray[np.float64]
    swing_foot_velocity_mps: NDArray[np.float64]
    swing_yaw_rad: float
    ground_height_m: float


@dataclass(frozen=True)
class LipPlan:
    """A 3D-LIP walking pattern: footsteps, support phases and CoM / swing trajectories.

    Attributes:
        scenario: The request it was generated from.
        footsteps: Footsteps 0..N (``footsteps[n].index == n``).
        initial_swing_foot: The foot lifted in phase 0 (index -1).
        phases: Support phases 0..N-1.
    """

    scenario: Scenario
    footsteps: tuple[Footstep, ...]
    initial_swing_foot: Footstep
    phases: tuple[SupportPhase, ...]

    @property
    def duration_s(self) -> float:
        """Total duration, seconds (N support times)."""
        return self.phases[-1].end_time_s

    @property
    def boundary_times_s(self) -> tuple[float, ...]:
        """The N + 1 step-boundary times (touch-downs; 0 is the start), seconds."""
        return (*(phase.start_time_s for phase in self.phases), self.duration_s)

    @property
    def final_heading_rad(self) -> float:
        """Heading of the last footstep, radians."""
        return self.footsteps[-1].heading_rad

    def ground_height_m(self, footstep_index: int) -> float:
        """Return the ground height (metres) under footstep ``footstep_index`` (-1..N)."""
        return self.footstep(footstep_index).ground_height_m

    def footstep(self, index: int) -> Footstep:
        """Return footstep ``index`` (-1 for the initial swing foot, else 0..N)."""
        if index == -1:
            return self.initial_swing_foot
        if not 0 <= index < len(self.footsteps):
            raise IndexError(f"footstep index {index} outside -1..{len(self.footsteps) - 1}")
        return self.footsteps[index]

    def phase_at(self, time_s: float) -> SupportPhase:
        """Return the support phase active at ``time_s`` (seconds, within [0, duration])."""
        if not 0.0 <= time_s <= self.duration_s:
            raise ValueError(f"time {time_s} s outside the plan [0, {self.duration_s}] s")
        starts = [phase.start_time_s for phase in self.phases]
        return self.phases[max(bisect.bisect_right(starts, time_s) - 1, 0)]

    def sample(self, time_s: float) -> LipSample:
        """Return CoM, stance-foot and swing-foot state at ``time_s`` (seconds).

        Raises:
            ValueError: If ``time_s`` is outside [0, duration_s].
        """
        phase = self.phase_at(time_s)
        elapsed = time_s - phase.start_time_s
        com, com_velocity = phase.com_state(elapsed)
        swing, swing_velocity, swing_yaw = phase.swing.state(elapsed)
        stance = self.footsteps[phase.index]
        return LipSample(
            time_s=time_s,
            phase_index=phase.index,
            com_position_m=com,
            com_velocity_mps=com_velocity,
            stance_index=stance.index,
            stance_side=stance.side,
            stance_foot_m=stance.position_m,
            stance_yaw_rad=stance.heading_rad,
            swing_side=self.footsteps[phase.index + 1].side,
            swing_target_index=phase.index + 1,
            swing_foot_m=swing,
            swing_foot_velocity_mps=swing_velocity,
            swing_yaw_rad=float(swing_yaw),
            ground_height_m=stance.ground_height_m,
        )

    def sample_times_s(self, period_s: float) -> NDArray[np.float64]:
        """Return times every ``period_s`` seconds from 0, plus every step boundary, sorted."""
        regular = np.arange(0.0, self.duration_s, period_s)
        return np.unique(np.concatenate([regular, self.boundary_times_s]))
