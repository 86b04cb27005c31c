"""Any-angle grid planner: Lazy Theta* with exact line of sight, then shortcuts.

The search runs on the occupancy grid of :mod:`planning.paths.astar` (same cells, same
resolution): a vertex is the centre of a free cell, except that the start and goal cells use
the exact start and goal points. Lazy Theta* (Nash, Koenig and Tovey 2010) lets a vertex take
any earlier vertex as its parent when the straight segment between them is free, so paths are
not restricted to the 8 grid headings. Line of sight is checked exactly against the obstacle
discs grown by the robot radius (not by rasterising the segment), so a segment counts as free
when its gap to every obstacle is >= 0. Costs and the heuristic are Euclidean distances in
metres (the heuristic is consistent). A final pass of :func:`planning.paths.path_geometry.
shortcut_path` with zero gap removes the vertices that the search left on straight runs.

Grid moves between adjacent free cells (with the corner rule of :mod:`planning.paths.astar`) stay
inside free cells, so every returned segment has a gap >= 0 to every inflated obstacle.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np

from planning.errors import NoPathError
from planning.paths.astar import AstarConfig, endpoint_cells
from planning.paths.path_geometry import path_length_m, shortcut_path
from planning.paths.scene import Scene

_NEIGHBOURS = tuple(
    (d_row, d_col) for d_row in (-1, 0, 1) for d_col in (-1, 0, 1) if d_row or d_col
)


@dataclass(frozen=True)
class ThetaStarResult:
    """Outcome of :func:`plan_theta_star`.

    Attributes:
        path_m: Waypoints (x, y), metres, world frame, from the exact start to the exact goal.
        length_m: Path length (m).
        expanded: Number of vertices taken off the open list.
    """

    path_m: np.ndarray
    length_m: float
    expanded: int


def plan_theta_star(scene: Scene, *, config: AstarConfig | None = None) -> ThetaStarResult:
    """Plan from ``scene.start`` to ``scene.goal`` with Lazy Theta* (module docstring).

    Raises:
        PlanningInputError: If the start or goal cell overlaps an inflated obstacle at this
            resolution.
        NoPathError: If the goal is unreachable on the grid.
    """
    config = config or AstarConfig()
    occupied, start, goal = endpoint_cells(scene, config)
    rows, cols = occupied.shape
    res = config.resolution_m
    x_min, _, y_min, _ = scene.bounds
    start_index, goal_index = start[0] * cols + start[1], goal[0] * cols + goal[1]
    exact = {start_index: scene.start, goal_index: scene.goal}
    free = (~occupied).ravel().tolist()
    circles = [
        (float(cx), float(cy), float(r) + scene.robot_radius_m) for cx, cy, r in scene.obstacles
    ]

    def position(index: int) -> tuple[float, float]:
        if index in exact:
            return exact[index]
        row, col = divmod(index, cols)
        return (x_min + res * (col + 0.5), y_min + res * (row + 0.5))

    def distance(a: int, b: int) -> float:
        (ax, ay), (bx, by) = position(a), position(b)
        return math.hypot(bx - ax, by - ay)

    def line_of_sight(a: int, b: int) -> bool:
        return _segment_free(position(a), position(b), circles)

    goal_xy = scene.goal
    cost = {start_index: 0.0}
    parent = {start_index: start_index}
    closed: set[int] = set()
    heap = [(distance(start_index, goal_index), start_index)]
    expanded = 0
    while heap:
        _, index = heapq.heappop(heap)
        if index in closed:
            continue
        row, col = divmod(index, cols)
        neighbours = [
            (n_row * cols + n_col, d_row, d_col)
            for d_row, d_col in _NEIGHBOURS
            if 0 <= (n_row := row + d_row) < rows
            and 0 <= (n_col := col + d_col) < cols
            and free[n_row * cols + n_col]
            and (not (d_row and d_col) or (free[row * cols + n_col] and free[n_row * cols + col]))
        ]
        if not line_of_sight(parent[index], index):
            # Lazy Theta*: the assumed parent is not visible; take the best closed grid neighbour
            best = min((cost[n] + distance(n, index), n) for n, _, _ in neighbours if n in closed)
            cost[index], parent[index] = best
        closed.add(index)
        expanded += 1
        if index == goal_index:
            break
        base = parent[index]
        for n_index, _, _ in neighbours:
            if n_index in closed:
                continue
            candidate = cost[base] + distance(base, n_index)
            if candidate < cost.get(n_index, math.inf):
                cost[n_index], parent[n_index] = candidate, base
                x, y = position(n_index)
                heur = math.hypot(goal_xy[0] - x, goal_xy[1] - y)
                heapq.heappush(heap, (candidate + heur, n_index))
    if goal_index not in closed:
        raise NoPathError(
            f"goal {scene.goal} is unreachable from start {scene.start} "
            f"(robot radius {scene.robot_radius_m} m, grid {res} m)"
        )
    chain = [goal_index]
    while chain[-1] != start_index:
        chain.append(parent[chain[-1]])
    path = np.array([position(index) for index in reversed(chain)], dtype=float)
    path = shortcut_path(path, scene.obstacle_array, scene.robot_radius_m, min_gap_m=0.0)
    return ThetaStarResult(path_m=path, length_m=path_length_m(path), expanded=expanded)


def _segment_free(
    a: tuple[float, float], b: tuple[float, float], circles: list[tuple[float, float, float]]
) -> bool:
    """True if the segment ``a -> b`` enters no inflated circle (x, y, radius), metres."""
    ax, ay = a
    dx, dy = b[0] - ax, b[1] - ay
    length2 = dx * dx + dy * dy
    for cx, cy, radius in circles:
        rx, ry = cx - ax, cy - ay
        t = 0.0 if length2 == 0.0 else max(0.0, min(1.0, (rx * dx + ry * dy) / length2))
        ex, ey = rx - t * dx, ry - t * dy
        if ex * ex + ey * ey < radius * radius:
            return False
    return True
