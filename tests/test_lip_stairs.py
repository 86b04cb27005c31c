"""Stairs: per-footstep ground heights and the CoM constraint plane of every phase."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import yaml

from planning.lip.feasibility import InfeasiblePlanError
from planning.lip.pattern import generate_plan
from planning.lip.scenario import load_scenario, resolve_scenario_path

PATH = resolve_scenario_path(spec="stairs")
RAW = yaml.safe_load(PATH.read_text())
SCENARIO = load_scenario(path=PATH)
PLAN = generate_plan(SCENARIO)
ZC = SCENARIO.pendulum.com_height_m


def test_stairs_table_climbs_three_risers_and_descends():
    heights = np.array([0.0, *RAW["steps"]["ground_height_m"]])
    risers = np.diff(heights)
    ups, downs = risers[risers > 0], risers[risers < 0]
    assert len(ups) == 3 and len(downs) == 3
    assert np.all((ups >= 0.1) & (ups <= 0.15)) and np.all((-downs >= 0.1) & (-downs <= 0.15))


def test_footstep_ground_heights_come_from_the_table():
    expected = [SCENARIO.initial.ground_height_m, *RAW["steps"]["ground_height_m"]]
    assert [PLAN.ground_height_m(n) for n in range(len(PLAN.footsteps))] == expected
    for footstep in PLAN.footsteps:
        assert footstep.position_m[2] == footstep.ground_height_m


def test_com_moves_on_a_plane_zc_above_the_stance_foot():
    for phase in PLAN.phases:
        stance = PLAN.footsteps[phase.index]
        times = np.linspace(phase.start_time_s, phase.end_time_s, 60)
        com = np.array([PLAN.sample(float(t)).com_position_m for t in times[:-1]])
        com = np.vstack([com, phase.com_state(phase.duration_s)[0]])
        # The samples lie on z = kx x + ky y + zc_world ...
        kx, ky = phase.plane.slope_x, phase.plane.slope_y
        on_plane = kx * com[:, 0] + ky * com[:, 1] + phase.plane.world_intercept_m()
        assert np.max(np.abs(com[:, 2] - on_plane)) < 1e-9
        # ... an affine function of (x, y) (independent least-squares fit) ...
        design = np.column_stack([com[:, 0], com[:, 1], np.ones(len(com))])
        fit = np.linalg.lstsq(design, com[:, 2], rcond=None)[0]
        assert np.max(np.abs(design @ fit - com[:, 2])) < 1e-9
        # ... whose height over the stance foot is zc, so Tc = sqrt(zc / g) holds.
        over_foot = float(phase.plane.height_at(stance.modified_xy_m)) - stance.ground_height_m
        assert over_foot == pytest.approx(ZC, abs=1e-12)


def test_com_height_at_every_boundary_is_zc_above_the_mean_ground():
    grounds = [PLAN.ground_height_m(n) for n in range(-1, len(PLAN.footsteps))]
    for n, time_s in enumerate(PLAN.boundary_times_s):
        z = PLAN.sample(time_s).com_position_m[2]
        assert z - 0.5 * (grounds[n] + grounds[n + 1]) == pytest.approx(ZC, abs=1e-9)
    for before, after in zip(PLAN.phases[:-1], PLAN.phases[1:], strict=True):
        end, _ = before.com_state(before.duration_s)
        start, _ = after.com_state(0.0)
        np.testing.assert_allclose(end, start, atol=1e-12)
    top = max(PLAN.sample(t).com_position_m[2] for t in PLAN.boundary_times_s)
    assert top == pytest.approx(ZC + max(RAW["steps"]["ground_height_m"]), abs=1e-9)


def test_com_vertical_velocity_is_the_derivative_of_height():
    h = 1e-6
    for phase in PLAN.phases:
        for elapsed in np.linspace(0.01, phase.duration_s - 0.01, 7):
            up, _ = phase.com_state(elapsed + h)
            down, _ = phase.com_state(elapsed - h)
            _, velocity = phase.com_state(elapsed)
            np.testing.assert_allclose((up - down) / (2 * h), velocity, atol=1e-6)


def test_riser_too_high_for_the_leg_is_rejected():
    rows = list(SCENARIO.steps)
    rows[2] = dataclasses.replace(rows[2], ground_height_m=0.45)
    with pytest.raises(InfeasiblePlanError, match=r"row n=3"):
        generate_plan(dataclasses.replace(SCENARIO, steps=tuple(rows)))
