"""Library builds with a fast fake solver: order, warm starts, retries, resume, corruption,
process and dask executors. No optimization runs here."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from functools import partial
from pathlib import Path

import numpy as np
import pytest
from gaitlib_synthetic import fake_solve, synthetic_cost

from gaitlib.core.builder import BuildError, build_library, build_lock
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import Manifest, verify
from gaitlib.core.virtual_constraints import FitConfig
from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription
from optimize.config import ConfigError, GaitProblem

TEMPLATE = GaitProblem(collocation=HS, num_knots=6)


def build(cache, speeds, **kwargs):
    options = {"problem_template": TEMPLATE, "executor": "inline", "solve": fake_solve,
               "first_guess": "warm"}  # fmt: skip
    return build_library(speeds, cache_dir=cache, **{**options, **kwargs})


def by_speed(results):
    return {r.speed_mps: r for r in results}


def test_build_solves_outward_from_zero_with_warm_starts(tmp_path):
    seen = []
    results = build(tmp_path, [-0.2, -0.1, 0.0, 0.1, 0.2], progress=seen.append)
    assert [r.speed_mps for r in results] == [-0.2, -0.1, 0.0, 0.1, 0.2]
    assert [r.speed_mps for r in seen] == [0.0, 0.1, 0.2, -0.1, -0.2]
    guesses = {r.speed_mps: r.initial_guess for r in results}
    assert guesses == {0.0: "cold", 0.1: "warm from +0.00 m/s", 0.2: "warm from +0.10 m/s",
                       -0.1: "warm from +0.00 m/s", -0.2: "warm from -0.10 m/s"}  # fmt: skip
    assert all(r.status == "solved" and not r.reused for r in results)
    assert results[0].as_dict().keys() >= {"speed_mps", "status", "cost", "solve_time_s",
                                            "iterations", "reused"}  # fmt: skip
    manifest = Manifest.load(tmp_path)
    assert len(manifest.entries) == 5
    assert all(verify(entry, tmp_path) == [] for entry in manifest.entries.values())
    library = GaitLibrary.load(tmp_path)
    np.testing.assert_array_equal(library.speeds, [-0.2, -0.1, 0.0, 0.1, 0.2])


def test_cold_first_builds_solve_each_speed_cold_and_retry_warm_from_the_chain(tmp_path):
    seen = []
    solve = partial(fake_solve, fail={0.2: "cold"})
    results = build(tmp_path, [-0.2, -0.1, 0.0, 0.1, 0.2], first_guess="cold", solve=solve,
                    progress=seen.append)  # fmt: skip
    assert [r.speed_mps for r in seen] == [0.0, 0.1, 0.2, -0.1, -0.2]
    guesses = {r.speed_mps: r.initial_guess for r in results}
    assert guesses == {0.0: "cold", 0.1: "cold", 0.2: "cold (failed), then warm from +0.10 m/s",
                       -0.1: "cold", -0.2: "cold"}  # fmt: skip
    assert all(r.status == "solved" for r in results)


def test_a_cost_outlier_is_re_solved_warm_from_its_neighbours_and_the_cheapest_kept(tmp_path):
    speeds = [0.0, 0.1, 0.2, 0.3]
    solve = partial(fake_solve, cold_cost_factor={0.1: 1.05})  # 5 % above its neighbours
    results = by_speed(build(tmp_path, speeds, first_guess="cold", solve=solve))
    outlier = results[0.1]
    assert outlier.cost["total"] == pytest.approx(synthetic_cost(0.1)["total"], rel=1e-12)
    assert outlier.initial_guess.startswith("outlier re-solved: warm from")
    assert "(was cold)" in outlier.initial_guess
    assert all(results[v].initial_guess == "cold" for v in (0.0, 0.2, 0.3))
    assert Manifest.load(tmp_path).entries["gait_p0_10"].initial_guess == outlier.initial_guess
    assert all(r.reused for r in build(tmp_path, speeds, solve=solve))


def test_an_outlier_that_no_neighbour_improves_is_kept_and_marked_once(tmp_path):
    speeds = [0.0, 0.1, 0.2]
    solve = partial(fake_solve, cost_factor={0.1: 1.05})  # every start ends there
    (_, outlier, _) = build(tmp_path, speeds, first_guess="cold", solve=solve)
    assert outlier.cost["total"] == pytest.approx(1.05 * synthetic_cost(0.1)["total"])
    assert outlier.initial_guess == "cold; outlier re-solved, kept"
    again = build(tmp_path, speeds, solve=solve)  # marked: not re-solved again
    assert again[1].reused and again[1].initial_guess == outlier.initial_guess


def test_an_unknown_first_guess_is_refused(tmp_path):
    with pytest.raises(ValueError, match="first guess"):
        build(tmp_path, [0.0], first_guess="lukewarm")


def test_rerun_reuses_verified_gaits_unless_forced_or_changed(tmp_path):
    build(tmp_path, [0.0, 0.1])
    assert all(r.reused for r in build(tmp_path, [0.0, 0.1]))
    assert not any(r.reused for r in build(tmp_path, [0.0, 0.1], force=True))
    changed = GaitProblem(collocation=HS, num_knots=7)
    results = build(tmp_path, [0.0, 0.1, 0.2], problem_template=changed)
    assert not any(r.reused for r in results)
    assert GaitLibrary.load(tmp_path).gait(0.1).problem.num_knots == 7


def test_a_failed_warm_start_is_retried_cold(tmp_path):
    results = by_speed(
        build(tmp_path, [0.0, 0.1, 0.2], solve=partial(fake_solve, fail={0.1: "warm"}))
    )
    assert results[0.1].status == "solved"
    assert results[0.1].initial_guess == "warm from +0.00 m/s (failed), then cold"
    assert results[0.2].initial_guess == "warm from +0.10 m/s"


def test_a_failed_speed_is_recorded_and_the_chain_goes_on_from_the_last_success(tmp_path):
    solve = partial(fake_solve, fail={0.1: "always", -0.1: "raise"})
    results = by_speed(build(tmp_path, [-0.2, -0.1, 0.0, 0.1, 0.2], solve=solve))
    assert results[0.1].status == "failed" and "Infeasible" in results[0.1].solver_status
    assert results[0.2].initial_guess == "warm from +0.00 m/s"
    assert results[-0.1].status == "failed"
    assert results[-0.1].solver_status == "RuntimeError: synthetic solver crash"
    assert results[-0.2].status == "solved"
    entries = Manifest.load(tmp_path).entries
    assert entries["gait_m0_10"].status == "failed" and entries["gait_m0_10"].sha256 == {}
    assert entries["gait_p0_10"].status == "failed" and "gait_p0_10_fit.npz" not in entries[
        "gait_p0_10"].sha256  # fmt: skip
    np.testing.assert_array_equal(GaitLibrary.load(tmp_path).speeds, [-0.2, 0.0, 0.2])
    rerun = by_speed(build(tmp_path, [-0.2, -0.1, 0.0, 0.1, 0.2]))
    assert not rerun[0.1].reused and rerun[0.1].status == "solved" and rerun[0.2].reused


def test_a_failed_cold_start_is_retried_warm_from_a_solved_neighbour(tmp_path):
    build(tmp_path, [0.1])
    results = by_speed(build(tmp_path, [0.0, 0.1], solve=partial(fake_solve, fail={0.0: "cold"})))
    assert results[0.1].reused
    assert results[0.0].initial_guess == "cold (failed), then warm from +0.10 m/s"
    assert results[0.0].status == "solved"


def test_an_interrupted_build_resumes(tmp_path):
    build(tmp_path, [0.0, 0.1, 0.2])
    manifest = Manifest.load(tmp_path)
    for stem in ("gait_p0_10", "gait_p0_20"):  # killed before these entries were recorded
        del manifest.entries[stem]
    manifest.save()
    (tmp_path / "gait_p0_20.npz").write_bytes(b"half a file")  # an unrecorded leftover
    stray = tmp_path / ".gait_p0_20_fit.npz.x1y2z3.tmp"
    stray.write_bytes(b"partial")
    assert GaitLibrary.load(tmp_path).speeds.tolist() == [0.0]  # consistent meanwhile
    results = by_speed(build(tmp_path, [0.0, 0.1, 0.2]))
    assert results[0.0].reused and not results[0.1].reused and not results[0.2].reused
    assert not stray.exists()
    assert GaitLibrary.load(tmp_path).speeds.tolist() == [0.0, 0.1, 0.2]


def test_a_corrupt_gait_file_is_reported_by_name_and_rebuilt(tmp_path):
    build(tmp_path, [0.0, 0.1])
    path = tmp_path / "gait_p0_10.npz"
    data = bytearray(path.read_bytes())
    data[200] ^= 0xFF
    path.write_bytes(bytes(data))
    results = by_speed(build(tmp_path, [0.0, 0.1]))
    assert results[0.0].reused and results[0.0].cache_issues == []
    assert not results[0.1].reused and results[0.1].status == "solved"
    assert results[0.1].cache_issues == [
        "gait_p0_10.npz is altered or corrupt (SHA-256 differs from the manifest)"
    ]
    assert results[0.1].initial_guess == "warm from +0.00 m/s"
    assert GaitLibrary.load(tmp_path).speeds.tolist() == [0.0, 0.1]


def test_a_second_build_on_the_same_cache_is_refused(tmp_path):
    with build_lock(tmp_path):
        with pytest.raises(BuildError, match="another build is writing"):
            build(tmp_path, [0.0])
    assert build(tmp_path, [0.0])[0].status == "solved"  # released


@pytest.mark.parametrize(
    "kwargs, error, message",
    [
        ({"executor": "mpi"}, ValueError, "unknown executor 'mpi'"),
        ({"workers": 0}, ValueError, "at least 1"),
        ({"problem_template": GaitProblem(num_knots=3)}, ConfigError, "3 knots"),
    ],
)
def test_bad_arguments_are_refused_before_any_solve(tmp_path, kwargs, error, message):
    with pytest.raises(error, match=message):
        build(tmp_path / "cache", [0.0, 0.5], **kwargs)
    assert not (tmp_path / "cache").exists()


def test_process_executor_runs_the_chains_in_spawned_workers(tmp_path):
    results = build(tmp_path, [-0.1, 0.0, 0.1], executor="process", workers=2)
    assert [r.status for r in results] == ["solved"] * 3
    assert GaitLibrary.load(tmp_path).speeds.tolist() == [-0.1, 0.0, 0.1]


def test_dask_executor_runs_on_a_local_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:  # fmt: skip
        results = build(tmp_path, [0.0, 0.1], executor="dask",
                        scheduler=cluster.scheduler_address)  # fmt: skip
    assert [r.status for r in results] == ["solved", "solved"]
    assert results[1].initial_guess == "warm from +0.00 m/s"
    assert GaitLibrary.load(tmp_path).speeds.tolist() == [0.0, 0.1]


def test_other_fit_settings_refit_the_cached_gaits_without_solving(tmp_path):
    build(tmp_path, [0.0, 0.1])
    crash = partial(fake_solve, fail={0.0: "raise", 0.1: "raise"})
    results = build(tmp_path, [0.0, 0.1], solve=crash, fit_config=FitConfig(degree=3))
    assert all(r.reused and r.refitted and r.status == "solved" for r in results)
    library = GaitLibrary.load(tmp_path)
    assert library.fits[0].degree == 3
    assert Manifest.load(tmp_path).entries["gait_p0_10"].fit_config == {
        "degree": 3,
        "num_samples": 101,
    }
    again = build(tmp_path, [0.0, 0.1], solve=crash, fit_config=FitConfig(degree=3))
    assert all(r.reused and not r.refitted for r in again)


KILLED_BUILD = """
import sys
import os
import subprocess
import sys
import time
from functools import partial
from pathlib import Path
from pathlib import Path
from gaitlib_synthetic import fake_solve, synthetic_cost
from gaitlib.core.builder import build_library
from optimize.config import GaitProblem
build_library([round(0.1 * i, 1) for i in range(-5, 6)], cache_dir=Path(sys.argv[1]),
              problem_template=GaitProblem(collocation="hermite_simpson", num_knots=6),
              executor="inline",
              solve=partial(fake_solve, delay_s=0.15))
"""


def test_a_build_killed_with_sigkill_leaves_a_consistent_cache_and_resumes(tmp_path):
    tests = Path(__file__).parent
    process = subprocess.Popen([sys.executable, "-c", KILLED_BUILD, str(tmp_path)],
                               env={**os.environ, "PYTHONPATH": str(tests)})  # fmt: skip
    try:
        deadline = time.monotonic() + 60
        while len(Manifest.load(tmp_path).entries) < 3 and time.monotonic() < deadline:
            time.sleep(0.02)
        assert process.poll() is None, "the build ended before it could be killed"
    finally:
        process.kill()  # SIGKILL, wherever it is
        process.wait()
    recorded = len(GaitLibrary.load(tmp_path).speeds)  # loads: every named file checks out
    assert 3 <= recorded < 11
    results = build(tmp_path, [round(0.1 * i, 1) for i in range(-5, 6)])
    assert sum(r.reused for r in results) >= recorded
    assert all(r.status == "solved" for r in results)
    assert not list(tmp_path.glob(".*.tmp"))
    assert GaitLibrary.load(tmp_path).speeds.size == 11


def _solve_with_violation(problem, *, warm_start=None, bad_speed=0.1, cold_too=False):
    """Solved gaits; at ``bad_speed`` the warm start (and the cold one if ``cold_too``)
    overshoots a joint speed limit between knots."""
    gait = fake_solve(problem, warm_start=warm_start)
    bad = problem.speed_mps == bad_speed and (warm_start is not None or cold_too)
    violation = 0.7 if bad else 1e-6
    gait.validation = {"max_violation": {"joint_speed_limits_radps": violation,
                                         "foot_distance_m": 1e-6}}  # fmt: skip
    return gait


def test_a_solved_gait_that_fails_the_dense_check_is_retried(tmp_path):
    results = by_speed(build(tmp_path, [0.0, 0.1], solve=_solve_with_violation))
    assert results[0.1].status == "solved"
    assert results[0.1].initial_guess == "warm from +0.00 m/s (failed), then cold"
    always_bad = partial(_solve_with_violation, bad_speed=0.2, cold_too=True)
    results = by_speed(build(tmp_path / "b", [0.0, 0.2], solve=always_bad))
    assert results[0.2].status == "failed"
    assert "rejected: dense-grid joint_speed_limits_radps 7.00e-01 > 0.001" in (
        results[0.2].solver_status
    )


def test_an_idle_worker_takes_over_the_outer_half_of_the_longest_chain(tmp_path):
    speeds = [-0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
    results = by_speed(build(tmp_path, speeds, workers=2))
    guesses = {v: r.initial_guess for v, r in results.items()}
    # -0.1 is done at once; the other worker's chain still has 0.3 to 0.6 left: the idle
    # worker solves 0.6 cold and 0.5 warm from it, the chain's worker 0.3 and 0.4.
    warm = {-0.1: 0.0, 0.1: 0.0, 0.2: 0.1, 0.3: 0.2, 0.4: 0.3, 0.5: 0.6}
    assert guesses == {0.0: "cold", 0.6: "cold"} | {
        v: f"warm from {w:+.2f} m/s" for v, w in warm.items()
    }
    assert all(r.status == "solved" for r in results.values())
    one_worker = by_speed(build(tmp_path / "one", speeds, workers=1))
    assert [r.initial_guess for r in one_worker.values()].count("cold") == 1


def test_a_resumed_chain_warm_starts_from_its_last_reused_gait(tmp_path):
    build(tmp_path, [0.0, 0.1, 0.2, 0.3])
    manifest = Manifest.load(tmp_path)
    del manifest.entries["gait_p0_30"]  # killed before 0.3 was recorded
    manifest.save()
    results = by_speed(build(tmp_path, [0.0, 0.1, 0.2, 0.3], workers=2))
    assert [results[v].reused for v in (0.0, 0.1, 0.2, 0.3)] == [True, True, True, False]
    assert results[0.3].initial_guess == "warm from +0.20 m/s"
