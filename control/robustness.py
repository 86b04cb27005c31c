"""Push robustness of the walking controller: the largest push survived, by bisection.

A trial walks at a constant speed, pushes the pelvis horizontally at a phase of the first
step that starts after ``settle_s`` (direction in deg from the world x axis, which is the
walking direction at the start), and counts as survived if the robot has not fallen
``recover_s`` after the push ended (falls as in :mod:`control.run`). The largest force survived
for a fixed duration is found by bisection over ``[0, max_force_N]``, which assumes that a
robot that survives a push also survives every weaker one in the same direction and phase.
"""

from collections.abc import Callable
from dataclasses import dataclass, field

from control.commands import CommandSchedule, Push, VelocityCommand
from control.regulation import RegulationConfig
from control.run import RunConfig, run_walking
from control.walking_controller import GaitReference, WalkingConfig
from optimize.gait import Gait


@dataclass(frozen=True)
class Bisection:
    """Outcome of :func:`largest_survived`.

    Attributes:
        survived: the largest value that survived (0 if none did).
        failed: the smallest value that failed (``None`` if the upper end survived).
        trials: every ``(value, survived)`` tried, in order.
    """

    survived: float
    failed: float | None
    trials: tuple[tuple[float, bool], ...] = field(default_factory=tuple)


def largest_survived(survives: Callable[[float], bool], high: float, iterations: int) -> Bisection:
    """The largest value in ``[0, high]`` for which ``survives`` holds, by bisection.

    ``high`` is tried first; if it survives the search ends there. Otherwise ``iterations``
    halvings of the bracket follow, so the answer is within ``high / 2**iterations`` below
    the true boundary (for a monotone ``survives``).

    >>> result = largest_survived(lambda f: f < 30.0, 100.0, 6)
    >>> result.survived, result.failed
    (29.6875, 31.25)
    """
    if high <= 0 or iterations < 0:
        raise ValueError(f"need high > 0 and iterations >= 0, got {high}, {iterations}")
    trials = []
    if survives(high):
        return Bisection(high, None, ((high, True),))
    trials.append((high, False))
    low, failed = 0.0, high
    for _ in range(iterations):
        middle = (low + failed) / 2
        ok = survives(middle)
        trials.append((middle, ok))
        low, failed = (middle, failed) if ok else (low, middle)
    return Bisection(low, failed, tuple(trials))


@dataclass(frozen=True)
class PushTrial:
    """One push on a walking robot.

    Attributes:
        speed_mps: commanded forward speed (m/s).
        controller: speed regulation, ``"library"`` or ``"lip"``
            (:data:`control.regulation.REGULATORS`).
        direction_deg: push direction from the world x axis towards y (deg).
        step_phase: phase of the step at the push's onset, in [0, 1).
        duration_s: push duration (s).
        force_N: push force (N).
        settle_s: the push comes on the first step that starts after this time (s).
        recover_s: time after the push ends by which the robot must still stand (s).
    """

    speed_mps: float
    controller: str
    direction_deg: float
    step_phase: float
    duration_s: float
    force_N: float = 0.0
    settle_s: float = 3.0
    recover_s: float = 3.0

    def run_config(self) -> RunConfig:
        """A run long enough for the latest onset (two step times after ``settle_s``)."""
        config = WalkingConfig(regulation=RegulationConfig(mode=self.controller))
        step = config.phase.step_time_s
        duration = self.settle_s + 2 * step + self.duration_s + self.recover_s
        return RunConfig(duration_s=duration, controller=config)

    def push(self) -> Push:
        """The push of this trial."""
        return Push(self.force_N, self.settle_s, self.duration_s, self.direction_deg,
                    step_phase=self.step_phase)  # fmt: skip


def push_survived(reference: GaitReference, start: Gait, trial: PushTrial) -> bool:
    """Whether the robot walking on ``reference`` from ``start`` survives ``trial``.

    Raises:
        RuntimeError: the push never began (no step started after ``settle_s``).
    """
    config = trial.run_config()
    schedule = CommandSchedule.constant(VelocityCommand(trial.speed_mps))
    result = run_walking(reference, schedule, start, config, pushes=[trial.push()])
    onset = result.push_onsets_s[0]
    if onset is None:
        if result.fell:
            return False
        raise RuntimeError(f"the push of {trial} never began")
    if result.fell and result.fall_time_s < onset:
        raise RuntimeError(f"the robot fell at {result.fall_time_s:.2f} s before the push")
    return not result.fell
