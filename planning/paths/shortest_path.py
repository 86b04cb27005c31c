"""Exact shortest path of a disc robot around circular obstacles (tangent visibility graph).

Frame and units: the scene's world frame, metres. Each obstacle is grown by the robot radius,
so the robot is a point and the free space is the plane outside the open inflated discs (a path
may touch an inflated circle: zero gap). A shortest path in this free space is a chain of
straight segments tangent to the circles (or ending at the start and goal) joined by arcs
along circle boundaries that no other disc covers (Chew 1985; the *tangent visibility graph*).
The graph's nodes are the start, the goal and every tangent point that lies outside all other
discs; its edges are

* the straight segments between the start, the goal and the circles (two tangents from a point
  to a circle, four bitangents between two disjoint circles, two between overlapping ones),
  kept only if they do not enter any inflated disc, and
* the arcs between angularly adjacent tangent points on one circle, kept only if no other disc
  covers any part of them, with the length ``radius * angle``.

Dijkstra's algorithm on this graph gives the exact shortest length. The scene bounds are not
obstacles here: the result is the shortest path in the unbounded plane, a lower bound on every
path inside the bounds and equal to the shortest bounded path when it stays inside them
(:attr:`ExactPath.within_bounds`). "Unreachable" here is a proof that no planner can reach the
goal, in or out of the bounds.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np

from planning.errors import NoPathError, require_numbers
from planning.paths.path_geometry import segment_clearances_m
from planning.paths.scene import Scene

_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class ExactPathConfig:
    """Numerical settings of :func:`shortest_path`.

    Attributes:
        tolerance_m: A segment or tangent point may come this close inside an inflated disc
            and still count as touching it (round-off of the tangent construction), metres.
        arc_step_rad: Angular spacing of the points that sample an arc in
            :attr:`ExactPath.path_m` (radians); the length is exact regardless.
    """

    tolerance_m: float = 1e-9
    arc_step_rad: float = math.radians(5.0)

    def __post_init__(self) -> None:
        require_numbers(self, ("tolerance_m", "arc_step_rad"), positive=True)


@dataclass(frozen=True)
class ExactPath:
    """Outcome of :func:`shortest_path`.

    Attributes:
        length_m: Exact length of the shortest path (m).
        path_m: The path as a polyline, shape (N, 2), metres, world frame: the tangent
            segments exactly, each arc sampled every ``arc_step_rad`` on the circle.
        arc_length_m: Part of ``length_m`` along circle arcs (m).
        within_bounds: True if the path stays inside the scene bounds, so that it is also
            the shortest path inside them.
        nodes: Number of graph nodes (start, goal and valid tangent points).
        edges: Number of graph edges (free segments and free arcs).
    """

    length_m: float
    path_m: np.ndarray
    arc_length_m: float
    within_bounds: bool
    nodes: int
    edges: int


def shortest_path(scene: Scene, *, config: ExactPathConfig | None = None) -> ExactPath:
    """Exact shortest path from ``scene.start`` to ``scene.goal`` (see the module docstring).

    Raises:
        NoPathError: If the inflated discs separate the goal from the start.
    """
    config = config or ExactPathConfig()
    graph = _TangentGraph(scene, config)
    chain, length_m = graph.dijkstra()
    path_m, arc_length_m = graph.polyline(chain)
    x_min, x_max, y_min, y_max = scene.bounds
    slack = config.tolerance_m
    within = bool(
        np.all(path_m[:, 0] >= x_min - slack)
        and np.all(path_m[:, 0] <= x_max + slack)
        and np.all(path_m[:, 1] >= y_min - slack)
        and np.all(path_m[:, 1] <= y_max + slack)
    )
    return ExactPath(
        length_m=length_m,
        path_m=path_m,
        arc_length_m=arc_length_m,
        within_bounds=within,
        nodes=len(graph.points),
        edges=graph.edge_count,
    )


class _TangentGraph:
    """Nodes, free segments and free arcs of the tangent visibility graph of one scene."""

    def __init__(self, scene: Scene, config: ExactPathConfig) -> None:
        obstacles = scene.obstacle_array
        self.config = config
        self.circles = np.column_stack(
            (obstacles[:, :2], obstacles[:, 2] + scene.robot_radius_m)
        ).reshape(-1, 3)
        self.points: list[np.ndarray] = [
            np.asarray(scene.start, dtype=float),
            np.asarray(scene.goal, dtype=float),
        ]
        self.circle_of: list[int] = [-1, -1]
        self.angle_of: list[float] = [0.0, 0.0]
        self.adjacent: list[dict[int, tuple[float, int, float]]] = [{}, {}]
        self.edge_count = 0
        self._covered = [self._covered_intervals(i) for i in range(len(self.circles))]
        self._add_segments(self._candidate_segments())
        self._add_arcs()

    # -- construction -------------------------------------------------------------------------

    def _candidate_segments(self) -> list[tuple[int, float, int, float]]:
        """(circle or -1 start / -2 goal, angle, circle or end, angle) of every tangent line."""
        candidates: list[tuple[int, float, int, float]] = [(-1, 0.0, -2, 0.0)]
        for end, point in ((-1, self.points[0]), (-2, self.points[1])):
            for i, (cx, cy, radius) in enumerate(self.circles):
                distance = math.hypot(point[0] - cx, point[1] - cy)
                if distance <= radius:
                    continue
                toward = math.atan2(point[1] - cy, point[0] - cx)
                half = math.acos(radius / distance)
                candidates += [(end, 0.0, i, toward + half), (end, 0.0, i, toward - half)]
        count = len(self.circles)
        for i in range(count):
            for j in range(i + 1, count):
                candidates += _bitangents(self.circles[i], self.circles[j], i, j)
        return candidates

    def _node(self, circle: int, angle_rad: float) -> int | None:
        """Node index of a start/goal (circle -1 / -2) or of a tangent point; None if the
        tangent point lies inside another inflated disc."""
        if circle == -1:
            return 0
        if circle == -2:
            return 1
        cx, cy, radius = self.circles[circle]
        angle_rad = angle_rad % _TWO_PI
        point = np.array([cx + radius * math.cos(angle_rad), cy + radius * math.sin(angle_rad)])
        others = np.delete(self.circles, circle, axis=0)
        if len(others) and np.any(
            np.linalg.norm(others[:, :2] - point, axis=1) < others[:, 2] - self.config.tolerance_m
        ):
            return None
        self.points.append(point)
        self.circle_of.append(circle)
        self.angle_of.append(angle_rad)
        self.adjacent.append({})
        return len(self.points) - 1

    def _add_segments(self, candidates: list[tuple[int, float, int, float]]) -> None:
        pairs = []
        for first, first_angle, second, second_angle in candidates:
            a = self._node(first, first_angle)
            b = self._node(second, second_angle) if a is not None else None
            if a is not None and b is not None:
                pairs.append((a, b))
        if not pairs:
            return
        index = np.array(pairs)
        points = np.array(self.points)
        gaps = segment_clearances_m(points[index[:, 0]], points[index[:, 1]], self.circles, 0.0)
        free = gaps >= -self.config.tolerance_m
        for (a, b), ok in zip(pairs, free, strict=True):
            if ok:
                self._edge(a, b, float(np.linalg.norm(points[a] - points[b])), -1, 0.0)

    def _add_arcs(self) -> None:
        """Arcs between angularly adjacent tangent points of each circle, if uncovered."""
        by_circle: dict[int, list[int]] = {}
        for node, circle in enumerate(self.circle_of):
            if circle >= 0:
                by_circle.setdefault(circle, []).append(node)
        for circle, nodes in by_circle.items():
            if len(nodes) < 2:
                continue
            nodes.sort(key=lambda node: self.angle_of[node])
            radius = float(self.circles[circle, 2])
            for k, a in enumerate(nodes):
                b = nodes[(k + 1) % len(nodes)]
                sweep = (self.angle_of[b] - self.angle_of[a]) % _TWO_PI
                if self._arc_free(circle, self.angle_of[a], sweep):
                    self._edge(a, b, radius * sweep, circle, sweep)

    def _covered_intervals(self, circle: int) -> list[tuple[float, float]] | None:
        """Angular intervals (start, sweep) of ``circle`` inside other discs; None if all of it."""
        cx, cy, radius = self.circles[circle]
        intervals = []
        for k, (kx, ky, other) in enumerate(self.circles):
            if k == circle:
                continue
            distance = math.hypot(kx - cx, ky - cy)
            if distance + radius <= other:
                return None
            if distance >= radius + other or distance + other <= radius:
                continue
            cosine = (distance**2 + radius**2 - other**2) / (2.0 * distance * radius)
            half = math.acos(min(1.0, max(-1.0, cosine)))
            toward = math.atan2(ky - cy, kx - cx)
            intervals.append(((toward - half) % _TWO_PI, 2.0 * half))
        return intervals

    def _arc_free(self, circle: int, start_rad: float, sweep_rad: float) -> bool:
        """True if no other disc covers the open arc from ``start_rad`` counter-clockwise."""
        intervals = self._covered[circle]
        if intervals is None:
            return False
        slack = self.config.tolerance_m / float(self.circles[circle, 2])
        for begin, width in intervals:
            offset = (begin - start_rad) % _TWO_PI
            # overlap of [0, sweep] with [offset, offset + width] on the circle
            if offset < sweep_rad - slack or offset + width > _TWO_PI + slack:
                return False
        return True

    def _edge(self, a: int, b: int, length_m: float, circle: int, sweep_rad: float) -> None:
        """Add an undirected edge; an arc's ``sweep_rad`` is signed from ``a`` to ``b``
        (positive counter-clockwise). Of parallel edges the shorter is kept."""
        if a == b:
            return
        self.edge_count += 1
        for u, v, sweep in ((a, b, sweep_rad), (b, a, -sweep_rad)):
            known = self.adjacent[u].get(v)
            if known is None or length_m < known[0]:
                self.adjacent[u][v] = (length_m, circle, sweep)

    # -- search ------------------------------------------------------------------------------

    def dijkstra(self) -> tuple[list[int], float]:
        """Node chain from the start (0) to the goal (1) and its length (m)."""
        cost = [math.inf] * len(self.points)
        parent = [-1] * len(self.points)
        cost[0] = 0.0
        heap = [(0.0, 0)]
        while heap:
            g, node = heapq.heappop(heap)
            if g > cost[node]:
                continue
            if node == 1:
                break
            for other, (length_m, _, _) in self.adjacent[node].items():
                if g + length_m < cost[other]:
                    cost[other] = g + length_m
                    parent[other] = node
                    heapq.heappush(heap, (cost[other], other))
        if math.isinf(cost[1]):
            raise NoPathError(
                "the inflated obstacles separate the goal from the start: no path exists"
            )
        chain = [1]
        while chain[-1] != 0:
            chain.append(parent[chain[-1]])
        return chain[::-1], cost[1]

    def polyline(self, chain: list[int]) -> tuple[np.ndarray, float]:
        """Points of the node chain with arcs sampled, and the total arc length (m)."""
        points = [self.points[chain[0]]]
        arc_length_m = 0.0
        for a, b in zip(chain[:-1], chain[1:], strict=True):
            length_m, circle, sweep = self.adjacent[a][b]
            if circle >= 0:
                arc_length_m += length_m
                cx, cy, radius = self.circles[circle]
                count = int(abs(sweep) // self.config.arc_step_rad)
                angles = self.angle_of[a] + sweep * np.arange(1, count + 1) / (count + 1)
                points.extend(np.column_stack((cx + radius * np.cos(angles),
                                               cy + radius * np.sin(angles))))  # fmt: skip
            points.append(self.points[b])
        return np.array(points), arc_length_m


def _bitangents(
    first: np.ndarray, second: np.ndarray, i: int, j: int
) -> list[tuple[int, float, int, float]]:
    """(i, angle on i, j, angle on j) of the outer and (if disjoint) inner common tangents."""
    (xi, yi, ri), (xj, yj, rj) = first, second
    distance = math.hypot(xj - xi, yj - yi)
    toward = math.atan2(yj - yi, xj - xi)
    lines = []
    if distance > abs(ri - rj):
        half = math.acos((ri - rj) / distance)
        lines += [(i, toward + half, j, toward + half), (i, toward - half, j, toward - half)]
    if distance > ri + rj:
        half = math.acos((ri + rj) / distance)
        lines += [
            (i, toward + half, j, toward + half + math.pi),
            (i, toward - half, j, toward - half + math.pi),
        ]
    return lines
