"""Kinematics: rod closure, leg length, mirror map, virtual outputs and their Jacobians."""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.math import RollPitchYaw

from cassie_model.coordinates import CassieCoordinates
from cassie_model.info import leg_length_table
from cassie_model.kinematics import CassieKinematics
from cassie_model.outputs import OUTPUT_NAMES, VirtualOutputs
from cassie_model.parameters import SIDES

REFLECT_Y = np.diag([1.0, -1.0, 1.0])
# h0 of the mirrored robot in the mirrored stance: roll and yaw-like outputs change sign.
H0_MIRROR_SIGN = np.array([-1, -1, 1, 1, -1, -1, 1, 1, 1])


def _random_q(plant, standing_pose, rng, scale=0.2):
    coords = CassieCoordinates(plant)
    q = standing_pose.q.copy()
    q[7:] += rng.uniform(-scale, scale, size=len(q) - 7)
    rpy = RollPitchYaw(rng.uniform(-0.3, 0.3, size=3))
    q[:4] = rpy.ToQuaternion().wxyz()
    q[coords.q_index("pelvis_x") : coords.q_index("pelvis_z") + 1] += rng.normal(size=3) * 0.1
    return q


def test_rods_closed_at_the_standing_pose(fixed_plant, standing_pose):
    context = fixed_plant.CreateDefaultContext()
    fixed_plant.SetPositions(context, standing_pose.q)
    residual = CassieKinematics(fixed_plant).rod_closure_residual_m(context)
    assert np.abs(residual).max() <= 1e-9


def test_fk_leg_length_matches_closed_form_within_1mm(fixed_plant):
    rows = leg_length_table(fixed_plant, np.linspace(-0.7, -2.4, 35))
    errors = [abs(r["fk_length_m"] - r["closed_form_length_m"]) for r in rows]
    assert max(errors) <= 1e-3
    # The closed rod keeps the tarsus at 13 deg - knee (the paper's relation) to 0.01 deg.
    deviation = [np.rad2deg(r["tarsus_rad"] - (np.deg2rad(13) - r["knee_rad"])) for r in rows]
    assert np.abs(deviation).max() <= 0.01


def test_mirror_is_an_involution(fixed_plant, standing_pose):
    coords = CassieCoordinates(fixed_plant)
    rng = np.random.default_rng(0)
    q = _random_q(fixed_plant, standing_pose, rng)
    v = rng.normal(size=coords.num_velocities)
    np.testing.assert_array_equal(coords.mirror_q(coords.mirror_q(q)), q)
    np.testing.assert_array_equal(coords.mirror_v(coords.mirror_v(v)), v)


def test_mirror_reflects_positions_and_velocities(fixed_plant, standing_pose):
    plant, coords, kin = fixed_plant, CassieCoordinates(fixed_plant), CassieKinematics(fixed_plant)
    rng = np.random.default_rng(2)
    context, mirrored = plant.CreateDefaultContext(), plant.CreateDefaultContext()
    for _ in range(3):
        q = _random_q(plant, standing_pose, rng)
        v = rng.normal(size=coords.num_velocities)
        plant.SetPositionsAndVelocities(context, np.concatenate([q, v]))
        plant.SetPositionsAndVelocities(
            mirrored, np.concatenate([coords.mirror_q(q), coords.mirror_v(v)])
        )
        for side, other in zip(SIDES, SIDES[::-1], strict=True):
            for link in ("thigh", "tarsus", "toe"):
                frame, image = (
                    plant.GetFrameByName(f"{link}_{side}"),
                    plant.GetFrameByName(f"{link}_{other}"),
                )
                p = frame.CalcPoseInWorld(context).translation()
                p_image = image.CalcPoseInWorld(mirrored).translation()
                np.testing.assert_allclose(p_image, REFLECT_Y @ p, atol=1e-12)
                V = frame.CalcSpatialVelocityInWorld(context).translational()
                V_image = image.CalcSpatialVelocityInWorld(mirrored).translational()
                np.testing.assert_allclose(V_image, REFLECT_Y @ V, atol=1e-12)
        rpy, rpy_image = kin.pelvis_rpy(context), kin.pelvis_rpy(mirrored)
        np.testing.assert_allclose(rpy_image, rpy * [-1, 1, -1], atol=1e-12)


def test_virtual_outputs_mirror_between_stances(fixed_plant, standing_pose):
    outputs, coords = VirtualOutputs(fixed_plant), CassieCoordinates(fixed_plant)
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = _random_q(fixed_plant, standing_pose, rng)
        np.testing.assert_allclose(
            outputs.value(coords.mirror_q(q), "left"),
            H0_MIRROR_SIGN * outputs.value(q, "right"),
            atol=1e-12,
        )


def test_virtual_output_jacobians_match_finite_differences(fixed_plant, standing_pose):
    outputs = VirtualOutputs(fixed_plant)
    rng = np.random.default_rng(4)
    step = 1e-6
    for stance in SIDES:
        q = _random_q(fixed_plant, standing_pose, rng)
        h, J_q = outputs.jacobian_q(q, stance)
        np.testing.assert_allclose(h, outputs.value(q, stance), atol=1e-14)
        J_fd = np.column_stack(
            [
                (outputs.value(q + step * e, stance) - outputs.value(q - step * e, stance))
                / (2 * step)
                for e in np.eye(len(q))
            ]
        )
        np.testing.assert_allclose(J_q, J_fd, atol=1e-7)
        # J_v: the time derivative along a velocity, by a short exact-kinematics step.
        _, J_v = outputs.jacobian_v(q, stance)
        v = rng.normal(size=fixed_plant.num_velocities())
        context = fixed_plant.CreateDefaultContext()
        fixed_plant.SetPositions(context, q)
        qdot = fixed_plant.MapVelocityToQDot(context, v)
        dt = 1e-7
        rate_fd = (outputs.value(q + dt * qdot, stance) - outputs.value(q - dt * qdot, stance)) / (
            2 * dt
        )
        np.testing.assert_allclose(J_v @ v, rate_fd, atol=1e-6)


def test_rod_closure_jacobian_matches_finite_differences(fixed_plant, standing_pose):
    kin = CassieKinematics(fixed_plant)
    context = fixed_plant.CreateDefaultContext()
    q = _random_q(fixed_plant, standing_pose, np.random.default_rng(5))
    fixed_plant.SetPositions(context, q)
    J = kin.rod_closure_jacobian_v(context)
    v = np.random.default_rng(6).normal(size=fixed_plant.num_velocities())
    qdot = fixed_plant.MapVelocityToQDot(context, v)
    dt = 1e-7
    values = []
    for sign in (1, -1):
        fixed_plant.SetPositions(context, q + sign * dt * qdot)
        values.append(kin.rod_closure_residual_m(context))
    np.testing.assert_allclose(J @ v, (values[0] - values[1]) / (2 * dt), atol=1e-7)


def test_leg_angle_signs_follow_the_joints(fixed_plant, standing_pose):
    kin, coords = CassieKinematics(fixed_plant), CassieCoordinates(fixed_plant)
    context = fixed_plant.CreateDefaultContext()

    def legs(q):
        fixed_plant.SetPositions(context, q)
        return kin.leg_quantities(context, "left")

    base = legs(standing_pose.q)
    assert abs(base["foot_pitch"]) < 1e-6  # flat feet in the standing pose
    pitched = standing_pose.q.copy()
    pitched[coords.q_index("hip_pitch_left")] += 0.1
    assert legs(pitched)["pitch"] > base["pitch"] + 0.05  # foot moves ahead
    rolled = standing_pose.q.copy()
    rolled[coords.q_index("hip_roll_left")] += 0.1
    assert legs(rolled)["roll"] > base["roll"] + 0.05  # foot moves out to the left
    toe_down = standing_pose.q.copy()
    toe_down[coords.q_index("toe_left")] -= 0.1
    assert abs(abs(legs(toe_down)["foot_pitch"]) - 0.1) < 0.02


def test_output_names_cover_the_nine_actuated_outputs():
    assert len(OUTPUT_NAMES) == 9


def test_autodiff_kinematics_agree_with_float(fixed_plant, standing_pose):
    from pydrake.autodiffutils import InitializeAutoDiff

    plant_ad = fixed_plant.ToAutoDiffXd()
    kin_ad, kin = CassieKinematics(plant_ad), CassieKinematics(fixed_plant)
    context_ad, context = plant_ad.CreateDefaultContext(), fixed_plant.CreateDefaultContext()
    q = _random_q(fixed_plant, standing_pose, np.random.default_rng(7))
    plant_ad.SetPositions(context_ad, InitializeAutoDiff(q).ravel())
    fixed_plant.SetPositions(context, q)
    for side in SIDES:
        ad = kin_ad.leg_quantities(context_ad, side)
        fl = kin.leg_quantities(context, side)
        for key in fl:
            assert ad[key].value() == pytest.approx(float(fl[key]), abs=1e-14)
    res_ad = kin_ad.rod_closure_residual_m(context_ad)
    np.testing.assert_allclose([r.value() for r in res_ad], kin.rod_closure_residual_m(context))
