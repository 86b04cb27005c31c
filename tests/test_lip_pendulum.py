"""LIP closed forms against numerical integration; walk primitive; orbital energy."""

from __future__ import annotations

import doctest

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from planning.lip import feasibility, pendulum, stairs, swing
from planning.lip.pattern import generate_plan
from planning.lip.pendulum import (
    StepHyperbolics,
    lip_state,
    orbital_energy,
    time_constant_s,
    walk_primitive_velocity,
)
from planning.lip.scenario import SHIPPED_SCENARIOS, load_scenario, resolve_scenario_path

CASES = [  # (zc m, Tsup s, xbar m, ybar m)
    (0.85, 0.4, 0.15, 0.1),
    (0.85, 0.4, 0.0, -0.1),
    (0.8, 0.8, 0.15, -0.1),
    (0.95, 0.3, -0.12, 0.13),
]


def _integrate(x0: float, v0: float, tc_s: float, duration_s: float) -> np.ndarray:
    result = solve_ivp(
        lambda _t, s: [s[1], s[0] / tc_s**2],
        (0.0, duration_s),
        [x0, v0],
        method="DOP853",
        rtol=1e-12,
        atol=1e-14,
    )
    assert result.success
    return result.y[:, -1]


@pytest.mark.parametrize(("zc", "tsup", "xbar", "ybar"), CASES)
def test_walk_primitive_matches_numerical_integration(zc, tsup, xbar, ybar):
    tc = time_constant_s(zc, 9.81)
    constants = StepHyperbolics.from_support_time(tc_s=tc, support_time_s=tsup)
    vx, vy = walk_primitive_velocity([xbar, ybar], constants)
    # Paper: vx = x (C + 1) / (Tc S), vy = y (C - 1) / (Tc S).
    c, s = np.cosh(tsup / tc), np.sinh(tsup / tc)
    assert vx == pytest.approx(xbar * (c + 1) / (tc * s), abs=1e-12)
    assert vy == pytest.approx(ybar * (c - 1) / (tc * s), abs=1e-12)
    # x: (-xbar, vx) -> (xbar, vx); y: (ybar, -vy) -> (ybar, vy).
    np.testing.assert_allclose(_integrate(-xbar, vx, tc, tsup), [xbar, vx], rtol=0, atol=1e-9)
    np.testing.assert_allclose(_integrate(ybar, -vy, tc, tsup), [ybar, vy], rtol=0, atol=1e-9)


@pytest.mark.parametrize(("zc", "tsup", "xbar", "ybar"), CASES)
def test_walk_primitive_is_symmetric_in_time(zc, tsup, xbar, ybar):
    tc = time_constant_s(zc, 9.81)
    constants = StepHyperbolics.from_support_time(tc_s=tc, support_time_s=tsup)
    vx, vy = walk_primitive_velocity([xbar, ybar], constants)
    t = np.linspace(0.0, tsup, 41)
    x, xv = lip_state(-xbar, vx, t, tc)
    y, yv = lip_state(ybar, -vy, t, tc)
    np.testing.assert_allclose(x[::-1], -x, atol=1e-12)  # odd about mid-step
    np.testing.assert_allclose(xv[::-1], xv, atol=1e-12)
    np.testing.assert_allclose(y[::-1], y, atol=1e-12)  # even about mid-step
    np.testing.assert_allclose(yv[::-1], -yv, atol=1e-12)


def test_closed_form_matches_integration_for_arbitrary_states():
    rng = np.random.default_rng(7)
    for _ in range(10):
        x0, v0 = rng.uniform(-0.3, 0.3), rng.uniform(-1.0, 1.0)
        tc, duration = rng.uniform(0.25, 0.35), rng.uniform(0.1, 0.8)
        closed = np.array(lip_state(x0, v0, duration, tc))
        np.testing.assert_allclose(closed, _integrate(x0, v0, tc, duration), atol=1e-9)


@pytest.mark.parametrize("name", SHIPPED_SCENARIOS)
def test_orbital_energy_is_conserved_within_each_step(name):
    plan = generate_plan(load_scenario(path=resolve_scenario_path(spec=name)))
    for phase in plan.phases:
        pivot = np.asarray(phase.plane.pivot_xy_m)
        states = [phase.com_state(t) for t in np.linspace(0.0, phase.duration_s, 51)]
        energy = np.array([orbital_energy(p[:2] - pivot, v[:2], phase.tc_s) for p, v in states])
        # E = xdot^2 / 2 - g / (2 zc) x^2 per axis, with g / zc = 1 / Tc^2.
        g_over_zc = plan.scenario.pendulum.gravity_mps2 / plan.scenario.pendulum.com_height_m
        assert 1.0 / phase.tc_s**2 == pytest.approx(g_over_zc, rel=1e-12)
        assert np.max(np.abs(energy - energy[0])) < 1e-9


@pytest.mark.parametrize("module", [pendulum, feasibility, stairs, swing])
def test_doctests(module):
    result = doctest.testmod(module)
    assert result.attempted > 0
    assert result.failed == 0
