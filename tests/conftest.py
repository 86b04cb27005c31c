"""Shared fixtures: one plant of each variant per test session."""

from __future__ import annotations

import pytest

from cassie_model.builder import make_plant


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
