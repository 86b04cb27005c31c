"""Holonomic constraints of one contact mode: a foot's toe points plus both achilles rods.

A rigid foot touching the ground at its front and rear toe points gives six point-velocity
components of rank five: rolling about the sole line moves neither point, and motion along the
line moves both alike. Five are kept: front x, y, z and rear y, z. The rear point's x (world)
is dropped, the direction along the sole line for a foot that points along x, as a walking
foot does (a foot turned 90 degrees would need rear y dropped instead). With the two rod
closures that makes seven constraints ``phi(q)``; their Jacobian ``J`` (7 x nv, world
frame) and bias ``Jdot v`` give ``J v = 0`` and ``J vdot + Jdot v = 0`` while the mode holds.

Works on float and AutoDiffXd plants.
"""

from __future__ import annotations

import numpy as np
from pydrake.multibody.tree import JacobianWrtVariable

from cassie_model.kinematics import CassieKinematics
from cassie_model.parameters import (
    ACHILLES_HEEL_ANCHOR_M,
    ACHILLES_ROD_LENGTH_M,
    ACHILLES_THIGH_ANCHOR_M,
    SIDES,
)

CONSTRAINT_NAMES = ("front_x", "front_y", "front_z", "rear_y", "rear_z", "rod_left", "rod_right")
POINT_ROWS = np.array([0, 1, 2, 4, 5])  # of the stacked (front xyz, rear xyz) rows
NUM_CONSTRAINTS = len(CONSTRAINT_NAMES)
NORMAL_ROWS = (2, 4)  # front z, rear z within the seven
FOOT_ROWS = 5  # the first five are the foot's, the last two the rods'


class ContactMode:
    """Toe points of ``side`` on the ground and both rods closed.

    Args:
        plant: a finalized fixed- or compliant-variant plant (float or AutoDiffXd).
        side: the foot in contact, ``"left"`` or ``"right"``.
    """

    def __init__(self, plant, side: str) -> None:
        if side not in SIDES:
            raise ValueError(f"side must be 'left' or 'right', not {side!r}")
        self.plant = plant
        self.side = side
        self.kin = CassieKinematics(plant)
        self._kv = JacobianWrtVariable.kV

    def _points(self, context, frame, points):
        world = self.kin.world
        p = self.plant.CalcPointsPositions(context, frame, points, world)
        J = self.plant.CalcJacobianTranslationalVelocity(
            context, self._kv, frame, points, world, world
        )
        bias = self.plant.CalcBiasTranslationalAcceleration(
            context, self._kv, frame, points, world, world
        )
        return p, J, bias

    def evaluate(self, context) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``phi`` (m: toe-point world coordinates, rod length errors), ``J`` and ``Jdot v``.

        The rod rows of ``phi`` are zero when the rods are closed.

        Reads positions and velocities from ``context``.
        """
        kin = self.kin
        p, J, bias = self._points(context, kin.toe[self.side], kin.contact_points_toe)
        phi = [p.T.reshape(-1)[POINT_ROWS]]
        jac = [J[POINT_ROWS]]
        jdotv = [bias.T.reshape(-1)[POINT_ROWS]]
        v = self.plant.GetVelocities(context)
        for side in SIDES:
            pa, Ja, ba = self._points(context, kin.thigh[side], ACHILLES_THIGH_ANCHOR_M[side])
            pb, Jb, bb = self._points(context, kin.heel_spring[side], ACHILLES_HEEL_ANCHOR_M[side])
            d = (pa - pb).ravel()
            length = np.sqrt(d.dot(d))
            unit = d / length
            J_d = Ja - Jb
            d_dot = J_d @ v
            rate = unit.dot(d_dot)
            phi.append(np.array([length - ACHILLES_ROD_LENGTH_M]))
            jac.append((unit @ J_d).reshape(1, -1))
            bias_d = (ba - bb).ravel()
            jdotv.append(np.array([unit.dot(bias_d) + (d_dot.dot(d_dot) - rate * rate) / length]))
        return np.concatenate(phi), np.vstack(jac), np.concatenate(jdotv)
