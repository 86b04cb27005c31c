"""Speed and heading regulation by swing-leg placement: the library's rule and a 3D-LIP baseline.

Both give offsets (rad) added to three desired outputs of the swing leg, blended in over the
step by :func:`blend` (0 at touchdown of the previous step, 1 at the nominal touchdown), so
the swing foot lands where the offsets say:

* swing leg pitch (output 6, positive with the foot ahead of the hip): the sagittal offset;
* swing leg roll (output 4, positive with the foot left of the hip): the lateral offset;
* swing hip yaw (output 5): the turning offset, ``yaw_rate * step_time + k (psi_cmd - psi)``
  (the new stance foot lands turned; as its hip yaw returns to the gait's, the pelvis turns),
  ``psi`` the heading walked: the pelvis yaw less the gait's own pelvis yaw at the same speed
  and phase, so that the loop does not fight the yaw swing the gait was optimized with.

``library``: sagittally (Gong et al. 2019, as the gait-library paper regulates) ``delta = Kp
(v_hat - v_cmd) + Kd (v_hat - v_hat_last) + Ki e``, ``v_hat`` the estimated pelvis velocity
along the heading, ``v_hat_last`` its value at the previous touchdown, ``e`` the integral of
the pelvis velocity error ``v - v_cmd`` (m; the distance walked ahead of the commanded motion),
bounded. Beyond a knee of ``|v_hat - v_cmd|`` the proportional term grows with a smaller slope
(:func:`sagittal_proportional_rad`): walking errors stay below the knee and see the full gain,
while the error a push leaves sees less of it, so that the step after a push does not overshoot
into a fall the other way. A faster robot places its foot further ahead: the linear inverted
pendulum's velocity is an integrator of the foot placement. The estimate is the pelvis velocity
averaged over a short window (0.1 s), close to the velocity at touchdown, which sets the next
step in the pendulum: a one-step average, unbiased as it is, made the loop slow and oscillatory
(a 0.5 m/s walk swung +-0.05 m/s over six steps and a 6 N s push felled it). The short window
reads the gait's within-step speed swing (faster than average near touchdown), and the
full-order gait on the compliant robot needs a small standing offset to hold its speed; the
integral removes the steady error both leave.

The window sees a push only as it passes through it: after a push the velocity at touchdown
can differ from ``v_hat`` by most of the push (a push late in a step is read by the next
step's window when that step is half over; a push early in a step leaves ``v_hat`` high
through the next step although its placement has already stopped the robot). The error the
proportional term acts on is therefore ``v_hat - v_cmd`` plus the part of its difference from
``v_td_x - v_td_x_gait``, the 3D-LIP's predicted touchdown speed against the gait's own at the
same phase (as laterally, below), beyond a dead band (:func:`sagittal_error_mps`). In walking
the two errors agree within the band and the rule is the windowed one, which walks the whole
speed range where the prediction alone does not (docs/benchmarks.md, "Reasons behind the
controller's defaults").

Laterally the offset is ``Kp_y (v_td - v_td_gait - k_y vy_cmd)``: ``v_td`` is the centre of
mass velocity at the nominal touchdown as the 3D-LIP predicts it from the current state
(:mod:`control.touchdown_prediction`), ``v_td_gait`` the same prediction along the gait at
the same speed and phase (mirrored for left stance), ``k_y`` a command gain. The prediction
is nearly constant over a step, so the loop sees a lateral disturbance at once and without
the sway of the velocity itself: with a windowed lateral velocity instead (0.05 or 0.1 s),
the lateral sway grew over three to five steps until a fall at -1, 0.25 and +1 m/s, and a
lateral Kd or an integral destabilized it. ``k_y`` is calibrated so that a lateral command
on the shipped library's straight gaits is walked at its speed (docs/benchmarks.md, "Reasons
behind the controller's defaults"). A slow stride integral ``s`` removes the steady lateral
error that the prediction and ``k_y`` leave (the gait's own lateral speed is not walked
exactly where the touchdown comes early or late): at every touchdown ``s += g (vy_cmd -
vy_stride)``, bounded, ``vy_stride`` the pelvis's mean lateral velocity over the last two
steps (a stride: one of each stance, so the sway cancels), and the target becomes
``v_td_gait + k_y vy_cmd + s``. Once a step and on the stride's mean, it is far slower than
the step-rate lateral loop that a per-tick integral destabilized.

``lip``: the foot placement of the 3D linear inverted pendulum (:mod:`planning.lip.pendulum`)
for the commanded velocity instead: the centre of mass relative to the stance foot is
propagated to the nominal touchdown, and the foot is placed so that the next step ends with
the velocity of the commanded walk primitive (the velocity dead-beat placement,
``d = Tc (C v_td - v_end) / S`` per axis); the placement becomes swing leg pitch and roll
angles at the desired touchdown leg length, and the offsets are their differences from the
gait's own angles at touchdown.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from control.commands import VelocityCommand
from planning.lip.pendulum import StepHyperbolics, lip_state, time_constant_s

REGULATORS = ("library", "lip")


@dataclass(frozen=True)
class RegulationConfig:
    """Gains and limits of the swing-leg placement.

    Attributes:
        mode: ``"library"`` or ``"lip"`` (module docstring).
        sagittal_kp_rad_per_mps: Kp of the swing leg pitch offset (rad per m/s).
        sagittal_knee_mps: speed error beyond which the proportional term has the slope
            ``sagittal_kp_beyond_knee_rad_per_mps`` (m/s, > 0; ``inf``: linear throughout).
        sagittal_kp_beyond_knee_rad_per_mps: slope of the proportional term beyond the knee
            (rad per m/s).
        sagittal_prediction_deadband_mps: how far the 3D-LIP's predicted touchdown speed
            error may differ from the windowed estimate's error before the difference beyond
            it enters the sagittal error (m/s, >= 0; ``inf``: the windowed estimate alone),
            so that a push is answered in the step it happens in, not a window later.
        sagittal_kd_rad_per_mps: Kd of the swing leg pitch offset (rad per m/s).
        sagittal_ki_rad_per_m: Ki of the swing leg pitch offset (rad per m).
        lateral_kp_rad_per_mps: Kp of the swing leg roll offset, per m/s of predicted
            touchdown velocity error (rad per m/s), on gaits of lateral speed up to
            ``lateral_kp_taper_mps[0]``.
        lateral_kp_at_taper_end_rad_per_mps: the Kp on gaits of lateral speed from
            ``lateral_kp_taper_mps[1]`` on (rad per m/s), linear in between: the gaits at the
            library's lateral end sway into a fall with the higher gain, and lateral commands
            near 0 are followed more closely with it (docs/benchmarks.md, "Session 23").
        lateral_kp_taper_mps: the gait lateral speeds (m/s, magnitude) between which the Kp
            tapers.
        lateral_command_gain: ``k_y``, the touchdown velocity shift per m/s of lateral
            command (dimensionless).
        lateral_integral_gain: ``g``, the stride integral's share of each stride's lateral
            speed error (dimensionless, per step; 0 disables it).
        max_lateral_shift_mps: bound on the stride integral (m/s).
        max_integral_m: bound on the sagittal velocity-error integral (m).
        max_offset_rad: bound on each leg-angle offset (rad).
        sagittal_window_s: velocity averaging window of the sagittal estimate (s).
        heading_kp: turning offset per heading error (rad/rad).
        max_yaw_offset_rad: bound on the turning offset (rad).
        lip_com_height_m: pendulum height of the touchdown predictions (``library``) and of
            the ``lip`` baseline's placement (m).
        lip_step_width_m: lateral foot spacing of the ``lip`` walk primitive (m); wider
            primitives let the sway grow until a fall walking backwards (docs/benchmarks.md,
            "Session 23").
    """

    mode: str = "library"
    sagittal_kp_rad_per_mps: float = 0.4
    sagittal_knee_mps: float = 0.15
    sagittal_kp_beyond_knee_rad_per_mps: float = 0.2
    sagittal_prediction_deadband_mps: float = 0.3
    sagittal_kd_rad_per_mps: float = 0.1
    sagittal_ki_rad_per_m: float = 0.1
    lateral_kp_rad_per_mps: float = 0.3
    lateral_kp_at_taper_end_rad_per_mps: float = 0.25
    lateral_kp_taper_mps: tuple[float, float] = (0.2, 0.3)
    lateral_command_gain: float = 0.5
    lateral_integral_gain: float = 0.1
    max_lateral_shift_mps: float = 0.15
    max_integral_m: float = 0.5
    max_offset_rad: float = 0.3
    sagittal_window_s: float = 0.1
    heading_kp: float = 0.5
    max_yaw_offset_rad: float = 0.3
    lip_com_height_m: float = 0.85
    lip_step_width_m: float = 0.1

    def __post_init__(self) -> None:
        if self.mode not in REGULATORS:
            raise ValueError(f"unknown regulator {self.mode!r}; choose {' or '.join(REGULATORS)}")
        if not self.sagittal_knee_mps > 0.0:
            raise ValueError(f"sagittal_knee_mps {self.sagittal_knee_mps} must be > 0 m/s")
        band = self.sagittal_prediction_deadband_mps
        if not band >= 0.0:
            raise ValueError(f"sagittal_prediction_deadband_mps {band} must be >= 0 m/s")
        start, end = self.lateral_kp_taper_mps
        if not 0.0 <= start < end:
            raise ValueError(f"lateral_kp_taper_mps {self.lateral_kp_taper_mps}: need "
                             "0 <= start < end (m/s)")  # fmt: skip


def sagittal_proportional_rad(error_mps: float, config: RegulationConfig) -> float:
    """The proportional term of the sagittal offset (rad) at a speed error (m/s): slope
    ``sagittal_kp_rad_per_mps`` up to the knee, ``sagittal_kp_beyond_knee_rad_per_mps``
    beyond it, continuous and odd.

    >>> config = RegulationConfig(sagittal_kp_rad_per_mps=0.4, sagittal_knee_mps=0.2,
    ...                           sagittal_kp_beyond_knee_rad_per_mps=0.1)
    >>> [round(sagittal_proportional_rad(e, config), 6) for e in (0.1, -0.5)]
    [0.04, -0.11]
    """
    knee = config.sagittal_knee_mps
    if abs(error_mps) <= knee:
        return config.sagittal_kp_rad_per_mps * error_mps
    edge = math.copysign(knee, error_mps)
    return (config.sagittal_kp_rad_per_mps * edge
            + config.sagittal_kp_beyond_knee_rad_per_mps * (error_mps - edge))


def sagittal_error_mps(window_error_mps: float, predicted_error_mps: float,
                       config: RegulationConfig) -> float:  # fmt: skip
    """The sagittal speed error (m/s) the proportional term acts on: the windowed estimate's
    error ``v_hat - v_cmd`` plus the part of its difference from the predicted touchdown
    speed error ``v_td - v_td_gait`` beyond ``sagittal_prediction_deadband_mps``.

    >>> config = RegulationConfig(sagittal_prediction_deadband_mps=0.2)
    >>> [round(sagittal_error_mps(0.9, p, config), 6) for p in (0.8, -0.1)]
    [0.9, 0.1]
    """
    gap = predicted_error_mps - window_error_mps
    band = config.sagittal_prediction_deadband_mps
    if abs(gap) <= band:
        return window_error_mps
    return window_error_mps + gap - math.copysign(band, gap)


def stride_shift_mps(shift_mps: float, command_vy_mps: float, stride_vy_mps: float,
                     config: RegulationConfig) -> float:
    """The stride integral after a touchdown (module docstring), bounded (m/s).

    >>> stride_shift_mps(0.0, 0.5, 0.25, RegulationConfig(lateral_integral_gain=0.5))
    0.125
    >>> stride_shift_mps(0.14, 0.3, 0.0, RegulationConfig())
    0.15
    """
    bound = config.max_lateral_shift_mps
    shift = shift_mps + config.lateral_integral_gain * (command_vy_mps - stride_vy_mps)
    return min(max(shift, -bound), bound)


def blend(tau: float) -> tuple[float, float]:
    """Smooth step ``3 tau^2 - 2 tau^3`` on [0, 1] and its phase derivative."""
    tau = min(max(tau, 0.0), 1.0)
    return 3 * tau**2 - 2 * tau**3, 6 * tau * (1 - tau)


def lateral_kp(lateral_gait_mps: float, config: RegulationConfig) -> float:
    """The library rule's lateral Kp (rad per m/s) on a gait of this lateral speed (m/s):
    ``lateral_kp_rad_per_mps`` up to the taper's start, ``lateral_kp_at_taper_end_rad_per_mps``
    from its end on, linear in between.

    >>> config = RegulationConfig()
    >>> [round(lateral_kp(vy, config), 3) for vy in (0.0, -0.2, 0.25, -0.3, 0.4)]
    [0.3, 0.3, 0.275, 0.25, 0.25]
    """
    start, end = config.lateral_kp_taper_mps
    share = min(max((abs(lateral_gait_mps) - start) / (end - start), 0.0), 1.0)
    return (config.lateral_kp_rad_per_mps
            + share * (config.lateral_kp_at_taper_end_rad_per_mps - config.lateral_kp_rad_per_mps))


def library_offsets(
    v_hat_x_mps: float,
    v_last_x_mps: float,
    distance_error_m: float,
    touchdown_y_mps: float,
    gait_touchdown_y_mps: float,
    command: VelocityCommand,
    config: RegulationConfig,
    lateral_shift_mps: float = 0.0,
    touchdown_x_mps: float | None = None,
    gait_touchdown_x_mps: float = 0.0,
    lateral_gait_mps: float = 0.0,
) -> tuple[float, float]:
    """Swing leg (pitch, roll) offsets (rad) of the library rule (module docstring).

    Args:
        v_hat_x_mps: estimated pelvis velocity along the heading now (m/s).
        v_last_x_mps: the estimate at the previous touchdown (m/s).
        distance_error_m: integral of the sagittal velocity error (m).
        touchdown_y_mps: predicted lateral touchdown velocity of the robot (m/s, heading
            frame, positive to the left).
        gait_touchdown_y_mps: the same prediction along the gait at this phase (m/s).
        command: the velocity command.
        config: gains and bounds.
        lateral_shift_mps: the stride integral ``s`` (m/s).
        touchdown_x_mps: predicted sagittal touchdown velocity of the robot (m/s, heading
            frame); None: the windowed estimate alone.
        gait_touchdown_x_mps: the same prediction along the gait at this phase (m/s).
        lateral_gait_mps: the lateral speed of the gait walked (m/s), which sets the lateral
            Kp (:func:`lateral_kp`).
    """
    error = v_hat_x_mps - command.vx_mps
    if touchdown_x_mps is not None:
        error = sagittal_error_mps(error, touchdown_x_mps - gait_touchdown_x_mps, config)
    pitch = (
        sagittal_proportional_rad(error, config)
        + config.sagittal_kd_rad_per_mps * (v_hat_x_mps - v_last_x_mps)
        + config.sagittal_ki_rad_per_m * distance_error_m
    )
    target_y = (gait_touchdown_y_mps + config.lateral_command_gain * command.vy_mps
                + lateral_shift_mps)  # fmt: skip
    roll = lateral_kp(lateral_gait_mps, config) * (touchdown_y_mps - target_y)
    limit = config.max_offset_rad
    return min(max(pitch, -limit), limit), min(max(roll, -limit), limit)


def lip_foot_offset_H(
    com_H: np.ndarray,
    com_velocity_H: np.ndarray,
    remaining_s: float,
    step_time_s: float,
    next_stance: str,
    command: VelocityCommand,
    config: RegulationConfig,
) -> np.ndarray:
    """Where the 3D-LIP puts the swing foot, relative to the centre of mass at touchdown (m).

    Args:
        com_H: centre of mass relative to the stance foot now (m, heading frame x, y).
        com_velocity_H: its velocity (m/s, heading frame).
        remaining_s: time to the nominal touchdown (s).
        step_time_s: step duration (s).
        next_stance: the swing leg, stance leg of the next step.
        command: the velocity command.
        config: pendulum height and step width.
    """
    tc = time_constant_s(config.lip_com_height_m)
    hyper = StepHyperbolics.from_support_time(tc_s=tc, support_time_s=step_time_s)
    _, v_td = lip_state(com_H, com_velocity_H, remaining_s, tc)
    c, s = hyper.cosh, hyper.sinh
    # Walk primitive of the next step: ends at (xbar, +-ybar) from its foot, average speed
    # 2 xbar / T forward; it ends moving towards the side of the foot after it.
    x_bar = command.vx_mps * step_time_s / 2
    y_bar = config.lip_step_width_m / 2
    toward = 1.0 if next_stance == "right" else -1.0  # +1: the foot after it lands left
    v_end = np.array(
        [x_bar * (c + 1) / (tc * s), toward * y_bar * (c - 1) / (tc * s) + command.vy_mps]
    )
    return tc * (c * v_td - v_end) / s


def leg_angles_for_foot(foot_from_hip_H: np.ndarray, leg_length_m: float) -> tuple[float, float]:
    """Leg (pitch, roll) (rad) that reach a foot at a horizontal offset from the hip (m)."""
    horizontal = float(np.hypot(*foot_from_hip_H))
    depth = math.sqrt(max(leg_length_m**2 - horizontal**2, 0.01 * leg_length_m**2))
    return math.atan2(foot_from_hip_H[0], depth), math.atan2(foot_from_hip_H[1], depth)


def keep_foot_depth(
    length_m: float, dlength: float, angles: np.ndarray, dangles: np.ndarray, offsets: np.ndarray
) -> tuple[float, float]:
    """Swing leg length (m) that keeps the foot's depth below the hip when the leg's pitch and
    roll are offset, and its phase derivative.

    The heading-frame leg vector has depth ``D = L / g(pitch, roll)`` below the hip,
    ``g = sqrt(1 + tan^2 pitch + tan^2 roll)``; the offset leg keeps ``D``, so that moving the
    foot ahead or aside does not lift it off its path to the ground.

    Args:
        length_m: the gait's swing leg length (m) and ``dlength`` its phase derivative.
        dlength: phase derivative of ``length_m``.
        angles: the gait's (pitch, roll) of the swing leg (rad).
        dangles: their phase derivatives.
        offsets: the (pitch, roll) offsets (rad), blended; their phase rates are ignored.
    """

    pitch, roll = float(angles[0]), float(angles[1])
    dpitch, droll = float(dangles[0]), float(dangles[1])
    g0, dg0 = _depth_factor_and_rate(pitch, roll, dpitch, droll)
    g1, dg1 = _depth_factor_and_rate(pitch + float(offsets[0]), roll + float(offsets[1]),
                                     dpitch, droll)  # fmt: skip
    ratio = g1 / g0
    return length_m * ratio, dlength * ratio + length_m * (dg1 * g0 - g1 * dg0) / g0**2


def _depth_factor_and_rate(pitch: float, roll: float, dpitch: float,
                           droll: float) -> tuple[float, float]:  # fmt: skip
    """``g = sqrt(1 + tan^2 pitch + tan^2 roll)`` of :func:`keep_foot_depth` and its phase
    derivative, given the angles' phase derivatives."""
    tp, tr = math.tan(pitch), math.tan(roll)
    g = math.sqrt(1.0 + tp * tp + tr * tr)
    return g, (tp * (1.0 + tp * tp) * dpitch + tr * (1.0 + tr * tr) * droll) / g


def heading_offset(
    yaw_rate_radps: float, heading_error_rad: float, step_time_s: float, config: RegulationConfig
) -> float:
    """Swing hip yaw offset (rad) that turns the pelvis at the commanded rate."""
    error = math.remainder(heading_error_rad, 2 * math.pi)
    offset = yaw_rate_radps * step_time_s + config.heading_kp * error
    return min(max(offset, -config.max_yaw_offset_rad), config.max_yaw_offset_rad)
