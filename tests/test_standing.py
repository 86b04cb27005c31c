"""Standing pose: feet flat, rods closed, CoM over the support, feasible static torques."""

from __future__ import annotations

import numpy as np
import pytest

from cassie_model.builder import ModelError
from cassie_model.kinematics import CassieKinematics
from cassie_model.parameters import GRAVITY_MPS2, SIDES
from cassie_model.standing import solve_standing_pose, static_torques


def test_standing_pose_constraints_hold(fixed_plant, standing_pose):
    context = fixed_plant.CreateDefaultContext()
    fixed_plant.SetPositions(context, standing_pose.q)
    kin = CassieKinematics(fixed_plant)
    assert standing_pose.rod_closure_residual_m <= 1e-9
    for side, sign in zip(SIDES, (1, -1), strict=True):
        points = kin.contact_points_W(context, side)
        np.testing.assert_allclose(points[2], 0.0, atol=1e-6)  # both toe points on the ground
        np.testing.assert_allclose(points[1], sign * 0.135, atol=1e-6)  # stance width 0.27 m
    np.testing.assert_allclose(standing_pose.com_W_m[:2], 0.0, atol=1e-6)
    # Reference sheet: knee -1.2 rad gives a pelvis about 1.007 m and a CoM about 0.874 m high.
    assert standing_pose.pelvis_height_m == pytest.approx(1.007, abs=0.005)
    assert standing_pose.com_W_m[2] == pytest.approx(0.874, abs=0.005)


def test_standing_pose_is_statically_feasible_within_torque_limits(fixed_plant, standing_pose):
    statics = static_torques(standing_pose.q, plant=fixed_plant)
    assert statics.equilibrium_residual <= 1e-8
    assert statics.friction_ok
    assert np.all(statics.contact_forces_N[:, 2] >= 0)
    total_weight = fixed_plant.CalcTotalMass(fixed_plant.CreateDefaultContext()) * GRAVITY_MPS2
    assert statics.contact_forces_N[:, 2].sum() == pytest.approx(total_weight, rel=1e-6)
    assert statics.torque_ratio.max() < 1.0
    # The knees carry the robot: about 41 N m each at knee -1.2 rad.
    names = fixed_plant.GetActuatorNames(add_model_instance_prefix=False)
    knee = [i for i, name in enumerate(names) if name.startswith("knee")]
    assert statics.u_Nm[knee] == pytest.approx([40.9, 40.9], abs=1.0)


def test_pelvis_height_and_knee_angle_give_the_same_pose(fixed_plant, standing_pose):
    again = solve_standing_pose(pelvis_height_m=standing_pose.pelvis_height_m, plant=fixed_plant)
    assert again.knee_rad == pytest.approx(standing_pose.knee_rad, abs=1e-5)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"knee_rad": -3.0}, "outside the joint range"),
        ({"pelvis_height_m": 1.5}, "outside"),
        ({"knee_rad": -1.2, "pelvis_height_m": 0.9}, "exactly one"),
        ({"knee_rad": -1.2, "stance_width_m": -0.1}, "stance width"),
    ],
)
def test_bad_standing_requests_are_refused(fixed_plant, kwargs, message):
    with pytest.raises(ModelError, match=message):
        solve_standing_pose(plant=fixed_plant, **kwargs)
