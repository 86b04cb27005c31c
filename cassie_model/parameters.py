"""Cassie's figures used in code (SI units), from the reference sheet and Agility's model.

Everything else (masses, inertias, ranges, limits, damping, rotor inertia) lives in the URDF
files, which ``tools/generate_cassie_model.py`` writes from Agility's MuJoCo model.
"""

from __future__ import annotations

import numpy as np

SIDES = ("left", "right")
"""Leg names, as they end every joint, link and actuator name."""

ACHILLES_ROD_LENGTH_M = 0.5012
"""Length of the achilles rod that closes the knee-tarsus four-bar (m)."""

ACHILLES_THIGH_ANCHOR_M = {
    "left": np.array([0.0, 0.0, 0.045]),
    "right": np.array([0.0, 0.0, -0.045]),
}
"""Rod end on the thigh, in the ``thigh_<side>`` (hip-pitch) frame (m)."""

ACHILLES_HEEL_ANCHOR_M = {
    "left": np.array([0.11877, -0.01, 0.0]),
    "right": np.array([0.11877, -0.01, 0.0]),
}
"""Rod end on the heel spring, in the ``heel_spring_<side>`` frame (m)."""

TOE_CONTACT_POINTS_M = {
    "toe_front": np.array([-0.0457, 0.112, 0.0]),
    "toe_rear": np.array([0.088, 0.0, 0.0]),
}
"""Sole contact points in the ``toe_<side>`` frame (m); the same on both sides."""

SOLE_LENGTH_M = float(np.linalg.norm(TOE_CONTACT_POINTS_M["toe_front"]
                                     - TOE_CONTACT_POINTS_M["toe_rear"]))  # fmt: skip
"""Distance between a foot's two sole contact points (m), along the foot."""

KNEE_SPRING_STIFFNESS_NM_PER_RAD = 1500.0
"""Shin (knee) leaf spring on joint ``knee_joint_<side>``, rest at 0 rad."""

HEEL_SPRING_STIFFNESS_NM_PER_RAD = 1250.0
"""Heel leaf spring on joint ``ankle_spring_joint_<side>``, rest at 0 rad."""

GRAVITY_MPS2 = 9.81
"""Gravitational acceleration (m/s^2), as in Agility's model."""
