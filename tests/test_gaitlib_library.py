"""Interpolation over speed of hand-built fits, and loading a cache with checksums."""

from __future__ import annotations

import numpy as np
import pytest
from gaitlib_synthetic import synthetic_gait

from gaitlib.core import bezier
from gaitlib.core.library import CacheIntegrityError, GaitLibrary
from gaitlib.core.manifest import DEFAULT_CACHE_DIR, MANIFEST_NAME, Manifest
from gaitlib.core.virtual_constraints import GaitFit, fit_gait, sample_outputs
from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription
from optimize.config import GaitProblem
from optimize.gait import gait_file_stem


def hand_fit(speed_mps: float, seed: int) -> GaitFit:
    rng = np.random.default_rng(seed)
    phase = np.linspace(0.0, 1.0, 5)
    return GaitFit(
        speed_mps=speed_mps, problem_key=f"key{seed}", stance="right", step_time_s=0.4,
        step_length_m=0.4 * speed_mps, cost={"total": 1.0, "torque": 1.0, "posture": 0.0},
        coefficients=rng.normal(size=(6, 9)), fit_error=np.zeros(9), num_samples=101, phase=phase,
        u_ff=rng.normal(size=(5, 10)), lam_ff=rng.normal(size=(5, 7)),
    )  # fmt: skip


@pytest.fixture()
def library():
    return GaitLibrary([hand_fit(1.0, 2), hand_fit(0.0, 1), hand_fit(0.5, 3)])


def test_speeds_are_sorted(library):
    np.testing.assert_array_equal(library.speeds, [0.0, 0.5, 1.0])


def test_halfway_between_two_speeds_is_the_mean_of_their_curves(library):
    low, high = library.fits[0], library.fits[1]
    for tau in (0.0, 0.3, 1.0):
        h, dh, clamped = library.outputs(0.25, tau)
        h_low, dh_low = bezier.evaluate(low.coefficients, tau)
        h_high, dh_high = bezier.evaluate(high.coefficients, tau)
        np.testing.assert_allclose(h, (h_low + h_high) / 2, atol=1e-12)
        np.testing.assert_allclose(dh, (dh_low + dh_high) / 2, atol=1e-12)
        assert not clamped


def test_a_stored_speed_gives_its_own_curve(library):
    h, _, clamped = library.outputs(0.5, 0.7)
    np.testing.assert_allclose(h, bezier.evaluate(library.fits[1].coefficients, 0.7)[0])
    assert not clamped


@pytest.mark.parametrize("speed, index", [(-0.4, 0), (1.7, 2)])
def test_speeds_outside_are_clamped_and_flagged(library, speed, index):
    h, _, clamped = library.outputs(speed, 0.4)
    np.testing.assert_allclose(h, bezier.evaluate(library.fits[index].coefficients, 0.4)[0])
    assert clamped
    assert not library.outputs(library.speeds[index], 0.4)[2]


def test_phase_derivative_matches_finite_differences(library):
    step = 1e-6
    _, dh, _ = library.outputs(0.8, 0.45)
    plus, _, _ = library.outputs(0.8, 0.45 + step)
    minus, _, _ = library.outputs(0.8, 0.45 - step)
    np.testing.assert_allclose(dh, (plus - minus) / (2 * step), rtol=1e-6, atol=1e-6)


def test_feedforward_is_linear_in_phase_and_speed(library):
    low, high = library.fits[0], library.fits[1]
    u, lam = library.feedforward(0.25, 0.125)  # halfway between knots 0 and 1, speeds 0 and 0.5
    u_low, u_high = (low.u_ff[0] + low.u_ff[1]) / 2, (high.u_ff[0] + high.u_ff[1]) / 2
    np.testing.assert_allclose(u, (u_low + u_high) / 2, atol=1e-12)
    np.testing.assert_allclose(lam, (low.lam_ff[0] + low.lam_ff[1] + high.lam_ff[0]
                                     + high.lam_ff[1]) / 4, atol=1e-12)  # fmt: skip
    u, lam = library.feedforward(5.0, 1.0)
    np.testing.assert_allclose(u, library.fits[2].u_ff[-1])
    assert u.shape == (10,) and lam.shape == (7,)


def test_mixed_libraries_are_refused():
    left = hand_fit(0.5, 4)
    left.stance = "left"
    with pytest.raises(ValueError, match="stance"):
        GaitLibrary([hand_fit(0.0, 1), left])
    with pytest.raises(ValueError, match="repeated grid points"):
        GaitLibrary([hand_fit(0.0, 1), hand_fit(0.0, 2)])


def test_an_empty_library_has_no_outputs():
    with pytest.raises(LookupError, match="no solved gaits"):
        GaitLibrary([]).outputs(0.0, 0.5)


@pytest.fixture()
def cache(tmp_path):
    manifest = Manifest(tmp_path)
    for speed in (0.0, 0.2):
        gait = synthetic_gait(GaitProblem(collocation=HS, speed_mps=speed, num_knots=6))
        manifest.store(gait, fit_gait(gait), stem=gait_file_stem(speed), initial_guess="cold")
    failed = synthetic_gait(
        GaitProblem(collocation=HS, speed_mps=0.4, num_knots=6), status="failed"
    )
    manifest.store(failed, None, stem=gait_file_stem(0.4), initial_guess="cold")
    return tmp_path


def test_load_reads_the_solved_gaits(cache):
    library = GaitLibrary.load(cache)
    np.testing.assert_array_equal(library.speeds, [0.0, 0.2])
    assert [e.status for e in library.entries] == ["solved", "solved", "failed"]
    gait = library.gait(0.13)
    assert gait.speed_mps == 0.2
    assert GaitLibrary.load(path=cache).speeds.size == 2


def test_load_refuses_an_altered_file_by_name(cache):
    path = cache / "gait_p0_20_fit.npz"
    path.write_bytes(path.read_bytes()[:-10])
    with pytest.raises(CacheIntegrityError, match="gait_p0_20_fit.npz is altered"):
        GaitLibrary.load(cache)


def test_gait_is_reverified_when_read(cache):
    library = GaitLibrary.load(cache)
    (cache / "gait_p0_00.yaml").unlink()
    with pytest.raises(CacheIntegrityError, match="gait_p0_00.yaml is missing"):
        library.gait(0.0)


def test_a_folder_without_manifest_is_not_a_library(tmp_path):
    with pytest.raises(FileNotFoundError, match="not a gait library"):
        GaitLibrary.load(tmp_path)


@pytest.mark.skipif(not (DEFAULT_CACHE_DIR / MANIFEST_NAME).exists(),
                    reason="library_cache/ holds no built library yet")  # fmt: skip
def test_shipped_library_reproduces_its_gaits_outputs():
    library = GaitLibrary.load(DEFAULT_CACHE_DIR)
    if library.speeds.size == 0:
        pytest.skip("library_cache/ holds no solved gait")
    speed = float(library.speeds[0])
    gait = library.gait(speed)
    phase = np.linspace(0.0, 1.0, 21)
    h = sample_outputs(gait, phase)
    fit = library.nearest(speed)
    desired = np.array([library.outputs(speed, tau)[0] for tau in phase])
    assert np.all(np.abs(desired - h) <= fit.fit_error + 1e-9)
    assert fit.fit_error.max() < 0.2  # rad or m; degree 5 on 16-knot gaits is near 0.1 at worst
