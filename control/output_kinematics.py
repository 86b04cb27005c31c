"""Virtual outputs h0(q), their rates and the foot-fixed output Jacobian, fast, on a float plant.

The same nine outputs as :func:`cassie_model.outputs.virtual_outputs` (torso roll, stance hip
yaw, torso pitch, stance leg length, swing leg roll, swing hip yaw, swing leg pitch, swing leg
length, swing foot pitch; rad and m), computed from the double-precision points and Jacobians
of a :class:`~control.state_kinematics.KinematicsSnapshot` instead of AutoDiffXd, so that a
controller can evaluate them at every control tick.

Two Jacobians (9 x nv unless said otherwise):

* ``J_v``: ``dh0/dt = J_v v`` for any motion (the rates of the measured outputs);
* ``J_motor`` (9 x 9): the outputs' rates per motor rate when the stance foot is held still
  on the ground, the achilles rods stay closed, the four spring deflections and the stance
  toe angle are held at their measured values (the stance toe is passive and not one of
  the columns). Its columns are the nine motors but the stance toe, in the order of
  :meth:`OutputKinematics.motor_columns`; it is the Jacobian a one-step inverse
  kinematics of the desired outputs needs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.multibody.plant import MultibodyPlant

from cassie_model.coordinates import CassieCoordinates, heading_rotation
from cassie_model.outputs import swing_side
from cassie_model.parameters import SIDES
from control.state_kinematics import KinematicsSnapshot, solve

_QUARTER_TURN = np.array([[0.0, 1.0], [-1.0, 0.0]])
SPRING_JOINTS = ("knee_joint", "ankle_spring_joint")
"""Spring deflection joints of each leg (compliant variant)."""


@dataclass
class OutputState:
    """Outputs and Jacobians at one state.

    Attributes:
        h: h0(q), the nine outputs (rad, m).
        hdot: dh0/dt at the state's velocities (rad/s, m/s).
        hdot_rigid: dh0/dt at the state's velocities with the leaf springs' deflection rates
            removed (spring rates zero, tarsus rates those that keep the rods closed): the
            output rates the motors and the floating base cause, free of spring ringing.
        J_v: 9 x nv Jacobian with ``hdot = J_v v``.
        J_motor: 9 x 9 foot-fixed Jacobian (see the module docstring), or ``None`` if not
            requested.
    """

    h: np.ndarray
    hdot: np.ndarray
    hdot_rigid: np.ndarray
    J_v: np.ndarray
    J_motor: np.ndarray | None


class OutputKinematics:
    """h0, its rates and Jacobians on a float Cassie plant (either variant), from a
    :class:`~control.state_kinematics.KinematicsSnapshot` of that plant.

    Args:
        plant: a finalized float Cassie plant (it may hold a ground too).
    """

    def __init__(self, plant: MultibodyPlant) -> None:
        self.plant = plant
        self.coords = CassieCoordinates(plant)
        self.nv = plant.num_velocities()
        names = self.coords.velocity_names
        self.spring_velocity_indices = np.array(
            [i for i, n in enumerate(names) if n.rsplit("_", 1)[0] in SPRING_JOINTS]
        )
        self._tarsus_v = [self.coords.v_index(f"ankle_joint_{s}") for s in SIDES]
        self._hip_yaw = {s: self.coords.v_index(f"hip_yaw_{s}") for s in SIDES}
        self._hip_yaw_q = {s: self.coords.q_index(f"hip_yaw_{s}") for s in SIDES}
        motor_v = [self.coords.v_index(n) for n in self.coords.actuator_names]
        self._columns, self._motor_v, self._dependent_v = {}, {}, {}
        for stance in SIDES:
            toe = self.coords.actuator_names.index(f"toe_{stance}")
            self._columns[stance] = [i for i in range(len(motor_v)) if i != toe]
            self._motor_v[stance] = np.array([motor_v[i] for i in self._columns[stance]])
            held = {*self.spring_velocity_indices, self.coords.v_index(f"toe_{stance}")}
            self._dependent_v[stance] = np.array(
                [i for i in range(self.nv) if i not in held and i not in self._motor_v[stance]]
            )

    def motor_columns(self, stance: str) -> list[int]:
        """Actuator indices of ``J_motor``'s columns: every motor but the stance toe."""
        return list(self._columns[stance])

    def evaluate(
        self, snapshot: KinematicsSnapshot, stance: str, *, motor_jacobian: bool = True
    ) -> OutputState:
        """Outputs, rates and Jacobians for ``stance`` at the snapshot's state."""
        q, v = snapshot.q, snapshot.v
        swing = swing_side(stance)
        R = snapshot.R_WP
        yaw, pitch = math.atan2(R[1, 0], R[0, 0]), math.asin(max(-1.0, min(1.0, -R[2, 0])))
        roll = math.atan2(R[2, 1], R[2, 2])
        cy, sy, cp, sp = math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch)
        # rpy rates per world angular velocity (R = Rz(yaw) Ry(pitch) Rx(roll))
        J = np.zeros((9, self.nv))
        J[0, :2] = cy / cp, sy / cp
        J[2, :2] = -sy, cy
        J_yaw = np.zeros(self.nv)
        J_yaw[:3] = sp * cy / cp, sp * sy / cp, 1.0
        h = np.zeros(9)
        h[0], h[2] = roll, pitch
        for row, side in ((1, stance), (5, swing)):
            h[row] = q[self._hip_yaw_q[side]]
            J[row, self._hip_yaw[side]] = 1.0
        # the stance leg, swing leg and swing sole vectors, turned into the heading frame
        stance_leg, swing_leg = snapshot.legs[stance], snapshot.legs[swing]
        contact, J_contact = swing_leg.contact_W, swing_leg.J_contact
        vectors_W = np.column_stack([
            stance_leg.toe_W - stance_leg.hip_W, swing_leg.toe_W - swing_leg.hip_W,
            contact[:, 0] - contact[:, 1],
        ])  # fmt: skip
        J_W = np.stack([
            stance_leg.J_toe - stance_leg.J_hip, swing_leg.J_toe - swing_leg.J_hip,
            J_contact[:3] - J_contact[3:],
        ])  # fmt: skip
        R_HW, dR_HW = np.eye(3), np.zeros((3, 3))
        R_HW[:2, :2] = heading_rotation(yaw)
        dR_HW[:2, :2] = R_HW[:2, :2] @ _QUARTER_TURN  # d R_HW / d yaw
        vectors_H = R_HW @ vectors_W
        J_H = R_HW @ J_W + (dR_HW @ vectors_W).T[:, :, None] * J_yaw
        h[3], J[3] = _leg_angle("length", vectors_H[:, 0], J_H[0])
        for name, row in (("roll", 4), ("pitch", 6), ("length", 7)):
            h[row], J[row] = _leg_angle(name, vectors_H[:, 1], J_H[1])
        h[8], J[8] = _foot_pitch(vectors_H[:, 2], J_H[2])
        J_motor = self._foot_fixed_jacobian(J, snapshot, stance) if motor_jacobian else None
        return OutputState(
            h=h,
            hdot=J @ v,
            hdot_rigid=J @ self._rigid_rates(v, snapshot.J_rod),
            J_v=J,
            J_motor=J_motor,
        )

    def _rigid_rates(self, v: np.ndarray, J_rod: np.ndarray) -> np.ndarray:
        """``v`` with zero spring rates and the tarsus rates that keep the rods closed."""
        rigid = v.copy()
        rigid[self.spring_velocity_indices] = 0.0
        for row, tarsus in enumerate(self._tarsus_v):
            rigid[tarsus] = 0.0
            rigid[tarsus] = -(J_rod[row] @ rigid) / J_rod[row, tarsus]
        return rigid

    def _foot_fixed_jacobian(
        self, J: np.ndarray, snapshot: KinematicsSnapshot, stance: str
    ) -> np.ndarray:
        """``J_motor``: J_v restricted to motions that keep the stance foot still."""
        leg = snapshot.legs[stance]
        # stance toe link still (6), rods closed (2); springs and stance toe held (not unknowns)
        A = np.vstack([leg.J_toe_angular, leg.J_toe, snapshot.J_rod])
        columns, dependent = self._motor_v[stance], self._dependent_v[stance]
        # A v = 0 with v = [v_dependent; v_motor; v_held = 0]: v_dependent = -A_d^-1 A_m v_motor.
        N_dependent = -solve(A[:, dependent], A[:, columns])
        return J[:, columns] + J[:, dependent] @ N_dependent


def _leg_angle(name: str, r: np.ndarray, J_r: np.ndarray) -> tuple[float, np.ndarray]:
    """Leg length (m), pitch or roll (rad) of the heading-frame leg vector, and its gradient."""
    if name == "length":
        length = math.sqrt(r @ r)
        return length, r @ J_r / length
    i = 0 if name == "pitch" else 1  # pitch atan2(r_x, -r_z), roll atan2(r_y, -r_z)
    a, b = float(r[i]), -float(r[2])
    return math.atan2(a, b), (b * J_r[i] + a * J_r[2]) / (a * a + b * b)


def _foot_pitch(d: np.ndarray, J_d: np.ndarray) -> tuple[float, np.ndarray]:
    """Sole pitch ``-atan2(d_z, |d_xy|)`` (rad, toe down positive) and its gradient."""
    x, y, z = float(d[0]), float(d[1]), float(d[2])
    horizontal = math.hypot(x, y)
    J_horizontal = (x * J_d[0] + y * J_d[1]) / horizontal
    denominator = z * z + horizontal * horizontal
    return (
        -math.atan2(z, horizontal),
        -(horizontal * J_d[2] - z * J_horizontal) / denominator,
    )
