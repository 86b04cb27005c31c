"""Inverse dynamics of a kinematic playback: motor torques, contact forces, cost, violations.

Model: the fixed-spring Cassie, stance foot in contact at its front and rear toe points, both
achilles rods closed. World frame, SI units.

Rates: within each support phase (uniform samples, both ends included) ``q`` is interpolated
by a quintic spline (``scipy.interpolate.make_interp_spline``, not-a-knot ends) whose derivative
gives ``qdot`` at the samples; the pelvis quaternion's rate becomes the angular velocity with
``plant.MapQDotToVelocity``, and ``vdot`` is the derivative of the same spline of ``v``. Each
phase is differentiated on its own, so the acceleration jump at a touch-down (the LIP pivot
moves to the new foot) is kept, not smeared.

Equation at each sample::

    M(q) vdot + C(q, v) - tau_g(q) - tau_damping(v) = B u + J_toe^T f + J_rod^T lambda_rod

with ``J_toe`` the 6 world velocity rows of the stance foot's front and rear toe points (their
forces ``f`` act on the robot) and ``J_rod`` the two rod-length rows. A motion generated
kinematically is generally not dynamically consistent: the 12 joint rows are solved exactly
(``u`` and the rod tensions follow from ``f``), the 6 floating-base rows in least squares over
``f``, taken as the base wrench about the stance sole midpoint (moment N m, force N). A line
foot cannot carry a moment about its sole line, so that moment is generally left over: the
*base residual*, a pure moment about the sole line (its force part is zero). The along-sole
force split between the two toe points is statically indeterminate; the minimum-norm solution
shares it equally. Neither unilateral contact nor friction is imposed, so their violations can
be measured.

All six toe-point rows are used rather than :class:`cassie_model.contact.ContactMode`'s five
(front xyz, rear xz): with the sole line along world x (a flat foot at zero heading) its front
x and rear x rows coincide and the five lose a rank.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
from numpy.typing import NDArray
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import MultibodyForces
from scipy.interpolate import make_interp_spline

from cassie_model.coordinates import CassieCoordinates
from cassie_model.cost import DEFAULT_POSTURE_WEIGHT, POSTURE_JOINTS, cost_integrand_terms
from cassie_model.kinematics import CassieKinematics
from cassie_model.standing import FRICTION_COEFFICIENT
from planning.lip.footsteps import Side
from planning.lip.plan import LipPlan
from planning.lip.playback import PhasePlayback, Playback

BASE_VELOCITIES = ("pelvis_wx", "pelvis_wy", "pelvis_wz", "pelvis_vx", "pelvis_vy", "pelvis_vz")
"""Floating-base velocity names: their rows of the equation are the base wrench (moment, force)."""
SPLINE_DEGREE = 5
"""Degree of the interpolating spline differentiated for ``v`` and ``vdot`` (lower if a phase
has fewer than six samples)."""


@dataclass(frozen=True)
class DynamicsConfig:
    """Settings of the dynamic evaluation.

    Attributes:
        friction_coefficient: Coulomb friction coefficient ``mu`` of the check.
        posture_weight: Posture weight ``c`` of the gait-library cost (N^2 m^2 / rad^2).
        rank_tolerance: Relative singular value below which a direction counts as null.
    """

    friction_coefficient: float = FRICTION_COEFFICIENT
    posture_weight: float = DEFAULT_POSTURE_WEIGHT
    rank_tolerance: float = 1e-9


def phase_rates(
    plant: MultibodyPlant, phase: PhasePlayback
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Return ``v`` and ``vdot`` (samples x nv) of one phase from spline derivatives of ``q``.

    The quaternion is first made sign-continuous (``q`` and ``-q`` are the same rotation).
    """
    q = phase.q.copy()
    for k in range(1, len(q)):
        if q[k, :4] @ q[k - 1, :4] < 0.0:
            q[k, :4] *= -1.0
    qdot = _spline_rate(phase.times_s, q)
    context = plant.CreateDefaultContext()
    v = np.empty((len(q), plant.num_velocities()))
    for k, (q_k, qdot_k) in enumerate(zip(q, qdot, strict=True)):
        plant.SetPositions(context, q_k)
        v[k] = plant.MapQDotToVelocity(context, qdot_k)
    return v, _spline_rate(phase.times_s, v)


def _spline_rate(times_s: NDArray[np.float64], values: NDArray[np.float64]) -> NDArray:
    """Time derivative at ``times_s`` of the interpolating spline of ``values`` (rows)."""
    degree = min(SPLINE_DEGREE, len(times_s) - 1)
    return make_interp_spline(times_s, values, k=degree, axis=0).derivative()(times_s)


@dataclass(frozen=True)
class InverseDynamicsSolution:
    """Solution of the equation at one sample (world frame).

    Attributes:
        u_Nm: Motor torques, in ``plant.GetActuatorNames()`` order, N m.
        toe_forces_N: Force on the robot at the stance front (row 0) and rear (row 1) toe
            points, N.
        rod_forces_N: Multipliers of the left and right rod-length rows, N (positive pushes
            the rod ends apart: compression).
        base_residual: Left-over base wrench ``B u + J^T lambda - ID`` about the stance sole
            midpoint: moment (N m), then force (N), world.
        joint_residual_max: Largest absolute residual of the joint rows (N m), ~0.
    """

    u_Nm: NDArray[np.float64]
    toe_forces_N: NDArray[np.float64]
    rod_forces_N: NDArray[np.float64]
    base_residual: NDArray[np.float64]
    joint_residual_max: float


class StanceInverseDynamics:
    """The equation of the module docstring on one fixed-spring plant.

    Args:
        plant: A finalized fixed-variant plant.
        config: Evaluation settings (for the rank tolerance).
    """

    def __init__(self, plant: MultibodyPlant, config: DynamicsConfig) -> None:
        self.plant = plant
        self.config = config
        self.kin = CassieKinematics(plant)
        coords = CassieCoordinates(plant)
        self.base_rows = np.array([coords.v_index(name) for name in BASE_VELOCITIES])
        self.joint_rows = np.setdiff1d(np.arange(plant.num_velocities()), self.base_rows)
        self.actuation = plant.MakeActuationMatrix()

    def constraint_jacobian(self, context, side: Side) -> NDArray[np.float64]:
        """Rows: stance front-point xyz, rear-point xyz (world), left and right rod (8 x nv)."""
        return np.vstack(
            [self.kin.contact_jacobian_v(context, side), self.kin.rod_closure_jacobian_v(context)]
        )

    def inverse_dynamics(self, context, vdot: NDArray[np.float64]) -> NDArray[np.float64]:
        """``M vdot + C - tau_g - tau_damping`` (nv) at the context's ``q`` and ``v``."""
        forces = MultibodyForces(self.plant)
        self.plant.CalcForceElementsContribution(context, forces)
        return self.plant.CalcInverseDynamics(context, vdot, forces)

    def solve(self, context, vdot: NDArray[np.float64], side: Side) -> InverseDynamicsSolution:
        """Solve for ``u`` and the constraint forces at the context's ``q`` and ``v``.

        Joint rows exactly, base rows in least squares (see the module docstring).
        """
        target = self.inverse_dynamics(context, vdot)
        A = np.hstack([self.actuation, self.constraint_jacobian(context, side).T])
        rcond = self.config.rank_tolerance
        to_sole = self.base_wrench_to_sole(context, side)
        A_joint, A_base = A[self.joint_rows], to_sole @ A[self.base_rows]
        target_base = to_sole @ target[self.base_rows]
        particular = np.linalg.lstsq(A_joint, target[self.joint_rows], rcond=rcond)[0]
        null = scipy.linalg.null_space(A_joint, rcond=rcond)
        free = np.linalg.lstsq(A_base @ null, target_base - A_base @ particular, rcond=rcond)[0]
        x = particular + null @ free
        motors = self.actuation.shape[1]
        return InverseDynamicsSolution(
            u_Nm=x[:motors],
            toe_forces_N=x[motors : motors + 6].reshape(2, 3),
            rod_forces_N=x[motors + 6 :],
            base_residual=A_base @ x - target_base,
            joint_residual_max=float(np.abs(A_joint @ x - target[self.joint_rows]).max()),
        )

    def base_wrench_to_sole(self, context, side: Side) -> NDArray[np.float64]:
        """6 x 6 map of a base generalized force (moment about the pelvis origin, force) to
        the wrench about the sole midpoint of ``side``: ``M_C = M_O + (O - C) x F``."""
        sole = self.kin.contact_points_W(context, side).mean(axis=1)
        pelvis = self.plant.CalcPointsPositions(
            context, self.kin.pelvis, np.zeros(3), self.kin.world
        ).ravel()
        x, y, z = pelvis - sole
        transform = np.eye(6)
        transform[:3, 3:] = [[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]]
        return transform


TORQUE_LIMIT_EXCEEDED = "torque_limit_exceeded"
PULLING_CONTACT = "pulling_contact"
FRICTION_EXCEEDED = "friction_exceeded"


@dataclass(frozen=True)
class LimitViolation:
    """A physical limit that the played-back motion breaks, at its worst sample.

    Attributes:
        kind: ``"torque_limit_exceeded"`` (a motor torque above its effort limit),
            ``"pulling_contact"`` (a negative toe-point normal force: the ground would have to
            pull) or ``"friction_exceeded"`` (the stance foot's resultant force outside the
            friction cone).
        value: The worst figure: ``|u| / limit`` (dimensionless) for a torque, the normal
            force (N, negative) for a pulling contact, ``|f_t| - mu f_n`` (N, positive) for
            friction.
        time_s: Time of the worst sample, seconds from the start of the plan.
        where: The motor, or the stance foot (and toe point).
    """

    kind: str
    value: float
    time_s: float
    where: str


@dataclass(frozen=True)
class DynamicEvaluation:
    """Inverse-dynamics baseline of a playback (every sample of every phase).

    Boundary poses appear twice, once at the end of a phase (its stance foot) and once at the
    start of the next. Integrals are trapezoidal within each phase.

    Attributes:
        times_s: Sample times, seconds.
        stance_sides: Stance side per sample.
        u_Nm: Motor torques (samples x 10), N m.
        u_limit_Nm: Motor effort limits (10), N m.
        motor_names: Motor names, in column order.
        toe_forces_N: Stance toe-point forces (samples x 2 x 3; front, rear), world, N.
        base_residual: Base residuals (samples x 6): moment N m, force N, world.
        joint_residual_max: Largest joint-row residual of any sample, N m.
        com_velocity_error_max_mps: Largest distance between the CoM velocity of the
            differentiated motion and the LIP's, m/s (a check of the differentiation).
        cost_torque: Integral of ``||u||^2`` per phase, N^2 m^2 s.
        cost_posture: Integral of the posture term per phase, N^2 m^2 s.
        friction_coefficient: ``mu`` of the friction check.
    """

    times_s: NDArray[np.float64]
    stance_sides: tuple[Side, ...]
    u_Nm: NDArray[np.float64]
    u_limit_Nm: NDArray[np.float64]
    motor_names: tuple[str, ...]
    toe_forces_N: NDArray[np.float64]
    base_residual: NDArray[np.float64]
    joint_residual_max: float
    com_velocity_error_max_mps: float
    cost_torque: NDArray[np.float64]
    cost_posture: NDArray[np.float64]
    friction_coefficient: float

    @property
    def torque_ratio_max(self) -> NDArray[np.float64]:
        """Largest ``|u| / limit`` of each motor over the motion."""
        return np.abs(self.u_Nm).max(axis=0) / self.u_limit_Nm

    @property
    def friction_violation_N(self) -> float:
        """Largest ``sqrt(fx^2 + fy^2) - mu fz`` over points and samples, N (> 0: violated)."""
        forces = self.toe_forces_N
        tangential = np.hypot(forces[..., 0], forces[..., 1])
        return float((tangential - self.friction_coefficient * forces[..., 2]).max())

    @property
    def foot_friction_violation_N(self) -> float:
        """As :attr:`friction_violation_N` for the stance foot's resultant force, N.

        Independent of how the along-sole force is split between the two points.
        """
        total = self.toe_forces_N.sum(axis=1)
        tangential = np.hypot(total[:, 0], total[:, 1])
        return float((tangential - self.friction_coefficient * total[:, 2]).max())

    @property
    def min_normal_force_N(self) -> float:
        """Most negative (smallest) toe-point normal force, N (< 0: the ground pulls)."""
        return float(self.toe_forces_N[..., 2].min())

    def limit_violations(self) -> tuple[LimitViolation, ...]:
        """The limits the motion breaks (see :class:`LimitViolation`), none if it is within
        every motor's effort limit, every contact pushes and the feet do not slip.

        The thresholds are the limits themselves (ratio 1, 0 N, the cone), without margin.
        """
        found = []
        ratio = np.abs(self.u_Nm) / self.u_limit_Nm
        sample, motor = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
        if ratio[sample, motor] > 1.0:
            found.append(
                LimitViolation(
                    TORQUE_LIMIT_EXCEEDED,
                    float(ratio[sample, motor]),
                    float(self.times_s[sample]),
                    self.motor_names[motor],
                )
            )
        normal = self.toe_forces_N[..., 2]
        sample, point = np.unravel_index(int(np.argmin(normal)), normal.shape)
        if normal[sample, point] < 0.0:
            where = f"{self.stance_sides[sample]} foot, {('front', 'rear')[point]} toe point"
            found.append(
                LimitViolation(
                    PULLING_CONTACT,
                    float(normal[sample, point]),
                    float(self.times_s[sample]),
                    where,
                )
            )
        total = self.toe_forces_N.sum(axis=1)
        slip = np.hypot(total[:, 0], total[:, 1]) - self.friction_coefficient * total[:, 2]
        sample = int(np.argmax(slip))
        if slip[sample] > 0.0:
            found.append(
                LimitViolation(
                    FRICTION_EXCEEDED,
                    float(slip[sample]),
                    float(self.times_s[sample]),
                    f"{self.stance_sides[sample]} foot",
                )
            )
        return tuple(found)


@dataclass(frozen=True)
class _PhaseDynamics:
    """Per-sample results of one phase (rows are samples)."""

    u_Nm: NDArray[np.float64]
    toe_forces_N: NDArray[np.float64]
    base_residual: NDArray[np.float64]
    joint_residual_max: float
    com_velocity_error_max_mps: float
    torque_cost: float
    posture_cost: float


def _evaluate_phase(
    solver: StanceInverseDynamics,
    plan: LipPlan,
    phase_playback: PhasePlayback,
    hip_q_indices: list[int],
) -> _PhaseDynamics:
    plant = solver.plant
    phase = plan.phases[phase_playback.phase_index]
    context = plant.CreateDefaultContext()
    v, vdot = phase_rates(plant, phase_playback)
    solutions, roll_pitch, com_errors = [], [], []
    for time_s, q_k, v_k, vdot_k in zip(
        phase_playback.times_s, phase_playback.q, v, vdot, strict=True
    ):
        plant.SetPositions(context, q_k)
        plant.SetVelocities(context, v_k)
        solutions.append(solver.solve(context, vdot_k, phase_playback.stance_side))
        roll_pitch.append(solver.kin.pelvis_rpy(context)[:2])
        lip_velocity = phase.com_state(time_s - phase.start_time_s)[1]
        com_velocity = plant.CalcCenterOfMassTranslationalVelocityInWorld(context)
        com_errors.append(float(np.linalg.norm(com_velocity - lip_velocity)))
    u = np.array([solution.u_Nm for solution in solutions])
    roll, pitch = np.array(roll_pitch).T
    torque, posture = cost_integrand_terms(
        u, roll, pitch, phase_playback.q[:, hip_q_indices], weight=solver.config.posture_weight
    )
    return _PhaseDynamics(
        u_Nm=u,
        toe_forces_N=np.array([solution.toe_forces_N for solution in solutions]),
        base_residual=np.array([solution.base_residual for solution in solutions]),
        joint_residual_max=max(solution.joint_residual_max for solution in solutions),
        com_velocity_error_max_mps=max(com_errors),
        torque_cost=float(np.trapezoid(torque, phase_playback.times_s)),
        posture_cost=float(np.trapezoid(posture, phase_playback.times_s)),
    )


def evaluate_dynamics(
    plan: LipPlan,
    playback: Playback,
    *,
    plant: MultibodyPlant,
    config: DynamicsConfig | None = None,
) -> DynamicEvaluation:
    """Differentiate the playback, solve the inverse dynamics at every sample, integrate the cost.

    Args:
        plan: The plan that was played back (for the CoM velocity check).
        playback: Its full-model playback.
        plant: The fixed-variant plant of the playback.
        config: Evaluation settings.
    """
    solver = StanceInverseDynamics(plant, config if config is not None else DynamicsConfig())
    coords = CassieCoordinates(plant)
    hips = [coords.q_index(name) for name in POSTURE_JOINTS]
    phases = [_evaluate_phase(solver, plan, phase, hips) for phase in playback.phases]
    limits = np.array(
        [plant.get_joint_actuator(i).effort_limit() for i in plant.GetJointActuatorIndices()]
    )
    return DynamicEvaluation(
        times_s=np.concatenate([phase.times_s for phase in playback.phases]),
        stance_sides=tuple(
            phase.stance_side for phase in playback.phases for _ in range(len(phase.times_s))
        ),
        u_Nm=np.vstack([phase.u_Nm for phase in phases]),
        u_limit_Nm=limits,
        motor_names=tuple(coords.actuator_names),
        toe_forces_N=np.concatenate([phase.toe_forces_N for phase in phases]),
        base_residual=np.vstack([phase.base_residual for phase in phases]),
        joint_residual_max=max(phase.joint_residual_max for phase in phases),
        com_velocity_error_max_mps=max(phase.com_velocity_error_max_mps for phase in phases),
        cost_torque=np.array([phase.torque_cost for phase in phases]),
        cost_posture=np.array([phase.posture_cost for phase in phases]),
        friction_coefficient=solver.config.friction_coefficient,
    )
