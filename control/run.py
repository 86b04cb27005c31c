"""Closed-loop walking runs: build the diagram, start on a gait, simulate, detect falls, score.

:func:`run_walking` puts a :class:`~control.walking_controller.WalkingController` in the SAP
simulation of :mod:`control.simulation` (pushes, if any, on the plant's applied spatial force
input), starts the robot on the initial state of a right-stance gait (the fixed-spring
solution mapped onto the compliant model, springs at rest), and advances it in samples of
``1 / sample_rate_hz``, stopping at a fall (or where an ``on_sample`` callback, which may also
set the next command from the state, says so).

Figures (true plant state, SI units):

* fall: pelvis height below ``min_pelvis_height_m`` or torso tilt (angle between the pelvis
  z axis and the world vertical) above ``max_tilt_deg``, checked at every sample;
* measured speed: the pelvis velocity averaged over the last step time (0.4 s) and taken
  along the pelvis heading, so the within-step speed swing of walking averages out;
* ``mean_speed_mps`` and ``speed_rmse_mps`` (against the commanded forward speed): over the
  last ``score_window_s`` (5 s), or over the run after its first step if it is shorter;
* ``mean_lateral_speed_mps``: the pelvis velocity to the left of the heading, averaged over
  two steps (the lateral sway's period) at each sample, then over the score window;
  ``mean_yaw_rate_rps``: the heading's change over the score window per second;
* ``max_torque_ratio``: the largest commanded motor torque over its limit (above 1 the
  command was saturated);
* ``real_time_factor``: simulated time per wall-clock time of the simulator's advance.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from cassie_model.builder import make_plant
from cassie_model.coordinates import CassieCoordinates, pelvis_yaw_rad
from control.commands import CommandSource, Push, PushForce
from control.simulation import SimulationConfig, build_simulation, make_simulator
from control.walking_controller import GaitReference, WalkingConfig, WalkingController, WalkingLog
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
    """

    duration_s: float = 10.0
    sample_rate_hz: float = 50.0
    min_pelvis_height_m: float = 0.55
    max_tilt_deg: float = 45.0
    score_window_s: float = 5.0
    speed_window_s: float = 0.4
    simulation: SimulationConfig = field(default_factory=SimulationConfig)
    controller: WalkingConfig = field(default_factory=WalkingConfig)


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
        mean_speed_mps: mean measured speed over the score window (m/s).
        speed_rmse_mps: RMS of measured minus commanded speed over the window (m/s).
        lateral_speed_mps: measured leftward speed at the sample times (m/s).
        mean_lateral_speed_mps: its mean over the score window (m/s).
        mean_yaw_rate_rps: heading change over the score window per second (rad/s).
        steps: stance switches.
        extrapolated: whether the gait library was asked for a speed outside its range (its
            end gait was used).
        max_torque_ratio: largest |commanded torque| / limit.
        real_time_factor: simulated time per wall-clock time.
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
    mean_speed_mps: float
    speed_rmse_mps: float
    lateral_speed_mps: np.ndarray
    mean_lateral_speed_mps: float
    mean_yaw_rate_rps: float
    steps: int
    extrapolated: bool
    max_torque_ratio: float
    real_time_factor: float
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
            "mean_yaw_rate_rps": self.mean_yaw_rate_rps,
            "steps": self.steps,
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


def _tilt_deg(q: np.ndarray) -> float:
    """Angle (deg) between the pelvis z axis and the world vertical, from the quaternion."""
    w, x, y, _ = q[:4] / np.linalg.norm(q[:4])
    return float(np.degrees(np.arccos(np.clip(1 - 2 * (x * x + y * y), -1.0, 1.0))))


def run_walking(
    reference: GaitReference,
    schedule: CommandSource,
    start: Gait,
    config: RunConfig | None = None,
    *,
    pushes: Sequence[Push] = (),
    progress: Callable[[float], None] | None = None,
    on_sample: Callable[[float, np.ndarray], bool | None] | None = None,
) -> RunResult:
    """Walk the simulated Cassie (module docstring).

    Args:
        reference: right-stance gait library (desired outputs and feedforward).
        schedule: velocity commands: a :class:`~control.commands.CommandSchedule`, or a
            :class:`~control.commands.LiveSchedule` that ``on_sample`` writes.
        start: the gait whose initial state the robot starts in.
        config: run options.
        pushes: external pushes on the pelvis.
        progress: called with the simulated time (s) after every sample.
        on_sample: called after every sample that is not a fall with the time (s) and the
            true plant positions (simulation world frame), e.g. to set the next command from
            the state; returning True ends the run there (e.g. a goal reached).
    """
    config = config if config is not None else RunConfig()
    plant = make_plant(variant=config.simulation.variant)  # the simulated plant's twin
    controller = WalkingController(plant, reference, schedule, config.controller)
    external = PushForce(plant, pushes) if pushes else None
    sim = build_simulation(config.simulation, controller, external_force=external)
    coords = CassieCoordinates(sim.plant)
    q0, v0 = initial_state(coords, start)
    simulator = make_simulator(sim, q0, v0)
    plant_context = sim.plant.GetMyContextFromRoot(simulator.get_context())

    dt = 1.0 / config.sample_rate_hz
    count = int(round(config.duration_s * config.sample_rate_hz))
    times, positions = [0.0], [q0.copy()]
    fall_time, wall = None, 0.0
    for k in range(1, count + 1):
        tic = time.perf_counter()
        simulator.AdvanceTo(k * dt)
        wall += time.perf_counter() - tic
        q = sim.plant.GetPositions(plant_context)
        times.append(k * dt)
        positions.append(q.copy())
        if progress is not None:
            progress(k * dt)
        if q[6] < config.min_pelvis_height_m or _tilt_deg(q) > config.max_tilt_deg:
            fall_time = k * dt
            break
        if on_sample is not None and on_sample(k * dt, q.copy()):
            break
    times_s, positions_a = np.array(times), np.array(positions).T
    speed = _measured_speed(times_s, positions_a, config.speed_window_s)
    lateral = _measured_speed(times_s, positions_a, 2 * config.speed_window_s, lateral=True)
    command = np.array([schedule.at(t).vx_mps for t in times_s])
    window = _score_window(times_s, config)
    error = speed[window] - command[window]
    torques = np.array(controller.log.torque_Nm) if controller.log.torque_Nm else np.zeros((1, 10))
    return RunResult(
        fell=fall_time is not None,
        fall_time_s=fall_time,
        times_s=times_s,
        positions=positions_a,
        speed_mps=speed,
        command_vx_mps=command,
        mean_speed_mps=float(speed[window].mean()),
        speed_rmse_mps=float(np.sqrt(np.mean(error**2))),
        lateral_speed_mps=lateral,
        mean_lateral_speed_mps=float(lateral[window].mean()),
        mean_yaw_rate_rps=_yaw_rate(times_s[window], positions_a[:, window]),
        steps=len(controller.log.touchdown_times_s),
        extrapolated=any(controller.log.clamped),
        max_torque_ratio=float((np.abs(torques) / sim.u_limit_Nm).max()),
        real_time_factor=float(times_s[-1] / wall) if wall > 0 else float("inf"),
        log=controller.log,
        u_limit_Nm=sim.u_limit_Nm,
        actuator_names=coords.actuator_names,
    )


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
        yaw = pelvis_yaw_rad(positions[:, k])
        axis = np.array([-np.sin(yaw), np.cos(yaw)] if lateral else [np.cos(yaw), np.sin(yaw)])
        speed[k] = displacement @ axis / (times_s[k] - times_s[j])
    return speed


def _score_window(times_s: np.ndarray, config: RunConfig) -> np.ndarray:
    """Samples of the score window: the last ``score_window_s``, after the first step."""
    first_step = config.controller.phase.step_time_s
    start = max(times_s[-1] - config.score_window_s, min(first_step, times_s[-1]))
    window = times_s >= start - 1e-9
    return window if window.sum() > 0 else np.ones_like(times_s, dtype=bool)
