"""Bezier curves in phase: derivative, exact recovery of polynomials, fit error."""

from __future__ import annotations

import numpy as np
import pytest

from gaitlib.core import bezier


def test_derivative_matches_central_differences():
    rng = np.random.default_rng(1)
    coefficients = rng.normal(size=(6, 3))
    tau = np.linspace(0.05, 0.95, 19)
    step = 1e-6
    _, rate = bezier.evaluate(coefficients, tau)
    plus, _ = bezier.evaluate(coefficients, tau + step)
    minus, _ = bezier.evaluate(coefficients, tau - step)
    np.testing.assert_allclose(rate, (plus - minus) / (2 * step), rtol=1e-6, atol=1e-7)


def test_fit_recovers_a_polynomial_of_the_same_degree_exactly():
    tau = np.linspace(0.0, 1.0, 30)
    y = np.column_stack([1 - 2 * tau + 3 * tau**2 - tau**5, 0.5 * tau**3])
    coefficients = bezier.fit(tau, y, degree=5)
    dense = np.linspace(0.0, 1.0, 101)
    value, rate = bezier.evaluate(coefficients, dense)
    np.testing.assert_allclose(value[:, 0], 1 - 2 * dense + 3 * dense**2 - dense**5, atol=1e-12)
    np.testing.assert_allclose(rate[:, 1], 1.5 * dense**2, atol=1e-11)
    assert bezier.fit_error(coefficients, tau, y).max() < 1e-12


def test_curve_starts_and_ends_at_its_end_coefficients():
    coefficients = np.arange(12.0).reshape(4, 3)
    start, start_rate = bezier.evaluate(coefficients, 0.0)
    end, _ = bezier.evaluate(coefficients, 1.0)
    np.testing.assert_allclose(start, coefficients[0])
    np.testing.assert_allclose(end, coefficients[-1])
    np.testing.assert_allclose(start_rate, 3 * (coefficients[1] - coefficients[0]))


def test_fit_error_is_the_largest_deviation_per_output():
    tau = np.linspace(0.0, 1.0, 11)
    y = np.column_stack([tau, tau**2])
    y_noisy = y.copy()
    y_noisy[4, 0] += 0.3
    coefficients = bezier.fit(tau, y, degree=2)
    np.testing.assert_allclose(bezier.fit_error(coefficients, tau, y_noisy), [0.3, 0.0],
                               atol=1e-12)  # fmt: skip


def test_one_output_without_an_axis():
    coefficients = bezier.fit(np.linspace(0, 1, 5), np.linspace(2, 4, 5), degree=1)
    assert coefficients.shape == (2,)
    value, rate = bezier.evaluate(coefficients, 0.5)
    assert value == pytest.approx(3.0) and rate == pytest.approx(2.0)


@pytest.mark.parametrize(
    "tau, degree, message",
    [
        (np.array([0.0, 0.5, 0.5]), 2, "at least 3 distinct phases"),
        (np.array([0.0, 1.0]), -1, "must be >= 0"),
    ],
)
def test_bad_fits_are_refused(tau, degree, message):
    with pytest.raises(ValueError, match=message):
        bezier.fit(tau, np.zeros((len(tau), 2)), degree=degree)
