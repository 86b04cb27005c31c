"""The controller's compiled kinematics against Drake's plant, quantity by quantity."""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.multibody.tree import JacobianWrtVariable

from cassie_model.coordinates import CassieCoordinates
from cassie_model.kinematics import CassieKinematics
from cassie_model.parameters import (
    ACHILLES_HEEL_ANCHOR_M,
    ACHILLES_THIGH_ANCHOR_M,
    HEEL_SPRING_STIFFNESS_NM_PER_RAD,
    KNEE_SPRING_STIFFNESS_NM_PER_RAD,
    SIDES,
)
from control.estimation import FootLoadEstimator
from control.kinematics_function import KinematicsFunction, foot_fixed_columns
from control.standing_controller import standing_setpoint
from control.state_kinematics import StateKinematics


def _random_states(plant, count: int, seed: int):
    """Standing posture with random joint offsets, pelvis rotation and velocities."""
    rng = np.random.default_rng(seed)
    q0 = standing_setpoint(plant).q
    for _ in range(count):
        q = q0.copy()
        quaternion = np.array([1.0, *(0.2 * rng.standard_normal(3))])
        q[:4] = quaternion / np.linalg.norm(quaternion)
        q[4:7] += 0.1 * rng.standard_normal(3)
        q[7:] += 0.1 * rng.standard_normal(len(q) - 7)
        yield q, rng.standard_normal(plant.num_velocities())


def _drake_leg(plant, context, kin: CassieKinematics, side: str) -> dict[str, np.ndarray]:
    """The leg quantities of :class:`control.state_kinematics.LegState` from Drake's calls."""
    world, kv = kin.world, JacobianWrtVariable.kV
    thigh, heel, toe = kin.thigh[side], kin.heel_spring[side], kin.toe[side]

    def point(body, p):
        p = np.asarray(p, dtype=float).reshape(3, 1)
        return (
            plant.CalcPointsPositions(context, body, p, world)[:, 0],
            plant.CalcJacobianTranslationalVelocity(context, kv, body, p, world, world),
        )

    hip, J_hip = point(thigh, np.zeros(3))
    anchor, J_anchor = point(thigh, ACHILLES_THIGH_ANCHOR_M[side])
    heel_point, J_heel = point(heel, ACHILLES_HEEL_ANCHOR_M[side])
    toe_point, J_toe = point(toe, np.zeros(3))
    contacts = [point(toe, p) for p in kin.contact_points_toe.T]
    rod = anchor - heel_point
    return {
        "hip_W": hip, "J_hip": J_hip, "toe_W": toe_point, "J_toe": J_toe,
        "J_toe_angular": plant.CalcJacobianAngularVelocity(context, kv, toe, world, world),
        "R_WT": toe.CalcRotationMatrixInWorld(context).matrix(),
        "contact_W": np.column_stack([c[0] for c in contacts]),
        "J_contact": np.vstack([c[1] for c in contacts]),
        "J_rod": rod @ (J_anchor - J_heel) / np.linalg.norm(rod),
    }  # fmt: skip


def test_snapshot_equals_drake_at_random_states(compliant_plant):
    """Every point, orientation, Jacobian, gravity force and the centre of mass agree with the
    Drake plant to 1e-9 (in their units) at random states."""
    plant = compliant_plant
    kin, context = CassieKinematics(plant), plant.CreateDefaultContext()
    kinematics = StateKinematics(plant)
    for q, v in _random_states(plant, 4, seed=3):
        plant.SetPositions(context, q)
        plant.SetVelocities(context, v)
        snapshot = kinematics.read(q, v)
        drake = {side: _drake_leg(plant, context, kin, side) for side in SIDES}
        for side in SIDES:
            leg = snapshot.legs[side]
            for name, expected in drake[side].items():
                np.testing.assert_allclose(getattr(leg, name), expected, atol=1e-9, err_msg=name)
            other = SIDES[1 - SIDES.index(side)]
            lowest = drake[side]["contact_W"][2].min() - drake[other]["contact_W"][2].min()
            assert float(leg.clearance_m) == pytest.approx(lowest, abs=1e-9)
        pelvis = kin.pelvis.CalcRotationMatrixInWorld(context).matrix()
        np.testing.assert_allclose(snapshot.R_WP, pelvis, atol=1e-9)
        np.testing.assert_allclose(
            snapshot.gravity, plant.CalcGravityGeneralizedForces(context), atol=1e-9
        )
        np.testing.assert_allclose(
            snapshot.com_W, plant.CalcCenterOfMassPositionInWorld(context), atol=1e-9
        )
        np.testing.assert_allclose(
            snapshot.com_velocity_W,
            plant.CalcCenterOfMassTranslationalVelocityInWorld(context),
            atol=1e-9,
        )


def test_rigid_output_rates_keep_the_rods_closed_and_the_springs_still(compliant_plant):
    """``hdot_rigid`` is the output rate of a velocity with zero spring rates whose tarsus
    rates keep both rod lengths constant."""
    plant = compliant_plant
    kinematics = StateKinematics(plant)
    names = [plant.get_joint(i).name() for i in plant.GetJointIndices()]
    springs = [plant.GetJointByName(n).velocity_start() for n in names
               if n.startswith(("knee_joint", "ankle_spring_joint"))]  # fmt: skip
    tarsus = [plant.GetJointByName(f"ankle_joint_{s}").velocity_start() for s in SIDES]
    assert len(springs) == 4
    q, v = next(_random_states(plant, 1, seed=5))
    snapshot = kinematics.read(q, v)
    rigid = v.copy()
    rigid[springs] = 0.0
    # solve the two rod rows for the two tarsus rates
    A = snapshot.J_rod[:, tarsus]
    rigid[tarsus] = 0.0
    rigid[tarsus] = np.linalg.solve(A, -snapshot.J_rod @ rigid)
    np.testing.assert_allclose(snapshot.J_rod @ rigid, 0.0, atol=1e-12)
    for stance in SIDES:
        h, J_v, hdot, hdot_rigid, _ = snapshot.outputs[stance]
        np.testing.assert_allclose(hdot, J_v @ v, atol=1e-9)
        np.testing.assert_allclose(hdot_rigid, J_v @ rigid, atol=1e-9)


def test_compiled_and_virtual_machine_agree(compliant_plant):
    """gcc's build of the function gives the CasADi virtual machine's values."""
    q, v = next(_random_states(compliant_plant, 1, seed=7))
    compiled = KinematicsFunction(compliant_plant)(q, v)
    interpreted = KinematicsFunction(compliant_plant, compiled=False)(q, v)
    assert compiled.shape == interpreted.shape
    np.testing.assert_allclose(compiled, interpreted, rtol=1e-12, atol=1e-12)
    assert np.abs(compiled).max() > 1.0  # not a vector of zeros


def test_foot_fixed_jacobian_is_the_output_rate_of_a_foot_fixed_motion(compliant_plant):
    """For motor rates ``w``, the velocity with the dependent rates of ``A v = 0`` (stance toe
    link still, rods closed, springs and stance toe held) has output rate ``J_motor w``."""
    plant = compliant_plant
    coords = CassieCoordinates(plant)
    kinematics = StateKinematics(plant)
    q, _ = next(_random_states(plant, 1, seed=11))
    snapshot = kinematics.read(q, np.zeros(plant.num_velocities()))
    w = np.random.default_rng(2).standard_normal(9)
    for stance in SIDES:
        _, motor, dependent = foot_fixed_columns(coords, stance)
        leg = snapshot.legs[stance]
        A = np.vstack([leg.J_toe_angular, leg.J_toe, snapshot.J_rod])
        v = np.zeros(plant.num_velocities())
        v[motor] = w
        v[dependent] = np.linalg.lstsq(A[:, dependent], -A[:, motor] @ w, rcond=None)[0]
        np.testing.assert_allclose(A @ v, 0.0, atol=1e-10)
        _, J_v, _, _, J_motor = snapshot.outputs[stance]
        np.testing.assert_allclose(J_motor @ w, J_v @ v, atol=1e-9)


def test_foot_load_terms_solve_the_leg_balance(compliant_plant):
    """The compiled foot-load terms give, at any toe torque, the ground force z of the static
    balance of the shin spring, tarsus, heel spring and toe joints, solved here with NumPy
    from Drake's Jacobians and gravity forces."""
    plant = compliant_plant
    kin, context = CassieKinematics(plant), plant.CreateDefaultContext()
    estimator = FootLoadEstimator()
    kinematics = StateKinematics(plant)
    stiffness = [KNEE_SPRING_STIFFNESS_NM_PER_RAD, 0.0, HEEL_SPRING_STIFFNESS_NM_PER_RAD]
    for q, v in _random_states(plant, 2, seed=13):
        plant.SetPositions(context, q)
        plant.SetVelocities(context, v)
        snapshot = kinematics.read(q, v)
        gravity = plant.CalcGravityGeneralizedForces(context)
        for side in SIDES:
            leg = _drake_leg(plant, context, kin, side)
            joints = [plant.GetJointByName(f"{n}_{side}") for n in
                      ("knee_joint", "ankle_joint", "ankle_spring_joint", "toe")]  # fmt: skip
            rows = [j.velocity_start() for j in joints]
            axis_W = leg["R_WT"] @ joints[3].revolute_axis()
            J_toe, J_angular = leg["J_toe"], leg["J_toe_angular"]
            A = np.column_stack(
                [J_toe[0, rows], J_toe[2, rows], axis_W @ J_angular[:, rows], leg["J_rod"][rows]]
            )
            deflection = [
                k * q[j.position_start()] for k, j in zip(stiffness, joints, strict=False)
            ]
            for toe_torque_Nm in (0.0, 7.5, -20.0):
                b = np.append(deflection, -toe_torque_Nm) - gravity[rows]
                expected = np.linalg.solve(A, b)[1]
                estimate = estimator.vertical_force_N(snapshot, side, toe_torque_Nm)
                assert estimate == pytest.approx(expected, abs=1e-7), (side, toe_torque_Nm)
