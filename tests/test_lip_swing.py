"""Swing-foot trajectory: boundary velocities, clearance, and consistency with the plan."""

from __future__ import annotations

import numpy as np
import pytest

from planning.lip.pattern import generate_plan
from planning.lip.scenario import SHIPPED_SCENARIOS, load_scenario, resolve_scenario_path
from planning.lip.swing import SwingTrajectory

SWINGS = [
    SwingTrajectory((0.0, 0.2, 0.0), (0.6, 0.2, 0.24), 0.0, 0.4, 0.4, 0.15),
    SwingTrajectory((1.2, 0.2, 0.36), (1.8, 0.2, 0.12), 0.2, -0.1, 0.4, 0.1),
    SwingTrajectory((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 3.0, -3.0, 0.5, 0.05),
]


@pytest.mark.parametrize("swing", SWINGS)
def test_swing_starts_and_ends_at_rest(swing):
    position, velocity, yaw = swing.state(np.array([0.0, swing.duration_s]))
    np.testing.assert_allclose(position, [swing.start_m, swing.end_m], atol=1e-12)
    np.testing.assert_allclose(velocity, 0.0, atol=1e-12)
    assert yaw[0] == pytest.approx(swing.start_yaw_rad, abs=1e-12)
    turn = (swing.end_yaw_rad - swing.start_yaw_rad + np.pi) % (2 * np.pi) - np.pi
    assert yaw[1] == pytest.approx(swing.start_yaw_rad + turn, abs=1e-12)


@pytest.mark.parametrize("swing", SWINGS)
def test_swing_reaches_its_clearance_above_the_higher_tread(swing):
    times = np.linspace(0.0, swing.duration_s, 4001)
    position, _, _ = swing.state(times)
    higher = max(swing.start_m[2], swing.end_m[2])
    assert position[:, 2].max() - higher == pytest.approx(swing.clearance_m, abs=1e-9)
    mid, mid_velocity, _ = swing.state(swing.duration_s / 2)
    assert mid[2] == pytest.approx(higher + swing.clearance_m, abs=1e-12)
    assert mid_velocity[2] == pytest.approx(0.0, abs=1e-12)
    assert position[:, 2].min() >= min(swing.start_m[2], swing.end_m[2]) - 1e-12


@pytest.mark.parametrize("swing", SWINGS)
def test_swing_velocity_is_the_derivative_of_position(swing):
    h = 1e-6
    for t in np.linspace(0.01, swing.duration_s - 0.01, 13):
        ahead, _, _ = swing.state(t + h)
        behind, _, _ = swing.state(t - h)
        _, velocity, _ = swing.state(t)
        np.testing.assert_allclose((ahead - behind) / (2 * h), velocity, atol=1e-6)


@pytest.mark.parametrize("name", SHIPPED_SCENARIOS)
def test_plan_swings_go_from_previous_to_next_footstep(name):
    plan = generate_plan(load_scenario(path=resolve_scenario_path(spec=name)))
    clearance = plan.scenario.swing.clearance_m
    for phase in plan.phases:
        lift, land = plan.footstep(phase.index - 1), plan.footstep(phase.index + 1)
        start = plan.sample(phase.start_time_s)
        np.testing.assert_allclose(start.swing_foot_m, lift.position_m, atol=1e-12)
        np.testing.assert_allclose(start.swing_foot_velocity_mps, 0.0, atol=1e-12)
        position, velocity, _ = phase.swing.state(phase.duration_s)
        np.testing.assert_allclose(position, land.position_m, atol=1e-12)
        np.testing.assert_allclose(velocity, 0.0, atol=1e-12)
        apex = max(phase.swing.state(t)[0][2] for t in np.linspace(0, phase.duration_s, 401))
        higher = max(lift.ground_height_m, land.ground_height_m)
        assert apex >= higher + clearance - 1e-9
