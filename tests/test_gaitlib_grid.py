"""The library over a grid of speeds and step heights: build order, warm starts walking the
grid, the manifest's named axes and multilinear interpolation (fast fake solver)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import yaml
from gaitlib_synthetic import fake_solve, synthetic_cost, synthetic_gait

from cassie_model.outputs import OUTPUT_MIRROR_SIGN
from control.walking_controller import WalkingConfig, WalkingController
from gaitlib.build import main as build_main
from gaitlib.core.build_plan import GridPoint, SpeedSpecError, parse_step_heights
from gaitlib.core.builder import PAIR_LABEL, build_library
from gaitlib.core.export import build_export
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import MANIFEST_NAME, Manifest
from gaitlib.core.plots import write_report
from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription
from optimize.config import GaitProblem

TEMPLATE = GaitProblem(collocation=HS, num_knots=6)
ACTUATORS = [f"{joint}_{side}" for side in ("left", "right")
             for joint in ("hip_roll", "hip_yaw", "hip_pitch", "knee", "toe")]  # fmt: skip
SPEEDS = [0.0, 0.1, 0.2]
HEIGHTS = [-0.05, 0.0, 0.05]


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    folder = tmp_path_factory.mktemp("grid")
    seen = []
    results = build_library(SPEEDS, step_heights=HEIGHTS, cache_dir=folder,
                            problem_template=TEMPLATE, executor="inline", solve=fake_solve,
                            progress=seen.append)  # fmt: skip
    return folder, results, seen


def test_grid_build_walks_out_from_the_flat_line(grid):
    _, results, seen = grid
    assert len(results) == 9 and all(r.status == "solved" for r in results)
    order = [(r.speed_mps, r.step_height_m) for r in seen]
    assert order[:3] == [(0.0, 0.0), (0.1, 0.0), (0.2, 0.0)]  # the flat line first
    guesses = {(r.speed_mps, r.step_height_m): r.initial_guess for r in results}
    assert guesses[(0.0, 0.0)] == "cold"
    assert guesses[(0.2, 0.0)] == "warm from +0.10 m/s"
    assert guesses[(0.2, 0.05)] == "warm from +0.20 m/s"  # its flat neighbour, same speed
    assert guesses[(0.1, -0.05)] == "warm from +0.10 m/s"
    costs = {(r.speed_mps, r.step_height_m): r.cost["total"] for r in results}
    assert costs[(0.1, 0.05)] == pytest.approx(synthetic_cost(0.1, 0.05)["total"])


def test_manifest_names_every_axis(grid):
    folder, _, _ = grid
    data = yaml.safe_load((folder / MANIFEST_NAME).read_text())
    assert data["format_version"] == 2
    entry = Manifest.load(folder).entries[GridPoint(0.1, step_height_m=-0.05).stem]
    assert entry.grid == {"speed_mps": 0.1, "lateral_speed_mps": 0.0, "step_height_m": -0.05}
    assert entry.stem == "gait_p0_10_h_m0_05"


def test_interpolation_is_multilinear_and_names_clamped_axes(grid):
    folder, _, _ = grid
    library = GaitLibrary.load(folder)
    np.testing.assert_allclose(library.step_heights, HEIGHTS)
    fits = {(f.speed_mps, f.point["step_height_m"]): f for f in library.fits}
    at = library.at(0.05, step_height_m=0.025)
    corners = [fits[(v, h)].coefficients for v in (0.0, 0.1) for h in (0.0, 0.05)]
    np.testing.assert_allclose(at.coefficients, np.mean(corners, axis=0), atol=1e-12)
    assert not at.clamped and at.clamped_axes == ()
    # at a stored point: that gait exactly
    np.testing.assert_allclose(library.at(0.2, 0.05).coefficients, fits[(0.2, 0.05)].coefficients,
                               atol=1e-12)  # fmt: skip
    high = library.at(0.1, step_height_m=0.2)
    assert high.clamped_axes == ("step_height_m",)
    np.testing.assert_allclose(high.coefficients, fits[(0.1, 0.05)].coefficients, atol=1e-12)
    both = library.at(-1.0, step_height_m=-0.2)
    assert both.clamped_axes == ("speed_mps", "step_height_m")
    # the feedforward blends the same way (first-order hold in phase, then the grid)
    u, _ = at.feedforward(0.5)
    corners_u = [np.array([np.interp(0.5, fits[(v, h)].phase, c) for c in fits[(v, h)].u_ff.T])
                 for v in (0.0, 0.1) for h in (0.0, 0.05)]  # fmt: skip
    np.testing.assert_allclose(u, np.mean(corners_u, axis=0), atol=1e-9)
    # the flat-ground slice is the line at step height 0
    np.testing.assert_allclose(library.at_speed(0.1).coefficients, fits[(0.1, 0.0)].coefficients)
    assert library.nearest(0.12, 0.04) is fits[(0.1, 0.05)]


def test_a_finer_flat_line_is_interpolated_on_its_own_speeds(tmp_path):
    build_library([0.0, 0.1, 0.2], step_heights=[0.0], cache_dir=tmp_path,
                  problem_template=TEMPLATE, executor="inline", solve=fake_solve)  # fmt: skip
    build_library([0.0, 0.2], step_heights=[0.1], cache_dir=tmp_path,
                  problem_template=TEMPLATE, executor="inline", solve=fake_solve)  # fmt: skip
    library = GaitLibrary.load(tmp_path)
    fits = {(f.speed_mps, f.point["step_height_m"]): f for f in library.fits}
    at = library.at(0.1, step_height_m=0.05)
    expected = (
        fits[(0.1, 0.0)].coefficients
        + (fits[(0.0, 0.1)].coefficients + fits[(0.2, 0.1)].coefficients) / 2
    ) / 2
    np.testing.assert_allclose(at.coefficients, expected, atol=1e-12)


def test_step_height_specs_are_checked():
    assert parse_step_heights("-0.1:0.1:0.05") == [-0.1, -0.05, 0.0, 0.05, 0.1]
    with pytest.raises(SpeedSpecError, match="step height 0.5 m is outside"):
        parse_step_heights("0,0.5")


def test_build_cli_refuses_a_bad_step_height_in_one_line(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_info:
        build_main(["--speeds", "0", "--step-height", "0:x:0.1", "--cache", str(tmp_path)])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert err == "error: step heights '0:x:0.1': 'x' is not a number"


def test_lateral_speeds_walk_out_from_straight_and_interpolate(tmp_path):
    seen = []
    results = build_library([0.0, 0.1], lateral_speeds=[-0.1, 0.0, 0.1], cache_dir=tmp_path,
                            problem_template=TEMPLATE, executor="inline", solve=fake_solve,
                            progress=seen.append)  # fmt: skip
    assert len(results) == 6 and all(r.status == "solved" for r in results)
    assert [(r.speed_mps, r.lateral_speed_mps) for r in seen[:2]] == [(0.0, 0.0), (0.1, 0.0)]
    guesses = {(r.speed_mps, r.lateral_speed_mps): r.initial_guess for r in results}
    assert guesses[(0.1, -0.1)] == "warm from +0.10 m/s"
    library = GaitLibrary.load(tmp_path)
    np.testing.assert_allclose(library.lateral_speeds, [-0.1, 0.0, 0.1])
    fits = {(f.speed_mps, f.point["lateral_speed_mps"]): f for f in library.fits}
    at = library.at(0.05, lateral_speed_mps=-0.05)
    corners = [fits[(v, y)].coefficients for v in (0.0, 0.1) for y in (-0.1, 0.0)]
    np.testing.assert_allclose(at.coefficients, np.mean(corners, axis=0), atol=1e-12)
    assert library.at(0.0, lateral_speed_mps=0.3).clamped_axes == ("lateral_speed_mps",)
    assert library.nearest(0.02, lateral_speed_mps=0.08) is fits[(0.0, 0.1)]
    assert Manifest.load(tmp_path).entries["gait_p0_10_vy_m0_10"].grid["lateral_speed_mps"] == -0.1


@pytest.mark.slow
def test_the_report_draws_the_grid(grid, tmp_path):
    folder, _, _ = grid
    files = write_report(GaitLibrary.load(folder), tmp_path)
    names = {p.name for p in files["figures"]}
    assert "cost_grid.png" in names and len(names) == 7
    page = files["index"].read_text()
    assert "step height (m)" in page and "+0.05" in page


def test_the_export_names_every_used_axis_and_takes_the_left_step_across(tmp_path):
    build_library([0.0, 0.1], lateral_speeds=[-0.1, 0.0, 0.1], cache_dir=tmp_path,
                  problem_template=TEMPLATE, executor="inline", solve=fake_solve)  # fmt: skip
    library = GaitLibrary.load(tmp_path)
    export = build_export(library, actuator_names=ACTUATORS)
    assert [a.name for a in export.axes] == ["vx_mps", "vy_mps"]
    points = [tuple(row) for row in export.point_axis_value]
    right, left = 0, 1
    p, q = points.index((0.1, 0.1)), points.index((0.1, -0.1))
    # the left step at +vy is the right step at -vy mirrored
    np.testing.assert_allclose(export.coefficients[p, left],
                               export.coefficients[q, right] * OUTPUT_MIRROR_SIGN)  # fmt: skip
    np.testing.assert_allclose(
        export.coefficients[p, right], library.at(0.1, 0.0, 0.1).coefficients
    )


def test_the_controller_takes_a_left_step_from_the_opposite_gait(tmp_path, compliant_plant):
    build_library([0.0, 0.1], lateral_speeds=[-0.1, 0.0, 0.1], cache_dir=tmp_path,
                  problem_template=TEMPLATE, executor="inline", solve=fake_solve)  # fmt: skip
    library = GaitLibrary.load(tmp_path)
    controller = WalkingController(compliant_plant, library, WalkingConfig())
    right = controller._slice(0.05, 0.0, 0.1, "right")
    left = controller._slice(0.05, 0.0, 0.1, "left")
    np.testing.assert_allclose(right.coefficients, library.at(0.05, 0.0, 0.1).coefficients)
    opposite = library.at(0.05, 0.0, -0.1).coefficients
    np.testing.assert_allclose(left.coefficients, opposite * OUTPUT_MIRROR_SIGN)
    # and the touchdown prediction the same way: a left step's is the right one's at -vy,
    # y mirrored
    prediction = controller._gait_touchdown
    left_y = prediction.at(0.05, 0.5, "left", 0.1)
    right_at_opposite = prediction.at(0.05, 0.5, "right", -0.1)
    np.testing.assert_allclose(left_y, right_at_opposite * np.array([1.0, -1.0]))
    assert not np.allclose(prediction.at(0.05, 0.5, "right", 0.1), right_at_opposite)


def fake_solve_costlier_to_the_right(problem: GaitProblem, *, warm_start=None):
    """:func:`fake_solve`, its cost 0.1 % higher at negative lateral speeds (to the right)."""
    gait = fake_solve(problem, warm_start=warm_start)
    if problem.lateral_speed_mps < 0.0:
        gait.cost = {name: 1.001 * value for name, value in gait.cost.items()}
    return gait


def fake_pair_solve(problem: GaitProblem, *, warm_start=None):
    """Both steps of a synthetic two-step gait, marked as the pair solve's."""
    mirror = dataclasses.replace(problem, lateral_speed_mps=-problem.lateral_speed_mps)
    steps = synthetic_gait(problem), synthetic_gait(mirror)
    for step in steps:
        step.solver_status = "pair (synthetic)"
    return steps


def test_a_pair_whose_steps_do_not_join_is_made_whole(tmp_path):
    """Synthetic steps never join through the impact map, so the pair pass re-solves the
    pair: the cheaper point keeps its step A, the costlier one takes step B."""
    results = build_library([0.0], lateral_speeds=[-0.1, 0.0, 0.1], cache_dir=tmp_path,
                            problem_template=TEMPLATE, executor="inline",
                            solve=fake_solve_costlier_to_the_right,
                            solve_pair=fake_pair_solve)  # fmt: skip
    guesses = {r.lateral_speed_mps: r.initial_guess for r in results}
    assert guesses[0.1].endswith("; pair re-solved")
    assert guesses[-0.1].startswith(f"{PAIR_LABEL} +0.00 m/s, vy +0.10 m/s (was ")
    assert guesses[0.0] == "cold"
    manifest = Manifest.load(tmp_path)
    for stem in ("gait_p0_00_vy_p0_10", "gait_p0_00_vy_m0_10"):
        assert manifest.entries[stem].solver_status == "pair (synthetic)"
    assert manifest.entries["gait_p0_00"].solver_status == "Solved (synthetic)"
    assert len(GaitLibrary.load(tmp_path).fits) == 3


def failing_pair_solve(problem: GaitProblem, *, warm_start=None):
    """A two-step solve that does not converge."""
    steps = fake_pair_solve(problem, warm_start=warm_start)
    steps[0].status, steps[0].solver_status = "failed", "Maximum_Iterations_Exceeded"
    return steps


def test_a_pair_that_cannot_be_made_whole_is_reported(tmp_path):
    """When the pair re-solve fails, both points keep their gaits, and their results, the
    build's table and its exit code say that the pair does not join."""
    kwargs = dict(lateral_speeds=[-0.1, 0.0, 0.1], cache_dir=tmp_path, problem_template=TEMPLATE,
                  executor="inline", solve=fake_solve_costlier_to_the_right)  # fmt: skip
    results = build_library([0.0], solve_pair=failing_pair_solve, **kwargs)
    issues = {r.lateral_speed_mps: r.pair_issue for r in results}
    assert issues[0.0] == ""
    for vy in (-0.1, 0.1):
        assert "do not join" in issues[vy] and "Maximum_Iterations_Exceeded" in issues[vy]
    assert all(r.status == "solved" and "pair" not in r.initial_guess for r in results)
    # a rerun tries the pair again; its synthetic steps are stored but never join through
    # the impact map, which the check after the re-solve reports
    results = build_library([0.0], solve_pair=fake_pair_solve, **kwargs)
    by_vy = {r.lateral_speed_mps: r for r in results}
    assert by_vy[0.1].initial_guess.endswith("; pair re-solved")
    assert by_vy[0.0].pair_issue == ""
    for vy in (-0.1, 0.1):
        assert by_vy[vy].pair_issue == "its steps do not join after the re-solve"
