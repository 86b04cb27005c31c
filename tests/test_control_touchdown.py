"""The 3D-LIP touchdown-velocity prediction and the gaits' own predictions."""

import dataclasses

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from cassie_model.coordinates import heading_rotation, pelvis_yaw_rad
from control.touchdown_prediction import (
    NominalTouchdownPrediction,
    predicted_touchdown_velocity_H,
)
from gaitlib.core.library import GaitLibrary
from gaitlib.core.virtual_constraints import fit_gait


def test_prediction_matches_integrating_the_pendulum():
    tc = 0.3
    position, velocity, remaining = np.array([0.05, -0.08]), np.array([0.4, 0.2]), 0.23

    def lip(_, x):
        return np.concatenate([x[2:], x[:2] / tc**2])

    end = solve_ivp(lip, (0.0, remaining), np.concatenate([position, velocity]),
                    rtol=1e-11, atol=1e-12).y[:, -1]  # fmt: skip
    predicted = predicted_touchdown_velocity_H(position, velocity, remaining, tc)
    np.testing.assert_allclose(predicted, end[2:], atol=1e-8)
    # past the nominal touchdown the prediction is the velocity itself
    np.testing.assert_allclose(predicted_touchdown_velocity_H(position, velocity, -0.1, tc),
                               velocity)  # fmt: skip


def test_heading_rotation_turns_world_into_heading():
    np.testing.assert_allclose(heading_rotation(np.pi / 2) @ [0.0, 1.0], [1.0, 0.0], atol=1e-12)


def test_a_gait_predicts_its_own_touchdown_nearly_constantly(walking_gait, fixed_plant):
    """Along the 0.5 m/s test gait the lateral prediction varies far less than the lateral
    velocity does, and at touchdown it is the centre-of-mass velocity itself."""
    nominal = NominalTouchdownPrediction.from_gaits([walking_gait], tc_s=np.sqrt(0.85 / 9.81))
    lateral = nominal.velocity_H[0, :, 1]
    assert np.ptp(lateral) < 0.5 * np.ptp(walking_gait.v[:, 4])  # pelvis y velocity swing
    assert abs(lateral.mean()) > 0.05  # right stance: the step ends moving left
    # the last knot: no time left, the prediction is the centre-of-mass velocity itself
    context = fixed_plant.CreateDefaultContext()
    fixed_plant.SetPositionsAndVelocities(
        context, np.concatenate([walking_gait.q[-1], walking_gait.v[-1]])
    )
    com_velocity = fixed_plant.CalcCenterOfMassTranslationalVelocityInWorld(context)
    yaw = heading_rotation(pelvis_yaw_rad(walking_gait.q[-1]))
    np.testing.assert_allclose(nominal.at(0.5, 1.0, "right"), yaw @ com_velocity[:2],
                               atol=1e-9)  # fmt: skip
    np.testing.assert_allclose(nominal.at(0.5, 0.3, "left"),
                               nominal.at(0.5, 0.3, "right") * [1, -1])  # fmt: skip


def test_predictions_interpolate_in_speed_and_hold_at_the_ends():
    phases = np.array([0.0, 1.0])
    table = np.array([[[0.0, 0.1], [0.2, 0.1]], [[1.0, 0.3], [1.2, 0.3]]])
    nominal = NominalTouchdownPrediction(np.array([0.0, 1.0]), phases, table)
    np.testing.assert_allclose(nominal.at(0.5, 0.5, "right"), [0.6, 0.2])
    np.testing.assert_allclose(nominal.at(2.0, 0.0, "right"), [1.0, 0.3])
    np.testing.assert_allclose(nominal.at(-1.0, 1.0, "left"), [0.2, -0.1])


def test_the_gaits_pelvis_yaw_by_speed_and_phase(walking_gait):
    """The heading regulation's reference: the gait's own pelvis yaw at its knots, linear in
    phase and speed, mirrored for left stance."""
    nominal = NominalTouchdownPrediction.from_gaits([walking_gait], tc_s=0.3)
    yaw = [pelvis_yaw_rad(q) for q in walking_gait.q]
    phases = walking_gait.times_s / walking_gait.times_s[-1]
    assert nominal.pelvis_yaw_at(0.5, 0.0, "right") == pytest.approx(yaw[0])
    assert nominal.pelvis_yaw_at(0.5, phases[3], "left") == pytest.approx(-yaw[3])
    table = NominalTouchdownPrediction(
        np.array([0.0, 1.0]),
        np.array([0.0, 1.0]),
        np.zeros((2, 2, 2)),
        np.array([[0.0, 0.1], [0.2, 0.3]]),
    )
    assert table.pelvis_yaw_at(0.5, 0.5, "right") == pytest.approx(0.15)
    assert table.pelvis_yaw_at(3.0, 1.0, "left") == pytest.approx(-0.3)
    # without a yaw table the heading reference is the pelvis yaw itself
    no_yaw = NominalTouchdownPrediction(np.array([0.0]), np.array([0.0, 1.0]), np.zeros((1, 2, 2)))
    assert no_yaw.pelvis_yaw_at(0.0, 0.4, "right") == 0.0


def test_left_stance_gaits_are_refused(walking_gait):
    with pytest.raises(ValueError, match="no gaits"):
        NominalTouchdownPrediction.from_gaits([], tc_s=0.3)
    left = dataclasses.replace(
        walking_gait, problem=dataclasses.replace(walking_gait.problem, stance="left")
    )
    with pytest.raises(ValueError, match="right-stance"):
        NominalTouchdownPrediction.from_gaits([left], tc_s=0.3)


def test_a_library_in_memory_hands_out_its_gaits(walking_gait):
    library = GaitLibrary([fit_gait(walking_gait)], gaits=[walking_gait])
    assert library.gait(0.4) is walking_gait
    with pytest.raises(LookupError, match="no cache folder"):
        GaitLibrary([fit_gait(walking_gait)]).gait(0.4)
