"""LipPlan sampling API: continuity, derivatives, indices and the initial-state choice."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from planning.lip.pattern import generate_plan
from planning.lip.scenario import (
    SHIPPED_SCENARIOS,
    InitialState,
    load_scenario,
    resolve_scenario_path,
)


def _plan(name: str):
    return generate_plan(load_scenario(path=resolve_scenario_path(spec=name)))


@pytest.mark.parametrize("name", SHIPPED_SCENARIOS)
def test_com_velocity_is_the_derivative_of_the_sampled_position(name):
    plan = _plan(name)
    h = 1e-6
    for phase in plan.phases:
        for t in np.linspace(phase.start_time_s + 0.01, phase.end_time_s - 0.01, 5):
            ahead = plan.sample(t + h).com_position_m
            behind = plan.sample(t - h).com_position_m
            np.testing.assert_allclose(
                (ahead - behind) / (2 * h), plan.sample(t).com_velocity_mps, atol=1e-6
            )


@pytest.mark.parametrize("name", SHIPPED_SCENARIOS)
def test_horizontal_com_state_is_continuous_across_touch_downs(name):
    plan = _plan(name)
    for before, after in zip(plan.phases[:-1], plan.phases[1:], strict=True):
        end_position, end_velocity = before.com_state(before.duration_s)
        start_position, start_velocity = after.com_state(0.0)
        np.testing.assert_allclose(end_position, start_position, atol=1e-12)
        np.testing.assert_allclose(end_velocity[:2], start_velocity[:2], atol=1e-12)


def test_sample_indices_and_time_range():
    plan = _plan("straight")
    tsup = plan.scenario.pendulum.support_time_s
    assert plan.duration_s == pytest.approx(len(plan.scenario.steps) * tsup, abs=1e-12)
    for n in range(len(plan.phases)):
        sample = plan.sample(n * tsup + 0.5 * tsup)
        assert (sample.phase_index, sample.stance_index, sample.swing_target_index) == (
            n,
            n,
            n + 1,
        )
        assert sample.stance_side != sample.swing_side
        np.testing.assert_allclose(sample.stance_foot_m, plan.footsteps[n].position_m)
        assert sample.ground_height_m == plan.ground_height_m(n)
    assert plan.sample(tsup).stance_index == 1  # a boundary belongs to the later phase
    assert plan.sample(plan.duration_s).stance_index == len(plan.phases) - 1
    for bad in (-1e-6, plan.duration_s + 1e-6):
        with pytest.raises(ValueError, match="outside the plan"):
            plan.sample(bad)
    with pytest.raises(IndexError):
        plan.footstep(len(plan.footsteps))


def test_initial_com_state_changes_the_plan():
    scenario = load_scenario(path=resolve_scenario_path(spec="straight"))
    steady = generate_plan(scenario)
    start = steady.sample(0.0)
    # Walk-primitive start: half-way between the feet, moving toward the stance foot.
    np.testing.assert_allclose(start.com_position_m, [0.0, 0.1, 0.85], atol=1e-12)
    assert start.com_velocity_mps[1] < 0.0
    at_rest = dataclasses.replace(
        scenario,
        initial=InitialState(com_start="given", com_xy_m=(0.0, 0.0), com_velocity_xy_mps=(0, 0)),
    )
    kajita = generate_plan(at_rest)
    # CoM at rest over footstep 0 stays there for the whole first phase.
    np.testing.assert_allclose(kajita.sample(0.4).com_position_m, [0.0, 0.0, 0.85], atol=1e-12)
    moved = np.subtract(kajita.footsteps[1].modified_xy_m, steady.footsteps[1].modified_xy_m)
    assert np.hypot(*moved) > 0.1
