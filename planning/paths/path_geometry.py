"""Geometry of planar polyline paths: length, turning, clearance and simplification.

A path is a float array of shape (N, 2) of waypoints (x, y) in metres, world frame.
"""

from __future__ import annotations

import math

import numpy as np

from planning.errors import PlanningInputError


def as_path(path_m: np.ndarray) -> np.ndarray:
    """Return ``path_m`` as a float (N, 2) array with N >= 1 and finite entries.

    Raises:
        PlanningInputError: If the shape is wrong or an entry is not finite.
    """
    array = np.asarray(path_m, dtype=float)
    if array.ndim != 2 or array.shape[1] != 2 or array.shape[0] == 0:
        raise PlanningInputError(f"a path must have shape (N, 2) with N >= 1, got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise PlanningInputError("a path must contain only finite coordinates")
    return array


def path_length_m(path_m: np.ndarray) -> float:
    """Sum of segment lengths in metres.

    >>> path_length_m(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0]]))
    6.0
    """
    path = as_path(path_m)
    return float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))


def total_turning_rad(path_m: np.ndarray, *, min_segment_m: float = 1e-9) -> float:
    """Sum of absolute heading changes between consecutive segments, radians.

    Segments shorter than ``min_segment_m`` are skipped (they have no heading).

    >>> round(total_turning_rad(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])), 6)
    3.141593
    """
    steps = np.diff(as_path(path_m), axis=0)
    steps = steps[np.linalg.norm(steps, axis=1) > min_segment_m]
    if len(steps) < 2:
        return 0.0
    headings = np.arctan2(steps[:, 1], steps[:, 0])
    turns = np.angle(np.exp(1j * np.diff(headings)))
    return float(np.sum(np.abs(turns)))


def min_clearance_m(path_m: np.ndarray, obstacles: np.ndarray, robot_radius_m: float) -> float:
    """Smallest gap between the robot disc and any obstacle along the whole polyline.

    The distance from each obstacle centre to each segment is exact (not sampled), so a
    segment that cuts through an obstacle between two free waypoints gives a negative value.

    Args:
        path_m: Waypoints, shape (N, 2), metres.
        obstacles: Circles, shape (M, 3): centre x, centre y, radius, metres.
        robot_radius_m: Robot disc radius, metres.

    Returns:
        min over segments and obstacles of (distance to centre - radius - robot radius), metres;
        ``inf`` if there are no obstacles.

    >>> min_clearance_m(np.array([[-1.0, 1.0], [1.0, 1.0]]), np.array([[0.0, 0.0, 0.5]]), 0.25)
    0.25
    """
    path = as_path(path_m)
    if len(path) == 1:
        return float(segment_clearances_m(path, path, obstacles, robot_radius_m)[0])
    return float(np.min(segment_clearances_m(path[:-1], path[1:], obstacles, robot_radius_m)))


def simplify_path_indices(path_m: np.ndarray, tolerance_m: float) -> np.ndarray:
    """Ramer-Douglas-Peucker simplification; returns the indices of the kept waypoints.

    The first and last waypoints are always kept; every dropped waypoint lies within
    ``tolerance_m`` of the simplified polyline.

    >>> simplify_path_indices(np.array([[0, 0], [1, 0.01], [2, 0], [2, 1]]), 0.05).tolist()
    [0, 2, 3]
    """
    path = as_path(path_m)
    if tolerance_m < 0.0:
        raise PlanningInputError(f"tolerance_m must be >= 0, got {tolerance_m}")
    keep = np.zeros(len(path), dtype=bool)
    keep[[0, -1]] = True
    stack = [(0, len(path) - 1)]
    while stack:
        first, last = stack.pop()
        if last - first < 2:
            continue
        inner = path[first + 1 : last]
        chord = path[last] - path[first]
        rel = inner - path[first]
        t = np.clip(rel @ chord / max(float(chord @ chord), 1e-300), 0.0, 1.0)
        dist = np.linalg.norm(rel - t[:, None] * chord, axis=1)
        worst = int(np.argmax(dist))
        if dist[worst] > tolerance_m:
            split = first + 1 + worst
            keep[split] = True
            stack.extend([(first, split), (split, last)])
    return np.flatnonzero(keep)


def segment_clearances_m(
    a_m: np.ndarray, b_m: np.ndarray, obstacles: np.ndarray, robot_radius_m: float
) -> np.ndarray:
    """Smallest robot-obstacle gap along each segment ``a -> b`` (exact, not sampled).

    Args:
        a_m: Segment starts, shape (S, 2), metres.
        b_m: Segment ends, shape (S, 2), metres.
        obstacles: Circles, shape (M, 3): centre x, centre y, radius, metres.
        robot_radius_m: Robot disc radius, metres.

    Returns:
        Shape (S,): min over obstacles of (distance to the segment - radius - robot radius),
        metres; ``inf`` where there are no obstacles.
    """
    a = np.asarray(a_m, dtype=float).reshape(-1, 2)
    b = np.asarray(b_m, dtype=float).reshape(-1, 2)
    circles = np.asarray(obstacles, dtype=float).reshape(-1, 3)
    if len(circles) == 0:
        return np.full(len(a), np.inf)
    seg = b - a
    seg_len2 = np.maximum(np.sum(seg**2, axis=1), 1e-300)
    rel = circles[None, :, :2] - a[:, None, :]
    t = np.clip(np.einsum("smk,sk->sm", rel, seg) / seg_len2[:, None], 0.0, 1.0)
    nearest = a[:, None, :] + t[:, :, None] * seg[:, None, :]
    distance = np.linalg.norm(circles[None, :, :2] - nearest, axis=2)
    return np.min(distance - circles[None, :, 2] - robot_radius_m, axis=1)


def shortcut_path(
    path_m: np.ndarray, obstacles: np.ndarray, robot_radius_m: float, *, min_gap_m: float
) -> np.ndarray:
    """Shorten a polyline by straight shortcuts between its waypoints, keeping clearance.

    From the first waypoint, the path jumps to the farthest later waypoint whose straight
    segment keeps a robot-obstacle gap of at least ``min(min_gap_m, g)``, where g is the
    smallest gap of the original path between the two waypoints; then repeats from there.
    Hence the result is never longer than the input and its smallest gap is at least
    ``min(min_gap_m, smallest gap of the input)``.

    Args:
        path_m: Waypoints, shape (N, 2), metres.
        obstacles: Circles, shape (M, 3): centre x, centre y, radius, metres.
        robot_radius_m: Robot disc radius, metres.
        min_gap_m: Gap a shortcut must keep to the obstacles (>= 0), metres.

    Returns:
        The kept waypoints, shape (K, 2), a subsequence of ``path_m`` with both ends.

    >>> path = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
    >>> shortcut_path(path, np.array([[1.0, -1.0, 0.5]]), 0.1, min_gap_m=0.2).tolist()
    [[0.0, 0.0], [2.0, 0.0]]
    >>> shortcut_path(path, np.array([[1.0, 0.2, 0.5]]), 0.1, min_gap_m=0.2).tolist()
    [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]
    """
    path = as_path(path_m)
    if not (np.isfinite(min_gap_m) and min_gap_m >= 0.0):
        raise PlanningInputError(f"min_gap_m must be >= 0, got {min_gap_m}")
    if len(path) < 3:
        return path.copy()
    original = segment_clearances_m(path[:-1], path[1:], obstacles, robot_radius_m)
    kept = [0]
    while kept[-1] < len(path) - 1:
        anchor = kept[-1]
        later = path[anchor + 1 :]
        gaps = segment_clearances_m(
            np.broadcast_to(path[anchor], later.shape), later, obstacles, robot_radius_m
        )
        required = np.minimum(min_gap_m, np.minimum.accumulate(original[anchor:]))
        ok = np.flatnonzero(gaps >= required - 1e-12)
        kept.append(anchor + 1 + int(ok[-1]))
    return path[kept]


def cumulative_lengths_m(path_m: np.ndarray) -> np.ndarray:
    """Arc length from the first waypoint to each waypoint, shape (N,), metres.

    >>> cumulative_lengths_m(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0]])).tolist()
    [0.0, 5.0, 6.0]
    """
    steps = np.linalg.norm(np.diff(as_path(path_m), axis=0), axis=1)
    return np.concatenate(([0.0], np.cumsum(steps)))


def project_onto_path(path_m: np.ndarray, point_m: np.ndarray) -> tuple[float, np.ndarray]:
    """The point of a polyline nearest to ``point_m`` (exact, over every segment).

    Args:
        path_m: Waypoints, shape (N, 2) with N >= 2 and no zero-length segment, metres.
        point_m: The point (x, y), metres.

    Returns:
        The arc length of the nearest point from the first waypoint (m) and the point (2,);
        of equally near points the one with the smallest arc length.

    >>> s, foot = project_onto_path(np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]]),
    ...                             np.array([2.5, 1.5]))
    >>> s, foot.tolist()
    (3.5, [2.0, 1.5])
    """
    path = as_path(path_m)
    a, b = path[:-1], path[1:]
    seg = b - a
    seg_len2 = np.sum(seg**2, axis=1)
    if len(seg) == 0 or np.any(seg_len2 <= 0.0):
        raise PlanningInputError("project_onto_path needs >= 2 waypoints and no repeated one")
    point = np.asarray(point_m, dtype=float).reshape(2)
    t = np.clip(np.einsum("sk,sk->s", point - a, seg) / seg_len2, 0.0, 1.0)
    nearest = a + t[:, None] * seg
    k = int(np.argmin(np.sum((nearest - point) ** 2, axis=1)))
    starts = cumulative_lengths_m(path)
    return float(starts[k] + t[k] * math.sqrt(seg_len2[k])), nearest[k]


def vertex_curvatures_per_m(path_m: np.ndarray) -> np.ndarray:
    """Discrete curvature at each waypoint: its heading change over the mean of its two
    segment lengths (1/m), 0 at the ends; shape (N,).

    On a circle of radius R sampled at angle steps d it is ``d / (2 R sin(d / 2))``, 1/R to
    within 0.01 % for d <= 2 degrees.

    >>> vertex_curvatures_per_m(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])).round(4).tolist()
    [0.0, 1.5708, 0.0]
    """
    path = as_path(path_m)
    curvature = np.zeros(len(path))
    if len(path) < 3:
        return curvature
    steps = np.diff(path, axis=0)
    lengths = np.linalg.norm(steps, axis=1)
    if np.any(lengths <= 0.0):
        raise PlanningInputError("vertex_curvatures_per_m needs a path without repeated waypoints")
    headings = np.arctan2(steps[:, 1], steps[:, 0])
    turns = np.abs(np.angle(np.exp(1j * np.diff(headings))))
    curvature[1:-1] = turns / (0.5 * (lengths[:-1] + lengths[1:]))
    return curvature
