"""Score obstacle detections against ground truth (one-to-one matching, metres)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from planning.paths.scene import Circle
from planning.perception.obstacle_detection import DetectedObstacle


@dataclass(frozen=True)
class DetectionScore:
    """Errors of one image's detections.

    Attributes:
        centre_errors_m: Centre distance of each matched pair (m).
        radius_errors_m: Absolute radius difference of each matched pair (m).
        false_positives: Detections matched to no true obstacle.
        false_negatives: True obstacles matched to no detection.
    """

    centre_errors_m: tuple[float, ...]
    radius_errors_m: tuple[float, ...]
    false_positives: int
    false_negatives: int


def match_detections(
    detected: Sequence[DetectedObstacle], truth: Sequence[Circle], *, match_radius_m: float
) -> list[tuple[int, int]]:
    """Pairs (detection index, true obstacle index) of minimum total centre distance.

    Hungarian matching; pairs farther apart than ``match_radius_m`` (m) do not match.

    >>> found = [DetectedObstacle(5.0, 5.0, 0.2, "dark", 1.0, 0.0),
    ...          DetectedObstacle(0.01, 0.0, 0.29, "dark", 1.0, 0.0)]
    >>> match_detections(found, [(0.0, 0.0, 0.3)], match_radius_m=0.1)
    [(1, 0)]
    """
    found = _circles_of(detected)
    real = np.asarray(truth, dtype=float).reshape(-1, 3)
    distance = np.linalg.norm(found[:, None, :2] - real[None, :, :2], axis=2)
    rows, cols = linear_sum_assignment(np.where(distance <= match_radius_m, distance, 1e9))
    return [
        (int(r), int(c))
        for r, c in zip(rows, cols, strict=True)
        if distance[r, c] <= match_radius_m
    ]


def score_detections(
    detected: Sequence[DetectedObstacle], truth: Sequence[Circle], *, match_radius_m: float
) -> DetectionScore:
    """Match detections to true obstacles (:func:`match_detections`) and score the pairs.

    >>> found = [DetectedObstacle(0.01, 0.0, 0.29, "dark", 1.0, 0.0),
    ...          DetectedObstacle(5.0, 5.0, 0.2, "dark", 1.0, 0.0)]
    >>> score = score_detections(found, [(0.0, 0.0, 0.3)], match_radius_m=0.1)
    >>> score.false_positives, score.false_negatives, [round(e, 3) for e in score.centre_errors_m]
    (1, 0, [0.01])
    """
    found = _circles_of(detected)
    real = np.asarray(truth, dtype=float).reshape(-1, 3)
    matched = match_detections(detected, truth, match_radius_m=match_radius_m)
    return DetectionScore(
        centre_errors_m=tuple(
            float(np.linalg.norm(found[r, :2] - real[c, :2])) for r, c in matched
        ),
        radius_errors_m=tuple(float(abs(found[r, 2] - real[c, 2])) for r, c in matched),
        false_positives=len(found) - len(matched),
        false_negatives=len(real) - len(matched),
    )


def _circles_of(detected: Sequence[DetectedObstacle]) -> np.ndarray:
    return np.array([(d.x_m, d.y_m, d.radius_m) for d in detected], dtype=float).reshape(-1, 3)
