"""Footsteps on a known terrain: the least move that keeps the sole on one tread, checked
against the stairs' own riser positions, and the controller's step-height lookup."""

import numpy as np
import pytest

from control.footstep import FootstepConfig, plan_footstep
from control.terrain import Terrain

STAIRS = Terrain(kind="stairs", stairs_rise_m=0.1, stairs_run_m=0.3, stairs_count=3)
CONFIG = FootstepConfig()
REACH_M = CONFIG.half_length_m + CONFIG.margin_m


def _sole_clear_of_risers(centre_x: float, edges: np.ndarray) -> bool:
    return bool(np.all(np.abs(edges - centre_x) >= REACH_M - 1e-9))


@pytest.mark.parametrize("predicted_x", np.linspace(0.6, 3.2, 53))
def test_the_planned_sole_clears_every_riser_with_the_least_move(predicted_x):
    edges, levels = STAIRS.stairs_profile_m()
    stance = np.array([predicted_x - 0.12, 0.1])
    plan = plan_footstep(STAIRS.height_m, stance, np.array([predicted_x, -0.1]),
                         np.array([1.0, 0.0]), CONFIG)  # fmt: skip
    centre = float(plan.xy_W[0])
    assert plan.level and _sole_clear_of_risers(centre, edges)
    assert abs(plan.shift_m) <= CONFIG.max_shift_m + 1e-12
    assert plan.xy_W[1] == pytest.approx(-0.1)
    # no smaller move (on the search grid) would have cleared the risers
    for smaller in np.arange(0.0, abs(plan.shift_m) - 1e-9, CONFIG.resolution_m):
        for sign in (1.0, -1.0):
            assert not _sole_clear_of_risers(predicted_x + sign * smaller, edges)
    # the step height is the tread's (from the profile) less the stance foot's
    tread = levels[np.searchsorted(edges, centre)]
    assert plan.step_height_m == pytest.approx(tread - STAIRS.height_m(*stance), abs=1e-12)
    # the range keeps the sole on that tread
    back, ahead = plan.range_m
    for offset in (back, ahead):
        assert _sole_clear_of_risers(centre + offset, edges)
        assert STAIRS.height_m(centre + offset, 0.0) == pytest.approx(tread)


def test_no_level_footstep_within_reach_is_reported():
    comb = Terrain(kind="stairs", stairs_rise_m=0.1, stairs_run_m=0.1, stairs_count=10,
                   stairs_landing_m=0.1)  # fmt: skip
    plan = plan_footstep(comb.height_m, np.array([0.5, 0.0]), np.array([1.5, 0.0]),
                         np.array([1.0, 0.0]), CONFIG)  # fmt: skip
    assert not plan.level and plan.shift_m == 0.0


def test_a_footstep_on_flat_ground_is_not_moved():
    plan = plan_footstep(Terrain().height_m, np.zeros(2), np.array([0.3, 0.1]),
                         np.array([0.0, 2.0]), CONFIG)  # fmt: skip
    assert plan.level and plan.shift_m == 0.0 and plan.step_height_m == 0.0
