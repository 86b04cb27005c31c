"""Stair patterns: two footsteps per tread, solved as a two-step pair with a stair edge each.

The default tests check the pattern's geometry by hand (lengths, heights, edges, the soles'
fit on a tread), the refusals, that problems without the new fields keep their keys, the edge
bounds phase by phase, and the edge rows' CasADi twin against the Drake evaluator. The slow
test solves the 0.1 m pattern up from the shipped 0.4 m/s gait and checks the solution by
computations that did not produce it: the sole, sampled between its toe points on a dense
time grid, against the two stair blocks built from the footholds (not from the edge field);
the touchdown and lift-off heights; the pair's periodicity through the independent impact
map; and the pelvis's advance and rise over the two steps.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from pydrake.autodiffutils import ExtractGradient, ExtractValue, InitializeAutoDiff

from cassie_model.kinematics import CassieKinematics
from cassie_model.parameters import SOLE_LENGTH_M
from optimize.config import ConfigError, GaitProblem
from optimize.dircon import StepModel, StepTranscription, stair_edge_bounds
from optimize.gait import Gait
from optimize.pair import stair_pattern_steps
from optimize.symbolic import SymbolicStep
from optimize.validate import PERIODICITY_TOLERANCE, DenseTrajectory

RUN_M, RISE_M, SPLIT_M = 0.3, 0.1, 0.03
SHIPPED = Path(__file__).resolve().parents[1] / "library_cache"


def test_pattern_steps_move_one_tread_per_swing():
    a, b = stair_pattern_steps(GaitProblem(), run_m=RUN_M, rise_m=RISE_M, split_m=SPLIT_M)
    T = a.step_time_s
    assert a.speed_mps * T == pytest.approx(SPLIT_M) and a.step_height_m == 0.0
    assert b.speed_mps * T == pytest.approx(RUN_M - SPLIT_M) and b.step_height_m == RISE_M
    # every swing foot moves one tread on: from one tread below to one up, in two steps
    assert a.lift_off_m == -RISE_M and b.lift_off_m == 0.0
    assert (a.speed_mps + b.speed_mps) * T == pytest.approx(RUN_M)
    # the soles centred on the tread: first foot's midpoint at (run - split) / 2 from its edge
    half, first = SOLE_LENGTH_M / 2, (RUN_M - SPLIT_M) / 2
    assert a.edge_x_m == pytest.approx(-half - first)  # the stance tread's rear edge
    assert b.edge_x_m == pytest.approx(-half - first - SPLIT_M + RUN_M)  # the next one's
    assert SOLE_LENGTH_M == pytest.approx(0.1744, abs=1e-4)
    down_a, down_b = stair_pattern_steps(GaitProblem(), run_m=RUN_M, rise_m=-RISE_M,
                                         split_m=SPLIT_M)  # fmt: skip
    assert (down_a.lift_off_m, down_b.step_height_m) == (RISE_M, -RISE_M)
    flat_a, flat_b = stair_pattern_steps(GaitProblem(), run_m=RUN_M, rise_m=0.0, split_m=SPLIT_M)
    assert flat_a.edge_x_m is None and flat_b.edge_x_m is None


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"split_m": 0.0}, "split"),
    ({"split_m": 0.3}, "split"),
    ({"split_m": 0.1}, "soles"),  # 0.1 + 0.174 + 2 x 0.02 > 0.3
    ({"split_m": 0.03, "first_foot_m": 0.1}, "soles"),  # the heel 13 mm from the edge
])  # fmt: skip
def test_patterns_that_do_not_fit_are_refused(kwargs, message):
    with pytest.raises(ConfigError, match=message):
        stair_pattern_steps(GaitProblem(), run_m=RUN_M, rise_m=RISE_M, **kwargs)


def test_bad_pattern_fields_are_refused():
    with pytest.raises(ConfigError, match="lateral speed"):
        stair_pattern_steps(GaitProblem(lateral_speed_mps=0.1), run_m=RUN_M, rise_m=RISE_M,
                            split_m=SPLIT_M)  # fmt: skip
    with pytest.raises(ConfigError, match="no edge"):
        GaitProblem(edge_x_m=0.1).validate()  # flat: lift-off and landing at one height
    with pytest.raises(ConfigError, match="edge phases"):
        GaitProblem(step_height_m=0.1, lift_off_height_m=0.0, edge_x_m=0.1,
                    edge_phases=[0.7, 0.3]).validate()  # fmt: skip
    with pytest.raises(ConfigError, match="lift-off height"):
        GaitProblem(lift_off_height_m=0.5).validate()
    # one periodic step lifts off one step height below; other lift-offs are pairs' steps
    with pytest.raises(ConfigError, match="two-step pair"):
        StepTranscription(GaitProblem(num_knots=5, step_height_m=0.1, lift_off_height_m=0.0))


def test_problems_without_the_pattern_fields_keep_their_keys():
    plain = GaitProblem(speed_mps=0.4)
    assert dataclasses.replace(plain, lift_off_height_m=None).key() == plain.key()
    # the edge's phases and margin count only with an edge
    assert dataclasses.replace(plain, edge_phases=[0.2, 0.8], edge_margin_m=0.05).key() == (
        plain.key())
    a, _ = stair_pattern_steps(plain, run_m=RUN_M, rise_m=RISE_M, split_m=SPLIT_M)
    assert a.key() != dataclasses.replace(a, edge_margin_m=0.03).key()
    assert a.swing_floor_m == -RISE_M and plain.swing_floor_m == 0.0
    # the periodic staircase as before: its floor one step height below, lifting off there
    stairs = GaitProblem(step_height_m=-0.1)
    assert (stairs.lift_off_m, stairs.swing_floor_m) == (0.1, -0.1)


def test_edge_bounds_phase_by_phase():
    a, b = stair_pattern_steps(GaitProblem(), run_m=RUN_M, rise_m=RISE_M, split_m=SPLIT_M)
    m, inf = a.edge_margin_m, np.inf
    # step A up: behind the riser (its height bound is the floor's, left free), over the
    # stance tread, then past the riser and on or above the stance tread
    lo, hi = stair_edge_bounds(a, 0.1)
    np.testing.assert_array_equal(lo, [-inf] * 4)
    np.testing.assert_allclose(hi, [a.edge_x_m - m] * 2 + [inf] * 2)
    lo, hi = stair_edge_bounds(a, 0.5)
    np.testing.assert_allclose(lo, [-inf, -inf, m, m])
    lo, hi = stair_edge_bounds(a, 0.9)
    np.testing.assert_allclose(lo, [a.edge_x_m + m] * 2 + [0.0, 0.0])
    # step B up: over the next riser at the landing tread's height plus the margin
    np.testing.assert_allclose(stair_edge_bounds(b, 0.5)[0][2:], [RISE_M + m] * 2)
    # down, step A: above the tread it lifts off (behind, higher) until it is past the edge
    down_a, _ = stair_pattern_steps(GaitProblem(), run_m=RUN_M, rise_m=-RISE_M, split_m=SPLIT_M)
    lo, hi = stair_edge_bounds(down_a, 0.1)
    np.testing.assert_allclose(lo[2:], [RISE_M] * 2)
    np.testing.assert_allclose(hi[:2], [down_a.edge_x_m - m] * 2)
    lo, _ = stair_edge_bounds(down_a, 0.9)  # landing on the stance tread: its floor, free
    np.testing.assert_allclose(lo, [down_a.edge_x_m + m] * 2 + [-inf] * 2)


def test_edge_rows_have_their_symbolic_twin():
    """The edge binding at every interior knot and node, value and Jacobian against Drake's
    AutoDiff at a random configuration."""
    a, _ = stair_pattern_steps(GaitProblem(num_knots=5), run_m=RUN_M, rise_m=RISE_M,
                               split_m=SPLIT_M)  # fmt: skip
    tr = StepTranscription(a, periodic=False)
    symbolic = SymbolicStep(tr)
    edges = [b for b in tr.prog.GetAllConstraints()
             if b.evaluator().get_description().startswith("edge")]  # fmt: skip
    assert len(edges) == 3 + 2 * 4  # interior knots and the Lobatto nodes
    function = symbolic.functions["edge"]
    local = ca.SX.sym("q", function.size1_in(0))
    with_jacobian = ca.Function("j", [local], [function(local), ca.jacobian(function(local),
                                                                            local)])  # fmt: skip
    rng = np.random.default_rng(3)
    for binding in edges:
        assert symbolic.function_for(binding.evaluator().get_description()) is function
        q = rng.uniform(-1.0, 1.0, function.size1_in(0))
        q[:4] /= np.linalg.norm(q[:4])
        y = binding.evaluator().Eval(InitializeAutoDiff(q).ravel())
        value, jacobian = (np.asarray(r) for r in with_jacobian(q))
        np.testing.assert_allclose(value.ravel(), ExtractValue(y).ravel(), atol=1e-9)
        np.testing.assert_allclose(jacobian, ExtractGradient(y), atol=1e-9)
    # a step without an edge has no edge function
    assert "edge" not in SymbolicStep(StepTranscription(GaitProblem(num_knots=5))).functions


# --- the solve (slow) --------------------------------------------------------------------------
@pytest.fixture(scope="module")
def solved():
    from optimize.solver import solve_stair_pattern

    warm = Gait.load(SHIPPED / "gait_p0_40")
    problem = dataclasses.replace(warm.problem,
                                  solver=dataclasses.replace(warm.problem.solver, compiled=True))
    return solve_stair_pattern(problem, run_m=RUN_M, rise_m=RISE_M, split_m=SPLIT_M,
                               warm_start=warm)  # fmt: skip


def _toe_points(model, kin, context, q, side):
    model.plant.SetPositions(context, q)
    return kin.contact_points_W(context, side)


@pytest.mark.slow
def test_solved_pattern_clears_the_stairs_built_from_its_footholds(solved):
    a, b = solved
    assert a.status == b.status == "solved", a.solver_status
    assert a.partner.endswith("_b") and b.partner.endswith("_a")
    model = StepModel("right")
    kin, context = CassieKinematics(model.plant), model.plant.CreateDefaultContext()
    first = (RUN_M - SPLIT_M) / 2  # the soles centred on the tread
    for gait, behind_m, (lift, land) in ((a, first, (-RISE_M, 0.0)),
                                         (b, first + SPLIT_M, (0.0, RISE_M))):  # fmt: skip
        T = gait.problem.step_time_s
        stance = _toe_points(model, kin, context, gait.q[0], "right").mean(axis=1)
        edge = stance[0] - behind_m  # the stance tread's rear edge, from the foothold
        # touchdown on its tread, lift-off from the one before
        np.testing.assert_allclose(_toe_points(model, kin, context, gait.q[-1], "left")[2],
                                   [land, land], atol=1e-6)  # fmt: skip
        np.testing.assert_allclose(_toe_points(model, kin, context, gait.q[0], "left")[2],
                                   [lift, lift], atol=1e-6)  # fmt: skip

        def ground(x, edge=edge):  # the tread behind the stance one, it, the one after
            return np.where(x < edge, -RISE_M, np.where(x < edge + RUN_M, 0.0, RISE_M))

        trajectory = DenseTrajectory(gait, model)
        lowest = np.inf
        for t in np.linspace(0.0, T, 401)[1:-1]:
            front, rear = _toe_points(model, kin, context, trajectory.q(t), "left").T
            sole = rear + np.linspace(0.0, 1.0, 21)[:, None] * (front - rear)
            lowest = min(lowest, float((sole[:, 2] - ground(sole[:, 0])).min()))
        # the sole cuts no corner by more than the collocation's error between its points
        assert lowest >= -2e-3, (gait.partner, lowest)
        assert gait.validation["max_violation"]["stair_edge_m"] <= 2e-3
    pair = a.validation["pair"]
    assert max(pair["periodicity_a_to_b"], pair["periodicity_b_to_a"]) <= PERIODICITY_TOLERANCE
    # over A then B the pelvis advances one tread and rises one step
    x, z = model.coords.q_index("pelvis_x"), model.coords.q_index("pelvis_z")
    advance = (a.q[-1, x] - a.q[0, x]) + (b.q[-1, x] - b.q[0, x])
    rise = (a.q[-1, z] - a.q[0, z]) + (b.q[-1, z] - b.q[0, z])
    assert advance == pytest.approx(RUN_M, abs=1e-6) and rise == pytest.approx(RISE_M, abs=1e-6)
