"""Cassie's kinematics and inverse dynamics as CasADi expressions, for exact derivatives.

The tree is read from a finalized Drake ``MultibodyPlant`` of :mod:`cassie_model.builder`
(joint frames, axes, spatial inertias, joint damping, reflected rotor inertia, gravity), so
the symbolic model is the Drake model written out, and Drake stays the reference it is tested
against (``tests/test_symbolic_model.py``). Coordinates are Drake's: ``q`` = (pelvis
quaternion w x y z, pelvis origin in W, joint angles), ``v`` = (pelvis angular velocity in W,
pelvis origin velocity in W, joint rates), ``a = vdot``.

Rotations of the floating base use the quaternion as Drake does, homogeneous in its norm
(``R(q) = R(q / |q|)``), so values away from unit norm match Drake's too.

Inverse dynamics is the recursive Newton-Euler algorithm in body coordinates (Featherstone's
spatial vectors, gravity as a fictitious base acceleration); point and rod-length rates come
from CasADi's directional derivatives of the positions along ``qdot = N(q) v``.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
from pydrake.multibody.plant import MultibodyPlant

from cassie_model.contact import POINT_ROWS
from cassie_model.parameters import (
    ACHILLES_HEEL_ANCHOR_M,
    ACHILLES_ROD_LENGTH_M,
    ACHILLES_THIGH_ANCHOR_M,
    SIDES,
    TOE_CONTACT_POINTS_M,
)


def quaternion_rotation(quat) -> ca.SX:
    """Rotation matrix of a quaternion (w, x, y, z) of any nonzero norm (Drake's homogeneous
    form, ``2 / |q|^2`` in place of 2)."""
    w, x, y, z = (quat[i] for i in range(4))
    s = 2 / (w * w + x * x + y * y + z * z)
    return ca.vertcat(
        ca.horzcat(1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y)),
        ca.horzcat(s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x)),
        ca.horzcat(s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y)),
    )


def axis_rotation(axis: np.ndarray, angle) -> ca.SX:
    """Rotation by ``angle`` (rad) about the unit vector ``axis`` (Rodrigues)."""
    K = ca.skew(ca.DM(axis))
    return ca.DM.eye(3) + ca.sin(angle) * K + (1 - ca.cos(angle)) * (K @ K)


def position_rate(q, v):
    """``qdot = N(q) v`` for Drake's quaternion floating base: ``0.5 [0, w] (x) quat``."""
    w, x, y, z = (q[i] for i in range(4))
    ox, oy, oz = v[0], v[1], v[2]
    quat_rate = 0.5 * ca.vertcat(
        -x * ox - y * oy - z * oz, w * ox + z * oy - y * oz,
        -z * ox + w * oy + x * oz, y * ox - x * oy + w * oz,
    )  # fmt: skip
    return ca.vertcat(quat_rate, v[3:])


@dataclass(frozen=True)
class _Joint:
    """One mobilizer of the tree: child body index, parent body index (-1: the base's
    world), its fixed poses and, for a revolute joint, axis and coordinate indices."""

    body: int
    parent: int
    R_PF: np.ndarray
    p_PF: np.ndarray
    R_BM: np.ndarray
    p_BM: np.ndarray
    axis_F: np.ndarray | None
    q_index: int
    v_index: int
    damping: float
    reflected_inertia: float


class SymbolicCassie:
    """CasADi model of one Cassie plant.

    Its kinematics hold for either variant (the compliant variant's spring deflections are
    revolute joints of the tree); its dynamics are those of the ``fixed`` variant, for which
    the tests check them (spring torques are not modelled).

    Args:
        plant: a finalized float plant holding Cassie (a ground may be registered).
    """

    def __init__(self, plant: MultibodyPlant) -> None:
        self.nq, self.nv = plant.num_positions(), plant.num_velocities()
        self.nu = plant.num_actuators()
        self.B = plant.MakeActuationMatrix()
        self.gravity_W = np.asarray(plant.gravity_field().gravity_vector(), dtype=float)
        reflected = {}
        for index in plant.GetJointActuatorIndices():
            actuator = plant.get_joint_actuator(index)
            reflected[actuator.joint().name()] = actuator.default_reflected_inertia()
        self._names: list[str] = []
        self._index: dict[str, int] = {}
        self.inertia: list[tuple[float, np.ndarray, np.ndarray]] = []
        self.joints: list[_Joint] = []
        self.base = None
        self._add_subtree(plant, plant.world_body(), -1, reflected)

    def _add_subtree(self, plant, parent_body, parent: int, reflected) -> None:
        for joint_index in plant.GetJointIndices():
            joint = plant.get_joint(joint_index)
            if joint.parent_body().index() != parent_body.index():
                continue
            child = joint.child_body()
            i = len(self._names)
            self._names.append(child.name())
            self._index[child.name()] = i
            M = child.default_spatial_inertia()
            self.inertia.append((M.get_mass(), np.asarray(M.get_com()),
                                 M.CalcRotationalInertia().CopyToFullMatrix3()))  # fmt: skip
            X_PF = joint.frame_on_parent().GetFixedPoseInBodyFrame()
            X_BM = joint.frame_on_child().GetFixedPoseInBodyFrame()
            kind = joint.type_name()
            if kind == "quaternion_floating":
                self.base = i
                axis = None
            elif kind == "revolute":
                axis = np.asarray(joint.revolute_axis(), dtype=float)
            elif kind == "weld":
                X_PF = X_PF.multiply(joint.X_FM())
                axis = None
            else:
                raise ValueError(f"joint {joint.name()!r} of type {kind!r} is not modelled")
            damping = float(joint.default_damping_vector()[0]) if axis is not None else 0.0
            self.joints.append(_Joint(
                body=i, parent=parent, R_PF=X_PF.rotation().matrix(), p_PF=X_PF.translation(),
                R_BM=X_BM.rotation().matrix(), p_BM=X_BM.translation(), axis_F=axis,
                q_index=joint.position_start(), v_index=joint.velocity_start(),
                damping=damping, reflected_inertia=reflected.get(joint.name(), 0.0),
            ))  # fmt: skip
            self._add_subtree(plant, child, i, reflected)

    def body_index(self, name: str) -> int:
        return self._index[name]

    # --- kinematics -------------------------------------------------------------------------
    def _parent_poses(self, q):
        """Per joint: ``(R_PB, p_PB)`` of the child in its parent's frame (the base's in W)."""
        poses = []
        for j in self.joints:
            if j.body == self.base:
                poses.append((quaternion_rotation(q[0:4]), q[4:7]))
                continue
            R_FM = (axis_rotation(j.axis_F, q[j.q_index]) if j.axis_F is not None
                    else ca.DM.eye(3))  # fmt: skip
            R_MB = j.R_BM.T
            R_PB = ca.DM(j.R_PF) @ R_FM @ ca.DM(R_MB)
            p_PB = ca.DM(j.p_PF) - R_PB @ ca.DM(j.p_BM)
            poses.append((R_PB, p_PB))
        return poses

    def body_poses_W(self, q) -> list[tuple[ca.SX, ca.SX]]:
        """``(R_WB, p_WB)`` of every body, in the model's body order."""
        poses: list = [None] * len(self.joints)
        for j, (R_PB, p_PB) in zip(self.joints, self._parent_poses(q), strict=True):
            if j.parent < 0:
                poses[j.body] = (R_PB, p_PB)
            else:
                R_WP, p_WP = poses[j.parent]
                poses[j.body] = (R_WP @ R_PB, p_WP + R_WP @ p_PB)
        return poses

    def points_W(self, q, body: str, points_B: np.ndarray, poses=None) -> ca.SX:
        """World positions (3 x n, m) of points given as columns in ``body``'s frame."""
        poses = poses or self.body_poses_W(q)
        R, p = poses[self.body_index(body)]
        return R @ ca.DM(np.asarray(points_B).reshape(3, -1)) + ca.repmat(p, 1, points_B.size // 3)

    def center_of_mass_W(self, q) -> ca.SX:
        """Whole-robot centre of mass in W (m)."""
        total, moment = 0.0, 0
        for (mass, com, _), (R, p) in zip(self.inertia, self.body_poses_W(q), strict=True):
            total += mass
            moment = moment + mass * (p + R @ ca.DM(com))
        return moment / total

    # --- dynamics ---------------------------------------------------------------------------
    def inverse_dynamics(self, q, v, a) -> ca.SX:
        """``M(q) a + C(q, v) - tau_g(q) + D v_joints``, reflected rotor inertia included:
        the generalized force (N, N m) that produces ``a``, as Drake's
        ``CalcInverseDynamics`` with the plant's force elements and joint damping."""
        n = len(self.joints)
        vel, acc, force = [None] * n, [None] * n, [None] * n
        transforms = [None] * n
        subspace = [None] * n
        for j, (R_PB, p_PB) in zip(self.joints, self._parent_poses(q), strict=True):
            i = j.body
            if i == self.base:
                R = R_PB
                w_B, v_B = R.T @ v[0:3], R.T @ v[3:6]
                alpha_B = R.T @ a[0:3]
                # spatial (body-fixed) acceleration, gravity as a fictitious upward one
                lin_B = R.T @ (a[3:6] - ca.DM(self.gravity_W)) - ca.cross(w_B, v_B)
                vel[i], acc[i] = (w_B, v_B), (alpha_B, lin_B)
                transforms[i] = (R_PB, p_PB)
                continue
            E = R_PB.T  # parent coordinates -> child coordinates
            transforms[i] = (R_PB, p_PB)
            w_P, v_P = vel[j.parent]
            al_P, a_P = acc[j.parent]
            w_in = E @ w_P
            v_in = E @ (v_P - ca.cross(p_PB, w_P))
            al_in = E @ al_P
            a_in = E @ (a_P - ca.cross(p_PB, al_P))
            if j.axis_F is None:
                vel[i], acc[i] = (w_in, v_in), (al_in, a_in)
                continue
            s = ca.DM(j.R_BM @ j.axis_F)
            c = ca.DM(j.p_BM)
            S = (s, ca.cross(c, s))
            qd, qdd = v[j.v_index], a[j.v_index]
            subspace[i] = S
            w = w_in + S[0] * qd
            vl = v_in + S[1] * qd
            # velocity-product term v x (S qd), with v the body's velocity
            cw = ca.cross(w, S[0] * qd)
            cv = ca.cross(w, S[1] * qd) + ca.cross(vl, S[0] * qd)
            vel[i] = (w, vl)
            acc[i] = (al_in + S[0] * qdd + cw, a_in + S[1] * qdd + cv)
        for i, (mass, com, I_o) in enumerate(self.inertia):
            (w, vl), (al, al_lin) = vel[i], acc[i]
            c = ca.DM(com)
            I_o = ca.DM(I_o)
            n_a = I_o @ al + mass * ca.cross(c, al_lin)
            f_a = mass * al_lin - mass * ca.cross(c, al)
            h_n = I_o @ w + mass * ca.cross(c, vl)
            h_f = mass * vl - mass * ca.cross(c, w)
            force[i] = [n_a + ca.cross(w, h_n) + ca.cross(vl, h_f), f_a + ca.cross(w, h_f)]
        tau = [None] * self.nv
        for j in reversed(self.joints):
            i = j.body
            n_i, f_i = force[i]
            if i == self.base:
                R = transforms[i][0]
                top, bottom = R @ n_i, R @ f_i
                for k in range(3):
                    tau[k], tau[3 + k] = top[k], bottom[k]
                continue
            if j.axis_F is not None:
                S = subspace[i]
                tau[j.v_index] = (ca.dot(S[0], n_i) + ca.dot(S[1], f_i)
                                  + j.damping * v[j.v_index]
                                  + j.reflected_inertia * a[j.v_index])  # fmt: skip
            R_PB, p_PB = transforms[i]
            f_P = R_PB @ f_i
            n_P = R_PB @ n_i + ca.cross(p_PB, f_P)
            force[j.parent][0] = force[j.parent][0] + n_P
            force[j.parent][1] = force[j.parent][1] + f_P
        return ca.vertcat(*tau)

    def mass_matrix(self, q) -> ca.SX:
        """``M(q)`` (18 x 18), reflected rotor inertia included: the Jacobian of the inverse
        dynamics in ``a`` (it is linear in ``a``)."""
        v, a = ca.SX.zeros(self.nv), ca.SX.sym("a", self.nv)
        M = ca.jacobian(self.inverse_dynamics(q, v, a), a)
        return ca.substitute(M, a, ca.SX.zeros(self.nv))

    # --- contact ----------------------------------------------------------------------------
    def toe_points_W(self, q, side: str, poses=None) -> ca.SX:
        """Front and rear toe points of one foot in W (3 x 2, m)."""
        points = np.column_stack(list(TOE_CONTACT_POINTS_M.values()))
        return self.points_W(q, f"toe_{side}", points, poses)

    def rod_lengths_error_m(self, q, poses=None) -> ca.SX:
        """Achilles rod length errors (m) of the left and right four-bars."""
        poses = poses or self.body_poses_W(q)
        rows = []
        for side in SIDES:
            a = self.points_W(q, f"thigh_{side}", ACHILLES_THIGH_ANCHOR_M[side], poses)
            b = self.points_W(q, f"heel_spring_{side}", ACHILLES_HEEL_ANCHOR_M[side], poses)
            d = a - b
            rows.append(ca.sqrt(ca.dot(d, d)) - ACHILLES_ROD_LENGTH_M)
        return ca.vertcat(*rows)

    def contact_phi(self, q, side: str, poses=None) -> ca.SX:
        """The contact mode's seven holonomic constraints, as
        :class:`cassie_model.contact.ContactMode`: toe points front x y z, rear y z (m, W),
        then the two rod length errors (m)."""
        poses = poses or self.body_poses_W(q)
        stacked = ca.reshape(self.toe_points_W(q, side, poses), 6, 1)
        return ca.vertcat(stacked[list(POINT_ROWS)], self.rod_lengths_error_m(q, poses))

    def velocity_jacobian(self, expression, q) -> ca.SX:
        """``d(expression)/dt = J v``: J (rows x nv) of a function of ``q``."""
        v = ca.SX.sym("v_dir", self.nv)
        rate = ca.jtimes(expression, q, position_rate(q, v))
        return ca.jacobian(rate, v)

    def second_rate(self, expression, q, v, a) -> ca.SX:
        """``J a + Jdot v``: the second time derivative of a function of ``q``."""
        qdot = position_rate(q, v)
        rate = ca.jtimes(expression, q, qdot)
        return ca.jtimes(rate, ca.vertcat(q, v), ca.vertcat(qdot, a))
