"""APF planner: potential gradients, open scenes, trap scenes and the escape strategy."""

from __future__ import annotations

import math

import numpy as np
import pytest

from planning.errors import PlanningInputError
from planning.paths.apf import (
    ApfConfig,
    ApfStatus,
    EscapeConfig,
    attractive_gradient,
    attractive_potential,
    plan_apf,
    potential,
    potential_gradient,
    repulsive_gradient,
    repulsive_potential,
)
from planning.paths.path_geometry import min_clearance_m, path_length_m
from planning.paths.scene import Scene
from planning.paths.scene_generation import (
    blocked_line_scene,
    enclosed_goal_scene,
    random_scene,
    u_pocket_scene,
)

# Central differences with h = 1e-5 m have truncation error ~h^2 * U''' and round-off
# ~1e-16 * U / h; both are far below this relative tolerance for the points used.
FD_STEP_M = 1e-5
FD_RTOL = 1e-6
CONFIG = ApfConfig()
OBSTACLES = np.array([[2.0, 0.5, 0.6], [3.0, -1.0, 0.4], [0.5, 2.0, 0.3]])
ROBOT_RADIUS_M = 0.25


def central_difference(function, q: np.ndarray) -> np.ndarray:
    grad = np.zeros(2)
    for axis in range(2):
        step = np.zeros(2)
        step[axis] = FD_STEP_M
        grad[axis] = (function(q + step) - function(q - step)) / (2 * FD_STEP_M)
    return grad


@pytest.mark.parametrize(
    "q", [(0.3, 0.2), (-1.0, 0.5), (4.0, 3.0), (0.9, -0.1)], ids=["near", "mid", "far", "edge"]
)
def test_attractive_gradient_matches_central_differences(q: tuple[float, float]) -> None:
    goal = np.array([0.2, -0.3])
    point = np.array(q)
    numeric = central_difference(lambda p: attractive_potential(p, goal, CONFIG), point)
    np.testing.assert_allclose(attractive_gradient(point, goal, CONFIG), numeric, rtol=FD_RTOL)


def test_attractive_potential_is_continuous_at_switch_distance() -> None:
    goal = np.zeros(2)
    d_star = CONFIG.attractive_switch_distance_m
    inside, outside = np.array([d_star - 1e-9, 0.0]), np.array([d_star + 1e-9, 0.0])
    assert attractive_potential(inside, goal, CONFIG) == pytest.approx(
        attractive_potential(outside, goal, CONFIG), abs=1e-8
    )
    np.testing.assert_allclose(
        attractive_gradient(inside, goal, CONFIG),
        attractive_gradient(outside, goal, CONFIG),
        atol=1e-8,
    )


def test_attractive_gradient_magnitude_is_capped_beyond_switch_distance() -> None:
    cap = CONFIG.attractive_gain_per_s * CONFIG.attractive_switch_distance_m
    far = attractive_gradient(np.array([30.0, 40.0]), np.zeros(2), CONFIG)
    assert np.linalg.norm(far) == pytest.approx(cap, rel=1e-12)


@pytest.mark.parametrize("seed", range(5))
def test_repulsive_gradient_matches_central_differences(seed: int) -> None:
    rng = np.random.default_rng(seed)
    checked = 0
    while checked < 10:
        point = rng.uniform(-1.0, 4.0, size=2)
        gaps = np.linalg.norm(point - OBSTACLES[:, :2], axis=1) - OBSTACLES[:, 2] - ROBOT_RADIUS_M
        in_range = gaps <= CONFIG.repulsive_influence_m
        # stay away from the non-smooth points D = 0 and D = Q* (one FD step either side)
        if gaps.min() < 0.05 or np.any(np.abs(gaps - CONFIG.repulsive_influence_m) < 1e-3):
            continue
        if not in_range.any():
            continue
        numeric = central_difference(
            lambda p: repulsive_potential(p, OBSTACLES, ROBOT_RADIUS_M, CONFIG), point
        )
        analytic = repulsive_gradient(point, OBSTACLES, ROBOT_RADIUS_M, CONFIG)
        np.testing.assert_allclose(analytic, numeric, rtol=FD_RTOL, atol=1e-9)
        checked += 1


def test_total_gradient_matches_central_differences() -> None:
    scene = u_pocket_scene()
    point = np.array([3.1, 0.4])
    numeric = central_difference(lambda p: potential(p, scene, CONFIG), point)
    np.testing.assert_allclose(potential_gradient(point, scene, CONFIG), numeric, rtol=FD_RTOL)


def test_repulsion_vanishes_beyond_influence_distance() -> None:
    point = np.array([10.0, 10.0])
    assert repulsive_potential(point, OBSTACLES, ROBOT_RADIUS_M, CONFIG) == 0.0
    np.testing.assert_array_equal(
        repulsive_gradient(point, OBSTACLES, ROBOT_RADIUS_M, CONFIG), np.zeros(2)
    )


def test_potential_inside_an_obstacle_raises() -> None:
    with pytest.raises(PlanningInputError, match="inside obstacle 0"):
        repulsive_potential(np.array([2.0, 0.5]), OBSTACLES, ROBOT_RADIUS_M, CONFIG)


@pytest.mark.parametrize(
    "obstacles",
    [(), ((4.0, 2.0, 0.8),), ((3.0, -1.5, 0.5), (6.0, 1.6, 0.7))],
    ids=["empty", "one-aside", "two-aside"],
)
def test_apf_reaches_goal_on_open_scenes(obstacles: tuple) -> None:
    scene = Scene(
        start=(0.0, 0.0),
        goal=(8.0, 0.5),
        obstacles=obstacles,
        robot_radius_m=0.25,
        bounds=(-1.0, 9.0, -4.0, 4.0),
    )
    result = plan_apf(scene)
    assert result.status is ApfStatus.REACHED
    end_error = np.linalg.norm(result.path_m[-1] - scene.goal)
    assert end_error <= CONFIG.goal_tolerance_m
    straight_m = np.linalg.norm(np.subtract(scene.goal, scene.start))
    assert path_length_m(result.path_m) <= 1.15 * straight_m
    if obstacles:
        assert min_clearance_m(result.path_m, scene.obstacle_array, scene.robot_radius_m) > 0.2


def test_apf_steps_respect_the_speed_limit() -> None:
    result = plan_apf(u_pocket_scene(), escape=EscapeConfig())
    speeds = np.linalg.norm(np.diff(result.path_m, axis=0), axis=1) / CONFIG.time_step_s
    assert speeds.max() <= CONFIG.speed_limit_mps * (1 + 1e-12)
    np.testing.assert_allclose(np.diff(result.times_s), CONFIG.time_step_s)


@pytest.mark.parametrize("make_scene", [blocked_line_scene, u_pocket_scene])
def test_plain_apf_is_trapped_and_escape_reaches_goal(make_scene) -> None:
    scene = make_scene()
    plain = plan_apf(scene)
    assert plain.status is ApfStatus.LOCAL_MINIMUM
    assert len(plain.local_minima_m) == 1
    assert np.linalg.norm(plain.path_m[-1] - scene.goal) > 4.0

    escaped = plan_apf(scene, escape=EscapeConfig())
    assert escaped.status is ApfStatus.REACHED
    assert np.linalg.norm(escaped.path_m[-1] - scene.goal) <= CONFIG.goal_tolerance_m
    clearance = min_clearance_m(escaped.path_m, scene.obstacle_array, scene.robot_radius_m)
    assert clearance > 0.1
    x_min, x_max, y_min, y_max = scene.bounds
    assert np.all((escaped.path_m[:, 0] >= x_min) & (escaped.path_m[:, 0] <= x_max))
    assert np.all((escaped.path_m[:, 1] >= y_min) & (escaped.path_m[:, 1] <= y_max))
    # the detour is bounded: at most 2.5 times the straight-line distance
    straight_m = np.linalg.norm(np.subtract(scene.goal, scene.start))
    assert path_length_m(escaped.path_m) < 2.5 * straight_m


def test_rollout_choice_backtracks_out_of_the_pocket_and_shortens_the_path() -> None:
    scene = u_pocket_scene()
    simple = plan_apf(scene, escape=EscapeConfig(rollout_choice=False))
    planned = plan_apf(scene, escape=EscapeConfig())
    no_backtrack = plan_apf(scene, escape=EscapeConfig(backtrack_gaps_m=()))
    assert simple.success and planned.success and no_backtrack.success
    np.testing.assert_array_equal(planned.local_minima_m, simple.local_minima_m)
    # the simple rule and the rollouts without backtracking start at the minimum...
    for result in (simple, no_backtrack):
        assert np.min(np.linalg.norm(result.path_m - result.local_minima_m[0], axis=1)) == 0.0
    # ...the backtracked escape leaves the trapped descent before the bottom of the pocket
    assert np.min(np.linalg.norm(planned.path_m - planned.local_minima_m[0], axis=1)) > 0.5
    lengths = [path_length_m(r.path_m) for r in (planned, no_backtrack, simple)]
    assert lengths[0] < lengths[1] <= lengths[2]
    steps = np.linalg.norm(np.diff(planned.path_m, axis=0), axis=1)
    assert steps.max() <= CONFIG.speed_limit_mps * CONFIG.time_step_s * (1 + 1e-12)
    assert min_clearance_m(planned.path_m, scene.obstacle_array, scene.robot_radius_m) > 0.1


def test_escape_solves_random_scenes_that_trap_plain_apf() -> None:
    rng = np.random.default_rng(7)
    scenes = [random_scene(rng) for _ in range(30)]
    plain = [plan_apf(scene).success for scene in scenes]
    escaped = [plan_apf(scene, escape=EscapeConfig()).success for scene in scenes]
    assert sum(plain) < len(scenes)  # the distribution does contain traps
    assert all(e for p, e in zip(plain, escaped, strict=True) if p)
    assert sum(escaped) >= 0.95 * len(scenes)


def test_escape_reports_failure_when_goal_is_enclosed() -> None:
    scene = enclosed_goal_scene()
    result = plan_apf(scene, escape=EscapeConfig(max_follow_length_m=20.0))
    assert result.status is ApfStatus.ESCAPE_FAILED
    assert not result.success


def test_bad_config_is_rejected() -> None:
    with pytest.raises(PlanningInputError, match="time_step_s"):
        ApfConfig(time_step_s=0.0)
    with pytest.raises(PlanningInputError, match="follow_clearances_m"):
        EscapeConfig(follow_clearances_m=(0.3, -0.1))
    with pytest.raises(PlanningInputError, match="leave_margin_m"):
        EscapeConfig(leave_margin_m=0.0)
    with pytest.raises(PlanningInputError, match="backtrack_gaps_m"):
        EscapeConfig(backtrack_gaps_m=(1.0, math.nan))
    with pytest.raises(PlanningInputError, match="rollout_choice"):
        EscapeConfig(rollout_choice=1)
    EscapeConfig(backtrack_gaps_m=())  # no backtracking is valid
