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

from cassie_model.autodiff import GradientMatrix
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
CONSTRAINT_MIRROR_PERM = np.array([0, 1, 2, 3, 4, 6, 5])
CONSTRAINT_MIRROR_SIGN = np.array([1.0, -1.0, 1.0, -1.0, 1.0, 1.0, 1.0])
"""The constraint forces of the mirrored motion (the other foot in contact) are
``lam[CONSTRAINT_MIRROR_PERM] * CONSTRAINT_MIRROR_SIGN``: the world y components change sign,
the two rods swap (a rod's force is along it, unchanged by the mirror)."""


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

    def evaluate(self, context, *, with_bias: bool = True):
        """``phi`` (m: toe-point world coordinates, rod length errors), ``J`` and ``Jdot v``.

        The rod rows of ``phi`` are zero when the rods are closed. ``Jdot v`` is
        :meth:`constraint_acceleration` at zero ``vdot``; with ``with_bias=False`` it is not
        computed and is None.

        Reads positions and velocities from ``context``.
        """
        kin, plant, world = self.kin, self.plant, self.kin.world
        toe, points = kin.toe[self.side], kin.contact_points_toe
        p = plant.CalcPointsPositions(context, toe, points, world)
        J = plant.CalcJacobianTranslationalVelocity(context, self._kv, toe, points, world, world)
        phi, jac = [p.T.reshape(-1)[POINT_ROWS]], [J[POINT_ROWS]]
        for side in SIDES:
            # The rod's length is frame invariant: take the heel anchor relative to the thigh,
            # whose anchor is fixed there (one kinematic query per rod instead of two).
            thigh, heel = kin.thigh[side], kin.heel_spring[side]
            anchor = ACHILLES_HEEL_ANCHOR_M[side]
            pb = plant.CalcPointsPositions(context, heel, anchor, thigh)
            Jb = plant.CalcJacobianTranslationalVelocity(context, self._kv, heel, anchor, thigh,
                                                         thigh)  # fmt: skip
            d = ACHILLES_THIGH_ANCHOR_M[side].ravel() - pb.ravel()
            length = np.sqrt(d.dot(d))
            phi.append(np.array([length - ACHILLES_ROD_LENGTH_M]))
            # d = anchor - pb, so d's Jacobian is -Jb
            jac.append(-GradientMatrix(Jb).tdot(d / length).reshape(1, -1))
        jdot_v = None
        if with_bias:
            jdot_v = self.constraint_acceleration(context, 0 * plant.GetVelocities(context))
        return np.concatenate(phi), np.vstack(jac), jdot_v

    def _point_motion_W(self, context, frame, points, accelerations):
        """World positions, velocities and accelerations of ``points`` (columns, in
        ``frame``), given every body's spatial acceleration in the world."""
        body = frame.body()
        p_WQ = self.plant.CalcPointsPositions(context, frame, points, self.kin.world)
        p_WBo = self.plant.EvalBodyPoseInWorld(context, body).translation()
        V_WB = self.plant.EvalBodySpatialVelocityInWorld(context, body)
        A_WB = accelerations[int(body.index())]
        offsets = [p_WQ[:, i] - p_WBo for i in range(p_WQ.shape[1])]
        return (
            p_WQ,
            [V_WB.Shift(p).translational() for p in offsets],
            [A_WB.Shift(p, V_WB.rotational()).translational() for p in offsets],
        )

    def constraint_acceleration(self, context, vdot) -> np.ndarray:
        """``J vdot + Jdot v`` (the seven constraints' second time derivative) at the
        context's state for generalized accelerations ``vdot``.

        One pass over the bodies' spatial accelerations, cheaper in AutoDiffXd than three
        bias-acceleration queries.
        """
        kin, plant = self.kin, self.plant
        accelerations = plant.CalcSpatialAccelerationsFromVdot(context, vdot)
        _, _, toe = self._point_motion_W(context, kin.toe[self.side], kin.contact_points_toe,
                                         accelerations)  # fmt: skip
        out = [np.concatenate(toe)[POINT_ROWS]]
        for side in SIDES:
            (a, (va,), (aa,)), (b, (vb,), (ab,)) = (
                self._point_motion_W(context, frame, anchor, accelerations)
                for frame, anchor in ((kin.thigh[side], ACHILLES_THIGH_ANCHOR_M[side]),
                                      (kin.heel_spring[side], ACHILLES_HEEL_ANCHOR_M[side]))
            )  # fmt: skip
            d = (a - b).ravel()
            length = np.sqrt(d.dot(d))
            unit, d_dot = d / length, va - vb
            rate = unit.dot(d_dot)
            out.append(np.array([unit.dot(aa - ab) + (d_dot.dot(d_dot) - rate * rate) / length]))
        return np.concatenate(out)
