"""Obstacle localisation from generated overhead images."""

from __future__ import annotations

import io
import json
import math
from contextlib import redirect_stderr
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

import planning.detect as detect_cli
from planning.errors import PlanningInputError
from planning.navigation.run_scene import load_run_scene
from planning.perception.calibration import PixelCalibration
from planning.perception.detection_evaluation import score_detections
from planning.perception.obstacle_detection import (
    REJECTION_REASONS,
    DetectionConfig,
    detect_obstacles,
    find_obstacles,
    load_image,
)
from planning.perception.obstacle_image import (
    ObstacleImageConfig,
    generate_obstacle_image,
    write_png,
)

CENTRE_TOL_M = 0.02  # issue target
RADIUS_TOL_M = 0.02  # issue target
MATCH_RADIUS_M = 0.1
SCENES = Path(__file__).resolve().parents[1] / "planning" / "scenes"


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
    report = find_obstacles(image, PixelCalibration(0.01))
    assert len(report.obstacles) == 1
    found = report.obstacles[0]
    assert found.x_m == pytest.approx(0.805, abs=0.005)
    assert found.y_m == pytest.approx(2.0 - 1.005, abs=0.005)
    assert found.radius_m == pytest.approx(0.30, abs=0.01)
    assert found.contrast == "dark" and found.arc_fraction == 1.0
    speck = [r for r in report.rejected if abs(r.x_m - 2.005) < 0.05 and abs(r.y_m - 1.495) < 0.05]
    assert report.specks == 1 or speck  # a speck is counted or rejected, never lost
    strip = [r for r in report.rejected if 1.6 < r.x_m < 2.8 and 0.5 < r.y_m < 0.6]
    assert strip and {r.reason for r in strip} <= set(REJECTION_REASONS)
    assert all(r.reason != "radius_below_min" or r.size_m < 0.05 for r in report.rejected)


def test_obstacle_cut_by_the_border_is_reported_not_detected() -> None:
    image = np.full((100, 100), 200, dtype=np.uint8)
    yy, xx = np.mgrid[0:100, 0:100]
    image[(xx - 2) ** 2 + (yy - 50) ** 2 <= 15**2] = 30
    report = find_obstacles(image, PixelCalibration(0.01))
    assert report.obstacles == ()
    assert "cut_by_border" in {r.reason for r in report.rejected}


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


# --- harder looks (issue 18): blur, noise, low contrast, bright-on-dark, colour, overlaps ---

HARD_TOL_M = 0.01  # issue 18 target for centre and radius


def _score_looks(config: ObstacleImageConfig, seed: int, images: int, colour: bool = False):
    rng = np.random.default_rng(seed)
    totals = {"obstacles": 0, "fp": 0, "fn": 0, "centre": [], "radius": []}
    for _ in range(images):
        generated = generate_obstacle_image(rng, config)
        detection = DetectionConfig(obstacle_rgb=generated.obstacle_rgb) if colour else None
        found = detect_obstacles(generated.image_bgr, generated.calibration, detection)
        score = score_detections(found, generated.obstacles_m, match_radius_m=MATCH_RADIUS_M)
        totals["obstacles"] += len(generated.obstacles_m)
        totals["fp"] += score.false_positives
        totals["fn"] += score.false_negatives
        totals["centre"] += score.centre_errors_m
        totals["radius"] += score.radius_errors_m
    return totals


HARD = ObstacleImageConfig(
    obstacle_count_range=(2, 4),
    radius_range_m=(0.1, 0.75),
    shadow_strength_range=(0.1, 0.2),
    blur_px=1.8,
    noise_sigma=15.0,
)


@pytest.mark.parametrize(
    ("name", "config", "colour"),
    [
        ("blurred low contrast", replace(HARD, obstacle_ratio_range=(0.4, 0.45)), False),
        ("bright on dark", replace(HARD, obstacle_ratio_range=(0.25, 0.45), bright_on_dark=True),
         False),
        ("colour pairs of equal brightness", replace(HARD, colour_pairs=True), True),
        ("overlapping", replace(HARD, obstacle_ratio_range=(0.25, 0.45),
                                overlap_count_range=(2, 2)), False),
    ],
)  # fmt: skip
def test_detection_on_harder_looks_within_one_centimetre(name, config, colour) -> None:
    totals = _score_looks(config, seed=18, images=4, colour=colour)
    assert totals["obstacles"] >= 8, name
    assert totals["fp"] == 0 and totals["fn"] == 0, name
    assert max(totals["centre"]) <= HARD_TOL_M, name
    assert max(totals["radius"]) <= HARD_TOL_M, name


def test_overlapping_generator_lays_discs_over_each_other() -> None:
    config = replace(HARD, obstacle_ratio_range=(0.25, 0.45), overlap_count_range=(2, 2))
    generated = generate_obstacle_image(np.random.default_rng(18), config)
    circles = np.asarray(generated.obstacles_m)
    gaps = [
        np.hypot(*(a[:2] - b[:2])) - a[2] - b[2]
        for i, a in enumerate(circles)
        for b in circles[i + 1 :]
    ]
    assert min(gaps) <= 0.0  # at least one pair touches or overlaps


def test_equal_brightness_colours_need_the_colour_model() -> None:
    config = replace(HARD, colour_pairs=True, blur_px=0.0, noise_sigma=2.0)
    generated = generate_obstacle_image(np.random.default_rng(4), config)
    gray = cv2.cvtColor(generated.image_bgr, cv2.COLOR_BGR2GRAY)
    assert generated.obstacle_rgb is not None
    assert detect_obstacles(gray, generated.calibration) == []  # no brightness contrast
    found = detect_obstacles(
        generated.image_bgr,
        generated.calibration,
        DetectionConfig(obstacle_rgb=generated.obstacle_rgb),
    )
    assert len(found) == len(generated.obstacles_m) >= 2


def test_scale_checked_against_the_image() -> None:
    image = np.full((480, 640), 200, dtype=np.uint8)
    with pytest.raises(PlanningInputError, match="metres_per_pixel 1e-06 .* too large"):
        find_obstacles(image, PixelCalibration(1e-6))
    with pytest.raises(PlanningInputError, match="metres_per_pixel 0.1 .* below the 2 px"):
        find_obstacles(image, PixelCalibration(0.1))
    report = find_obstacles(image, PixelCalibration(0.001))  # largest radius cut to 240 px
    assert report.radius_range_px == pytest.approx((50.0, 240.0))


@pytest.mark.parametrize("scale", ["1e-6", "1e-5", "0.5"])
def test_detect_cli_refuses_bad_scales_with_one_line(tmp_path: Path, scale: str) -> None:
    path = write_png(tmp_path / "floor.png", np.full((480, 640, 3), 200, dtype=np.uint8))
    stderr = io.StringIO()
    with redirect_stderr(stderr):
        code = detect_cli.main([str(path), "--metres-per-pixel", scale])
    lines = stderr.getvalue().strip().splitlines()
    assert code == 2
    assert len(lines) == 1 and lines[0].startswith("error: metres_per_pixel")


def test_detect_cli_json_lists_rejections(tmp_path: Path, capsys) -> None:
    image = np.full((200, 300, 3), 200, dtype=np.uint8)
    cv2.circle(image, (80, 100), 30, (40, 40, 40), -1)
    cv2.rectangle(image, (160, 140), (280, 145), (40, 40, 40), -1)
    path = write_png(tmp_path / "scene.png", image)
    assert detect_cli.main([str(path), "--metres-per-pixel", "0.01", "--json"]) == 0
    payload = json.loads(capsys.readouterr().out)
    assert len(payload["obstacles"]) == 1
    assert payload["rejected"] and all(
        r["reason"] in REJECTION_REASONS for r in payload["rejected"]
    )


def test_obstacle_outside_the_radius_range_is_reported() -> None:
    image = np.full((200, 300), 200, dtype=np.uint8)
    cv2.circle(image, (150, 100), 30, 40, -1)  # r = 0.3 m
    report = find_obstacles(image, PixelCalibration(0.01), DetectionConfig(max_radius_m=0.2))
    assert report.obstacles == ()
    [rejected] = [r for r in report.rejected if r.reason == "radius_above_max"]
    assert rejected.size_m == pytest.approx(0.30, abs=0.01)
    assert (rejected.x_m, rejected.y_m) == pytest.approx((1.505, 0.995), abs=0.01)


def test_run_scene_gives_the_detector_its_colour_model(tmp_path: Path) -> None:
    scene = tmp_path / "scene.yaml"
    document = yaml.safe_load((SCENES / "slalom.yaml").read_text())
    document["image"].update(file=str(SCENES / "slalom.png"), obstacle_rgb=[200, 40, 30])
    scene.write_text(yaml.safe_dump(document))
    loaded = load_run_scene(scene)
    assert loaded.detection.obstacle_rgb == (200, 40, 30)


def _painted_discs(shape, discs_px, levels, floor, blur_px, noise, rng):
    """Grey image of discs painted in order (later ones on top) with exact sub-pixel coverage
    (4 x 4 supersampling), Gaussian blur and additive noise."""
    height, width = shape
    fine_v, fine_u = (np.mgrid[0 : 4 * height, 0 : 4 * width] + 0.5) / 4.0 - 0.5
    image = np.full(shape, floor, dtype=np.float32)
    for (u, v, radius), level in zip(discs_px, levels, strict=True):
        inside = ((fine_u - u) ** 2 + (fine_v - v) ** 2 <= radius**2).astype(np.float32)
        cover = cv2.resize(inside, (width, height), interpolation=cv2.INTER_AREA)
        image = image * (1.0 - cover) + level * cover
    image = cv2.GaussianBlur(image, (0, 0), blur_px) + rng.normal(0.0, noise, shape)
    return np.clip(np.rint(image), 0, 255).astype(np.uint8)


@pytest.mark.parametrize("angle_deg", [0.0, 60.0, 180.0, 330.0])
def test_overlapping_discs_both_centres_within_one_centimetre(angle_deg: float) -> None:
    scale = 0.014  # m/px: 1 cm is 0.71 px
    angle = math.radians(angle_deg)
    big = (100.3, 80.6, 36.0)  # 0.5 m; the small disc's centre 4 px outside it
    small = (big[0] + 40.0 * math.cos(angle), big[1] + 40.0 * math.sin(angle), 10.4)  # 0.15 m
    rng = np.random.default_rng(int(angle_deg))
    for discs in ((big, small), (small, big)):  # the small disc on top, then underneath
        image = _painted_discs((160, 200), discs, (60.0, 90.0), 200.0, 2.0, 8.0, rng)
        calibration = PixelCalibration(scale)
        report = find_obstacles(image, calibration)
        assert len(report.obstacles) == 2
        for u, v, radius in discs:
            x, y = calibration.pixel_to_world(u, v, image.shape[0])
            found = min(report.obstacles, key=lambda o: math.hypot(o.x_m - x, o.y_m - y))
            assert math.hypot(found.x_m - x, found.y_m - y) <= HARD_TOL_M
            assert abs(found.radius_m - radius * scale) <= HARD_TOL_M


def test_a_disc_hidden_between_two_others_is_reported_not_lost() -> None:
    small, left, right = (100.0, 62.0, 14.0), (58.0, 80.0, 42.0), (142.0, 80.0, 42.0)
    rng = np.random.default_rng(0)
    image = _painted_discs((160, 200), (small, left, right), (200.0, 190.0, 195.0), 60.0, 1.5,
                           8.0, rng)  # fmt: skip
    calibration = PixelCalibration(0.01)
    report = find_obstacles(image, calibration)
    assert len(report.obstacles) == 2  # the two large discs; of the small one a sliver shows
    x, y = calibration.pixel_to_world(small[0], small[1], image.shape[0])
    near = [r for r in report.rejected if math.hypot(r.x_m - x, r.y_m - y) <= 0.14 + 0.1]
    assert any(r.reason == "outline_unexplained" for r in near)
