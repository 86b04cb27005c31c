"""Quaternion helpers for Drake's floating base, in plain NumPy (float or AutoDiffXd arrays).

Drake's quaternion floating joint stores ``(w, x, y, z)`` and takes the angular velocity in
the world frame; its kinematic map is ``qdot = 0.5 [0, omega] (x) quat`` with the stored,
unnormalized quaternion.
"""

from __future__ import annotations

import numpy as np


def quaternion_rate(quat, omega_W):
    """d(quat)/dt for angular velocity ``omega_W`` (rad/s, world frame).

    >>> quaternion_rate(np.array([1.0, 0, 0, 0]), np.array([0.0, 0, 2.0])) + 0.0
    array([0., 0., 0., 1.])
    """
    w, x, y, z = quat
    ox, oy, oz = omega_W
    return 0.5 * np.array(
        [-x * ox - y * oy - z * oz, w * ox + z * oy - y * oz, -z * ox + w * oy + x * oz,
         y * ox - x * oy + w * oz]
    )  # fmt: skip


def angular_velocity_W(quat, rate):
    """The vector part of ``2 rate (x) conj(quat)``: the angular velocity (rad/s, world
    frame) of a quaternion moving at ``rate``, times ``|quat|^2``; the inverse of
    :func:`quaternion_rate` (any scalar type that supports arithmetic).

    >>> q = np.array([np.cos(0.2), 0.0, np.sin(0.2), 0.0])
    >>> np.round(angular_velocity_W(q, quaternion_rate(q, np.array([0.1, -0.2, 0.3]))), 12)
    array([ 0.1, -0.2,  0.3])
    """
    cw, cx, cy, cz = (quat[i] for i in range(4))
    dw, dx, dy, dz = (rate[i] for i in range(4))
    # 2 (cw d_vec - dw c_vec - d_vec x c_vec)
    return 2 * np.array([cw * dx - dw * cx - (dy * cz - dz * cy),
                         cw * dy - dw * cy - (dz * cx - dx * cz),
                         cw * dz - dw * cz - (dx * cy - dy * cx)])  # fmt: skip


def position_rate(q, v):
    """qdot of the full generalized position (pelvis quaternion first) from v."""
    return np.concatenate([quaternion_rate(q[:4], v[:3]), v[3:]])


def roll_pitch_yaw_homogeneous(w, x, y, z, *, atan2=np.arctan2, asin=np.arcsin):
    """Z-Y-X Euler angles (rad) of the rotation of a quaternion of any nonzero norm.

    The homogeneous form stays defined away from unit norm (as a solver's iterates are), so
    ``asin`` never sees an argument outside [-1, 1]. ``atan2`` and ``asin`` can be swapped
    for symbolic versions.

    >>> q = 2 * np.array([np.cos(0.1), 0, 0, np.sin(0.1)])
    >>> np.round(roll_pitch_yaw_homogeneous(*q), 12)
    array([0. , 0. , 0.2])
    """
    ww, xx, yy, zz = w * w, x * x, y * y, z * z
    roll = atan2(2 * (w * x + y * z), ww - xx - yy + zz)
    pitch = asin(2 * (w * y - z * x) / (ww + xx + yy + zz))
    yaw = atan2(2 * (w * z + x * y), ww + xx - yy - zz)
    return np.array([roll, pitch, yaw])


def normalized(quat):
    """The quaternion scaled to unit norm."""
    return quat / np.sqrt((quat * quat).sum())
