"""Bezier polynomials in the step phase ``tau`` in [0, 1], for virtual-constraint outputs.

A curve of degree ``M`` with ``n`` outputs is a coefficient array ``alpha`` of shape
``(M + 1, n)``: ``y(tau) = sum_k alpha[k] * C(M, k) tau^k (1 - tau)^(M - k)``. The curve starts
at ``alpha[0]``, ends at ``alpha[M]``, and its derivative is the Bezier curve of degree
``M - 1`` with coefficients ``M (alpha[k + 1] - alpha[k])``. Coefficients carry the units of
the outputs (rad or m); derivatives are per unit phase.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

DEFAULT_DEGREE = 5


@cache
def _binomials(degree: int) -> np.ndarray:
    """``C(degree, k)`` for ``k = 0 .. degree`` (read-only)."""
    values = np.array([math.comb(degree, k) for k in range(degree + 1)], dtype=float)
    values.flags.writeable = False
    return values


def bernstein_basis(tau: np.ndarray, degree: int) -> np.ndarray:
    """Bernstein polynomials of ``degree`` at phases ``tau``, shape ``(len(tau), degree + 1)``.

    >>> bernstein_basis(np.array([0.0, 0.5, 1.0]), 2).tolist()
    [[1.0, 0.0, 0.0], [0.25, 0.5, 0.25], [0.0, 0.0, 1.0]]
    """
    tau = np.atleast_1d(np.asarray(tau, dtype=float))[:, None]
    k = np.arange(degree + 1)
    return _binomials(degree) * tau**k * (1.0 - tau) ** (degree - k)


def monomial_coefficients(coefficients: np.ndarray) -> np.ndarray:
    """The same curve in powers of ``tau``: ``y(tau) = sum_j c[j] tau^j``, ``c`` shaped like
    ``coefficients`` (``c[j] = sum_k alpha[k] C(M, k) C(M - k, j - k) (-1)^(j - k)``).

    >>> monomial_coefficients(np.array([[0.0], [1.0], [1.0]])).ravel().tolist()  # 2t - t^2
    [0.0, 2.0, -1.0]
    """
    alpha = np.asarray(coefficients, dtype=float)
    degree = alpha.shape[0] - 1
    change = np.zeros((degree + 1, degree + 1))
    for k in range(degree + 1):
        for j in range(k, degree + 1):
            change[j, k] = math.comb(degree, k) * math.comb(degree - k, j - k) * (-1) ** (j - k)
    return np.tensordot(change, alpha, axes=(1, 0))


def evaluate(coefficients: np.ndarray, tau) -> tuple[np.ndarray, np.ndarray]:
    """Value and d/dtau of a Bezier curve.

    Args:
        coefficients: ``(degree + 1, n_outputs)`` (or ``(degree + 1,)`` for one output).
        tau: one phase or an array of phases (dimensionless, normally in [0, 1]).

    Returns:
        ``(y, dy/dtau)``, each ``(n_outputs,)`` for a scalar ``tau`` or
        ``(len(tau), n_outputs)`` for an array (without the output axis for 1-D
        coefficients).

    A degree-1 curve is the straight line between its two coefficients:

    >>> y, dy = evaluate(np.array([[0.0], [2.0]]), 0.25)
    >>> float(y[0]), float(dy[0])
    (0.5, 2.0)
    """
    alpha = np.asarray(coefficients, dtype=float)
    degree = alpha.shape[0] - 1
    if degree < 0:
        raise ValueError("a Bezier curve needs at least one coefficient")
    scalar = np.ndim(tau) == 0
    value = bernstein_basis(tau, degree) @ alpha
    if degree == 0:
        rate = np.zeros_like(value)
    else:
        rate = bernstein_basis(tau, degree - 1) @ (degree * np.diff(alpha, axis=0))
    return (value[0], rate[0]) if scalar else (value, rate)


def fit(tau: np.ndarray, y: np.ndarray, degree: int = DEFAULT_DEGREE) -> np.ndarray:
    """Least-squares Bezier coefficients ``(degree + 1, n_outputs)`` of samples ``y(tau)``.

    Args:
        tau: sample phases, shape ``(m,)``; at least ``degree + 1`` distinct values.
        y: samples, shape ``(m, n_outputs)`` (or ``(m,)``, giving ``(degree + 1,)``).
        degree: polynomial degree (>= 0).

    Raises:
        ValueError: too few samples for the degree, or mismatched shapes.

    >>> fit(np.array([0.0, 0.5, 1.0]), np.array([1.0, 2.0, 3.0]), degree=1).round(12).tolist()
    [1.0, 3.0]
    """
    tau = np.asarray(tau, dtype=float)
    y = np.asarray(y, dtype=float)
    if degree < 0:
        raise ValueError(f"degree {degree} must be >= 0")
    if tau.ndim != 1 or y.shape[0] != tau.shape[0]:
        raise ValueError(f"{tau.shape[0]} phases for {y.shape[0]} samples")
    if np.unique(tau).size < degree + 1:
        raise ValueError(f"degree {degree} needs at least {degree + 1} distinct phases")
    coefficients, *_ = np.linalg.lstsq(bernstein_basis(tau, degree), y, rcond=None)
    return coefficients


def fit_error(coefficients: np.ndarray, tau: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Largest absolute deviation of the curve from the samples, per output (their units).

    >>> line = np.array([[0.0], [1.0]])
    >>> fit_error(line, np.array([0.0, 0.5, 1.0]), np.array([[0.0], [0.7], [1.0]])).round(12)
    array([0.2])
    """
    value, _ = evaluate(coefficients, np.asarray(tau, dtype=float))
    return np.abs(value - np.asarray(y, dtype=float)).max(axis=0)
