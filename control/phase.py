"""Step phase and stance switching of the walking controller.

The phase of a step is ``tau = (t - t_step_start) / step_time_s``, saturated at 1 for the
desired outputs. The stance switches (the swing foot becomes the stance foot and a new step
starts) on swing-foot touchdown: when the swing foot's vertical ground force has exceeded a
threshold for ``touchdown_hold_s`` without a break, once ``tau >= touchdown_min_phase``; or
unconditionally once the unsaturated phase reaches ``max_phase`` (a foot that never meets
the ground must still become the stance foot, or the controller would hold the swing leg in
the air for ever). The hold rejects the brief spikes of a force estimated from spring
deflections in a swinging leg.

The force must also come with the swing foot near the ground: its lowest contact point at
most ``touchdown_max_clearance_m`` above the stance foot's, from the leg kinematics of the
measured state (the ground is flat), because the spring-deflection force ignores the leg's
inertia and a braking swing leg reads a sustained false load with the foot still in the air.

By default the step ends at ``tau = 1`` at the latest, at the gaits' timing. A step can be
given another duration while it runs (:meth:`StepPhase.retime`, the controller's step timing,
:mod:`control.step_timing`): its phase is kept and only the time left changes. The measured
reasons for these defaults are in docs/benchmarks.md ("Reasons behind the controller's
defaults").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cassie_model.outputs import swing_side
from cassie_model.parameters import SIDES


@dataclass(frozen=True)
class PhaseConfig:
    """Timing of a step and the touchdown test.

    Attributes:
        step_time_s: nominal step duration (s), the gaits' 0.4 s.
        touchdown_min_phase: earliest phase at which a ground force counts as touchdown.
        max_phase: unsaturated phase at which the stance switches without touchdown.
        touchdown_force_N: swing-foot vertical ground force that means touchdown (N).
        touchdown_hold_s: how long the force must stay above the threshold (s).
        touchdown_max_clearance_m: highest swing-foot clearance above the stance foot at
            which a force counts as touchdown (m).
    """

    step_time_s: float = 0.4
    touchdown_min_phase: float = 0.5
    max_phase: float = 1.0
    touchdown_force_N: float = 35.0
    touchdown_hold_s: float = 0.004
    touchdown_max_clearance_m: float = 0.03

    def __post_init__(self) -> None:
        if self.step_time_s <= 0 or not 0 <= self.touchdown_min_phase <= 1 <= self.max_phase:
            raise ValueError("need step_time_s > 0 and 0 <= touchdown_min_phase <= 1 <= max_phase")


@dataclass
class StepPhase:
    """The current step: stance side, start time and count.

    Attributes:
        config: timing.
        stance: ``"right"`` or ``"left"``.
        step_start_s: time the current step started (s); after :meth:`retime`, the time it
            would have started at its present duration.
        steps: completed steps (stance switches) so far.
        loaded_since_s: since when the swing-foot force has been above the threshold (s),
            ``None`` while it is not.
        duration_s: this step's duration (s); NaN: ``config.step_time_s``.
    """

    config: PhaseConfig
    stance: str = "right"
    step_start_s: float = 0.0
    steps: int = 0
    loaded_since_s: float | None = None
    duration_s: float = math.nan

    VECTOR_SIZE = 5
    """Entries of :meth:`to_vector`: stance (its index in ``SIDES``), step start (s), steps,
    loaded since (s, NaN for ``None``), duration (s)."""

    def __post_init__(self) -> None:
        if math.isnan(self.duration_s):
            self.duration_s = self.config.step_time_s

    def to_vector(self) -> np.ndarray:
        """The step as numbers (for a Drake discrete state)."""
        return np.array(self.to_values())

    def to_values(self) -> tuple[float, float, float, float]:
        """The entries of :meth:`to_vector` as floats."""
        loaded = math.nan if self.loaded_since_s is None else self.loaded_since_s
        return SIDES.index(self.stance), self.step_start_s, self.steps, loaded, self.duration_s

    @classmethod
    def from_vector(cls, config: PhaseConfig, vector: np.ndarray) -> StepPhase:
        """The step stored by :meth:`to_vector`.

        >>> step = StepPhase(PhaseConfig(), "left", 0.8, 2, None)
        >>> StepPhase.from_vector(step.config, step.to_vector()) == step
        True
        """
        return cls.from_values(config, vector[: cls.VECTOR_SIZE].tolist())

    @classmethod
    def from_values(cls, config: PhaseConfig, values: list[float]) -> StepPhase:
        """The step stored by :meth:`to_values` (its first :data:`VECTOR_SIZE` entries)."""
        stance, start, steps, loaded, duration = values[: cls.VECTOR_SIZE]
        return cls(config, SIDES[int(stance)], start, int(steps),
                   None if math.isnan(loaded) else loaded, duration)  # fmt: skip

    def raw_phase(self, time_s: float) -> float:
        """Unsaturated phase at ``time_s``."""
        return (time_s - self.step_start_s) / self.duration_s

    def remaining_s(self, time_s: float) -> float:
        """Time left at ``time_s`` to this step's planned end, ``tau = 1`` at its present duration
        (s, 0 once past it)."""
        return self.duration_s * (1.0 - self.tau(time_s))

    def retime(self, time_s: float, duration_s: float) -> None:
        """Give this step the duration ``duration_s`` (s, > 0) from ``time_s`` on, at the
        same phase: the time left becomes ``duration_s (1 - tau)``.

        >>> step = StepPhase(PhaseConfig(step_time_s=0.4))
        >>> step.retime(0.2, 0.3)
        >>> round(step.raw_phase(0.2), 12), round(step.remaining_s(0.2), 12)
        (0.5, 0.15)
        """
        raw = self.raw_phase(time_s)
        self.duration_s = float(duration_s)
        self.step_start_s = time_s - raw * self.duration_s

    def tau(self, time_s: float) -> float:
        """Phase at ``time_s``, in [0, 1]."""
        return min(max(self.raw_phase(time_s), 0.0), 1.0)

    def needs_force(self, time_s: float) -> bool:
        """Whether :meth:`update` at ``time_s`` can use the swing-foot force: a force read
        earlier than one hold time before the touchdown window opens cannot decide a
        touchdown, so the caller may pass 0 N there without changing the outcome."""
        config = self.config
        opens = config.touchdown_min_phase - config.touchdown_hold_s / self.duration_s
        return self.raw_phase(time_s) >= opens - 1e-9

    def touchdown(self, time_s: float, swing_force_N: float, clearance_m: float = 0.0) -> bool:
        """Whether the step ends at ``time_s`` given the swing foot's vertical force (N) and
        its clearance above the stance foot (m).

        Call it at every control tick: it tracks how long the force has been high.
        """
        config = self.config
        grounded = clearance_m <= config.touchdown_max_clearance_m
        if swing_force_N <= config.touchdown_force_N or not grounded:
            self.loaded_since_s = None
        elif self.loaded_since_s is None:
            self.loaded_since_s = time_s
        phase = self.raw_phase(time_s)
        if phase >= config.max_phase:
            return True
        return (
            phase >= config.touchdown_min_phase
            and self.loaded_since_s is not None
            and time_s - self.loaded_since_s >= config.touchdown_hold_s - 1e-9
        )

    def update(self, time_s: float, swing_force_N: float, clearance_m: float = 0.0) -> bool:
        """Switch stance if the step ends at ``time_s``; return whether it switched."""
        if not self.touchdown(time_s, swing_force_N, clearance_m):
            return False
        self.stance = swing_side(self.stance)
        self.step_start_s = time_s
        self.steps += 1
        self.loaded_since_s = None
        self.duration_s = self.config.step_time_s
        return True
