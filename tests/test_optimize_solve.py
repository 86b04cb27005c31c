"""A coarse full-order gait solve, end to end through the command line, checked independently.

8 knots at 0.3 m/s with the exact-Hessian IPOPT, cold (the touchdown-only problem first, then
the whole-swing one from it), then a primal-dual warm start at 0.4 m/s from it. The validation
that the command reports is computed after the solve by the dense grid, a SciPy forward
simulation and an independent impact map (optimize.validate); the test reads those figures and
re-checks the gait file. Verdicts rest
on IPOPT's status (0: the tolerance met) and on costs against stored references at a
tolerance, never on iteration counts, which differ between CPUs.
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription
from optimize.dircon import StepModel
from optimize.gait import Gait
from optimize.solver import COLD_TOUCHDOWN_FIRST
from optimize.validate import PERIODICITY_TOLERANCE, periodicity_residual

KNOTS = "8"
REFERENCE_COST = 3780.8  # N^2 m^2 s, the cold solve at 0.3 m/s (docs/benchmarks.md, session 14)
REFERENCE_WARM_COST = 3814.5  # at 0.4 m/s, warm from the 0.3 m/s gait
COST_TOLERANCE = 0.01  # relative: the same optimum found through another CPU's round-off
DENSE_TOLERANCE = 1e-3  # in each constraint's units; 8 knots interpolate coarsely


def _solve(arguments: list[str], out) -> dict:
    """``optimize.solve`` with ``arguments`` into ``out`` (no replay): its JSON report."""
    result = subprocess.run(
        [sys.executable, "-m", "optimize.solve", *arguments, "--no-replay", "--out", str(out),
         "--json"],
        capture_output=True, text=True, timeout=1200,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


@pytest.fixture(scope="module")
def solved(tmp_path_factory):
    out = tmp_path_factory.mktemp("gait")
    result = subprocess.run(
        [sys.executable, "-m", "optimize.solve", "--speed", "0.3", "--knots", KNOTS,
         "--collocation", HS,
         "--no-replay", "--out", str(out), "--json"],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def test_coarse_solve_converges_and_passes_the_dense_check(solved):
    assert solved["status"] == "solved"
    assert "IPOPT status 0, exact Hessian" in solved["solver_status"]
    assert solved["speed_mps"] == 0.3
    assert solved["iterations"] > 0
    assert max(solved["max_violation"].values()) <= DENSE_TOLERANCE, solved["max_violation"]
    assert solved["forward_sim_deviation_m"] <= 0.01
    assert solved["periodicity_residual"] <= PERIODICITY_TOLERANCE


def test_coarse_solve_cost_matches_the_reference(solved):
    assert solved["cost"]["total"] == pytest.approx(REFERENCE_COST, rel=COST_TOLERANCE)
    assert solved["cost"]["total"] == pytest.approx(
        solved["cost"]["torque"] + solved["cost"]["posture"], rel=1e-12
    )


def test_gait_file_reloads_and_is_periodic(solved):
    gait = Gait.load(solved["files"]["gait"])
    assert gait.status == "solved" and gait.problem.num_knots == int(KNOTS)
    model = StepModel(gait.problem.stance)
    assert periodicity_residual(gait, model) <= PERIODICITY_TOLERANCE
    x = model.coords.q_index("pelvis_x")
    assert (gait.q[-1, x] - gait.q[0, x]) / gait.problem.step_time_s == pytest.approx(0.3)
    toe = model.coords.actuator_names.index("toe_right")
    np.testing.assert_array_equal(gait.u[:, toe], 0.0)  # the stance toe is passive


@pytest.fixture(scope="module")
def warm(solved, tmp_path_factory):
    out = tmp_path_factory.mktemp("warm")
    result = subprocess.run(
        [sys.executable, "-m", "optimize.solve", "--speed", "0.4", "--knots", KNOTS,
         "--collocation", HS,
         "--warm-start", solved["files"]["gait"], "--no-replay", "--out", str(out), "--json"],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def test_gait_keeps_its_multipliers_and_warm_starts_primal_dual(solved, warm):
    cold = Gait.load(solved["files"]["gait"])
    assert cold.initial_guess == COLD_TOUCHDOWN_FIRST and cold.multipliers is not None
    assert len(cold.decision) == len(cold.mult_x_L) == len(cold.mult_x_U)
    gait = Gait.load(warm["files"]["gait"])
    assert gait.initial_guess == "warm-primal-dual" and gait.multipliers is not None
    assert warm["status"] == "solved"
    assert "IPOPT status 0" in warm["solver_status"]
    assert warm["cost"]["total"] == pytest.approx(REFERENCE_WARM_COST, rel=COST_TOLERANCE)
    assert max(warm["max_violation"].values()) <= DENSE_TOLERANCE, warm["max_violation"]
    assert warm["forward_sim_deviation_m"] <= 0.01


@pytest.mark.slow
def test_the_quasi_newton_mode_reaches_the_same_optimum(solved, tmp_path):
    """``--hessian lbfgs`` (IPOPT's L-BFGS on Drake AutoDiff Jacobians) solves the same
    problem to the exact-Hessian reference cost (about a minute here)."""
    lbfgs = _solve(
        ["--speed", "0.3", "--knots", KNOTS, "--collocation", HS, "--hessian", "lbfgs"], tmp_path
    )
    assert "lbfgs Hessian" in lbfgs["solver_status"]
    assert lbfgs["cost"]["total"] == pytest.approx(REFERENCE_COST, rel=COST_TOLERANCE)
    assert max(lbfgs["max_violation"].values()) <= DENSE_TOLERANCE, lbfgs["max_violation"]


LOBATTO_KNOTS = "7"
LOBATTO_REFERENCE_COST = 3711.1  # N^2 m^2 s, the cold Lobatto solve at 0.3 m/s (session 20)
LOBATTO_DENSE_TOLERANCE = 1e-4  # 7 Lobatto knots; the quintic's error falls as h^5 to h^6


@pytest.mark.slow
def test_a_coarse_lobatto_solve_converges_and_passes_the_dense_check(tmp_path):
    """``--collocation lobatto`` cold at 0.3 m/s on 7 knots: IPOPT status 0, the cost against
    its reference, the dense grid, the forward simulation and the dynamics between knots
    along the quintic (about a minute here; its twins are checked in the default suite,
    ``tests/test_optimize_exact.py``)."""
    solved = _solve(["--speed", "0.3", "--knots", LOBATTO_KNOTS, "--collocation", "lobatto"],
                    tmp_path)  # fmt: skip
    assert "IPOPT status 0, exact Hessian" in solved["solver_status"]
    assert solved["cost"]["total"] == pytest.approx(LOBATTO_REFERENCE_COST, rel=COST_TOLERANCE)
    assert max(solved["max_violation"].values()) <= LOBATTO_DENSE_TOLERANCE
    assert solved["forward_sim_deviation_m"] <= 1e-3
    assert solved["dynamics_residual_N"] <= 1.0
    assert solved["periodicity_residual"] <= PERIODICITY_TOLERANCE
    gait = Gait.load(solved["files"]["gait"])
    assert gait.problem.collocation == "lobatto" and gait.uc.shape == (12, 10)
