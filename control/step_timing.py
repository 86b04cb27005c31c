"""Step timing: a step shortened when the 3D-LIP says its foot placement cannot answer the
touchdown speed it is heading for.

Foot placement is bounded (``RegulationConfig.max_offset_rad``), and the centre of mass
diverges from the stance foot as the pendulum falls: after a late push the touchdown velocity
error grows with every millisecond the step still lasts, past what the next placement can
undo. Ending the step sooner is the other lever (as in capture-point step-timing adaptation).

The rule, at every control tick up to ``latest_phase`` of a step: the touchdown velocity
``v_td(r)`` is propagated by the 3D-LIP from the present centre-of-mass state (relative to the
stance foot, heading frame) over a candidate time left ``r``, and compared per axis with the
gait's own prediction at the nominal touchdown (:mod:`control.touchdown_prediction`). The
error's excess over a band per axis (sagittal, lateral) is ``max_i (|e_i| - band_i)``. While
the excess at the time left now is not positive nothing changes; otherwise the step takes the
longest time left, of ``candidates`` evenly spaced down to the shortest step, whose excess is
not positive, or failing that the one of least excess if it is less than now. Only
shortening: a step's time left never grows. Walking keeps within the bands, so it keeps the
gaits' timing.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from planning.lip.pendulum import lip_velocity_mps


@dataclass(frozen=True)
class StepTimingConfig:
    """Settings of the step timing (module docstring).

    Attributes:
        enabled: whether a step may be shortened.
        min_step_time_s: shortest step (s, > 0).
        sagittal_band_mps: predicted touchdown speed error along the heading that the foot
            placement answers alone (m/s, > 0).
        lateral_band_mps: the same across it (m/s, > 0).
        latest_phase: last phase of a step at which it may be shortened (0 to 1).
        candidates: time-left candidates tried between now and the shortest step (>= 2).
    """

    enabled: bool = True
    min_step_time_s: float = 0.3
    sagittal_band_mps: float = 0.8
    lateral_band_mps: float = 0.8
    latest_phase: float = 0.5
    candidates: int = 8

    def __post_init__(self) -> None:
        if not (self.min_step_time_s > 0 and self.sagittal_band_mps > 0
                and self.lateral_band_mps > 0 and 0 <= self.latest_phase <= 1
                and self.candidates >= 2):  # fmt: skip
            raise ValueError(
                f"step timing: need min_step_time_s {self.min_step_time_s} > 0, bands "
                f"{self.sagittal_band_mps}, {self.lateral_band_mps} > 0, latest_phase "
                f"{self.latest_phase} in [0, 1] and candidates {self.candidates} >= 2"
            )


def touchdown_excess_mps(
    com_H: Sequence[float], com_velocity_H: Sequence[float], remaining_s: float,
    gait_touchdown_H: Sequence[float], tc_s: float, config: StepTimingConfig,
) -> float:  # fmt: skip
    """How far the 3D-LIP's touchdown velocity after ``remaining_s`` lies outside the bands
    around the gait's (m/s; not positive: inside both).

    Args:
        com_H: centre of mass from the stance foot (m, heading frame x, y).
        com_velocity_H: its velocity (m/s, heading frame).
        remaining_s: time to the touchdown (s).
        gait_touchdown_H: the gait's predicted touchdown velocity (m/s, heading frame).
        tc_s: pendulum time constant (s).
        config: the bands.

    >>> config = StepTimingConfig(sagittal_band_mps=0.5, lateral_band_mps=0.5)
    >>> touchdown_excess_mps([0.0, 0.0], [1.0, 0.2], 0.0, [0.0, 0.0], 0.3, config)
    0.5
    """
    vx, vy = lip_velocity_mps(com_H, com_velocity_H, remaining_s, tc_s)
    gx, gy = gait_touchdown_H
    return max(abs(vx - gx) - config.sagittal_band_mps, abs(vy - gy) - config.lateral_band_mps)


def shortened_remaining_s(
    com_H: Sequence[float], com_velocity_H: Sequence[float], remaining_s: float,
    shortest_s: float, gait_touchdown_H: Sequence[float], tc_s: float,
    config: StepTimingConfig,
) -> float:  # fmt: skip
    """The time left to touchdown (s) that the step timing gives a step (module docstring).

    Args:
        com_H, com_velocity_H, gait_touchdown_H, tc_s, config: as for
            :func:`touchdown_excess_mps`.
        remaining_s: time left at the step's present duration (s).
        shortest_s: least time left allowed (s).

    A centre of mass that runs away over the stance foot is caught sooner: 0.1 m ahead at
    1 m/s with 0.3 s left would touch down at 1.9 m/s in the pendulum; the step ends early.

    >>> config = StepTimingConfig()
    >>> r = shortened_remaining_s([0.1, 0.0], [1.0, 0.0], 0.3, 0.1, [0.5, 0.0], 0.3, config)
    >>> 0.1 <= r < 0.3
    True
    >>> shortened_remaining_s([0.0, 0.0], [0.5, 0.0], 0.3, 0.1, [0.5, 0.0], 0.3, config)
    0.3
    """
    excess = touchdown_excess_mps(com_H, com_velocity_H, remaining_s, gait_touchdown_H, tc_s,
                                  config)  # fmt: skip
    if excess <= 0.0 or shortest_s >= remaining_s:
        return remaining_s
    best, best_excess = remaining_s, excess
    span = remaining_s - shortest_s
    for k in range(1, config.candidates):
        r = remaining_s - span * k / (config.candidates - 1)
        e = touchdown_excess_mps(com_H, com_velocity_H, r, gait_touchdown_H, tc_s, config)
        if e <= 0.0:
            return r
        if e < best_excess:
            best, best_excess = r, e
    return best
