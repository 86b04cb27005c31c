"""Contact-mode constraints: values, rank, and derivatives by an independent integration."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from cassie_model.contact import NUM_CONSTRAINTS, ContactMode


@pytest.fixture(scope="module")
def mode_and_state(fixed_plant, standing_pose):
    rng = np.random.default_rng(0)
    q = standing_pose.q.copy()
    q[7:] += rng.uniform(-0.1, 0.1, size=len(q) - 7)
    v = rng.normal(size=fixed_plant.num_velocities())
    return ContactMode(fixed_plant, "right"), q, v


def test_standing_pose_satisfies_the_constraints_with_full_rank(fixed_plant, standing_pose):
    context = fixed_plant.CreateDefaultContext()
    fixed_plant.SetPositions(context, standing_pose.q)
    for side, y in (("left", 0.135), ("right", -0.135)):
        phi, J, _ = ContactMode(fixed_plant, side).evaluate(context)
        np.testing.assert_allclose(phi[[2, 4]], 0.0, atol=1e-6)  # toe points on the ground
        np.testing.assert_allclose(phi[[1, 3]], y, atol=1e-6)  # front y, rear y
        np.testing.assert_allclose(phi[5:], 0.0, atol=1e-9)  # rods closed
        singular = np.linalg.svd(J, compute_uv=False)
        assert len(singular) == NUM_CONSTRAINTS and singular.min() > 1e-2


def test_velocity_and_acceleration_terms_match_an_integrated_motion(fixed_plant, mode_and_state):
    mode, q, v = mode_and_state
    plant, context = fixed_plant, fixed_plant.CreateDefaultContext()
    acceleration = np.random.default_rng(1).normal(size=plant.num_velocities())

    def rates(_t, x):
        plant.SetPositionsAndVelocities(context, x)
        return np.concatenate([plant.MapVelocityToQDot(context, x[len(q) :]), acceleration])

    def phi_at(t):
        if t == 0:
            x = np.concatenate([q, v])
        else:
            sol = solve_ivp(rates, [0, t], np.concatenate([q, v]), method="DOP853",
                            rtol=1e-13, atol=1e-14)  # fmt: skip
            x = sol.y[:, -1]
        plant.SetPositionsAndVelocities(context, x)
        return mode.evaluate(context)[0]

    plant.SetPositionsAndVelocities(context, np.concatenate([q, v]))
    _, J, jdot_v = mode.evaluate(context)
    h = 1e-3
    first = (phi_at(h) - phi_at(-h)) / (2 * h)
    second = (phi_at(h) - 2 * phi_at(0) + phi_at(-h)) / h**2
    np.testing.assert_allclose(first, J @ v, atol=1e-5)
    np.testing.assert_allclose(second, J @ acceleration + jdot_v, atol=1e-4)
    plant.SetPositionsAndVelocities(context, np.concatenate([q, v]))
    np.testing.assert_allclose(second, mode.constraint_acceleration(context, acceleration),
                               atol=1e-4)  # fmt: skip
    np.testing.assert_allclose(mode.constraint_acceleration(context, acceleration),
                               J @ acceleration + jdot_v, atol=1e-10)  # fmt: skip
