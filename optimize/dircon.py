"""Direct collocation with constraint forces (DIRCON) for one Cassie step: Hermite-Simpson,
or quintic Hermite collocation at Lobatto points (``GaitProblem.collocation``).

One single-support step on ``problem.stance`` of the fixed-spring model, N knots over the
fixed step time (uniformly spaced, or with the first and last ``refined_end_intervals``
intervals half as long: :func:`interval_lengths`), ending in a rigid (plastic) touchdown of
the swing foot; the post-impact state is the mirror image of the initial one, shifted by the
step (its length and, on a staircase, its height: `GaitProblem.step_height_m`).

Decision variables (SI units; world frame):

* knots k = 0..N-1: ``q`` (19), ``v`` (18), ``a = vdot`` (18), ``u`` (10 motors),
  ``lam`` (7: stance toe-point forces front xyz, rear xz, then the two rod tensions);
* interval midpoints j = 0..N-2: ``qc``, ``vc``, ``ac``, ``lamc`` (collocation forces),
  ``gam`` (DIRCON's velocity correction, 7) and ``vhat = vc + J(qc)^T gam``;
* ``p_stance`` (5): the stance toe points' world coordinates, z fixed at 0 and the front
  point's x at 0;
* the impact: ``v_post`` (18) and ``impulse`` (7: swing toe points, rods).

The decision variables for ``u``, accelerations and forces are dimensionless: ``u`` in units
of each motor's torque limit, accelerations in 10 m/s^2, forces in 100 N, impulses in 10 N s
(:attr:`StepTranscription.units`; IPOPT ignores Drake's variable scaling, so the program is
scaled itself).

Dynamics are imposed implicitly, by inverse dynamics:
``M(q) a + C(q, v) - tau_g - tau_damping = B u + J(q)^T lam`` at knots and midpoints; the
stance contact holds at knots at position, velocity and acceleration level. Hermite-Simpson
interpolation defines the midpoint state; its rate defects close the collocation. The control
is first-order hold (``u`` at a midpoint is the mean of its knots).

Under ``collocation: lobatto`` the "midpoint" groups hold two interior nodes per interval
(rows ``2 j`` and ``2 j + 1`` at phases :data:`LOBATTO_NODES`): each interval's q is the quintic
Hermite polynomial of its two knots' (q, qdot, qddot) (:func:`quintic_state`; the quaternion
normalized, the angular velocity and acceleration from its rates), the nodes' (qc, vc, ac) are
that quintic's, and the dynamics hold there with torques ``uc`` of their own. With the stance
contact held at position, velocity and acceleration at both knots, its drift along the quintic
has no first-order part, so no velocity correction (``gam``, ``vhat``: no rows) is needed. The
cost and the average yaw use the Lobatto quadrature of the four nodes (exact to degree 5).
The task rows between the points hold on configurations of their own (``qp``, one per
interval phase of :data:`LOBATTO_INTERVAL_PHASES`), tied to the quintic as the nodes' are: each
row then depends on one configuration, not on both knots' (q, v, a), which keeps the Hessian
and the KKT system sparse.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, fields
from functools import partial
from math import comb

import numpy as np
from pydrake.autodiffutils import AutoDiffXd, ExtractGradient, ExtractValue, InitializeAutoDiff
from pydrake.multibody.tree import JacobianWrtVariable, MultibodyForces, MultibodyForces_
from pydrake.solvers import MathematicalProgram, QuadraticConstraint

from cassie_model.autodiff import GradientMatrix
from cassie_model.builder import make_plant
from cassie_model.contact import FOOT_ROWS, NUM_CONSTRAINTS, POINT_ROWS, ContactMode
from cassie_model.coordinates import CassieCoordinates
from cassie_model.cost import POSTURE_JOINTS, posture_integrand, torque_integrand
from cassie_model.outputs import swing_side
from optimize.config import ConfigError, GaitProblem
from optimize.quaternion import (
    angular_velocity_W,
    normalized,
    position_rate,
    quaternion_rate,
    roll_pitch_yaw_homogeneous,
)

NUM_LAMBDA = NUM_CONSTRAINTS  # 5 toe-point components + 2 rods
FORCE_SCALE_N = 100.0
"""Unit of the force decision variables (N); dynamics residuals are divided by it too."""
ACCELERATION_SCALE = 10.0
IMPULSE_SCALE_NS = 10.0
INTERVAL_LIMIT_PHASES = (1 / 6, 1 / 3, 2 / 3, 5 / 6)
"""Phases within each interval where the interpolated joint positions and speeds are kept in
limits."""
INTERVAL_TASK_PHASES = (1 / 6, 1 / 3, 2 / 3, 5 / 6)
"""Phases within each interval where the interpolated swing-foot height, foot distance and
pelvis-to-stance distance are kept in bounds (knots and midpoints have them too)."""
LOBATTO_NODES = ((1 - 1 / np.sqrt(5)) / 2, (1 + 1 / np.sqrt(5)) / 2)
"""Phases of the two interior nodes of an interval under Lobatto collocation: with the knots,
the four-point Gauss-Lobatto rule."""
LOBATTO_WEIGHTS = (1 / 12, 5 / 12, 5 / 12, 1 / 12)
"""Quadrature weights (times the interval's length) of the knot, the two nodes and the knot."""
LOBATTO_INTERVAL_PHASES = (0.1, 0.19, 0.38, 0.5, 0.62, 0.81, 0.9)
"""Phases between the Lobatto nodes where the interpolated swing-foot height, foot distance,
pelvis-to-stance distance, joint positions and speeds are bounded (the stance forces' cones:
:func:`bezier_control_weights`), and
the swing-foot pitch and stance toe points held within :data:`LOBATTO_PHASE_BAND`."""
LOBATTO_PHASE_BAND = 2e-7
"""Between the Lobatto points, how far (rad, m) the quintic's swing-foot pitch may leave its
bounds and the stance toe points their footholds. Their exact rows hold at the knots (and the
pitch at the nodes); equalities at the interval phases too would over-determine the quintic,
and without any row there it bulges between the points (docs/benchmarks.md, session 21)."""
INDEFINITE = QuadraticConstraint.HessianType.kIndefinite
"""The friction cones' Hessian type, given so that Drake need not factor each to find it."""
INTERVAL_FORCE_PHASES = (1 / 4, 3 / 4)
"""Phases within each interval where the interpolated stance forces (:func:`force_basis`) are
kept in the friction cones (knots and midpoints have them too)."""
COST_SCALE = 1e-3
"""The solver minimizes COST_SCALE x the paper's cost (N^2 m^2 s), about 1 at the optimum."""
PAIR_PREFIX = "b_"
"""Prefix of the variable names and binding descriptions of a pair's second step."""


def _group(rows: str, columns: str):
    """A decision-variable group: ``rows`` ``"knots"``, ``"nodes"`` (the interior collocation
    nodes), ``"corrections"`` (DIRCON's, one per Hermite-Simpson midpoint), ``"free_torques"``
    (one per Lobatto node), ``"phases"`` (one per Lobatto interval phase) or ``"one"`` (a
    vector); ``columns`` the name of its width (``nq``,
    ``nv``, ``nu``, ``lambda``, ``foot``)."""
    return field(metadata={"rows": rows, "columns": columns})


@dataclass
class StepVariables:
    """Decision-variable arrays of the transcription (rows are knots or interior nodes); each
    field's metadata gives its shape, from which the transcription makes the variables."""

    q: np.ndarray = _group("knots", "nq")
    v: np.ndarray = _group("knots", "nv")
    a: np.ndarray = _group("knots", "nv")
    u: np.ndarray = _group("knots", "nu")
    lam: np.ndarray = _group("knots", "lambda")
    qc: np.ndarray = _group("nodes", "nq")
    vc: np.ndarray = _group("nodes", "nv")
    ac: np.ndarray = _group("nodes", "nv")
    lamc: np.ndarray = _group("nodes", "lambda")
    gam: np.ndarray = _group("corrections", "lambda")
    vhat: np.ndarray = _group("corrections", "nv")
    uc: np.ndarray = _group("free_torques", "nu")
    qp: np.ndarray = _group("phases", "nq")
    p_stance: np.ndarray = _group("one", "foot")
    v_post: np.ndarray = _group("one", "nv")
    impulse: np.ndarray = _group("one", "lambda")


class StepModel:
    """Float and AutoDiffXd copies of the fixed-spring plant with the step's contact modes."""

    def __init__(self, stance: str) -> None:
        self.stance, self.swing = stance, swing_side(stance)
        self.plant = make_plant(variant="fixed")
        self.plant_ad = self.plant.ToAutoDiffXd()
        self.coords = CassieCoordinates(self.plant)
        self.B = self.plant.MakeActuationMatrix()
        self._context = self.plant.CreateDefaultContext()
        self._context_ad = self.plant_ad.CreateDefaultContext()
        self._modes = {
            (side, ad): ContactMode(self.plant_ad if ad else self.plant, side)
            for side in (stance, self.swing)
            for ad in (False, True)
        }
        self.nq, self.nv, self.nu = (
            self.plant.num_positions(),
            self.plant.num_velocities(),
            self.plant.num_actuators(),
        )

    def bind(self, q, v):
        """The plant and context for the scalar type of ``q``, with (q, v) set."""
        ad = q.dtype == object
        plant, context = (self.plant_ad, self._context_ad) if ad else (self.plant, self._context)
        plant.SetPositionsAndVelocities(context, np.concatenate([q, v]))
        return plant, context, ad

    def mode(self, side: str, ad: bool) -> ContactMode:
        return self._modes[(side, ad)]

    def inverse_dynamics(self, plant, context, ad: bool, a):
        """``M a + C - tau_g - tau_damping`` at the context's state."""
        forces = MultibodyForces_[AutoDiffXd](plant) if ad else MultibodyForces(plant)
        plant.CalcForceElementsContribution(context, forces)
        return plant.CalcInverseDynamics(context, a, forces)


def _position_rate_jacobian(q, v):
    """d(position_rate(q, v))/dq and d/dv (float): the quaternion rate
    ``0.5 [0, omega] (x) quat`` is linear in each of quat and omega."""
    w, x, y, z = q[:4]
    ox, oy, oz = v[:3]
    nq, nv = len(q), len(v)
    dq, dv = np.zeros((nq, nq)), np.zeros((nq, nv))
    dq[:4, :4] = 0.5 * np.array([[0, -ox, -oy, -oz], [ox, 0, -oz, oy], [oy, oz, 0, -ox],
                                 [oz, -oy, ox, 0]])  # fmt: skip
    dv[:4, :3] = 0.5 * np.array([[-x, -y, -z], [w, z, -y], [-z, w, x], [y, -x, w]])
    dv[4:, 3:] = np.eye(nv - 3)
    return dq, dv


def step_shift_q(problem: GaitProblem, coords: CassieCoordinates) -> np.ndarray:
    """How far one step moves the configuration (nq): the pelvis by the step's length along x
    (speed times step time, m), along y by minus its lateral speed times the step time (m;
    0 for a straight step) and its height along z (m); a step's final configuration,
    mirrored and moved back by this, is the next step's initial one (its own, walking
    straight).

    In y the mirror image is taken of the pelvis's position in the step's world frame, so the
    next step's frame lies ``lateral_speed_mps * step_time_s`` to the left (+y) of this
    one's mirror line: of a two-step pair (:mod:`optimize.pair`), one step at +vy and its
    partner at -vy, the two shifts differ by ``2 vy T``, the pair's lateral advance.
    """
    shift = np.zeros(coords.num_positions)
    shift[coords.q_index("pelvis_x")] = problem.speed_mps * problem.step_time_s
    shift[coords.q_index("pelvis_y")] = -problem.lateral_speed_mps * problem.step_time_s
    shift[coords.q_index("pelvis_z")] = problem.step_height_m
    return shift


def stair_edge_bounds(problem: GaitProblem, phase: float) -> tuple[np.ndarray, np.ndarray]:
    """Bounds of the stair edge's rows ``[x_front, x_rear, z_front, z_rear]`` of the swing
    toe points (m, step frame) at ``phase`` of the step
    (:attr:`~optimize.config.GaitProblem.edge_x_m`, which must be set). A height bound no
    higher than the swing floor is left free: the floor rows hold it there, and both active
    at once would be rank deficient.

    >>> from optimize.config import GaitProblem
    >>> up = GaitProblem(step_height_m=0.1, lift_off_height_m=0.0, edge_x_m=0.05)
    >>> for phase in (0.1, 0.5):  # behind the riser, then above the landing tread
    ...     print(*(np.round(b, 6).tolist() for b in stair_edge_bounds(up, phase)))
    [-inf, -inf, -inf, -inf] [0.03, 0.03, inf, inf]
    [-inf, -inf, 0.12, 0.12] [inf, inf, inf, inf]
    """
    first, second = problem.edge_phases
    e, margin = problem.edge_x_m, problem.edge_margin_m
    lift, land = problem.lift_off_m, problem.step_height_m
    if phase < first:  # on the lift-off side
        x_lo, x_hi, z_lo = -np.inf, e - margin, lift
    elif phase < second:  # over the edge
        x_lo, x_hi, z_lo = -np.inf, np.inf, max(lift, land) + margin
    else:  # on the landing side
        x_lo, x_hi, z_lo = e + margin, np.inf, land
    if z_lo <= problem.swing_floor_m:
        z_lo = -np.inf
    return (np.array([x_lo, x_lo, z_lo, z_lo]), np.array([x_hi, x_hi, np.inf, np.inf]))


def add_step_coupling(before: StepTranscription, after: StepTranscription) -> list:
    """Constrain ``after``'s start to ``before``'s end mirrored and moved back by
    ``before``'s step (:func:`step_shift_q`): ``q0' = mirror(qN) - shift``,
    ``v0' = mirror(v_post)``. Both in one program; returns the two linear bindings."""
    coords, prog = before.model.coords, before.prog
    q_end, v_post = before.end_state()
    q0, v0 = after.start_state()
    shift = step_shift_q(before.problem, coords)
    # symbolic arithmetic leaves FPU flags raised that NumPy reports (see __init__)
    with np.errstate(invalid="ignore", divide="ignore"):
        return [prog.AddLinearEqualityConstraint(q0 - (coords.mirror_q(q_end) - shift),
                                                 np.zeros(len(q0))),
                prog.AddLinearEqualityConstraint(v0 - coords.mirror_v(v_post),
                                                 np.zeros(len(v0)))]  # fmt: skip


def hermite_basis(s: float) -> tuple[float, float, float, float]:
    """Cubic Hermite basis ``(h00, h10, h01, h11)`` at phase ``s`` in [0, 1] of an interval:
    ``x(s) = h00 x0 + h10 h xdot0 + h01 x1 + h11 h xdot1`` for an interval of length h."""
    return 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2, s**3 - s**2


def force_basis(s: float) -> tuple[float, float, float]:
    """Quadratic basis ``(b0, bc, b1)`` at phase ``s`` in [0, 1] of an interval: the force
    ``b0 lam0 + bc lamc + b1 lam1`` through the knot, midpoint and knot forces, the three at
    which the collocation imposes the dynamics.

    >>> force_basis(0.25)
    (0.375, 0.75, -0.125)
    """
    return 2 * (s - 0.5) * (s - 1), -4 * s * (s - 1), 2 * s * (s - 0.5)


_QUINTIC_COEFFICIENTS = np.array([
    [1, 0, 0, -10, 15, -6],
    [0, 1, 0, -6, 8, -3],
    [0, 0, 0.5, -1.5, 1.5, -0.5],
    [0, 0, 0, 10, -15, 6],
    [0, 0, 0, -4, 7, -3],
    [0, 0, 0, 0.5, -1, 0.5],
])  # fmt: skip
"""Rows: the quintic Hermite basis functions' coefficients of s^0 .. s^5."""


def quintic_basis(s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Quintic Hermite basis at phase ``s`` in [0, 1], and its first and second derivatives in
    s: ``x(s) = sum_i H_i c_i`` with ``c = (x0, h xdot0, h^2 xddot0, x1, h xdot1, h^2 xddot1)``
    for an interval of length h.

    >>> [float(round(b, 4)) for b in quintic_basis(0.5)[0]]
    [0.5, 0.1562, 0.0156, 0.5, -0.1562, 0.0156]
    """
    k = np.arange(6)
    powers = np.array([s**i for i in k])
    first = np.array([i * s ** (i - 1) if i >= 1 else 0.0 for i in k])
    second = np.array([i * (i - 1) * s ** (i - 2) if i >= 2 else 0.0 for i in k])
    C = _QUINTIC_COEFFICIENTS
    return C @ powers, C @ first, C @ second


def lagrange_basis(s: float) -> tuple[float, float, float, float]:
    """Cubic Lagrange basis at phase ``s`` through the knot, the two :data:`LOBATTO_NODES` and
    the knot: how the torques and forces of a Lobatto interval are interpolated.

    >>> [abs(round(b, 12)) for b in lagrange_basis(LOBATTO_NODES[0])]
    [0.0, 1.0, 0.0, 0.0]
    """
    nodes = (0.0, *LOBATTO_NODES, 1.0)
    out = []
    for i, si in enumerate(nodes):
        b = 1.0
        for j, sj in enumerate(nodes):
            if j != i:
                b *= (s - sj) / (si - sj)
        out.append(float(b))
    return tuple(out)


def bezier_control_weights() -> np.ndarray:
    """Weights (2, 4) that make the two inner Bezier control points of a Lobatto interval's
    force cubic from its values at the knot, the two :data:`LOBATTO_NODES` and the knot.

    A cubic lies in the convex hull of its four control points (the outer two are the knot
    values), so a convex set (a friction cone) that holds the four holds the whole cubic.

    >>> w = bezier_control_weights(); np.round(w.sum(axis=1), 12).tolist()
    [1.0, 1.0]
    """
    nodes = (0.0, *LOBATTO_NODES, 1.0)
    bernstein = np.array([[comb(3, k) * s**k * (1 - s) ** (3 - k) for k in range(4)]
                          for s in nodes])  # fmt: skip
    return np.linalg.inv(bernstein)[1:3]


def _dot(a, b):
    return sum(a[i] * b[i] for i in range(len(a)))


def _rotation_quintic(x, h: float, s: float):
    """The pelvis quaternion (4), angular velocity (3, rad/s) and acceleration (3, rad/s^2) at
    phase ``s`` of a Lobatto interval of length ``h`` (s) from ``x`` = (quat0, omega0, alpha0,
    quat1, omega1, alpha1), accelerations in decision units."""
    q0, w0, al0, q1, w1, al1 = split_vector(x, (4, 3, 3) * 2)
    zero = np.zeros(3, dtype=x.dtype)
    q, v, a = quintic_state(
        np.concatenate([q0, zero]), np.concatenate([w0, zero]),
        np.concatenate([al0 * ACCELERATION_SCALE, zero]), np.concatenate([q1, zero]),
        np.concatenate([w1, zero]), np.concatenate([al1 * ACCELERATION_SCALE, zero]), h, s,
    )  # fmt: skip
    return q[:4], v[:3], a[:3]


def quintic_state(q0, v0, a0, q1, v1, a1, h: float, s: float):
    """``(q, v, a)`` at phase ``s`` of a Lobatto interval of length ``h`` (s) from its knots'
    positions, velocities and accelerations (SI; float or AutoDiffXd arrays).

    The quintic Hermite polynomial of (q, qdot, qddot) at both knots, with the pelvis
    quaternion normalized; the angular velocity and acceleration (world frame) are those of
    the normalized quaternion's first and second rates.
    """
    H, dH, ddH = quintic_basis(s)
    qdot0, qdot1 = position_rate(q0, v0), position_rate(q1, v1)
    qddot0 = np.concatenate([quaternion_rate(qdot0[:4], v0[:3]) + quaternion_rate(q0[:4], a0[:3]),
                             a0[3:]])  # fmt: skip
    qddot1 = np.concatenate([quaternion_rate(qdot1[:4], v1[:3]) + quaternion_rate(q1[:4], a1[:3]),
                             a1[3:]])  # fmt: skip
    c = (q0, h * qdot0, h * h * qddot0, q1, h * qdot1, h * h * qddot1)
    p = sum(H[i] * c[i] for i in range(6))
    dp = sum(dH[i] * c[i] for i in range(6)) / h
    ddp = sum(ddH[i] * c[i] for i in range(6)) / (h * h)
    quat, rate, accel = p[:4], dp[:4], ddp[:4]
    r = np.sqrt(_dot(quat, quat))
    n = quat / r
    r_dot = _dot(n, rate)
    n_dot = (rate - n * r_dot) / r
    r_ddot = _dot(n_dot, rate) + _dot(n, accel)
    n_ddot = (accel - 2 * n_dot * r_dot - n * r_ddot) / r
    q = np.concatenate([n, p[4:]])
    v = np.concatenate([angular_velocity_W(n, n_dot), dp[4:]])
    a = np.concatenate([angular_velocity_W(n, n_ddot), ddp[4:]])
    return q, v, a


def interval_lengths(problem: GaitProblem) -> np.ndarray:
    """The N - 1 interval lengths (s) of the problem's mesh: uniform, or with the first and last
    ``refined_end_intervals`` intervals half as long as the others (lift-off and touchdown,
    where the motion changes fastest).

    >>> interval_lengths(GaitProblem(num_knots=7, step_time_s=0.5, refined_end_intervals=1))
    array([0.05, 0.1 , 0.1 , 0.1 , 0.1 , 0.05])
    """
    n, r = problem.num_knots - 1, problem.refined_end_intervals
    weights = np.ones(n)
    weights[:r] = weights[n - r :] = 0.5
    return problem.step_time_s * weights / weights.sum()


def split_vector(x, sizes):
    """Consecutive pieces of ``x`` of the given ``sizes`` (any sliceable vector).

    >>> split_vector(np.arange(5), (2, 3))
    [array([0, 1]), array([2, 3, 4])]
    """
    out, start = [], 0
    for n in sizes:
        out.append(x[start : start + n])
        start += n
    return out


class StepTranscription:
    """The ``MathematicalProgram`` of one step, with its variables and constraint evaluators.

    Args:
        problem: a validated :class:`~optimize.config.GaitProblem`.
        prog: the program to add the step to (a new one by default); a two-step pair
            (:class:`optimize.pair.PairTranscription`) puts two steps in one program.
        model: the plant copies to evaluate with (new ones by default).
        prefix: put before every variable name and binding description (the second step of
            a pair: :data:`PAIR_PREFIX`).
        periodic: add the step's own periodicity (its final state mirrored and shifted is
            its initial one); False leaves the step's ends to its caller. A periodic step
            must walk straight (``problem.lateral_speed_mps == 0``).
        phase_bands: under Lobatto collocation, hold the swing-foot pitch and the stance toe
            points within :data:`LOBATTO_PHASE_BAND` at the interval phases; False leaves
            those rows free (the same rows, other bounds: the first stage of a cold solve).

    Raises:
        ConfigError: a periodic step with a lateral speed.
    """

    def __init__(self, problem: GaitProblem, *, prog: MathematicalProgram | None = None,
                 model: StepModel | None = None, prefix: str = "",
                 periodic: bool = True, phase_bands: bool = True) -> None:  # fmt: skip
        self.problem = problem.validate()
        if periodic and problem.lateral_speed_mps != 0.0:
            raise ConfigError(f"lateral speed {problem.lateral_speed_mps} m/s: one step "
                              "walks straight; a lateral gait is a two-step pair "
                              "(optimize.pair)")  # fmt: skip
        if periodic and problem.lift_off_m != -problem.step_height_m:
            raise ConfigError(f"lift-off height {problem.lift_off_height_m} m: one periodic "
                              f"step lifts off one step height ({problem.step_height_m} m) "
                              "below; steps that rise differently are a two-step pair "
                              "(optimize.pair)")  # fmt: skip
        self.prefix, self.periodic, self.phase_bands = prefix, periodic, phase_bands
        self.model = model if model is not None else StepModel(problem.stance)
        self.N = problem.num_knots
        self.hs = interval_lengths(problem)
        """Length of each of the N - 1 intervals (s)."""
        self.times = np.concatenate([[0.0], np.cumsum(self.hs)[:-1], [problem.step_time_s]])
        """Knot times (s), from 0 to the step time."""
        self.lobatto = problem.collocation == "lobatto"
        phases = LOBATTO_NODES if self.lobatto else (0.5,)
        self.node_phases = [(j, s) for j in range(self.N - 1) for s in phases]
        """``(interval, phase in it)`` of each interior node (the rows of ``qc``)."""
        self.node_times = np.array([self.times[j] + s * self.hs[j] for j, s in self.node_phases])
        """Times (s) of the interior nodes."""
        self.task_phases = ([(j, s) for j in range(self.N - 1) for s in LOBATTO_INTERVAL_PHASES]
                            if self.lobatto else [])  # fmt: skip
        """``(interval, phase in it)`` of each Lobatto task configuration (the rows of ``qp``)."""
        self.prog = prog if prog is not None else MathematicalProgram()
        self.evaluation_time_s = 0.0
        """Wall time spent in the Python evaluators (dynamics and kinematics), s."""
        self.jacobians: dict[str, object] = {}
        """Constraint description -> ``f(x) -> (values, dense Jacobian)``, for the bindings
        whose Jacobian has a cheaper form than AutoDiff over all their variables."""
        self.vars = self._make_variables()
        # NumPy checks the FPU flags after object-array loops over symbolic expressions and
        # reports flags that Drake's symbolic arithmetic leaves raised; nothing is computed
        # numerically while building, so those reports are noise.
        with np.errstate(invalid="ignore", divide="ignore"):
            self._add_bounds()
            self._add_knot_constraints()
            if self.lobatto:
                self._add_lobatto_constraints()
            else:
                self._add_midpoint_constraints()
            self._add_impact_and_periodicity()
            self._add_task_constraints()
            self._add_edge_constraints()
            self._add_cost()
        self._declare_sparsity()

    def _timed(self, function):
        def timed(x):
            start = time.perf_counter()
            try:
                return function(x)
            finally:
                self.evaluation_time_s += time.perf_counter() - start

        return timed

    def _declare_sparsity(self) -> None:
        """Give the solver the true Jacobian pattern of each Python-function constraint.

        The pattern is the union of the nonzeros of the AutoDiff Jacobian at two random
        points (structural zeros are exact zeros in forward-mode AutoDiff); without it Drake
        declares every binding dense, which doubles the KKT fill.
        """
        rng = np.random.default_rng(0)
        interval = self.phase_task_function if self.lobatto else self.interval_task_function
        groups = [
            (self.knot_function, self.knot_bindings),
            (self.node_function if self.lobatto else self.midpoint_function,
             self.midpoint_bindings),
            (self.impact_function, [self.impact_binding]),
            (interval, self.interval_bindings),
        ]  # fmt: skip
        for function, bindings in groups:
            n = bindings[0].variables().size
            pattern = None
            for _ in range(2):
                x = rng.uniform(-1.0, 1.0, n)
                x[:4] /= np.linalg.norm(x[:4])  # every group starts with a configuration
                nonzero = ExtractGradient(function(InitializeAutoDiff(x).ravel())) != 0
                pattern = nonzero if pattern is None else pattern | nonzero
            pairs = [(int(i), int(j)) for i, j in zip(*np.nonzero(pattern), strict=True)]
            for binding in bindings:
                binding.evaluator().SetGradientSparsityPattern(pairs)

    # --- variables -----------------------------------------------------------------------------
    def _make_variables(self) -> StepVariables:
        m, N, prog = self.model, self.N, self.prog

        sizes = {"nq": m.nq, "nv": m.nv, "nu": m.nu, "lambda": NUM_LAMBDA, "foot": FOOT_ROWS}
        nodes = len(self.node_phases)
        rows = {"knots": N, "nodes": nodes, "corrections": 0 if self.lobatto else N - 1,
                "free_torques": nodes if self.lobatto else 0,
                "phases": len(self.task_phases)}  # fmt: skip

        def group(spec) -> np.ndarray:
            name, cols = self.prefix + spec.name, sizes[spec.metadata["columns"]]
            if spec.metadata["rows"] == "one":
                return prog.NewContinuousVariables(cols, name)
            count = rows[spec.metadata["rows"]]
            return np.array(
                [prog.NewContinuousVariables(cols, f"{name}{i}") for i in range(count)]
            ).reshape(count, cols)

        return StepVariables(**{spec.name: group(spec) for spec in fields(StepVariables)})

    def _add_bounds(self) -> None:
        plant, coords, V, prog = self.model.plant, self.model.coords, self.vars, self.prog
        q_lo, q_hi = plant.GetPositionLowerLimits(), plant.GetPositionUpperLimits()
        q_lo[:4], q_hi[:4] = -1.0, 1.0
        q_lo[4:7], q_hi[4:7] = -10.0, 10.0
        v_lo, v_hi = plant.GetVelocityLowerLimits(), plant.GetVelocityUpperLimits()
        v_lo[:6], v_hi[:6] = -20.0, 20.0
        u_hi = np.array([plant.get_joint_actuator(i).effort_limit()
                         for i in plant.GetJointActuatorIndices()])  # fmt: skip
        toe = coords.actuator_names.index(f"toe_{self.problem.stance}")
        u_lo, u_up = -np.ones(len(u_hi)), np.ones(len(u_hi))  # in units of the limits
        u_lo[toe] = u_up[toe] = 0.0  # the stance toe is passive
        for k in range(self.N):
            prog.AddBoundingBoxConstraint(q_lo, q_hi, V.q[k])
            prog.AddBoundingBoxConstraint(v_lo, v_hi, V.v[k])
            prog.AddBoundingBoxConstraint(u_lo, u_up, V.u[k])
        for n in range(len(self.node_phases)):
            prog.AddBoundingBoxConstraint(q_lo, q_hi, V.qc[n])
            prog.AddBoundingBoxConstraint(v_lo, v_hi, V.vc[n])
        for uc in V.uc:
            prog.AddBoundingBoxConstraint(u_lo, u_up, uc)
        prog.AddBoundingBoxConstraint(v_lo, v_hi, V.v_post)
        # toe points on the ground, the front one at x = 0: the world's origin pins the step,
        # which could otherwise slide along x at no cost (a flat direction of the Hessian)
        prog.AddBoundingBoxConstraint(np.zeros(3), np.zeros(3), V.p_stance[[0, 2, 4]])
        self.torque_limits = u_hi
        force, acc = FORCE_SCALE_N, ACCELERATION_SCALE
        self.units = {"u": u_hi, "uc": u_hi, "a": acc, "ac": acc, "lam": force, "lamc": force,
                      "impulse": IMPULSE_SCALE_NS}  # fmt: skip

    def to_physical(self, name: str, values):
        """Decision values of variable group ``name`` in SI units."""
        return np.asarray(values) * self.units.get(name, 1.0)

    def to_decision(self, name: str, values):
        """SI values of variable group ``name`` as decision values."""
        return np.asarray(values) / self.units.get(name, 1.0)

    # --- knots ---------------------------------------------------------------------------------
    def knot_function(self, x):
        """Residuals at one knot: dynamics, contact (acc, vel, pos), rods, unit quaternion,
        swing-foot height, foot distance, pelvis-to-stance distance, swing-foot pitch and, with
        ``GaitProblem.swing_pitch_rate``, its rate."""
        m = self.model
        q, v, a, u, lam, p_stance = split_vector(x, (m.nq, m.nv, m.nv, m.nu, NUM_LAMBDA, FOOT_ROWS))
        a, u, lam = a * ACCELERATION_SCALE, u * self.torque_limits, lam * FORCE_SCALE_N
        plant, context, ad = m.bind(q, v)
        mode = m.mode(m.stance, ad)
        phi, J, _ = mode.evaluate(context, with_bias=False)
        J = GradientMatrix(J)
        dynamics = (
            m.inverse_dynamics(plant, context, ad, a) - m.B @ u - J.tdot(lam)
        ) / FORCE_SCALE_N
        return np.concatenate(
            [
                dynamics,
                mode.constraint_acceleration(context, a),
                J.dot(v),
                phi[:FOOT_ROWS] - p_stance,
                phi[FOOT_ROWS:],
                [q[:4].dot(q[:4]) - 1.0],
                *self._task_rows(context, q)[0],
                [self._swing_foot_pitch(context, ad)],
                [self._foot_pitch_rate(context, ad, m.swing, v)] if self.problem.swing_pitch_rate
                else [],
            ]
        )

    def _knot_bounds(self, k: int):
        """Bounds of the knot residuals; rows implied by periodicity are left free.

        The impact's ``J_swing v_post = 0`` mirrored is ``J_stance v_0 = 0`` (knot 0's
        velocity rows), and the rod closures and quaternion norm at the last knot are knot
        0's mirrored; the swing toe points' heights at the first and last knot are the other
        end's stance toe points mirrored (on their treads, one step height apart); under the
        whole-swing pitch reading, the front toe point's height equals the rear one's wherever
        the pitch row holds
        (:meth:`_implied_swing_height_rows`). Imposing both would make the constraint Jacobian
        rank deficient where they are active, and the exact-Hessian solver's steps
        ill-conditioned.
        """
        p, nv, nl = self.problem, self.model.nv, NUM_LAMBDA
        n_eq = nv + 3 * nl + 1
        pitch_lo, pitch_hi = self._swing_pitch_bounds()
        floor = p.swing_floor_m
        lo = np.concatenate([np.zeros(n_eq), [floor, floor], [p.foot_distance_floor_m],
                             [p.pelvis_stance_distance_m[0]], [pitch_lo]])  # fmt: skip
        hi = np.concatenate([np.zeros(n_eq), [np.inf, np.inf], [np.inf],
                             [p.pelvis_stance_distance_m[1]], [pitch_hi]])  # fmt: skip
        swing_heights = [n_eq, n_eq + 1, n_eq + 4]  # and the foot's pitch
        if p.swing_pitch_rate:
            lo, hi = np.append(lo, pitch_lo), np.append(hi, pitch_hi)
            # at the swing's ends the rate is knot 0's lift-off rate (the impact's, mirrored)
            # and the last knot's touchdown velocity rows
            swing_heights.append(n_eq + 5)
        free = []
        if 0 < k < self.N - 1:
            free += self._implied_swing_height_rows(n_eq)
        if k == 0:
            free += list(range(nv + nl, nv + 2 * nl))  # J v
            free += swing_heights  # knot N-1's stance toe points mirrored: on the ground
        if k == self.N - 1:
            free += list(range(nv + 3 * nl - 2, n_eq))  # rods, quaternion norm
            free += swing_heights  # knot 0's stance toe points mirrored: on the ground
        lo[free], hi[free] = -np.inf, np.inf
        return lo, hi

    def _add_knot_constraints(self) -> None:
        V = self.vars
        self.knot_bindings = []
        for k in range(self.N):
            x = np.concatenate([V.q[k], V.v[k], V.a[k], V.u[k], V.lam[k], V.p_stance])
            # The first knot is the impact instant of the previous step: both feet on the
            # ground, so its swing-foot height and foot distance bounds still hold.
            lo, hi = self._knot_bounds(k)
            binding = self.prog.AddConstraint(
                self._timed(self.knot_function), lo, hi, x, description=f"{self.prefix}knot{k}"
            )
            self.jacobians[f"{self.prefix}knot{k}"] = self._timed(self.knot_jacobian)
            self.knot_bindings.append(binding)

    # --- midpoints -----------------------------------------------------------------------------
    def midpoint_function(self, x):
        """At a midpoint: dynamics, DIRCON's ``vhat = vc + J^T gam``, the swing toe points'
        height, the foot distance and the pelvis-to-stance distance (so that the interpolated
        motion keeps the knots' bounds between them)."""
        m = self.model
        qc, vc, ac, u0, u1, lamc, gam, vhat = split_vector(
            x, (m.nq, m.nv, m.nv, m.nu, m.nu, NUM_LAMBDA, NUM_LAMBDA, m.nv)
        )
        dynamics, J, tasks = self._node_rows(qc, vc, ac, (u0 + u1) / 2, lamc)
        return np.concatenate([dynamics, vc + J.tdot(gam) - vhat, tasks])

    def _node_rows(self, qc, vc, ac, u, lamc):
        """At an interior node (decision units): the scaled dynamics residual under torques
        ``u``, the stance constraints' Jacobian, and the task rows with the swing-foot pitch."""
        m = self.model
        ac, lamc, u = ac * ACCELERATION_SCALE, lamc * FORCE_SCALE_N, u * self.torque_limits
        plant, context, ad = m.bind(qc, vc)
        _, J, _ = m.mode(m.stance, ad).evaluate(context, with_bias=False)
        J = GradientMatrix(J)
        dynamics = (m.inverse_dynamics(plant, context, ad, ac) - m.B @ u
                    - J.tdot(lamc)) / FORCE_SCALE_N  # fmt: skip
        tasks = np.concatenate([*self._task_rows(context, qc)[0],
                                [self._swing_foot_pitch(context, ad)]])  # fmt: skip
        return dynamics, J, tasks

    def _node_bounds(self, leading: int) -> tuple[np.ndarray, np.ndarray]:
        """Bounds of an interior node's rows: ``leading`` equality rows (dynamics, and DIRCON's
        correction under Hermite-Simpson), then the task rows and the swing-foot pitch."""
        p = self.problem
        pitch_lo, pitch_hi = self._swing_pitch_bounds()
        floor = p.swing_floor_m
        lo = np.concatenate([np.zeros(leading), [floor, floor, p.foot_distance_floor_m],
                             [p.pelvis_stance_distance_m[0], pitch_lo]])  # fmt: skip
        hi = np.concatenate([np.zeros(leading), [np.inf] * 3,
                             [p.pelvis_stance_distance_m[1], pitch_hi]])  # fmt: skip
        implied = self._implied_swing_height_rows(leading)
        lo[implied], hi[implied] = -np.inf, np.inf
        return lo, hi

    def _interval_task_bounds(self, phases: int) -> tuple[np.ndarray, np.ndarray]:
        """Bounds of an interval's task rows at ``phases`` phases."""
        p = self.problem
        floor = p.swing_floor_m
        lo = np.tile([floor, floor, p.foot_distance_floor_m, p.pelvis_stance_distance_m[0]],
                     phases)  # fmt: skip
        hi = np.tile([np.inf, np.inf, np.inf, p.pelvis_stance_distance_m[1]], phases)
        return lo, hi

    def _phase_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Bounds of a Lobatto task configuration's rows (:meth:`phase_task_function`); the
        pitch and the stance toe points free without ``phase_bands``."""
        lo, hi = self._interval_task_bounds(1)
        pitch_lo, pitch_hi = self._swing_pitch_bounds()
        band = LOBATTO_PHASE_BAND if self.phase_bands else np.inf
        return (np.concatenate([lo, [pitch_lo - band], np.full(FOOT_ROWS, -band)]),
                np.concatenate([hi, [pitch_hi + band], np.full(FOOT_ROWS, band)]))

    def _state_jacobian(self, function, x):
        """Values and AutoDiff Jacobian of ``function`` in the leading state ``(q, v)`` of
        ``x`` only (the other variables passed as floats)."""
        nz = self.model.nq + self.model.nv
        state = InitializeAutoDiff(x[:nz]).ravel()
        y = function(np.concatenate([state, x[nz:].astype(object)]))
        G = np.zeros((len(y), len(x)))
        G[:, :nz] = ExtractGradient(y)
        return ExtractValue(y).ravel(), G

    def _mass_and_contact_jacobian(self, q, v):
        """M(q) and the stance constraints' J(q), in float."""
        m = self.model
        plant, context, _ = m.bind(q, v)
        _, J, _ = m.mode(m.stance, False).evaluate(context, with_bias=False)
        return plant.CalcMassMatrix(context), J

    def knot_jacobian(self, x):
        """:meth:`knot_function` and its Jacobian. Accelerations, torques, forces and the
        stance-point offsets enter it linearly, with coefficients M, B, J and I that depend
        on q alone: their columns are filled in closed form, and AutoDiff runs over (q, v)
        only (37 directions instead of 77)."""
        m, nq, nv, nu = self.model, self.model.nq, self.model.nv, self.model.nu
        value, G = self._state_jacobian(self.knot_function, x)
        M, J = self._mass_and_contact_jacobian(x[:nq], x[nq : nq + nv])
        a_col, u_col = nq + nv, nq + 2 * nv
        lam_col, p_col = u_col + nu, u_col + nu + NUM_LAMBDA
        G[:nv, a_col:u_col] = M * (ACCELERATION_SCALE / FORCE_SCALE_N)
        G[:nv, u_col:lam_col] = -m.B * (self.torque_limits / FORCE_SCALE_N)
        G[:nv, lam_col:p_col] = -J.T
        G[nv : nv + NUM_LAMBDA, a_col:u_col] = J * ACCELERATION_SCALE
        phi_row = nv + 2 * NUM_LAMBDA
        G[phi_row : phi_row + FOOT_ROWS, p_col:] = -np.eye(FOOT_ROWS)
        return value, G

    def midpoint_jacobian(self, x):
        """:meth:`midpoint_function` and its Jacobian (as :meth:`knot_jacobian`: AutoDiff
        over (qc, vc), the linear columns in closed form)."""
        m, nq, nv, nu = self.model, self.model.nq, self.model.nv, self.model.nu
        value, G = self._state_jacobian(self.midpoint_function, x)
        M, J = self._mass_and_contact_jacobian(x[:nq], x[nq : nq + nv])
        ac_col, u0_col = nq + nv, nq + 2 * nv
        lam_col = u0_col + 2 * nu
        gam_col, vhat_col = lam_col + NUM_LAMBDA, lam_col + 2 * NUM_LAMBDA
        G[:nv, ac_col:u0_col] = M * (ACCELERATION_SCALE / FORCE_SCALE_N)
        half_B = -m.B * (self.torque_limits / (2 * FORCE_SCALE_N))
        G[:nv, u0_col : u0_col + nu] = half_B
        G[:nv, u0_col + nu : lam_col] = half_B
        G[:nv, lam_col:gam_col] = -J.T
        G[nv : 2 * nv, gam_col:vhat_col] = J.T
        G[nv : 2 * nv, vhat_col:] = -np.eye(nv)
        return value, G

    def quaternion_collocation_function(self, x, h: float):
        """Hermite-Simpson for the pelvis quaternion on one interval (7 residuals).

        ``x`` = (quat0, omega0, quat1, omega1, quat_mid, omega_hat): the midpoint quaternion
        is the normalized cubic-Hermite midpoint (4 rows); the cubic's midpoint rate, as an
        angular velocity in W (``2 rate (x) conj(quat_mid)``), equals the midpoint's
        DIRCON-corrected angular velocity (3 rows, rad/s). Only the rate's three tangent
        directions are matched: its fourth, radial one would restate the knots' unit norms
        and make the constraint Jacobian nearly rank deficient. ``h``: the interval's length.
        """
        q0, w0, q1, w1, qc, wc = split_vector(x, (4, 3, 4, 3, 4, 3))
        rate0, rate1 = quaternion_rate(q0, w0), quaternion_rate(q1, w1)
        interp = (q0 + q1) / 2 + h / 8 * (rate0 - rate1)
        rate = -3 / (2 * h) * (q0 - q1) - (rate0 + rate1) / 4
        return np.concatenate([qc - interp / np.sqrt(interp.dot(interp)),
                               angular_velocity_W(qc, rate) - wc * qc.dot(qc)])  # fmt: skip

    def _add_midpoint_constraints(self) -> None:
        V, prog, m = self.vars, self.prog, self.model
        self.midpoint_bindings = []
        self.interval_bindings = []
        for j in range(self.N - 1):
            k0, k1, h = j, j + 1, float(self.hs[j])
            q0, q1, v0, v1 = V.q[k0], V.q[k1], V.v[k0], V.v[k1]
            a0, a1, ac = (ACCELERATION_SCALE * x for x in (V.a[k0], V.a[k1], V.ac[j]))
            # Hermite-Simpson midpoint state: linear parts as linear constraints.
            prog.AddLinearEqualityConstraint(
                V.vc[j] - ((v0 + v1) / 2 + h / 8 * (a0 - a1)), np.zeros(m.nv)
            )
            prog.AddLinearEqualityConstraint(
                ac - (-3 / (2 * h) * (v0 - v1) - (a0 + a1) / 4), np.zeros(m.nv)
            )
            prog.AddLinearEqualityConstraint(
                V.qc[j][4:] - ((q0[4:] + q1[4:]) / 2 + h / 8 * (v0[3:] - v1[3:])),
                np.zeros(m.nq - 4),
            )
            prog.AddLinearEqualityConstraint(
                -3 / (2 * h) * (q0[4:] - q1[4:]) - (v0[3:] + v1[3:]) / 4 - V.vhat[j][3:],
                np.zeros(m.nq - 4),
            )
            # Quaternion part: interpolate, normalize, and match the rate.
            self.prog.AddConstraint(
                self._timed(partial(self.quaternion_collocation_function, h=h)), np.zeros(7),
                np.zeros(7),
                np.concatenate([q0[:4], v0[:3], q1[:4], v1[:3], V.qc[j][:4], V.vhat[j][:3]]),
                description=f"{self.prefix}quat{j}",
            )  # fmt: skip
            x = np.concatenate([V.qc[j], V.vc[j], V.ac[j], V.u[k0], V.u[k1], V.lamc[j],
                                V.gam[j], V.vhat[j]])  # fmt: skip
            lo, hi = self._node_bounds(2 * m.nv)
            self._add_interval_joint_limits(q0, q1, v0, v1, a0, a1, h)
            task_lo, task_hi = self._interval_task_bounds(len(INTERVAL_TASK_PHASES))
            self.interval_bindings.append(prog.AddConstraint(
                self._timed(partial(self.interval_task_function, h=h)), task_lo, task_hi,
                np.concatenate([q0, v0, q1, v1]), description=f"{self.prefix}interval{j}",
            ))  # fmt: skip
            jacobian = partial(self.interval_task_jacobian, h=h)
            self.jacobians[f"{self.prefix}interval{j}"] = self._timed(jacobian)
            binding = prog.AddConstraint(
                self._timed(self.midpoint_function), lo, hi, x, description=f"{self.prefix}mid{j}"
            )
            self.jacobians[f"{self.prefix}mid{j}"] = self._timed(self.midpoint_jacobian)
            self.midpoint_bindings.append(binding)

    # --- Lobatto nodes -------------------------------------------------------------------------
    def node_function(self, x):
        """At a Lobatto node: dynamics under the node's own torques, the swing toe points'
        height, the foot distance, the pelvis-to-stance distance and the swing-foot pitch;
        ``x`` = (qc, vc, ac, uc, lamc)."""
        m = self.model
        dynamics, _, tasks = self._node_rows(*split_vector(x, (m.nq, m.nv, m.nv, m.nu,
                                                               NUM_LAMBDA)))  # fmt: skip
        return np.concatenate([dynamics, tasks])

    @staticmethod
    def node_quaternion_function(x, h: float, s: float):
        """The pelvis rotation at a Lobatto node against its interval's quintic (10 residuals):
        the node's quaternion against the normalized quintic's (4), its angular velocity
        (3, rad/s) and acceleration (3, in units of :data:`ACCELERATION_SCALE`).

        ``x`` = (quat0, omega0, alpha0, quat1, omega1, alpha1, quat, omega, alpha) of the two
        knots and the node, accelerations in decision units; ``h``: the interval's length
        (s), ``s``: the node's phase.
        """
        q, v, a = _rotation_quintic(x[:20], h, s)
        qc, wc, alc = split_vector(x[20:], (4, 3, 3))
        return np.concatenate([qc - q, wc - v, alc - a / ACCELERATION_SCALE])

    @staticmethod
    def phase_quaternion_function(x, h: float, s: float):
        """A task configuration's quaternion against its interval's normalized quintic (4
        residuals); ``x`` = (quat0, omega0, alpha0, quat1, omega1, alpha1, quat) of the two
        knots and the configuration, as in :meth:`node_quaternion_function`."""
        return x[20:] - _rotation_quintic(x[:20], h, s)[0]

    def task_configurations(self, q, v, a) -> np.ndarray:
        """The Lobatto task configurations (rows of ``qp``, shape (phases, nq)) on the
        quintics of the knots' positions ``q``, velocities ``v`` and accelerations ``a``
        (SI), as their constraints define them; none under Hermite-Simpson."""
        rows = [quintic_state(q[j], v[j], a[j], q[j + 1], v[j + 1], a[j + 1], self.hs[j], s)[0]
                for j, s in self.task_phases]  # fmt: skip
        return np.array(rows).reshape(-1, self.model.nq)

    def phase_task_function(self, x):
        """At a Lobatto task configuration: the swing toe points' heights, the foot distance
        and the pelvis-to-stance distance (m), the swing-foot pitch (rad) and the stance toe
        points' offsets from their footholds (m); ``x`` = (q, p_stance)."""
        m = self.model
        q, p_stance = split_vector(x, (m.nq, FOOT_ROWS))
        ad = x.dtype == object
        _, context, _ = m.bind(q, np.zeros(m.nv, dtype=q.dtype))
        stance = m.mode(m.stance, ad).kin.contact_points_W(context, m.stance)
        return np.concatenate([*self._task_rows(context, q)[0],
                               [self._swing_foot_pitch(context, ad)],
                               stance.T.reshape(-1)[POINT_ROWS] - p_stance])  # fmt: skip

    def _add_lobatto_constraints(self) -> None:
        V, prog, m = self.vars, self.prog, self.model
        self.midpoint_bindings, self.interval_bindings = [], []
        lo, hi = self._node_bounds(m.nv)
        acc = ACCELERATION_SCALE
        for n, (j, s) in enumerate(self.node_phases):
            h, k0, k1 = float(self.hs[j]), j, j + 1
            # the quintic of the pelvis position and the joints: linear in the knots
            c = self._quintic_coefficients(k0, k1, h, slice(4, None), slice(3, None))
            H, dH, ddH = quintic_basis(s)
            prog.AddLinearEqualityConstraint(V.qc[n][4:] - sum(H[i] * c[i] for i in range(6)),
                                             np.zeros(m.nq - 4))  # fmt: skip
            prog.AddLinearEqualityConstraint(
                V.vc[n][3:] - sum(dH[i] * c[i] for i in range(6)) / h, np.zeros(m.nv - 3))
            prog.AddLinearEqualityConstraint(
                acc * V.ac[n][3:] - sum(ddH[i] * c[i] for i in range(6)) / (h * h),
                np.zeros(m.nv - 3))  # fmt: skip
            rotation = np.concatenate([V.q[k0][:4], V.v[k0][:3], V.a[k0][:3], V.q[k1][:4],
                                       V.v[k1][:3], V.a[k1][:3], V.qc[n][:4], V.vc[n][:3],
                                       V.ac[n][:3]])  # fmt: skip
            prog.AddConstraint(
                self._timed(partial(self.node_quaternion_function, h=h, s=s)), np.zeros(10),
                np.zeros(10), rotation, description=f"{self.prefix}lquat{n}",
            )  # fmt: skip
            x = np.concatenate([V.qc[n], V.vc[n], V.ac[n], V.uc[n], V.lamc[n]])
            self.midpoint_bindings.append(prog.AddConstraint(
                self._timed(self.node_function), lo, hi, x, description=f"{self.prefix}node{n}"))
        task_lo, task_hi = self._phase_bounds()
        plant = m.plant
        q_lo, q_hi = plant.GetPositionLowerLimits()[7:], plant.GetPositionUpperLimits()[7:]
        v_lo, v_hi = plant.GetVelocityLowerLimits()[6:], plant.GetVelocityUpperLimits()[6:]
        for n, (j, s) in enumerate(self.task_phases):
            # the task configuration on the quintic (as a node's), its rows on it alone
            h, qp = float(self.hs[j]), V.qp[n]
            c = self._quintic_coefficients(j, j + 1, h, slice(4, None), slice(3, None))
            H, dH, _ = quintic_basis(s)
            prog.AddLinearEqualityConstraint(qp[4:] - sum(H[i] * c[i] for i in range(6)),
                                             np.zeros(m.nq - 4))  # fmt: skip
            rotation = np.concatenate([V.q[j][:4], V.v[j][:3], V.a[j][:3], V.q[j + 1][:4],
                                       V.v[j + 1][:3], V.a[j + 1][:3], qp[:4]])  # fmt: skip
            prog.AddConstraint(
                self._timed(partial(self.phase_quaternion_function, h=h, s=s)), np.zeros(4),
                np.zeros(4), rotation, description=f"{self.prefix}pquat{n}",
            )  # fmt: skip
            self.interval_bindings.append(prog.AddConstraint(
                self._timed(self.phase_task_function), task_lo, task_hi,
                np.concatenate([qp, V.p_stance]), description=f"{self.prefix}phase{n}",
            ))  # fmt: skip
            prog.AddBoundingBoxConstraint(q_lo, q_hi, qp[7:])
            # joint speeds on the quintic: linear in the knots
            prog.AddLinearConstraint(sum(dH[i] * c[i][3:] for i in range(6)) / h, v_lo, v_hi)

    def _quintic_coefficients(self, k0: int, k1: int, h: float, q_part: slice, v_part: slice):
        """The quintic's coefficient vectors ``(x0, h xdot0, h^2 xddot0, x1, h xdot1,
        h^2 xddot1)`` (expressions) of the coordinates ``q_part`` whose rates are the velocities
        ``v_part`` (the pelvis position and the joints: ``qdot = v``)."""
        V, acc = self.vars, ACCELERATION_SCALE
        return (V.q[k0][q_part], h * V.v[k0][v_part], h * h * acc * V.a[k0][v_part],
                V.q[k1][q_part], h * V.v[k1][v_part], h * h * acc * V.a[k1][v_part])

    @staticmethod
    def hermite_weights(h: float):
        """(h00, h10 h, h01, h11 h) of the cubic of an interval of length ``h`` at each of
        :data:`INTERVAL_TASK_PHASES`."""
        return [(h00, h10 * h, h01, h11 * h)
                for h00, h10, h01, h11 in map(hermite_basis, INTERVAL_TASK_PHASES)]  # fmt: skip

    def _task_rows(self, context, q):
        """Swing toe points' heights, foot distance and pelvis-to-stance distance at the
        configuration set in ``context`` (its pelvis position ``q[4:7]``), as a list of row
        arrays, with the feet's horizontal gap and the pelvis-to-stance vector (m)."""
        m = self.model
        kin = m.mode(m.stance, q.dtype == object).kin
        swing_points = kin.contact_points_W(context, m.swing)
        stance_points = kin.contact_points_W(context, m.stance)
        stance_mid = stance_points.sum(axis=1) / 2
        gap = (swing_points.sum(axis=1) / 2 - stance_mid)[:2]
        pelvis = q[4:7] - stance_mid
        rows = [swing_points[2], [np.sqrt(gap.dot(gap))], [np.sqrt(pelvis.dot(pelvis))]]
        return rows, gap, pelvis

    def _swing_foot_pitch(self, context, ad: bool):
        """Absolute pitch (rad, positive toe down) of the swing foot's sole line."""
        m = self.model
        front, rear = m.mode(m.stance, ad).kin.contact_points_W(context, m.swing).T
        d = front - rear
        return -np.arctan2(d[2], np.sqrt(d[0] * d[0] + d[1] * d[1]))

    def _foot_pitch_rate(self, context, ad: bool, side: str, v):
        """Rate (rad/s) of the absolute pitch of ``side``'s sole line at velocity ``v``."""
        kin = self.model.mode(side, ad).kin
        front, rear = kin.contact_points_W(context, side).T
        rates = GradientMatrix(kin.contact_jacobian_v(context, side)).dot(v)
        d, dd = front - rear, rates[:3] - rates[3:]
        r2 = d[0] * d[0] + d[1] * d[1]
        r = np.sqrt(r2)
        return -(r * dd[2] - d[2] * (d[0] * dd[0] + d[1] * dd[1]) / r) / (r2 + d[2] * d[2])

    def _implied_swing_height_rows(self, first: int) -> list[int]:
        """The front swing toe point's height row (index ``first``, the rear one's follows) where
        a zero-pitch row sits beside it: a level sole puts both points at one height, so the
        rear point's ``>= 0`` covers it; with the foot still on the ground, the three rows
        would be active with rank two."""
        return [first] if self.problem.swing_foot_pitch == "whole_swing" else []

    def _swing_pitch_bounds(self) -> tuple[float, float]:
        """Bounds of the swing-foot pitch rows: 0 under the whole-swing reading of the
        paper's table, free under the touchdown-only one (the touchdown itself holds the
        foot flat: both toe points land at height 0)."""
        if self.problem.swing_foot_pitch == "whole_swing":
            return 0.0, 0.0
        return -np.inf, np.inf

    def interval_task_function(self, x, h: float | None = None):
        """Swing toe points' heights, foot distance and pelvis-to-stance distance (m) on the
        Hermite cubic of an interval of length ``h`` (the first interval's if None) at
        :data:`INTERVAL_TASK_PHASES`; ``x`` = (q0, v0, q1, v1)."""
        m = self.model
        q0, v0, q1, v1 = split_vector(x, (m.nq, m.nv, m.nq, m.nv))
        qdot0, qdot1 = position_rate(q0, v0), position_rate(q1, v1)
        rows = []
        for w00, w10, w01, w11 in self.hermite_weights(self.hs[0] if h is None else h):
            q = w00 * q0 + w10 * qdot0 + w01 * q1 + w11 * qdot1
            q = np.concatenate([normalized(q[:4]), q[4:]])
            _, context, _ = m.bind(q, np.zeros(m.nv, dtype=q.dtype))
            rows += self._task_rows(context, q)[0]
        return np.concatenate(rows)

    def interval_task_jacobian(self, x, h: float):
        """:meth:`interval_task_function` and its Jacobian, without AutoDiff: the chain rule
        through the Hermite interpolation, the quaternion normalization and the toe points'
        position Jacobians (``JacobianWrtVariable.kQDot``) of the float plant."""
        m, nq, nv = self.model, self.model.nq, self.model.nv
        q0, v0, q1, v1 = split_vector(x, (nq, nv, nq, nv))
        # d(qdot)/d(q, v) of position_rate: the quaternion rate is bilinear in (quat, omega)
        rate_jacobians = [_position_rate_jacobian(q, v) for q, v in ((q0, v0), (q1, v1))]
        qdot0, qdot1 = position_rate(q0, v0), position_rate(q1, v1)
        kin = m.mode(m.stance, False).kin
        plant, values, blocks = m.plant, [], []
        for w00, w10, w01, w11 in self.hermite_weights(h):
            p = w00 * q0 + w10 * qdot0 + w01 * q1 + w11 * qdot1
            # dp/dx, x = (q0, v0, q1, v1)
            dp = np.hstack([w00 * np.eye(nq) + w10 * rate_jacobians[0][0],
                            w10 * rate_jacobians[0][1],
                            w01 * np.eye(nq) + w11 * rate_jacobians[1][0],
                            w11 * rate_jacobians[1][1]])  # fmt: skip
            norm = np.sqrt(p[:4].dot(p[:4]))
            unit = p[:4] / norm
            dp[:4] = (np.eye(4) - np.outer(unit, unit)) / norm @ dp[:4]
            q = np.concatenate([p[:4] / norm, p[4:]])
            _, context, _ = m.bind(q, np.zeros(nv))
            rows, gap, pelvis = self._task_rows(context, q)
            J_swing, J_stance = (
                plant.CalcJacobianTranslationalVelocity(
                    context, JacobianWrtVariable.kQDot, kin.toe[side], kin.contact_points_toe,
                    kin.world, kin.world,
                ).reshape(2, 3, nq)
                for side in (m.swing, m.stance)
            )  # fmt: skip
            stance_mid = J_stance.sum(axis=0) / 2
            gap_J = (J_swing.sum(axis=0) / 2 - stance_mid)[:2]
            pelvis_J = -stance_mid
            pelvis_J[:, 4:7] += np.eye(3)
            G = np.vstack([J_swing[:, 2], gap @ gap_J / rows[1][0],
                           pelvis @ pelvis_J / rows[2][0]])  # fmt: skip
            values += rows
            blocks.append(G @ dp)
        return np.concatenate(values), np.vstack(blocks)

    def _add_interval_joint_limits(self, q0, q1, v0, v1, a0, a1, h: float) -> None:
        """Joint position and speed limits on the interval's Hermite cubics at
        :data:`INTERVAL_LIMIT_PHASES`.

        Knots and midpoints are bounded by the variables' bounds; the cubics between them can
        still overshoot a limit the gait rides on. Their values at phase s are linear in the
        knots' (q, v) and (v, a) (joint rates are joint velocities), so these are linear
        constraints. ``a0``, ``a1`` are the knots' accelerations in SI units (expressions),
        ``h`` the interval's length.
        """
        plant = self.model.plant
        lo, hi = plant.GetPositionLowerLimits()[7:], plant.GetPositionUpperLimits()[7:]
        v_lo, v_hi = plant.GetVelocityLowerLimits()[6:], plant.GetVelocityUpperLimits()[6:]
        for s in INTERVAL_LIMIT_PHASES:
            h00, h10, h01, h11 = hermite_basis(s)
            q = h00 * q0[7:] + h10 * h * v0[6:] + h01 * q1[7:] + h11 * h * v1[6:]
            self.prog.AddLinearConstraint(q, lo, hi)
            v = h00 * v0[6:] + h10 * h * a0[6:] + h01 * v1[6:] + h11 * h * a1[6:]
            self.prog.AddLinearConstraint(v, v_lo, v_hi)

    # --- impact and periodicity ----------------------------------------------------------------
    def impact_function(self, x):
        """Plastic touchdown of the swing foot at the last knot.

        Residuals: ``M (v_post - v) - J_sw^T impulse`` (18), ``J_sw v_post`` (7), the swing
        toe points' height (2) and their pre-impact velocity (front xyz, rear xyz); with
        ``GaitProblem.lift_off_pitch_rate``, also the stance foot's pitch rate after the impact
        (rad/s): the rate at which it lifts off, knot 0's swing foot mirrored; under Lobatto
        collocation, also the swing foot's pitch rate before it (rad/s): a pitch held at 0
        through the swing lands at rate 0, and the last interval's quintic has room between
        its four zeros to bend where the rate is left free (:meth:`_add_impact_and_periodicity`).
        """
        m = self.model
        q, v, v_post, impulse = split_vector(x, (m.nq, m.nv, m.nv, NUM_LAMBDA))
        impulse = impulse * IMPULSE_SCALE_NS
        plant, context, ad = m.bind(q, v)
        mode = m.mode(m.swing, ad)
        phi, J, _ = mode.evaluate(context, with_bias=False)
        M = plant.CalcMassMatrix(context)
        points = mode.kin.contact_points_W(context, m.swing)
        J_points = mode.kin.contact_jacobian_v(context, m.swing)
        lift_off = []
        if self.problem.lift_off_pitch_rate:
            lift_off = [self._foot_pitch_rate(context, ad, m.stance, v_post)]
        if self.lobatto:
            lift_off.append(self._foot_pitch_rate(context, ad, m.swing, v))
        return np.concatenate(
            [
                (M @ (v_post - v) - J.T @ impulse) / IMPULSE_SCALE_NS,
                J @ v_post,
                points[2],
                J_points @ v,
                lift_off,
            ]
        )

    def _add_impact_and_periodicity(self) -> None:
        V, m, prog, p = self.vars, self.model, self.prog, self.problem
        vz_lo, vz_hi = p.impact_vz_range_mps
        # The touchdown heights are implied by knot 0's stance points mirrored: left free.
        # So is the rear point's x velocity: a rigid foot flat on the ground, its front point
        # still in x and y and its rear point still in y, cannot move its rear point in x.
        free = [-np.inf, -np.inf]
        lo = np.concatenate([np.zeros(m.nv + NUM_LAMBDA), free,
                             [0, 0, vz_lo, -np.inf, 0, vz_lo]])  # fmt: skip
        hi = np.concatenate([np.zeros(m.nv + NUM_LAMBDA), np.negative(free),
                             [0, 0, vz_hi, np.inf, 0, vz_hi]])  # fmt: skip
        rate_lo, rate_hi = self._swing_pitch_bounds()
        if p.lift_off_pitch_rate:
            lo, hi = np.append(lo, rate_lo), np.append(hi, rate_hi)
        if self.lobatto:
            # the touchdown rate; held at 0, it makes the flat foot's rear point land as fast
            # as its front one, whose speed bounds then cover the rear point's
            lo, hi = np.append(lo, rate_lo), np.append(hi, rate_hi)
            if p.swing_foot_pitch == "whole_swing":
                rear_vz = m.nv + NUM_LAMBDA + 2 + 5
                lo[rear_vz], hi[rear_vz] = -np.inf, np.inf
        x = np.concatenate([V.q[-1], V.v[-1], V.v_post, V.impulse])
        self.impact_binding = prog.AddConstraint(self._timed(self.impact_function), lo, hi, x,
                                                 description=f"{self.prefix}impact")  # fmt: skip
        self.periodicity_bindings = []
        if self.periodic:
            # q0 = mirror(qN) shifted back by one step: x advances by speed * step time, z by
            # the step height.
            self.periodicity_bindings = add_step_coupling(self, self)

    def end_state(self):
        """The step's final configuration and post-impact velocity (decision variables)."""
        return self.vars.q[-1], self.vars.v_post

    def start_state(self):
        """The step's initial configuration and velocity (decision variables)."""
        return self.vars.q[0], self.vars.v[0]

    # --- task constraints ----------------------------------------------------------------------
    def _swing_points(self, q):
        """Swing toe points (3 x 2, m, step frame) at configuration ``q``."""
        m = self.model
        plant, context, ad = m.bind(q, np.zeros(m.nv, dtype=q.dtype))
        return m.mode(m.swing, ad).kin.contact_points_W(context, m.swing)

    def clearance_function(self, q):
        """Swing toe points' height (m) at mid-step."""
        return self._swing_points(q)[2]

    def edge_function(self, q):
        """Swing toe points' x (m, step frame) and height (m): ``[x_front, x_rear, z_front,
        z_rear]``, at a configuration."""
        points = self._swing_points(q)
        return np.concatenate([points[0], points[2]])

    def _add_edge_constraints(self) -> None:
        """The stair edge's rows (:attr:`~optimize.config.GaitProblem.edge_x_m`) at every
        interior knot and Lobatto node; the swing's end knots are the treads' footholds."""
        V, p = self.vars, self.problem
        self.edge_bindings = []
        if p.edge_x_m is None:
            return
        points = [(self.times[k], V.q[k]) for k in range(1, self.N - 1)]
        if self.lobatto:
            points += [(t, V.qc[i]) for i, t in enumerate(self.node_times)]
        for i, (t, q) in enumerate(sorted(points, key=lambda item: item[0])):
            lo, hi = stair_edge_bounds(p, t / p.step_time_s)
            self.edge_bindings.append(self.prog.AddConstraint(
                self._timed(self.edge_function), lo, hi, q,
                description=f"{self.prefix}edge{i}"))  # fmt: skip

    def _mid_step_q(self):
        return self.vars.q[self.N // 2] if self.N % 2 else self.vars.qc[self.N // 2 - 1]

    def _add_task_constraints(self) -> None:
        V, p, prog = self.vars, self.problem, self.prog
        self.clearance_binding = prog.AddConstraint(
            self._timed(self.clearance_function), [p.mid_step_floor_m] * 2, [np.inf] * 2,
            self._mid_step_q(), description=f"{self.prefix}clearance",
        )  # fmt: skip
        mu = p.friction_coefficient
        # dimensionless: the cones are scale-free. Between the knots, Hermite-Simpson's forces
        # are the quadratics of force_basis, held in the cones at INTERVAL_FORCE_PHASES too;
        # Lobatto's are cubics, held in them whole by their inner Bezier control points (the
        # nodes' values lie in their hull)
        if self.lobatto:
            forces = [*V.lam, *[sum(w * f for w, f in zip(weights, (V.lam[j], V.lamc[2 * j],
                                                                    V.lamc[2 * j + 1],
                                                                    V.lam[j + 1]), strict=True))
                                for j in range(self.N - 1)
                                for weights in bezier_control_weights()]]  # fmt: skip
        else:
            forces = [*V.lam, *V.lamc, *[b0 * V.lam[j] + bc * V.lamc[j] + b1 * V.lam[j + 1]
                                         for j in range(self.N - 1) for b0, bc, b1 in
                                         map(force_basis, INTERVAL_FORCE_PHASES)]]  # fmt: skip
        forces.append(V.impulse)
        for f in forces:
            # front point: full cone; rear point: y only (its x is not a constraint direction)
            cone = f[0] * f[0] + f[1] * f[1] - mu * mu * f[2] * f[2]
            prog.AddQuadraticConstraint(cone, -np.inf, 0.0, INDEFINITE)
            prog.AddLinearConstraint(f[2] >= 0)
            prog.AddLinearConstraint(f[4] >= 0)
            prog.AddLinearConstraint(f[3] <= mu * f[4])
            prog.AddLinearConstraint(-f[3] <= mu * f[4])
        # average torso yaw 0 (the cost's quadrature over knots and nodes)
        quats = np.concatenate([V.q[:, :4].ravel(), V.qc[:, :4].ravel()])
        prog.AddConstraint(self._timed(self.yaw_sum_function), [0.0], [0.0], quats,
                           description=f"{self.prefix}average_yaw")  # fmt: skip

    def yaw_sum_function(self, quats):
        """Quadrature sum of the torso yaw (rad s) over the step (:meth:`_quadrature_weights`);
        ``quats`` = knots', nodes'."""
        knots, mids = quats[: 4 * self.N].reshape(-1, 4), quats[4 * self.N :].reshape(-1, 4)
        yaw = [roll_pitch_yaw_homogeneous(*quat)[2] for quat in (*knots, *mids)]
        weights = self._quadrature_weights()
        return np.array([np.dot(weights, yaw)])

    def _quadrature_weights(self) -> np.ndarray:
        """Weights (s) of the knots then the nodes in the step's quadrature (sum = T):
        Simpson's rule, or the four-point Lobatto rule (:data:`LOBATTO_WEIGHTS`)."""
        edge, inner = (LOBATTO_WEIGHTS[0], LOBATTO_WEIGHTS[1:3]) if self.lobatto else (1 / 6,
                                                                                       (4 / 6,))
        knots = np.zeros(self.N)
        knots[:-1] += edge * self.hs
        knots[1:] += edge * self.hs
        nodes = np.array([inner[i % len(inner)] * self.hs[j]
                          for i, (j, _) in enumerate(self.node_phases)])  # fmt: skip
        return np.concatenate([knots, nodes])

    # --- cost ----------------------------------------------------------------------------------
    def posture_function(self, x):
        """c (roll^2 + pitch^2 + hip roll and yaw^2) at one instant, times COST_SCALE.

        ``x`` = (pelvis quaternion, the four posture joints of :data:`POSTURE_JOINTS`).
        """
        roll, pitch, _ = roll_pitch_yaw_homogeneous(*x[:4])
        posture = posture_integrand(roll, pitch, x[4:], weight=self.problem.posture_weight)
        return np.array([COST_SCALE * posture])

    def cost_terms(self, x) -> dict[str, float]:
        """The paper's cost of decision vector ``x`` by term (N^2 m^2 s), unscaled."""
        prog = self.prog
        torque = prog.EvalBinding(self.torque_cost, x)[0] / COST_SCALE
        posture = sum(prog.EvalBinding(b, x)[0] for b in self.posture_costs) / COST_SCALE
        return {"total": float(torque + posture), "torque": float(torque),
                "posture": float(posture)}  # fmt: skip

    def _add_cost(self) -> None:
        V, coords = self.vars, self.model.coords
        torque = 0
        for j, h in enumerate(self.hs):
            u0, u1 = V.u[j] * self.torque_limits, V.u[j + 1] * self.torque_limits
            if self.lobatto:
                inner = (V.uc[2 * j] * self.torque_limits, V.uc[2 * j + 1] * self.torque_limits)
                us = (u0, *inner, u1)
                torque += h * sum(w * torque_integrand(u)
                                  for w, u in zip(LOBATTO_WEIGHTS, us, strict=True))  # fmt: skip
                continue
            uc = (u0 + u1) / 2
            torque += (
                h / 6 * (torque_integrand(u0) + 4 * torque_integrand(uc) + torque_integrand(u1))
            )
        self.torque_cost = self.prog.AddQuadraticCost(COST_SCALE * torque)
        # the quadrature on the posture term: one weighted cost per knot and node
        hips = [coords.q_index(n) for n in POSTURE_JOINTS]
        self.posture_costs = []
        self.posture_weights = self._quadrature_weights()
        """Quadrature weight (s) of each posture cost, knots then nodes."""
        for i, (q, weight) in enumerate(zip([*V.q, *V.qc], self.posture_weights, strict=True)):
            binding = self.prog.AddCost(
                self._timed(lambda x, w=weight: w * self.posture_function(x)[0]),
                np.concatenate([q[:4], q[hips]]),
            )
            binding.evaluator().set_description(f"{self.prefix}posture{i}")
            self.posture_costs.append(binding)
