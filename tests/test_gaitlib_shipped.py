"""The shipped library in ``library_cache/``: complete, checksummed, and every gait valid.

The validation here is recomputed from the stored arrays (dense grid and impact map), not read
from the gait's own report.
"""

import numpy as np
import pytest

from gaitlib.core.build_plan import parse_speeds
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import DEFAULT_CACHE_DIR, Manifest, verify
from optimize.config import GaitProblem
from optimize.dircon import StepModel
from optimize.validate import PERIODICITY_TOLERANCE, dense_violations, periodicity_residual

SHIPPED_SPEEDS = "-1:1:0.1"
DENSE_TOLERANCE = 1e-4
"""Worst dense-grid violation accepted in each constraint's units (m, rad, N, ...): the gait
optimization's own figure, tighter than the build's acceptance
(:data:`gaitlib.core.builder.ACCEPTED_DENSE_VIOLATION`). The shipped gaits reach 1.3e-5
(docs/benchmarks.md)."""


@pytest.fixture(scope="module")
def manifest():
    return Manifest.load(DEFAULT_CACHE_DIR)


def test_every_speed_is_solved_for_the_default_problem(manifest):
    entries = {round(e.speed_mps, 6): e for e in manifest.sorted_entries()}
    assert sorted(entries) == [round(s, 6) for s in parse_speeds(SHIPPED_SPEEDS)]
    for speed, entry in entries.items():
        assert entry.status == "solved", (speed, entry.solver_status)
        assert entry.problem_key == GaitProblem(speed_mps=speed).key(), speed


def test_checksums_match(manifest):
    for entry in manifest.sorted_entries():
        assert verify(entry, DEFAULT_CACHE_DIR) == [], entry.stem


@pytest.fixture(scope="module")
def model():
    return StepModel("right")


def test_every_gait_passes_the_dense_validation(manifest, model):
    library = GaitLibrary.load(DEFAULT_CACHE_DIR)
    for speed in library.speeds:
        gait = library.gait(float(speed))
        worst = dense_violations(gait, model)
        bad = {name: value for name, value in worst.items() if value > DENSE_TOLERANCE}
        assert not bad, (float(speed), bad)
        assert periodicity_residual(gait, model) < PERIODICITY_TOLERANCE, float(speed)
        assert np.isfinite(gait.cost["total"])
