"""The MathematicalProgram -> cyipopt bridge: Jacobians, bounds and a solve with a known optimum."""

import numpy as np
import pytest
from pydrake.autodiffutils import ExtractGradient, ExtractValue, InitializeAutoDiff
from pydrake.solvers import BoundingBoxConstraint, MathematicalProgram

from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription
from optimize.config import GaitProblem
from optimize.dircon import StepTranscription
from optimize.initial_guess import standing_guess
from optimize.nlp import ProgramNlp, solve_ipopt


def _dense_jacobian(nlp: ProgramNlp, x: np.ndarray) -> np.ndarray:
    J = np.zeros((nlp.num_constraints, len(x)))
    rows, cols = nlp.jacobianstructure()
    np.add.at(J, (rows, cols), nlp.jacobian(x))
    return J


def test_constrained_quadratic_has_its_closed_form_optimum():
    # min (x - 3)^2 + (y - 1)^2 + z^2  s.t.  x + y = 2, x^2 + y^2 <= 4 (inactive), z >= 0.5
    # closed form: on x + y = 2 the nearest point to (3, 1) is (2, 0); z = 0.5.
    prog = MathematicalProgram()
    x = prog.NewContinuousVariables(3, "x")
    prog.AddQuadraticCost((x[0] - 3) ** 2 + (x[1] - 1) ** 2)
    prog.AddCost(lambda z: z[0] ** 2, x[2:])
    prog.AddLinearEqualityConstraint(x[0] + x[1] == 2)
    prog.AddConstraint(x[0] ** 2 + x[1] ** 2 <= 4.5)
    prog.AddBoundingBoxConstraint(0.5, 10.0, x[2])
    result = solve_ipopt(prog, np.zeros(3), {"print_level": 0, "tol": 1e-10})
    assert result.success, result.message
    np.testing.assert_allclose(result.x, [2.0, 0.0, 0.5], atol=1e-6)
    assert result.iterations > 0


def test_step_jacobian_matches_finite_differences_on_its_declared_pattern():
    """The sparsity patterns the transcription declares hold every nonzero of its Jacobian."""
    tr = StepTranscription(GaitProblem(collocation=HS, speed_mps=0.3, num_knots=5))
    x = standing_guess(tr)
    x = x + np.random.default_rng(1).normal(scale=1e-3, size=len(x))
    nlp = ProgramNlp(tr.prog, tr.jacobians)
    J = _dense_jacobian(nlp, x)
    step = 1e-6
    numeric = np.empty_like(J)
    for i in range(len(x)):
        e = np.zeros(len(x))
        e[i] = step
        numeric[:, i] = (nlp.constraints(x + e) - nlp.constraints(x - e)) / (2 * step)
    scale = max(1.0, np.abs(numeric).max())
    np.testing.assert_allclose(J, numeric, atol=2e-6 * scale)
    drake_values = np.concatenate([
        tr.prog.EvalBinding(b, x) for b in tr.prog.GetAllConstraints()
        if not isinstance(b.evaluator(), BoundingBoxConstraint)
    ])  # fmt: skip
    np.testing.assert_allclose(nlp.constraints(x), drake_values, rtol=1e-12, atol=1e-12)


def test_closed_form_jacobian_columns_equal_full_autodiff():
    """Knot and midpoint Jacobians (AutoDiff over the state, the linear columns in closed
    form) and the interval tasks' (no AutoDiff) equal AutoDiff over every variable, at a
    random point."""
    tr = StepTranscription(GaitProblem(collocation=HS, speed_mps=0.3, num_knots=5))
    rng = np.random.default_rng(2)
    x = standing_guess(tr) + rng.normal(scale=0.05, size=tr.prog.num_vars())
    bindings = {b.evaluator().get_description(): b for b in tr.prog.GetAllConstraints()}
    assert set(tr.jacobians) == ({f"knot{k}" for k in range(5)} | {f"mid{j}" for j in range(4)}
                                 | {f"interval{j}" for j in range(4)})  # fmt: skip
    for name, jacobian in tr.jacobians.items():
        binding = bindings[name]
        xi = x[tr.prog.FindDecisionVariableIndices(binding.variables())]
        y = binding.evaluator().Eval(InitializeAutoDiff(xi).ravel())
        value, G = jacobian(xi)
        np.testing.assert_allclose(value, ExtractValue(y).ravel(), rtol=0, atol=1e-12)
        np.testing.assert_allclose(G, ExtractGradient(y), rtol=1e-10, atol=1e-10, err_msg=name)


def test_bounds_come_from_the_bounding_boxes():
    tr = StepTranscription(GaitProblem(collocation=HS, speed_mps=0.3, num_knots=5))
    nlp = ProgramNlp(tr.prog)
    index = tr.prog.FindDecisionVariableIndices(tr.vars.u[0])
    assert np.all(nlp.lower[index] >= -1.0) and np.all(nlp.upper[index] <= 1.0)
    toe = tr.model.coords.actuator_names.index("toe_right")
    assert nlp.lower[index[toe]] == nlp.upper[index[toe]] == 0.0
    with pytest.raises(AssertionError):
        np.testing.assert_array_equal(nlp.lower, -np.inf)
