"""Shared fixtures: one plant of each variant per test session, the walking test gait."""

from __future__ import annotations

from pathlib import Path

import pytest

from cassie_model.builder import make_plant

WALKING_GAIT_STEM = Path(__file__).parent / "data" / "walking" / "gait_p0_50"
"""An 8-knot 0.5 m/s gait, solved once and stored with the tests."""


@pytest.fixture(scope="session")
def fixed_plant():
    return make_plant(variant="fixed")


@pytest.fixture(scope="session")
def compliant_plant():
    return make_plant(variant="compliant")


@pytest.fixture(scope="session")
def standing_pose(fixed_plant):
    from cassie_model.standing import solve_standing_pose

    return solve_standing_pose(knee_rad=-1.2, plant=fixed_plant)


@pytest.fixture(scope="session")
def walking_gait():
    from optimize.gait import Gait

    return Gait.load(WALKING_GAIT_STEM)
