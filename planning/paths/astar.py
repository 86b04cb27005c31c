"""A* on an 8-connected occupancy grid with obstacles inflated by the robot radius.

Grid frame: cell (row, col) covers ``x in [x_min + col*res, x_min + (col+1)*res)`` and
``y in [y_min + row*res, y_min + (row+1)*res)`` of the scene bounds (world frame, metres).
A cell is occupied when it overlaps any obstacle disc grown by the robot radius. Moves go to
the 8 neighbours (cost 1 straight, sqrt(2) diagonal, in cells); a diagonal move is allowed only
if both cells it cuts past are free. Hence every point of a returned path is outside every
inflated obstacle. The heuristic is the octile distance, which is admissible and consistent on
this graph, so the returned cost is optimal.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np

from planning.errors import NoPathError, PlanningInputError
from planning.paths.scene import Scene

_SQRT2 = math.sqrt(2.0)
_MOVES = tuple(
    (d_row, d_col, _SQRT2 if d_row and d_col else 1.0)
    for d_row in (-1, 0, 1)
    for d_col in (-1, 0, 1)
    if d_row or d_col
)

Cell = tuple[int, int]


@dataclass(frozen=True)
class AstarConfig:
    """Grid parameters.

    Attributes:
        resolution_m: Side of a square grid cell (m).
    """

    resolution_m: float = 0.05

    def __post_init__(self) -> None:
        if not (math.isfinite(self.resolution_m) and self.resolution_m > 0.0):
            raise PlanningInputError(f"resolution_m must be > 0, got {self.resolution_m}")


@dataclass(frozen=True)
class GridPath:
    """Cell path found by :func:`astar_grid`.

    Attributes:
        cells: Visited cells (row, col), shape (K, 2), from start to goal inclusive.
        cost_cells: Path cost in cell widths (1 per straight move, sqrt(2) per diagonal).
        expanded: Number of cells taken off the open list.
    """

    cells: np.ndarray
    cost_cells: float
    expanded: int


@dataclass(frozen=True)
class AstarResult:
    """Outcome of :func:`plan_astar`.

    Attributes:
        path_m: Waypoints (x, y) in metres, world frame: the exact start, the cell centres, the
            exact goal; shape (K + 2, 2).
        cost_m: Grid path cost in metres (cell-centre to cell-centre moves).
        expanded: Number of cells taken off the open list.
    """

    path_m: np.ndarray
    cost_m: float
    expanded: int


def octile_distance(a: Cell, b: Cell) -> float:
    """Octile distance between two cells, in cell widths.

    >>> round(octile_distance((0, 0), (3, 1)), 6)
    3.414214
    """
    d_row, d_col = abs(a[0] - b[0]), abs(a[1] - b[1])
    return max(d_row, d_col) + (_SQRT2 - 1.0) * min(d_row, d_col)


def occupancy_grid(scene: Scene, config: AstarConfig) -> np.ndarray:
    """Boolean grid (rows = y, cols = x), True where a cell overlaps an inflated obstacle."""
    x_min, x_max, y_min, y_max = scene.bounds
    res = config.resolution_m
    cols = math.ceil((x_max - x_min) / res - 1e-9)
    rows = math.ceil((y_max - y_min) / res - 1e-9)
    x_lo = x_min + res * np.arange(cols)
    y_lo = y_min + res * np.arange(rows)
    occupied = np.zeros((rows, cols), dtype=bool)
    for cx, cy, radius in scene.obstacles:
        inflated = radius + scene.robot_radius_m
        dx = np.clip(cx, x_lo, x_lo + res) - cx
        dy = np.clip(cy, y_lo, y_lo + res) - cy
        occupied |= dy[:, None] ** 2 + dx[None, :] ** 2 < inflated**2
    return occupied


def astar_grid(occupied: np.ndarray, start: Cell, goal: Cell) -> GridPath:
    """Shortest 8-connected path on a boolean grid with a binary heap (``heapq``).

    Args:
        occupied: Boolean array (rows, cols), True for blocked cells.
        start: Start cell (row, col).
        goal: Goal cell (row, col).

    Returns:
        The optimal cell path and its cost.

    Raises:
        PlanningInputError: If start or goal is off the grid or on a blocked cell.
        NoPathError: If no path joins start and goal.
    """
    grid = np.asarray(occupied, dtype=bool)
    rows, cols = grid.shape
    for name, (row, col) in (("start", start), ("goal", goal)):
        if not (0 <= row < rows and 0 <= col < cols):
            raise PlanningInputError(f"{name} cell {(row, col)} is off the {rows}x{cols} grid")
        if grid[row, col]:
            raise PlanningInputError(f"{name} cell {(row, col)} is occupied")
    free = (~grid).ravel().tolist()
    start_index, goal_index = start[0] * cols + start[1], goal[0] * cols + goal[1]
    cost = [math.inf] * (rows * cols)
    parent = [-1] * (rows * cols)
    closed = bytearray(rows * cols)
    cost[start_index] = 0.0
    heap = [(octile_distance(start, goal), 0.0, start_index)]
    expanded = 0
    while heap:
        _, g, index = heapq.heappop(heap)
        if closed[index]:
            continue
        closed[index] = 1
        expanded += 1
        if index == goal_index:
            break
        row, col = divmod(index, cols)
        for d_row, d_col, step in _MOVES:
            n_row, n_col = row + d_row, col + d_col
            if not (0 <= n_row < rows and 0 <= n_col < cols):
                continue
            n_index = n_row * cols + n_col
            if not free[n_index] or closed[n_index]:
                continue
            if d_row and d_col and not (free[row * cols + n_col] and free[n_row * cols + col]):
                continue
            n_cost = g + step
            if n_cost < cost[n_index]:
                cost[n_index] = n_cost
                parent[n_index] = index
                f = n_cost + octile_distance((n_row, n_col), goal)
                heapq.heappush(heap, (f, n_cost, n_index))
    if not closed[goal_index]:
        raise NoPathError(f"no path from cell {start} to cell {goal}: the goal is unreachable")
    chain = [goal_index]
    while chain[-1] != start_index:
        chain.append(parent[chain[-1]])
    cells = np.array([divmod(index, cols) for index in reversed(chain)], dtype=int)
    return GridPath(cells=cells, cost_cells=cost[goal_index], expanded=expanded)


def endpoint_cells(scene: Scene, config: AstarConfig) -> tuple[np.ndarray, Cell, Cell]:
    """The inflated occupancy grid and the start and goal cells of ``scene``.

    Raises:
        PlanningInputError: If the start or goal cell overlaps an inflated obstacle at this
            resolution (the point itself is free but closer than one cell to an obstacle).
    """
    occupied = occupancy_grid(scene, config)
    res = config.resolution_m
    start = cell_of(scene, scene.start, occupied.shape, res)
    goal = cell_of(scene, scene.goal, occupied.shape, res)
    for name, point, cell in (("start", scene.start, start), ("goal", scene.goal, goal)):
        if occupied[cell]:
            raise PlanningInputError(
                f"{name} {point} is free but its {res} m grid cell overlaps an obstacle "
                "inflated by the robot radius; use a finer resolution_m"
            )
    return occupied, start, goal


def plan_astar(scene: Scene, *, config: AstarConfig | None = None) -> AstarResult:
    """Plan from ``scene.start`` to ``scene.goal`` on the inflated occupancy grid.

    Raises:
        PlanningInputError: If the start or goal cell overlaps an inflated obstacle at this
            resolution (the point itself is free but closer than one cell to an obstacle).
        NoPathError: If the goal is unreachable.
    """
    config = config or AstarConfig()
    occupied, start, goal = endpoint_cells(scene, config)
    res = config.resolution_m
    x_min, _, y_min, _ = scene.bounds
    try:
        grid_path = astar_grid(occupied, start, goal)
    except NoPathError as error:
        raise NoPathError(
            f"goal {scene.goal} is unreachable from start {scene.start} "
            f"(robot radius {scene.robot_radius_m} m, grid {res} m)"
        ) from error
    centres = np.column_stack(
        (x_min + res * (grid_path.cells[:, 1] + 0.5), y_min + res * (grid_path.cells[:, 0] + 0.5))
    )
    path = np.vstack((scene.start, centres, scene.goal))
    return AstarResult(path_m=path, cost_m=grid_path.cost_cells * res, expanded=grid_path.expanded)


def cell_of(scene: Scene, point: tuple[float, float], shape: tuple[int, int], res: float) -> Cell:
    """Grid cell (row, col) holding ``point`` (metres) on a grid of ``shape`` and side ``res``."""
    x_min, _, y_min, _ = scene.bounds
    row = min(int((point[1] - y_min) / res), shape[0] - 1)
    col = min(int((point[0] - x_min) / res), shape[1] - 1)
    return (row, col)
