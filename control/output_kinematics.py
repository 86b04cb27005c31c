"""Virtual outputs h0(q), their rates and the foot-fixed output Jacobian, fast, on a float plant.

The same nine outputs as :func:`cassie_model.outputs.virtual_outputs` (torso roll, stance hip
yaw, torso pitch, stance leg length, swing leg roll, swing hip yaw, swing leg pitch, swing leg
length, swing foot pitch; rad and m), read from a
:class:`~control.state_kinematics.KinematicsSnapshot` (the compiled kinematics of
:mod:`control.kinematics_function` evaluates them with the points and Jacobians) instead of
AutoDiffXd, so that a controller can evaluate them at every control tick.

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
from pydrake.multibody.plant import MultibodyPlant

from cassie_model.coordinates import CassieCoordinates
from cassie_model.parameters import SIDES
from control.kinematics_function import foot_fixed_columns
from control.state_kinematics import KinematicsSnapshot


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
        self._columns = {stance: foot_fixed_columns(self.coords, stance)[0] for stance in SIDES}

    def motor_columns(self, stance: str) -> list[int]:
        """Actuator indices of ``J_motor``'s columns: every motor but the stance toe."""
        return list(self._columns[stance])

    def evaluate(
        self, snapshot: KinematicsSnapshot, stance: str, *, motor_jacobian: bool = True
    ) -> OutputState:
        """Outputs, rates and Jacobians for ``stance`` at the snapshot's state."""
        h, J, hdot, hdot_rigid, J_motor = snapshot.outputs[stance]
        return OutputState(h=h, hdot=hdot, hdot_rigid=hdot_rigid, J_v=J,
                           J_motor=J_motor if motor_jacobian else None)  # fmt: skip
