"""The exact shortest path around circles (tangent visibility graph), Theta* and shortcuts.

References: closed-form geometry for one circle, and a brute-force visibility graph over the
vertices of polygons circumscribed about the inflated circles (every chord between polygon
vertices that clears the circles is a valid path, so its shortest length is an upper bound
that converges to the exact length from above as the polygons get finer).
"""

from __future__ import annotations

import heapq
import math

import numpy as np
import pytest

from planning.errors import NoPathError, PlanningInputError
from planning.paths.path_geometry import (
    min_clearance_m,
    path_length_m,
    segment_clearances_m,
    shortcut_path,
)
from planning.paths.scene import Scene
from planning.paths.scene_generation import (
    blocked_line_scene,
    enclosed_goal_scene,
    random_scene,
    u_pocket_scene,
)
from planning.paths.shortest_path import shortest_path
from planning.paths.theta_star import plan_theta_star

POLYGON_VERTICES = 128
"""Vertices of each circumscribed polygon of the brute force; its vertex radius exceeds the
circle's by 1 / cos(pi / 128) - 1 = 3.0e-4, which bounds the brute force's relative excess."""
BRUTE_FORCE_RTOL = 1e-3


def one_circle_length(start, goal, centre, radius) -> float:
    """Closed form: tangent + arc + tangent around one circle blocking the straight line."""
    d1 = math.dist(start, centre)
    d2 = math.dist(goal, centre)
    a = np.subtract(start, centre)
    b = np.subtract(goal, centre)
    between = math.acos(float(a @ b) / (d1 * d2))
    arc = between - math.acos(radius / d1) - math.acos(radius / d2)
    return math.sqrt(d1**2 - radius**2) + math.sqrt(d2**2 - radius**2) + radius * arc


def brute_force_length(scene: Scene, vertices: int = POLYGON_VERTICES) -> float:
    """Shortest path through circumscribed-polygon vertices (an upper bound), or inf."""
    circles = scene.obstacle_array.copy()
    circles[:, 2] += scene.robot_radius_m
    points = [np.asarray(scene.start), np.asarray(scene.goal)]
    angles = 2.0 * np.pi * np.arange(vertices) / vertices
    for cx, cy, radius in circles:
        outer = radius / math.cos(math.pi / vertices) * (1.0 + 1e-12)
        for p in np.column_stack((cx + outer * np.cos(angles), cy + outer * np.sin(angles))):
            if np.all(np.hypot(*(circles[:, :2] - p).T) >= circles[:, 2]):
                points.append(p)
    points = np.array(points)
    first, second = np.triu_indices(len(points), 1)
    free = segment_clearances_m(points[first], points[second], circles, 0.0) >= 0.0
    adjacent: list[list[tuple[int, float]]] = [[] for _ in points]
    for i, j in zip(first[free], second[free], strict=True):
        length = float(np.linalg.norm(points[i] - points[j]))
        adjacent[i].append((j, length))
        adjacent[j].append((i, length))
    cost = [math.inf] * len(points)
    cost[0] = 0.0
    heap = [(0.0, 0)]
    while heap:
        g, node = heapq.heappop(heap)
        if g > cost[node]:
            continue
        for other, length in adjacent[node]:
            if g + length < cost[other]:
                cost[other] = g + length
                heapq.heappush(heap, (cost[other], other))
    return cost[1]


@pytest.mark.parametrize(
    ("start", "goal", "centre", "radius"),
    [((-3.0, 0.0), (3.0, 0.0), (0.0, 0.0), 1.0), ((-2.0, 0.3), (4.0, -0.5), (0.5, 0.1), 1.3)],
)
def test_one_circle_matches_the_closed_form(start, goal, centre, radius) -> None:
    robot_radius_m = 0.25
    scene = Scene(
        start=start,
        goal=goal,
        obstacles=((*centre, radius - robot_radius_m),),
        robot_radius_m=robot_radius_m,
        bounds=(-6.0, 6.0, -6.0, 6.0),
    )
    exact = shortest_path(scene)
    expected = one_circle_length(start, goal, centre, radius)
    assert exact.length_m == pytest.approx(expected, rel=1e-12)
    assert exact.arc_length_m > 0.0 and exact.within_bounds
    np.testing.assert_allclose(exact.path_m[[0, -1]], [start, goal])
    # the drawn polyline is inscribed in the arc, so slightly shorter than the exact length
    assert expected * (1 - 1e-3) < path_length_m(exact.path_m) <= expected


def test_unobstructed_scene_gives_the_straight_line() -> None:
    scene = Scene(
        start=(0.0, 0.0),
        goal=(5.0, 1.0),
        obstacles=((2.5, 3.0, 0.5),),
        robot_radius_m=0.25,
        bounds=(-1.0, 6.0, -1.0, 5.0),
    )
    exact = shortest_path(scene)
    assert exact.length_m == pytest.approx(math.hypot(5.0, 1.0), rel=1e-15)
    assert exact.arc_length_m == 0.0


@pytest.mark.parametrize("seed", range(4))
def test_random_overlapping_circles_match_the_brute_force(seed: int) -> None:
    rng = np.random.default_rng(seed)
    obstacles = []
    while len(obstacles) < 5:  # circles may overlap each other, not the start or goal
        x, y, r = rng.uniform(1.0, 5.0), rng.uniform(-1.5, 1.5), rng.uniform(0.3, 0.9)
        if math.hypot(x, y) > r + 0.4 and math.hypot(x - 6.0, y - 0.2) > r + 0.4:
            obstacles.append((float(x), float(y), float(r)))
    scene = Scene(
        start=(0.0, 0.0),
        goal=(6.0, 0.2),
        obstacles=tuple(obstacles),
        robot_radius_m=0.2,
        bounds=(-5.0, 11.0, -8.0, 8.0),
    )
    brute = brute_force_length(scene)
    exact = shortest_path(scene).length_m
    assert exact <= brute + 1e-9
    assert exact == pytest.approx(brute, rel=BRUTE_FORCE_RTOL)


def test_a_wall_of_overlapping_circles_is_passed_around_its_end() -> None:
    wall = tuple((3.0, y, 0.4) for y in np.arange(-2.0, 2.01, 0.4))
    scene = Scene(
        start=(0.0, 0.0),
        goal=(6.0, 0.0),
        obstacles=wall,
        robot_radius_m=0.1,
        bounds=(-2.0, 8.0, -5.0, 5.0),
    )
    exact = shortest_path(scene)
    assert exact.length_m == pytest.approx(brute_force_length(scene), rel=BRUTE_FORCE_RTOL)
    # it rounds the wall's end circle (arc sampled every 5 degrees: within 1 mm of its apex)
    assert np.max(np.abs(exact.path_m[:, 1])) == pytest.approx(2.0 + 0.4 + 0.1, abs=1e-3)


def test_an_arc_covered_by_a_smaller_disc_is_not_followed() -> None:
    # the tangents from start and goal touch the big circle at about 104 and 76 degrees; the
    # arc between them runs under a small disc on its top, which the path must go over
    scene = Scene(
        start=(-3.0, 0.3),
        goal=(3.0, 0.3),
        obstacles=((0.0, 0.0, 0.9), (0.0, 1.0, 0.1)),
        robot_radius_m=0.1,
        bounds=(-4.0, 4.0, -3.0, 3.0),
    )
    exact = shortest_path(scene)
    assert exact.length_m == pytest.approx(brute_force_length(scene), rel=BRUTE_FORCE_RTOL)
    assert np.max(exact.path_m[:, 1]) > 1.1


def test_enclosed_goal_is_proven_unreachable() -> None:
    with pytest.raises(NoPathError, match="separate the goal"):
        shortest_path(enclosed_goal_scene())


@pytest.mark.parametrize("seed", range(3))
def test_every_grid_planner_is_at_least_the_exact_length(seed: int) -> None:
    from planning.paths.astar import plan_astar

    scene = random_scene(np.random.default_rng(seed))
    exact = shortest_path(scene).length_m
    theta = plan_theta_star(scene)
    astar = path_length_m(plan_astar(scene).path_m)
    assert exact <= theta.length_m <= 1.1 * exact
    assert exact <= astar
    assert min_clearance_m(theta.path_m, scene.obstacle_array, scene.robot_radius_m) >= 0.0


@pytest.mark.parametrize("make_scene", [blocked_line_scene, u_pocket_scene])
def test_theta_star_is_near_the_exact_length_on_the_traps(make_scene) -> None:
    scene = make_scene()
    theta = plan_theta_star(scene)
    exact = shortest_path(scene).length_m
    assert exact <= theta.length_m <= 1.02 * exact
    np.testing.assert_allclose(theta.path_m[[0, -1]], [scene.start, scene.goal])


def test_theta_star_reports_an_enclosed_goal() -> None:
    with pytest.raises(NoPathError):
        plan_theta_star(enclosed_goal_scene())


def test_shortcut_keeps_the_gap_and_never_lengthens() -> None:
    scene = u_pocket_scene()
    from planning.paths.apf import EscapeConfig, plan_apf

    path = plan_apf(scene, escape=EscapeConfig()).path_m
    obstacles, robot = scene.obstacle_array, scene.robot_radius_m
    before = min_clearance_m(path, obstacles, robot)
    for gap in (0.0, 0.1, 0.2):
        short = shortcut_path(path, obstacles, robot, min_gap_m=gap)
        assert path_length_m(short) <= path_length_m(path)
        assert min_clearance_m(short, obstacles, robot) >= min(gap, before) - 1e-12
        np.testing.assert_array_equal(short[[0, -1]], path[[0, -1]])
    with pytest.raises(PlanningInputError, match="min_gap_m"):
        shortcut_path(path, obstacles, robot, min_gap_m=-0.1)
