"""Matrix-vector products of AutoDiffXd arrays through their value and gradient arrays.

NumPy multiplies object arrays element by element in Python, one AutoDiffXd per product and
sum, which is slow for the contact Jacobians. Split into float value and gradient arrays, the
same product is two NumPy contractions, exact to round-off. Inputs may be float arrays, object
arrays of floats, or AutoDiffXd arrays that share one derivative count.
"""

from __future__ import annotations

import numpy as np
from pydrake.autodiffutils import AutoDiffXd, ExtractGradient, ExtractValue, InitializeAutoDiff


def is_autodiff(x: np.ndarray) -> bool:
    """Whether ``x`` holds AutoDiffXd entries (judged by its first entry)."""
    return x.dtype == object and x.size > 0 and isinstance(x.flat[0], AutoDiffXd)


def _value_and_gradient(x: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """``x``'s values (its shape) and gradient (its shape plus the derivatives), or None
    for constants."""
    if not is_autodiff(x):
        return np.asarray(x, dtype=float), None
    flat = x.ravel()
    value, gradient = ExtractValue(flat).reshape(x.shape), ExtractGradient(flat)
    if gradient.shape[1] == 0:  # AutoDiffXd constants
        return value, None
    return value, gradient.reshape(*x.shape, -1)


class GradientMatrix:
    """A float or AutoDiffXd matrix held as value and gradient, for fast products.

    Args:
        matrix: an ``m x n`` array of floats or AutoDiffXd.

    >>> A = GradientMatrix(np.array([[1.0, 2.0], [3.0, 4.0]]))
    >>> A.dot(np.array([1.0, 1.0])), A.tdot(np.array([1.0, 0.0]))
    (array([3., 7.]), array([1., 2.]))
    """

    def __init__(self, matrix: np.ndarray) -> None:
        self.value, self.gradient = _value_and_gradient(np.asarray(matrix))

    def _product(self, value: np.ndarray, gradient: np.ndarray | None, x: np.ndarray,
                 subscripts: str) -> np.ndarray:  # fmt: skip
        x_value, x_gradient = _value_and_gradient(np.asarray(x))
        y = value @ x_value
        if gradient is None and x_gradient is None:
            return y
        parts = []
        if gradient is not None:
            parts.append(np.einsum(subscripts, gradient, x_value))
        if x_gradient is not None:
            parts.append(value @ x_gradient)
        return InitializeAutoDiff(y, sum(parts)).ravel()

    def dot(self, x: np.ndarray) -> np.ndarray:
        """``A x`` (float when both are float, else AutoDiffXd)."""
        return self._product(self.value, self.gradient, x, "mnk,n->mk")

    def tdot(self, x: np.ndarray) -> np.ndarray:
        """``A^T x`` (float when both are float, else AutoDiffXd)."""
        return self._product(self.value.T, self.gradient, x, "mnk,m->nk")
