"""Footstep placement, turning, rotated walk primitives and the modified placement p*."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml
from scipy.integrate import solve_ivp

from planning.lip.footsteps import (
    StepRow,
    WalkTarget,
    foot_placement_cost,
    modified_foot_placement,
    reference_footsteps_m,
    terminal_state,
    walk_target,
)
from planning.lip.pattern import generate_plan
from planning.lip.pendulum import StepHyperbolics, time_constant_s
from planning.lip.scenario import load_scenario, resolve_scenario_path

CONSTANTS = StepHyperbolics.from_support_time(tc_s=time_constant_s(0.85, 9.81), support_time_s=0.4)
PAPER_ROWS = [StepRow(sx, 0.2, 0.0, 0.0) for sx in (0.0, 0.3, 0.3, 0.3, 0.0)]


def test_reference_footsteps_follow_the_paper_formula():
    steps = reference_footsteps_m(PAPER_ROWS, (0.0, 0.0), 0.0, "right")
    # p^(n) = p^(n-1) + [s_x^(n), -(-1)^n s_y^(n)], right foot first.
    expected = [(0, 0), (0, 0.2), (0.3, 0), (0.6, 0.2), (0.9, 0), (0.9, 0.2)]
    np.testing.assert_allclose(steps, expected, atol=1e-12)
    mirrored = reference_footsteps_m(PAPER_ROWS, (0.0, 0.0), 0.0, "left")
    np.testing.assert_allclose(mirrored, np.array(expected) * [1, -1], atol=1e-12)


def test_terminal_state_matches_integration_about_the_foot():
    x_i, v_i, foot = np.array([0.05, 0.12]), np.array([0.7, -0.2]), np.array([0.2, 0.0])
    final_x, final_v = terminal_state(x_i, v_i, foot, CONSTANTS)
    for axis in range(2):
        result = solve_ivp(
            lambda _t, s, a=axis: [s[1], (s[0] - foot[a]) / CONSTANTS.tc_s**2],
            (0.0, 0.4),
            [x_i[axis], v_i[axis]],
            method="DOP853",
            rtol=1e-12,
            atol=1e-14,
        )
        np.testing.assert_allclose(result.y[:, -1], [final_x[axis], final_v[axis]], atol=1e-9)


def _random_problem(rng: np.random.Generator) -> tuple:
    target = WalkTarget(
        position_m=rng.uniform(-0.5, 0.5, 2),
        velocity_mps=rng.uniform(-1.0, 1.0, 2),
        primitive_end_m=np.zeros(2),
        primitive_velocity_mps=np.zeros(2),
        heading_rad=0.0,
    )
    return rng.uniform(-0.3, 0.3, 2), rng.uniform(-1.0, 1.0, 2), target, *rng.uniform(0.1, 20, 2)


def test_modified_placement_zeroes_the_gradient():
    rng = np.random.default_rng(3)
    c, s, tc = CONSTANTS.cosh, CONSTANTS.sinh, CONSTANTS.tc_s
    for _ in range(20):
        x_i, v_i, target, a, b = _random_problem(rng)
        p = modified_foot_placement(x_i, v_i, target, CONSTANTS, a, b)
        final_x, final_v = terminal_state(x_i, v_i, p, CONSTANTS)
        # dN/dp* = 2 a (x^d - x_f)(C - 1) + 2 b (v^d - v_f) S / Tc.
        gradient = 2 * a * (target.position_m - final_x) * (c - 1) + 2 * b * (
            target.velocity_mps - final_v
        ) * (s / tc)
        assert np.max(np.abs(gradient)) < 1e-9
        h = 1e-5
        numeric = (
            foot_placement_cost(p + h, x_i, v_i, target, CONSTANTS, a, b)
            - foot_placement_cost(p - h, x_i, v_i, target, CONSTANTS, a, b)
        ) / (2 * h)
        assert np.max(np.abs(numeric)) < 1e-9


def test_no_better_placement_on_a_brute_force_grid():
    rng = np.random.default_rng(11)
    for _ in range(5):
        x_i, v_i, target, a, b = _random_problem(rng)
        p = modified_foot_placement(x_i, v_i, target, CONSTANTS, a, b)
        best = foot_placement_cost(p, x_i, v_i, target, CONSTANTS, a, b)
        offsets = np.linspace(-0.5, 0.5, 2001)
        grid = p[None, :] + offsets[:, None]
        costs = np.array([foot_placement_cost(q, x_i, v_i, target, CONSTANTS, a, b) for q in grid])
        assert np.all(costs >= best - 1e-12)
        spacing = offsets[1] - offsets[0]
        assert np.all(np.abs(offsets[np.argmin(costs, axis=0)]) <= spacing)


def test_walk_primitive_ends_half_way_between_reference_footsteps():
    rows = [StepRow(0.25, 0.2, math.radians(15.0 * n), 0.0) for n in range(6)]
    steps = reference_footsteps_m(rows, (0.1, -0.2), 0.3, "left")
    headings = 0.3 + np.cumsum([0.0] + [row.s_theta_rad for row in rows])
    for n in range(len(rows)):
        side = "left" if n % 2 == 1 else "right"
        target = walk_target(steps[n], rows[n], headings[n + 1], side, CONSTANTS)
        np.testing.assert_allclose(target.position_m, (steps[n] + steps[n + 1]) / 2, atol=1e-12)
        start, _ = target.start_state(steps[n])
        # The primitive starts mirrored about the foot along the next heading.
        along = np.array([math.cos(headings[n + 1]), math.sin(headings[n + 1])])
        assert np.dot(start - steps[n], along) == pytest.approx(-0.125, abs=1e-12)


def test_turn_final_heading_is_the_sum_of_s_theta():
    path = resolve_scenario_path(spec="turn")
    raw = yaml.safe_load(path.read_text())
    total_rad = math.radians(sum(raw["steps"]["s_theta_deg"]))
    assert math.degrees(total_rad) >= 90.0
    plan = generate_plan(load_scenario(path=path))
    assert plan.final_heading_rad == pytest.approx(total_rad, abs=1e-12)
    # Geometry: the last row has s_x = 0, so the final feet are side by side across the heading.
    right, left = (plan.footsteps[-2], plan.footsteps[-1])
    assert (right.side, left.side) == ("right", "left")
    across = np.subtract(left.reference_xy_m, right.reference_xy_m)
    heading_from_feet = math.atan2(across[1], across[0]) - math.pi / 2
    assert heading_from_feet == pytest.approx(total_rad, abs=1e-9)
    # Rotation preserves every step's length.
    steps = np.array([f.reference_xy_m for f in plan.footsteps])
    lengths = np.linalg.norm(np.diff(steps, axis=0), axis=1)
    expected = np.hypot(raw["steps"]["sx_m"], raw["steps"]["sy_m"])
    np.testing.assert_allclose(lengths, expected, atol=1e-12)


def test_steady_rows_need_no_adjustment_and_changes_do():
    plan = generate_plan(load_scenario(path=resolve_scenario_path(spec="straight")))
    adjustments = [f.adjustment_m for f in plan.footsteps]
    # Starting on the walk primitive, rows 2-3 continue it exactly: p* = p.
    assert adjustments[2] < 1e-9 and adjustments[3] < 1e-9
    # Starting (row 1 -> 2) and stopping (row 4 -> 5) change the primitive: p* moves.
    assert adjustments[1] > 0.05 and adjustments[4] > 0.05
    assert adjustments[0] == 0.0 and adjustments[-1] == 0.0
