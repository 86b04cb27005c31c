"""Virtual-constraint fits of a gait: Bezier curves of h0, feedforward profiles, the file."""

from __future__ import annotations

import io

import numpy as np
import pytest
from gaitlib_synthetic import synthetic_gait

from cassie_model.outputs import OUTPUT_NAMES
from gaitlib.core import bezier
from gaitlib.core.virtual_constraints import FitConfig, GaitFit, fit_gait, sample_outputs
from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription
from optimize.config import GaitProblem


@pytest.fixture(scope="module")
def gait():
    return synthetic_gait(GaitProblem(collocation=HS, speed_mps=0.5, num_knots=10))


@pytest.fixture(scope="module")
def fit(gait):
    return fit_gait(gait)


def test_fit_records_the_gait_figures(gait, fit):
    assert fit.speed_mps == 0.5 and fit.stance == "right"
    assert fit.problem_key == gait.problem.key()
    assert fit.coefficients.shape == (6, len(OUTPUT_NAMES))
    assert fit.fit_error.shape == (len(OUTPUT_NAMES),)
    assert fit.step_length_m == pytest.approx(0.5 * gait.problem.step_time_s)
    assert fit.cost == gait.cost
    np.testing.assert_allclose(fit.phase, np.linspace(0.0, 1.0, 10))
    np.testing.assert_array_equal(fit.u_ff, gait.u)
    np.testing.assert_array_equal(fit.lam_ff, gait.lam)


def test_fitted_curves_follow_h0_between_the_samples(gait, fit):
    phase = np.linspace(0.013, 0.987, 37)  # not on the fit grid
    h = sample_outputs(gait, phase)
    value, _ = bezier.evaluate(fit.coefficients, phase)
    assert fit.fit_error.max() < 5e-3
    assert np.all(np.abs(value - h).max(axis=0) <= 1.5 * fit.fit_error + 1e-9)


def test_degree_is_configurable(gait):
    assert fit_gait(gait, FitConfig(degree=3, num_samples=21)).coefficients.shape == (4, 9)


@pytest.mark.parametrize("config", [FitConfig(degree=0), FitConfig(degree=5, num_samples=5)])
def test_bad_fit_configs_are_refused(gait, config):
    with pytest.raises(ValueError):
        fit_gait(gait, config)


def test_fit_file_round_trips_without_pickles(fit, tmp_path):
    path = fit.save(tmp_path / "fit.npz")
    with np.load(path, allow_pickle=False) as data:
        assert str(data["problem_key"]) == fit.problem_key
    loaded = GaitFit.load(path)
    assert loaded.to_bytes() == fit.to_bytes()
    assert loaded.cost == fit.cost and loaded.stance == "right"


def test_fit_file_of_another_format_is_refused(fit, tmp_path):
    with np.load(io.BytesIO(fit.to_bytes()), allow_pickle=False) as data:
        arrays = dict(data)
    arrays["format_version"] = np.array(99)
    np.savez(tmp_path / "old.npz", **arrays)
    with pytest.raises(ValueError, match="fit format 99"):
        GaitFit.load(tmp_path / "old.npz")
