"""Standing pose of the fixed-spring Cassie by inverse kinematics, and its static torques.

The pose: both feet flat (front and rear toe points on the ground z = 0), feet parallel to
the world x axis at lateral positions +-stance_width/2, foot midpoints at x = 0, pelvis
level (roll = pitch = 0; yaw is left free, as the pelvis CoM sits 0.35 mm off the
mid-plane), both achilles rods closed, springs at rest (fixed variant), centre of mass over
the middle of the support (x = y = 0). One of knee angle or pelvis height
is given; the other follows. With Cassie's 5-DOF legs this system is square.

The statics: motor torques ``u`` and contact forces ``f`` with
``B u + J_c^T f + J_rod^T lambda + tau_g = 0``, ``f`` in the friction cone (mu = 0.6,
linearized as a pyramid), minimizing ``sum (u_i / u_max_i)^2``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.multibody.inverse_kinematics import ComPositionConstraint, InverseKinematics
from pydrake.solvers import MathematicalProgram, Solve

from cassie_model.builder import ModelError, make_plant
from cassie_model.coordinates import CassieCoordinates
from cassie_model.kinematics import CassieKinematics
from cassie_model.parameters import (
    ACHILLES_HEEL_ANCHOR_M,
    ACHILLES_ROD_LENGTH_M,
    ACHILLES_THIGH_ANCHOR_M,
    SIDES,
    TOE_CONTACT_POINTS_M,
)

DEFAULT_STANCE_WIDTH_M = 0.27
"""Lateral distance between the two foot lines (m)."""
FRICTION_COEFFICIENT = 0.6


@dataclass
class StandingPose:
    """A solved standing pose of the fixed-spring model (SI units, world frame)."""

    q: np.ndarray
    knee_rad: float
    pelvis_height_m: float
    com_W_m: np.ndarray
    rod_closure_residual_m: float
    contact_height_max_m: float


@dataclass
class StaticTorques:
    """Gravity-compensation solution at a pose."""

    u_Nm: np.ndarray
    u_limit_Nm: np.ndarray
    contact_forces_N: np.ndarray  # (4, 3): left front, left rear, right front, right rear
    equilibrium_residual: float
    friction_ok: bool

    @property
    def torque_ratio(self) -> np.ndarray:
        """|u| / limit per motor (1 = at the limit)."""
        return np.abs(self.u_Nm) / self.u_limit_Nm


def add_rod_closure(ik: InverseKinematics, plant, side: str) -> None:
    """Constrain one achilles rod of an ``InverseKinematics`` problem to its length."""
    ik.AddPointToPointDistanceConstraint(
        plant.GetFrameByName(f"thigh_{side}"),
        ACHILLES_THIGH_ANCHOR_M[side],
        plant.GetFrameByName(f"heel_spring_{side}"),
        ACHILLES_HEEL_ANCHOR_M[side],
        ACHILLES_ROD_LENGTH_M,
        ACHILLES_ROD_LENGTH_M,
    )


def _nominal_q(plant, coords: CassieCoordinates, knee_rad: float) -> np.ndarray:
    q = plant.GetPositions(plant.CreateDefaultContext())
    q[coords.q_index("pelvis_z")] = 1.0
    for side in SIDES:
        q[coords.q_index(f"hip_pitch_{side}")] = 0.6
        q[coords.q_index(f"knee_{side}")] = knee_rad
        q[coords.q_index(f"ankle_joint_{side}")] = np.deg2rad(13.0) - knee_rad
        q[coords.q_index(f"toe_{side}")] = -1.6
    return q


def solve_standing_pose(
    *,
    knee_rad: float | None = None,
    pelvis_height_m: float | None = None,
    stance_width_m: float = DEFAULT_STANCE_WIDTH_M,
    plant=None,
) -> StandingPose:
    """Solve the standing pose for a knee angle or a pelvis height (exactly one of them).

    Args:
        knee_rad: knee angle of both legs (rad), within the joint range [-2.862, -0.646].
        pelvis_height_m: pelvis origin height above the ground (m).
        stance_width_m: lateral distance between the foot lines (m), in (0, 0.6].
        plant: a finalized fixed-variant plant to use (one is made if omitted).

    Raises:
        ModelError: bad arguments, or no pose satisfies the constraints.
    """
    if (knee_rad is None) == (pelvis_height_m is None):
        raise ModelError("give exactly one of knee angle and pelvis height")
    if not 0.0 < stance_width_m <= 0.6:
        raise ModelError(f"stance width {stance_width_m} m is outside (0, 0.6] m")
    plant = plant if plant is not None else make_plant(variant="fixed")
    coords = CassieCoordinates(plant)
    knee_lo, knee_hi = (
        plant.GetJointByName("knee_left").position_lower_limits()[0],
        plant.GetJointByName("knee_left").position_upper_limits()[0],
    )
    if knee_rad is not None and not knee_lo <= knee_rad <= knee_hi:
        raise ModelError(
            f"knee angle {knee_rad} rad is outside the joint range [{knee_lo:.3f}, {knee_hi:.3f}]"
        )
    if pelvis_height_m is not None and not 0.3 <= pelvis_height_m <= 1.2:
        raise ModelError(f"pelvis height {pelvis_height_m} m is outside [0.3, 1.2] m")

    ik = InverseKinematics(plant, with_joint_limits=True)
    prog, q = ik.prog(), ik.q()
    world = plant.world_frame()
    level = [coords.q_index("pelvis_qx"), coords.q_index("pelvis_qy")]  # pure yaw quaternion
    prog.AddBoundingBoxConstraint(0.0, 0.0, q[level])
    for side, sign in zip(SIDES, (1.0, -1.0), strict=True):
        toe = plant.GetFrameByName(f"toe_{side}")
        for point in TOE_CONTACT_POINTS_M.values():
            y = sign * stance_width_m / 2
            ik.AddPositionConstraint(toe, point, world, [-np.inf, y, 0.0], [np.inf, y, 0.0])
        midpoint = np.mean(list(TOE_CONTACT_POINTS_M.values()), axis=0)
        free = np.inf
        ik.AddPositionConstraint(toe, midpoint, world, [0.0, -free, -free], [0.0, free, free])
        add_rod_closure(ik, plant, side)
        if knee_rad is not None:
            prog.AddBoundingBoxConstraint(knee_rad, knee_rad, q[coords.q_index(f"knee_{side}")])
    if pelvis_height_m is not None:
        z = q[coords.q_index("pelvis_z")]
        prog.AddBoundingBoxConstraint(pelvis_height_m, pelvis_height_m, z)
    com = prog.NewContinuousVariables(3, "com")
    prog.AddConstraint(
        ComPositionConstraint(plant, None, world, ik.context()), np.concatenate([q, com])
    )
    prog.AddBoundingBoxConstraint([0.0, 0.0], [0.0, 0.0], com[:2])
    guess = _nominal_q(plant, coords, knee_rad if knee_rad is not None else -1.2)
    prog.AddQuadraticErrorCost(1e-3 * np.eye(len(q)), guess, q)
    prog.SetInitialGuess(q, guess)
    prog.SetInitialGuess(com, [0.0, 0.0, 0.85])
    result = Solve(prog)
    if not result.is_success():
        what = f"knee {knee_rad} rad" if knee_rad is not None else f"height {pelvis_height_m} m"
        raise ModelError(f"no standing pose with {what} and stance width {stance_width_m} m")
    q_sol = result.GetSolution(q)
    q_sol[:4] /= np.linalg.norm(q_sol[:4])
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q_sol)
    kin = CassieKinematics(plant)
    heights = np.concatenate([kin.contact_points_W(context, s)[2] for s in SIDES])
    return StandingPose(
        q=q_sol,
        knee_rad=float(q_sol[coords.q_index("knee_left")]),
        pelvis_height_m=float(q_sol[coords.q_index("pelvis_z")]),
        com_W_m=kin.center_of_mass_W(context),
        rod_closure_residual_m=float(np.abs(kin.rod_closure_residual_m(context)).max()),
        contact_height_max_m=float(np.abs(heights).max()),
    )


def static_torques(q: np.ndarray, *, plant=None, mu: float = FRICTION_COEFFICIENT) -> StaticTorques:
    """Gravity-compensation motor torques at a double-support pose (see module docstring)."""
    plant = plant if plant is not None else make_plant(variant="fixed")
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    kin = CassieKinematics(plant)
    B = plant.MakeActuationMatrix()
    J_c = np.vstack([kin.contact_jacobian_v(context, s) for s in SIDES])  # 12 x nv
    J_rod = kin.rod_closure_jacobian_v(context)
    tau_g = plant.CalcGravityGeneralizedForces(context)
    u_limit = np.array(
        [plant.get_joint_actuator(i).effort_limit() for i in plant.GetJointActuatorIndices()]
    )
    prog = MathematicalProgram()
    u = prog.NewContinuousVariables(B.shape[1], "u")
    f = prog.NewContinuousVariables(J_c.shape[0], "f")
    lam = prog.NewContinuousVariables(J_rod.shape[0], "rod")
    A = np.hstack([B, J_c.T, J_rod.T])
    prog.AddLinearEqualityConstraint(A, -tau_g, np.concatenate([u, f, lam]))
    for k in range(0, len(f), 3):
        fx, fy, fz = f[k], f[k + 1], f[k + 2]
        prog.AddLinearConstraint(fz >= 0)
        for a in (fx, fy):
            prog.AddLinearConstraint(a <= mu * fz)
            prog.AddLinearConstraint(-a <= mu * fz)
    prog.AddQuadraticCost(np.diag(2.0 / u_limit**2), np.zeros(len(u)), u)
    prog.AddQuadraticCost(1e-8 * np.eye(len(f)), np.zeros(len(f)), f)
    result = Solve(prog)
    if not result.is_success():
        raise ModelError("no static equilibrium at this pose within the friction cone")
    u_sol, f_sol, lam_sol = (result.GetSolution(x) for x in (u, f, lam))
    residual = float(np.abs(B @ u_sol + J_c.T @ f_sol + J_rod.T @ lam_sol + tau_g).max())
    forces = f_sol.reshape(4, 3)
    friction_ok = bool(np.all(np.hypot(forces[:, 0], forces[:, 1]) <= mu * forces[:, 2] + 1e-6))
    return StaticTorques(u_sol, u_limit, forces, residual, friction_ok)
