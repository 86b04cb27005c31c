"""Circles fitted to sub-pixel edge points: one circle by least squares, several by RANSAC.

Points are image coordinates (u, v) in pixels. Each edge point carries the unit normal of its
edge pointing out of the obstacle (towards the floor), which tells the outside of a circle's
arc from its inside: an arc is only fitted to points whose normals point away from its centre,
so the concave corners where two overlapping discs meet are not taken for a third circle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# An edge normal counts as pointing away from a centre if it is within acos(0.7) = 45 deg of the
# radial direction.
_NORMAL_COSINE = 0.7


@dataclass(frozen=True)
class CircleFit:
    """One circle fitted to part of a set of edge points.

    Attributes:
        u_px: Centre column (px).
        v_px: Centre row (px).
        radius_px: Radius (px).
        inliers: Indices of the edge points on this circle (into the fitted point array).
        arc_fraction: Fraction of the circumference covered by the inliers (0 to 1).
        rms_px: Root-mean-square distance of the inliers from the circle (px).
    """

    u_px: float
    v_px: float
    radius_px: float
    inliers: np.ndarray
    arc_fraction: float
    rms_px: float


def fit_circle(points_px: np.ndarray, huber_px: float | None = None) -> tuple[float, float, float]:
    """Least-squares circle through points: algebraic (Kasa) start, geometric refinement,
    optionally robust.

    Args:
        points_px: (N, 2) points (u, v), N >= 3, not all on one line (px).
        huber_px: Residual (px) beyond which a point's weight falls off as 1 / |residual|
            (Huber loss), so that a few points off the circle do not pull it; None for plain
            least squares.

    Returns:
        Centre u, centre v and radius (px), minimising the sum of squared (or, with
        ``huber_px``, Huber) distances from the points to the circle.

    >>> angles = np.linspace(0.0, 2.0 * np.pi, 12, endpoint=False)
    >>> points = np.column_stack([3.0 + 2.0 * np.cos(angles), -1.0 + 2.0 * np.sin(angles)])
    >>> [round(value, 9) for value in fit_circle(points)]
    [3.0, -1.0, 2.0]
    """
    points = np.asarray(points_px, dtype=float)
    mean = points.mean(axis=0)
    x, y = (points - mean).T
    design = np.column_stack([x, y, np.ones_like(x)])
    solution, *_ = np.linalg.lstsq(design, x * x + y * y, rcond=None)
    cx, cy = 0.5 * solution[0], 0.5 * solution[1]
    radius = math.sqrt(max(solution[2] + cx * cx + cy * cy, 1e-12))
    for _ in range(30):
        dx, dy = x - cx, y - cy
        distance = np.maximum(np.hypot(dx, dy), 1e-12)
        residual = distance - radius
        weight = np.ones_like(residual)
        if huber_px is not None:
            weight = np.minimum(1.0, huber_px / np.maximum(np.abs(residual), 1e-12))
        root = np.sqrt(weight)
        jacobian = np.column_stack([-dx / distance, -dy / distance, -np.ones_like(x)])
        step, *_ = np.linalg.lstsq(jacobian * root[:, None], -residual * root, rcond=None)
        cx, cy, radius = cx + step[0], cy + step[1], radius + step[2]
        if float(np.max(np.abs(step))) < 1e-9:
            break
    return float(cx + mean[0]), float(cy + mean[1]), float(abs(radius))


def fit_circles(
    points_px: np.ndarray,
    normals: np.ndarray,
    *,
    radius_range_px: tuple[float, float],
    tolerance_px: float,
    min_arc_fraction: float,
) -> tuple[list[CircleFit], np.ndarray]:
    """Circles that explain an outline, found one at a time (deterministic RANSAC).

    Hypotheses are the circles through triples of points spaced along the outline; the one with
    the most inliers (within ``tolerance_px`` of the circle, normal pointing away from its
    centre) is refined by :func:`fit_circle` on its inliers, kept if its inliers cover at least
    ``min_arc_fraction`` of its circumference, and its inliers are removed before the next.

    Args:
        points_px: (N, 2) edge points (u, v) in the order of the outline (px).
        normals: (N, 2) unit normals pointing out of the obstacle.
        radius_range_px: Radii of the hypotheses considered (px); wider than the accepted range
            so that a circle just outside it is found and can be reported.
        tolerance_px: Largest distance of an inlier from its circle (px).
        min_arc_fraction: Smallest covered fraction of the circumference of a kept circle.

    Returns:
        The circles, largest inlier count first, and the indices of the points on none of them.
    """
    points = np.asarray(points_px, dtype=float)
    normals = np.asarray(normals, dtype=float)
    remaining = np.arange(len(points))
    circles: list[CircleFit] = []
    while len(remaining) >= 6:
        best = _best_hypothesis(points[remaining], normals[remaining], radius_range_px,
                                tolerance_px)  # fmt: skip
        if best is None:
            break
        centre_radius = best
        inliers = np.zeros(0, dtype=int)
        for _ in range(3):
            inliers = remaining[_inlier_mask(points[remaining], normals[remaining],
                                             centre_radius, tolerance_px)]  # fmt: skip
            if len(inliers) < 3:
                break
            centre_radius = fit_circle(points[inliers])
        if len(inliers) < 3:
            break
        u, v, radius = centre_radius
        arc = arc_fraction(points[inliers], (u, v), radius)
        if arc < min_arc_fraction:
            break
        residual = np.hypot(points[inliers, 0] - u, points[inliers, 1] - v) - radius
        circles.append(CircleFit(u, v, radius, inliers, arc, float(np.sqrt(np.mean(residual**2)))))
        remaining = np.setdiff1d(remaining, inliers)
    return circles, remaining


def arc_fraction(points_px: np.ndarray, centre_px: tuple[float, float], radius_px: float) -> float:
    """Fraction of a circle's circumference that points on it cover.

    The circumference is cut into bins about 1.5 px long (12 to 90 bins); the fraction is the
    share of bins holding at least one point.

    >>> angles = np.linspace(0.0, np.pi, 200, endpoint=False)
    >>> points = np.column_stack([10.0 * np.cos(angles), 10.0 * np.sin(angles)])
    >>> round(arc_fraction(points, (0.0, 0.0), 10.0), 2)
    0.5
    """
    bins = int(np.clip(round(2.0 * math.pi * radius_px / 1.5), 12, 90))
    angles = np.arctan2(points_px[:, 1] - centre_px[1], points_px[:, 0] - centre_px[0])
    index = np.floor((angles + math.pi) / (2.0 * math.pi) * bins).astype(int) % bins
    return len(np.unique(index)) / bins


def _best_hypothesis(
    points: np.ndarray,
    normals: np.ndarray,
    radius_range_px: tuple[float, float],
    tolerance_px: float,
) -> tuple[float, float, float] | None:
    """The circle through three outline points with the most inliers, or None."""
    count = len(points)
    starts = np.arange(0, count, max(1, count // 64))
    steps = sorted({max(1, count // divisor) for divisor in (24, 12, 6, 4)})
    triples = np.array([(i, (i + k) % count, (i + 2 * k) % count) for k in steps for i in starts])
    a, b, c = points[triples[:, 0]], points[triples[:, 1]], points[triples[:, 2]]
    # Circumcentre of each triangle (a, b, c).
    bx, by = b[:, 0] - a[:, 0], b[:, 1] - a[:, 1]
    cx, cy = c[:, 0] - a[:, 0], c[:, 1] - a[:, 1]
    det = 2.0 * (bx * cy - by * cx)
    ok = np.abs(det) > 1e-9
    safe = np.where(ok, det, 1.0)
    ux = (cy * (bx * bx + by * by) - by * (cx * cx + cy * cy)) / safe
    uy = (bx * (cx * cx + cy * cy) - cx * (bx * bx + by * by)) / safe
    radius = np.hypot(ux, uy)
    ok &= (radius >= radius_range_px[0]) & (radius <= radius_range_px[1])
    if not np.any(ok):
        return None
    centres = np.column_stack([a[:, 0] + ux, a[:, 1] + uy])[ok]
    radius = radius[ok]
    offset = points[None, :, :] - centres[:, None, :]
    distance = np.maximum(np.hypot(offset[..., 0], offset[..., 1]), 1e-9)
    outward = np.einsum("hnk,nk->hn", offset, normals) / distance
    inlier = (np.abs(distance - radius[:, None]) <= tolerance_px) & (outward >= _NORMAL_COSINE)
    best = int(np.argmax(inlier.sum(axis=1)))
    if inlier[best].sum() < 3:
        return None
    return float(centres[best, 0]), float(centres[best, 1]), float(radius[best])


def _inlier_mask(
    points: np.ndarray,
    normals: np.ndarray,
    circle: tuple[float, float, float],
    tolerance_px: float,
) -> np.ndarray:
    u, v, radius = circle
    offset = points - np.array([u, v])
    distance = np.maximum(np.hypot(offset[:, 0], offset[:, 1]), 1e-9)
    outward = np.einsum("nk,nk->n", offset, normals) / distance
    return (np.abs(distance - radius) <= tolerance_px) & (outward >= _NORMAL_COSINE)
