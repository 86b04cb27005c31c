"""Obstacle localisation from generated overhead images."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from planning.calibration import PixelCalibration
from planning.detection_evaluation import score_detections
from planning.errors import PlanningInputError
from planning.obstacle_detection import DetectionConfig, detect_obstacles, load_image
from planning.obstacle_image import ObstacleImageConfig, generate_obstacle_image, write_png

CENTRE_TOL_M = 0.02  # issue target
RADIUS_TOL_M = 0.02  # issue target
MATCH_RADIUS_M = 0.1


def test_detection_within_two_centimetres_on_generated_images(tmp_path: Path) -> None:
    rng = np.random.default_rng(2024)
    centre_errors, radius_errors = [], []
    false_positives = false_negatives = 0
    for index in range(20):
        generated = generate_obstacle_image(rng)
        path = write_png(tmp_path / f"image_{index}.png", generated.image_bgr)
        found = detect_obstacles(load_image(path), generated.calibration)
        score = score_detections(found, generated.obstacles_m, match_radius_m=MATCH_RADIUS_M)
        centre_errors += score.centre_errors_m
        radius_errors += score.radius_errors_m
        false_positives += score.false_positives
        false_negatives += score.false_negatives
    assert len(centre_errors) >= 40  # enough obstacles to mean something
    assert false_positives == 0
    assert false_negatives == 0
    assert max(centre_errors) <= CENTRE_TOL_M
    assert max(radius_errors) <= RADIUS_TOL_M


def test_no_false_positives_without_obstacles() -> None:
    config = replace(ObstacleImageConfig(), obstacle_count_range=(0, 0), tape_count_range=(2, 2))
    rng = np.random.default_rng(5)
    for _ in range(5):
        generated = generate_obstacle_image(rng, config)
        assert generated.obstacles_m == ()
        assert detect_obstacles(generated.image_bgr, generated.calibration) == []


def test_filters_reject_specks_and_strips_but_keep_discs() -> None:
    image = np.full((200, 300), 200, dtype=np.uint8)
    yy, xx = np.mgrid[0:200, 0:300]
    image[(xx - 80) ** 2 + (yy - 100) ** 2 <= 30**2] = 40  # disc, r = 30 px = 0.3 m
    image[(xx - 200) ** 2 + (yy - 50) ** 2 <= 2**2] = 40  # speck, r = 2 px
    image[140:145, 160:280] = 40  # strip 5 x 120 px
    calibration = PixelCalibration(0.01)
    found = detect_obstacles(image, calibration)
    assert len(found) == 1
    assert found[0].x_m == pytest.approx(0.805, abs=0.005)
    assert found[0].y_m == pytest.approx(2.0 - 1.005, abs=0.005)
    assert found[0].radius_m == pytest.approx(0.30, abs=0.01)
    loose = DetectionConfig(min_radius_m=0.01, min_circularity=0.05)
    assert len(detect_obstacles(image, calibration, loose)) == 3


def test_obstacle_cut_by_the_border_is_not_reported() -> None:
    image = np.full((100, 100), 200, dtype=np.uint8)
    yy, xx = np.mgrid[0:100, 0:100]
    image[(xx - 2) ** 2 + (yy - 50) ** 2 <= 15**2] = 30
    assert detect_obstacles(image, PixelCalibration(0.01)) == []


def test_origin_shifts_detections() -> None:
    generated = generate_obstacle_image(
        np.random.default_rng(3), replace(ObstacleImageConfig(), obstacle_count_range=(3, 3))
    )
    base = detect_obstacles(generated.image_bgr, generated.calibration)
    moved = replace(generated.calibration, origin_m=(10.0, -2.0))
    shifted = detect_obstacles(generated.image_bgr, moved)
    offset = np.subtract(moved.origin_m, generated.calibration.origin_m)
    for a, b in zip(base, shifted, strict=True):
        assert (b.x_m - a.x_m, b.y_m - a.y_m) == pytest.approx(tuple(offset), abs=1e-9)


def test_generator_is_seeded() -> None:
    first = generate_obstacle_image(np.random.default_rng(11))
    second = generate_obstacle_image(np.random.default_rng(11))
    np.testing.assert_array_equal(first.image_bgr, second.image_bgr)
    assert first.obstacles_m == second.obstacles_m


def test_calibration_round_trip_and_validation() -> None:
    calibration = PixelCalibration(0.02, (-1.0, 3.0))
    x, y = calibration.pixel_to_world(12.25, 40.5, 100)
    assert calibration.world_to_pixel(x, y, 100) == pytest.approx((12.25, 40.5))
    for bad in (0.0, -0.01, float("nan"), float("inf")):
        with pytest.raises(PlanningInputError, match="metres_per_pixel"):
            PixelCalibration(bad)


def test_load_image_errors(tmp_path: Path) -> None:
    with pytest.raises(PlanningInputError, match="does not exist"):
        load_image(tmp_path / "missing.png")
    empty = tmp_path / "empty.png"
    empty.write_bytes(b"")
    with pytest.raises(PlanningInputError, match="empty"):
        load_image(empty)
    garbage = tmp_path / "garbage.png"
    garbage.write_bytes(b"not an image at all")
    with pytest.raises(PlanningInputError, match="cannot be decoded"):
        load_image(garbage)


def test_detect_rejects_bad_arrays() -> None:
    calibration = PixelCalibration(0.01)
    with pytest.raises(PlanningInputError, match="8-bit"):
        detect_obstacles(np.zeros((50, 50), dtype=np.float32), calibration)
    with pytest.raises(PlanningInputError, match="at least 8 x 8"):
        detect_obstacles(np.zeros((4, 50), dtype=np.uint8), calibration)
