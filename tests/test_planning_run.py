"""Closed-loop planning runs: run scenes, the guidance laws, live commands, the
``python -m planning.run`` CLI's bad-input handling, and one short closed-loop walk."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

import planning.run as run_cli
from planning.errors import PlanningInputError
from planning.navigation.guidance import (
    GuidanceConfig,
    PathReference,
    SlalomCourse,
    TrackingGains,
    apf_velocity_W,
    heading_command,
    repulsive_velocity_W,
    tracking_velocity_W,
)
from planning.navigation.run_scene import load_run_scene
from planning.perception.calibration import PixelCalibration
from planning.perception.detection_evaluation import score_detections
from planning.perception.obstacle_detection import detect_obstacles, load_image
from planning.perception.obstacle_image import ObstacleImageConfig, render_obstacle_image, write_png

SCENES = Path(__file__).resolve().parents[1] / "planning" / "scenes"
SHIPPED = ("slalom.yaml", "obstacle_field.yaml")
NO_OBSTACLES = np.zeros((0, 3))


# --- run scenes ------------------------------------------------------------------------------


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_scene_loads(name: str) -> None:
    scene = load_run_scene(SCENES / name)
    assert scene.image_path.is_file()
    assert scene.truth.obstacles and scene.timeout_s > 0
    assert scene.law == ("slalom" if name == "slalom.yaml" else "apf_plan")
    assert scene.guidance.goal_tolerance_m == pytest.approx(0.3)


def test_apf_plan_scene_reads_its_potential_into_the_apf_config() -> None:
    scene = load_run_scene(SCENES / "obstacle_field.yaml")
    assert scene.guidance.apf.repulsive_gain_m4_per_s == pytest.approx(0.1)
    assert scene.guidance.apf.attractive_gain_per_s == pytest.approx(1.0)  # the default


@pytest.mark.parametrize("name", SHIPPED)
def test_detection_on_the_shipped_images_within_two_centimetres(name: str) -> None:
    scene = load_run_scene(SCENES / name)
    found = detect_obstacles(load_image(scene.image_path), scene.calibration)
    score = score_detections(found, scene.truth.obstacles, match_radius_m=0.1)
    assert score.false_positives == 0 and score.false_negatives == 0
    assert max(score.centre_errors_m) <= 0.02
    assert max(score.radius_errors_m) <= 0.02


def _scene_document(name: str = "slalom.yaml") -> dict:
    document = yaml.safe_load((SCENES / name).read_text())
    document["image"]["file"] = str(SCENES / document["image"]["file"])
    return document


def _write(tmp_path: Path, document: dict, name: str = "scene.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(document))
    return path


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda d: d.update(speed=1.0), "unknown keys ['speed']"),
        (lambda d: d.pop("timeout_s"), "missing keys ['timeout_s']"),
        (lambda d: d.update(speed_mps="fast"), "speed_mps must be a number"),
        (lambda d: d.update(timeout_s=-1.0), "timeout_s must be > 0"),
        (lambda d: d["image"].update(metres_per_pixel=0), "metres_per_pixel must be > 0"),
        (lambda d: d["image"].pop("origin_m"), "image is missing keys ['origin_m']"),
        (lambda d: d["image"].update(contrast="grey"), "image.contrast must be one of"),
        (lambda d: d["image"].update(obstacle_rgb=[1, 2]), "image.obstacle_rgb must be a list"),
        (lambda d: d["image"].update(obstacle_rgb=[1, 2, 300]), "obstacle_rgb must be three"),
        (lambda d: d.update(obstacles=[]), "at least one ground-truth obstacle"),
        (lambda d: d.update(obstacles=[[1.0, 0.0, -0.1]]), "obstacle 0 radius must be > 0"),
        (lambda d: d["guidance"].update(law="rrt"), "guidance.law must be one of"),
        (lambda d: d["guidance"].update(first_side="up"), "first_side must be left or right"),
        (lambda d: d["guidance"].pop("amplitude_m"), "amplitude_m is required"),
        (lambda d: d["guidance"].update(law="apf"), "do not apply to the apf law"),
        (
            lambda d: d.update(guidance={"law": "apf", "apf": {"eta": 1.0}}),
            "guidance.apf has unknown keys ['eta']",
        ),
        (
            lambda d: d.update(guidance={"law": "apf", "apf": {"repulsive_gain_m4_per_s": -1.0}}),
            "repulsive_gain_m4_per_s",
        ),
        (lambda d: d["guidance"].update(lateral_gain_per_s=-1), "lateral_gain_per_s must be >= 0"),
        (lambda d: d["guidance"].update(min_forward_speed_mps=0.7), "outside guidance.min/max"),
        (lambda d: d.update(start=[2.0, 0.1]), "start (2.0, 0.1) is inside obstacle 0"),
        (lambda d: d.update(goal=[10.0, 0.2]), "goal (10.0, 0.2) is inside obstacle 2"),
        (lambda d: d.update(goal=[20.0, 0.0]), "outside the bounds"),
        (lambda d: d["image"].update(scale=2), "image has unknown keys ['scale']"),
        (
            lambda d: d["guidance"].update(preview_s="long"),
            "guidance.preview_s must be a number, got 'long'",
        ),
        (lambda d: d["image"].update(file=3), "image.file must be a string, got 3"),
        (
            lambda d: d["obstacles"].append({"x": 1, "y": 1, "r": 0.1}),
            "obstacles must be a list of",
        ),
    ],
)
def test_malformed_scenes_are_rejected_naming_the_value(tmp_path: Path, edit, message) -> None:
    document = _scene_document()
    edit(document)
    path = _write(tmp_path, document)
    with pytest.raises(PlanningInputError, match=None) as error:
        load_run_scene(path)
    assert message in str(error.value)
    assert str(path) in str(error.value)


MARGIN_GUIDANCE = {"law": "margin_path", "min_forward_speed_mps": -0.25,
                   "max_lateral_speed_mps": 0.2, "slow_down_radius_m": 1.0,
                   "margins_m": [0.2, 0.1], "cross_track_gain_per_s": 0.3, "preview_s": 0.5,
                   "max_turn_rate_radps": 0.6, "correction_gain_m4_per_s": 0.001,
                   "correction_influence_m": 0.12}  # fmt: skip


def _margin_document() -> dict:
    document = _scene_document("obstacle_field.yaml")
    document["guidance"] = dict(MARGIN_GUIDANCE)
    return document


def test_margin_path_scene_loads_its_planner_and_gains(tmp_path: Path) -> None:
    scene = load_run_scene(_write(tmp_path, _margin_document()))
    assert scene.law == "margin_path"
    assert scene.margin_plan.margins_m == (0.2, 0.1)
    assert scene.following.cross_track_gain_per_s == 0.3
    assert scene.following.preview_s == 0.5 and scene.following.max_turn_rate_radps == 0.6
    assert scene.following.correction_influence_m == 0.12
    assert scene.guidance.max_lateral_speed_mps == 0.2
    assert scene.guidance.forward_speed_range_mps == (-0.25, 0.3)
    assert scene.tracking == TrackingGains()  # the y(x) tracking gains are not touched
    document = _margin_document()
    del document["guidance"]["margins_m"]
    default = load_run_scene(_write(tmp_path, document)).margin_plan
    assert default.margins_m == (0.2, 0.15, 0.1, 0.05)


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda g: g.update(lateral_gain_per_s=0.5), "do not apply to the margin_path law"),
        (lambda g: g.update(amplitude_m=0.5), "do not apply to the margin_path law"),
        (lambda g: g.update(margins_m=0.2), "margins_m must be a list of numbers"),
        (lambda g: g.update(margins_m=[0.1, 0.2]), "strictly decreasing"),
        (lambda g: g.update(margins_m=[0.2, "x"]), "guidance.margins_m must be a number"),
        (lambda g: g.update(margins_m=[]), "at least one margin"),
        (lambda g: g.update(min_forward_speed_mps=0.1), "must be <= 0 for the margin_path law"),
        (lambda g: g.update(max_turn_rate_radps=0.0), "max_turn_rate_radps must be > 0"),
        (lambda g: g.update(cross_track_gain_per_s=-1), "cross_track_gain_per_s must be >= 0"),
        (lambda g: g.update(law="apf_plan"), "do not apply to the apf_plan law"),
    ],
)
def test_margin_path_keys_are_validated(tmp_path: Path, edit, message) -> None:
    document = _margin_document()
    edit(document["guidance"])
    path = _write(tmp_path, document)
    with pytest.raises(PlanningInputError) as error:
        load_run_scene(path)
    assert message in str(error.value) and str(path) in str(error.value)


def test_scene_file_that_is_not_yaml_or_not_a_mapping(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("start: [0, 0\n")
    with pytest.raises(PlanningInputError, match="not valid YAML"):
        load_run_scene(bad)
    bad.write_text("- 1\n- 2\n")
    with pytest.raises(PlanningInputError, match="must be a mapping"):
        load_run_scene(bad)
    with pytest.raises(PlanningInputError, match="cannot read scene file"):
        load_run_scene(tmp_path / "missing.yaml")


# --- the CLI's bad input: one line on stderr, exit code 2 ----------------------------------


def _exit_code(argv: list[str], capsys) -> tuple[int, str]:
    with pytest.raises(SystemExit) as stop:
        run_cli.main(argv)
    err = capsys.readouterr().err
    return stop.value.code, err


def _image_scene(tmp_path: Path, image_obstacles: list, **changes) -> Path:
    """The slalom scene with its image replaced by one rendered with ``image_obstacles``."""
    document = _scene_document()
    document.update(changes)
    calibration = PixelCalibration(0.015, (-1.0, -1.5))
    config = ObstacleImageConfig(width_px=934, height_px=200)
    image = render_obstacle_image(image_obstacles, calibration, np.random.default_rng(3), config)
    write_png(tmp_path / "image.png", image.image_bgr)
    document["image"]["file"] = "image.png"
    return _write(tmp_path, document)


def _assert_one_line(err: str, *words: str) -> None:
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    for word in words:
        assert word in lines[0], err


def test_cli_malformed_scene(tmp_path: Path, capsys) -> None:
    document = _scene_document()
    document["robot_radius"] = 0.2
    code, err = _exit_code(["--scene", str(_write(tmp_path, document))], capsys)
    assert code == 2
    _assert_one_line(err, "unknown keys ['robot_radius']")


def test_cli_missing_scene_and_missing_argument(tmp_path: Path, capsys) -> None:
    code, err = _exit_code(["--scene", str(tmp_path / "none.yaml")], capsys)
    assert code == 2
    _assert_one_line(err, "cannot read scene file")
    code, err = _exit_code([], capsys)
    assert code == 2
    _assert_one_line(err, "--scene")


@pytest.mark.parametrize(("content", "words"), [(b"", ("empty",)), (b"not a png", ("decoded",))])
def test_cli_empty_or_unreadable_image(tmp_path: Path, capsys, content: bytes, words) -> None:
    document = _scene_document()
    (tmp_path / "image.png").write_bytes(content)
    document["image"]["file"] = "image.png"
    code, err = _exit_code(["--scene", str(_write(tmp_path, document))], capsys)
    assert code == 2
    _assert_one_line(err, *words)


def test_cli_missing_image(tmp_path: Path, capsys) -> None:
    document = _scene_document()
    document["image"]["file"] = "nowhere.png"
    code, err = _exit_code(["--scene", str(_write(tmp_path, document))], capsys)
    assert code == 2
    _assert_one_line(err, "does not exist")


def test_cli_image_without_obstacles(tmp_path: Path, capsys) -> None:
    code, err = _exit_code(["--scene", str(_image_scene(tmp_path, []))], capsys)
    assert code == 2
    _assert_one_line(err, "no obstacles detected", "nothing to plan around")


def test_cli_goal_inside_a_detected_obstacle(tmp_path: Path, capsys) -> None:
    # the ground truth lacks the pole the image shows at (6, 0): only detection can catch it
    path = _image_scene(tmp_path, [(2.0, 0.0, 0.1), (6.0, 0.0, 0.1)], goal=[6.0, 0.3],
                        obstacles=[[2.0, 0.0, 0.1]])  # fmt: skip
    code, err = _exit_code(["--scene", str(path)], capsys)
    assert code == 2
    _assert_one_line(err, "with the detected obstacles", "goal (6.0, 0.3) is inside obstacle 1")


def test_cli_unreachable_goal(tmp_path: Path, capsys) -> None:
    ring = [(10.0 + math.cos(a), math.sin(a), 0.15) for a in np.linspace(0, 2 * math.pi, 13)[:-1]]
    path = _image_scene(tmp_path, ring, goal=[10.0, 0.0], obstacles=[list(c) for c in ring])
    code, err = _exit_code(["--scene", str(path)], capsys)
    assert code == 2
    _assert_one_line(err, "unreachable")


def test_cli_speed_outside_the_library(tmp_path: Path, capsys) -> None:
    document = _scene_document()
    document["speed_mps"] = 2.5
    document["guidance"].update(min_forward_speed_mps=2.5)
    code, err = _exit_code(["--scene", str(_write(tmp_path, document))], capsys)
    assert code == 2
    _assert_one_line(err, "outside the gait library's range")


def test_cli_poles_not_in_a_row(tmp_path: Path, capsys) -> None:
    poles = [(2.0, 0.0, 0.1), (6.0, 0.6, 0.1), (10.0, 0.0, 0.1)]
    path = _image_scene(tmp_path, poles, obstacles=[list(p) for p in poles])
    code, err = _exit_code(["--scene", str(path)], capsys)
    assert code == 2
    _assert_one_line(err, "not in a row")


# --- guidance laws ---------------------------------------------------------------------------


def test_apf_law_heads_for_the_goal_at_the_cruise_speed() -> None:
    config = GuidanceConfig(cruise_speed_mps=0.6)
    v = apf_velocity_W(np.array([1.0, 1.0]), np.array([4.0, 5.0]), NO_OBSTACLES, 0.25, config)
    assert np.linalg.norm(v) == pytest.approx(0.6, abs=1e-12)
    assert v == pytest.approx(0.6 * np.array([0.6, 0.8]), abs=1e-12)


def test_apf_law_turns_away_from_an_obstacle_ahead() -> None:
    config = GuidanceConfig(cruise_speed_mps=0.6)
    obstacle_left = np.array([[1.0, 0.2, 0.3]])  # ahead, slightly to the left
    v = apf_velocity_W(np.zeros(2), np.array([6.0, 0.0]), obstacle_left, 0.25, config)
    assert v[1] < -0.02 and v[0] > 0.0  # steers right, still forward
    assert np.linalg.norm(v) == pytest.approx(0.6, abs=1e-12)
    obstacle_right = obstacle_left * [1.0, -1.0, 1.0]  # the mirror image steers left
    mirrored = apf_velocity_W(np.zeros(2), np.array([6.0, 0.0]), obstacle_right, 0.25, config)
    assert mirrored == pytest.approx(v * [1.0, -1.0], abs=1e-12)
    far = np.array([[1.5, 3.0, 0.3]])  # beyond the influence distance: no effect
    v = apf_velocity_W(np.zeros(2), np.array([6.0, 0.0]), far, 0.25, config)
    assert v == pytest.approx([0.6, 0.0], abs=1e-12)


def test_apf_law_stops_at_the_goal_and_slows_down_near_it() -> None:
    config = GuidanceConfig(cruise_speed_mps=0.6, goal_tolerance_m=0.3, slow_down_radius_m=2.0)
    goal = np.array([5.0, 0.0])
    assert not np.any(apf_velocity_W(np.array([4.75, 0.0]), goal, NO_OBSTACLES, 0.25, config))
    v = apf_velocity_W(np.array([4.0, 0.0]), goal, NO_OBSTACLES, 0.25, config)
    assert v == pytest.approx([0.3, 0.0], abs=1e-12)  # half the slow-down radius away
    assert heading_command(np.zeros(2), 0.3, config) == heading_command(np.zeros(2), 0.0, config)
    assert heading_command(np.zeros(2), 0.3, config).vx_mps == 0.0


def test_heading_command_rotates_and_clips() -> None:
    config = GuidanceConfig(forward_speed_range_mps=(0.5, 0.7), max_lateral_speed_mps=0.15)
    world = np.array([0.6, 0.1])
    yaw = math.radians(10.0)
    command = heading_command(world, yaw, config)
    c, s = math.cos(yaw), math.sin(yaw)
    assert command.vx_mps == pytest.approx(c * 0.6 + s * 0.1, abs=1e-12)
    assert command.vy_mps == pytest.approx(-s * 0.6 + c * 0.1, abs=1e-12)
    assert command.yaw_rate_radps == 0.0
    assert heading_command(np.array([0.1, 0.0]), 0.0, config).vx_mps == 0.5
    assert heading_command(np.array([2.0, 0.0]), 0.0, config).vx_mps == 0.7
    assert heading_command(np.array([0.6, -1.0]), 0.0, config).vy_mps == -0.15
    assert heading_command(np.array([0.6, 1.0]), 0.0, config).vy_mps == 0.15


def test_repulsion_points_away_vanishes_outside_and_stays_finite_inside() -> None:
    obstacle = np.array([[0.0, 0.0, 0.3]])
    kwargs = {"gain_m4_per_s": 0.05, "influence_m": 1.0, "min_gap_m": 0.02}
    v = repulsive_velocity_W(np.array([0.0, 0.8]), obstacle, 0.25, **kwargs)
    assert v[0] == pytest.approx(0.0, abs=1e-12) and v[1] > 0.0
    assert not np.any(repulsive_velocity_W(np.array([0.0, 1.6]), obstacle, 0.25, **kwargs))
    inside = repulsive_velocity_W(np.array([0.0, 0.3]), obstacle, 0.25, **kwargs)
    assert np.all(np.isfinite(inside)) and inside[1] > 0.0


def test_slalom_course_passes_alternate_sides_at_the_amplitude() -> None:
    course = SlalomCourse(first_pole_x_m=2.0, spacing_m=4.0, pole_count=3, row_y_m=0.1,
                          amplitude_m=0.5, first_side=1)  # fmt: skip
    ys = [course.reference_y_m(x) for x in (2.0, 6.0, 10.0)]
    assert ys == pytest.approx([0.6, -0.4, 0.6], abs=1e-12)
    assert course.x_range_m == (0.0, 12.0)
    assert course.reference_y_m(-1.0) == course.reference_y_m(13.0) == 0.1
    for x in (0.5, 3.3, 7.9, 11.2):  # the slope is the path's derivative
        numeric = (course.reference_y_m(x + 1e-6) - course.reference_y_m(x - 1e-6)) / 2e-6
        assert course.reference_slope(x) == pytest.approx(numeric, abs=1e-6)
    # the paper's law: the slope is a cosine of x with the pole spacing, peak A pi / s at x_0
    assert course.reference_slope(0.0) == pytest.approx(0.5 * math.pi / 4.0, abs=1e-12)
    assert course.reference_slope(13.0) == 0.0


def test_slalom_course_fit_to_poles() -> None:
    poles = np.array([[6.01, 0.02, 0.1], [2.0, -0.01, 0.1], [10.0, 0.0, 0.1]])
    course = SlalomCourse.from_poles(poles, amplitude_m=0.5, first_side=-1)
    assert course.first_pole_x_m == 2.0 and course.pole_count == 3
    assert course.spacing_m == pytest.approx(4.0, abs=1e-12)
    assert course.row_y_m == pytest.approx(0.01 / 3, abs=1e-12)
    assert course.reference_y_m(2.0) == pytest.approx(course.row_y_m - 0.5, abs=1e-12)
    with pytest.raises(PlanningInputError, match="at least 2 poles"):
        SlalomCourse.from_poles(poles[:1], amplitude_m=0.5, first_side=1)
    with pytest.raises(PlanningInputError, match="not in a row"):
        SlalomCourse.from_poles(poles + [[0, 0, 0], [0, 0.6, 0], [0, 0, 0]], amplitude_m=0.5,
                                first_side=1)  # fmt: skip
    with pytest.raises(PlanningInputError, match="not evenly spaced"):
        SlalomCourse.from_poles(poles + [[0, 0, 0], [0, 0, 0], [3, 0, 0]], amplitude_m=0.5,
                                first_side=1)  # fmt: skip


def test_tracking_law_feedforward_feedback_and_goal_stop() -> None:
    course = SlalomCourse(2.0, 4.0, 3, 0.0, 0.5, 1)
    config = GuidanceConfig(cruise_speed_mps=0.6)
    gains = TrackingGains(feedforward_scale=0.5, lateral_gain_per_s=0.4)
    goal = np.array([12.0, 0.0])

    def velocity(x: float, y: float, g: TrackingGains = gains) -> np.ndarray:
        return tracking_velocity_W(np.array([x, y]), goal, course, NO_OBSTACLES, 0.25, config, g)

    on_path = velocity(2.0, 0.5)  # at the first pole's crest: slope 0, no error
    assert on_path == pytest.approx([0.6, 0.0], abs=1e-12)
    assert velocity(2.0, 0.7)[1] == pytest.approx(-0.4 * 0.2, abs=1e-12)  # feedback
    assert velocity(0.0, 0.0)[1] == pytest.approx(0.5 * 0.6 * 0.5 * math.pi / 4, abs=1e-12)
    previewed = velocity(1.5, 0.0, TrackingGains(feedforward_scale=0.0, lateral_gain_per_s=1.0,
                                                 preview_s=0.5 / 0.6))  # fmt: skip
    assert previewed[1] == pytest.approx(0.5, abs=1e-9)  # reads y_ref(2.0)
    assert not np.any(velocity(11.8, 0.1))


def test_tracking_law_slows_near_the_goal_and_walks_back_past_it() -> None:
    course = SlalomCourse(2.0, 4.0, 3, 0.0, 0.5, 1)
    config = GuidanceConfig(cruise_speed_mps=0.4, slow_down_radius_m=1.0)
    gains = TrackingGains(feedforward_scale=0.5, lateral_gain_per_s=0.2, preview_s=1.0)
    goal = np.array([12.0, 0.0])

    def velocity(x: float, y: float) -> np.ndarray:
        return tracking_velocity_W(np.array([x, y]), goal, course, NO_OBSTACLES, 0.25, config,
                                   gains)  # fmt: skip

    assert velocity(10.0, 0.5)[0] == pytest.approx(0.4, abs=1e-12)  # cruise far from the goal
    assert velocity(11.5, 0.0)[0] == pytest.approx(0.2, abs=1e-12)  # half the radius left
    beside = velocity(12.0, 0.5)  # level with the goal, off to its side: close in sideways
    assert beside == pytest.approx([0.0, -0.2 * 0.5], abs=1e-12)
    past = velocity(12.5, -0.4)  # past the goal's x: walk back, steer to the goal's y
    assert past[0] == pytest.approx(-0.2, abs=1e-12) and past[1] == pytest.approx(0.08)
    command = heading_command(velocity(14.0, 0.0), 0.0,
                              GuidanceConfig(forward_speed_range_mps=(-0.25, 0.4)))  # fmt: skip
    assert command.vx_mps == -0.25  # the clip range bounds the walk back


def test_tracking_correction_is_lateral_only() -> None:
    course = SlalomCourse(2.0, 4.0, 3, 0.0, 0.5, 1)
    config = GuidanceConfig(cruise_speed_mps=0.4)
    pole = np.array([[2.3, 0.2, 0.1]])  # ahead and to the right of the robot at (2.0, 0.5)
    v = tracking_velocity_W(np.array([2.0, 0.5]), np.array([12.0, 0.0]), course, pole, 0.25,
                            config, TrackingGains(lateral_gain_per_s=0.0))  # fmt: skip
    assert v[0] == pytest.approx(0.4, abs=1e-12) and v[1] > 0.0


def test_path_reference_smooths_and_refuses_backtracking() -> None:
    x = np.linspace(0.0, 6.0, 121)
    y = np.where(x < 3.0, 0.0, 0.5)  # a step, smoothed into a ramp
    reference = PathReference.from_path(np.column_stack((x, y)), smoothing_m=1.0)
    assert reference.reference_y_m(0.5) == pytest.approx(0.0, abs=1e-12)
    assert reference.reference_y_m(5.5) == pytest.approx(0.5, abs=1e-12)
    assert 0.0 < reference.reference_y_m(3.0) < 0.5
    assert reference.reference_slope(3.0) == pytest.approx(0.5, rel=0.1)  # 0.5 m over ~1 m
    assert reference.reference_slope(7.0) == 0.0
    back = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 0.5], [2.0, 0.5]])
    with pytest.raises(PlanningInputError, match="turns back 0.50 m"):
        PathReference.from_path(back)


# --- a short closed-loop walk ------------------------------------------------------------------


@pytest.mark.slow
def test_short_closed_loop_walk_moves_towards_the_goal(tmp_path: Path, capsys) -> None:
    document = _scene_document()
    document["timeout_s"] = 3.0
    path = _write(tmp_path, document)
    record, plots = tmp_path / "run.html", tmp_path / "plots"
    argv = ["--scene", str(path), "--json", "--record", str(record), "--plots", str(plots)]
    with pytest.raises(SystemExit) as stop:
        run_cli.main(argv)
    assert stop.value.code == 1  # 3 s is not enough to reach the goal
    summary = json.loads(capsys.readouterr().out)
    assert summary["fell"] is False and summary["reached"] is False
    assert summary["time_s"] == pytest.approx(3.0)
    assert summary["final_position_m"][0] > 1.0  # about 0.4 m/s from x = 0
    assert summary["final_distance_m"] < 12.0 - 1.0
    assert summary["min_clearance_m"] > 0.0
    assert summary["steps"] >= 4
    assert summary["failure"].startswith("timed out")
    assert [o["truth_index"] for o in summary["detected"]["obstacles"]] == [0, 1, 2]
    assert max(o["centre_error_m"] for o in summary["detected"]["obstacles"]) < 0.02
    assert record.stat().st_size > 10_000
    assert {p.name for p in plots.iterdir()} >= {"path.png", "commands.png", "speed.png"}


def test_cli_non_utf8_scene(tmp_path: Path, capsys) -> None:
    path = tmp_path / "latin1.yaml"
    path.write_bytes(
        ("description: caf\xe9\n" + yaml.safe_dump(_scene_document())).encode("latin-1")
    )
    code, err = _exit_code(["--scene", str(path)], capsys)
    assert code == 2
    _assert_one_line(err, "cannot read scene file", "utf-8")


@pytest.mark.parametrize("flag", ["--record", "--plots"])
def test_cli_unwritable_output_is_refused_before_detection(
    tmp_path: Path, capsys, monkeypatch, flag: str
) -> None:
    monkeypatch.setattr(run_cli, "navigate", lambda *a, **k: pytest.fail("detection ran"))
    blocker = tmp_path / "file"
    blocker.write_text("")
    scene = _write(tmp_path, _scene_document())
    code, err = _exit_code(["--scene", str(scene), flag, str(blocker / "out" / "x.html")], capsys)
    assert code == 2
    _assert_one_line(err, "cannot write outputs")
