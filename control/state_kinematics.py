"""Everything the walking controller reads from the leg kinematics at one state, in one pass.

:class:`StateKinematics` sets a float Cassie plant's context once per control tick and reads,
in batched Drake calls, the points and Jacobians that the outputs
(:mod:`control.output_kinematics`), the foot-load estimate (:mod:`control.estimation`) and the
centre-of-mass state (:mod:`control.touchdown_prediction`) are computed from. Every quantity
is in the world frame ``W``; Jacobians are with respect to the generalized velocities ``v``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import JacobianWrtVariable
from scipy.linalg import lapack

from cassie_model.kinematics import CassieKinematics
from cassie_model.parameters import ACHILLES_HEEL_ANCHOR_M, ACHILLES_THIGH_ANCHOR_M, SIDES


def solve(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """``A^-1 B`` for a small square ``A`` (LAPACK ``dgesv`` without NumPy's per-call checks).

    Raises:
        numpy.linalg.LinAlgError: ``A`` is singular.

    >>> solve(np.array([[2.0, 0.0], [0.0, 4.0]]), np.array([2.0, 2.0])).tolist()
    [1.0, 0.5]
    """
    _, _, x, info = lapack.dgesv(A, B)
    if info != 0:
        raise np.linalg.LinAlgError(f"singular matrix (LAPACK dgesv info {info})")
    return x


@dataclass
class LegState:
    """One leg's points and Jacobians (world frame, ``nv`` columns).

    Attributes:
        hip_W: hip-pitch joint (origin of ``thigh_<side>``) (m).
        J_hip: its translational Jacobian (3 x nv).
        toe_W: toe joint (origin of ``toe_<side>``) (m).
        J_toe: its translational Jacobian (3 x nv).
        J_toe_angular: the toe link's angular-velocity Jacobian (3 x nv).
        R_WT: the toe link's orientation (3 x 3).
        contact_W: front and rear toe contact points as columns (3 x 2, m).
        J_contact: their translational Jacobians, front rows then rear rows (6 x nv).
        J_rod: Jacobian of the achilles rod length (1 x nv flattened to nv): the rate at which
            the rod's two anchors separate, per unit ``v``.
    """

    hip_W: np.ndarray
    J_hip: np.ndarray
    toe_W: np.ndarray
    J_toe: np.ndarray
    J_toe_angular: np.ndarray
    R_WT: np.ndarray
    contact_W: np.ndarray
    J_contact: np.ndarray
    J_rod: np.ndarray


_KV = JacobianWrtVariable.kV


@dataclass
class KinematicsSnapshot:
    """The kinematic quantities at one state ``(q, v)`` (world frame).

    Attributes:
        q: generalized positions.
        v: generalized velocities.
        R_WP: pelvis orientation (3 x 3).
        legs: :class:`LegState` by side.
        J_rod: the two rods' length Jacobians, left then right (2 x nv).
        gravity: gravity generalized forces ``tau_g(q)`` (nv, N or N m).
        com_W: whole-robot centre of mass (m).
        com_velocity_W: its velocity (m/s).
    """

    q: np.ndarray
    v: np.ndarray
    R_WP: np.ndarray
    legs: dict[str, LegState]
    J_rod: np.ndarray
    gravity: np.ndarray
    com_W: np.ndarray
    com_velocity_W: np.ndarray


class StateKinematics:
    """Reads a :class:`KinematicsSnapshot` from a float Cassie plant (either variant).

    Args:
        plant: a finalized float Cassie plant (it may hold a ground too).
    """

    def __init__(self, plant: MultibodyPlant) -> None:
        self.plant = plant
        self.kin = CassieKinematics(plant)
        self.context = plant.CreateDefaultContext()
        self._thigh_points = {
            s: np.column_stack([np.zeros(3), ACHILLES_THIGH_ANCHOR_M[s]]) for s in SIDES
        }
        self._heel_points = {s: np.asarray(ACHILLES_HEEL_ANCHOR_M[s]).reshape(3, 1) for s in SIDES}
        self._toe_points = np.column_stack([np.zeros(3), self.kin.contact_points_toe])

    def read(self, q: np.ndarray, v: np.ndarray) -> KinematicsSnapshot:
        """The snapshot at ``(q, v)``."""
        plant, context, kin = self.plant, self.context, self.kin
        plant.SetPositions(context, q)
        plant.SetVelocities(context, v)
        world, kv = kin.world, _KV
        points, jacobian = plant.CalcPointsPositions, plant.CalcJacobianTranslationalVelocity
        legs = {}
        for side in SIDES:
            thigh, heel, toe = kin.thigh[side], kin.heel_spring[side], kin.toe[side]
            thigh_points, heel_point = self._thigh_points[side], self._heel_points[side]
            p_thigh = points(context, thigh, thigh_points, world)
            J_thigh = jacobian(context, kv, thigh, thigh_points, world, world)
            p_heel = points(context, heel, heel_point, world)
            J_heel = jacobian(context, kv, heel, heel_point, world, world)
            p_toe = points(context, toe, self._toe_points, world)
            J_toe = jacobian(context, kv, toe, self._toe_points, world, world)
            rod = p_thigh[:, 1] - p_heel[:, 0]
            direction = rod / math.sqrt(rod @ rod)
            legs[side] = LegState(
                hip_W=p_thigh[:, 0],
                J_hip=J_thigh[:3],
                toe_W=p_toe[:, 0],
                J_toe=J_toe[:3],
                J_toe_angular=plant.CalcJacobianAngularVelocity(context, kv, toe, world, world),
                R_WT=toe.CalcRotationMatrixInWorld(context).matrix(),
                contact_W=p_toe[:, 1:],
                J_contact=J_toe[3:],
                J_rod=direction @ (J_thigh[3:] - J_heel),
            )
        return KinematicsSnapshot(
            q=q,
            v=v,
            R_WP=kin.pelvis.CalcRotationMatrixInWorld(context).matrix(),
            legs=legs,
            J_rod=np.array([legs[s].J_rod for s in SIDES]),
            gravity=plant.CalcGravityGeneralizedForces(context),
            com_W=plant.CalcCenterOfMassPositionInWorld(context),
            com_velocity_W=plant.CalcCenterOfMassTranslationalVelocityInWorld(context),
        )
