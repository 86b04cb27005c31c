"""The crowded-field planner (planning.paths.margin_plan) and the path-following law that walks it
(planning.navigation.guidance: ArcLengthPath, path_following_velocity_W, scaled_heading_command)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from planning.errors import NoPathError, PlanningInputError
from planning.navigation.guidance import (
    ArcLengthPath,
    Guidance,
    GuidanceConfig,
    PathFollowingGains,
    PathReference,
    path_following_velocity_W,
    scaled_heading_command,
)
from planning.paths.margin_plan import MarginPlanConfig, plan_with_margin
from planning.paths.path_geometry import (
    min_clearance_m,
    project_onto_path,
    segment_clearances_m,
    vertex_curvatures_per_m,
)
from planning.paths.scene import Scene

NO_OBSTACLES = np.zeros((0, 3))
ROBOT_M = 0.25
BOUNDS = (-1.0, 7.0, -3.0, 3.0)


def _scene(obstacles, *, goal=(6.0, 0.0)) -> Scene:
    return Scene(start=(0.0, 0.0), goal=goal, obstacles=tuple(obstacles),
                 robot_radius_m=ROBOT_M, bounds=BOUNDS)  # fmt: skip


# --- the planner -----------------------------------------------------------------------------

# Three obstacles across the start-goal line; the gap between the first two (edges 1.1 m
# apart) lets the robot disc through with a margin of up to 0.3 m.
CROWD = [(2.0, 0.1, 0.2), (2.0, -1.3, 0.1), (4.0, -0.3, 0.25)]


def test_margin_plan_keeps_its_margin_and_is_trackable() -> None:
    scene = _scene(CROWD)
    config = MarginPlanConfig(margins_m=(0.2,), arc_step_rad=math.radians(1.0))
    plan = plan_with_margin(scene, config)
    assert plan.margin_m == 0.2 and plan.refused == ()
    path = plan.path_m
    assert path[0].tolist() == [0.0, 0.0] and path[-1].tolist() == [6.0, 0.0]
    # the margin is kept from every obstacle, along every segment (exact, not sampled), but
    # for the chords of the sampled arcs (at most the sagitta of a 1 degree chord of the
    # largest grown circle, 0.25 + 0.25 + 0.2 m), and the path is tight: it wraps a grown disc
    sagitta = 0.7 * (1.0 - math.cos(math.radians(0.5)))
    gaps = segment_clearances_m(path[:-1], path[1:], scene.obstacle_array, ROBOT_M)
    assert gaps.min() >= 0.2 - sagitta - 1e-12
    assert plan.clearance_m == pytest.approx(0.2, abs=sagitta)
    assert plan.length_m > 6.0
    # trackable: the heading changes by at most one arc step at a vertex, and the curvature
    # is at most that of the tightest grown circle (smallest radius 0.1 + 0.25 + 0.2)
    steps = np.diff(path, axis=0)
    turns = np.abs(np.angle(np.exp(1j * np.diff(np.arctan2(steps[:, 1], steps[:, 0])))))
    assert turns.max() <= math.radians(1.0) + 1e-9
    assert vertex_curvatures_per_m(path).max() <= 1.0 / 0.55 * (1.0 + 1e-4)


def test_margin_plan_falls_back_to_a_smaller_margin_and_says_why() -> None:
    # edges 0.84 m apart: the robot (0.5 m wide) passes with 0.17 m each side, not 0.2
    gate = [(2.0, 0.52, 0.1), (2.0, -0.52, 0.1), (2.0, 1.6, 1.0), (2.0, -1.6, 1.0)]
    scene = _scene(gate)
    plan = plan_with_margin(scene, MarginPlanConfig(margins_m=(0.2, 0.15)))
    assert plan.margin_m == 0.15
    assert [m for m, _ in plan.refused] == [0.2]
    assert min_clearance_m(plan.path_m, scene.obstacle_array, ROBOT_M) >= 0.15 - 1e-4
    with pytest.raises(NoPathError, match=r"margins \[0.2\] m \(margin 0.2 m: "):
        plan_with_margin(scene, MarginPlanConfig(margins_m=(0.2,)))


def test_margin_plan_refuses_a_margin_that_swallows_the_start() -> None:
    scene = _scene([(0.7, 0.0, 0.3)])  # robot-obstacle gap at the start: 0.15 m
    plan = plan_with_margin(scene, MarginPlanConfig(margins_m=(0.2, 0.1)))
    assert plan.margin_m == 0.1
    assert "start (0.0, 0.0) is inside obstacle 0" in plan.refused[0][1]


def test_margin_plan_refuses_a_path_outside_the_bounds() -> None:
    wall = [(3.0, y, 0.3) for y in np.arange(-2.4, 2.41, 0.6)]  # across the bounds' width
    with pytest.raises(NoPathError, match="leaves the scene bounds"):
        plan_with_margin(_scene(wall), MarginPlanConfig(margins_m=(0.1,)))


@pytest.mark.parametrize(
    ("margins", "message"),
    [((), "at least one"), ((0.1, 0.2), "strictly decreasing"), ((0.1, -0.1), ">= 0"),
     ((math.nan,), "finite"), (("a",), "numbers")],
)  # fmt: skip
def test_margin_plan_config_is_validated(margins, message) -> None:
    with pytest.raises(PlanningInputError, match=message):
        MarginPlanConfig(margins_m=margins)


def test_a_backward_plan_is_followable_but_not_a_y_of_x_reference() -> None:
    # the goal in a cup open away from the start: the path around it comes back in x
    cup = [(3.0, y, 0.2) for y in np.arange(-1.2, 1.21, 0.4)]
    cup += [(x, y, 0.2) for x in (3.5, 4.0, 4.5, 5.0) for y in (-1.2, 1.2)]
    scene = _scene(cup, goal=(4.0, 0.0))
    plan = plan_with_margin(scene, MarginPlanConfig(margins_m=(0.1,)))
    assert np.min(np.diff(plan.path_m[:, 0])) < 0.0
    with pytest.raises(PlanningInputError, match="turns back"):
        PathReference.from_path(plan.path_m)
    assert ArcLengthPath.from_path(plan.path_m).length_m == pytest.approx(plan.length_m, rel=1e-4)


# --- path geometry ---------------------------------------------------------------------------


def test_projection_onto_a_path_and_its_curvature() -> None:
    angles = np.radians(np.arange(0.0, 90.1, 1.0))
    arc = np.column_stack((0.5 * np.cos(angles), 0.5 * np.sin(angles)))
    s, foot = project_onto_path(arc, np.array([0.4, 0.4]))  # 45 degrees, outside the arc
    assert s == pytest.approx(0.5 * math.pi / 4, abs=1e-4)
    assert foot == pytest.approx(0.5 * np.array([1.0, 1.0]) / math.sqrt(2.0), abs=1e-4)
    assert vertex_curvatures_per_m(arc)[1:-1] == pytest.approx(2.0, rel=1e-4)
    with pytest.raises(PlanningInputError, match="repeated"):
        project_onto_path(np.array([[0.0, 0.0], [0.0, 0.0]]), np.zeros(2))


# --- the path-following law ------------------------------------------------------------------

CONFIG = GuidanceConfig(cruise_speed_mps=0.3, max_lateral_speed_mps=0.2,
                        forward_speed_range_mps=(-0.25, 1.0), slow_down_radius_m=1.0)  # fmt: skip
GAINS = PathFollowingGains(cross_track_gain_per_s=0.5, preview_s=0.0, max_turn_rate_radps=0.5,
                           correction_gain_m4_per_s=0.0)  # fmt: skip


def _velocity(path, position, *, goal=None, obstacles=NO_OBSTACLES, gains=GAINS) -> np.ndarray:
    goal = path.points_m[-1] if goal is None else np.asarray(goal)
    return path_following_velocity_W(np.asarray(position, dtype=float), goal, path, obstacles,
                                     ROBOT_M, CONFIG, gains)  # fmt: skip


def test_following_a_straight_path_feedback_and_goal() -> None:
    path = ArcLengthPath.from_path(np.array([[0.0, 0.0], [6.0, 0.0]]))
    assert _velocity(path, [1.0, 0.0]) == pytest.approx([0.3, 0.0], abs=1e-12)
    assert _velocity(path, [1.0, 0.1]) == pytest.approx([0.3, -0.05], abs=1e-12)
    assert _velocity(path, [5.5, 0.0]) == pytest.approx([0.15, 0.0], abs=1e-12)  # slowing
    beyond = _velocity(path, [6.5, 0.2])  # past the end: only the pull back to the goal
    assert beyond == pytest.approx([-0.25, -0.1], abs=1e-12)
    assert not np.any(_velocity(path, [5.8, 0.1]))  # within the goal tolerance


def test_following_an_arc_slows_to_the_turn_rate_and_reads_the_preview() -> None:
    angles = np.radians(np.arange(-90.0, 90.1, 1.0))
    arc = np.column_stack((0.5 * np.cos(angles), 0.5 + 0.5 * np.sin(angles)))
    path = ArcLengthPath.from_path(np.vstack((arc, [[-3.0, 1.0]])))
    on_arc = np.array([0.5, 0.5])  # at 0 degrees: tangent +y, curvature 2 /m
    v = _velocity(path, on_arc)
    assert v == pytest.approx([0.0, 0.25], abs=3e-3)  # 0.5 rad/s / 2 /m
    previewed = PathFollowingGains(cross_track_gain_per_s=0.0, preview_s=1.0,
                                   correction_gain_m4_per_s=0.0)  # fmt: skip
    v = _velocity(path, on_arc, gains=previewed)  # the tangent 0.25 m (0.5 rad) ahead
    assert v == pytest.approx(0.25 * np.array([-math.sin(0.5), math.cos(0.5)]), abs=6e-3)


def test_following_correction_is_normal_to_the_path() -> None:
    path = ArcLengthPath.from_path(np.array([[0.0, 0.0], [6.0, 0.0]]))
    gains = PathFollowingGains(
        cross_track_gain_per_s=0.0,
        preview_s=0.0,
        correction_gain_m4_per_s=0.01,
        correction_influence_m=0.2,
    )
    pole = np.array([[2.4, -0.3, 0.1]])  # ahead and to the right of the robot at (2, 0)
    v = _velocity(path, [2.0, 0.0], obstacles=pole, gains=gains)
    assert v[0] == pytest.approx(0.3, abs=1e-12) and v[1] > 0.0
    gap = math.hypot(0.4, 0.3) - 0.1 - ROBOT_M  # 0.15 m
    expected = 0.01 * (1.0 / gap - 1.0 / 0.2) / gap**2 * 0.3 / 0.5
    assert v[1] == pytest.approx(expected, rel=1e-9)


def test_scaled_command_keeps_the_direction() -> None:
    command = scaled_heading_command(np.array([0.3, 0.4]), 0.0, CONFIG)
    assert (command.vx_mps, command.vy_mps) == pytest.approx((0.15, 0.2), abs=1e-12)
    command = scaled_heading_command(np.array([-0.5, 0.1]), 0.0, CONFIG)
    assert (command.vx_mps, command.vy_mps) == pytest.approx((-0.25, 0.05), abs=1e-12)
    yaw = math.radians(30.0)  # the world +y velocity seen from a heading turned 30 degrees left
    command = scaled_heading_command(np.array([0.0, 0.1]), yaw, CONFIG)
    assert (command.vx_mps, command.vy_mps) == pytest.approx((0.05, 0.1 * math.cos(yaw)))
    assert scaled_heading_command(np.zeros(2), 0.0, CONFIG).vx_mps == 0.0


def test_guidance_follows_its_path_with_the_scaled_command() -> None:
    path = ArcLengthPath.from_path(np.array([[0.0, 0.0], [0.0, 4.0], [4.0, 4.0]]))
    guidance = Guidance((4.0, 4.0), NO_OBSTACLES, ROBOT_M, CONFIG, path=path, following=GAINS)
    command = guidance.command(np.array([0.0, 1.0]), 0.0)  # walking the sideways leg
    assert (command.vx_mps, command.vy_mps) == pytest.approx((0.0, 0.2), abs=1e-12)
    with pytest.raises(PlanningInputError, match="not both"):
        Guidance((4.0, 4.0), NO_OBSTACLES, ROBOT_M, CONFIG,
                 reference=PathReference.from_path(path.points_m[1:]), path=path)  # fmt: skip
