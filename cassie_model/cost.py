"""The gait-library cost of the source paper, shared by every method that reports it.

Integrand (per second of motion)::

    ||u||^2 + c (torso_pitch^2 + torso_roll^2
                 + hip_roll_left^2 + hip_yaw_left^2 + hip_roll_right^2 + hip_yaw_right^2)

with u the 10 motor torques (N m), angles in rad and ``c`` the posture weight
(N^2 m^2 / rad^2). Integrated over the step in time (the paper integrates over the phase
tau in [0, 1]; the two differ by the step time, 0.4 s).
"""

from __future__ import annotations

import numpy as np

DEFAULT_POSTURE_WEIGHT = 30000.0
"""The paper leaves c open. 30000 N^2 m^2/rad^2 makes 0.1 rad of posture error cost as much as
about 17 N m of torque on every motor; a much smaller weight lets the optimal step lean the
torso far forward to save torque (docs/benchmarks.md, "Reasons behind the controller's
defaults")."""

POSTURE_JOINTS = ("hip_roll_left", "hip_yaw_left", "hip_roll_right", "hip_yaw_right")


def torque_integrand(u):
    """``||u||^2`` (N^2 m^2) of motor torques ``u`` (N m) along the last axis.

    Works on floats, NumPy arrays (also of AutoDiffXd or symbolic expressions) and CasADi
    vectors of any length.

    >>> float(torque_integrand(np.array([3.0, 4.0])))
    25.0
    """
    if isinstance(u, np.ndarray):
        return (u * u).sum(axis=-1)
    return sum((u[k] * u[k] for k in range(1, u.shape[0])), u[0] * u[0])


def posture_integrand(torso_roll, torso_pitch, hip_angles, *, weight: float):
    """``c (torso_roll^2 + torso_pitch^2 + sum of hip_angles^2)`` (N^2 m^2).

    Args:
        torso_roll, torso_pitch: pelvis Euler angles (rad).
        hip_angles: the four angles of :data:`POSTURE_JOINTS` (rad), along the last axis of a
            NumPy array, or a sequence or CasADi vector of four.
        weight: the posture weight ``c`` (N^2 m^2 / rad^2).

    >>> round(float(posture_integrand(0.1, 0.0, np.zeros(4), weight=100.0)), 12)
    1.0
    """
    squares = torso_roll * torso_roll + torso_pitch * torso_pitch
    if isinstance(hip_angles, np.ndarray):
        squares = squares + (hip_angles * hip_angles).sum(axis=-1)
    else:
        for k in range(len(POSTURE_JOINTS)):
            squares = squares + hip_angles[k] * hip_angles[k]
    return weight * squares


def cost_integrand_terms(u, torso_roll, torso_pitch, hip_angles, *, weight: float):
    """The two terms of the integrand: :func:`torque_integrand` and :func:`posture_integrand`.

    >>> torque, posture = cost_integrand_terms(np.ones(10), 0.1, 0.0, np.zeros(4), weight=100.0)
    >>> float(torque), round(float(posture), 12)
    (10.0, 1.0)
    """
    hips = np.asarray(hip_angles)
    return torque_integrand(np.asarray(u)), posture_integrand(
        torso_roll, torso_pitch, hips, weight=weight
    )
