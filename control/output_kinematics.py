"""Virtual outputs h0(q), their rates and the foot-fixed output Jacobian, fast, on a float plant.

The same nine outputs as :func:`cassie_model.outputs.virtual_outputs` (torso roll, stance hip
yaw, torso pitch, stance leg length, swing leg roll, swing hip yaw, swing leg pitch, swing leg
length, swing foot pitch; rad and m), computed from double-precision point Jacobians instead
of AutoDiffXd, so that a controller can evaluate them at every control tick (0.2 to 0.4 ms
here with the foot-fixed Jacobian, against 0.5 to 1 ms for h0 and J_v through AutoDiffXd).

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

from dataclasses import dataclass

import numpy as np
from pydrake.math import RollPitchYaw
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import JacobianWrtVariable

from cassie_model.coordinates import CassieCoordinates
from cassie_model.kinematics import CassieKinematics
from cassie_model.outputs import swing_side
from cassie_model.parameters import SIDES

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


def _heading_rotation(yaw: float) -> tuple[np.ndarray, np.ndarray]:
    """``R_HW`` (world to heading) and its derivative with respect to yaw."""
    c, s = np.cos(yaw), np.sin(yaw)
    R = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
    dR = np.array([[-s, c, 0.0], [-c, -s, 0.0], [0.0, 0.0, 0.0]])
    return R, dR


class OutputKinematics:
    """h0, its rates and Jacobians on a float Cassie plant (either variant).

    Args:
        plant: a finalized float Cassie plant (it may hold a ground too).
    """

    def __init__(self, plant: MultibodyPlant) -> None:
        self.plant = plant
        self.coords = CassieCoordinates(plant)
        self.kin = CassieKinematics(plant)
        self.context = plant.CreateDefaultContext()
        self.nv = plant.num_velocities()
        names = self.coords.velocity_names
        self.spring_velocity_indices = [
            i for i, n in enumerate(names) if n.rsplit("_", 1)[0] in SPRING_JOINTS
        ]
        self._motor_v = [self.coords.v_index(n) for n in self.coords.actuator_names]
        self._tarsus_v = {s: self.coords.v_index(f"ankle_joint_{s}") for s in SIDES}

    def motor_columns(self, stance: str) -> list[int]:
        """Actuator indices of ``J_motor``'s columns: every motor but the stance toe."""
        toe = self.coords.actuator_names.index(f"toe_{stance}")
        return [i for i in range(len(self.coords.actuator_names)) if i != toe]

    def evaluate(
        self, q: np.ndarray, v: np.ndarray, stance: str, *, motor_jacobian: bool = True
    ) -> OutputState:
        """Outputs, rates and Jacobians for ``stance`` at the state ``(q, v)``."""
        plant, context, kin = self.plant, self.context, self.kin
        plant.SetPositions(context, q)
        swing = swing_side(stance)
        R_WP = plant.CalcRelativeRotationMatrix(context, kin.world, kin.pelvis)
        rpy = RollPitchYaw(R_WP)
        J_rpy = np.zeros((3, self.nv))
        J_rpy[:, :3] = np.column_stack(
            [rpy.CalcRpyDtFromAngularVelocityInParent(e) for e in np.eye(3)]
        )
        R_HW, dR_HW = _heading_rotation(rpy.yaw_angle())
        J_yaw = J_rpy[2]

        def heading(vector_W: np.ndarray, J_W: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            return R_HW @ vector_W, R_HW @ J_W + np.outer(dR_HW @ vector_W, J_yaw)

        J = np.zeros((9, self.nv))
        h = np.zeros(9)
        h[0], h[2] = rpy.roll_angle(), rpy.pitch_angle()
        J[0], J[2] = J_rpy[0], J_rpy[1]
        for row, side in ((1, stance), (5, swing)):
            index = self.coords.q_index(f"hip_yaw_{side}")
            h[row] = q[index]
            J[row, self.coords.v_index(f"hip_yaw_{side}")] = 1.0
        for side, rows in ((stance, {"length": 3}), (swing, {"roll": 4, "pitch": 6, "length": 7})):
            r, J_r = heading(*self._leg_vector_W(side))
            for name, row in rows.items():
                h[row], J[row] = _leg_angle(name, r, J_r)
        d, J_d = heading(*self._sole_vector_W(swing))
        h[8], J[8] = _foot_pitch(d, J_d)
        J_rod = self.kin.rod_closure_jacobian_v(context)
        J_motor = self._foot_fixed_jacobian(J, J_rod, stance) if motor_jacobian else None
        return OutputState(
            h=h, hdot=J @ v, hdot_rigid=J @ self._rigid_rates(v, J_rod), J_v=J, J_motor=J_motor
        )

    def _rigid_rates(self, v: np.ndarray, J_rod: np.ndarray) -> np.ndarray:
        """``v`` with zero spring rates and the tarsus rates that keep the rods closed."""
        rigid = v.copy()
        rigid[self.spring_velocity_indices] = 0.0
        for row, side in enumerate(SIDES):
            tarsus = self._tarsus_v[side]
            rigid[tarsus] = 0.0
            rigid[tarsus] = -(J_rod[row] @ rigid) / J_rod[row, tarsus]
        return rigid

    def _point_W(self, frame, point: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        p = self.plant.CalcPointsPositions(self.context, frame, point, self.kin.world).ravel()
        J = self.plant.CalcJacobianTranslationalVelocity(
            self.context, JacobianWrtVariable.kV, frame, point, self.kin.world, self.kin.world
        )
        return p, J

    def _leg_vector_W(self, side: str) -> tuple[np.ndarray, np.ndarray]:
        hip, J_hip = self._point_W(self.kin.thigh[side], np.zeros(3))
        toe, J_toe = self._point_W(self.kin.toe[side], np.zeros(3))
        return toe - hip, J_toe - J_hip

    def _sole_vector_W(self, side: str) -> tuple[np.ndarray, np.ndarray]:
        points = self.kin.contact_points_toe
        front, J_front = self._point_W(self.kin.toe[side], points[:, 0])
        rear, J_rear = self._point_W(self.kin.toe[side], points[:, 1])
        return front - rear, J_front - J_rear

    def _foot_fixed_jacobian(self, J: np.ndarray, J_rod: np.ndarray, stance: str) -> np.ndarray:
        """``J_motor``: J_v restricted to motions that keep the stance foot still."""
        plant, context = self.plant, self.context
        J_foot = plant.CalcJacobianSpatialVelocity(
            context, JacobianWrtVariable.kV, self.kin.toe[stance], np.zeros(3),
            self.kin.world, self.kin.world,
        )  # fmt: skip
        held = [*self.spring_velocity_indices, self.coords.v_index(f"toe_{stance}")]
        selector = np.zeros((len(held), self.nv))
        selector[np.arange(len(held)), held] = 1.0
        A = np.vstack([J_foot, J_rod, selector])
        columns = [self._motor_v[i] for i in self.motor_columns(stance)]
        dependent = [i for i in range(self.nv) if i not in columns]
        # A v = 0 with v = [v_dependent; v_motor]: v_dependent = -A_d^-1 A_m v_motor.
        N = np.zeros((self.nv, len(columns)))
        N[columns, np.arange(len(columns))] = 1.0
        N[dependent] = -np.linalg.solve(A[:, dependent], A[:, columns])
        return J @ N


def _leg_angle(name: str, r: np.ndarray, J_r: np.ndarray) -> tuple[float, np.ndarray]:
    """Leg length (m), pitch or roll (rad) of the heading-frame leg vector, and its gradient."""
    if name == "length":
        length = float(np.linalg.norm(r))
        return length, r @ J_r / length
    i = 0 if name == "pitch" else 1  # pitch atan2(r_x, -r_z), roll atan2(r_y, -r_z)
    a, b = r[i], -r[2]
    return float(np.arctan2(a, b)), (b * J_r[i] + a * J_r[2]) / (a * a + b * b)


def _foot_pitch(d: np.ndarray, J_d: np.ndarray) -> tuple[float, np.ndarray]:
    """Sole pitch ``-atan2(d_z, |d_xy|)`` (rad, toe down positive) and its gradient."""
    horizontal = float(np.hypot(d[0], d[1]))
    J_horizontal = (d[0] * J_d[0] + d[1] * J_d[1]) / horizontal
    denominator = d[2] * d[2] + horizontal * horizontal
    return (
        float(-np.arctan2(d[2], horizontal)),
        -(horizontal * J_d[2] - d[2] * J_horizontal) / denominator,
    )
