"""The exact-Hessian NLP (:mod:`optimize.symbolic`, :mod:`optimize.exact_nlp`) against Drake's.

The step transcription's Python-function constraints and costs are Drake evaluators
(:class:`optimize.dircon.StepTranscription`); :class:`~optimize.symbolic.SymbolicStep` restates
each as a CasADi function so that :class:`~optimize.exact_nlp.ExactProgramNlp` can give IPOPT
the exact Hessian of the Lagrangian. The Drake program stays the definition of the problem,
so on one small transcription (0.5 m/s, 6 knots, built once for the module) these tests check:

(a) every symbolic function, at every binding of the program, equals its Drake evaluator in
    value and in Jacobian (Drake's by AutoDiffXd) at a random point (decision values uniform
    in [-1, 1], each knot's and midpoint's quaternion normalized); the posture costs' Drake
    evaluators carry the Simpson weight ``tr.posture_weights[i]``, the symbolic ones do not;
(b) :class:`~optimize.exact_nlp.ExactProgramNlp`'s constraints, objective, gradient and
    constraint Jacobian equal those of the Drake-based :class:`~optimize.nlp.ProgramNlp`
    (same row order) at the standing initial guess clipped to the bounds, so that the two
    interfaces are the same NLP and multipliers carry over between them;
(c) ``ExactProgramNlp.hessian`` (random multipliers, objective factor 0.7; the returned lower
    triangle symmetrized) times three random directions equals central finite differences
    (step 1e-6) of the Lagrangian's gradient ``obj_factor grad f + J^T lambda`` computed from
    ``ProgramNlp``, i.e. from Drake's evaluators alone, to 1e-5 of the largest entry; at the
    initial guess and at a perturbed point, where the velocity-dependent terms are nonzero.

Values and first derivatives are compared to an absolute ``1e-9 * max(1, scale)``, with
``scale`` the largest magnitude of the Drake-side array.
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
import scipy.sparse as sp
from pydrake.autodiffutils import ExtractGradient, ExtractValue, InitializeAutoDiff

from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription
from optimize.config import GaitProblem
from optimize.dircon import StepTranscription
from optimize.exact_nlp import ExactProgramNlp, function_set
from optimize.initial_guess import standing_guess
from optimize.nlp import ProgramNlp
from optimize.symbolic import SymbolicStep

TOLERANCE = 1e-9
HESSIAN_STEP = 1e-6
HESSIAN_TOLERANCE = 1e-5


def _assert_close(actual, expected, name: str, tolerance: float = TOLERANCE) -> None:
    expected = np.asarray(expected, dtype=float)
    actual = np.asarray(actual, dtype=float).reshape(expected.shape)
    scale = max(1.0, float(np.abs(expected).max(initial=0.0)))
    np.testing.assert_allclose(actual, expected, rtol=0, atol=tolerance * scale, err_msg=name)


@pytest.fixture(scope="module")
def tr() -> StepTranscription:
    return StepTranscription(GaitProblem(collocation=HS, speed_mps=0.5, num_knots=6))


@pytest.fixture(scope="module")
def symbolic(tr) -> SymbolicStep:
    return SymbolicStep(tr)


@pytest.fixture(scope="module")
def nlps(tr, symbolic) -> tuple[ExactProgramNlp, ProgramNlp]:
    return ExactProgramNlp(tr.prog, symbolic), ProgramNlp(tr.prog, tr.jacobians)


@pytest.fixture(scope="module")
def guess(tr, nlps) -> np.ndarray:
    _, reference = nlps
    return np.clip(standing_guess(tr), reference.lower, reference.upper)


def _quaternion_indices(tr) -> list[np.ndarray]:
    """Decision-variable indices of every knot's, interior node's and Lobatto task
    configuration's pelvis quaternion."""
    return [np.asarray(tr.prog.FindDecisionVariableIndices(q[:4]))
            for q in (*tr.vars.q, *tr.vars.qc, *tr.vars.qp)]  # fmt: skip


def _normalize_quaternions(tr, x: np.ndarray) -> np.ndarray:
    x = x.copy()
    for index in _quaternion_indices(tr):
        x[index] /= np.linalg.norm(x[index])
    return x


def _python_bindings(tr) -> list:
    """Every constraint and cost binding evaluated by a Python function (a description)."""
    return [b for b in (*tr.prog.GetAllConstraints(), *tr.prog.GetAllCosts())
            if b.evaluator().get_description()]  # fmt: skip


def _dense(rows, cols, values, shape) -> np.ndarray:
    out = np.zeros(shape)
    np.add.at(out, (np.asarray(rows), np.asarray(cols)), values)
    return out


# --- (a) symbolic functions against Drake's evaluators ------------------------------------------
def test_every_python_binding_has_a_symbolic_twin(tr, symbolic):
    """Each described binding maps to a symbolic function, and each function is used."""
    used = {symbolic.function_for(b.evaluator().get_description()).name()
            for b in _python_bindings(tr)}  # fmt: skip
    assert used == set(symbolic.functions)


@pytest.mark.parametrize("name", ["knot", "mid", "interval", "interval_hb", "quat", "quat_hb",
                                  "impact", "clearance", "average_yaw", "posture"])  # fmt: skip
def test_symbolic_function_matches_drake_evaluator(tr, symbolic, name):
    """Value and Jacobian of every binding of one function (the default graded mesh has two
    interval lengths: ``quat`` and ``quat_hb``, ...), at a random point."""
    function = symbolic.functions[name]
    bindings = [
        b
        for b in _python_bindings(tr)
        if symbolic.function_for(b.evaluator().get_description()) is function
    ]
    _check_twin(tr, symbolic, function, bindings)


def test_graded_mesh_and_lift_off_rate_have_their_twins():
    """A graded mesh (one function per interval length) with the lift-off pitch-rate row."""
    tr = StepTranscription(GaitProblem(collocation=HS,
                                       speed_mps=0.5, num_knots=7, refined_end_intervals=1,
                                       lift_off_pitch_rate=True))  # fmt: skip
    symbolic = SymbolicStep(tr)
    assert {"quat", "quat_hb", "interval", "interval_hb"} <= set(symbolic.functions)
    for name in ("impact", "quat", "quat_hb", "interval", "interval_hb", "average_yaw"):
        function = symbolic.functions[name]
        bindings = [
            b
            for b in _python_bindings(tr)
            if symbolic.function_for(b.evaluator().get_description()) is function
        ]
        assert bindings, name
        _check_twin(tr, symbolic, function, bindings)
    short = [
        b.evaluator().get_description()
        for b in _python_bindings(tr)
        if symbolic.function_for(b.evaluator().get_description()).name() == "quat_hb"
    ]
    assert short == ["quat0", "quat5"]


def test_swing_pitch_rate_row_has_its_twin():
    """The knot function with the swing-foot pitch-rate row (``swing_pitch_rate``)."""
    tr = StepTranscription(GaitProblem(collocation=HS,
                                       speed_mps=0.5, num_knots=7, refined_end_intervals=1,
                                       swing_pitch_rate=True))  # fmt: skip
    symbolic = SymbolicStep(tr)
    function = symbolic.functions["knot"]
    bindings = [b for b in _python_bindings(tr)
                if symbolic.function_for(b.evaluator().get_description()) is function]  # fmt: skip
    _check_twin(tr, symbolic, function, bindings)


def _check_twin(tr, symbolic, function, bindings) -> None:
    rng = np.random.default_rng(7)
    x = _normalize_quaternions(tr, rng.uniform(-1.0, 1.0, tr.prog.num_vars()))
    name = function.name()
    local = ca.SX.sym("x", function.size1_in(0))
    y = function(local)
    with_jacobian = ca.Function("with_jacobian", [local], [y, ca.jacobian(y, local)])
    assert bindings
    for binding in bindings:
        description = binding.evaluator().get_description()
        xi = x[tr.prog.FindDecisionVariableIndices(binding.variables())]
        y = binding.evaluator().Eval(InitializeAutoDiff(xi).ravel())
        value, jacobian = ExtractValue(y).ravel(), ExtractGradient(y)
        sym_value, sym_jacobian = (np.asarray(r) for r in with_jacobian(xi))
        if name == "posture":  # the Drake cost includes its Simpson weight
            weight = tr.posture_weights[int(description.removeprefix("posture"))]
            sym_value, sym_jacobian = weight * sym_value, weight * sym_jacobian
        _assert_close(sym_value, value, f"{description} value")
        _assert_close(sym_jacobian, jacobian, f"{description} Jacobian")


# --- (b) the two NLP interfaces at the initial guess --------------------------------------------
def test_exact_nlp_equals_drake_nlp_at_the_initial_guess(tr, nlps, guess):
    """Constraints, objective, gradient and dense Jacobian agree row for row."""
    _assert_same_nlp(tr, *nlps, guess)


def _assert_same_nlp(tr, exact, reference, guess) -> None:
    n, m = tr.prog.num_vars(), reference.num_constraints
    assert exact.num_constraints == m
    _assert_close(exact.constraints(guess), reference.constraints(guess), "constraints")
    _assert_close(exact.objective(guess), reference.objective(guess), "objective")
    _assert_close(exact.gradient(guess), reference.gradient(guess), "gradient")
    J_exact = _dense(*exact.jacobianstructure(), exact.jacobian(guess), (m, n))
    J_reference = _dense(*reference.jacobianstructure(), reference.jacobian(guess), (m, n))
    _assert_close(J_exact, J_reference, "constraint Jacobian")


# --- (c) the exact Hessian of the Lagrangian ----------------------------------------------------
def _lagrangian_gradient(reference: ProgramNlp, x, lagrange, obj_factor) -> np.ndarray:
    """``obj_factor grad f + J^T lambda`` from the Drake evaluators."""
    rows, cols = reference.jacobianstructure()
    J = sp.coo_matrix((reference.jacobian(x), (rows, cols)),
                      shape=(reference.num_constraints, len(x)))  # fmt: skip
    return obj_factor * reference.gradient(x) + J.T @ lagrange


@pytest.mark.parametrize("point", ["guess", "perturbed"])
def test_exact_hessian_matches_finite_differences_of_the_lagrangian_gradient(
    tr, nlps, guess, point
):
    """``H d`` equals the central difference of the Drake-side Lagrangian gradient along d."""
    exact, reference = nlps
    n = tr.prog.num_vars()
    rng = np.random.default_rng(3)
    x = guess
    if point == "perturbed":
        x = _normalize_quaternions(tr, guess + rng.normal(scale=0.05, size=n))
    lagrange = rng.normal(size=reference.num_constraints)
    obj_factor = 0.7
    rows, cols = exact.hessianstructure()
    assert np.all(rows >= cols), "the Hessian structure is the lower triangle"
    lower = _dense(rows, cols, exact.hessian(x, lagrange, obj_factor), (n, n))
    H = lower + lower.T - np.diag(np.diag(lower))
    for k in range(3):
        d = rng.normal(size=n)
        numeric = (_lagrangian_gradient(reference, x + HESSIAN_STEP * d, lagrange, obj_factor)
                   - _lagrangian_gradient(reference, x - HESSIAN_STEP * d, lagrange, obj_factor)
                   ) / (2 * HESSIAN_STEP)  # fmt: skip
        exact_product = H @ d
        scale = np.abs(numeric).max()
        np.testing.assert_allclose(exact_product, numeric, rtol=0,
                                   atol=HESSIAN_TOLERANCE * scale,
                                   err_msg=f"H d, direction {k}")  # fmt: skip


def test_compiled_functions_equal_the_virtual_machine_and_are_cached(symbolic, tmp_path):
    """gcc-compiled twins give the virtual machine's values; a second call loads them from
    the cache without compiling (no new file)."""
    quat = symbolic.functions["quat"]
    kinds = ("value", "jacobian", "hessian")
    vm = function_set(quat, kinds, compiled=False)
    compiled = function_set(quat, kinds, compiled=True, cache_dir=tmp_path)
    rng = np.random.default_rng(3)
    point = rng.uniform(-1.0, 1.0, quat.size1_in(0))
    weights = rng.uniform(-1.0, 1.0, quat.size1_out(0))
    for v, c in zip(vm, compiled, strict=True):
        args = [point] if v.n_in() == 1 else [point, weights]
        np.testing.assert_allclose(np.array(c(*args)), np.array(v(*args)), rtol=1e-12,
                                   atol=1e-12)  # fmt: skip
    files = sorted(p.name for p in tmp_path.rglob("*.so"))
    assert len(files) == 3
    function_set(quat, kinds, compiled=True, cache_dir=tmp_path)
    assert sorted(p.name for p in tmp_path.rglob("*.so")) == files


# --- (d) Lobatto collocation: the same three checks on its own transcription -------------------
@pytest.fixture(scope="module")
def lobatto():
    """A 7-knot Lobatto transcription on the graded mesh (two interval lengths), its twins,
    both NLP interfaces and the clipped standing guess."""
    tr = StepTranscription(GaitProblem(speed_mps=0.5, num_knots=7, refined_end_intervals=1,
                                       collocation="lobatto"))  # fmt: skip
    symbolic = SymbolicStep(tr)
    exact, reference = ExactProgramNlp(tr.prog, symbolic), ProgramNlp(tr.prog, tr.jacobians)
    guess = np.clip(standing_guess(tr), reference.lower, reference.upper)
    return tr, symbolic, exact, reference, guess


def test_lobatto_functions_match_their_drake_evaluators(lobatto):
    """Every Lobatto binding (the nodes' dynamics, their quaternions and the task
    configurations' per interval length and phase, the task rows, ...) has a twin that equals
    its evaluator."""
    tr, symbolic, *_ = lobatto
    assert {"node", "phase", "lquat_0", "lquat_1", "lquat_hb_0", "lquat_hb_1", "pquat_0",
            "pquat_hb_6"} <= set(symbolic.functions)  # fmt: skip
    assert not {"mid", "interval"} & set(symbolic.functions) and len(tr.vars.gam) == 0
    bindings = _python_bindings(tr)
    used = {symbolic.function_for(b.evaluator().get_description()).name() for b in bindings}
    assert used == set(symbolic.functions)
    for name, function in symbolic.functions.items():
        mine = [b for b in bindings
                if symbolic.function_for(b.evaluator().get_description()) is function]  # fmt: skip
        assert mine, name
        _check_twin(tr, symbolic, function, mine)


def test_lobatto_exact_nlp_equals_drake_nlp_and_its_hessian_the_differences(lobatto):
    tr, _, exact, reference, guess = lobatto
    _assert_same_nlp(tr, exact, reference, guess)
    n, m = tr.prog.num_vars(), reference.num_constraints
    rng = np.random.default_rng(5)
    x = _normalize_quaternions(tr, guess + rng.normal(scale=0.05, size=n))
    lagrange = rng.normal(size=m)
    lower = _dense(*exact.hessianstructure(), exact.hessian(x, lagrange, 0.7), (n, n))
    H = lower + lower.T - np.diag(np.diag(lower))
    d = rng.normal(size=n)
    numeric = (_lagrangian_gradient(reference, x + HESSIAN_STEP * d, lagrange, 0.7)
               - _lagrangian_gradient(reference, x - HESSIAN_STEP * d, lagrange, 0.7)
               ) / (2 * HESSIAN_STEP)  # fmt: skip
    np.testing.assert_allclose(H @ d, numeric, rtol=0,
                               atol=HESSIAN_TOLERANCE * np.abs(numeric).max())  # fmt: skip
