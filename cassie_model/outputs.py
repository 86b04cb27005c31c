"""The paper's virtual-constraint outputs h0(q) for right or left stance, and their Jacobians.

Order (9 outputs, one per actuated motor but the passive stance toe):

===  ======================  =====
 #   output                  units
===  ======================  =====
 0   torso roll              rad
 1   stance hip yaw          rad
 2   torso pitch             rad
 3   stance leg length       m
 4   swing leg roll          rad
 5   swing hip yaw           rad
 6   swing leg pitch         rad
 7   swing leg length        m
 8   swing foot pitch        rad
===  ======================  =====

Leg roll, leg pitch and foot pitch are the absolute angles of :mod:`cassie_model.kinematics`.
"""

from __future__ import annotations

import numpy as np
from pydrake.autodiffutils import ExtractGradient, InitializeAutoDiff

from cassie_model.coordinates import CassieCoordinates
from cassie_model.kinematics import CassieKinematics
from cassie_model.parameters import SIDES

OUTPUT_NAMES = (
    "torso_roll",
    "stance_hip_yaw",
    "torso_pitch",
    "stance_leg_length",
    "swing_leg_roll",
    "swing_hip_yaw",
    "swing_leg_pitch",
    "swing_leg_length",
    "swing_foot_pitch",
)
OUTPUT_MIRROR_SIGN = np.array([-1.0, -1.0, 1.0, 1.0, -1.0, -1.0, 1.0, 1.0, 1.0])
"""Sign of each output under the left/right mirror: h0 of the mirrored motion for the other
stance is ``h0 * OUTPUT_MIRROR_SIGN`` (the roll and yaw outputs flip; the outputs are named by
stance and swing leg, so none swap)."""


def swing_side(stance: str) -> str:
    """The other leg: ``swing_side("right") == "left"``."""
    if stance not in SIDES:
        raise ValueError(f"stance must be 'left' or 'right', not {stance!r}")
    return SIDES[1 - SIDES.index(stance)]


def virtual_outputs(kin: CassieKinematics, coords: CassieCoordinates, context, q, stance: str):
    """h0(q) for one stance leg, as a length-9 array of the plant's scalar type.

    Args:
        kin: kinematics on the plant whose context is given.
        coords: coordinate names of that plant.
        context: a context of that plant; its positions are set to ``q``.
        q: generalized positions.
        stance: ``"right"`` or ``"left"``.
    """
    swing = swing_side(stance)
    kin.plant.SetPositions(context, q)
    roll, pitch, _ = kin.pelvis_rpy(context)
    stance_leg = kin.leg_quantities(context, stance)
    swing_leg = kin.leg_quantities(context, swing)
    return np.array(
        [
            roll,
            q[coords.q_index(f"hip_yaw_{stance}")],
            pitch,
            stance_leg["length"],
            swing_leg["roll"],
            q[coords.q_index(f"hip_yaw_{swing}")],
            swing_leg["pitch"],
            swing_leg["length"],
            swing_leg["foot_pitch"],
        ]
    )


class VirtualOutputs:
    """h0 and its Jacobians on a float plant, computed through an AutoDiffXd copy.

    Args:
        plant: a finalized float Cassie plant.
    """

    def __init__(self, plant) -> None:
        self.plant = plant
        self.coords = CassieCoordinates(plant)
        self._kin = CassieKinematics(plant)
        self._context = plant.CreateDefaultContext()
        self._plant_ad = plant.ToAutoDiffXd()
        self._kin_ad = CassieKinematics(self._plant_ad)
        self._context_ad = self._plant_ad.CreateDefaultContext()

    def value(self, q: np.ndarray, stance: str) -> np.ndarray:
        """h0(q) (rad and m, see the table in the module docstring)."""
        return virtual_outputs(self._kin, self.coords, self._context, q, stance)

    def jacobian_q(self, q: np.ndarray, stance: str) -> tuple[np.ndarray, np.ndarray]:
        """h0(q) and dh0/dq (9 x nq), quaternion components treated as free coordinates."""
        q_ad = InitializeAutoDiff(np.asarray(q, dtype=float)).ravel()
        h = virtual_outputs(self._kin_ad, self.coords, self._context_ad, q_ad, stance)
        return np.array([x.value() for x in h]), ExtractGradient(h)

    def jacobian_v(self, q: np.ndarray, stance: str) -> tuple[np.ndarray, np.ndarray]:
        """h0(q) and the output Jacobian with respect to v: dh0/dt = J_v v (9 x nv)."""
        h, J_q = self.jacobian_q(q, stance)
        self.plant.SetPositions(self._context, q)
        identity = np.eye(self.plant.num_velocities())
        N = np.column_stack([self.plant.MapVelocityToQDot(self._context, e) for e in identity])
        return h, J_q @ N
