"""GradientMatrix products against NumPy's element-by-element AutoDiffXd products."""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.autodiffutils import ExtractGradient, ExtractValue, InitializeAutoDiff

from cassie_model.autodiff import GradientMatrix, is_autodiff

RNG = np.random.default_rng(3)


def _autodiff(shape, derivatives=5):
    value = RNG.normal(size=shape)
    gradient = RNG.normal(size=(value.size, derivatives))
    return InitializeAutoDiff(value.ravel(), gradient).reshape(shape)


@pytest.mark.parametrize("matrix_is_ad", [False, True])
@pytest.mark.parametrize("vector_is_ad", [False, True])
def test_products_equal_elementwise_autodiff(matrix_is_ad, vector_is_ad):
    A = _autodiff((4, 3)) if matrix_is_ad else RNG.normal(size=(4, 3))
    x, y = (_autodiff((3,)), _autodiff((4,))) if vector_is_ad else (RNG.normal(size=3),
                                                                  RNG.normal(size=4))  # fmt: skip
    M = GradientMatrix(A)
    for fast, slow in ((M.dot(x), A @ x), (M.tdot(y), A.T @ y)):
        assert is_autodiff(fast) == (matrix_is_ad or vector_is_ad)
        if not is_autodiff(fast):
            np.testing.assert_allclose(fast, slow, rtol=1e-14)
            continue
        np.testing.assert_allclose(ExtractValue(fast).ravel(), ExtractValue(slow).ravel(),
                                   rtol=1e-13, atol=1e-14)  # fmt: skip
        np.testing.assert_allclose(ExtractGradient(fast), ExtractGradient(slow),
                                   rtol=1e-13, atol=1e-14)  # fmt: skip


def test_object_floats_and_autodiff_constants_are_constants():
    A = _autodiff((2, 2))
    constants = InitializeAutoDiff(np.array([1.0, 2.0]), np.zeros((2, 0))).ravel()
    for x in (np.array([1.0, 2.0], dtype=object), constants):
        y = GradientMatrix(A).dot(x)
        np.testing.assert_allclose(ExtractGradient(y), ExtractGradient(A @ np.array([1.0, 2.0])),
                                   rtol=1e-14)  # fmt: skip
