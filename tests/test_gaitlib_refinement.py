"""The refinement rule of the gait space (gaitlib.core.refinement) and its command line."""

from __future__ import annotations

import json

import numpy as np
import pytest

from gaitlib.core.manifest import DEFAULT_CACHE_DIR
from gaitlib.core.refinement import (
    build_commands,
    flagged_cells,
    refinement_points,
    second_differences,
)
from tools.refine_grid import main as refine_main

SPEEDS = np.round(np.arange(-1.0, 1.01, 0.2), 6)
LATERALS = (-0.2, -0.1, 0.0, 0.1, 0.2)
HEIGHTS = (-0.05, 0.0, 0.05)


def _space(kinks: dict[tuple[float, float], float]) -> tuple[np.ndarray, list[float]]:
    """A grid whose cost is v^2 (N^2 m^2 s) plus |v - v_k| on the lines (vy, h) of ``kinks``."""
    points = np.array([(v, vy, h) for vy in LATERALS for h in HEIGHTS for v in SPEEDS])
    costs = [v * v + (abs(v - kinks[(vy, h)]) if (vy, h) in kinks else 0.0)
             for v, vy, h in points]  # fmt: skip
    return points, costs


def test_second_differences_are_curvatures_on_any_spacing() -> None:
    v = np.array([-0.2, 0.0, 0.1, 0.3, 0.4])
    assert np.allclose(second_differences(v, 3.0 * v**2 + v), 6.0)


def test_a_bend_inside_a_cell_flags_that_cell_and_its_mirror() -> None:
    points, costs = _space({(-0.2, 0.05): 0.5})
    cells, threshold = flagged_cells(points, costs)
    assert threshold == pytest.approx(1.5 * 2.0)
    assert [(c.lateral_speed_mps, c.step_height_m, c.speeds_mps) for c in cells] == [
        (-0.2, 0.05, (0.4, 0.6))
    ]
    assert refinement_points(points, costs) == [(0.5, -0.2, 0.05), (0.5, 0.2, 0.05)]


def test_a_bend_at_a_stored_speed_or_on_the_flat_line() -> None:
    # a kink at a stored speed: one high second difference, no cell
    points, costs = _space({(0.1, 0.0): 0.4})
    assert refinement_points(points, costs) == []
    # on a line of lateral speed 0 the midpoint is added once
    points, costs = _space({(0.0, -0.05): -0.3})
    assert refinement_points(points, costs) == [(-0.3, 0.0, -0.05)]


def test_stored_points_are_not_added_again() -> None:
    points, costs = _space({(-0.2, 0.0): 0.5})
    more = np.vstack([points, [(0.5, -0.2, 0.0), (0.5, 0.2, 0.0)]])
    # with the midpoints stored the kink is at a stored speed: nothing is flagged or new
    assert refinement_points(more, costs + [0.25, 0.25]) == []


def test_build_commands_list_the_cell_ends_and_group_heights() -> None:
    points, costs = _space({(-0.2, 0.05): 0.5, (-0.2, -0.05): 0.5, (0.0, 0.0): -0.3})
    assert build_commands(flagged_cells(points, costs)[0]) == [
        "--speeds -0.4,-0.3,-0.2 --lateral 0 --step-height 0",
        "--speeds 0.4,0.5,0.6 --lateral -0.2,0.2 --step-height -0.05,0.05",
    ]


def test_the_command_line_on_the_shipped_library(capsys) -> None:
    assert refine_main(["--library", str(DEFAULT_CACHE_DIR), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["factor"] == 1.5 and report["threshold"] > 0
    new = {(p["speed_mps"], p["lateral_speed_mps"], p["step_height_m"])
           for p in report["new_points"]}  # fmt: skip
    assert new == {(v, -vy + 0.0, h) for v, vy, h in new}  # both signs of every lateral speed
    assert all(c.startswith("python -m gaitlib.build --speeds ") for c in report["commands"])


def test_a_bad_factor_is_refused_in_one_line(capsys) -> None:
    with pytest.raises(SystemExit) as exit_info:
        refine_main(["--library", str(DEFAULT_CACHE_DIR), "--factor", "-1"])
    assert exit_info.value.code != 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--factor -1" in err[0]
