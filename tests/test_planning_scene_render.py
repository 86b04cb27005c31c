"""Obstacle localisation from Drake (VTK) renders of the simulated scene.

Measured (Drake 1.51, default OverheadCamera: 500 m up, 0.01 m/px): on the scenes below the
worst centre error is 1.8 mm and the worst radius error 4.3 mm (the 1.5 m poles at the far
ends; the radius bias is the parallax stretch d h / (pi H) of planning.perception.scene_render).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from planning.errors import PlanningInputError
from planning.perception.detection_evaluation import score_detections
from planning.perception.obstacle_detection import detect_obstacles, load_image
from planning.perception.obstacle_image import write_png
from planning.perception.scene_render import OverheadCamera, render_scene, render_scene_file

CENTRE_TOL_M = 0.02  # issue target
RADIUS_TOL_M = 0.02  # issue target
MATCH_RADIUS_M = 0.1
BOUNDS = (0.0, 12.0, -1.5, 1.5)  # a 12 m x 3 m scene
SLALOM = Path(__file__).resolve().parents[1] / "planning" / "scenes" / "slalom.yaml"

SCENES = [
    # (pole height m, metres per pixel, obstacles x, y, radius): corners, centre, varied radii
    (1.0, 0.01, [(0.3, 1.2, 0.3), (11.8, -1.35, 0.1), (6.0, 0.0, 0.2), (3.1, -0.9, 0.15)]),
    (1.5, 0.012, [(0.15, -1.3, 0.12), (11.7, 1.2, 0.28), (8.4, 0.4, 0.25), (4.5, 1.1, 0.1)]),
    (0.5, 0.008, [(1.0, 0.0, 0.22), (2.0, 1.3, 0.18), (9.9, -1.2, 0.3), (7.2, 0.9, 0.11)]),
]


@pytest.mark.parametrize(("pole_height_m", "scale", "obstacles"), SCENES)
def test_render_detected_within_two_centimetres(
    pole_height_m: float, scale: float, obstacles: list, tmp_path: Path
) -> None:
    rendered = render_scene(
        obstacles,
        BOUNDS,
        pole_height_m=pole_height_m,
        camera=OverheadCamera(metres_per_pixel=scale),
    )
    assert rendered.image_bgr.dtype == np.uint8 and rendered.image_bgr.ndim == 3
    assert rendered.calibration.metres_per_pixel == scale
    # Through a PNG file, as a camera image would arrive.
    image = load_image(write_png(tmp_path / "render.png", rendered.image_bgr))
    found = detect_obstacles(image, rendered.calibration)
    score = score_detections(found, obstacles, match_radius_m=MATCH_RADIUS_M)
    assert score.false_negatives == 0
    assert score.false_positives == 0
    assert max(score.centre_errors_m) <= CENTRE_TOL_M
    assert max(score.radius_errors_m) <= RADIUS_TOL_M
    # Tighter than the issue asks: the camera is chosen for errors well below 2 cm.
    assert max(score.centre_errors_m) <= 0.005
    assert max(score.radius_errors_m) <= 0.008


def test_calibration_axes_and_origin() -> None:
    """Flat discs (1 cm tall, no parallax) off the nadir land where the calibration says."""
    obstacles = [(2.0, 1.0, 0.2), (10.5, -1.0, 0.15)]
    rendered = render_scene(obstacles, BOUNDS, pole_height_m=0.01)
    height_px, width_px = rendered.image_bgr.shape[:2]
    assert (width_px, height_px) == (1300, 400)  # bounds + 0.5 m margin at 0.01 m/px
    assert rendered.calibration.origin_m == pytest.approx((-0.5, -2.0))
    for x_m, y_m, _ in obstacles:  # dark at the calibrated pixel: x right, y up
        u, v = rendered.calibration.world_to_pixel(x_m, y_m, height_px)
        assert rendered.image_bgr[round(v), round(u)].max() < 60
    assert rendered.image_bgr[5, 5].min() > 150  # light ground
    found = detect_obstacles(rendered.image_bgr, rendered.calibration)
    assert len(found) == 2
    for detected, (x_m, y_m, radius_m) in zip(found, obstacles, strict=True):
        assert math.hypot(detected.x_m - x_m, detected.y_m - y_m) <= 0.002
        assert detected.radius_m == pytest.approx(radius_m, abs=0.003)


def test_empty_scene_has_no_detections() -> None:
    rendered = render_scene([], BOUNDS, camera=OverheadCamera(metres_per_pixel=0.014))
    assert detect_obstacles(rendered.image_bgr, rendered.calibration) == []


def test_shipped_slalom_scene_renders_its_poles() -> None:
    rendered = render_scene_file(SLALOM)
    found = detect_obstacles(rendered.image_bgr, rendered.calibration)
    score = score_detections(found, rendered.obstacles_m, match_radius_m=MATCH_RADIUS_M)
    assert (score.false_positives, score.false_negatives) == (0, 0)
    assert max(score.centre_errors_m) <= CENTRE_TOL_M


def test_rejects_obstacle_outside_image_and_bad_height() -> None:
    with pytest.raises(PlanningInputError, match="not inside"):
        render_scene([(20.0, 0.0, 0.2)], BOUNDS)
    with pytest.raises(PlanningInputError, match="pole_height_m"):
        render_scene([(2.0, 0.0, 0.2)], BOUNDS, pole_height_m=100.0)
    with pytest.raises(PlanningInputError, match="height_m"):
        OverheadCamera(height_m=0.0)
