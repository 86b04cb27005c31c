"""Checks of a solved step by computations that did not produce it.

1. Dense grid: the solution interpolated as the collocation defines it (Hermite-Simpson: cubic
   Hermite q and v, first-order hold u, constraint forces quadratic through each interval's
   knot, midpoint and knot values; Lobatto: the quintic of q with its rates, torques and forces
   cubic through each interval's knot, node, node and knot values) and every constraint of
   the problem evaluated at
   ``num_samples`` instants; the worst violation of each, in its own units (0 = satisfied).
   The paper's zero average lateral velocity is not among them: over the two-step cycle (this
   step, then its mirror image) it holds by construction; a pair's is checked over its two
   steps (:func:`validate_pair`).
2. Forward simulation: the constrained dynamics integrated with SciPy from q(0), v(0) under the
   solved u(t), the contact and rod forces solved from the constraints at every instant; the
   deviation of the pelvis and swing-foot positions at touchdown.
3. Periodicity through an independent impact map: the post-impact velocity solved from the
   plastic-impact equations, mirrored and compared with the initial state (of a two-step
   gait, :mod:`optimize.pair`, with the other step's, both ways: :func:`validate_pair`, with
   the average velocities over the two steps).
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from cassie_model.contact import FOOT_ROWS, ContactMode
from optimize.dircon import (
    LOBATTO_NODES,
    StepModel,
    force_basis,
    hermite_basis,
    lagrange_basis,
    quintic_state,
    step_shift_q,
)
from optimize.gait import Gait
from optimize.quaternion import position_rate, roll_pitch_yaw_homogeneous

DEFAULT_SAMPLES = 201
PERIODICITY_TOLERANCE = 1e-5
"""The periodicity residual (rad, m, rad/s, m/s) that a gait solved to IPOPT's tolerance
keeps: its post-impact velocity is a decision variable whose impact rows hold to 1e-6 in the
program's scaled units, and :func:`periodicity_residual` recomputes it with the independent
impact map, so the two agree to that tolerance carried through the inverse mass matrix."""


class DenseTrajectory:
    """The solution between knots, as its collocation (``GaitProblem.collocation``) defines
    it."""

    def __init__(self, gait: Gait, model: StepModel) -> None:
        self.gait, self.model = gait, model
        self.t = gait.times_s
        self.hs = np.diff(self.t)
        self.lobatto = gait.problem.collocation == "lobatto"
        self.qdot = np.array([position_rate(q, v) for q, v in zip(gait.q, gait.v, strict=True)])

    def _segment(self, t: float) -> tuple[int, float]:
        k = int(np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, len(self.t) - 2))
        return k, (t - self.t[k]) / self.hs[k]

    def _hermite(self, x, xdot, t):
        k, s = self._segment(t)
        h = self.hs[k]
        h00, h10, h01, h11 = hermite_basis(s)
        value = h00 * x[k] + h10 * h * xdot[k] + h01 * x[k + 1] + h11 * h * xdot[k + 1]
        d00, d10 = (6 * s**2 - 6 * s) / h, 3 * s**2 - 4 * s + 1
        d01, d11 = (-6 * s**2 + 6 * s) / h, 3 * s**2 - 2 * s
        rate = d00 * x[k] + d10 * xdot[k] + d01 * x[k + 1] + d11 * xdot[k + 1]
        return value, rate

    def node_times(self) -> np.ndarray:
        """Times (s) of the interior collocation nodes: each interval's midpoint
        (Hermite-Simpson) or its two :data:`~optimize.dircon.LOBATTO_NODES` (Lobatto)."""
        phases = LOBATTO_NODES if self.lobatto else (0.5,)
        return np.array([t + s * h for t, h in zip(self.t[:-1], self.hs, strict=True)
                         for s in phases])  # fmt: skip

    def _quintic(self, t: float):
        k, s = self._segment(t)
        g = self.gait
        return quintic_state(g.q[k], g.v[k], g.a[k], g.q[k + 1], g.v[k + 1], g.a[k + 1],
                             self.hs[k], s)  # fmt: skip

    def q(self, t: float) -> np.ndarray:
        if self.lobatto:
            return self._quintic(t)[0]
        q, _ = self._hermite(self.gait.q, self.qdot, t)
        q[:4] /= np.linalg.norm(q[:4])
        return q

    def v_and_vdot(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        if self.lobatto:
            return self._quintic(t)[1:]
        return self._hermite(self.gait.v, self.gait.a, t)

    def _cubic(self, knots: np.ndarray, nodes: np.ndarray, t: float) -> np.ndarray:
        """The cubic through a Lobatto interval's knot, node, node and knot values."""
        k, s = self._segment(t)
        values = (knots[k], nodes[2 * k], nodes[2 * k + 1], knots[k + 1])
        return sum(b * x for b, x in zip(lagrange_basis(s), values, strict=True))

    def torques(self, t: float) -> np.ndarray:
        """The motor torques at ``t`` (N m): first-order hold of the knots' (Hermite-Simpson),
        or the cubic through the interval's knot and node torques (Lobatto)."""
        if self.lobatto:
            return self._cubic(self.gait.u, self.gait.uc, t)
        k, s = self._segment(t)
        return (1 - s) * self.gait.u[k] + s * self.gait.u[k + 1]

    def forces(self, t: float) -> np.ndarray:
        """The stance constraint forces at ``t`` (N): through the interval's values at the
        collocation points, where the dynamics are imposed (Hermite-Simpson: the quadratic
        through the knot, midpoint and knot forces; the acceleration, the derivative of the
        velocity cubic, is the quadratic through its knot and midpoint values too; Lobatto:
        the cubic through the knot, the two nodes and the knot)."""
        if self.lobatto:
            return self._cubic(self.gait.lam, self.gait.lamc, t)
        k, s = self._segment(t)
        b0, bc, b1 = force_basis(s)
        return b0 * self.gait.lam[k] + bc * self.gait.lamc[k] + b1 * self.gait.lam[k + 1]


def _cone_violation(f: np.ndarray, mu: float) -> tuple[float, float]:
    """Friction-cone and unilateral violations (N or N s) of one 7-vector of forces."""
    front = np.hypot(f[0], f[1]) - mu * f[2]
    rear = abs(f[3]) - mu * f[4]
    return max(front, rear), max(-f[2], -f[4])


SOLE_SAMPLES = 21
"""Points along the sole, toe point to toe point, that :func:`stair_penetration_m` checks."""


def stair_penetration_m(problem, points_W: np.ndarray) -> float:
    """How deep (m, >= 0) the sole between two toe points (columns of ``points_W``, step frame)
    reaches into the block of the higher of the two treads around a stair edge
    (``problem.edge_x_m``): the lesser of the depth below its top and the distance past the
    edge, at the deepest of :data:`SOLE_SAMPLES` points. It is the geometry that the edge rows
    of the transcription (time windows at the collocation points) stand in for.

    >>> from optimize.config import GaitProblem
    >>> up = GaitProblem(step_height_m=0.1, lift_off_height_m=0.0, edge_x_m=0.0)
    >>> points = np.array([[0.02, -0.15], [0.0, 0.0], [0.09, 0.09]])  # front toe 2 cm past it
    >>> round(stair_penetration_m(up, points), 6)
    0.01
    """
    s = np.linspace(0.0, 1.0, SOLE_SAMPLES)[:, None]
    sole = points_W[:, 1] + s * (points_W[:, 0] - points_W[:, 1])
    x, z = sole[:, 0] - problem.edge_x_m, sole[:, 2]
    lift, land = problem.lift_off_m, problem.step_height_m
    if land > lift:  # the block ahead of the edge, up to the landing tread
        depth = np.minimum(land - z, x)
    else:  # the block behind it, up to the lift-off tread
        depth = np.minimum(lift - z, -x)
    return float(max(depth.max(), 0.0))


def dense_violations(gait: Gait, model: StepModel, num_samples: int = DEFAULT_SAMPLES) -> dict:
    """Worst violation of every constraint on a dense time grid (see module docstring)."""
    p, plant = gait.problem, model.plant
    traj = DenseTrajectory(gait, model)
    T = p.step_time_s
    context = plant.CreateDefaultContext()
    stance_mode = ContactMode(plant, model.stance)
    kin = stance_mode.kin
    q_lo, q_hi = plant.GetPositionLowerLimits()[7:], plant.GetPositionUpperLimits()[7:]
    v_hi = plant.GetVelocityUpperLimits()[6:]
    u_hi = np.array([plant.get_joint_actuator(i).effort_limit()
                     for i in plant.GetJointActuatorIndices()])  # fmt: skip
    toe = model.coords.actuator_names.index(f"toe_{model.stance}")
    p_stance = None
    worst: dict[str, float] = {}

    def record(name: str, value: float) -> None:
        worst[name] = max(worst.get(name, -np.inf), float(value))

    times = np.linspace(0.0, T, num_samples)
    yaws = []
    for t in times:
        q = traj.q(t)
        v, _ = traj.v_and_vdot(t)
        u, lam = traj.torques(t), traj.forces(t)
        plant.SetPositionsAndVelocities(context, np.concatenate([q, v]))
        phi, _, _ = stance_mode.evaluate(context)
        if p_stance is None:
            p_stance = phi[:FOOT_ROWS].copy()
        record("stance_foot_drift_m", np.abs(phi[:FOOT_ROWS] - p_stance).max())
        record("stance_foot_height_m", np.abs(phi[[2, 4]]).max())
        record("rod_closure_m", np.abs(phi[FOOT_ROWS:]).max())
        friction, unilateral = _cone_violation(lam, p.friction_coefficient)
        record("friction_cone_N", friction)
        record("normal_force_N", unilateral)
        record("stance_toe_torque_Nm", abs(u[toe]))
        record("torque_limits_Nm", (np.abs(u) - u_hi).max())
        record("joint_limits_rad", max((q_lo - q[7:]).max(), (q[7:] - q_hi).max()))
        record("joint_speed_limits_radps", (np.abs(v[6:]) - v_hi).max())
        swing_points = kin.contact_points_W(context, model.swing)
        stance_points = kin.contact_points_W(context, model.stance)
        if 0.0 < t < T:
            record("swing_foot_above_ground_m", p.swing_floor_m - swing_points[2].min())
            if p.edge_x_m is not None:
                record("stair_edge_m", stair_penetration_m(p, swing_points))
            if p.swing_foot_pitch == "whole_swing":
                record("swing_foot_pitch_rad", abs(kin.foot_pitch_rad(context, model.swing)))
        gap = (swing_points.mean(axis=1) - stance_points.mean(axis=1))[:2]
        record("foot_distance_m", p.min_foot_distance_m - np.linalg.norm(gap))
        d = np.linalg.norm(q[4:7] - stance_points.mean(axis=1))
        lo, hi = p.pelvis_stance_distance_m
        record("pelvis_stance_distance_m", max(lo - d, d - hi))
        yaws.append(roll_pitch_yaw_homogeneous(*q[:4])[2])
    for f in [*gait.lamc, gait.impulse]:
        friction, unilateral = _cone_violation(f, p.friction_coefficient)
        record("friction_cone_N", friction)
        record("normal_force_N", unilateral)
    record("average_torso_yaw_rad", abs(np.trapezoid(yaws, times) / T))
    # mid-step clearance, touchdown foot pitch and impact velocity
    plant.SetPositions(context, traj.q(T / 2))
    record(
        "swing_clearance_m",
        p.mid_step_floor_m - kin.contact_points_W(context, model.swing)[2].min(),
    )
    q_end, v_end = gait.q[-1], gait.v[-1]
    plant.SetPositionsAndVelocities(context, np.concatenate([q_end, v_end]))
    record("touchdown_foot_pitch_rad", abs(kin.foot_pitch_rad(context, model.swing)))
    touchdown_z = kin.contact_points_W(context, model.swing)[2]
    record("touchdown_foot_height_m", np.abs(touchdown_z - p.step_height_m).max())
    J_points = kin.contact_jacobian_v(context, model.swing)
    point_velocity = (J_points @ v_end).reshape(2, 3)
    vz_lo, vz_hi = p.impact_vz_range_mps
    record("impact_velocity_xy_mps", np.abs(point_velocity[:, :2]).max())
    record("impact_velocity_z_mps", max((vz_lo - point_velocity[:, 2]).max(),
                                        (point_velocity[:, 2] - vz_hi).max()))  # fmt: skip
    if not gait.partner:  # a pair's steps share the advance: checked over both (validate_pair)
        x = model.coords.q_index("pelvis_x")
        record("average_sagittal_velocity_mps",
               abs((gait.q[-1, x] - gait.q[0, x]) / T - p.speed_mps))  # fmt: skip
    record("unit_quaternion", np.abs(np.linalg.norm(gait.q[:, :4], axis=1) - 1).max())
    return {name: max(value, 0.0) for name, value in worst.items()}


def dynamics_residual_N(gait: Gait, model: StepModel, num_samples: int = DEFAULT_SAMPLES):
    """Largest component (N or N m) of ``M vdot + C - tau_g - tau_damping - B u - J^T lam``
    along the gait's own interpolation (:class:`DenseTrajectory`) on a dense time grid: how
    well the motion between the knots obeys the dynamics that the collocation imposes only at
    knots and interior nodes."""
    plant = model.plant
    context = plant.CreateDefaultContext()
    mode = ContactMode(plant, model.stance)
    traj = DenseTrajectory(gait, model)
    worst = 0.0
    for t in np.linspace(0.0, gait.problem.step_time_s, num_samples):
        v, vdot = traj.v_and_vdot(t)
        plant.SetPositionsAndVelocities(context, np.concatenate([traj.q(t), v]))
        _, J, _ = mode.evaluate(context, with_bias=False)
        residual = (model.inverse_dynamics(plant, context, False, vdot)
                    - model.B @ traj.torques(t) - J.T @ traj.forces(t))  # fmt: skip
        worst = max(worst, float(np.abs(residual).max()))
    return worst


def impact_map(model: StepModel, q: np.ndarray, v_minus: np.ndarray, side: str):
    """Plastic impact of ``side``'s foot: post-impact velocity and impulse (N s).

    Solves ``[M -J^T; J 0] [v+; Lambda] = [M v-; 0]`` with the foot's five toe-point
    components and both rods.
    """
    plant, context = model.plant, model.plant.CreateDefaultContext()
    plant.SetPositionsAndVelocities(context, np.concatenate([q, v_minus]))
    _, J, _ = ContactMode(plant, side).evaluate(context)
    M = plant.CalcMassMatrix(context)
    n, m = M.shape[0], J.shape[0]
    kkt = np.block([[M, -J.T], [J, np.zeros((m, m))]])
    solution = np.linalg.solve(kkt, np.concatenate([M @ v_minus, np.zeros(m)]))
    return solution[:n], solution[n:]


def periodicity_residual(gait: Gait, model: StepModel, following: Gait | None = None) -> float:
    """Max |next step's initial state - this step's mirrored post-impact state| (rad, m,
    rad/s, m/s); the next step is ``following`` (a pair's other step) or the step itself."""
    coords, p = model.coords, gait.problem
    following = gait if following is None else following
    v_plus, _ = impact_map(model, gait.q[-1], gait.v[-1], model.swing)
    q_next = coords.mirror_q(gait.q[-1]) - step_shift_q(p, coords)
    return float(max(np.abs(q_next - following.q[0]).max(),
                     np.abs(coords.mirror_v(v_plus) - following.v[0]).max()))  # fmt: skip


def validate_pair(a: Gait, b: Gait, model: StepModel) -> dict:
    """The checks of a two-step gait (:mod:`optimize.pair`) that span both steps.

    ``a`` is the gait's right step (``+vy``), ``b`` the right step of the mirrored gait
    (``-vy``). Periodicity through the independent impact map from each step into the other;
    the pelvis's average velocities over the two steps in the world (B mirrored: its y
    advance counts negatively) against the problem's (m/s).
    """
    coords, T = model.coords, a.problem.step_time_s
    x, y = coords.q_index("pelvis_x"), coords.q_index("pelvis_y")
    advance_a, advance_b = a.q[-1] - a.q[0], b.q[-1] - b.q[0]
    sagittal = (advance_a[x] + advance_b[x]) / (2 * T)
    lateral = (advance_a[y] - advance_b[y]) / (2 * T)
    return {
        "periodicity_a_to_b": periodicity_residual(a, model, b),
        "periodicity_b_to_a": periodicity_residual(b, model, a),
        "average_sagittal_velocity_mps": float(sagittal),
        "average_lateral_velocity_mps": float(lateral),
        "average_sagittal_velocity_error_mps": float(abs(sagittal - a.problem.speed_mps)),
        "average_lateral_velocity_error_mps": float(abs(lateral - a.problem.lateral_speed_mps)),
    }


def constrained_acceleration(model: StepModel, context, u: np.ndarray, mode: ContactMode):
    """vdot and the constraint forces of the contact mode under motor torques ``u``."""
    plant = model.plant
    M = plant.CalcMassMatrix(context)
    a0 = np.zeros(model.nv)
    bias = model.inverse_dynamics(plant, context, False, a0)  # C - tau_g - tau_damping
    _, J, jdot_v = mode.evaluate(context)
    m = J.shape[0]
    kkt = np.block([[M, -J.T], [J, np.zeros((m, m))]])
    rhs = np.concatenate([model.B @ u - bias, -jdot_v])
    solution = np.linalg.solve(kkt, rhs)
    return solution[: model.nv], solution[model.nv :]


def forward_simulation(gait: Gait, model: StepModel, *, rtol: float = 1e-10) -> dict:
    """Integrate the stance dynamics under the solved u(t) and compare at touchdown."""
    plant = model.plant
    context = plant.CreateDefaultContext()
    mode = ContactMode(plant, model.stance)
    traj = DenseTrajectory(gait, model)
    nq = model.nq

    def rates(t, x):
        plant.SetPositionsAndVelocities(context, x)
        vdot, _ = constrained_acceleration(model, context, traj.torques(t), mode)
        return np.concatenate([plant.MapVelocityToQDot(context, x[nq:]), vdot])

    # interval by interval: the first-order hold of u has a kink at every knot, which an
    # adaptive integrator crossing it meets with rejected steps
    x = np.concatenate([gait.q[0], gait.v[0]])
    steps = 0
    for t0, t1 in zip(gait.times_s[:-1], gait.times_s[1:], strict=True):
        sol = solve_ivp(rates, [t0, t1], x, method="DOP853", rtol=rtol, atol=rtol)
        x, steps = sol.y[:, -1], steps + sol.t.size - 1
    q_sim = x[:nq]
    kin = mode.kin

    def landmarks(q):
        plant.SetPositions(context, q)
        return q[4:7].copy(), kin.contact_points_W(context, model.swing).mean(axis=1)

    pelvis_sim, swing_sim = landmarks(q_sim)
    pelvis_opt, swing_opt = landmarks(gait.q[-1])
    pelvis_dev = float(np.linalg.norm(pelvis_sim - pelvis_opt))
    swing_dev = float(np.linalg.norm(swing_sim - swing_opt))
    return {
        "pelvis_deviation_m": pelvis_dev,
        "swing_foot_deviation_m": swing_dev,
        "forward_sim_deviation_m": max(pelvis_dev, swing_dev),
        "integrator_steps": int(steps),
    }


def validate(gait: Gait, model: StepModel | None = None, num_samples: int = DEFAULT_SAMPLES):
    """The full validation report stored with every gait (of a pair's step, the checks of
    the step alone; :func:`validate_pair` adds those over both)."""
    model = model or StepModel(gait.problem.stance)
    violations = dense_violations(gait, model, num_samples)
    sim = forward_simulation(gait, model)
    return {
        "num_samples": num_samples,
        "max_violation": violations,
        "worst_violation": max(violations.values()),
        "forward_simulation": sim,
        "forward_sim_deviation_m": sim["forward_sim_deviation_m"],
        "periodicity_residual": periodicity_residual(gait, model),
        "dynamics_residual_N": dynamics_residual_N(gait, model, num_samples),
    }
