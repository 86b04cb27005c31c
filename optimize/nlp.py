"""IPOPT with the MUMPS linear solver (through cyipopt) on a Drake ``MathematicalProgram``.

Drake's own IPOPT build factors the KKT systems of the step transcription with SPRAL, an
order of magnitude slower than MUMPS on them (docs/benchmarks.md). This module hands the
program to the IPOPT of ``cyipopt``:

* bounding-box constraints become variable bounds;
* linear constraints keep their constant, sparse Jacobians;
* quadratic constraints and costs use their closed-form gradients;
* every other constraint or cost is evaluated by its Drake evaluator, with AutoDiffXd for
  derivatives, on the Jacobian pattern it declares (``SetGradientSparsityPattern``) or dense
  over its variables; a constraint may instead come with its own function giving values and
  Jacobian (``jacobians``, by the binding's description).

The Hessian of the Lagrangian is IPOPT's limited-memory (L-BFGS) approximation, as in
Drake's IPOPT.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import cyipopt
import numpy as np
from pydrake.autodiffutils import ExtractGradient, ExtractValue, InitializeAutoDiff
from pydrake.solvers import (
    BoundingBoxConstraint,
    LinearConstraint,
    LinearEqualityConstraint,
    MathematicalProgram,
    QuadraticConstraint,
    QuadraticCost,
)

SUCCESS_STATUSES = {0: "solved", 1: "solved to the acceptable level"}


@dataclass
class NlpResult:
    """The outcome of one IPOPT run."""

    x: np.ndarray
    success: bool
    status: int
    """IPOPT's ApplicationReturnStatus (0 solved, 1 acceptable, negative: failures)."""
    message: str
    iterations: int
    wall_time_s: float
    evaluation_time_s: float
    """Wall time spent evaluating costs, constraints and their derivatives, s."""
    multipliers: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
    """IPOPT's final constraint, lower-bound and upper-bound multipliers, for a primal-dual
    warm start of the same program (``solve_ipopt(..., multipliers=...)``)."""


@dataclass
class _Block:
    """One constraint binding: its rows, variable indices and Jacobian pattern."""

    evaluator: object
    row: int
    rows: int
    index: np.ndarray
    offset: int
    pattern: tuple[np.ndarray, np.ndarray]
    kind: str
    """``linear``, ``quadratic`` or ``generic``."""
    matrices: tuple = ()
    """``(A,)`` of a linear constraint, ``(Q, b)`` of a quadratic one (constant)."""
    jacobian: object = None
    """``f(x) -> (values, dense Jacobian)`` replacing AutoDiff of a generic constraint."""


class ProgramNlp:
    """The cyipopt problem interface of a ``MathematicalProgram`` (see module docstring)."""

    def __init__(self, prog: MathematicalProgram, jacobians: dict | None = None) -> None:
        self.prog = prog
        jacobians = jacobians or {}
        n = prog.num_vars()
        self.lower, self.upper = np.full(n, -np.inf), np.full(n, np.inf)
        self.blocks: list[_Block] = []
        rows, cols, lower, upper = [], [], [], []
        row = offset = 0
        for binding in prog.GetAllConstraints():
            evaluator = binding.evaluator()
            index = np.asarray(prog.FindDecisionVariableIndices(binding.variables()))
            if isinstance(evaluator, BoundingBoxConstraint):
                self.lower[index] = np.maximum(self.lower[index], evaluator.lower_bound())
                self.upper[index] = np.minimum(self.upper[index], evaluator.upper_bound())
                continue
            pattern, kind = self._pattern(evaluator, len(index))
            matrices = {"linear": lambda e: (e.GetDenseA(),),
                        "quadratic": lambda e: ((e.Q() + e.Q().T) / 2, e.b()),
                        "generic": lambda e: ()}[kind](evaluator)  # fmt: skip
            block = _Block(evaluator, row, evaluator.num_constraints(), index, offset, pattern,
                           kind, matrices, jacobians.get(evaluator.get_description()))  # fmt: skip
            self.blocks.append(block)
            rows.append(row + pattern[0])
            cols.append(index[pattern[1]])
            lower.append(evaluator.lower_bound())
            upper.append(evaluator.upper_bound())
            row += block.rows
            offset += len(pattern[0])
        self.num_constraints, self.num_nonzeros = row, offset
        self._rows = np.concatenate(rows).astype(np.int64)
        self._cols = np.concatenate(cols).astype(np.int64)
        self.constraint_lower, self.constraint_upper = np.concatenate(lower), np.concatenate(upper)
        self.costs = []
        """(evaluator, variable indices, (Q, b, c) of a quadratic cost or None)."""
        for binding in prog.GetAllCosts():
            e = binding.evaluator()
            index = np.asarray(prog.FindDecisionVariableIndices(binding.variables()))
            quadratic = None
            if isinstance(e, QuadraticCost):
                quadratic = ((e.Q() + e.Q().T) / 2, e.b(), e.c())
            self.costs.append((e, index, quadratic))
        self.iterations = 0
        self.evaluation_time_s = 0.0
        self._cached_x: np.ndarray | None = None
        self._cached_values: np.ndarray | None = None

    @staticmethod
    def _pattern(evaluator, num_vars: int) -> tuple[tuple[np.ndarray, np.ndarray], str]:
        m = evaluator.num_constraints()
        if isinstance(evaluator, LinearConstraint | LinearEqualityConstraint):
            A = evaluator.GetDenseA()
            return np.nonzero(A), "linear"
        kind = "quadratic" if isinstance(evaluator, QuadraticConstraint) else "generic"
        declared = evaluator.gradient_sparsity_pattern()
        if declared is not None and kind == "generic":
            pairs = np.asarray(declared, dtype=np.int64).reshape(-1, 2)
            return (pairs[:, 0], pairs[:, 1]), kind
        i, j = np.divmod(np.arange(m * num_vars), num_vars)
        return (i, j), kind

    # --- cyipopt interface ---------------------------------------------------------------------
    def objective(self, x: np.ndarray) -> float:
        start = time.perf_counter()
        total = 0.0
        for evaluator, index, quadratic in self.costs:
            xi = x[index]
            if quadratic is not None:
                Q, lin, constant = quadratic
                total += 0.5 * xi @ Q @ xi + lin @ xi + constant
            else:
                total += float(evaluator.Eval(xi)[0])
        self.evaluation_time_s += time.perf_counter() - start
        return total

    def gradient(self, x: np.ndarray) -> np.ndarray:
        start = time.perf_counter()
        g = np.zeros(len(x))
        for evaluator, index, quadratic in self.costs:
            xi = x[index]
            if quadratic is not None:
                g[index] += quadratic[0] @ xi + quadratic[1]
            else:
                g[index] += ExtractGradient(evaluator.Eval(InitializeAutoDiff(xi).ravel()))[0]
        self.evaluation_time_s += time.perf_counter() - start
        return g

    def constraints(self, x: np.ndarray) -> np.ndarray:
        if self._cached_x is not None and np.array_equal(x, self._cached_x):
            return self._cached_values.copy()
        start = time.perf_counter()
        c = np.empty(self.num_constraints)
        for b in self.blocks:
            xi = x[b.index]
            if b.kind == "linear":
                value = b.matrices[0] @ xi
            elif b.kind == "quadratic":
                Q, lin = b.matrices
                value = [0.5 * xi @ Q @ xi + lin @ xi]
            else:
                value = b.evaluator.Eval(xi)
            c[b.row : b.row + b.rows] = value
        self.evaluation_time_s += time.perf_counter() - start
        return c

    def jacobianstructure(self) -> tuple[np.ndarray, np.ndarray]:
        return self._rows, self._cols

    def jacobian(self, x: np.ndarray) -> np.ndarray:
        start = time.perf_counter()
        values = np.empty(self.num_nonzeros)
        c = np.empty(self.num_constraints)
        for b in self.blocks:
            xi = x[b.index]
            i, j = b.pattern
            if b.kind == "linear":
                (A,) = b.matrices
                values[b.offset : b.offset + len(i)] = A[i, j]
                c[b.row : b.row + b.rows] = A @ xi
                continue
            if b.kind == "quadratic":
                Q, lin = b.matrices
                G = (Q @ xi + lin).reshape(1, -1)
                value = [0.5 * xi @ Q @ xi + lin @ xi]
            elif b.jacobian is not None:
                value, G = b.jacobian(xi)
            else:
                y = b.evaluator.Eval(InitializeAutoDiff(xi).ravel())
                G, value = ExtractGradient(y), ExtractValue(y).ravel()
            values[b.offset : b.offset + len(i)] = G[i, j]
            c[b.row : b.row + b.rows] = value
        self._cached_x, self._cached_values = x.copy(), c
        self.evaluation_time_s += time.perf_counter() - start
        return values

    def intermediate(self, alg_mod, iter_count, *args) -> bool:
        self.iterations = int(iter_count)
        return True


def num_nlp_constraints(prog: MathematicalProgram) -> int:
    """Rows of the constraint vector IPOPT sees (every constraint but the bounding boxes,
    which become variable bounds): the length of ``NlpResult.multipliers[0]``."""
    return sum(b.evaluator().num_constraints() for b in prog.GetAllConstraints()
               if not isinstance(b.evaluator(), BoundingBoxConstraint))  # fmt: skip


def solve_ipopt(
    prog: MathematicalProgram,
    x0: np.ndarray,
    options: dict,
    jacobians: dict | None = None,
    multipliers: tuple | None = None,
    nlp: ProgramNlp | None = None,
) -> NlpResult:
    """Run IPOPT (MUMPS) from ``x0`` with IPOPT ``options``; ``jacobians`` as in
    :class:`ProgramNlp`. ``multipliers`` (an earlier :attr:`NlpResult.multipliers` of a
    program with the same constraints) start the duals; IPOPT uses them only with
    ``warm_start_init_point`` set. ``nlp``: the problem interface to use instead of a
    :class:`ProgramNlp` of ``prog``; one with a ``hessian`` method gets the exact-Hessian
    mode, else IPOPT's limited-memory (L-BFGS) approximation."""
    nlp = nlp if nlp is not None else ProgramNlp(prog, jacobians)
    exact = hasattr(nlp, "hessian")
    problem = cyipopt.Problem(
        n=prog.num_vars(), m=nlp.num_constraints, problem_obj=nlp, lb=nlp.lower, ub=nlp.upper,
        cl=nlp.constraint_lower, cu=nlp.constraint_upper,
    )  # fmt: skip
    problem.add_option("sb", "yes")  # no IPOPT banner on stdout (it would break --json output)
    problem.add_option("hessian_approximation", "exact" if exact else "limited-memory")
    problem.add_option("linear_solver", "mumps")
    for key, value in options.items():
        problem.add_option(key, value)
    start = time.perf_counter()
    lagrange, zl, zu = multipliers if multipliers is not None else ([], [], [])
    x, info = problem.solve(np.clip(x0, nlp.lower, nlp.upper), lagrange=lagrange, zl=zl, zu=zu)
    wall = time.perf_counter() - start
    status = int(info["status"])
    message = info["status_msg"]
    message = message.decode() if isinstance(message, bytes) else str(message)
    return NlpResult(x=np.asarray(x), success=status in SUCCESS_STATUSES, status=status,
                     message=message, iterations=nlp.iterations, wall_time_s=wall,
                     evaluation_time_s=nlp.evaluation_time_s,
                     multipliers=(np.asarray(info["mult_g"]), np.asarray(info["mult_x_L"]),
                                  np.asarray(info["mult_x_U"])))  # fmt: skip
