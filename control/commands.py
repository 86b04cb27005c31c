"""Walking commands (heading-frame velocity and yaw rate, constant or scheduled) and pushes.

A velocity command is ``(vx, vy, yaw rate)`` in the robot's heading frame (x forward, y left,
yaw rate about world z; m/s and rad/s). A schedule is piecewise constant: YAML, a list of
``{time_s, vx_mps, vy_mps, yaw_rate_radps}`` entries (:class:`ScheduleEntry`, read with
``yaml_load_typed``) with increasing times; each entry holds from its time to the next one's,
the first also before its own time. Missing ``vy_mps`` and ``yaw_rate_radps`` are 0.
:class:`ScheduleSource` is a schedule as a Drake source system, whose ``velocity_command``
output the walking controller reads.

A push is a horizontal force on the pelvis (at its frame origin), constant over
``[start_s, start_s + duration_s)``, given as ``FORCE_N:START_S:DURATION_S:DIRECTION`` with
``DIRECTION`` an angle in degrees from the world x axis towards y, or ``x``, ``y``, ``-x``,
``-y``. :class:`PushForce` makes it a Drake system for the plant's applied spatial force input.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce, MultibodyPlant
from pydrake.systems.framework import BasicVector, Context, Diagram, DiagramBuilder, LeafSystem
from pydrake.systems.primitives import TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from cassie_model.coordinates import heading_rotation, pelvis_yaw_rad
from common.config import load_config, require_numbers
from common.velocity_command import CommandError, VelocityCommand

_DIRECTIONS_DEG = {"x": 0.0, "y": 90.0, "-x": 180.0, "-y": 270.0}


@dataclass(frozen=True)
class CommandSchedule:
    """Piecewise-constant velocity commands (see the module docstring).

    Attributes:
        times_s: start time of each command (s), strictly increasing.
        commands: the commands, one per start time.
    """

    times_s: tuple[float, ...]
    commands: tuple[VelocityCommand, ...]

    def __post_init__(self) -> None:
        if not self.commands or len(self.times_s) != len(self.commands):
            raise CommandError("a schedule needs one start time per command, at least one")
        if any(b <= a for a, b in zip(self.times_s, self.times_s[1:], strict=False)):
            raise CommandError(f"schedule times must increase strictly: {list(self.times_s)}")

    @classmethod
    def constant(cls, command: VelocityCommand) -> CommandSchedule:
        """One command held for ever."""
        return cls(times_s=(0.0,), commands=(command,))

    def at(self, time_s: float) -> VelocityCommand:
        """The command in force at ``time_s``."""
        index = int(np.searchsorted(self.times_s, time_s, side="right")) - 1
        return self.commands[max(index, 0)]

    def speeds_mps(self) -> list[float]:
        """Every forward speed the schedule commands (m/s)."""
        return [c.vx_mps for c in self.commands]


class ScheduleSource(Diagram):
    """A schedule as a Drake source system: a zero-order-hold ``TrajectorySource`` (evaluated
    in C++, as it is read at every control tick).

    Output port ``velocity_command``: ``(vx m/s, vy m/s, yaw rate rad/s)`` of the command in
    force at the context's time.

    Args:
        schedule: the commands.
    """

    def __init__(self, schedule: CommandSchedule) -> None:
        super().__init__()
        self.schedule = schedule
        times = [*schedule.times_s, schedule.times_s[-1] + 1.0]
        # the held last command is repeated at the extra break; a time beyond the breaks (or
        # before the first) takes the nearest end's command
        samples = np.column_stack([c.as_array() for c in (*schedule.commands,
                                                          schedule.commands[-1])])  # fmt: skip
        builder = DiagramBuilder()
        source = builder.AddNamedSystem(
            "trajectory", TrajectorySource(PiecewisePolynomial.ZeroOrderHold(times, samples))
        )
        builder.ExportOutput(source.get_output_port(), "velocity_command")
        builder.BuildInto(self)


def schedule_from_samples(times_s: np.ndarray, commands: np.ndarray) -> CommandSchedule:
    """The piecewise-constant schedule of sampled commands ``(3, N)`` at ``times_s`` (N,):
    each sample's command holds until the next sample that differs.

    >>> schedule = schedule_from_samples(np.array([0.0, 1.0, 2.0]),
    ...                                  np.array([[0.5, 0.5, 1.0], [0, 0, 0], [0, 0, 0]]))
    >>> schedule.times_s, schedule.at(1.5).vx_mps
    ((0.0, 2.0), 0.5)
    """
    times, entries = [], []
    for t, (vx, vy, yaw_rate) in zip(times_s, np.asarray(commands).T, strict=True):
        command = VelocityCommand(float(vx), float(vy), float(yaw_rate))
        if not entries or command != entries[-1]:
            times.append(float(t))
            entries.append(command)
    return CommandSchedule(times_s=tuple(times), commands=tuple(entries))


def command_arrows_W(source, times_s: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """The commanded planar velocity of ``source`` (anything with ``at(time_s)``) at each
    time, rotated from the heading frame into the world by the pelvis yaw of ``positions``
    (nq, len(times_s)): (len(times_s), 3), m/s (a replay draws them as metres)."""
    arrows = []
    for t, q in zip(times_s, np.asarray(positions).T, strict=True):
        command = source.at(float(t))
        x_W, y_W = heading_rotation(pelvis_yaw_rad(q)).T @ [command.vx_mps, command.vy_mps]
        arrows.append([x_W, y_W, 0.0])
    return np.array(arrows)


@dataclass(frozen=True)
class ScheduleEntry:
    """One entry of a schedule file.

    Attributes:
        time_s: when the command begins (s).
        vx_mps, vy_mps, yaw_rate_radps: the command (:class:`VelocityCommand`; m/s, rad/s).
    """

    time_s: float
    vx_mps: float
    vy_mps: float = 0.0
    yaw_rate_radps: float = 0.0


@dataclass(frozen=True)
class ScheduleFile:
    """A schedule file: the list of its entries (the file is the list itself).

    Attributes:
        entries: the entries, times increasing.
        schedule: their :class:`CommandSchedule` (built on construction).
    """

    entries: tuple[ScheduleEntry, ...]
    schedule: CommandSchedule = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not self.entries:
            raise CommandError("a schedule is a non-empty list of {time_s, vx_mps, ...} entries")
        for k, entry in enumerate(self.entries):
            require_numbers(entry, ["time_s"], positive=None, error=CommandError,
                            where=f"entries[{k}]")  # fmt: skip
        schedule = CommandSchedule(
            times_s=tuple(float(e.time_s) for e in self.entries),
            commands=tuple(VelocityCommand(e.vx_mps, e.vy_mps, e.yaw_rate_radps)
                           for e in self.entries),
        )  # fmt: skip
        object.__setattr__(self, "schedule", schedule)


def schedule_from_entries(entries: Any) -> CommandSchedule:
    """A schedule from a list of ``{time_s, vx_mps[, vy_mps, yaw_rate_radps]}`` mappings
    (a parsed schedule file).

    Raises:
        CommandError: not a non-empty list of such mappings, unknown or missing keys, values
            that are not numbers, or times that do not increase (one line naming them).
    """
    return load_config(ScheduleFile, document=entries, error=CommandError, what="schedule",
                       list_field="entries").schedule  # fmt: skip


def load_schedule(path: str | os.PathLike[str]) -> CommandSchedule:
    """Read a YAML schedule file (UTF-8, :class:`ScheduleFile`).

    Raises:
        CommandError: an unreadable file, malformed YAML or a bad schedule (one line naming
            the file and the value).
    """
    return load_config(ScheduleFile, path=path, error=CommandError, what="schedule",
                       list_field="entries").schedule  # fmt: skip


@dataclass(frozen=True)
class Push:
    """A constant horizontal force on the pelvis for a while.

    Attributes:
        force_N: magnitude (N), >= 0.
        start_s: onset (s), >= 0.
        duration_s: length (s), > 0.
        direction_deg: direction in the world x-y plane, from x towards y (deg).
    """

    force_N: float
    start_s: float
    duration_s: float
    direction_deg: float
    step_phase: float | None = None

    def __post_init__(self) -> None:
        values = (self.force_N, self.start_s, self.duration_s, self.direction_deg)
        if not all(math.isfinite(x) for x in values):
            raise CommandError(f"push {self} is not finite")
        if self.force_N < 0 or self.start_s < 0 or self.duration_s <= 0:
            raise CommandError("a push needs force >= 0 N, start >= 0 s and duration > 0 s")
        if self.step_phase is not None and not 0.0 <= self.step_phase < 1.0:
            raise CommandError(f"a push's step phase {self.step_phase} is outside [0, 1)")

    def force_W(self, time_s: float, onset_s: float | None = None) -> np.ndarray:
        """The force on the pelvis at ``time_s`` (N, world frame), for a push that begins at
        ``onset_s`` (default ``start_s``)."""
        onset_s = self.start_s if onset_s is None else onset_s
        if not onset_s <= time_s < onset_s + self.duration_s:
            return np.zeros(3)
        angle = math.radians(self.direction_deg)
        return self.force_N * np.array([math.cos(angle), math.sin(angle), 0.0])

    @property
    def impulse_Ns(self) -> float:
        """Force times duration (N s)."""
        return self.force_N * self.duration_s


def parse_push(text: str) -> Push:
    """A push from ``FORCE_N:START_S:DURATION_S:DIRECTION`` (see the module docstring).

    >>> parse_push("50:2:0.2:y").direction_deg
    90.0

    Raises:
        CommandError: malformed text.
    """
    parts = text.split(":")
    if len(parts) != 4:
        raise CommandError(f"push {text!r} is not FORCE_N:START_S:DURATION_S:DIRECTION")
    force, start, duration, direction = parts
    try:
        direction_deg = _DIRECTIONS_DEG.get(direction.strip().lower())
        if direction_deg is None:
            direction_deg = float(direction)
        return Push(float(force), float(start), float(duration), direction_deg)
    except ValueError as e:
        raise CommandError(f"push {text!r}: {e}") from None


class PushForce(LeafSystem):
    """Pushes on the pelvis as externally applied spatial forces (world frame, N).

    Output port 0 ``spatial_forces``: a list of ``ExternallyAppliedSpatialForce`` for the
    plant's ``applied_spatial_force`` input (empty when no push acts). A push with a
    ``step_phase`` begins at that phase of the first step that starts at or after its
    ``start_s``: the system then has a ``touchdown_time`` input (s, the time the current step
    began, e.g. from the walking controller's diagnostics) and latches each onset in its
    discrete state (NaN until known), checked every ``step_time_s / 400``. A numeric parameter
    scales each push's force (1 by default; :meth:`set_force_scales`), so that one diagram and
    one context can be reused for pushes of several strengths.

    Args:
        plant: the simulated plant (for the pelvis body index).
        pushes: the pushes; overlapping ones add.
        step_time_s: the nominal step duration (s) that a step phase is a fraction of.
    """

    def __init__(
        self, plant: MultibodyPlant, pushes: Sequence[Push], step_time_s: float = 0.4
    ) -> None:
        super().__init__()
        self._pelvis = plant.GetBodyByName("pelvis").index()
        self._pushes = tuple(pushes)
        self._step_time_s = step_time_s
        self.phased = any(p.step_phase is not None for p in self._pushes)
        self._scales = self.DeclareNumericParameter(BasicVector(np.ones(len(self._pushes))))
        if self.phased:
            self.DeclareVectorInputPort("touchdown_time", 1)
            self._onsets = self.DeclareDiscreteState(np.full(len(self._pushes), np.nan))
            self.DeclarePeriodicDiscreteUpdateEvent(step_time_s / 400, 0.0, self._latch)
        self.DeclareAbstractOutputPort(
            "spatial_forces",
            lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self._calc,
        )

    def _latch(self, context: Context, state) -> None:
        touchdown = float(self.get_input_port(0).Eval(context)[0])
        onsets = state.get_mutable_vector(self._onsets)
        for k, push in enumerate(self._pushes):
            if push.step_phase is not None and np.isnan(onsets.GetAtIndex(k)):
                if touchdown >= push.start_s - 1e-9:
                    onsets.SetAtIndex(k, touchdown + push.step_phase * self._step_time_s)

    def onsets_s(self, context: Context) -> list[float | None]:
        """When each push began or begins (s), ``None`` for a phased one not yet latched."""
        if not self.phased:
            return [p.start_s for p in self._pushes]
        latched = context.get_discrete_state(self._onsets).value()
        return [p.start_s if p.step_phase is None else
                (None if np.isnan(latched[k]) else float(latched[k]))
                for k, p in enumerate(self._pushes)]  # fmt: skip

    def set_force_scales(self, context: Context, scales: Sequence[float]) -> None:
        """Scale each push's force by ``scales`` (one factor >= 0 per push) in ``context``."""
        values = np.asarray(scales, dtype=float)
        if values.shape != (len(self._pushes),) or not np.all(values >= 0):
            raise CommandError(f"need {len(self._pushes)} force scales >= 0, got {scales}")
        context.get_mutable_numeric_parameter(self._scales).SetFromVector(values)

    def _calc(self, context: Context, output: AbstractValue) -> None:
        t = context.get_time()
        force = np.zeros(3)
        scales = context.get_numeric_parameter(self._scales).value()
        for k, (push, onset) in enumerate(zip(self._pushes, self.onsets_s(context), strict=True)):
            if onset is not None:
                force += scales[k] * push.force_W(t, onset)
        if not force.any():
            output.set_value([])
            return
        applied = ExternallyAppliedSpatialForce()
        applied.body_index = self._pelvis
        applied.p_BoBq_B = np.zeros(3)
        applied.F_Bq_W = SpatialForce(np.zeros(3), force)
        output.set_value([applied])
