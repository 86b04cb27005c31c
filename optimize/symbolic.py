"""The step transcription's nonlinear constraints and costs as CasADi functions.

Each function takes the same local vector, in the same units, as the Drake evaluator of
:class:`optimize.dircon.StepTranscription` that it stands for (by the binding's
description) and returns the same rows; its derivatives of any order come from CasADi. The
Drake evaluators remain the reference: ``tests/test_optimize_exact.py`` compares values and
Jacobians at random points.
"""

from __future__ import annotations

import casadi as ca

from cassie_model.contact import FOOT_ROWS, NUM_CONSTRAINTS
from cassie_model.cost import POSTURE_JOINTS, posture_integrand
from cassie_model.symbolic import SymbolicCassie, position_rate
from optimize.dircon import (
    ACCELERATION_SCALE,
    COST_SCALE,
    FORCE_SCALE_N,
    IMPULSE_SCALE_NS,
    LOBATTO_INTERVAL_PHASES,
    LOBATTO_NODES,
    PAIR_PREFIX,
    StepTranscription,
    quintic_basis,
    split_vector,
)
from optimize.quaternion import angular_velocity_W, roll_pitch_yaw_homogeneous

NUM_LAMBDA = NUM_CONSTRAINTS


def _quaternion_rate(quat, omega):
    return position_rate(ca.vertcat(quat, ca.SX.zeros(3)), ca.vertcat(omega, ca.SX.zeros(3)))[:4]


def quintic_state(q0, v0, a0, q1, v1, a1, h: float, s: float):
    """:func:`optimize.dircon.quintic_state` in CasADi: ``(q, v, a)`` at phase ``s`` of a
    Lobatto interval of length ``h`` from its knots' (q, v, a) (SI)."""
    H, dH, ddH = quintic_basis(s)

    def second_rate(q, v, a):
        qdot = position_rate(q, v)
        quat = _quaternion_rate(qdot[:4], v[:3]) + _quaternion_rate(q[:4], a[:3])
        return qdot, ca.vertcat(quat, a[3:])

    qdot0, qddot0 = second_rate(q0, v0, a0)
    qdot1, qddot1 = second_rate(q1, v1, a1)
    c = (q0, h * qdot0, h * h * qddot0, q1, h * qdot1, h * h * qddot1)
    p = sum(float(H[i]) * c[i] for i in range(6))
    dp = sum(float(dH[i]) * c[i] for i in range(6)) / h
    ddp = sum(float(ddH[i]) * c[i] for i in range(6)) / (h * h)
    quat, rate, accel = p[:4], dp[:4], ddp[:4]
    r = ca.sqrt(ca.dot(quat, quat))
    n = quat / r
    r_dot = ca.dot(n, rate)
    n_dot = (rate - n * r_dot) / r
    r_ddot = ca.dot(n_dot, rate) + ca.dot(n, accel)
    n_ddot = (accel - 2 * n_dot * r_dot - n * r_ddot) / r
    return (ca.vertcat(n, p[4:]), ca.vertcat(*angular_velocity_W(n, n_dot), dp[4:]),
            ca.vertcat(*angular_velocity_W(n, n_ddot), ddp[4:]))  # fmt: skip


class SymbolicStep:
    """CasADi twins of a transcription's Python-function constraints and costs.

    Args:
        tr: the transcription whose evaluators these functions reproduce: a
            :class:`~optimize.dircon.StepTranscription`, or a
            :class:`~optimize.pair.PairTranscription` (its two steps share every function).

    Attributes:
        functions: binding description prefix (``knot``, ``mid``, ``interval``, ``quat``;
            under Lobatto ``node``, ``phase``, ``lquat``, ``pquat``; ``impact``,
            ``clearance``, ``average_yaw``, ``posture``; ``edge`` where a step crosses a stair
            edge) -> ``casadi.Function`` of the binding's local vector.
    """

    def __init__(self, tr: StepTranscription) -> None:
        self.tr = tr
        m = tr.model
        self.sym = SymbolicCassie(m.plant)
        self.nq, self.nv, self.nu = m.nq, m.nv, m.nu
        self.stance, self.swing = m.stance, m.swing
        self.B = ca.DM(m.B)
        self.torque_limits = ca.DM(tr.torque_limits)
        q, v, a = (ca.SX.sym(n, k) for n, k in (("q", m.nq), ("v", m.nv), ("a", m.nv)))
        sym = self.sym
        phi = sym.contact_phi(q, m.stance)
        # primitives, called (inlined) by the functions below
        self._id = ca.Function("inverse_dynamics", [q, v, a], [sym.inverse_dynamics(q, v, a)])
        self._stance = ca.Function("stance", [q, v, a], [
            phi, sym.velocity_jacobian(phi, q), sym.second_rate(phi, q, v, a)])  # fmt: skip
        self._mass = ca.Function("mass", [q], [sym.mass_matrix(q)])
        # The interval functions depend on the interval's length: one function per distinct
        # length of the mesh (the longest keeps the plain name, that of a uniform mesh).
        lengths = sorted({float(h) for h in tr.hs}, reverse=True)
        self._length_suffix = {h: "" if i == 0 else f"_h{chr(ord('a') + i)}"
                               for i, h in enumerate(lengths)}  # fmt: skip
        self.functions = {
            "knot": self._knot(),
            "impact": self._impact(),
            "clearance": self._clearance(),
            "average_yaw": self._yaw_sum(),
            "posture": self._posture(),
        }
        if any(step.problem.edge_x_m is not None for step in getattr(tr, "steps", (tr,))):
            self.functions["edge"] = self._edge()
        if tr.lobatto:
            self.functions["node"] = self._node()
            self.functions["phase"] = self._phase()
            for h, suffix in self._length_suffix.items():
                for i, s in enumerate(LOBATTO_NODES):
                    name = f"lquat{suffix}_{i}"
                    self.functions[name] = self._node_quaternion(h, s, name)
                for i, s in enumerate(LOBATTO_INTERVAL_PHASES):
                    name = f"pquat{suffix}_{i}"
                    self.functions[name] = self._phase_quaternion(h, s, name)
        else:
            self.functions["mid"] = self._midpoint()
            for h, suffix in self._length_suffix.items():
                self.functions["interval" + suffix] = self._interval(h, "interval" + suffix)
                self.functions["quat" + suffix] = self._quaternion_collocation(h, "quat" + suffix)

    def function_for(self, description: str) -> ca.Function:
        """The function of a binding, by its description (``knot3`` -> ``knot``; ``quat3`` and
        ``interval3`` -> the function of interval 3's length; the second step of a pair too:
        ``b_knot3`` -> ``knot``, :data:`~optimize.dircon.PAIR_PREFIX`)."""
        local = description.removeprefix(PAIR_PREFIX)
        name = local.rstrip("0123456789")
        if name in ("interval", "quat") and local != name:
            name += self._length_suffix[float(self.tr.hs[int(local[len(name) :])])]
        elif name == "lquat" and local != name:
            node = int(local[len(name) :])
            interval = self.tr.node_phases[node][0]
            name += f"{self._length_suffix[float(self.tr.hs[interval])]}_{node % 2}"
        elif name == "pquat" and local != name:
            phase = int(local[len(name) :])
            interval = self.tr.task_phases[phase][0]
            count = len(LOBATTO_INTERVAL_PHASES)
            name += f"{self._length_suffix[float(self.tr.hs[interval])]}_{phase % count}"
        try:
            return self.functions[name]
        except KeyError:
            raise KeyError(f"no symbolic form for constraint or cost {description!r}") from None

    # --- shared rows --------------------------------------------------------------------------
    def _task_rows(self, q):
        """Swing toe points' heights, foot distance and pelvis-to-stance distance (m)."""
        poses = self.sym.body_poses_W(q)
        swing = self.sym.toe_points_W(q, self.swing, poses)
        stance = self.sym.toe_points_W(q, self.stance, poses)
        stance_mid = (stance[:, 0] + stance[:, 1]) / 2
        gap = ((swing[:, 0] + swing[:, 1]) / 2 - stance_mid)[:2]
        pelvis = q[4:7] - stance_mid
        return ca.vertcat(swing[2, 0], swing[2, 1], ca.sqrt(ca.dot(gap, gap)),
                          ca.sqrt(ca.dot(pelvis, pelvis)))  # fmt: skip

    def _swing_foot_pitch(self, q, side: str | None = None):
        """Absolute pitch (rad, positive toe down) of the swing foot's sole line (or
        ``side``'s)."""
        points = self.sym.toe_points_W(q, side or self.swing)
        d = points[:, 0] - points[:, 1]
        return -ca.atan2(d[2], ca.sqrt(d[0] * d[0] + d[1] * d[1]))

    # --- functions ----------------------------------------------------------------------------
    def _knot(self) -> ca.Function:
        x = ca.SX.sym("x", self.nq + 2 * self.nv + self.nu + NUM_LAMBDA + FOOT_ROWS)
        q, v, a, u, lam, p_stance = split_vector(
            x, (self.nq, self.nv, self.nv, self.nu, NUM_LAMBDA, FOOT_ROWS)
        )
        a, u, lam = a * ACCELERATION_SCALE, u * self.torque_limits, lam * FORCE_SCALE_N
        phi, J, acc = self._stance(q, v, a)
        dynamics = (self._id(q, v, a) - self.B @ u - J.T @ lam) / FORCE_SCALE_N
        pitch = self._swing_foot_pitch(q)
        rows = [dynamics, acc, J @ v, phi[:FOOT_ROWS] - p_stance, phi[FOOT_ROWS:],
                ca.dot(q[:4], q[:4]) - 1.0, self._task_rows(q), pitch]  # fmt: skip
        if self.tr.problem.swing_pitch_rate:
            rows.append(ca.jtimes(pitch, q, position_rate(q, v)))
        return ca.Function("knot", [x], [ca.vertcat(*rows)])

    def _midpoint(self) -> ca.Function:
        nq, nv, nu = self.nq, self.nv, self.nu
        x = ca.SX.sym("x", nq + 3 * nv + 2 * nu + 2 * NUM_LAMBDA)
        qc, vc, ac, u0, u1, lamc, gam, vhat = split_vector(
            x, (nq, nv, nv, nu, nu, NUM_LAMBDA, NUM_LAMBDA, nv)
        )
        dynamics, J, tasks = self._node_rows(qc, vc, ac, (u0 + u1) / 2, lamc)
        return ca.Function("mid", [x], [ca.vertcat(dynamics, vc + J.T @ gam - vhat, tasks)])

    def _node_rows(self, qc, vc, ac, u, lamc):
        """:meth:`optimize.dircon.StepTranscription._node_rows`: the dynamics residual, the
        stance Jacobian, and the task rows with the swing-foot pitch (decision units in)."""
        ac, lamc, u = ac * ACCELERATION_SCALE, lamc * FORCE_SCALE_N, u * self.torque_limits
        _, J, _ = self._stance(qc, vc, ca.SX.zeros(self.nv))
        dynamics = (self._id(qc, vc, ac) - self.B @ u - J.T @ lamc) / FORCE_SCALE_N
        return dynamics, J, ca.vertcat(self._task_rows(qc), self._swing_foot_pitch(qc))

    def _node(self) -> ca.Function:
        nq, nv, nu = self.nq, self.nv, self.nu
        x = ca.SX.sym("x", nq + 2 * nv + nu + NUM_LAMBDA)
        dynamics, _, tasks = self._node_rows(*split_vector(x, (nq, nv, nv, nu, NUM_LAMBDA)))
        return ca.Function("node", [x], [ca.vertcat(dynamics, tasks)])

    @staticmethod
    def _rotation_quintic(x, h: float, s: float):
        """:func:`optimize.dircon._rotation_quintic`: quaternion, angular velocity and
        acceleration at phase ``s`` from the two knots' (quat, omega, alpha)."""
        q0, w0, al0, q1, w1, al1 = split_vector(x, (4, 3, 3) * 2)
        z = ca.SX.zeros(3)
        acc = ACCELERATION_SCALE
        q, v, a = quintic_state(ca.vertcat(q0, z), ca.vertcat(w0, z), ca.vertcat(al0 * acc, z),
                                ca.vertcat(q1, z), ca.vertcat(w1, z), ca.vertcat(al1 * acc, z),
                                h, s)  # fmt: skip
        return q[:4], v[:3], a[:3]

    def _node_quaternion(self, h: float, s: float, name: str) -> ca.Function:
        """The pelvis rotation at a Lobatto node of phase ``s`` in an interval of length
        ``h``."""
        x = ca.SX.sym("x", 30)
        q, v, a = self._rotation_quintic(x[:20], h, s)
        qc, wc, alc = split_vector(x[20:], (4, 3, 3))
        rows = ca.vertcat(qc - q, wc - v, alc - a / ACCELERATION_SCALE)
        return ca.Function(name, [x], [rows])

    def _phase_quaternion(self, h: float, s: float, name: str) -> ca.Function:
        """A Lobatto task configuration's quaternion at phase ``s`` of an interval of length
        ``h``."""
        x = ca.SX.sym("x", 24)
        return ca.Function(name, [x], [x[20:] - self._rotation_quintic(x[:20], h, s)[0]])

    def _phase(self) -> ca.Function:
        """The rows at a Lobatto task configuration: tasks, swing-foot pitch, stance toe
        points from their footholds."""
        x = ca.SX.sym("x", self.nq + FOOT_ROWS)
        q, p_stance = x[: self.nq], x[self.nq :]
        phi = self.sym.contact_phi(q, self.stance)[:FOOT_ROWS]
        return ca.Function("phase", [x], [ca.vertcat(self._task_rows(q),
                                                     self._swing_foot_pitch(q), phi - p_stance)])

    def _interval(self, h: float, name: str) -> ca.Function:
        """The interval task rows on the cubic of an interval of length ``h``."""
        nq, nv = self.nq, self.nv
        x = ca.SX.sym("x", 2 * (nq + nv))
        q0, v0, q1, v1 = split_vector(x, (nq, nv, nq, nv))
        qdot0, qdot1 = position_rate(q0, v0), position_rate(q1, v1)
        rows = []
        for w00, w10, w01, w11 in self.tr.hermite_weights(h):
            q = w00 * q0 + w10 * qdot0 + w01 * q1 + w11 * qdot1
            quat = q[:4] / ca.sqrt(ca.dot(q[:4], q[:4]))
            rows.append(self._task_rows(ca.vertcat(quat, q[4:])))
        return ca.Function(name, [x], [ca.vertcat(*rows)])

    def _quaternion_collocation(self, h: float, name: str) -> ca.Function:
        """The quaternion collocation of an interval of length ``h``."""
        x = ca.SX.sym("x", 21)
        q0, w0, q1, w1, qc, wc = split_vector(x, (4, 3, 4, 3, 4, 3))
        rate0, rate1 = _quaternion_rate(q0, w0), _quaternion_rate(q1, w1)
        interp = (q0 + q1) / 2 + h / 8 * (rate0 - rate1)
        rate = -3 / (2 * h) * (q0 - q1) - (rate0 + rate1) / 4
        omega = ca.vertcat(*angular_velocity_W(qc, rate))
        rows = ca.vertcat(qc - interp / ca.sqrt(ca.dot(interp, interp)),
                          omega - wc * ca.dot(qc, qc))  # fmt: skip
        return ca.Function(name, [x], [rows])

    def _impact(self) -> ca.Function:
        nq, nv, sym = self.nq, self.nv, self.sym
        x = ca.SX.sym("x", nq + 2 * nv + NUM_LAMBDA)
        q, v, v_post, impulse = split_vector(x, (nq, nv, nv, NUM_LAMBDA))
        impulse = impulse * IMPULSE_SCALE_NS
        phi = sym.contact_phi(q, self.swing)
        J = sym.velocity_jacobian(phi, q)
        points = sym.toe_points_W(q, self.swing)
        point_velocity = ca.jtimes(ca.reshape(points, 6, 1), q, position_rate(q, v))
        rows = [(self._mass(q) @ (v_post - v) - J.T @ impulse) / IMPULSE_SCALE_NS,
                J @ v_post, points[2, :].T, point_velocity]  # fmt: skip
        if self.tr.problem.lift_off_pitch_rate:
            pitch = self._swing_foot_pitch(q, self.stance)
            rows.append(ca.jtimes(pitch, q, position_rate(q, v_post)))
        if self.tr.lobatto:
            rows.append(ca.jtimes(self._swing_foot_pitch(q), q, position_rate(q, v)))
        return ca.Function("impact", [x], [ca.vertcat(*rows)])

    def _clearance(self) -> ca.Function:
        q = ca.SX.sym("q", self.nq)
        return ca.Function("clearance", [q], [self.sym.toe_points_W(q, self.swing)[2, :].T])

    def _edge(self) -> ca.Function:
        """The swing toe points' x and z at a configuration (the stair edge's rows)."""
        q = ca.SX.sym("q", self.nq)
        points = self.sym.toe_points_W(q, self.swing)
        return ca.Function("edge", [q], [ca.vertcat(points[0, :].T, points[2, :].T)])

    def _yaw_sum(self) -> ca.Function:
        quats = ca.SX.sym("quats", 4 * (self.tr.N + len(self.tr.node_phases)))
        weights = self.tr._quadrature_weights()
        total = 0
        for i, weight in enumerate(weights):
            w, x, y, z = (quats[4 * i + k] for k in range(4))
            total += weight * roll_pitch_yaw_homogeneous(w, x, y, z, atan2=ca.atan2,
                                                         asin=ca.asin)[2]  # fmt: skip
        return ca.Function("average_yaw", [quats], [total])

    def _posture(self) -> ca.Function:
        """Posture cost of one instant before its Simpson weight: ``x`` = (pelvis
        quaternion, the four posture joints)."""
        x = ca.SX.sym("x", 8)
        roll, pitch, _ = roll_pitch_yaw_homogeneous(*(x[k] for k in range(4)), atan2=ca.atan2,
                                                    asin=ca.asin)  # fmt: skip
        hips = [x[4 + k] for k in range(len(POSTURE_JOINTS))]
        value = COST_SCALE * posture_integrand(roll, pitch, hips,
                                               weight=self.tr.problem.posture_weight)  # fmt: skip
        return ca.Function("posture", [x], [value])
