"""Cassie kinematic quantities on a Drake plant of either scalar type (float or AutoDiffXd).

Frames: ``W`` world (z up); the *heading* frame ``H`` is ``W`` turned by the pelvis yaw, so
x points where the pelvis faces. Angles follow the paper: torso roll, pitch and yaw are the
pelvis's z-y-x Euler angles (``R_WP = Rz(yaw) Ry(pitch) Rx(roll)``).

Leg quantities use the leg vector ``r_H`` from the hip-pitch joint (origin of
``thigh_<side>``) to the toe joint (origin of ``toe_<side>``), expressed in ``H``:

* leg length ``|r|`` (m);
* leg pitch ``atan2(r_x, -r_z)`` (rad), positive with the foot ahead of the hip;
* leg roll ``atan2(r_y, -r_z)`` (rad), positive with the foot to the left of the hip;
* foot pitch (rad): pitch of the sole line (rear to front toe point), positive toe down,
  zero when the foot is flat.

All are absolute (they include the pelvis orientation), as the paper's leg roll
``q_roll + q_hip_roll`` and leg pitch ``-q_pitch + q_hip_pitch - ...`` are.
"""

from __future__ import annotations

import numpy as np
from pydrake.math import RollPitchYaw_
from pydrake.multibody.tree import JacobianWrtVariable
from scipy.optimize import brentq

from cassie_model.coordinates import heading_rotation
from cassie_model.parameters import (
    ACHILLES_HEEL_ANCHOR_M,
    ACHILLES_ROD_LENGTH_M,
    ACHILLES_THIGH_ANCHOR_M,
    SIDES,
    TOE_CONTACT_POINTS_M,
)


def closed_form_leg_length_m(knee_rad):
    """The paper's closed-form leg length (m) for a knee angle (rad), springs at rest.

    ``L = sqrt(0.5292 cos(q_knee + 0.035) + 0.5301)``, a two-link law with link lengths
    0.5292 m and 0.5 m. Works on floats, arrays and AutoDiffXd.

    >>> round(float(closed_form_leg_length_m(-1.2)), 4)
    0.8597
    """
    return np.sqrt(0.5292 * np.cos(knee_rad + 0.035) + 0.5301)


class CassieKinematics:
    """Cassie's frames and kinematic functions on one plant and its context.

    Every method reads the configuration stored in ``context`` (set it with
    ``plant.SetPositions(context, q)``) and returns values of the plant's scalar type.

    Args:
        plant: a finalized Cassie plant, ``MultibodyPlant`` or ``MultibodyPlant_[AutoDiffXd]``.
    """

    def __init__(self, plant) -> None:
        self.plant = plant
        self.world = plant.world_frame()
        self.pelvis = plant.GetBodyByName("pelvis").body_frame()
        self.thigh = {s: plant.GetFrameByName(f"thigh_{s}") for s in SIDES}
        self.heel_spring = {s: plant.GetFrameByName(f"heel_spring_{s}") for s in SIDES}
        self.toe = {s: plant.GetFrameByName(f"toe_{s}") for s in SIDES}
        self.contact_points_toe = np.column_stack(list(TOE_CONTACT_POINTS_M.values()))

    # --- base -------------------------------------------------------------------------------
    def pelvis_rpy(self, context) -> np.ndarray:
        """Pelvis roll, pitch, yaw (rad), z-y-x Euler angles of ``R_WP``."""
        R = self.plant.CalcRelativeRotationMatrix(context, self.world, self.pelvis)
        return RollPitchYaw_[type(R.matrix()[0, 0])](R).vector()

    def _to_heading(self, context, vectors_W: np.ndarray) -> np.ndarray:
        x, y, z = vectors_W
        x_H, y_H = heading_rotation(self.pelvis_rpy(context)[2]) @ np.array([x, y])
        return np.array([x_H, y_H, z])

    # --- closure ----------------------------------------------------------------------------
    def rod_closure_residual_m(self, context) -> np.ndarray:
        """Achilles rod length error (m) of the left and right four-bars; 0 when closed."""
        residual = []
        for side in SIDES:
            a = self.plant.CalcPointsPositions(
                context, self.thigh[side], ACHILLES_THIGH_ANCHOR_M[side], self.world
            )
            b = self.plant.CalcPointsPositions(
                context, self.heel_spring[side], ACHILLES_HEEL_ANCHOR_M[side], self.world
            )
            d = (a - b).ravel()
            residual.append(np.sqrt(d.dot(d)) - ACHILLES_ROD_LENGTH_M)
        return np.array(residual)

    # --- feet -------------------------------------------------------------------------------
    def contact_points_W(self, context, side: str) -> np.ndarray:
        """World positions (m) of the front and rear toe points of one foot, as columns."""
        return self.plant.CalcPointsPositions(
            context, self.toe[side], self.contact_points_toe, self.world
        )

    def foot_pitch_rad(self, context, side: str) -> object:
        """Absolute pitch (rad) of the sole line of one foot, positive toe down."""
        front, rear = self.contact_points_W(context, side).T
        d = self._to_heading(context, front - rear)
        return -np.arctan2(d[2], np.sqrt(d[0] * d[0] + d[1] * d[1]))

    # --- legs -------------------------------------------------------------------------------
    def leg_vector_H(self, context, side: str) -> np.ndarray:
        """Hip-pitch joint to toe joint (m), in the heading frame."""
        hip = self.plant.CalcPointsPositions(context, self.thigh[side], np.zeros(3), self.world)
        toe = self.plant.CalcPointsPositions(context, self.toe[side], np.zeros(3), self.world)
        return self._to_heading(context, (toe - hip).ravel())

    def leg_quantities(self, context, side: str) -> dict[str, object]:
        """Length (m), pitch, roll and foot pitch (rad) of one leg, from one leg vector."""
        r = self.leg_vector_H(context, side)
        return {
            "length": np.sqrt(r.dot(r)),
            "pitch": np.arctan2(r[0], -r[2]),
            "roll": np.arctan2(r[1], -r[2]),
            "foot_pitch": self.foot_pitch_rad(context, side),
        }

    # --- Jacobians ------------------------------------------------------------------------------
    def _point_jacobian_v(self, context, frame, points: np.ndarray) -> np.ndarray:
        return self.plant.CalcJacobianTranslationalVelocity(
            context, JacobianWrtVariable.kV, frame, points, self.world, self.world
        )

    def rod_closure_jacobian_v(self, context) -> np.ndarray:
        """d(rod residual)/dt = J v: the 2 x nv Jacobian of the rod closure (float plant)."""
        rows = []
        for side in SIDES:
            anchors = (
                (self.thigh[side], ACHILLES_THIGH_ANCHOR_M[side]),
                (self.heel_spring[side], ACHILLES_HEEL_ANCHOR_M[side]),
            )
            (a, Ja), (b, Jb) = (
                (
                    self.plant.CalcPointsPositions(context, f, p, self.world).ravel(),
                    self._point_jacobian_v(context, f, p),
                )
                for f, p in anchors
            )
            u = (a - b) / np.linalg.norm(a - b)
            rows.append(u @ (Ja - Jb))
        return np.array(rows)

    def contact_jacobian_v(self, context, side: str) -> np.ndarray:
        """World velocity Jacobian (6 x nv) of the front then rear toe point of one foot.

        Works on float and AutoDiffXd plants."""
        return self._point_jacobian_v(context, self.toe[side], self.contact_points_toe)

    def close_rod(self, context, side: str) -> float:
        """Set the tarsus angle (rad) that closes one rod at the context's other joints.

        Float plants only. The rod length is monotonic in the tarsus angle over the tarsus
        range, so a bracketing root finder gives the unique closure.
        """
        joint = self.plant.GetJointByName(f"ankle_joint_{side}")
        index = SIDES.index(side)

        def residual(angle: float) -> float:
            joint.set_angle(context, angle)
            return float(self.rod_closure_residual_m(context)[index])

        lo, hi = joint.position_lower_limits()[0], joint.position_upper_limits()[0]
        angle = brentq(residual, lo, hi, xtol=1e-14)
        joint.set_angle(context, angle)
        return angle

    def center_of_mass_W(self, context) -> np.ndarray:
        """Whole-robot centre of mass in the world (m)."""
        return self.plant.CalcCenterOfMassPositionInWorld(context)
