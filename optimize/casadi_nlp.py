"""The step program with the exact Hessian of its Lagrangian: CasADi's IPOPT with MUMPS.

The Drake ``MathematicalProgram`` of :class:`optimize.dircon.StepTranscription` stays the one
definition of the problem: its bounding boxes become variable bounds, its linear and
quadratic constraints and costs keep their matrices, and each Python-function constraint or
cost is replaced by its CasADi twin (:class:`optimize.symbolic.SymbolicStep`), found by the
binding's description. Constraint rows are in :class:`optimize.nlp.ProgramNlp`'s order, so
multipliers carry over between the two Hessian modes for primal-dual warm starts.

CasADi differentiates the whole program: sparse constraint Jacobian and sparse exact Hessian
of the Lagrangian, from expression graphs evaluated in its virtual machine. Each repeated
function (16 knots, 15 midpoints, ...) is one ``map`` call over its instances.
"""

from __future__ import annotations

import time
from collections import defaultdict

import casadi as ca
import numpy as np
import scipy.sparse as sp
from pydrake.solvers import QuadraticCost

from optimize.dircon import StepTranscription
from optimize.nlp import NlpResult, ProgramNlp
from optimize.symbolic import SymbolicStep

IPOPT_STATUS = {
    "Solve_Succeeded": 0, "Solved_To_Acceptable_Level": 1, "Infeasible_Problem_Detected": 2,
    "Search_Direction_Becomes_Too_Small": 3, "Diverging_Iterates": 4,
    "User_Requested_Stop": 5, "Feasible_Point_Found": 6, "Maximum_Iterations_Exceeded": -1,
    "Restoration_Failed": -2, "Error_In_Step_Computation": -3,
    "Maximum_CpuTime_Exceeded": -4, "Maximum_WallTime_Exceeded": -5,
    "Not_Enough_Degrees_Of_Freedom": -10, "Invalid_Problem_Definition": -11,
    "Invalid_Option": -12, "Invalid_Number_Detected": -13,
}  # fmt: skip
"""IPOPT's ApplicationReturnStatus by the name CasADi reports."""

_EVALUATION_STATS = ("nlp_f", "nlp_g", "nlp_grad_f", "nlp_jac_g", "nlp_hess_l")


def _sparse(matrix) -> ca.DM:
    """A SciPy sparse matrix as a CasADi one (compressed columns, as CasADi stores it)."""
    csc = sp.csc_matrix(matrix)
    csc.sort_indices()
    pattern = ca.Sparsity(csc.shape[0], csc.shape[1], csc.indptr.tolist(), csc.indices.tolist())
    return ca.DM(pattern, csc.data.tolist())


class ExactStepNlp:
    """The transcription's program as one CasADi NLP (see module docstring).

    Args:
        tr: the transcription.
        symbolic: its CasADi functions; built from ``tr`` when None.
    """

    def __init__(self, tr: StepTranscription, symbolic: SymbolicStep | None = None) -> None:
        self.tr = tr
        self.symbolic = symbolic or SymbolicStep(tr)
        program = ProgramNlp(tr.prog)
        self.lower, self.upper = program.lower, program.upper
        self.constraint_lower = program.constraint_lower
        self.constraint_upper = program.constraint_upper
        n, m = tr.prog.num_vars(), program.num_constraints
        x = ca.MX.sym("x", n)
        # linear rows: one sparse matrix; quadratic rows: x' Q_i x / 2 + b_i' x, stacked
        lin_rows, lin_cols, lin_vals = [], [], []
        quad_rows, quad = [], []
        groups: dict[str, list] = defaultdict(list)  # function name -> [(row, index)]
        for b in program.blocks:
            if b.kind == "linear":
                (A,) = b.matrices
                i, j = np.nonzero(A)
                lin_rows.append(b.row + i)
                lin_cols.append(b.index[j])
                lin_vals.append(A[i, j])
            elif b.kind == "quadratic":
                Q, lin = b.matrices
                quad_rows.append(b.row)
                quad.append((b.index, Q, lin))
            else:
                description = b.evaluator.get_description()
                function = self.symbolic.function_for(description)
                groups[function.name()].append((b.row, b.index, b.rows))
        A = sp.csr_matrix((np.concatenate(lin_vals), (np.concatenate(lin_rows),
                           np.concatenate(lin_cols))), shape=(m, n))  # fmt: skip
        pieces, rows = [], []
        if quad:
            pieces.append(self._quadratic_rows(x, quad, n))
            rows.append(np.asarray(quad_rows))
        for name, members in groups.items():
            function = self.symbolic.functions[name]
            index = np.column_stack([idx for _, idx, _ in members])  # local vars x instances
            values = function.map(len(members))(ca.reshape(x[index.T.ravel().tolist()],
                                                           index.shape[0], len(members)))
            pieces.append(ca.reshape(values, -1, 1))
            rows.append(np.concatenate([row + np.arange(k) for row, _, k in members]))
        rows = np.concatenate(rows)
        inject = sp.csr_matrix((np.ones(len(rows)), (rows, np.arange(len(rows)))),
                               shape=(m, len(rows)))  # fmt: skip
        g = _sparse(A) @ x + _sparse(inject) @ ca.vertcat(*pieces)
        self.f = self._cost(x, n)
        self.x, self.g = x, g
        self.num_constraints = m

    @staticmethod
    def _quadratic_rows(x, quad, n) -> ca.MX:
        xs = ca.SX.sym("x", n)
        values = []
        for index, Q, lin in quad:
            xi = xs[index.tolist()]
            values.append(0.5 * ca.bilin(ca.DM(Q), xi, xi) + ca.dot(ca.DM(lin), xi))
        return ca.Function("quadratic", [xs], [ca.vertcat(*values)])(x)

    def _cost(self, x, n) -> ca.MX:
        tr, prog = self.tr, self.tr.prog
        total = 0
        posture_index, posture_weight = [], []
        weights = dict(zip((b.evaluator().get_description() for b in tr.posture_costs),
                           tr.posture_weights, strict=True))  # fmt: skip
        for binding in prog.GetAllCosts():
            e = binding.evaluator()
            index = np.asarray(prog.FindDecisionVariableIndices(binding.variables()))
            if isinstance(e, QuadraticCost):
                Q = sp.coo_matrix((e.Q() + e.Q().T) / 2)
                Q_full = sp.csr_matrix((Q.data, (index[Q.row], index[Q.col])), shape=(n, n))
                b = np.zeros(n)
                b[index] = e.b()
                total = total + 0.5 * ca.bilin(_sparse(Q_full), x, x) + ca.dot(ca.DM(b), x) \
                    + float(e.c())
            else:
                description = e.get_description()
                if description not in weights:
                    raise KeyError(f"no symbolic form for cost {description!r}")
                posture_index.append(index)
                posture_weight.append(weights[description])
        function = self.symbolic.functions["posture"]
        index = np.column_stack(posture_index)
        values = function.map(index.shape[1])(ca.reshape(x[index.T.ravel().tolist()],
                                                         index.shape[0], index.shape[1]))
        return total + ca.dot(ca.DM(posture_weight), ca.reshape(values, -1, 1))

    def solver(self, options: dict) -> ca.Function:
        """CasADi's IPOPT on this program with IPOPT ``options`` (MUMPS, exact Hessian)."""
        ipopt = {"linear_solver": "mumps", "hessian_approximation": "exact", "sb": "yes"}
        ipopt |= options
        return ca.nlpsol("step", "ipopt", {"x": self.x, "f": self.f, "g": self.g},
                         {"ipopt": ipopt, "print_time": False, "expand": True})  # fmt: skip

    def solve(self, x0: np.ndarray, options: dict,
              multipliers: tuple | None = None) -> NlpResult:  # fmt: skip
        """Run IPOPT from ``x0``; ``multipliers`` as in :func:`optimize.nlp.solve_ipopt`."""
        start = time.perf_counter()
        solver = self.solver(options)
        args = {"x0": np.clip(x0, self.lower, self.upper), "lbx": self.lower, "ubx": self.upper,
                "lbg": self.constraint_lower, "ubg": self.constraint_upper}  # fmt: skip
        if multipliers is not None:
            mult_g, mult_x_L, mult_x_U = multipliers
            args["lam_g0"] = mult_g
            args["lam_x0"] = np.asarray(mult_x_U) - np.asarray(mult_x_L)
        result = solver(**args)
        wall = time.perf_counter() - start
        stats = solver.stats()
        name = stats["return_status"]
        status = IPOPT_STATUS.get(name, -100)
        lam_x = np.asarray(result["lam_x"]).ravel()
        evaluation = sum(stats.get(f"t_wall_{k}", 0.0) for k in _EVALUATION_STATS)
        return NlpResult(
            x=np.asarray(result["x"]).ravel(), success=status in (0, 1), status=status,
            message=name, iterations=int(stats["iter_count"]), wall_time_s=wall,
            evaluation_time_s=evaluation,
            multipliers=(np.asarray(result["lam_g"]).ravel(), np.maximum(-lam_x, 0.0),
                         np.maximum(lam_x, 0.0)),
        )  # fmt: skip
