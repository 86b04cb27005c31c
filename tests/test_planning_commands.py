"""Velocity commands, scene files, doctests and the planning CLIs (run as subprocesses)."""

from __future__ import annotations

import doctest
import importlib
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from planning.errors import PlanningInputError
from planning.obstacle_image import ObstacleImageConfig, generate_obstacle_image, write_png
from planning.scene import Scene, load_scene
from planning.velocity_commands import (
    VelocityCommandConfig,
    direction_code,
    format_command_table,
    path_to_velocity_commands,
)

REPO = Path(__file__).resolve().parents[1]
POSITION_TOL_M = 1e-9


def replay(segments, start: np.ndarray, heading_rad: float) -> tuple[np.ndarray, float]:
    """Integrate heading-frame commands exactly (each turn or walk is separate)."""
    position = start.astype(float).copy()
    for segment in segments:
        assert segment.heading_rad == pytest.approx(heading_rad, abs=1e-12)
        c, s = math.cos(heading_rad), math.sin(heading_rad)
        world = np.array(
            [c * segment.vx_mps - s * segment.vy_mps, s * segment.vx_mps + c * segment.vy_mps]
        )
        position += world * segment.duration_s
        heading_rad += segment.yaw_rate_radps * segment.duration_s
    return position, heading_rad


def test_commands_replay_to_the_path_end_in_world_frame() -> None:
    path = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 1.5], [0.5, 3.0]])
    segments = path_to_velocity_commands(path)
    assert len(segments) == 3
    assert all(s.yaw_rate_radps == 0.0 for s in segments)
    speeds = [math.hypot(s.vx_mps, s.vy_mps) for s in segments]
    np.testing.assert_allclose(speeds, 0.5)
    end, heading = replay(segments, path[0], 0.0)
    np.testing.assert_allclose(end, path[-1], atol=POSITION_TOL_M)
    assert heading == 0.0
    assert [s.direction_code for s in segments] == [(1, 0), (0, 1), (-1, 1)]


def test_face_path_turns_in_place_then_walks_forward() -> None:
    path = np.array([[0.0, 0.0], [0.0, 2.0], [-1.0, 2.0]])
    config = VelocityCommandConfig(face_path=True, max_yaw_rate_radps=0.5)
    segments = path_to_velocity_commands(path, config=config)
    turns = segments[0::2]
    walks = segments[1::2]
    assert [t.yaw_rate_radps for t in turns] == [0.5, 0.5]
    assert [t.duration_s for t in turns] == pytest.approx([math.pi, math.pi])  # 90 deg at 0.5
    assert all(w.vy_mps == pytest.approx(0.0, abs=1e-12) and w.vx_mps > 0 for w in walks)
    assert [w.direction_code for w in walks] == [(1, 0), (1, 0)]
    assert [t.direction_code for t in turns] == [(0, 0), (0, 0)]
    end, heading = replay(segments, path[0], 0.0)
    np.testing.assert_allclose(end, path[-1], atol=POSITION_TOL_M)
    assert heading == pytest.approx(math.pi)


def test_speed_from_timestamps_is_clipped_to_range() -> None:
    path = np.array([[0.0, 0.0], [3.0, 0.0], [3.0, 0.2]])
    times = np.array([0.0, 1.0, 11.0])  # 3 m/s, then 0.02 m/s
    config = VelocityCommandConfig(min_speed_mps=0.1, max_speed_mps=1.0, simplify_tolerance_m=0.0)
    fast, slow = path_to_velocity_commands(path, times_s=times, config=config)
    assert (fast.vx_mps, fast.duration_s) == pytest.approx((1.0, 3.0))
    assert (slow.vy_mps, slow.duration_s) == pytest.approx((0.1, 2.0))
    end, _ = replay([fast, slow], path[0], 0.0)
    np.testing.assert_allclose(end, path[-1], atol=POSITION_TOL_M)


def test_dense_path_is_simplified_and_speeds_never_exceed_limit() -> None:
    angles = np.linspace(0.0, math.pi, 400)
    arc = np.column_stack((np.cos(angles), np.sin(angles)))
    times = np.linspace(0.0, 1.0, 400)  # ~3.1 m/s, above the 1 m/s limit
    segments = path_to_velocity_commands(arc, times_s=times)
    assert 5 <= len(segments) <= 20
    assert max(math.hypot(s.vx_mps, s.vy_mps) for s in segments) <= 1.0 + 1e-12
    end, _ = replay(segments, arc[0], 0.0)
    np.testing.assert_allclose(end, arc[-1], atol=POSITION_TOL_M)


@pytest.mark.parametrize(
    ("degrees", "code"),
    [
        (0, (1, 0)),
        (45, (1, 1)),
        (90, (0, 1)),
        (135, (-1, 1)),
        (180, (-1, 0)),
        (-135, (-1, -1)),
        (-90, (0, -1)),
        (-45, (1, -1)),
        (22, (1, 0)),
        (23, (1, 1)),
    ],
)
def test_eight_direction_code(degrees: float, code: tuple[int, int]) -> None:
    angle = math.radians(degrees)
    assert direction_code(0.7 * math.cos(angle), 0.7 * math.sin(angle)) == code


def test_command_table_lists_every_segment() -> None:
    segments = path_to_velocity_commands(np.array([[0.0, 0.0], [1.0, 1.0], [1.0, 0.0]]))
    lines = format_command_table(segments).splitlines()
    assert lines[0].split() == [
        "seg",
        "duration_s",
        "vx_mps",
        "vy_mps",
        "yaw_radps",
        "dir_x",
        "dir_y",
    ]
    assert [line.split()[-2:] for line in lines[1:]] == [["1", "1"], ["0", "-1"]]


def test_bad_command_inputs_raise() -> None:
    with pytest.raises(PlanningInputError, match="strictly increasing"):
        path_to_velocity_commands(np.zeros((3, 2)), times_s=np.array([0.0, 1.0, 1.0]))
    with pytest.raises(PlanningInputError, match="shape"):
        path_to_velocity_commands(np.zeros((3, 3)))
    with pytest.raises(PlanningInputError, match="cruise_speed_mps 2.0"):
        VelocityCommandConfig(cruise_speed_mps=2.0)


SCENE_YAML = """
start: [0.0, 0.0]
goal: [5.0, 0.5]
robot_radius_m: 0.3
bounds: {x_min: -1.0, x_max: 6.0, y_min: -3.0, y_max: 3.0}
obstacles:
  - [2.5, 0.0, 0.5]
  - {x: 4.0, y: 1.5, r: 0.3}
"""


def test_load_scene_reads_both_obstacle_forms(tmp_path: Path) -> None:
    path = tmp_path / "scene.yaml"
    path.write_text(SCENE_YAML)
    scene = load_scene(path=path)
    assert scene == Scene(
        start=(0.0, 0.0),
        goal=(5.0, 0.5),
        obstacles=((2.5, 0.0, 0.5), (4.0, 1.5, 0.3)),
        robot_radius_m=0.3,
        bounds=(-1.0, 6.0, -3.0, 3.0),
    )
    assert scene.obstacle_array.shape == (2, 3)


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (("start: [0.0, 0.0]", "start: [2.5, 0.2]"), "start .* inside obstacle 0"),
        (("goal: [5.0, 0.5]", "goal: [9.0, 0.5]"), "goal .* outside the bounds"),
        (("goal: [5.0, 0.5]", "goal: [5.0]"), "goal must have 2 numbers"),
        (("goal: [5.0, 0.5]", "goal: [5.0, yes]"), "goal must be a number"),
        (("robot_radius_m: 0.3", "robot_radius_m: -0.3"), "robot_radius_m must be >= 0"),
        (("robot_radius_m: 0.3", "robot_radius: 0.3"), "unknown keys"),
        (("- [2.5, 0.0, 0.5]", "- [2.5, 0.0, 0.0]"), "obstacle 0 radius must be > 0"),
        (("- [2.5, 0.0, 0.5]", "- [2.5, .nan, 0.5]"), "obstacle 0 must be finite"),
        (("{x: 4.0, y: 1.5, r: 0.3}", "{x: 4.0, y: 1.5}"), "obstacle 1 must have keys"),
        (("x_max: 6.0", "x_max: -2.0"), "x_min < x_max"),
        (("start: [0.0, 0.0]", "start: [0.0, 0.0"), "not valid YAML"),
    ],
)
def test_load_scene_rejects_malformed_files(tmp_path: Path, edit, message: str) -> None:
    path = tmp_path / "scene.yaml"
    old, new = edit
    assert old in SCENE_YAML
    path.write_text(SCENE_YAML.replace(old, new))
    with pytest.raises(PlanningInputError, match=message):
        load_scene(path=path)


def test_load_scene_rejects_missing_and_non_mapping_files(tmp_path: Path) -> None:
    with pytest.raises(PlanningInputError, match="cannot read scene file"):
        load_scene(path=tmp_path / "missing.yaml")
    listing = tmp_path / "list.yaml"
    listing.write_text("- 1\n- 2\n")
    with pytest.raises(PlanningInputError, match="must hold a mapping"):
        load_scene(path=listing)


@pytest.mark.parametrize(
    "module",
    [
        "planning.apf",
        "planning.astar",
        "planning.calibration",
        "planning.detection_evaluation",
        "planning.path_geometry",
        "planning.velocity_commands",
    ],
)
def test_doctests(module: str) -> None:
    result = doctest.testmod(importlib.import_module(module))
    assert result.attempted > 0
    assert result.failed == 0


def run_cli(*args: str, cwd: Path = REPO) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", *args], cwd=cwd, capture_output=True, text=True, timeout=120
    )


def assert_one_line_error(result: subprocess.CompletedProcess[str], needle: str) -> None:
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error:") and needle in lines[0], lines


@pytest.fixture(scope="module")
def image_file(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, object]:
    config = ObstacleImageConfig(obstacle_count_range=(3, 3))
    generated = generate_obstacle_image(np.random.default_rng(8), config)
    path = write_png(tmp_path_factory.mktemp("img") / "scene.png", generated.image_bgr)
    return path, generated


def test_detect_cli_prints_obstacles_as_json(image_file) -> None:
    path, generated = image_file
    origin = generated.calibration.origin_m
    result = run_cli(
        "planning.detect",
        str(path),
        "--metres-per-pixel",
        repr(generated.calibration.metres_per_pixel),
        f"--origin={origin[0]!r},{origin[1]!r}",
        "--json",
    )
    assert result.returncode == 0, result.stderr
    found = json.loads(result.stdout)["obstacles"]
    assert len(found) == 3
    truth = sorted(generated.obstacles_m)
    for obstacle, (x, y, r) in zip(found, truth, strict=True):
        assert math.hypot(obstacle["x_m"] - x, obstacle["y_m"] - y) <= 0.02
        assert abs(obstacle["radius_m"] - r) <= 0.02


def test_detect_cli_reports_no_obstacles_with_a_note(tmp_path: Path) -> None:
    config = ObstacleImageConfig(obstacle_count_range=(0, 0))
    generated = generate_obstacle_image(np.random.default_rng(1), config)
    path = write_png(tmp_path / "floor.png", generated.image_bgr)
    result = run_cli("planning.detect", str(path), "--metres-per-pixel", "0.01", "--json")
    assert result.returncode == 0, result.stderr
    payload = json.loads(result.stdout)
    assert payload["obstacles"] == [] and "no obstacles" in payload["note"]
    assert "note: no obstacles" in result.stderr


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (("missing.png", "--metres-per-pixel", "0.01"), "missing.png does not exist"),
        (("empty.png", "--metres-per-pixel", "0.01"), "empty.png is empty"),
        (("garbage.png", "--metres-per-pixel", "0.01"), "cannot be decoded"),
        (("IMAGE", "--metres-per-pixel", "-0.01"), "got -0.01"),
        (("IMAGE", "--metres-per-pixel", "abc"), "'abc'"),
        (("IMAGE", "--metres-per-pixel", "0.01", "--origin", "1;2"), "'1;2'"),
        (("IMAGE",), "--metres-per-pixel"),
    ],
)
def test_detect_cli_bad_input_exits_2(tmp_path: Path, image_file, args, needle: str) -> None:
    (tmp_path / "empty.png").write_bytes(b"")
    (tmp_path / "garbage.png").write_bytes(b"GIF89a but not really")
    image = str(image_file[0])
    argv = [str(tmp_path / a) if a.endswith(".png") else image if a == "IMAGE" else a for a in args]
    assert_one_line_error(run_cli("planning.detect", *argv), needle)


def test_compare_cli_runs_and_reports_keys(tmp_path: Path) -> None:
    result = run_cli(
        "planning.compare", "--scenes", "5", "--seed", "3", "--json", "--out", str(tmp_path)
    )
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)
    assert summary["scenes"] == 5
    assert set(summary["planners"]) == {
        "apf",
        "apf_escape",
        "apf_escape_shortcut",
        "astar",
        "theta_star",
    }
    for metrics in summary["planners"].values():
        assert {"success_rate", "mean_length_ratio", "mean_time_s", "min_clearance_m"} <= set(
            metrics
        )
        assert 0.0 <= metrics["success_rate"] <= 1.0
        assert metrics["mean_length_ratio_successes"] >= 1.0 - 1e-9  # exact path is shortest
    astar = summary["planners"]["astar"]
    assert astar["success_rate"] == 1.0 and astar["min_clearance_m"] >= 0.0
    assert (
        summary["planners"]["apf_escape"]["success_rate"]
        >= summary["planners"]["apf"]["success_rate"]
    )
    assert json.loads((tmp_path / "compare.json").read_text()) == summary
    for trap in ("blocked_line", "u_pocket"):
        assert summary["trap_scenes"][trap]["apf"] == "local_minimum"
        assert summary["trap_scenes"][trap]["apf_escape"] == "reached"
    for figure in ("compare_paths.png", "trap_scenes.png"):
        assert (tmp_path / figure).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_compare_cli_table_and_bad_count(tmp_path: Path) -> None:
    table = run_cli("planning.compare", "--scenes", "2", "--out", str(tmp_path))
    assert table.returncode == 0, table.stderr
    assert table.stdout.splitlines()[1].split()[0] == "planner"
    assert_one_line_error(run_cli("planning.compare", "--scenes", "x"), "'x'")
