"""Two-step gaits with lateral speed (optimize.pair), checked by computations that did not solve
them.

A coarse (7-knot) straight step at 0.3 m/s is solved cold; the command line then solves the
pair at 0.2 m/s to the left from it, and the pair at lateral speed 0 is solved from that
lateral pair (primal-dual), so that it has to find its way back. The world gait is rebuilt
from the two right steps (A, and B mirrored into the left step) and checked with Drake's
kinematics and the independent impact map.
"""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest

from cassie_model.kinematics import CassieKinematics
from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription
from optimize.config import ConfigError, GaitProblem
from optimize.dircon import NUM_LAMBDA, PAIR_PREFIX, StepModel, StepTranscription
from optimize.exact_nlp import ExactProgramNlp
from optimize.gait import Gait
from optimize.nlp import ProgramNlp
from optimize.pair import PairTranscription
from optimize.replay import walking_positions
from optimize.solver import solve_gait, solve_gait_pair
from optimize.symbolic import SymbolicStep
from optimize.validate import PERIODICITY_TOLERANCE, impact_map, periodicity_residual

KNOTS = 7
SPEED_MPS = 0.3
LATERAL_MPS = 0.2
COST_TOLERANCE = 1e-4  # relative: the pair at lateral speed 0 against the one step
# In each constraint's units. 7 knots with two halved intervals at each end leave a regular
# interval 4 times the default mesh's, and the whole-swing pitch between collocation points
# grows as its fourth power (about 1e-5 rad on the default mesh).
DENSE_TOLERANCE = 3e-3


@pytest.fixture(scope="module")
def straight():
    return solve_gait(GaitProblem(collocation=HS, speed_mps=SPEED_MPS, num_knots=KNOTS))


@pytest.fixture(scope="module")
def lateral(straight, tmp_path_factory):
    """The command line's pair at LATERAL_MPS: its JSON and both steps read back."""
    out = tmp_path_factory.mktemp("pair")
    straight.save(out / "straight")
    result = subprocess.run(
        [sys.executable, "-m", "optimize.solve", "--speed", str(SPEED_MPS), "--lateral-speed",
         str(LATERAL_MPS), "--knots", str(KNOTS),
                           "--collocation", HS, "--warm-start", str(out / "straight"),
         "--no-replay", "--out", str(out), "--json"],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)
    a = Gait.load(summary["files"]["gait"])
    b = Gait.load(summary["partner_step"]["files"]["gait"])
    return summary, a, b


@pytest.fixture(scope="module")
def model():
    return StepModel("right")


@pytest.mark.slow
def test_pair_at_zero_lateral_speed_is_the_one_step_gait(straight, lateral):
    _, start, _ = lateral
    problem = dataclasses.replace(straight.problem, lateral_speed_mps=0.0)
    a, b = solve_gait_pair(problem, warm_start=start)  # from the lateral pair's optimum
    assert a.status == "solved" and a.initial_guess == "warm-primal-dual"
    one = straight.cost["total"]
    assert a.cost["total"] == pytest.approx(one, rel=COST_TOLERANCE)
    for step in (a, b):
        assert step.step_cost["total"] == pytest.approx(one, rel=COST_TOLERANCE)
        np.testing.assert_allclose(step.q, straight.q, atol=1e-3)


def test_lateral_pair_converges_and_passes_the_checks(lateral, model):
    summary, a, b = lateral
    for step in (summary, summary["partner_step"]):
        assert step["status"] == "solved"
        assert "IPOPT status 0, exact Hessian" in step["solver_status"]
        assert step["worst_violation"] <= DENSE_TOLERANCE, step["max_violation"]
        assert step["forward_sim_deviation_m"] <= 0.01
    assert periodicity_residual(a, model, b) <= PERIODICITY_TOLERANCE
    assert periodicity_residual(b, model, a) <= PERIODICITY_TOLERANCE
    assert summary["cost"]["total"] == pytest.approx(
        (summary["step_cost"]["total"] + summary["partner_step"]["step_cost"]["total"]) / 2
    )


def test_the_two_steps_walk_at_the_lateral_speed(lateral, model):
    _, a, b = lateral
    T = a.problem.step_time_s
    x, y = model.coords.q_index("pelvis_x"), model.coords.q_index("pelvis_y")
    advance_a, advance_b = a.q[-1] - a.q[0], b.q[-1] - b.q[0]  # B mirrored: y counts negatively
    assert (advance_a[y] - advance_b[y]) / (2 * T) == pytest.approx(LATERAL_MPS, abs=1e-6)
    assert (advance_a[x] + advance_b[x]) / (2 * T) == pytest.approx(SPEED_MPS, abs=1e-6)


def test_the_partner_mirrored_is_the_left_step(lateral, model):
    """B is the right step of the -vy gait: mirrored and moved to where A touches down, it is
    the world's left step, which A's impact starts and whose own impact starts A again one
    stride (two step lengths, 2 vy T to the left) on, its stance foot the left one."""
    _, a, b = lateral
    coords, T = model.coords, a.problem.step_time_s
    assert b.problem.lateral_speed_mps == -LATERAL_MPS
    assert a.partner.endswith("vy_m0_20") and b.partner.endswith("vy_p0_20")
    assert np.abs(a.q - b.q).max() > 1e-3  # a lateral gait is not its own mirror image
    pelvis = [coords.q_index(f"pelvis_{axis}") for axis in "xyz"]
    left_q = np.array([coords.mirror_q(q) for q in b.q])
    left_v = np.array([coords.mirror_v(v) for v in b.v])
    offset = a.q[-1] - left_q[0]  # the translation to A's touchdown
    np.testing.assert_allclose(np.delete(offset, pelvis), 0.0, atol=1e-8)
    left_q[:, pelvis] += offset[pelvis]
    v_plus, _ = impact_map(model, a.q[-1], a.v[-1], "left")
    np.testing.assert_allclose(left_v[0], v_plus, atol=1e-6)
    # the left step's touchdown, in B's frame: the model's mirror image is not exactly the
    # model (sub-millimetre centre-of-mass offsets in Agility's description), and a left step
    # is, here as in every one-step gait, the right step mirrored
    v_plus, _ = impact_map(model, b.q[-1], b.v[-1], "left")
    np.testing.assert_allclose(a.v[0], coords.mirror_v(v_plus), atol=1e-6)
    stride = left_q[-1] - a.q[0]
    np.testing.assert_allclose(np.delete(stride, pelvis), 0.0, atol=1e-6)
    assert stride[pelvis[1]] == pytest.approx(2 * LATERAL_MPS * T, abs=1e-6)
    assert stride[pelvis[0]] == pytest.approx(2 * SPEED_MPS * T, abs=1e-6)
    kin, context = CassieKinematics(model.plant), model.plant.CreateDefaultContext()
    for q in (left_q[0], left_q[len(left_q) // 2], left_q[-1]):  # its stance foot: the left one
        model.plant.SetPositions(context, q)
        np.testing.assert_allclose(kin.contact_points_W(context, "left")[2], 0.0, atol=1e-6)
    # the replay puts the same left step after A, and A again one stride on
    _, positions = walking_positions(a, 3, partner=b)
    samples = positions.shape[1] // 3
    np.testing.assert_allclose(positions[:, samples], left_q[0], atol=1e-9)
    np.testing.assert_allclose(positions[:, 2 * samples], a.q[0] + stride, atol=1e-6)


def test_lateral_speed_is_refused_outside_its_range_and_by_one_step():
    with pytest.raises(ConfigError, match=r"lateral speed 0.7 m/s is outside \[-0.5, 0.5\] m/s"):
        GaitProblem(lateral_speed_mps=0.7).validate()
    with pytest.raises(ConfigError, match="a lateral gait is a two-step pair"):
        StepTranscription(GaitProblem(collocation=HS, lateral_speed_mps=0.2, num_knots=KNOTS))


def test_one_step_records_are_as_before(straight):
    assert "partner" not in straight.metadata() and "step_cost" not in straight.metadata()
    assert "partner" not in straight.summary()
    problem = GaitProblem(speed_mps=SPEED_MPS)
    assert dataclasses.replace(problem, lateral_speed_mps=0.0).key() == problem.key()
    assert dataclasses.replace(problem, lateral_speed_mps=0.2).key() != problem.key()


def test_both_steps_are_evaluated_alike_in_both_hessian_modes(lateral):
    """Step B's bindings (``b_knot3``, ...) find the same CasADi twins and closed-form
    Jacobians as step A's: the limited-memory and the exact-Hessian programs agree at the
    pair's optimum."""
    _, a, _ = lateral
    tr = PairTranscription(a.problem)
    x = a.decision
    lbfgs, exact = ProgramNlp(tr.prog, tr.jacobians), ExactProgramNlp(tr.prog, SymbolicStep(tr))
    generic = [b for b in lbfgs.blocks if b.kind == "generic"]
    described = [b.evaluator.get_description() for b in generic]
    assert sum(d.startswith(PAIR_PREFIX) for d in described) == len(described) / 2
    assert {d for d in described if _has_jacobian(lbfgs, d)} == set(tr.jacobians)

    def dense(nlp):
        rows, cols = nlp.jacobianstructure()
        J = np.zeros((nlp.num_constraints, len(x)))
        np.add.at(J, (rows, cols), nlp.jacobian(x))
        return J

    np.testing.assert_allclose(lbfgs.constraints(x), exact.constraints(x), atol=1e-10)
    np.testing.assert_allclose(dense(lbfgs), dense(exact), atol=1e-9)
    assert lbfgs.objective(x) == pytest.approx(exact.objective(x), rel=1e-12)


def _has_jacobian(nlp, description: str) -> bool:
    return any(b.jacobian is not None for b in nlp.blocks
               if b.kind == "generic" and b.evaluator.get_description() == description)  # fmt: skip


def _dense_jacobian(nlp, x):
    rows, cols = nlp.jacobianstructure()
    J = np.zeros((nlp.num_constraints, len(x)))
    np.add.at(J, (rows, cols), nlp.jacobian(x))
    return J


def _translation(tr: PairTranscription) -> np.ndarray:
    """The whole gait moved along y: A's pelvis and stance toe points by +1, B's by -1."""
    t = np.zeros(tr.prog.num_vars())
    for step, sign in ((tr.a, 1.0), (tr.b, -1.0)):
        V, y = step.vars, step.model.coords.q_index("pelvis_y")
        for group in (V.q[:, y], V.qc[:, y], V.p_stance[[1, 3]]):
            t[tr.prog.FindDecisionVariableIndices(group)] = sign
    return t


def _pin_row(nlp, tr: PairTranscription) -> int:
    pinned = set(tr.prog.FindDecisionVariableIndices(tr.pin.variables()))
    return next(b.row for b in nlp.blocks if b.kind == "linear" and set(b.index) == pinned)


@pytest.mark.slow
def test_the_pin_alone_holds_the_gait_in_y(lateral):
    """Moving the gait along y (A by +dy, B by -dy in their frames) is a flat direction of
    every constraint but the pin, and of the cost."""
    _, a, _ = lateral
    tr = PairTranscription(a.problem)
    exact = ExactProgramNlp(tr.prog, SymbolicStep(tr))
    J, t = _dense_jacobian(exact, a.decision), _translation(tr)
    pin = _pin_row(exact, tr)
    assert np.abs(np.delete(J, pin, axis=0) @ t).max() < 1e-9
    assert J[pin] @ t == pytest.approx(2.0)
    assert np.abs(exact.gradient(a.decision) @ t) < 1e-12


@pytest.mark.slow
def test_active_set_is_regular_and_the_free_rows_are_implied(lateral):
    """At the pair's optimum the active constraints' Jacobian has full row rank (the pin and
    the coupling leave no redundant row), the reduced Hessian is positive definite with the
    pin and singular without it, and the rows each step's ``_knot_bounds`` and impact leave
    free (implied by one step's periodicity) are implied by the coupling: adding them adds no
    rank. The pair is solved here in formulation 4 (uniform mesh, no lift-off pitch-rate
    row): the default problem's touchdown is impulse-free, where that row, the impact's rows
    and the touchdown speed bounds are dependent (the solver perturbs the constraint block,
    ``perturb_always_cd``), which hides what this test is about."""
    _, start, _ = lateral
    problem = dataclasses.replace(start.problem, lift_off_pitch_rate=False,
                                  refined_end_intervals=0)  # fmt: skip
    a, _ = solve_gait_pair(problem, warm_start=start)
    assert "IPOPT status 0" in a.solver_status
    tr = PairTranscription(problem)
    nlp = ExactProgramNlp(tr.prog, SymbolicStep(tr))
    x, (mult_g, _, _) = a.decision, a.multipliers
    c, J = nlp.constraints(x), _dense_jacobian(nlp, x)
    nv, nl, N = tr.model.nv, NUM_LAMBDA, tr.N
    start = {b.evaluator.get_description(): b.row for b in nlp.blocks if b.kind == "generic"}
    tol = 1e-6
    active = ((nlp.constraint_lower == nlp.constraint_upper)
              | (np.abs(c - nlp.constraint_lower) < tol)
              | (np.abs(c - nlp.constraint_upper) < tol))  # fmt: skip
    bounds = (np.abs(x - nlp.lower) < tol) | (np.abs(x - nlp.upper) < tol)
    identity = np.eye(len(x))[bounds]

    def rank(A):
        s = np.linalg.svd(A, compute_uv=False)
        return int(np.sum(s > 1e-9 * s[0]))

    A = np.vstack([J[active], identity])
    assert rank(A) == len(A)
    H = np.zeros((len(x), len(x)))
    rows, cols = nlp.hessianstructure()
    np.add.at(H, (rows, cols), nlp.hessian(x, mult_g, 1.0))
    H = H + np.tril(H, -1).T

    def reduced_eigenvalues(A):
        Z = np.linalg.svd(A)[2][rank(A) :].T
        return np.linalg.eigvalsh(Z.T @ H @ Z)

    assert reduced_eigenvalues(A)[0] > 1e-7
    pin = _pin_row(nlp, tr)
    unpinned = np.vstack([np.delete(J, pin, axis=0)[np.delete(active, pin)], identity])
    assert abs(reduced_eigenvalues(unpinned)[0]) < 1e-10
    n_eq = nv + 3 * nl + 1
    implied = []
    for prefix in ("", PAIR_PREFIX):
        first, last = start[f"{prefix}knot0"], start[f"{prefix}knot{N - 1}"]
        impact = start[f"{prefix}impact"]
        swing = [n_eq, n_eq + 1, n_eq + 4]  # swing toe heights and foot pitch
        implied += [first + i for i in [*range(nv + nl, nv + 2 * nl), *swing]]
        implied += [last + i for i in [*range(nv + 3 * nl - 2, n_eq), *swing]]
        implied += [impact + nv + nl + i for i in (0, 1, 5)]  # touchdown heights, rear x speed
    assert rank(np.vstack([A, J[implied]])) == len(A)
