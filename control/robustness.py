"""Push robustness of the walking controller: the largest push survived, by bisection.

A trial walks at a constant speed, pushes the pelvis horizontally at a phase of the first
step that starts after ``settle_s`` (direction in deg from the world x axis, which is the
walking direction at the start), and counts as survived if the robot has not fallen
``recover_s`` after the push ended (falls as in :mod:`control.run`). The largest force survived
for a fixed duration is found by bisection over ``[0, max_force_N]``, which assumes that a
robot that survives a push also survives every weaker one in the same direction and phase.

:class:`PushCell` runs the trials of one direction, phase and duration on one diagram: the
walk up to ``settle_s`` is push-free and the same for every force, so it is simulated once and
each force continues from a copy of that context (the push's force scaled by a parameter of
:class:`~control.commands.PushForce`), which ends where one :func:`~control.run.run_walking`
of the whole trial would.
"""

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.analysis import SimulatorStatus
from pydrake.systems.framework import Context, EventStatus

from cassie_model.coordinates import CassieCoordinates
from control.commands import CommandSchedule, Push, VelocityCommand
from control.regulation import RegulationConfig
from control.run import (
    RunConfig,
    build_walking_diagram,
    has_fallen,
    initial_state,
)
from control.simulation import make_simulator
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


class PushCell:
    """The trials of one direction, step phase and duration of ``trial`` (its force aside),
    continuing from one push-free walk up to ``trial.settle_s`` (module docstring).

    Raises:
        RuntimeError: the robot fell before ``settle_s``.
    """

    def __init__(self, reference: GaitReference, start: Gait, trial: PushTrial) -> None:
        self.trial = trial
        self._config = trial.run_config()
        schedule = CommandSchedule.constant(VelocityCommand(trial.speed_mps))
        unit = dataclasses.replace(trial, force_N=1.0).push()
        self._loop = build_walking_diagram(reference, schedule, self._config, pushes=[unit])
        sim = self._loop.sim
        q0, v0 = initial_state(CassieCoordinates(sim.plant), start)
        self._simulator = make_simulator(sim, q0, v0)
        self._ground = self._config.simulation.terrain.height_function()
        self._simulator.set_monitor(self._monitor)
        pushes = self._loop.pushes
        pushes.set_force_scales(pushes.GetMyMutableContextFromRoot(
            self._simulator.get_mutable_context()), [0.0])  # fmt: skip
        if self._advance(trial.settle_s):
            raise RuntimeError(f"the robot fell before {trial.settle_s} s, before any push")
        self._settled = self._simulator.get_context().Clone()

    def _monitor(self, context: Context) -> EventStatus:
        plant = self._loop.sim.plant
        if has_fallen(plant.GetPositions(plant.GetMyContextFromRoot(context)), self._config,
                      self._ground):  # fmt: skip
            return EventStatus.ReachedTermination(self._loop.sim.diagram, "fell")
        return EventStatus.Succeeded()

    def _advance(self, time_s: float) -> bool:
        """Advance to ``time_s``; whether the run ended at a fall."""
        status = self._simulator.AdvanceTo(time_s)
        return status.reason() == SimulatorStatus.ReturnReason.kReachedTerminationCondition

    def samples(self) -> tuple[np.ndarray, np.ndarray]:
        """The true plant state of the last :meth:`survives`, from the start: sample times (s)
        and ``[q; v]`` (nq + nv, samples), one sample per time (the copy's restart at
        ``settle_s`` logs that time again; the later sample is kept)."""
        log = self._loop.state_log.FindLog(self._simulator.get_context())
        times_s = log.sample_times()
        keep = np.append(np.diff(times_s) > 1e-12, True)
        return times_s[keep], log.data()[:, keep]

    def survives(self, force_N: float) -> bool:
        """Whether the robot survives this cell's push with force ``force_N`` (N).

        Raises:
            RuntimeError: the push never began (no step started after ``settle_s``).
        """
        context = self._settled.Clone()
        pushes = self._loop.pushes
        pushes.set_force_scales(pushes.GetMyMutableContextFromRoot(context), [force_N])
        self._simulator.reset_context(context)
        self._simulator.Initialize()  # the event times of the settled context, not the last run's
        fell = self._advance(self._config.duration_s)
        root = self._simulator.get_context()
        onset = pushes.onsets_s(pushes.GetMyContextFromRoot(root))[0]
        if onset is None:
            if fell:
                return False
            raise RuntimeError(f"the push of {self.trial} never began")
        if fell and root.get_time() < onset:
            raise RuntimeError(f"the robot fell at {root.get_time():.2f} s before the push")
        return not fell
