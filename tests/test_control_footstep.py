"""Footsteps on a known terrain: the least move that keeps the sole on one tread, checked
against the stairs' own riser positions, and the controller's step-height lookup."""

from types import SimpleNamespace

import numpy as np
import pytest

from control.footstep import (
    PLAN_BEYOND_REACH_WEIGHT_PER_M2,
    PLAN_SLOW_WEIGHT,
    FootstepConfig,
    plan_footstep,
    plan_footsteps,
    terrain_is_level,
)
from control.terrain import Terrain
from control.walking_controller import WalkingConfig, WalkingController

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


# --- footsteps planned together (plan_footsteps) -------------------------------------------

TC_S = 0.294  # the 3D-LIP's time constant at 0.85 m
STEP_S = 0.4


def _lip(x_m: float, v_mps: float, t_s: float) -> tuple[float, float]:
    c, s = np.cosh(t_s / TC_S), np.sinh(t_s / TC_S)
    return x_m * c + v_mps * TC_S * s, x_m / TC_S * s + v_mps * c


def _cost(stance_x: float, com_m: float, com_mps: float, xs, config: FootstepConfig,
          speed_mps: float = 0.3) -> float:  # fmt: skip
    """The plan's cost of footsteps ``xs`` (module docstring of control.footstep), by hand."""
    pivot = config.plan_pivot_m
    x, v = _lip(com_m - pivot, com_mps, STEP_S)
    com_abs, last, cost = stance_x + x + pivot, stance_x, 0.0
    for foot in xs:
        x0 = com_abs - foot - pivot
        # the regulation's footstep (feedback 0: half a nominal step ahead of the pendulum)
        away = foot - (com_abs + 0.5 * speed_mps * STEP_S - pivot)
        # the speed over the pivot, from the orbital energy
        over = np.sqrt(max(v**2 - (x0 / TC_S) ** 2, 0.0)) if x0 < 0.0 else v
        cost += PLAN_SLOW_WEIGHT * max(config.plan_min_passing_speed_mps - over, 0.0) ** 2
        x1, v = _lip(x0, v, STEP_S)
        cost += config.plan_speed_weight * ((x1 - x0) / STEP_S - speed_mps) ** 2
        cost += config.plan_step_weight_per_m2 * (foot - last - speed_mps * STEP_S) ** 2
        cost += config.plan_placement_weight_per_m2 * away**2
        cost += PLAN_BEYOND_REACH_WEIGHT_PER_M2 * max(abs(away) - config.plan_reach_m, 0.0) ** 2
        com_abs, last = x1 + foot + pivot, foot
    return cost + config.plan_speed_weight * (v - speed_mps) ** 2


def _plan(stance_x: float, steps: int, terrain=STAIRS):
    config = FootstepConfig(plan_steps=steps)
    plan = plan_footsteps(terrain.height_m, np.array([stance_x, 0.1]), np.array([1.0, 0.0]),
                          np.array([0.0, -0.2]), -0.079, 0.35, STEP_S, 0.3, STEP_S, TC_S,
                          config)  # fmt: skip
    return plan, config


def test_one_planned_footstep_before_the_first_riser_by_hand():
    """Stance foot at 0.75 m, 0.25 m before the first riser (x = 1 m): the sole with its
    margins reaches 0.117 m, so the level footsteps are x <= 0.883 m (the floor) and
    1.117 to 1.183 m (the first tread). The nominal step (0.12 m) ends at 0.87 m; the plan
    takes the floor's last grid position, 0.88 m, the cheapest of all by the hand cost."""
    plan, config = _plan(0.75, 1)
    assert plan.xy_W[0] == pytest.approx([0.88, -0.1])
    assert plan.step_height_m[0] == 0.0
    grid = np.round(np.arange(0.70, 1.16, 0.01), 2)
    level = [x for x in grid if x <= 0.883 or 1.117 <= x <= 1.183]
    costs = {x: _cost(0.75, -0.079, 0.35, [x], config) for x in level}
    assert min(costs, key=costs.get) == pytest.approx(0.88)
    pivot = config.plan_pivot_m
    x, v = _lip(-0.079 - pivot, 0.35, STEP_S)
    x0 = 0.75 + x + pivot - 0.88 - pivot
    assert plan.speed_mps[0] == pytest.approx((_lip(x0, v, STEP_S)[0] - x0) / STEP_S)
    # 0.88 m is the floor's last position; back as far as the grid goes (0.70 m)
    assert plan.range_m == pytest.approx((-0.18, 0.0), abs=1e-9)


@pytest.mark.parametrize("stance_x", [0.5, 0.75, 1.15, 1.45, 2.0])
def test_planned_footsteps_are_level_in_reach_and_the_cheapest(stance_x):
    """Every footstep of a two-step plan rests on one tread with its margins, each step is
    within the bounds, and no pair of level footsteps on the grid costs less (exhaustive)."""
    edges, _ = STAIRS.stairs_profile_m()
    plan, config = _plan(stance_x, 2)
    xs = plan.xy_W[:, 0]
    assert all(_sole_clear_of_risers(x, edges) for x in xs)
    steps = np.diff(np.concatenate([[stance_x], xs]))
    assert np.all(steps >= config.plan_min_step_m - 1e-9)
    assert np.all(steps <= config.plan_max_step_m + 1e-9)
    assert plan.xy_W[:, 1] == pytest.approx([-0.1, 0.1])  # the swing foot's line, then the other
    for k, x in enumerate(xs):
        assert plan.step_height_m[k] == pytest.approx(STAIRS.height_m(x, 0.0)
                                                      - STAIRS.height_m(stance_x, 0.0))  # fmt: skip
    r = config.plan_resolution_m
    grid = stance_x + r * np.arange(round(config.plan_min_step_m / r),
                                    round(config.plan_max_step_m / r) + 1)  # fmt: skip
    best = _cost(stance_x, -0.079, 0.35, xs, config)
    for a in grid:
        if not _sole_clear_of_risers(a, edges):
            continue
        for b in a + grid - stance_x:
            if _sole_clear_of_risers(b, edges):
                assert _cost(stance_x, -0.079, 0.35, [a, b], config) >= best - 1e-9


def test_flat_ground_is_left_to_the_one_step_move():
    """On flat ground the plan is not used (the controller keeps its one-step move)."""
    config = FootstepConfig(plan_steps=5)
    flat = Terrain().height_m
    assert terrain_is_level(flat, np.array([0.3, 0.1]), np.array([1.0, 0.0]),
                            np.array([0.0, -0.2]), config)  # fmt: skip
    # stairs within the plan's reach (5 steps of up to 0.4 m) are not level
    assert not terrain_is_level(STAIRS.height_m, np.array([0.0, 0.1]), np.array([1.0, 0.0]),
                                np.array([0.0, -0.2]), config)  # fmt: skip
    assert terrain_is_level(STAIRS.height_m, np.array([-2.0, 0.1]), np.array([1.0, 0.0]),
                            np.array([0.0, -0.2]), config)  # fmt: skip


def test_no_plan_without_steps_or_without_level_footsteps():
    comb = Terrain(kind="stairs", stairs_rise_m=0.1, stairs_run_m=0.1, stairs_count=10,
                   stairs_landing_m=0.1)  # fmt: skip
    assert _plan(0.5, 0)[0] is None
    assert _plan(1.2, 2, comb)[0] is None
    with pytest.raises(ValueError, match="plan_steps"):
        FootstepConfig(plan_steps=-1)
    with pytest.raises(ValueError, match="gait_step_height"):
        FootstepConfig(gait_step_height="tread")


def test_a_footstep_out_of_reach_moves_to_the_tread_the_leg_reaches():
    """WalkingController._retarget on the stairs: stance foot at 0.8 m, footstep planned at
    the floor's last level position (0.88 m), the swing leg reaching 0.25 to 0.43 m ahead
    (1.05 to 1.23 m): the footstep moves to the first tread (level from 1.117 to 1.183 m),
    at its position nearest the middle of the reach, 1.14 m."""
    contact = np.array([[0.8 - 0.087, 0.8 + 0.087], [0.1, 0.1], [0.0, 0.0]])
    snapshot = SimpleNamespace(legs={"right": SimpleNamespace(contact_W=contact)})
    memory = SimpleNamespace(footstep_x_m=0.88, footstep_y_m=-0.1, footstep_back_m=-0.18,
                             footstep_ahead_m=0.0)  # fmt: skip
    owner = SimpleNamespace(_terrain=STAIRS, config=WalkingConfig())
    assert WalkingController._retarget(owner, memory, snapshot, 0.0, "right", 0.25, 0.43)
    assert memory.footstep_x_m == pytest.approx(1.14, abs=1e-9)
    assert memory.footstep_y_m == pytest.approx(-0.1)
    back, ahead = memory.footstep_back_m, memory.footstep_ahead_m
    assert 1.14 + back == pytest.approx(1.12, abs=0.006)  # the tread's usable part
    assert 1.14 + ahead == pytest.approx(1.18, abs=0.006)
    # in reach already: nothing changes
    assert not WalkingController._retarget(owner, memory, snapshot, 0.0, "right", 0.25, 0.43)
