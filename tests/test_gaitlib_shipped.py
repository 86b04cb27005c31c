"""The shipped library in ``library_cache/``: complete, checksummed, and every gait valid.

The library is the speed line (``--speeds -1:1:0.1``), the gait space of issue 15
(``--speeds -1:1:0.2 --lateral -0.3:0.3:0.1 --step-height -0.1:0.1:0.05``) and the midpoints
that :mod:`gaitlib.core.refinement` adds where the space bends along speed (``REFINED``).
The validation here is recomputed from the stored arrays (dense grid, impact map, the two
steps' average velocities), not read from the gait's own report. The default suite validates
the line and a fixed sample of the space; the ``slow`` test validates every gait.
"""

import itertools

import numpy as np
import pytest

from gaitlib.core.build_plan import (
    GridPoint,
    parse_lateral_speeds,
    parse_speeds,
    parse_step_heights,
)
from gaitlib.core.builder import mirror_point, pair_mismatches, problem_at
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import DEFAULT_CACHE_DIR, Manifest, verify
from gaitlib.core.refinement import refinement_points
from optimize.config import GaitProblem
from optimize.dircon import StepModel
from optimize.gait import Gait
from optimize.validate import (
    PERIODICITY_TOLERANCE,
    dense_violations,
    periodicity_residual,
    validate_pair,
)

LINE_SPEEDS = "-1:1:0.1"
GRID_SPEEDS, GRID_LATERAL, GRID_HEIGHTS = "-1:1:0.2", "-0.3:0.3:0.1", "-0.1:0.1:0.05"
REFINED = (("-0.5,0.5", "-0.3,0.3", "-0.1:0.1:0.05"), ("-0.5,0.5", "-0.2,0.2", "0"))
"""The refinement's points (``python -m tools.refine_grid``, session 16): speeds x lateral
speeds x step heights, as for ``python -m gaitlib.build``."""
DENSE_TOLERANCE = 1e-4
"""Worst dense-grid violation accepted in each constraint's units (m, rad, N, ...): the gait
optimization's own figure, tighter than the build's acceptance
(:data:`gaitlib.core.builder.ACCEPTED_DENSE_VIOLATION`); docs/benchmarks.md gives the shipped
gaits' worst."""
AVERAGE_VELOCITY_TOLERANCE_MPS = 1e-6
"""A two-step gait's average velocities against its grid point (m/s): equality constraints of
the solve, met to its tolerance."""
SAMPLE_EVERY = 29
"""The default suite validates the line and every SAMPLE_EVERY-th point of the space (in
manifest order, a prime step so that the sample crosses every axis), corners included."""
REFINED_SAMPLE_EVERY = 7
"""... and every REFINED_SAMPLE_EVERY-th of the refinement's 24 points from the second: 4
points, both speed signs, both lateral signs, |vy| 0.2 and 0.3 m/s, four step heights."""


def _rounded(point: GridPoint) -> GridPoint:
    return GridPoint(*(round(value, 6) for value in point))


def shipped_points() -> list[GridPoint]:
    """Every grid point the shipped library holds, in no particular order."""
    line = [GridPoint(v) for v in parse_speeds(LINE_SPEEDS)]
    axes = parse_speeds(GRID_SPEEDS), parse_speeds(GRID_LATERAL), parse_step_heights(GRID_HEIGHTS)
    space = [GridPoint(*p) for p in itertools.product(*axes)]
    return sorted({_rounded(p) for p in line + space + refined_points()})


def refined_points() -> list[GridPoint]:
    """The points of :data:`REFINED`."""
    points = []
    for speeds, laterals, heights in REFINED:
        axes = parse_speeds(speeds), parse_lateral_speeds(laterals), parse_step_heights(heights)
        points += [_rounded(GridPoint(*p)) for p in itertools.product(*axes)]
    return points


@pytest.fixture(scope="module")
def manifest():
    return Manifest.load(DEFAULT_CACHE_DIR)


@pytest.fixture(scope="module")
def entries(manifest):
    return {_rounded(GridPoint(**e.point)): e for e in manifest.sorted_entries()}


def test_every_point_is_solved_for_the_default_problem(entries):
    assert sorted(entries) == shipped_points()
    assert len(entries) == 21 + 11 * 7 * 5 - 11 + 2 * 2 * 5 + 2 * 2
    for point, entry in entries.items():
        assert entry.status == "solved", (point, entry.solver_status)
        assert entry.problem_key == problem_at(GaitProblem(), point).key(), point


def test_checksums_match(manifest):
    for entry in manifest.sorted_entries():
        assert verify(entry, DEFAULT_CACHE_DIR) == [], entry.stem


@pytest.fixture(scope="module")
def model():
    return StepModel("right")


def _check_gait(point: GridPoint, gaits: dict, model: StepModel) -> None:
    """Dense grid, periodicity through the impact map (into the pair's other step at the
    opposite lateral speed for a two-step gait) and the two steps' average velocities."""
    gait = gaits[point]
    worst = dense_violations(gait, model)
    bad = {name: value for name, value in worst.items() if value > DENSE_TOLERANCE}
    assert not bad, (point, bad)
    assert np.isfinite(gait.cost["total"])
    if point.lateral_speed_mps == 0.0:
        assert periodicity_residual(gait, model) < PERIODICITY_TOLERANCE, point
        return
    partner = gaits[_rounded(point._replace(lateral_speed_mps=-point.lateral_speed_mps))]
    pair = validate_pair(gait, partner, model)
    assert pair["periodicity_a_to_b"] < PERIODICITY_TOLERANCE, (point, pair)
    assert pair["periodicity_b_to_a"] < PERIODICITY_TOLERANCE, (point, pair)
    assert pair["average_sagittal_velocity_error_mps"] < AVERAGE_VELOCITY_TOLERANCE_MPS, point
    assert pair["average_lateral_velocity_error_mps"] < AVERAGE_VELOCITY_TOLERANCE_MPS, point


class _Gaits(dict):
    """Gaits by grid point, read from the shipped folder when first asked for."""

    def __init__(self, entries: dict) -> None:
        super().__init__()
        self.entries = entries

    def __missing__(self, point: GridPoint) -> Gait:
        gait = self[point] = Gait.load(DEFAULT_CACHE_DIR / self.entries[point].stem)
        return gait


def sampled_points() -> list[GridPoint]:
    """The line, every :data:`SAMPLE_EVERY`-th point of the space, its eight corners and
    a sample of the refinement's points (:data:`REFINED_SAMPLE_EVERY`; all in the
    ``slow`` test)."""
    points = shipped_points()
    line = [p for p in points if p.lateral_speed_mps == 0.0 and p.step_height_m == 0.0]
    corners = [_rounded(GridPoint(*c)) for c in itertools.product((-1.0, 1.0), (-0.3, 0.3),
                                                                  (-0.1, 0.1))]  # fmt: skip
    refined = refined_points()[1::REFINED_SAMPLE_EVERY]
    return sorted(set(line + points[::SAMPLE_EVERY] + corners + refined))


def test_the_line_and_a_sample_of_the_space_pass_the_validation(entries, model):
    gaits = _Gaits(entries)
    for point in sampled_points():
        _check_gait(point, gaits, model)


@pytest.mark.slow
def test_every_gait_passes_the_validation(entries, model):
    gaits = _Gaits(entries)
    for point in shipped_points():
        _check_gait(point, gaits, model)


def test_the_library_interpolates_the_whole_space():
    library = GaitLibrary.load(DEFAULT_CACHE_DIR)
    assert library.speeds.tolist() == [round(v, 6) for v in parse_speeds(LINE_SPEEDS)]
    assert library.lateral_speeds.tolist() == parse_speeds(GRID_LATERAL)
    assert library.step_heights.tolist() == parse_step_heights(GRID_HEIGHTS)
    at = library.at(0.5, 0.05, 0.2)
    assert not at.clamped
    assert library.at(0.5, 0.12, 0.0).clamped_axes == ("step_height_m",)


def test_the_sampled_lateral_pairs_join_into_one_two_step_gait(entries, model):
    """The right steps stored at +vy and -vy are the two steps of one gait (the build's pair
    pass; every pair in the ``slow`` test); a step of another speed in its place is found."""
    gaits = _Gaits(entries)
    sample = [p for p in sampled_points() if p.lateral_speed_mps != 0.0]
    lateral = {q: gaits[q] for p in sample for q in (p, _rounded(mirror_point(p)))}
    assert len(lateral) >= 10
    assert pair_mismatches(lateral, model) == []
    point = _rounded(GridPoint(0.4, 0.2, 0.05))
    lateral[point] = gaits[point]
    lateral[mirror_point(point)] = gaits[_rounded(GridPoint(0.6, -0.2, 0.05))]
    assert pair_mismatches(lateral, model) == [point]


def test_the_refined_points_are_the_rule_on_the_regular_grid(entries):
    """:data:`REFINED` is what :func:`gaitlib.core.refinement.refinement_points` adds to the
    line and the space (the library without the refined points)."""
    refined = set(refined_points())
    regular = [(p, e.cost["total"]) for p, e in entries.items() if p not in refined]
    points = np.array([tuple(p) for p, _ in regular])
    new = refinement_points(points, [c for _, c in regular])
    assert {_rounded(GridPoint(*p)) for p in new} == refined
