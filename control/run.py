"""Closed-loop walking runs: build the diagram, start on a gait, simulate, detect falls, score.

:func:`build_walking_diagram` makes the closed loop one Drake diagram on one plant: the SAP
simulation of :mod:`control.simulation`, the :class:`~control.walking_controller.WalkingController`
on its state estimate, a command source on the controller's ``velocity_command`` input (a
schedule, or a system such as guidance that reads the estimate), pushes on the plant's applied
spatial force input, and loggers of the true state, the commands (at ``sample_rate_hz``) and the
controller's diagnostics. :func:`run_walking` starts the robot on the initial state of a
right-stance gait (the fixed-spring solution mapped onto the compliant model, springs at rest)
and advances it to the run's end; the simulator's monitor ends it early at a fall or when the
command source is finished.

Figures (true plant state, SI units):

* fall: pelvis height above the ground under it below ``min_pelvis_height_m`` or torso tilt
  (angle between the pelvis z axis and the world vertical) above ``max_tilt_deg``, checked
  at every simulator step;
* measured speed: the pelvis velocity averaged over the last step time (0.4 s) and taken
  along the pelvis heading, so the within-step speed swing of walking averages out;
* ``mean_speed_mps`` and ``speed_rmse_mps`` (against the commanded forward speed): over the
  last ``score_window_s`` (5 s), or over the run after its first step if it is shorter;
* ``mean_lateral_speed_mps``: the pelvis velocity to the left of the heading, averaged over
  two steps (the lateral sway's period) at each sample, then over the score window;
  ``mean_yaw_rate_radps``: the heading's change over the score window per second;
* ``max_torque_ratio``: the largest commanded motor torque over its limit (above 1 the
  command was saturated);
* ``real_time_factor``: simulated time per wall-clock time of the simulator's advance.
"""

from __future__ import annotations

import math
import struct
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, DiagramBuilder, EventStatus, LeafSystem
from pydrake.systems.primitives import Demultiplexer, LogVectorOutput, VectorLogSink

from cassie_model.builder import make_plant
from cassie_model.coordinates import CassieCoordinates, heading_rotation, pelvis_yaw_rad
from control.commands import (
    CommandSchedule,
    Push,
    PushForce,
    ScheduleSource,
    schedule_from_samples,
)
from control.simulation import (
    CassieSimulation,
    SimulationConfig,
    add_simulated_cassie,
    make_simulator,
)
from control.walking_controller import (
    DIAGNOSTICS_SIZE,
    GaitReference,
    WalkingConfig,
    WalkingController,
    WalkingLog,
)
from optimize.gait import Gait


@dataclass(frozen=True)
class RunConfig:
    """Options of a closed-loop run.

    Attributes:
        duration_s: simulated time (s).
        sample_rate_hz: rate of the recorded positions and of the fall checks (Hz).
        min_pelvis_height_m: a pelvis lower than this is a fall (m).
        max_tilt_deg: a torso tilted more than this from upright is a fall (deg).
        score_window_s: the speed figures cover the last this many seconds (s).
        speed_window_s: averaging window of the measured speed (s).
        simulation: the plant and contact options.
        controller: the walking controller options.
        known_terrain: the controller is told the simulated terrain's heights and looks each
            step's gait up at the step height of its predicted footstep; otherwise the
            terrain is a disturbance it is not told of.
    """

    duration_s: float = 10.0
    sample_rate_hz: float = 50.0
    min_pelvis_height_m: float = 0.55
    max_tilt_deg: float = 45.0
    score_window_s: float = 5.0
    speed_window_s: float = 0.4
    simulation: SimulationConfig = field(default_factory=SimulationConfig)
    controller: WalkingConfig = field(default_factory=WalkingConfig)
    known_terrain: bool = False


@dataclass
class RunResult:
    """A finished run.

    Attributes:
        fell: whether the robot fell.
        fall_time_s: time of the fall (s), ``None`` if it did not fall.
        times_s: sample times (s).
        positions: (nq, len(times_s)) plant positions at those times.
        speed_mps: measured forward speed at those times (m/s, see the module docstring).
        command_vx_mps: commanded forward speed at those times (m/s).
        commands: the commands of the run as a piecewise-constant schedule (sampled at the
            sample times).
        mean_speed_mps: mean measured speed over the score window (m/s).
        speed_rmse_mps: RMS of measured minus commanded speed over the window (m/s).
        lateral_speed_mps: measured leftward speed at the sample times (m/s).
        mean_lateral_speed_mps: its mean over the score window (m/s).
        lateral_speed_rmse_mps: RMS of it minus the commanded lateral speed over the window
            (m/s).
        mean_yaw_rate_radps: heading change over the score window per second (rad/s).
        steps: stance switches.
        shortened_steps_s: planned duration (s) of each step the step timing shortened
            (:mod:`control.step_timing`), in order.
        extrapolated: whether the gait library was asked for a speed outside its range (its
            end gait was used).
        max_torque_ratio: largest |commanded torque| / limit.
        real_time_factor: simulated time per wall-clock time.
        push_onsets_s: when each push began (s), ``None`` for one whose step never came.
        log: the controller's diagnostics.
        u_limit_Nm: motor torque limits (N m), actuator order.
        actuator_names: motor names, actuator order.
    """

    fell: bool
    fall_time_s: float | None
    times_s: np.ndarray
    positions: np.ndarray
    speed_mps: np.ndarray
    command_vx_mps: np.ndarray
    commands: CommandSchedule
    mean_speed_mps: float
    speed_rmse_mps: float
    lateral_speed_mps: np.ndarray
    mean_lateral_speed_mps: float
    lateral_speed_rmse_mps: float
    mean_yaw_rate_radps: float
    steps: int
    shortened_steps_s: list[float]
    extrapolated: bool
    max_torque_ratio: float
    real_time_factor: float
    push_onsets_s: list[float | None]
    log: WalkingLog
    u_limit_Nm: np.ndarray
    actuator_names: list[str]

    def summary(self) -> dict:
        """The figures as plain JSON-able data."""
        return {
            "fell": self.fell,
            "fall_time_s": self.fall_time_s,
            "mean_speed_mps": self.mean_speed_mps,
            "speed_rmse_mps": self.speed_rmse_mps,
            "mean_lateral_speed_mps": self.mean_lateral_speed_mps,
            "lateral_speed_rmse_mps": self.lateral_speed_rmse_mps,
            "mean_yaw_rate_radps": self.mean_yaw_rate_radps,
            "steps": self.steps,
            "steps_shortened": len(self.shortened_steps_s),
            "shortest_step_s": min(self.shortened_steps_s, default=None),
            "extrapolated": self.extrapolated,
            "max_torque_ratio": self.max_torque_ratio,
            "real_time_factor": self.real_time_factor,
            "duration_s": float(self.times_s[-1]),
        }


def initial_state(coords: CassieCoordinates, gait: Gait) -> tuple[np.ndarray, np.ndarray]:
    """The gait's first state on the simulated model: springs at rest, spring rates zero.

    Args:
        coords: coordinates of the simulated (compliant) plant.
        gait: a right-stance gait of the fixed-spring model.
    """
    fixed = CassieCoordinates(make_plant(variant="fixed"))
    q0 = coords.transfer(gait.q[0], fixed)
    v0 = np.zeros(coords.num_velocities)
    for name, value in zip(fixed.velocity_names, gait.v[0], strict=True):
        v0[coords.v_index(name)] = value
    return q0, v0


def has_fallen(q: np.ndarray, config: RunConfig,
               ground: Callable[[float, float], float] | None = None) -> bool:  # fmt: skip
    """Whether the plant positions ``q`` count as a fall under ``config`` (module docstring).

    The pelvis height is taken above the ground under the pelvis, ``ground(x, y)`` (m; None:
    flat ground at 0; pass ``config.simulation.terrain.height_function()``, made once), so that
    walking down a slope or into a pit is not a fall. The tilt test compares cosines: the
    pelvis z axis's vertical component, from the quaternion, against the cosine of
    ``max_tilt_deg`` (checked at every simulator step, so kept to a few float operations).

    >>> tilted = np.array([math.cos(0.4), math.sin(0.4), 0, 0, 0, 0, 1.0])  # 45.8 deg roll
    >>> has_fallen(tilted, RunConfig()), has_fallen(np.array([1.0, 0, 0, 0, 0, 0, 1]), RunConfig())
    (True, False)
    >>> downhill = np.array([1.0, 0, 0, 0, 6.0, 0, 0.5])  # 0.5 m above the world origin
    >>> has_fallen(downhill, RunConfig()), has_fallen(downhill, RunConfig(), lambda x, y: -0.5)
    (True, False)
    """
    return _pelvis_fell(q[:7].tolist(), *_fall_thresholds(config), ground)


def _pelvis_fell(pose: Sequence[float], min_height_m: float, min_cosine: float,
                 ground: Callable[[float, float], float] | None) -> bool:  # fmt: skip
    """The fall test on the pelvis pose ``(w, x, y, z, px, py, pz)`` (quaternion, position m),
    with :func:`_fall_thresholds` and the ground of :func:`has_fallen`."""
    w, x, y, z, px, py, height = pose
    if ground is not None:
        height -= ground(px, py)
    cosine = 1.0 - 2.0 * (x * x + y * y) / (w * w + x * x + y * y + z * z)
    return height < min_height_m or cosine < min_cosine


_PELVIS = struct.Struct("7d").unpack_from
"""The pelvis quaternion and position ``q[:7]`` from a buffer of the plant state."""


def _fall_thresholds(config: RunConfig) -> tuple[float, float]:
    """(lowest pelvis height (m), lowest cosine of the torso tilt) of ``config``'s fall test."""
    return config.min_pelvis_height_m, math.cos(math.radians(config.max_tilt_deg))


class CommandSystem(Protocol):
    """A command source for :func:`run_walking`: a Drake ``LeafSystem`` with a
    ``velocity_command`` output ``(vx m/s, vy m/s, yaw rate rad/s)``, optionally a
    ``state_estimate`` input (wired to the simulation's estimate), that says when its task is
    done (e.g. a goal reached)."""

    def finished(self, context: Context) -> bool:
        """Whether the run may end, at the system's own ``context``."""
        ...


@dataclass
class WalkingDiagram:
    """The closed loop as one Drake diagram: plant, estimate, controller, commands, loggers.

    Attributes:
        sim: the simulation (diagram and plant handles).
        controller: the walking controller.
        commands: the command source.
        state_log: samples of the true plant state at the run's sample rate.
        command_log: samples of the command source's output at the same times.
        diagnostics_log: samples of the controller's ``diagnostics`` output.
        pushes: the push system, or ``None`` without pushes.
    """

    sim: CassieSimulation
    controller: WalkingController
    commands: LeafSystem
    state_log: VectorLogSink
    command_log: VectorLogSink
    diagnostics_log: VectorLogSink
    pushes: PushForce | None = None


CommandFactory = Callable[[MultibodyPlant], LeafSystem]
"""Makes a :class:`CommandSystem` on the simulated plant (for its sizes and frames)."""


def build_walking_diagram(
    reference: GaitReference,
    commands: CommandSchedule | CommandFactory,
    config: RunConfig,
    pushes: Sequence[Push] = (),
) -> WalkingDiagram:
    """Wire the walking controller, its commands, pushes and loggers to one simulated plant.

    Args:
        reference: right-stance gait library.
        commands: a schedule (made a :class:`~control.commands.ScheduleSource`) or a
            factory of a :class:`CommandSystem` on the simulated plant (e.g. guidance reading
            the state estimate).
        config: run options.
        pushes: external pushes on the pelvis.
    """
    parts = add_simulated_cassie(DiagramBuilder(), config.simulation)
    builder, plant = parts.builder, parts.plant
    controller = builder.AddNamedSystem(
        "walking_controller",
        WalkingController(plant, reference, config.controller,
                          terrain=config.simulation.terrain if config.known_terrain else None),
    )  # fmt: skip
    builder.Connect(parts.estimate, controller.GetInputPort("state_estimate"))
    builder.Connect(controller.GetOutputPort("motor_torque"), parts.saturation.get_input_port())
    source = ScheduleSource(commands) if isinstance(commands, CommandSchedule) else commands(plant)
    builder.AddNamedSystem("commands", source)
    if source.HasInputPort("state_estimate"):
        builder.Connect(parts.estimate, source.GetInputPort("state_estimate"))
    command = source.GetOutputPort("velocity_command")
    builder.Connect(command, controller.GetInputPort("velocity_command"))
    push = None
    if pushes:
        step_time_s = config.controller.phase.step_time_s
        push = builder.AddNamedSystem("pushes", PushForce(plant, pushes, step_time_s))
        builder.Connect(push.GetOutputPort("spatial_forces"),
                        plant.get_applied_spatial_force_input_port())  # fmt: skip
        if push.phased:
            touchdown = builder.AddNamedSystem(
                "touchdown_time", Demultiplexer([DIAGNOSTICS_SIZE - 1, 1])
            )
            builder.Connect(controller.GetOutputPort("diagnostics"), touchdown.get_input_port())
            builder.Connect(touchdown.get_output_port(1), push.GetInputPort("touchdown_time"))
    period = 1.0 / config.sample_rate_hz
    state_log = LogVectorOutput(plant.get_state_output_port(), builder, period)
    command_log = LogVectorOutput(command, builder, period)
    diagnostics = controller.GetOutputPort("diagnostics")
    diagnostics_log = LogVectorOutput(diagnostics, builder, config.controller.log_period_s)
    return WalkingDiagram(parts.build(), controller, source, state_log, command_log,
                          diagnostics_log, push)  # fmt: skip


def run_walking(
    reference: GaitReference,
    commands: CommandSchedule | CommandFactory,
    start: Gait,
    config: RunConfig | None = None,
    *,
    pushes: Sequence[Push] = (),
    progress: Callable[[float], None] | None = None,
) -> RunResult:
    """Walk the simulated Cassie (module docstring).

    The run ends at ``config.duration_s``, at a fall, or when a :class:`CommandSystem`
    source says it is finished; the simulator's monitor checks both at every step.

    Args:
        reference: right-stance gait library (desired outputs and feedforward).
        commands: a schedule, or a factory of a :class:`CommandSystem`.
        start: the gait whose initial state the robot starts in.
        config: run options.
        pushes: external pushes on the pelvis.
        progress: called with the simulated time (s) about every sample period.
    """
    config = config if config is not None else RunConfig()
    loop = build_walking_diagram(reference, commands, config, pushes)
    sim = loop.sim
    coords = CassieCoordinates(sim.plant)
    q0, v0 = initial_state(coords, start)
    simulator = make_simulator(sim, q0, v0)
    root = simulator.get_context()
    plant_context = sim.plant.GetMyContextFromRoot(root)
    # the plant's one discrete state vector, [q; v] (live output ports: no other state), as
    # one view made here (a buffer): the simulator writes every step's state into the same memory
    x = memoryview(plant_context.get_discrete_state_vector().value())
    min_height_m, min_cosine = _fall_thresholds(config)
    ground = config.simulation.terrain.height_function()  # None on flat ground
    succeeded = EventStatus.Succeeded()
    source_context = loop.commands.GetMyContextFromRoot(root)
    finished = getattr(loop.commands, "finished", None)
    period = 1.0 / config.sample_rate_hz
    ending: dict[str, float | str] = {}
    next_report = [period]

    # called after every plant step: has_fallen's test on the view, and nothing else where
    # there is nothing else to check (the Python run at every step is most of the monitor's
    # cost)
    def monitor(context: Context) -> EventStatus:
        if _pelvis_fell(_PELVIS(x), min_height_m, min_cosine, ground):
            ending.update(reason="fell", time_s=context.get_time())
            return EventStatus.ReachedTermination(sim.diagram, "fell")
        if finished is not None and finished(source_context):
            ending.update(reason="finished", time_s=context.get_time())
            return EventStatus.ReachedTermination(sim.diagram, "finished")
        if progress is not None and context.get_time() >= next_report[0]:
            progress(context.get_time())
            next_report[0] = context.get_time() + period
        return succeeded

    simulator.set_monitor(monitor)
    tic = time.perf_counter()
    simulator.AdvanceTo(config.duration_s)
    wall = time.perf_counter() - tic
    end_time = root.get_time()
    times_s, samples = _samples(loop.state_log.FindLog(root), end_time)
    _, command_samples = _samples(loop.command_log.FindLog(root), end_time)
    if times_s[-1] < end_time - 1e-9:  # the state at the end, if between samples
        times_s = np.append(times_s, end_time)
        samples = np.column_stack([samples, sim.plant.GetPositionsAndVelocities(plant_context)])
        command_samples = np.column_stack(
            [command_samples, loop.commands.GetOutputPort("velocity_command").Eval(source_context)]
        )
    positions_a = samples[: coords.num_positions]
    log = WalkingLog.from_samples(loop.diagnostics_log.FindLog(root).data())
    speed = _measured_speed(times_s, positions_a, config.speed_window_s)
    lateral = _measured_speed(times_s, positions_a, 2 * config.speed_window_s, lateral=True)
    command = command_samples[0]
    window = _score_window(times_s, config)
    error = speed[window] - command[window]
    fell = ending.get("reason") == "fell"
    torques = log.torque_Nm if len(log.torque_Nm) else np.zeros((1, 10))
    return RunResult(
        fell=fell,
        fall_time_s=float(ending["time_s"]) if fell else None,
        times_s=times_s,
        positions=positions_a,
        speed_mps=speed,
        command_vx_mps=command,
        commands=schedule_from_samples(times_s, command_samples),
        mean_speed_mps=float(speed[window].mean()),
        speed_rmse_mps=float(np.sqrt(np.mean(error**2))),
        lateral_speed_mps=lateral,
        mean_lateral_speed_mps=float(lateral[window].mean()),
        lateral_speed_rmse_mps=float(
            np.sqrt(np.mean((lateral[window] - command_samples[1][window]) ** 2))
        ),
        mean_yaw_rate_radps=_yaw_rate(times_s[window], positions_a[:, window]),
        steps=len(log.touchdown_times_s),
        shortened_steps_s=log.shortened_steps_s(config.controller.phase.step_time_s),
        extrapolated=bool(np.any(log.clamped)),
        max_torque_ratio=float((np.abs(torques) / sim.u_limit_Nm).max()),
        real_time_factor=float(end_time / wall) if wall > 0 else float("inf"),
        push_onsets_s=[]
        if loop.pushes is None
        else loop.pushes.onsets_s(loop.pushes.GetMyContextFromRoot(root)),  # fmt: skip
        log=log,
        u_limit_Nm=sim.u_limit_Nm,
        actuator_names=coords.actuator_names,
    )


def _samples(log, end_time_s: float) -> tuple[np.ndarray, np.ndarray]:
    """A logger's sample times and data up to ``end_time_s``, each time once."""
    times, first = np.unique(log.sample_times(), return_index=True)
    keep = times <= end_time_s + 1e-9
    return times[keep], log.data()[:, first][:, keep]


def _yaw_rate(times_s: np.ndarray, positions: np.ndarray) -> float:
    """Heading change from the first to the last sample per second (rad/s)."""
    if len(times_s) < 2:
        return 0.0
    yaw = np.unwrap([pelvis_yaw_rad(q) for q in positions.T])
    return float((yaw[-1] - yaw[0]) / (times_s[-1] - times_s[0]))


def _measured_speed(
    times_s: np.ndarray, positions: np.ndarray, window_s: float, lateral: bool = False
) -> np.ndarray:
    """Pelvis velocity over the last ``window_s`` along the heading (m/s), or to its left
    with ``lateral``, per sample."""
    speed = np.zeros(len(times_s))
    for k in range(1, len(times_s)):
        j = int(np.searchsorted(times_s, times_s[k] - window_s - 1e-9))
        j = min(max(j, 0), k - 1)
        displacement = positions[4:6, k] - positions[4:6, j]
        axis = heading_rotation(pelvis_yaw_rad(positions[:, k]))[1 if lateral else 0]
        speed[k] = displacement @ axis / (times_s[k] - times_s[j])
    return speed


def _score_window(times_s: np.ndarray, config: RunConfig) -> np.ndarray:
    """Samples of the score window: the last ``score_window_s``, after the first step."""
    first_step = config.controller.phase.step_time_s
    start = max(times_s[-1] - config.score_window_s, min(first_step, times_s[-1]))
    window = times_s >= start - 1e-9
    return window if window.sum() > 0 else np.ones_like(times_s, dtype=bool)
