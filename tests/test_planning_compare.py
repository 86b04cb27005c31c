"""The planner comparison: the table on a fixed seed, kept failures, the exact yardstick."""

from __future__ import annotations

import math

import pytest

from planning.errors import NoPathError, PlanningInputError
from planning.paths.astar import AstarConfig
from planning.paths.comparison import (
    PLANNERS,
    ComparisonConfig,
    iter_scene_runs,
    run_planners,
    summarize,
)
from planning.paths.scene_generation import enclosed_goal_scene

RATIO_ABS = 0.005
"""Tolerance on a mean length ratio: the planners are deterministic, the margin absorbs
floating-point differences between machines."""


@pytest.fixture(scope="module")
def seed_5() -> dict:
    return summarize(list(iter_scene_runs(8, seed=5)))


def test_table_on_seed_5(seed_5: dict) -> None:
    planners = seed_5["planners"]
    assert seed_5["scenes"] == 8 and seed_5["common_scenes"] == 5
    assert seed_5["unsolvable_draws_replaced"] == 0 and seed_5["exact_outside_bounds"] == 0
    expected = {  # success rate, mean length ratio over the planner's successes
        "apf": (0.625, 1.054),
        "apf_escape": (1.0, 1.068),  # rollout-chosen escapes with backtracking (was 1.160)
        "apf_escape_shortcut": (1.0, 1.021),
        "astar": (1.0, 1.053),
        "theta_star": (1.0, 1.003),
    }
    for name, (success, ratio) in expected.items():
        assert planners[name]["success_rate"] == success, name
        assert planners[name]["mean_length_ratio_successes"] == pytest.approx(ratio, abs=RATIO_ABS)
    assert planners["apf"]["mean_length_ratio"] is None  # failures count as infinitely long
    assert planners["apf"]["statuses"] == {"local_minimum": 3, "reached": 5}
    for name in PLANNERS:
        row = planners[name]
        assert row["failures"] == round(8 * (1.0 - row["success_rate"]))
        assert row["mean_length_ratio_successes"] >= 1.0  # the yardstick is the shortest path
        assert row["min_clearance_m"] >= 0.0
    # the shortcut keeps its gap, the any-angle planner meets the 2 % target
    assert planners["apf_escape_shortcut"]["min_clearance_m"] >= 0.1 - 1e-9
    assert planners["theta_star"]["mean_length_ratio"] <= 1.02


def test_grid_failures_are_kept_not_redrawn() -> None:
    # on a 0.8 m grid one goal cell overlaps an obstacle: a failure of both grid planners
    config = ComparisonConfig(astar=AstarConfig(resolution_m=0.8))
    summary = summarize(list(iter_scene_runs(6, seed=5, config=config)))
    assert summary["scenes"] == 6
    for name in ("astar", "theta_star"):
        row = summary["planners"][name]
        assert row["statuses"] == {"endpoint_cell_blocked": 1, "reached": 5}
        assert row["mean_length_ratio"] is None
        assert row["median_length_ratio"] is not None and math.isfinite(row["median_length_ratio"])


def test_a_provably_unsolvable_scene_raises() -> None:
    with pytest.raises(NoPathError, match="separate the goal"):
        run_planners(enclosed_goal_scene())


@pytest.mark.parametrize(
    ("count", "seed", "match"), [(0, 0, "count must be >= 1"), (3, -1, "seed must be >= 0")]
)
def test_bad_count_or_seed_is_rejected(count: int, seed: int, match: str) -> None:
    with pytest.raises(PlanningInputError, match=match):
        iter_scene_runs(count, seed=seed)


def test_bad_config_is_rejected() -> None:
    with pytest.raises(PlanningInputError, match="shortcut_gap_m"):
        ComparisonConfig(shortcut_gap_m=-0.1)
    with pytest.raises(PlanningInputError, match="max_draws_per_scene"):
        ComparisonConfig(max_draws_per_scene=0)


def _compare_exit(argv: list[str], capsys) -> tuple[int, list[str]]:
    """Exit code and stderr lines of ``planning.compare``'s ``main`` called in-process."""
    from planning.compare import main

    try:
        code = main(argv)
    except SystemExit as exit_:
        code = exit_.code
    return code, [line for line in capsys.readouterr().err.splitlines() if line.strip()]


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["--seed", "-1"], "--seed: must be >= 0, got -1"),
        (["--scenes", "0"], "--scenes: must be in [1, 100000], got 0"),
        (["--scenes", "-5"], "got -5"),
        (["--scenes", "1000000"], "got 1000000"),
        (["--seed", "1.5"], "not an integer: '1.5'"),
    ],
)
def test_compare_cli_bad_values_exit_2_with_one_line(argv, needle, tmp_path, capsys) -> None:
    code, lines = _compare_exit([*argv, "--out", str(tmp_path / "out")], capsys)
    assert code == 2 and len(lines) == 1 and lines[0].startswith("error:"), lines
    assert needle in lines[0]
    assert not (tmp_path / "out").exists()


def test_compare_cli_refuses_an_unwritable_out_before_the_scenes(
    tmp_path, capsys, monkeypatch
) -> None:
    import planning.compare as cli

    monkeypatch.setattr(cli, "iter_scene_runs", lambda *a, **k: pytest.fail("scenes ran"))
    blocker = tmp_path / "file"
    blocker.write_text("")
    code, lines = _compare_exit(["--scenes", "2", "--out", str(blocker / "out")], capsys)
    assert code == 2 and len(lines) == 1 and "cannot write outputs" in lines[0], lines
