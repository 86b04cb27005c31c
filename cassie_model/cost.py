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
about 17 N m of torque on every motor; at 1000 the optimal step leans the torso 35 to 55 deg
forward to save torque, a gait the walking controller cannot hold."""

POSTURE_JOINTS = ("hip_roll_left", "hip_yaw_left", "hip_roll_right", "hip_yaw_right")


def cost_integrand_terms(u, torso_roll, torso_pitch, hip_angles, *, weight: float):
    """The two terms of the integrand: torque ``||u||^2`` and ``c * posture^2``.

    Args:
        u: motor torques (N m).
        torso_roll, torso_pitch: pelvis Euler angles (rad).
        hip_angles: the four angles of :data:`POSTURE_JOINTS` (rad).
        weight: the posture weight ``c``.

    Works on floats, NumPy arrays (last axis) and AutoDiffXd.

    >>> torque, posture = cost_integrand_terms(np.ones(10), 0.1, 0.0, np.zeros(4), weight=100.0)
    >>> float(torque), round(float(posture), 12)
    (10.0, 1.0)
    """
    u = np.asarray(u)
    hips = np.asarray(hip_angles)
    torque = (u * u).sum(axis=-1)
    posture = weight * (
        torso_roll * torso_roll + torso_pitch * torso_pitch + (hips * hips).sum(axis=-1)
    )
    return torque, posture
