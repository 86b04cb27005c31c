"""Virtual-constraint walking controller of the floating compliant Cassie, on its 10 motors.

Every control period (1 ms by default: two plant steps) the controller reads the state
estimate and:

1. **Phase and stance** (:mod:`control.phase`): ``tau = (t - t_step_start) / 0.4 s``; the
   stance switches on swing-foot touchdown, sensed as the swing foot's vertical ground force
   estimated from its leaf-spring deflections (:class:`control.estimation.FootLoadEstimator`)
   above 35 N with the swing foot within 0.03 m of the stance foot's height (leg
   kinematics) once ``tau >= 0.5``, or at ``tau = 1`` regardless. With a later limit
   (``PhaseConfig.max_phase > 1``) the swing leg reaches down past ``tau = 1`` without
   touchdown (its length target grows at 0.3 m/s). Up to half a step, the step is shortened
   (down to 0.3 s, at its phase) where the 3D-LIP's touchdown velocity leaves the band that
   foot placement answers (:mod:`control.step_timing`, ``library`` regulation only).
2. **Desired outputs** ``h_d(tau)``, ``dh_d/dtau`` and feedforward torques ``u_ff(tau)`` from
   the reference (a gait library, right stance; mirrored for left stance: the roll and yaw
   outputs and the hip roll and yaw motors change sign, left and right motors swap), looked
   up at a speed that is constant within a step and moves towards the commanded speed by at
   most 0.1 m/s per step.
3. **Regulation** (:mod:`control.regulation`): offsets on swing leg pitch and roll (speed)
   and swing hip yaw (turning), blended in over the step, by the ``library`` rule (sagittal:
   a windowed velocity estimate, and the 3D-LIP prediction where the two differ beyond a
   dead band; lateral: the 3D-LIP prediction of the touchdown velocity against the gait's
   own, :mod:`control.touchdown_prediction`) or the ``lip`` baseline;
   the swing leg length is lengthened with them so that the foot keeps its depth below the
   hip (:func:`control.regulation.keep_foot_depth`), and from ``tau = 0.75`` on by up to 3 cm
   more, so that the foot lands moving down (``WalkingConfig.landing_extension_m``). The
   turning offset regulates the heading walked: the pelvis yaw less the gait's own pelvis yaw
   at the same speed and phase (a gait may swing the pelvis about its walking direction
   within a step), against the integral of the commanded yaw rate.
4. **Start-of-step blending**: at touchdown the errors ``h0 - h_d`` of the outputs other than
   torso roll and pitch (and their phase rates) are added to ``h_d`` and decay to zero by a
   cubic over ``tau < 0.3``, so the new step starts without a torque jump; the torso is
   regulated without it.
5. **Torques**: on the nine motors but the stance toe,
   ``u = u_ff + Kp (J^-1 (h_d - h0)) + Kd (J^-1 (dh_d/dt - dh0/dt|rigid))``, with ``J`` the
   9 x 9 foot-fixed output Jacobian (:mod:`control.output_kinematics`) and ``h0`` the outputs,
   both at the *measured* state, spring deflections included. ``J^-1 (h_d - h0)`` is one
   Newton step of inverse kinematics of the desired outputs: the law is a joint-level PD
   towards motor angles that realize the outputs (Gong et al. 2019), and torso pitch and
   roll are regulated through the stance hip. The damping acts on the output rates the
   motors and the floating base cause, spring deflection rates removed
   (:attr:`control.output_kinematics.OutputState.hdot_rigid`), so that the undamped ringing
   of the unloaded swing leg's leaf springs does not enter the damping term. The stance toe
   gets the gait's feedforward, zero: the stance ankle is passive, as in the optimized gaits.
   The gaits' double support is instantaneous (an impact), but the trailing foot of the
   robot keeps part of the weight for a while after the touchdown: its leg's swing
   feedforward (at ``tau = 0`` a strong knee flexion in backward walking) is scaled by the
   share of the load its foot has shed since the switch (estimated from its springs), never
   decreasing, and applied in full from ``tau = blend_phase`` at the latest.

The feedforward is the optimized gait's torques (fixed-spring model); everything else is
feedback. Controller state (phase, velocity estimates, blending offsets, heading command,
velocity-error integral) lives in the Drake context as one discrete-state vector
(:class:`WalkingMemory`); the torque command is a discrete state too, updated by a periodic
discrete-update event at the same time as the plant's step, so the plant applies the torque
computed at the previous control tick (one period of delay).
"""

from __future__ import annotations

import dataclasses
import math
import operator
import struct
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, DiscreteValues, LeafSystem

from cassie_model.coordinates import (
    CassieCoordinates,
    heading_rotation,
    quaternion_yaw_rad,
    to_heading,
)
from cassie_model.outputs import OUTPUT_MIRROR_SIGN, swing_side
from cassie_model.parameters import SIDES
from control.commands import VelocityCommand
from control.estimation import FootLoadEstimator, VelocityEstimator
from control.footstep import FootstepConfig, plan_footstep, plan_footsteps, terrain_is_level
from control.output_kinematics import OutputKinematics, OutputState
from control.phase import PhaseConfig, StepPhase
from control.regulation import (
    RegulationConfig,
    blend,
    heading_offset,
    keep_foot_depth,
    leg_angles_for_foot,
    library_offsets,
    lip_foot_offset_H,
    stride_shift_mps,
)
from control.state_kinematics import StateKinematics, solve
from control.step_timing import StepTimingConfig, shortened_remaining_s
from control.terrain import Terrain
from control.touchdown_prediction import (
    LateralTouchdownPrediction,
    NominalTouchdownPrediction,
    com_state_values_H,
    predicted_touchdown_velocity_values_H,
)
from gaitlib.core.library import SpeedSlice
from optimize.gait import Gait
from planning.lip.pendulum import time_constant_s

BLENDED_OUTPUTS = np.array([1, 3, 4, 5, 6, 7, 8])
"""Outputs whose start-of-step error is blended out (all but torso roll and pitch)."""
SWING_ROLL, SWING_YAW, SWING_PITCH, SWING_LENGTH = 4, 5, 6, 7


class GaitReference(Protocol):
    """What the controller needs of a gait library (right stance, SI units)."""

    def at_speed(self, speed_mps: float) -> SpeedSlice:
        """Desired outputs and feedforward by phase at a speed (right stance)."""

    def at(self, speed_mps: float, step_height_m: float = 0.0,
           lateral_speed_mps: float = 0.0) -> SpeedSlice:  # fmt: skip
        """The same at a speed, step height (m) and lateral speed (m/s); a library without
        such gaits holds its flat ones and says so in ``clamped_axes``."""

    @property
    def speeds(self) -> np.ndarray:
        """The speeds of the stored gaits (m/s)."""

    def gait(self, speed_mps: float) -> Gait:
        """The stored gait nearest a speed (for its touchdown-velocity predictions)."""


def _stance_kp() -> dict[str, float]:
    return {"hip_roll": 400.0, "hip_yaw": 200.0, "hip_pitch": 400.0, "knee": 400.0, "toe": 0.0}


def _stance_kd() -> dict[str, float]:
    return {"hip_roll": 10.0, "hip_yaw": 4.0, "hip_pitch": 20.0, "knee": 12.0, "toe": 0.0}


def _swing_kp() -> dict[str, float]:
    return {"hip_roll": 300.0, "hip_yaw": 150.0, "hip_pitch": 300.0, "knee": 300.0, "toe": 60.0}


def _swing_kd() -> dict[str, float]:
    return {"hip_roll": 5.0, "hip_yaw": 3.0, "hip_pitch": 5.0, "knee": 5.0, "toe": 1.0}


@dataclass(frozen=True)
class WalkingGains:
    """Joint-level PD gains per motor kind, for the stance and the swing leg.

    Attributes:
        stance_kp_Nm_per_rad: stance-leg stiffness by kind (``"hip_roll"``, ..., ``"toe"``).
        stance_kd_Nms_per_rad: stance-leg damping by kind.
        swing_kp_Nm_per_rad: swing-leg stiffness by kind.
        swing_kd_Nms_per_rad: swing-leg damping by kind.

    The stance gains' ``"toe"`` entries are unused: the stance toe is passive. The stance
    hip pitch and knee damping also damp the loaded leg's bounce on its leaf springs after a
    touchdown (the measured reasons: docs/benchmarks.md, "Reasons behind the controller's
    defaults").
    """

    stance_kp_Nm_per_rad: dict[str, float] = field(default_factory=_stance_kp)
    stance_kd_Nms_per_rad: dict[str, float] = field(default_factory=_stance_kd)
    swing_kp_Nm_per_rad: dict[str, float] = field(default_factory=_swing_kp)
    swing_kd_Nms_per_rad: dict[str, float] = field(default_factory=_swing_kd)


@dataclass(frozen=True)
class WalkingConfig:
    """Everything the walking controller is configured with.

    Attributes:
        control_period_s: controller update period (s).
        phase: step timing and the touchdown test.
        gains: joint-level PD gains.
        regulation: speed and heading regulation.
        blend_phase: phase over which the start-of-step errors decay (dimensionless).
        max_speed_change_mps: largest change per step of the speed the reference is looked
            up at (m/s); the commanded speed is approached at this rate.
        reach_rate_mps: rate at which the swing leg lengthens past the nominal touchdown
            while no touchdown is sensed (m/s; only with ``phase.max_phase > 1``).
        landing_extension_m: how far the swing leg length target reaches past the gait's by
            the nominal touchdown (m), added as ``e w^2`` with ``w`` rising from 0 at
            ``landing_start_phase`` to 1 at ``tau = 1``: the gaits land the foot at zero
            vertical speed, and a foot that comes down a little late would otherwise hover
            at the stance switch; the extension lands it a little early, moving down
            (``2 e / ((1 - landing_start_phase) T)`` m/s at ``tau = 1``).
        landing_start_phase: phase at which the landing extension begins (0 to 1).
        log_period_s: period of the diagnostics log (s).
        compiled_kinematics: evaluate the tick's kinematics as C compiled by ``gcc`` (cached
            on disk, :mod:`control.kinematics_function`); ``False`` runs the same function in
            CasADi's virtual machine, several times slower, for a machine without a compiler.
        footstep: the foot's size and margins for footsteps on a known terrain.
        swing_feedforward_on_unloading: engage the swing leg's feedforward as its foot sheds
            its load after the stance switch (module docstring, step 5); ``False`` applies
            it at once, as in the gaits, whose double support is instantaneous.
        step_timing: when a step is shortened (:mod:`control.step_timing`; the ``library``
            regulation only).
    """

    control_period_s: float = 1e-3
    phase: PhaseConfig = field(default_factory=PhaseConfig)
    gains: WalkingGains = field(default_factory=WalkingGains)
    regulation: RegulationConfig = field(default_factory=RegulationConfig)
    blend_phase: float = 0.3
    max_speed_change_mps: float = 0.1
    reach_rate_mps: float = 0.3
    landing_extension_m: float = 0.03
    landing_start_phase: float = 0.75
    log_period_s: float = 0.01
    compiled_kinematics: bool = True
    footstep: FootstepConfig = field(default_factory=FootstepConfig)
    swing_feedforward_on_unloading: bool = True
    step_timing: StepTimingConfig = field(default_factory=StepTimingConfig)

    def __post_init__(self) -> None:
        if not 0.0 <= self.landing_start_phase < 1.0 or self.landing_extension_m < 0.0:
            raise ValueError(f"landing_start_phase {self.landing_start_phase} must be in [0, 1)"
                             f" and landing_extension_m {self.landing_extension_m} >= 0")


_MEMORY_SCALARS = ("lookup_speed_mps", "lookup_lateral_mps", "touchdown_speed_mps",
                   "heading_command_rad", "distance_error_m", "step_height_m", "gait_speed_mps",
                   "footstep_x_m",
                   "footstep_y_m", "footstep_back_m", "footstep_ahead_m", "switch_load_N",
                   "swing_feedforward_share", "lateral_shift_mps", "stride_x_m", "stride_y_m",
                   "stride_t_s", "last_touchdown_x_m", "last_touchdown_y_m",
                   "last_touchdown_t_s", "ticks")  # fmt: skip
_memory_scalars = operator.attrgetter(*_MEMORY_SCALARS)
_PACK_HEAD = struct.Struct(f"{StepPhase.VECTOR_SIZE + len(_MEMORY_SCALARS)}d")
"""The memory's phase and scalars (the layout's first two parts) as doubles, written into
the memory vector in place (``pack_into``: the same values as a slice assignment, without
NumPy's conversion of a sequence)."""
_PACK_COMMAND = struct.Struct("3d").pack


@dataclass
class WalkingMemory:
    """The controller's state between ticks, stored in the context as one discrete-state
    vector (:meth:`layout`): Drake copies a vector at every update in C++, where an abstract
    Python value would be deep-copied twice a tick.

    Attributes:
        phase: current step.
        velocity: pelvis velocity estimator (sagittal window), on a view of the vector.
        lookup_speed_mps: speed the reference is looked up at during this step.
        lookup_lateral_mps: lateral speed it is looked up at (m/s; 0 unless the library
            holds lateral gaits).
        touchdown_speed_mps: sagittal velocity estimate at the previous touchdown (m/s).
        heading_command_rad: integral of the commanded yaw rate (rad).
        distance_error_m: integral of the sagittal pelvis velocity error (m), bounded.
        step_height_m: height of this step's planned footstep above the stance foot (m),
            from the known terrain (0 without one).
        gait_speed_mps: speed this step's gait is looked up at where a footstep plan sets
            it (m/s, ``footstep.plan_gait_speed``); NaN: ``lookup_speed_mps``.
        footstep_x_m, footstep_y_m: this step's planned footstep (m, world x-y) on a known
            terrain; NaN before it is planned (and without a known terrain).
        footstep_back_m, footstep_ahead_m: how far the foot may land behind and ahead of
            it along the heading and stay on its tread (m).
        switch_load_N: estimated vertical force on the swing foot at the stance switch (N).
        swing_feedforward_share: share of the swing leg's feedforward applied (0 to 1).
        lateral_shift_mps: the regulation's stride integral (m/s, :mod:`control.regulation`).
        stride_x_m, stride_y_m, stride_t_s: pelvis position (m, world x-y) and time (s) at
            the touchdown before the last; NaN until there was one.
        last_touchdown_x_m, last_touchdown_y_m, last_touchdown_t_s: the same at the last.
        ticks: control updates so far.
        start_error: ``h0 - h_d`` at the start of the step (blended outputs, else 0), a view.
        start_error_rate: its phase derivative, a view.
    """

    phase: StepPhase
    velocity: VelocityEstimator
    lookup_speed_mps: float
    lookup_lateral_mps: float
    touchdown_speed_mps: float
    heading_command_rad: float
    distance_error_m: float
    step_height_m: float
    gait_speed_mps: float
    footstep_x_m: float
    footstep_y_m: float
    footstep_back_m: float
    footstep_ahead_m: float
    switch_load_N: float
    swing_feedforward_share: float
    lateral_shift_mps: float
    stride_x_m: float
    stride_y_m: float
    stride_t_s: float
    last_touchdown_x_m: float
    last_touchdown_y_m: float
    last_touchdown_t_s: float
    ticks: int
    start_error: np.ndarray
    start_error_rate: np.ndarray

    @staticmethod
    def layout(velocity_size: int) -> dict[str, slice]:
        """Where each part sits in the vector, given the estimator's storage size."""
        sizes = {"phase": StepPhase.VECTOR_SIZE, "scalars": len(_MEMORY_SCALARS),
                 "start_error": 9, "start_error_rate": 9, "velocity": velocity_size}  # fmt: skip
        parts, start = {}, 0
        for name, size in sizes.items():
            parts[name] = slice(start, start + size)
            start += size
        return parts

    @classmethod
    def on(cls, vector: np.ndarray, parts: dict[str, slice], config: WalkingConfig):
        """The memory stored in ``vector`` (the velocity and start errors as views of it)."""
        regulation = config.regulation
        # the phase, then the scalars (the layout's first two parts)
        head = vector[: parts["scalars"].stop].tolist()
        return cls(
            StepPhase.from_values(config.phase, head),
            VelocityEstimator.on(
                regulation.sagittal_window_s, config.control_period_s, vector[parts["velocity"]]
            ),  # fmt: skip
            *head[StepPhase.VECTOR_SIZE : -1],
            int(head[-1]),
            vector[parts["start_error"]],
            vector[parts["start_error_rate"]],
        )

    def store(self, vector: np.ndarray, parts: dict[str, slice]) -> None:
        """Write the phase and the scalars back into ``vector`` (the views are in it)."""
        _PACK_HEAD.pack_into(vector, 0, *self.phase.to_values(), *_memory_scalars(self))


DIAGNOSTICS = {
    "time_s": 1, "command": 3, "velocity_H": 2, "torque_Nm": 10, "output_error": 9,
    "placement_offset_rad": 3, "phase": 1, "left_stance": 1, "clamped": 1,
    "step_height_m": 1, "step_duration_s": 1, "touchdown_time_s": 1,
}  # fmt: skip
"""Fields of the controller's ``diagnostics`` output (name: size), in order (module
docstring of :class:`WalkingLog` for their meaning)."""
_SLICES = {}
_start = 0
for _name, _size in DIAGNOSTICS.items():
    _SLICES[_name] = slice(_start, _start + _size)
    _start += _size
DIAGNOSTICS_SIZE = _start
_PACK_DIAGNOSTICS = struct.Struct(f"{DIAGNOSTICS_SIZE - 1}d")
"""A tick's diagnostics but the last touchdown time, written in place as doubles."""


@dataclass
class WalkingLog:
    """Diagnostics of a run, decoded from samples of the controller's ``diagnostics`` output.

    Attributes:
        times_s: times of the control updates sampled (s).
        command_vx_mps, command_vy_mps: commanded velocity (m/s).
        velocity_H: estimated heading-frame pelvis velocity (m/s, sagittal window), (N, 2).
        torque_Nm: commanded motor torques (N m, before saturation), (N, 10).
        output_error: ``h0 - h_d`` (rad, m), regulation and blending included in ``h_d``.
        placement_offset_rad: swing leg pitch, roll and swing hip yaw offsets (rad), before
            blending.
        phase: step phase per sample.
        stance: stance leg per sample.
        clamped: whether the reference held the lookup speed at the end of its range.
        step_height_m: the step height the reference was looked up at (m), per sample.
        step_duration_s: the duration planned for the step in progress (s), per sample: the
            nominal step time unless the step timing shortened the step.
        touchdown_times_s: times of the stance switches (s).
    """

    times_s: np.ndarray
    command_vx_mps: np.ndarray
    command_vy_mps: np.ndarray
    velocity_H: np.ndarray
    torque_Nm: np.ndarray
    output_error: np.ndarray
    placement_offset_rad: np.ndarray
    phase: np.ndarray
    stance: list[str]
    clamped: np.ndarray
    step_height_m: np.ndarray
    step_duration_s: np.ndarray
    touchdown_times_s: list[float]

    @classmethod
    def from_samples(cls, samples: np.ndarray) -> WalkingLog:
        """Decode samples ``(DIAGNOSTICS_SIZE, N)`` of the ``diagnostics`` output; samples
        taken before the first control update (time NaN) are dropped."""
        data = np.asarray(samples, dtype=float).reshape(DIAGNOSTICS_SIZE, -1)
        data = data[:, ~np.isnan(data[_SLICES["time_s"]][0])]
        # a repeated update time is the same update sampled twice
        _, first = np.unique(data[_SLICES["time_s"]][0], return_index=True)
        data = data[:, np.sort(first)]

        def field(name: str) -> np.ndarray:
            return data[_SLICES[name]].T

        touchdowns = np.unique(field("touchdown_time_s")[:, 0])
        return cls(
            times_s=field("time_s")[:, 0],
            command_vx_mps=field("command")[:, 0],
            command_vy_mps=field("command")[:, 1],
            velocity_H=field("velocity_H"),
            torque_Nm=field("torque_Nm"),
            output_error=field("output_error"),
            placement_offset_rad=field("placement_offset_rad"),
            phase=field("phase")[:, 0],
            stance=["left" if s > 0.5 else "right" for s in field("left_stance")[:, 0]],
            clamped=field("clamped")[:, 0] > 0.5,
            step_height_m=field("step_height_m")[:, 0],
            step_duration_s=field("step_duration_s")[:, 0],
            touchdown_times_s=[float(t) for t in touchdowns if t > 0.0],
        )

    def shortened_steps_s(self, nominal_s: float) -> list[float]:
        """The shortest planned duration (s) of each sampled step planned shorter than
        ``nominal_s`` (s), in order; a sample at a touchdown belongs to the step it starts.

        >>> log = WalkingLog.from_samples(np.zeros((DIAGNOSTICS_SIZE, 0)))
        >>> log.times_s, log.step_duration_s = np.array([0.1, 0.3, 0.5, 0.7]), np.array(
        ...     [0.4, 0.3, 0.4, 0.4])
        >>> log.touchdown_times_s = [0.5]
        >>> log.shortened_steps_s(0.4)
        [0.3]
        """
        step = np.searchsorted(self.touchdown_times_s, self.times_s, side="right")
        planned = [self.step_duration_s[step == k].min() for k in np.unique(step)]
        return [float(d) for d in planned if d < nominal_s - 1e-9]


class WalkingController(LeafSystem):
    """The walking controller (module docstring) as a Drake system.

    Input ports: 0 ``state_estimate``, ``[q; v]`` of ``plant``; 1 ``velocity_command``,
    ``(vx m/s, vy m/s, yaw rate rad/s)`` in the heading frame. Output ports: 0
    ``motor_torque``, torques (N m) in actuator order; 1 ``diagnostics``, the quantities of
    the last control update in the layout of :data:`DIAGNOSTICS` (decode samples of it with
    :meth:`WalkingLog.from_samples`; its time is NaN before the first update). The first step
    is a right-stance step starting at time 0 (start the robot on the gait's initial state);
    the gait is looked up at the first command's forward speed then.

    Given a known terrain, the gait's own footstep (one step length, the looked-up speed
    times the step time, ahead of the stance foot along the heading) is moved at the step's
    first tick by the least distance that keeps the sole on one tread
    (:func:`control.footstep.plan_footstep`). The step's gait is looked up at half the swing
    foot's rise, from the tread it lifts off to the one it lands on: the periodic staircase
    gait whose swing foot rises as much (it lifts off one step height below the stance foot
    and lands one above), also where steps alternate between a rise and none
    (``footstep.gait_step_height``). For the whole
    step the footstep that the speed regulation
    predicts (the swing leg's touchdown pitch and roll, from the hip where the 3D-LIP puts the
    centre of mass at touchdown) is kept on that tread: where it would leave it, the swing
    leg's pitch is changed to land ``footstep.aim_inside_m`` inside the tread's usable
    part; where that takes more than ``footstep.max_pitch_offset_rad``, the footstep moves
    to the level position nearest the middle of the leg's reach
    (``footstep.retarget_unreachable``). With ``footstep.plan_steps`` > 0 and the ground
    ahead not flat, the footstep is instead the first of a plan of that many
    (:func:`control.footstep.plan_footsteps`, from the estimated centre of mass), made at
    the step's first tick and again every ``footstep.plan_replan_period_s``; the foot may
    land ``footstep.plan_tolerance_m`` either side of it.

    Args:
        plant: the simulated (compliant) plant.
        reference: right-stance desired outputs and feedforward by speed and phase, e.g.
            :class:`gaitlib.core.library.GaitLibrary`.
        config: options.
        terrain: the known ground (``height_m(x_m, y_m)``, world frame), or None: flat as far
            as the controller knows.
    """

    def __init__(
        self,
        plant: MultibodyPlant,
        reference: GaitReference,
        config: WalkingConfig | None = None,
        terrain: Terrain | None = None,
    ) -> None:
        super().__init__()
        self.config = config if config is not None else WalkingConfig()
        self.reference = reference
        self._terrain = terrain
        self._lateral_gaits = len(getattr(reference, "lateral_speeds", ())) > 1
        self._plant = plant
        self._coords = CassieCoordinates(plant)
        self._kinematics = StateKinematics(plant, compiled=self.config.compiled_kinematics)
        self._outputs = OutputKinematics(plant)
        self._loads = FootLoadEstimator()
        self._slices: dict[tuple[float, float, str], SpeedSlice] = {}
        self._commands: dict[bytes, VelocityCommand] = {}
        self._measured: dict[str, OutputState] = {}
        self._toe_actuator = {s: self._coords.actuator_names.index(f"toe_{s}") for s in SIDES}
        self._leg_actuators = {
            s: [i for i, n in enumerate(self._coords.actuator_names) if n.endswith(f"_{s}")]
            for s in SIDES
        }
        self._nq = plant.num_positions()
        self._nu = len(self._coords.actuator_names)
        gains = self._gain_vectors(self.config.gains)
        self._pd = {}  # per stance: J_motor's columns and their kp and kd gains
        for stance in SIDES:
            columns = np.array(self._outputs.motor_columns(stance))
            kp, kd = gains[stance]
            self._pd[stance] = (columns, kp[columns], kd[columns])
        # the output errors of a tick (position, rate), its two columns as views
        errors = np.zeros((9, 2), order="F")
        self._output_errors = (errors, errors[:, 0], errors[:, 1])
        period = self.config.control_period_s
        regulation = self.config.regulation
        self._tc_s = time_constant_s(regulation.lip_com_height_m)
        self._timing = self.config.step_timing.enabled and regulation.mode == "library"
        self._gait_touchdown = self._touchdown_predictions(reference)
        self._memory_parts = WalkingMemory.layout(
            VelocityEstimator.storage_size(regulation.sagittal_window_s, period)
        )
        initial = np.zeros(self._memory_parts["velocity"].stop)
        initial[self._memory_parts["phase"]] = StepPhase(self.config.phase).to_vector()
        initial[self._memory_parts["scalars"]] = self.initial_memory_scalars()
        self._state_port = self.DeclareVectorInputPort(
            "state_estimate", self._nq + plant.num_velocities()
        )
        self._command_port = self.DeclareVectorInputPort("velocity_command", 3)
        self._memory_index = self.DeclareDiscreteState(initial)
        self._torque_index = self.DeclareDiscreteState(self._nu)
        diagnostics = np.zeros(DIAGNOSTICS_SIZE)
        diagnostics[_SLICES["time_s"]] = np.nan
        self._diagnostics_index = self.DeclareDiscreteState(diagnostics)
        self.DeclareStateOutputPort("motor_torque", self._torque_index)
        self.DeclareStateOutputPort("diagnostics", self._diagnostics_index)
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._update)

    # --- setup -----------------------------------------------------------------------------
    def _touchdown_predictions(self, reference: GaitReference) -> LateralTouchdownPrediction:
        """The gaits' own touchdown predictions, per stored lateral speed where the library
        holds lateral gaits (on flat ground)."""
        laterals = reference.lateral_speeds if self._lateral_gaits else np.zeros(1)
        points = getattr(reference, "points", None)
        by_lateral = {}
        for lateral in laterals:
            if points is None:
                speeds = reference.speeds
            else:
                line = (points[:, 1] == lateral) & (points[:, 2] == 0.0)
                speeds = np.unique(points[line, 0]) if line.any() else reference.speeds
            gaits = [reference.gait(speed, 0.0, float(lateral)) for speed in speeds]
            by_lateral[float(lateral)] = NominalTouchdownPrediction.from_gaits(
                gaits, tc_s=self._tc_s
            )
        return LateralTouchdownPrediction(by_lateral)

    def _gain_vectors(self, gains: WalkingGains) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """(kp, kd) per actuator for each stance side."""
        vectors = {}
        for stance in SIDES:
            kp, kd = np.zeros(self._nu), np.zeros(self._nu)
            for i, name in enumerate(self._coords.actuator_names):
                kind, side = name.rsplit("_", 1)
                kp_by_kind, kd_by_kind = (
                    (gains.stance_kp_Nm_per_rad, gains.stance_kd_Nms_per_rad)
                    if side == stance
                    else (gains.swing_kp_Nm_per_rad, gains.swing_kd_Nms_per_rad)
                )
                kp[i], kd[i] = kp_by_kind[kind], kd_by_kind[kind]
            vectors[stance] = (kp, kd)
        return vectors

    # --- the control law -------------------------------------------------------------------
    def _update(self, context: Context, state: DiscreteValues) -> None:
        t = context.get_time()
        x = self._state_port.Eval(context)
        q, v = x[: self._nq], x[self._nq :]
        # the update starts from the current discrete state: the memory and the last torques
        stored = state.get_mutable_value(self._memory_index)
        memory = WalkingMemory.on(stored, self._memory_parts, self.config)
        u = state.get_mutable_value(self._torque_index)  # the last torques until written
        config = self.config
        command = self._velocity_command(*self._command_port.Eval(context).tolist())
        if memory.ticks == 0:  # the gait is looked up at the first command's speed
            memory.lookup_speed_mps = memory.touchdown_speed_mps = command.vx_mps
        qw, qx, qy, qz, x_W, y_W = x[:6].tolist()  # pelvis quaternion and position
        yaw = quaternion_yaw_rad(qw, qx, qy, qz)
        memory.velocity.add(t, (x_W, y_W))
        v_hat = memory.velocity.velocity_H(yaw)
        snapshot = self._kinematics.update(q, v)
        swing = swing_side(memory.phase.stance)
        force = (
            self._loads.vertical_force_N(snapshot, swing, float(u[self._toe_actuator[swing]]))
            if memory.phase.needs_force(t)
            else 0.0
        )
        switched = memory.phase.update(t, force, self._loads.clearance_m(snapshot, swing))
        if switched:
            self._stride_update(memory, t, q, yaw, command.vy_mps)
            memory.touchdown_speed_mps = v_hat[0]
            change = config.max_speed_change_mps
            memory.lookup_speed_mps += min(
                max(command.vx_mps - memory.lookup_speed_mps, -change), change
            )
            if self._lateral_gaits:
                memory.lookup_lateral_mps += min(
                    max(command.vy_mps - memory.lookup_lateral_mps, -change), change
                )
        # the regulation follows the speed the gait is looked up at, which ramps to the command
        memory.heading_command_rad += command.yaw_rate_radps * config.control_period_s
        velocity_error = to_heading(yaw, *v[3:5].tolist())[0] - memory.lookup_speed_mps
        bound = config.regulation.max_integral_m
        distance = memory.distance_error_m + velocity_error * config.control_period_s
        memory.distance_error_m = float(min(max(distance, -bound), bound))
        stance = memory.phase.stance
        if self._timing and memory.phase.raw_phase(t) <= config.step_timing.latest_phase:
            self._retime(memory, snapshot, yaw, t)
        raw_phase = memory.phase.raw_phase(t)
        tau = min(max(raw_phase, 0.0), 1.0)
        step_time = memory.phase.duration_s
        if switched or memory.ticks == 0:  # planned at this tick's placement (known terrain)
            memory.footstep_x_m = memory.footstep_y_m = memory.gait_speed_mps = math.nan

        reference = self._reference(memory, stance)
        h_d, dh_d = reference.outputs(tau)
        u_ff, _ = reference.feedforward(tau)
        if config.swing_feedforward_on_unloading:
            u_ff = self._unloading_feedforward(u_ff, snapshot, u, memory, switched, tau)
        offsets = self._placement_offsets(snapshot, yaw, v_hat, memory, command, tau, stance)
        self._apply_offsets(h_d, dh_d, offsets, tau)
        if config.landing_extension_m and tau > config.landing_start_phase:
            span = 1.0 - config.landing_start_phase
            w = min((tau - config.landing_start_phase) / span, 1.0)
            h_d[SWING_LENGTH] += config.landing_extension_m * w * w
            dh_d[SWING_LENGTH] += config.landing_extension_m * 2.0 * w / span
        overdue = raw_phase - 1.0
        if overdue > 0.0:  # no touchdown yet: reach down for the ground
            h_d[SWING_LENGTH] += config.reach_rate_mps * overdue * step_time
        measured = self._measured.get(stance)
        if measured is None:  # views of the reused snapshot's arrays: made once per stance
            measured = self._measured[stance] = self._outputs.evaluate(snapshot, stance)
        if switched or memory.ticks == 0:
            memory.start_error[BLENDED_OUTPUTS] = (measured.h - h_d)[BLENDED_OUTPUTS]
            memory.start_error_rate[BLENDED_OUTPUTS] = (measured.hdot * step_time - dh_d)[
                BLENDED_OUTPUTS
            ]
        if tau < config.blend_phase:  # the start errors are blended out by then
            decay, ddecay = self._start_blend(tau)
            h_d += decay[0] * memory.start_error + decay[1] * memory.start_error_rate
            dh_d += ddecay[0] * memory.start_error + ddecay[1] * memory.start_error_rate
        hd_dot = dh_d / step_time if raw_phase < 1.0 else np.zeros(9)

        self._torques(measured, h_d, hd_dot, u_ff, stance, u)
        memory.ticks += 1
        memory.store(stored, self._memory_parts)
        diagnostics = state.get_mutable_value(self._diagnostics_index)
        _PACK_DIAGNOSTICS.pack_into(
            diagnostics, 0, t, command.vx_mps, command.vy_mps, command.yaw_rate_radps, *v_hat,
            *u.tolist(), *(measured.h - h_d).tolist(), *offsets, tau, stance == "left",
            reference.clamped, memory.step_height_m, memory.phase.duration_s,
        )  # fmt: skip
        if switched:  # the last entry: the time of the last touchdown
            diagnostics[-1] = t

    @staticmethod
    def initial_memory_scalars() -> np.ndarray:
        """The memory's scalars before the first tick: 0, the touchdown times NaN (none
        yet)."""
        scalars = np.zeros(len(_MEMORY_SCALARS))
        for name in ("stride_t_s", "last_touchdown_t_s", "gait_speed_mps"):
            scalars[_MEMORY_SCALARS.index(name)] = math.nan
        return scalars

    def _velocity_command(self, vx_mps: float, vy_mps: float,
                          yaw_rate_radps: float) -> VelocityCommand:  # fmt: skip
        """``VelocityCommand(vx_mps, vy_mps, yaw_rate_radps)``; the last few made are kept
        by their values (bit for bit) and returned again, as most commands repeat from one
        tick to the next."""
        key = _PACK_COMMAND(vx_mps, vy_mps, yaw_rate_radps)
        command = self._commands.get(key)
        if command is None:
            command = VelocityCommand(vx_mps, vy_mps, yaw_rate_radps)
            if len(self._commands) >= 8:
                self._commands.clear()
            self._commands[key] = command
        return command

    def _stride_update(self, memory: WalkingMemory, t: float, q: np.ndarray, yaw: float,
                       command_vy_mps: float) -> None:  # fmt: skip
        """At a touchdown: the stride integral from the stride that ends now, and the
        touchdown history moved on."""
        if not math.isnan(memory.stride_t_s) and t > memory.stride_t_s:
            _, dy_H = to_heading(yaw, float(q[4]) - memory.stride_x_m,
                                 float(q[5]) - memory.stride_y_m)  # fmt: skip
            memory.lateral_shift_mps = stride_shift_mps(
                memory.lateral_shift_mps, command_vy_mps, dy_H / (t - memory.stride_t_s),
                self.config.regulation,
            )  # fmt: skip
        memory.stride_x_m = memory.last_touchdown_x_m
        memory.stride_y_m = memory.last_touchdown_y_m
        memory.stride_t_s = memory.last_touchdown_t_s
        memory.last_touchdown_x_m, memory.last_touchdown_y_m = float(q[4]), float(q[5])
        memory.last_touchdown_t_s = t

    def _reference(self, memory: WalkingMemory, stance: str) -> SpeedSlice:
        """The reference of this step: at its looked-up speed, step height and lateral
        speed, for ``stance``."""
        speed = (memory.lookup_speed_mps if math.isnan(memory.gait_speed_mps)
                 else memory.gait_speed_mps)  # fmt: skip
        return self._slice(speed, memory.step_height_m, memory.lookup_lateral_mps, stance)

    def _slice(self, speed_mps: float, step_height_m: float, lateral_mps: float,
               stance: str) -> SpeedSlice:  # fmt: skip
        """The reference at a speed, step height and lateral speed for ``stance``, kept while
        they are in use (they change at most once a step). A left step is the mirror image
        of the right-stance library's step at the opposite lateral speed (the two steps of
        a lateral gait are each other's mirror images at opposite lateral speeds)."""
        key = (speed_mps, step_height_m, lateral_mps, stance)
        cached = self._slices.get(key)
        if cached is None:
            sign = -1.0 if stance == "left" else 1.0
            cached = self.reference.at(speed_mps, step_height_m, sign * lateral_mps)
            if stance == "left":
                cached = dataclasses.replace(
                    cached,
                    coefficients=cached.coefficients * OUTPUT_MIRROR_SIGN,
                    u_ff=self._coords.mirror_u(cached.u_ff),
                )
            if len(self._slices) >= 8:
                self._slices.clear()
            self._slices[key] = cached
        return cached

    def _retime(self, memory: WalkingMemory, snapshot, yaw: float, t: float) -> None:
        """Shorten the step if the 3D-LIP says so (:mod:`control.step_timing`)."""
        phase, timing = memory.phase, self.config.step_timing
        tau, stance = phase.tau(t), phase.stance
        remaining = phase.remaining_s(t)
        shortest = timing.min_step_time_s * (1.0 - tau)
        if remaining <= shortest:
            return
        gait_x, gait_y, _ = self._gait_touchdown.state_at(
            memory.lookup_speed_mps, tau, stance, memory.lookup_lateral_mps
        )
        com_H, com_velocity_H = com_state_values_H(
            snapshot.com_W, snapshot.com_velocity_W, snapshot.legs[stance].contact_W, yaw
        )
        left = shortened_remaining_s(com_H, com_velocity_H, remaining, shortest,
                                     (gait_x, gait_y), self._tc_s, timing)  # fmt: skip
        if left < remaining:
            phase.retime(t, left / (1.0 - tau))

    def _placement_offsets(self, snapshot, yaw, v_hat, memory, command, tau, stance):
        """Swing leg pitch, roll and swing hip yaw offsets (rad), towards ``command`` at the
        forward speed the gait is looked up at."""
        config, step_time = self.config.regulation, self.config.phase.step_time_s
        # the heading walked is the pelvis yaw less the gait's own yaw swing at this phase
        gait_touchdown_x, gait_touchdown_y, gait_yaw = self._gait_touchdown.state_at(
            memory.lookup_speed_mps, tau, stance, memory.lookup_lateral_mps
        )
        yaw_offset = heading_offset(
            command.yaw_rate_radps, memory.heading_command_rad - (yaw - gait_yaw), step_time,
            config,
        )  # fmt: skip
        com_H, com_velocity_H = com_state_values_H(
            snapshot.com_W, snapshot.com_velocity_W, snapshot.legs[stance].contact_W, yaw
        )
        remaining = memory.phase.duration_s * (1.0 - tau)
        if config.mode == "library":
            touchdown_x, touchdown_y = predicted_touchdown_velocity_values_H(
                com_H, com_velocity_H, remaining, self._tc_s
            )
            # the lateral command beyond the lateral speed the gait itself walks
            beyond = self._velocity_command(memory.lookup_speed_mps,
                                            command.vy_mps - memory.lookup_lateral_mps,
                                            command.yaw_rate_radps)  # fmt: skip
            pitch, roll = library_offsets(
                v_hat[0], memory.touchdown_speed_mps, memory.distance_error_m,
                touchdown_y, gait_touchdown_y, beyond, config,
                memory.lateral_shift_mps, touchdown_x, gait_touchdown_x,
                memory.lookup_lateral_mps,
            )  # fmt: skip
            if self._terrain is not None:
                pitch = self._pitch_on_tread(snapshot, yaw, memory, pitch, roll,
                                             np.array(com_H), np.array(com_velocity_H),
                                             remaining, stance)  # fmt: skip
            return pitch, roll, yaw_offset
        com_H, com_velocity_H = np.array(com_H), np.array(com_velocity_H)
        # lip: foot placement of the pendulum, as leg angles at the touchdown leg length
        h_end, _ = self._reference(memory, stance).outputs(1.0)
        target = VelocityCommand(memory.lookup_speed_mps, command.vy_mps, command.yaw_rate_radps)
        offset = lip_foot_offset_H(
            com_H, com_velocity_H, remaining, step_time, swing_side(stance), target, config
        )
        if self._terrain is not None:  # foot from the centre of mass at touchdown
            com_touchdown_H = self._com_touchdown_H(com_H, com_velocity_H, remaining)
            offset = self._on_tread_H(com_touchdown_H + offset, memory, snapshot, yaw, stance,
                                      com_H, com_velocity_H, remaining) - com_touchdown_H
        hip = snapshot.legs[swing_side(stance)].hip_W
        # the hip moves with the centre of mass until touchdown
        foot_from_hip = offset + heading_rotation(yaw) @ (snapshot.com_W - hip)[:2]
        pitch, roll = leg_angles_for_foot(foot_from_hip, h_end[SWING_LENGTH])
        limit = config.max_offset_rad
        return (
            float(np.clip(pitch - h_end[SWING_PITCH], -limit, limit)),
            float(np.clip(roll - h_end[SWING_ROLL], -limit, limit)),
            yaw_offset,
        )  # fmt: skip

    def _com_touchdown_H(self, com_H, com_velocity_H, remaining_s) -> np.ndarray:
        """The 3D-LIP's centre of mass at touchdown, from the stance foot (m, heading)."""
        c, s = math.cosh(remaining_s / self._tc_s), math.sinh(remaining_s / self._tc_s)
        return com_H * c + com_velocity_H * self._tc_s * s

    def _on_tread_H(self, foot_H, memory, snapshot, yaw, stance, com_H, com_velocity_H,
                    remaining_s, replan: bool = True) -> np.ndarray:  # fmt: skip
        """A predicted footstep (m, from the stance foot, heading frame) kept on its tread of
        the known terrain, planning that tread at the step's first call (class docstring)
        and, with ``replan``, again every ``footstep.plan_replan_period_s``."""
        stance_xy = snapshot.legs[stance].contact_W.mean(axis=1)[:2]
        to_world = heading_rotation(yaw).T
        foot_W = stance_xy + to_world @ foot_H
        config = self.config.footstep
        period = round(config.plan_replan_period_s / self.config.control_period_s)
        if math.isnan(memory.footstep_x_m):
            self._plan_step(memory, snapshot, stance, stance_xy, to_world, foot_H[1], com_H,
                            com_velocity_H, remaining_s)  # fmt: skip
        elif replan and config.plan_steps > 0 and period > 0 and memory.ticks % period == 0:
            self._plan_step(memory, snapshot, stance, stance_xy, to_world, foot_H[1], com_H,
                            com_velocity_H, remaining_s, again=True)  # fmt: skip
        centre = np.array([memory.footstep_x_m, memory.footstep_y_m])
        along = float(to_world[:, 0] @ (foot_W - centre))
        back, ahead = memory.footstep_back_m, memory.footstep_ahead_m
        if back <= along <= ahead:
            return foot_H
        inside = min(self.config.footstep.aim_inside_m, (ahead - back) / 2)
        kept = back + inside if along < back else ahead - inside
        return foot_H + np.array([kept - along, 0.0])

    def _plan_step(self, memory, snapshot, stance, stance_xy, to_world, lateral_m, com_H,
                   com_velocity_H, remaining_s, again: bool = False) -> None:  # fmt: skip
        """This step's footstep, the range it may land in and its step height (class
        docstring), into ``memory``; ``again``: the footstep and range only, planned anew
        from the estimated state (the step keeps the gait it was looked up at)."""
        config, step_time = self.config.footstep, self.config.phase.step_time_s
        regulation = self.config.regulation
        height = self._terrain.height_m
        direction = to_world[:, 0]
        lateral_W = to_world @ np.array([0.0, lateral_m])
        plan = None
        if config.plan_steps > 0 and not terrain_is_level(height, stance_xy, direction,
                                                          lateral_W, config):  # fmt: skip
            plan = plan_footsteps(height, stance_xy, direction, lateral_W, float(com_H[0]),
                                  float(com_velocity_H[0]), remaining_s,
                                  memory.lookup_speed_mps, step_time, self._tc_s, config,
                                  regulation.sagittal_kp_rad_per_mps
                                  * regulation.lip_com_height_m)  # fmt: skip
        if plan is not None:
            xy, step_height = plan.xy_W[0], float(plan.step_height_m[0])
            back = max(plan.range_m[0], -config.plan_tolerance_m)
            ahead = min(plan.range_m[1], config.plan_tolerance_m)
            if config.plan_gait_speed and not again:
                step_m = float(direction @ (xy - stance_xy))
                # walking forward, a step back is the gait of a step in place
                lowest = max(float(self.reference.speeds.min()), min(memory.lookup_speed_mps, 0.0))
                memory.gait_speed_mps = min(max(step_m / step_time, lowest),
                                            float(self.reference.speeds.max()))  # fmt: skip
        elif again:
            return
        else:  # from the gait's own step
            step_m = memory.lookup_speed_mps * step_time
            nominal = stance_xy + to_world @ np.array([step_m, lateral_m])
            footstep = plan_footstep(height, stance_xy, nominal, direction, config)
            xy, step_height = footstep.xy_W, footstep.step_height_m
            back, ahead = footstep.range_m
        # the periodic staircase gait whose swing foot rises as much: it lifts off one
        # step height below the stance foot and lands one above
        liftoff_xy = snapshot.legs[swing_side(stance)].contact_W.mean(axis=1)[:2]
        rise = step_height + height(*stance_xy) - height(*liftoff_xy)
        if not again:
            memory.step_height_m = (float(rise) / 2 if config.gait_step_height == "half_rise"
                                    else float(step_height))  # fmt: skip
        memory.footstep_x_m, memory.footstep_y_m = (float(c) for c in xy)
        memory.footstep_back_m, memory.footstep_ahead_m = back, ahead

    def _pitch_on_tread(self, snapshot, yaw, memory, pitch, roll, com_H, com_velocity_H,
                        remaining_s, stance, replan: bool = True) -> float:  # fmt: skip
        """The regulation's swing leg pitch offset (rad), changed where its footstep would
        leave the planned tread (class docstring)."""
        h_end, _ = self._reference(memory, stance).outputs(1.0)
        tan_pitch = math.tan(h_end[SWING_PITCH] + pitch)
        tan_roll = math.tan(h_end[SWING_ROLL] + roll)
        depth = h_end[SWING_LENGTH] / math.sqrt(1.0 + tan_pitch**2 + tan_roll**2)
        swing = snapshot.legs[swing_side(stance)]
        to_heading = heading_rotation(yaw)
        hip_touchdown_H = (self._com_touchdown_H(com_H, com_velocity_H, remaining_s)
                           + to_heading @ (swing.hip_W - snapshot.com_W)[:2])  # fmt: skip
        # the sole's midpoint from the toe joint, where the leg ends: the swing foot is kept
        # level, so its offset now is its offset at touchdown
        sole_H = to_heading @ (swing.contact_W.mean(axis=1) - swing.toe_W)[:2]
        foot_H = hip_touchdown_H + depth * np.array([tan_pitch, tan_roll]) + sole_H
        kept_H = self._on_tread_H(foot_H, memory, snapshot, yaw, stance, com_H, com_velocity_H,
                                  remaining_s, replan)  # fmt: skip
        if kept_H[0] == foot_H[0]:
            return pitch
        reach = kept_H[0] - sole_H[0] - hip_touchdown_H[0]
        needed = math.atan2(reach, depth) - h_end[SWING_PITCH]
        limit = self.config.footstep.max_pitch_offset_rad
        if abs(needed) > limit and self.config.footstep.retarget_unreachable:
            # the foot lands between these (m, heading x from the stance foot)
            ends = [hip_touchdown_H[0] + sole_H[0]
                    + depth * math.tan(h_end[SWING_PITCH] + bound) for bound in (-limit, limit)]
            if self._retarget(memory, snapshot, yaw, stance, min(ends), max(ends)):
                return self._pitch_on_tread(snapshot, yaw, memory, pitch, roll, com_H,
                                            com_velocity_H, remaining_s, stance, False)
        return float(min(max(needed, -limit), limit))

    def _retarget(self, memory, snapshot, yaw, stance, near_m, far_m) -> bool:
        """Move this step's footstep to a level one between ``near_m`` and ``far_m`` (m,
        heading x from the stance foot), the reach of the swing leg, nearest its middle;
        False (nothing changed) if there is none or the footstep is already in reach."""
        stance_xy = snapshot.legs[stance].contact_W.mean(axis=1)[:2]
        to_world = heading_rotation(yaw).T
        direction = to_world[:, 0]
        centre = np.array([memory.footstep_x_m, memory.footstep_y_m])
        along = float(direction @ (centre - stance_xy))
        if along + memory.footstep_ahead_m >= near_m and along + memory.footstep_back_m <= far_m:
            return False
        middle = 0.5 * (near_m + far_m)
        config = dataclasses.replace(self.config.footstep, max_shift_m=0.5 * (far_m - near_m))
        lateral = centre - stance_xy - along * direction
        plan = plan_footstep(self._terrain.height_m, stance_xy,
                             stance_xy + middle * direction + lateral, direction,
                             config)  # fmt: skip
        if not plan.level:
            return False
        memory.footstep_x_m, memory.footstep_y_m = (float(c) for c in plan.xy_W)
        memory.footstep_back_m, memory.footstep_ahead_m = plan.range_m
        return True

    def _apply_offsets(self, h_d, dh_d, offsets, tau: float) -> None:
        """Add the blended placement offsets ``(pitch, roll, yaw)`` (rad) to ``h_d`` (in
        place), keeping the foot depth."""
        b, db = blend(tau)
        pitch, roll, yaw = offsets
        values, rates = h_d.tolist(), dh_d.tolist()
        leg = keep_foot_depth(values[SWING_LENGTH], rates[SWING_LENGTH],
                              (values[SWING_PITCH], values[SWING_ROLL]),
                              (rates[SWING_PITCH], rates[SWING_ROLL]),
                              (b * pitch, b * roll))  # fmt: skip
        h_d[SWING_LENGTH], dh_d[SWING_LENGTH] = leg
        h_d[SWING_PITCH] = values[SWING_PITCH] + b * pitch
        h_d[SWING_ROLL] = values[SWING_ROLL] + b * roll
        h_d[SWING_YAW] = values[SWING_YAW] + b * yaw
        dh_d[SWING_PITCH] = rates[SWING_PITCH] + db * pitch
        dh_d[SWING_ROLL] = rates[SWING_ROLL] + db * roll
        dh_d[SWING_YAW] = rates[SWING_YAW] + db * yaw

    def _unloading_feedforward(self, u_ff, snapshot, u_last, memory, switched, tau):
        """``u_ff`` with the swing leg's part scaled by the share of its foot's load shed
        since the stance switch (never decreasing; all of it from ``tau = blend_phase``)."""
        if memory.ticks == 0:  # the first step starts on the gait, its swing foot in the air
            memory.swing_feedforward_share = 1.0
        if memory.swing_feedforward_share >= 1.0 and not switched:
            return u_ff
        swing = swing_side(memory.phase.stance)
        toe_torque = float(u_last[self._toe_actuator[swing]])
        load = self._loads.vertical_force_N(snapshot, swing, toe_torque)
        if switched:
            memory.switch_load_N = max(load, 1.0)
            memory.swing_feedforward_share = 0.0
        shed = 1.0 if tau >= self.config.blend_phase else 1.0 - load / memory.switch_load_N
        share = memory.swing_feedforward_share = max(memory.swing_feedforward_share,
                                                     min(max(shed, 0.0), 1.0))  # fmt: skip
        u_ff = u_ff.copy()
        u_ff[self._leg_actuators[swing]] *= share
        return u_ff

    def _start_blend(self, tau: float) -> tuple[tuple[float, float], tuple[float, float]]:
        """Cubic decay of the start error and its rate: weights and their phase derivatives."""
        width = self.config.blend_phase
        s = tau / width
        if s >= 1.0:
            return (0.0, 0.0), (0.0, 0.0)
        h00, h10 = 1 - 3 * s**2 + 2 * s**3, (s - 2 * s**2 + s**3) * width
        d00, d10 = (-6 * s + 6 * s**2) / width, 1 - 4 * s + 3 * s**2
        return (h00, h10), (d00, d10)

    def _torques(self, measured, h_d, hd_dot, u_ff, stance, u: np.ndarray) -> None:
        """Joint-level PD through the foot-fixed output Jacobian, plus feedforward, written
        into ``u`` (N m, actuator order)."""
        columns, kp, kd = self._pd[stance]
        errors, position_errors, rate_errors = self._output_errors
        np.subtract(h_d, measured.h, out=position_errors)
        np.subtract(hd_dot, measured.hdot_rigid, out=rate_errors)
        joint_errors = solve(measured.J_motor, errors)
        u[:] = u_ff  # the stance toe keeps the gait's feedforward, zero
        # kp e + kd de/dt per motor, as the row sum of the (kp, kd) and error columns was:
        # that sum, (0 + kp e) + kd de, differs from kp e + kd de only in a zero's sign, which
        # the + 0.0 makes the same
        pd = kp * joint_errors[:, 0]
        pd += kd * joint_errors[:, 1]
        pd += 0.0
        u[columns] += pd
