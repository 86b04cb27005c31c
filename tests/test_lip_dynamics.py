"""Inverse dynamics of the full-model LIP playback: equation, physics checks, rates, metrics."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from cassie_model.coordinates import CassieCoordinates
from cassie_model.cost import DEFAULT_POSTURE_WEIGHT
from cassie_model.parameters import GRAVITY_MPS2
from planning.lip.dynamics import (
    FRICTION_EXCEEDED,
    PULLING_CONTACT,
    TORQUE_LIMIT_EXCEEDED,
    DynamicEvaluation,
    DynamicsConfig,
    LimitViolation,
    StanceInverseDynamics,
    evaluate_dynamics,
    phase_rates,
)
from planning.lip.pattern import generate_plan
from planning.lip.playback import PhasePlayback, play_back
from planning.lip.report import dynamics_report
from planning.lip.scenario import load_scenario, resolve_scenario_path


@pytest.fixture(scope="module")
def straight(fixed_plant):
    plan = generate_plan(load_scenario(path=resolve_scenario_path(spec="straight")))
    playback = play_back(plan, plant=fixed_plant)
    return plan, playback, evaluate_dynamics(plan, playback, plant=fixed_plant)


def _state_at(plant, playback, phase_number: int, sample: int):
    """Context at one sample of one phase, with ``vdot`` and the stance side."""
    phase = playback.phases[phase_number]
    v, vdot = phase_rates(plant, phase)
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, phase.q[sample])
    plant.SetVelocities(context, v[sample])
    return context, vdot[sample], phase.stance_side


def _damping_forces(plant, v):
    """-damping * v per joint velocity, from the joints' damping coefficients."""
    tau = np.zeros(plant.num_velocities())
    for index in plant.GetJointIndices():
        joint = plant.get_joint(index)
        start, count = joint.velocity_start(), joint.num_velocities()
        tau[start : start + count] = -joint.default_damping_vector() * v[start : start + count]
    return tau


@pytest.mark.parametrize("phase_number, sample", [(1, 0), (2, 40), (3, 80)])
def test_solution_satisfies_the_equation_recomputed_with_mass_matrix(
    fixed_plant, straight, phase_number, sample
):
    _, playback, _ = straight
    plant = fixed_plant
    context, vdot, side = _state_at(plant, playback, phase_number, sample)
    solver = StanceInverseDynamics(plant, DynamicsConfig())
    solution = solver.solve(context, vdot, side)
    v = plant.GetVelocities(context)
    left = (
        plant.CalcMassMatrix(context) @ vdot
        + plant.CalcBiasTerm(context)
        - plant.CalcGravityGeneralizedForces(context)
        - _damping_forces(plant, v)
    )
    lam = np.concatenate([solution.toe_forces_N.ravel(), solution.rod_forces_N])
    right = (
        plant.MakeActuationMatrix() @ solution.u_Nm
        + solver.constraint_jacobian(context, side).T @ lam
    )
    residual = right - left
    # Joint rows: exact to round-off (|left| is up to ~100 N m).
    np.testing.assert_allclose(residual[solver.joint_rows], 0.0, atol=1e-8)
    # Base rows: the stated residual, moved from the pelvis origin to the sole midpoint.
    base = solver.base_wrench_to_sole(context, side) @ residual[solver.base_rows]
    np.testing.assert_allclose(base, solution.base_residual, atol=1e-8)
    # ... a pure moment (no force) about the sole line, the one wrench a line foot lacks.
    np.testing.assert_allclose(base[3:], 0.0, atol=1e-8)
    front, rear = solver.kin.contact_points_W(context, side).T
    sole = (front - rear) / np.linalg.norm(front - rear)
    np.testing.assert_allclose(np.cross(base[:3], sole), 0.0, atol=1e-8)
    # The along-sole force is shared equally by the two toe points.
    assert (solution.toe_forces_N[0] - solution.toe_forces_N[1]) @ sole == pytest.approx(
        0.0, abs=1e-8
    )


def test_contact_force_is_the_lip_force(fixed_plant, straight):
    """Newton on the whole robot: sum f = m (a_com - g); the LIP gives a_com = g/zc (c - p)."""
    plan, playback, evaluation = straight
    mass = fixed_plant.CalcTotalMass(fixed_plant.CreateDefaultContext())
    zc = plan.scenario.pendulum.com_height_m
    expected = []
    for phase in playback.phases:
        for time_s in phase.times_s:
            lip = plan.phases[phase.phase_index]
            com = lip.com_state(time_s - lip.start_time_s)[0]
            stance = plan.footsteps[phase.phase_index].position_m
            accel = np.array([*(GRAVITY_MPS2 / zc) * (com[:2] - stance[:2]), 0.0])
            expected.append(mass * (accel + [0.0, 0.0, GRAVITY_MPS2]))
    total = evaluation.toe_forces_N.sum(axis=1)
    # Spline-derivative error at 200 Hz: below 0.05 N of ~327 N, phase ends included.
    np.testing.assert_allclose(total, np.array(expected), atol=0.05)
    assert evaluation.com_velocity_error_max_mps <= 1e-5


def test_phase_rates_recover_a_known_motion(fixed_plant):
    """Pelvis yaw accelerating, pelvis moving, joints as sines: v and vdot from the spline."""
    plant = fixed_plant
    coords = CassieCoordinates(plant)
    times = np.linspace(0.0, 0.4, 81)
    yaw = 0.3 + 0.8 * times + 0.5 * times**2
    q = np.zeros((len(times), plant.num_positions()))
    q[:, coords.q_index("pelvis_qw")] = np.cos(yaw / 2)
    q[:, coords.q_index("pelvis_qz")] = np.sin(yaw / 2)
    q[:, coords.q_index("pelvis_x")] = 0.5 * times
    knee, hip = coords.q_index("knee_left"), coords.q_index("hip_pitch_right")
    q[:, knee] = -1.2 + 0.2 * np.sin(5.0 * times)
    q[:, hip] = 0.4 * np.cos(3.0 * times)
    v, vdot = phase_rates(plant, PhasePlayback(0, "left", times, q))
    wz, vx = coords.v_index("pelvis_wz"), coords.v_index("pelvis_vx")
    vk, vh = coords.v_index("knee_left"), coords.v_index("hip_pitch_right")
    np.testing.assert_allclose(v[:, wz], 0.8 + times, atol=1e-8)
    np.testing.assert_allclose(v[:, vx], 0.5, atol=1e-9)
    np.testing.assert_allclose(v[:, vk], np.cos(5.0 * times), atol=1e-8)
    np.testing.assert_allclose(v[:, vh], -1.2 * np.sin(3.0 * times), atol=1e-8)
    np.testing.assert_allclose(vdot[:, wz], 1.0, atol=1e-6)
    np.testing.assert_allclose(vdot[:, vk], -5.0 * np.sin(5.0 * times), atol=1e-6)
    np.testing.assert_allclose(vdot[:, vh], -3.6 * np.cos(3.0 * times), atol=1e-6)


def test_cost_is_the_time_integral_of_the_gait_library_integrand(fixed_plant, straight):
    _, playback, evaluation = straight
    coords = CassieCoordinates(fixed_plant)
    hips = [coords.q_index(n) for n in ("hip_roll_left", "hip_yaw_left")] + [
        coords.q_index(n) for n in ("hip_roll_right", "hip_yaw_right")
    ]
    start = 0
    for n, phase in enumerate(playback.phases):
        rows = slice(start, start + len(phase.times_s))
        start += len(phase.times_s)
        torque = np.trapezoid((evaluation.u_Nm[rows] ** 2).sum(axis=1), phase.times_s)
        # The pelvis is upright, so only the hips contribute to the posture term.
        c = DEFAULT_POSTURE_WEIGHT
        posture = np.trapezoid(c * (phase.q[:, hips] ** 2).sum(axis=1), phase.times_s)
        assert evaluation.cost_torque[n] == pytest.approx(torque, rel=1e-12)
        assert evaluation.cost_posture[n] == pytest.approx(posture, rel=1e-9, abs=1e-9)


def test_violation_metrics_follow_their_definitions(straight):
    _, _, evaluation = straight
    forces = np.array([[[3.0, 4.0, 10.0], [0.0, 1.0, -2.0]]])  # one sample: front, rear
    u = np.zeros((1, 10))
    u[0, 4] = -54.0  # toe_left motor, limit 45 N m
    made_up = dataclasses.replace(
        evaluation, toe_forces_N=forces, u_Nm=u, base_residual=np.zeros((1, 6))
    )
    assert made_up.friction_violation_N == pytest.approx(1.0 + 1.2)  # rear: 1 - 0.6 * (-2)
    assert made_up.foot_friction_violation_N == pytest.approx(np.hypot(3.0, 5.0) - 0.6 * 8.0)
    assert made_up.min_normal_force_N == pytest.approx(-2.0)
    assert made_up.torque_ratio_max[4] == pytest.approx(1.2)
    report = dynamics_report(made_up)
    assert report["torque_violation"] == pytest.approx(0.2)
    assert report["unilateral_violation_N"] == pytest.approx(2.0)


def test_straight_walk_baseline_is_within_torque_limits_and_weight_borne(fixed_plant, straight):
    _, _, evaluation = straight
    report = dynamics_report(evaluation)
    weight = fixed_plant.CalcTotalMass(fixed_plant.CreateDefaultContext()) * GRAVITY_MPS2
    normal_total = evaluation.toe_forces_N[..., 2].sum(axis=1)
    np.testing.assert_allclose(normal_total, weight, rtol=0.01)  # flat ground: no vertical CoM
    assert 0.5 < report["max_torque_ratio"] < 1.0
    assert report["base_residual"]["max_force_N"] <= 1e-6
    assert report["joint_equation_residual_max"] <= 1e-8
    cost = report["cost"]
    assert cost["total"] == pytest.approx(cost["torque"] + cost["posture"])
    assert cost["torque"] > 0.0 and cost["posture"] >= 0.0


def _evaluation(u_Nm, toe_forces_N) -> DynamicEvaluation:
    """A two-sample, two-motor evaluation with the given torques and toe forces."""
    return DynamicEvaluation(
        times_s=np.array([0.0, 0.5]),
        stance_sides=("left", "right"),
        u_Nm=np.asarray(u_Nm, dtype=float),
        u_limit_Nm=np.array([10.0, 20.0]),
        motor_names=("a", "b"),
        toe_forces_N=np.asarray(toe_forces_N, dtype=float),
        base_residual=np.zeros((2, 6)),
        joint_residual_max=0.0,
        com_velocity_error_max_mps=0.0,
        cost_torque=np.zeros(1),
        cost_posture=np.zeros(1),
        friction_coefficient=0.5,
    )


PUSHING = [[[0.0, 0.0, 100.0], [0.0, 0.0, 50.0]]] * 2


def test_limit_violations_name_the_worst_sample_of_each_limit():
    within = _evaluation([[9.0, -19.0], [-10.0, 20.0]], PUSHING)
    assert within.limit_violations() == ()  # at the limits is within them
    torque = _evaluation([[9.0, -25.0], [11.0, 5.0]], PUSHING)
    assert torque.limit_violations() == (LimitViolation(TORQUE_LIMIT_EXCEEDED, 1.25, 0.0, "b"),)
    pulling = [[[0.0, 0.0, 100.0], [0.0, 0.0, 50.0]], [[0.0, 0.0, 200.0], [0.0, 0.0, -7.0]]]
    assert _evaluation(np.zeros((2, 2)), pulling).limit_violations() == (
        LimitViolation(PULLING_CONTACT, -7.0, 0.5, "right foot, rear toe point"),
    )
    # 40 + 40 N sideways on a 150 N foot with mu = 0.5: 5 N outside the cone
    slipping = [[[40.0, 0.0, 100.0], [40.0, 0.0, 50.0]], PUSHING[0]]
    assert _evaluation(np.zeros((2, 2)), slipping).limit_violations() == (
        LimitViolation(FRICTION_EXCEEDED, 5.0, 0.0, "left foot"),
    )
