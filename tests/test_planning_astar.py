"""A* on the occupancy grid: optimality against Dijkstra, blocked goals, paths in metres."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from planning.errors import NoPathError, PlanningInputError
from planning.paths.astar import (
    AstarConfig,
    astar_grid,
    occupancy_grid,
    octile_distance,
    plan_astar,
)
from planning.paths.path_geometry import min_clearance_m, path_length_m
from planning.paths.scene import Scene
from planning.paths.scene_generation import blocked_line_scene, enclosed_goal_scene, u_pocket_scene

COST_ATOL = 1e-9  # both costs are sums of 1 and sqrt(2); only round-off may differ


def dijkstra_cost(occupied: np.ndarray, start: tuple[int, int], goal: tuple[int, int]) -> float:
    """Reference cost: scipy Dijkstra on the same 8-connected graph (no corner cutting)."""
    rows, cols = occupied.shape
    sources, targets, weights = [], [], []
    for r in range(rows):
        for c in range(cols):
            if occupied[r, c]:
                continue
            for dr in (-1, 0, 1):
                for dc in (-1, 0, 1):
                    nr, nc = r + dr, c + dc
                    if (dr, dc) == (0, 0) or not (0 <= nr < rows and 0 <= nc < cols):
                        continue
                    if occupied[nr, nc]:
                        continue
                    if dr and dc and (occupied[r, nc] or occupied[nr, c]):
                        continue
                    sources.append(r * cols + c)
                    targets.append(nr * cols + nc)
                    weights.append(math.sqrt(2.0) if dr and dc else 1.0)
    graph = coo_matrix((weights, (sources, targets)), shape=(rows * cols, rows * cols)).tocsr()
    return float(dijkstra(graph, indices=start[0] * cols + start[1])[goal[0] * cols + goal[1]])


@pytest.mark.parametrize("seed", range(8))
def test_astar_cost_equals_dijkstra_on_random_grids(seed: int) -> None:
    rng = np.random.default_rng(seed)
    shape = tuple(rng.integers(15, 40, size=2))
    occupied = rng.uniform(size=shape) < rng.uniform(0.15, 0.4)
    free_cells = np.argwhere(~occupied)
    for _ in range(5):
        start, goal = (tuple(int(v) for v in free_cells[i]) for i in rng.choice(len(free_cells), 2))
        reference = dijkstra_cost(occupied, start, goal)
        if math.isinf(reference):
            with pytest.raises(NoPathError):
                astar_grid(occupied, start, goal)
            continue
        found = astar_grid(occupied, start, goal)
        assert found.cost_cells == pytest.approx(reference, abs=COST_ATOL)
        steps = np.diff(found.cells, axis=0)
        assert np.all(np.abs(steps).max(axis=1) == 1)  # 8-connected moves only
        step_costs = np.where(np.all(steps != 0, axis=1), math.sqrt(2.0), 1.0)
        assert step_costs.sum() == pytest.approx(found.cost_cells, abs=COST_ATOL)
        assert not occupied[found.cells[:, 0], found.cells[:, 1]].any()
        assert tuple(found.cells[0]) == start and tuple(found.cells[-1]) == goal


def test_astar_raises_when_a_wall_blocks_the_grid() -> None:
    occupied = np.zeros((20, 20), dtype=bool)
    occupied[:, 10] = True
    with pytest.raises(NoPathError, match="unreachable"):
        astar_grid(occupied, (5, 2), (5, 17))
    occupied[12, 10] = False  # a one-cell door
    assert astar_grid(occupied, (5, 2), (5, 17)).cost_cells == pytest.approx(
        3 + 13 * math.sqrt(2.0), abs=COST_ATOL
    )


def test_astar_refuses_diagonal_corner_cutting() -> None:
    occupied = np.array([[False, True], [True, False]])
    with pytest.raises(NoPathError):
        astar_grid(occupied, (0, 0), (1, 1))


def test_astar_rejects_start_on_blocked_cell() -> None:
    occupied = np.zeros((5, 5), dtype=bool)
    occupied[1, 1] = True
    with pytest.raises(PlanningInputError, match="start cell"):
        astar_grid(occupied, (1, 1), (4, 4))
    with pytest.raises(PlanningInputError, match="off the 5x5 grid"):
        astar_grid(occupied, (0, 0), (5, 0))


def test_octile_heuristic_is_consistent() -> None:
    rng = np.random.default_rng(1)
    for _ in range(200):
        a = tuple(int(v) for v in rng.integers(0, 30, size=2))
        b = (a[0] + int(rng.integers(-1, 2)), a[1] + int(rng.integers(-1, 2)))
        goal = tuple(int(v) for v in rng.integers(0, 30, size=2))
        move = math.sqrt(2.0) if a[0] != b[0] and a[1] != b[1] else abs(a[0] - b[0] + a[1] - b[1])
        assert octile_distance(a, goal) <= move + octile_distance(b, goal) + 1e-12


def test_occupancy_inflates_obstacles_by_robot_radius() -> None:
    scene = Scene(
        start=(0.1, 0.1),
        goal=(3.9, 3.9),
        obstacles=((2.0, 2.0, 0.5),),
        robot_radius_m=0.3,
        bounds=(0.0, 4.0, 0.0, 4.0),
    )
    res = 0.1
    occupied = occupancy_grid(scene, AstarConfig(resolution_m=res))
    assert occupied.shape == (40, 40)
    # cells x in [2.7, 2.8] next to y = 2: nearest point 0.7 m from the centre, < 0.5 + 0.3
    assert occupied[19, 27] and occupied[20, 27]
    # cell x in [2.8, 2.9]: 0.8 m away at best, touching but not overlapping, so free
    assert not occupied[20, 28]
    assert occupied.sum() > math.pi * 0.8**2 / res**2  # at least the inflated disc area


@pytest.mark.parametrize("make_scene", [blocked_line_scene, u_pocket_scene])
def test_plan_astar_path_in_metres_is_clear_and_near_optimal(make_scene) -> None:
    scene = make_scene()
    result = plan_astar(scene)
    np.testing.assert_array_equal(result.path_m[0], scene.start)
    np.testing.assert_array_equal(result.path_m[-1], scene.goal)
    assert min_clearance_m(result.path_m, scene.obstacle_array, scene.robot_radius_m) >= 0.0
    straight_m = float(np.linalg.norm(np.subtract(scene.goal, scene.start)))
    assert straight_m < path_length_m(result.path_m) < 1.5 * straight_m
    # the grid cost and the metric length differ only by the start/goal connections
    assert abs(path_length_m(result.path_m) - result.cost_m) < 2 * 0.05 * math.sqrt(2.0)


def test_plan_astar_raises_for_an_enclosed_goal() -> None:
    scene = enclosed_goal_scene()
    with pytest.raises(NoPathError, match=r"goal \(5.0, 0.0\) is unreachable"):
        plan_astar(scene)


def test_plan_astar_rejects_start_too_close_for_the_resolution() -> None:
    scene = Scene(
        start=(1.0, 0.0),
        goal=(4.0, 0.0),
        obstacles=((2.0, 0.0, 0.6),),
        robot_radius_m=0.3,
        bounds=(0.0, 5.0, -2.0, 2.0),
    )
    with pytest.raises(PlanningInputError, match="finer resolution_m"):
        plan_astar(scene, config=AstarConfig(resolution_m=0.5))
    with pytest.raises(PlanningInputError, match="resolution_m must be > 0"):
        AstarConfig(resolution_m=-1.0)
