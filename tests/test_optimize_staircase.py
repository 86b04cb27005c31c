"""The step-height axis: a periodic staircase step, checked by computations that did not solve it.

A coarse (7-knot) step at 0.3 m/s landing 0.1 m higher is solved cold; Drake's kinematics of
the solution then give the touchdown height, the mid-step clearance over the higher tread and
the pelvis rise, and the independent impact map the periodicity with the height shift.
"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import yaml

from cassie_model.kinematics import CassieKinematics
from gaitlib.core import bezier
from gaitlib.core.library import GaitLibrary
from gaitlib.core.virtual_constraints import fit_gait
from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription
from optimize.config import ConfigError, GaitProblem
from optimize.dircon import StepModel
from optimize.gait import Gait, gait_file_stem
from optimize.replay import walking_positions
from optimize.solver import solve_gait
from optimize.validate import PERIODICITY_TOLERANCE, periodicity_residual

KNOTS = 7
SPEED_MPS = 0.3
SHIPPED = Path(__file__).resolve().parents[1] / "library_cache"


@pytest.fixture(
    scope="module",
    params=[0.1, pytest.param(-0.1, marks=pytest.mark.slow)],
    ids=["up", "down"],
)
def staircase(request):
    problem = GaitProblem(
        collocation=HS, speed_mps=SPEED_MPS, num_knots=KNOTS, step_height_m=request.param
    )
    return solve_gait(problem)


def _toe_points_W(model: StepModel, q: np.ndarray, side: str) -> np.ndarray:
    context = model.plant.CreateDefaultContext()
    model.plant.SetPositions(context, q)
    return CassieKinematics(model.plant).contact_points_W(context, side)


def test_staircase_step_lands_one_height_up_and_repeats(staircase):
    gait, p = staircase, staircase.problem
    assert gait.status == "solved" and "IPOPT status 0" in gait.solver_status
    model = StepModel(p.stance)
    h = p.step_height_m
    # both swing toe points land on the tread h above the stance one, the stance foot at 0
    np.testing.assert_allclose(_toe_points_W(model, gait.q[-1], model.swing)[2], [h, h],
                               atol=1e-6)  # fmt: skip
    np.testing.assert_allclose(_toe_points_W(model, gait.q[0], model.stance)[2], [0, 0],
                               atol=1e-6)  # fmt: skip
    # and lift off from the one h below
    np.testing.assert_allclose(_toe_points_W(model, gait.q[0], model.swing)[2], [-h, -h],
                               atol=1e-6)  # fmt: skip
    z = model.coords.q_index("pelvis_z")
    assert gait.q[-1, z] - gait.q[0, z] == pytest.approx(h, abs=1e-6)
    # the independent impact map, mirrored and moved back by the step (length and height)
    assert periodicity_residual(gait, model) <= PERIODICITY_TOLERANCE
    violations = gait.validation["max_violation"]
    assert violations["swing_clearance_m"] <= 2e-3, violations
    assert violations["swing_foot_above_ground_m"] <= 2e-3, violations
    assert gait.validation["worst_violation"] <= 2e-3, violations


def test_staircase_clears_the_higher_tread_at_mid_step(staircase):
    gait, p = staircase, staircase.problem
    model = StepModel(p.stance)
    mid = gait.q[KNOTS // 2]  # 7 knots: knot 3 is mid-step
    lowest = _toe_points_W(model, mid, model.swing)[2].min()
    assert lowest >= p.swing_clearance_m + max(p.step_height_m, 0.0) - 1e-6


def test_staircase_replay_climbs_one_height_a_step(staircase):
    gait = staircase
    times, positions = walking_positions(gait, steps=3)
    z = StepModel(gait.problem.stance).coords.q_index("pelvis_z")
    T = gait.problem.step_time_s
    for n in (1, 2):
        first = np.searchsorted(times, n * T - 1e-9)
        assert positions[z, first] - positions[z, 0] == pytest.approx(
            n * gait.problem.step_height_m, abs=1e-9
        )


def test_flat_problems_keep_their_keys_and_a_height_changes_it():
    # the shipped gaits were keyed before the grid axes existed
    stored_key = yaml.safe_load(Path(SHIPPED, "gait_p0_30.yaml").read_text())["problem_key"]
    shipped = Gait.load(Path(SHIPPED, "gait_p0_30")).problem
    assert dataclasses.replace(shipped, step_height_m=0.0).key() == stored_key
    assert dataclasses.replace(shipped, step_height_m=0.1).key() != stored_key
    assert shipped.grid_point() == {"speed_mps": 0.3, "lateral_speed_mps": 0.0,
                                    "step_height_m": 0.0}  # fmt: skip
    assert gait_file_stem(**GaitProblem(speed_mps=0.3, step_height_m=0.1).grid_point()) == (
        "gait_p0_30_h_p0_10"
    )


@pytest.mark.parametrize(
    ("change", "message"),
    [({"step_height_m": 0.5}, "step height 0.5 m is outside"),
     ({"lateral_speed_mps": 0.7}, "lateral speed 0.7 m/s is outside")],
)  # fmt: skip
def test_bad_axes_are_refused(change, message):
    with pytest.raises(ConfigError, match=message):
        GaitProblem(**change).validate()


@pytest.fixture(scope="module")
def staircase_line():
    """Coarse gaits at 0.3 m/s and step heights 0, 0.05 and 0.1 m, each warm from the last."""
    gaits, start = {}, None
    for h in (0.1, 0.05, 0.0):
        problem = GaitProblem(collocation=HS, speed_mps=SPEED_MPS, num_knots=KNOTS, step_height_m=h)
        gaits[h] = start = solve_gait(problem, warm_start=start)
        assert start.status == "solved", start.solver_status
    return gaits


@pytest.mark.slow
def test_interpolation_over_step_height_matches_a_gait_solved_between(staircase_line):
    library = GaitLibrary([fit_gait(staircase_line[h]) for h in (0.0, 0.1)])
    phases = np.linspace(0.0, 1.0, 101)
    solved = bezier.evaluate(fit_gait(staircase_line[0.05]).coefficients, phases)[0]
    interpolated = bezier.evaluate(library.at(SPEED_MPS, step_height_m=0.05).coefficients,
                                   phases)[0]  # fmt: skip
    # 7 knots interpolate more coarsely than the library's 16 (python -m bench.interpolation_error
    # gives the library's figure against the 0.02 rad or m)
    assert np.abs(solved - interpolated).max() <= 0.06
