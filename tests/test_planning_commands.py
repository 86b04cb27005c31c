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
from planning.paths.scene import Scene, load_scene
from planning.perception.obstacle_image import (
    ObstacleImageConfig,
    generate_obstacle_image,
    write_png,
)

REPO = Path(__file__).resolve().parents[1]
POSITION_TOL_M = 1e-9


SCENE_YAML = """
start: [0.0, 0.0]
goal: [5.0, 0.5]
robot_radius_m: 0.3
bounds: {x_min: -1.0, x_max: 6.0, y_min: -3.0, y_max: 3.0}
obstacles:
  - [2.5, 0.0, 0.5]
  - [4.0, 1.5, 0.3]
"""


def test_load_scene_reads_the_file(tmp_path: Path) -> None:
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
        (("- [2.5, 0.0, 0.5]", "- [2.5, .nan, 0.5]"), "obstacle 0 must be a finite number"),
        (("- [4.0, 1.5, 0.3]", "- {x: 4.0, y: 1.5, r: 0.3}"), "obstacles must be a list of num"),
        (("robot_radius_m: 0.3", "robot_radius_m: wide"), "robot_radius_m must be a number"),
        (("x_max: 6.0", "x_max: 6.0, z_max: 1.0"), r"bounds has unknown keys \['z_max'\]"),
        (("y_max: 3.0", "y_max: [3.0]"), r"bounds.y_max must be a number, got \[3.0\]"),
        (("bounds: {", "bounds_m: {"), r"unknown keys \['bounds_m'\]"),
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


def test_load_scene_names_an_unknown_key_and_a_wrong_type(tmp_path: Path) -> None:
    path = tmp_path / "scene.yaml"
    path.write_text(SCENE_YAML + "speed_mps: 1.0\n")
    with pytest.raises(PlanningInputError, match=r"scene\.yaml: unknown keys \['speed_mps'\]"):
        load_scene(path=path)
    path.write_text(SCENE_YAML.replace("goal: [5.0, 0.5]", "goal: [5.0, north]"))
    with pytest.raises(
        PlanningInputError, match=r"scene\.yaml: goal must be a number, got 'north'"
    ):
        load_scene(path=path)
    path.write_bytes(SCENE_YAML.encode() + b"# \xff\n")
    with pytest.raises(PlanningInputError, match="not UTF-8 text"):
        load_scene(path=path)


def test_load_scene_rejects_missing_and_non_mapping_files(tmp_path: Path) -> None:
    with pytest.raises(PlanningInputError, match="cannot read scene file"):
        load_scene(path=tmp_path / "missing.yaml")
    listing = tmp_path / "list.yaml"
    listing.write_text("- 1\n- 2\n")
    with pytest.raises(PlanningInputError, match="must be a mapping"):
        load_scene(path=listing)


@pytest.mark.parametrize(
    "module",
    [
        "planning.paths.apf",
        "planning.paths.astar",
        "planning.perception.calibration",
        "planning.perception.detection_evaluation",
        "planning.paths.path_geometry",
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


@pytest.mark.slow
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


@pytest.mark.slow
def test_compare_cli_table_and_bad_count(tmp_path: Path) -> None:
    table = run_cli("planning.compare", "--scenes", "2", "--out", str(tmp_path))
    assert table.returncode == 0, table.stderr
    assert table.stdout.splitlines()[1].split()[0] == "planner"
    assert_one_line_error(run_cli("planning.compare", "--scenes", "x"), "'x'")
