"""IPOPT with the exact Hessian of the Lagrangian on the step program (cyipopt, MUMPS).

The Drake ``MathematicalProgram`` of :class:`optimize.dircon.StepTranscription` stays the one
definition of the problem (:class:`optimize.nlp.ProgramNlp` reads its bounds, linear and
quadratic constraints and costs, and its row order); each Python-function constraint or cost
is evaluated instead by its CasADi twin (:class:`optimize.symbolic.SymbolicStep`, found by the
binding's description), which also gives its sparse Jacobian and the sparse Hessian of its
multiplier-weighted sum. Every repeated function (16 knots, 15 midpoints, ...) is evaluated
for all its instances in one ``map`` call, and the pieces are scattered into IPOPT's sparse
arrays through index arrays built once.

Rows are :class:`~optimize.nlp.ProgramNlp`'s, so multipliers carry over between this and the
limited-memory mode for primal-dual warm starts.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np
import scipy.sparse as sp

from optimize.nlp import ProgramNlp
from optimize.symbolic import SymbolicStep


@dataclass
class _Group:
    """All bindings of one symbolic function."""

    value: ca.Function
    jacobian: ca.Function
    hessian: ca.Function
    index: np.ndarray
    """(instances, local variables) decision-variable indices."""
    rows: np.ndarray | None
    """(instances, rows) constraint rows; None for a cost."""
    weights: np.ndarray | None = None
    """Per-instance cost weights (for a cost group)."""
    jac_offsets: np.ndarray | None = None
    """Where the instances' Jacobian nonzeros go in IPOPT's Jacobian array."""


DERIVATIVES = ("value", "jacobian", "gradient", "hessian")
"""What :func:`derived` makes of a function of one vector: itself, its Jacobian, the gradient
of a scalar, and the lower triangle of the Hessian of ``weights' f(x)`` (inputs x, weights)."""

DERIVATION_REVISION = 1
"""Part of every compiled function's cache key; raise it when :func:`derived` changes."""


def derived(function: ca.Function, kind: str) -> ca.Function:
    """``function`` (of one input vector) or one of its derivatives (:data:`DERIVATIVES`)."""
    if kind == "value":
        return function
    name = derived_name(function, kind)
    x = ca.SX.sym("x", function.size1_in(0))
    y = function(x)
    if kind == "jacobian":
        return ca.Function(name, [x], [ca.jacobian(y, x)])
    if kind == "gradient":
        return ca.Function(name, [x], [ca.gradient(y, x)])
    w = ca.SX.sym("w", y.size1())
    return ca.Function(name, [x, w], [ca.tril(ca.hessian(ca.dot(w, y), x)[0])])


COMPILE_CACHE_DIR = Path(os.environ.get("GAITLIB_CACHE", Path.home() / ".cache" / "gaitlib"))
"""Where compiled CasADi functions are kept (``$GAITLIB_CACHE``, else ``~/.cache/gaitlib``)."""


def function_set(
    function: ca.Function,
    kinds: tuple[str, ...],
    *,
    compiled: bool,
    flags: str = "-O1",
    cache_dir: Path | None = None,
) -> list[ca.Function]:
    """``function``'s derivatives of the given kinds, in CasADi's virtual machine or as C
    compiled by ``gcc`` and loaded back.

    Compiled functions are cached on disk, keyed by the SHA-256 of ``function``'s own
    serialized graph, the kind, the compiler flags and :data:`DERIVATION_REVISION`: a later
    process with the same transcription loads them without building or generating anything.
    The compilations of a call run in parallel, one per core.
    """
    if not compiled:
        return [derived(function, kind) for kind in kinds]
    folder = (cache_dir or COMPILE_CACHE_DIR) / f"casadi-{ca.__version__}"
    folder.mkdir(parents=True, exist_ok=True)
    graph = function.serialize().encode()
    libraries, jobs = [], []
    with tempfile.TemporaryDirectory(dir=folder) as scratch:
        for kind in kinds:
            key = graph + f"|{kind}|{flags}|{DERIVATION_REVISION}".encode()
            digest = hashlib.sha256(key).hexdigest()[:20]
            library = folder / f"{function.name()}-{kind}-{digest}.so"
            libraries.append(library)
            if library.exists():
                continue
            target = derived(function, kind)
            source = Path(scratch) / f"{target.name()}.c"
            generator = ca.CodeGenerator(source.name, {"with_header": False})
            generator.add(target)
            generator.generate(f"{scratch}/")
            jobs.append((source, library))
        running: list = []
        for source, library in jobs:
            while len(running) >= (os.cpu_count() or 1):
                _finish_compile(*running.pop(0))
            partial = library.with_suffix(f".{os.getpid()}.tmp")
            command = ["gcc", "-shared", "-fPIC", flags, str(source), "-o", str(partial)]
            running.append((subprocess.Popen(command), partial, library))
        for job in running:
            _finish_compile(*job)
    return [ca.external(derived_name(function, kind), str(library))
            for kind, library in zip(kinds, libraries, strict=True)]  # fmt: skip


def derived_name(function: ca.Function, kind: str) -> str:
    """The name :func:`derived` gives ``function``'s derivative of this kind."""
    suffixes = {"value": "", "jacobian": "_jac", "gradient": "_grad", "hessian": "_hess"}
    if kind not in suffixes:
        raise ValueError(f"unknown derivative {kind!r}; expected one of {DERIVATIVES}")
    return function.name() + suffixes[kind]


def _finish_compile(process, partial: Path, library: Path) -> None:
    if process.wait() != 0:
        raise RuntimeError(f"gcc failed to compile {library.name}")
    os.replace(partial, library)  # atomic: another process may load it at once


def _lower_pairs(rows, cols):
    """(row, col) with row >= col."""
    return np.maximum(rows, cols), np.minimum(rows, cols)


class ExactProgramNlp(ProgramNlp):
    """The cyipopt problem of a step transcription with exact second derivatives.

    Args:
        prog: the transcription's program.
        symbolic: the CasADi functions of its Python-function bindings.
    """

    def __init__(self, prog, symbolic: SymbolicStep, *, compiled: bool = False) -> None:
        super().__init__(prog)
        self._compiled = compiled
        n = prog.num_vars()
        members: dict[str, list] = {}
        fixed_rows, fixed_cols, fixed_blocks = [], [], []
        for b in self.blocks:
            if b.kind == "generic":
                function = symbolic.function_for(b.evaluator.get_description())
                members.setdefault(function.name(), []).append(b)
            else:
                fixed_blocks.append(b)
                fixed_rows.append(b.row + b.pattern[0])
                fixed_cols.append(b.index[b.pattern[1]])
        self._fixed = fixed_blocks
        self.groups: list[_Group] = []
        jac_rows, jac_cols = list(fixed_rows), list(fixed_cols)
        offset = sum(len(r) for r in fixed_rows)
        for name, blocks in members.items():
            value, jac, hess = function_set(symbolic.functions[name],
                                            ("value", "jacobian", "hessian"),
                                            compiled=compiled)  # fmt: skip
            index = np.array([b.index for b in blocks])
            rows = np.array([b.row + np.arange(b.rows) for b in blocks])
            group = _Group(value.map(len(blocks)), jac.map(len(blocks)),
                           hess.map(len(blocks)), index, rows)  # fmt: skip
            r, c = jac.sparsity_out(0).get_triplet()
            r, c = np.asarray(r), np.asarray(c)
            jac_rows.append((rows[:, r]).ravel())
            jac_cols.append((index[:, c]).ravel())
            group.jac_offsets = offset + np.arange(len(blocks) * len(r))
            offset += len(blocks) * len(r)
            self.groups.append(group)
        self._fixed_evaluation(n, sum(len(r) for r in fixed_rows))
        self._rows = np.concatenate(jac_rows).astype(np.int64)
        self._cols = np.concatenate(jac_cols).astype(np.int64)
        self.num_nonzeros = offset
        self._add_cost_groups(symbolic)
        self._hessian_pattern(n)

    def _fixed_evaluation(self, n: int, nonzeros: int) -> None:
        """The linear rows as one sparse matrix with their constant Jacobian values, and the
        quadratic rows (one each: the friction cones) stacked by size, evaluated at once."""
        lin_rows, lin_cols, lin_values = [], [], []
        self._fixed_jacobian = np.zeros(nonzeros)
        quadratic: dict[int, list] = {}
        offset = 0
        for b in self._fixed:
            i, j = b.pattern
            if b.kind == "linear":
                values = b.matrices[0][i, j]
                self._fixed_jacobian[offset : offset + len(i)] = values
                lin_rows.append(b.row + i)
                lin_cols.append(b.index[j])
                lin_values.append(values)
            else:  # one row, its Jacobian dense in its variables
                quadratic.setdefault(len(b.index), []).append((b, offset))
            offset += len(i)
        rows = np.concatenate(lin_rows) if lin_rows else np.zeros(0, dtype=np.int64)
        self._linear_rows = np.unique(rows)
        local = np.searchsorted(self._linear_rows, rows)
        self._linear = sp.csr_matrix(
            (np.concatenate(lin_values) if lin_values else np.zeros(0),
             (local, np.concatenate(lin_cols) if lin_cols else rows)),
            shape=(len(self._linear_rows), n),
        )  # fmt: skip
        self._quadratic_rows = []
        for size, members in quadratic.items():
            blocks = [b for b, _ in members]
            Q = np.array([b.matrices[0] for b in blocks])
            self._quadratic_rows.append({
                "index": np.array([b.index for b in blocks]), "Q": Q,
                "lin": np.array([b.matrices[1] for b in blocks]),
                "rows": np.array([b.row for b in blocks]),
                "jac": np.array([o + np.arange(size) for _, o in members]),
                "tril": np.nonzero(np.tril(np.abs(Q).sum(axis=0))),
            })  # fmt: skip

    def _add_cost_groups(self, symbolic: SymbolicStep) -> None:
        """Quadratic costs keep their matrices; the others are weighted symbolic costs."""
        quadratic, generic = [], []
        for evaluator, index, q in self.costs:
            if q is not None:
                quadratic.append((index, q))
            else:
                generic.append((evaluator, index))
        self._quadratic_costs = quadratic
        self._quadratic_cost_lower = [Q[np.nonzero(np.tril(Q))] for _, (Q, _, _) in quadratic]
        """Each quadratic cost's lower-triangle nonzeros, in :meth:`_hessian_pattern`'s order."""
        self.cost_group = None
        if not generic:
            return
        tr_weights = symbolic.tr.posture_weights
        names = [b.evaluator().get_description() for b in symbolic.tr.posture_costs]
        weight_of = dict(zip(names, tr_weights, strict=True))
        for evaluator, _ in generic:
            if evaluator.get_description() not in weight_of:
                raise KeyError(f"no symbolic form for cost {evaluator.get_description()!r}")
        value, grad, hess = function_set(symbolic.functions["posture"],
                                         ("value", "gradient", "hessian"),
                                         compiled=self._compiled)  # fmt: skip
        index = np.array([i for _, i in generic])
        self.cost_group = _Group(value.map(len(generic)), grad.map(len(generic)),
                                 hess.map(len(generic)), index, None,
                                 weights=np.array([weight_of[e.get_description()]
                                                   for e, _ in generic]))  # fmt: skip

    def _hessian_pattern(self, n: int) -> None:
        """The union of every piece's lower-triangle pattern, and where each piece's
        nonzeros land in it."""
        rows, cols, pieces = [], [], []

        def add(r, c):
            r, c = _lower_pairs(np.asarray(r, dtype=np.int64), np.asarray(c, dtype=np.int64))
            pieces.append(len(r))
            rows.append(r)
            cols.append(c)

        for index, (Q, _, _) in self._quadratic_costs:
            i, j = np.nonzero(np.tril(Q))
            add(index[i], index[j])
        for group in self._quadratic_rows:
            i, j = group["tril"]
            add(group["index"][:, i].ravel(), group["index"][:, j].ravel())
        for group in self._symbolic_groups():
            r, c = group.hessian.sparsity_out(0).get_triplet()
            # the mapped output is the instances' blocks side by side: columns c + i * n_local
            nloc = group.index.shape[1]
            r, c = np.asarray(r), np.asarray(c)
            add(group.index[c // nloc, r], group.index[c // nloc, c % nloc])
        rows, cols = np.concatenate(rows), np.concatenate(cols)
        keys, positions = np.unique(rows * n + cols, return_inverse=True)
        self._hess_rows, self._hess_cols = keys // n, keys % n
        self._hess_positions = positions
        self._hess_pieces = np.cumsum([0, *pieces])

    def _symbolic_groups(self) -> list[_Group]:
        return [*self.groups, *([self.cost_group] if self.cost_group is not None else [])]

    # --- cyipopt interface -----------------------------------------------------------------
    def _local(self, group: _Group, x: np.ndarray) -> np.ndarray:
        return x[group.index].T  # (local variables, instances), column per instance

    def objective(self, x: np.ndarray) -> float:
        start = time.perf_counter()
        total = 0.0
        for index, (Q, lin, constant) in self._quadratic_costs:
            xi = x[index]
            total += 0.5 * xi @ Q @ xi + lin @ xi + constant
        g = self.cost_group
        if g is not None:
            total += float(np.asarray(g.value(self._local(g, x))).ravel() @ g.weights)
        self.evaluation_time_s += time.perf_counter() - start
        return total

    def gradient(self, x: np.ndarray) -> np.ndarray:
        start = time.perf_counter()
        out = np.zeros(len(x))
        for index, (Q, lin, _) in self._quadratic_costs:
            out[index] += Q @ x[index] + lin
        g = self.cost_group
        if g is not None:
            grads = np.asarray(g.jacobian(self._local(g, x))) * g.weights  # (local, instances)
            np.add.at(out, g.index.T, grads)
        self.evaluation_time_s += time.perf_counter() - start
        return out

    def constraints(self, x: np.ndarray) -> np.ndarray:
        start = time.perf_counter()
        c = np.empty(self.num_constraints)
        c[self._linear_rows] = self._linear @ x
        for group in self._quadratic_rows:
            xi = x[group["index"]]
            c[group["rows"]] = (0.5 * np.einsum("bi,bij,bj->b", xi, group["Q"], xi)
                                + np.einsum("bi,bi->b", group["lin"], xi))  # fmt: skip
        for group in self.groups:
            values = np.asarray(group.value(self._local(group, x)))  # (rows, instances)
            c[group.rows] = values.T
        self.evaluation_time_s += time.perf_counter() - start
        return c

    def jacobian(self, x: np.ndarray) -> np.ndarray:
        start = time.perf_counter()
        values = np.empty(self.num_nonzeros)
        values[: len(self._fixed_jacobian)] = self._fixed_jacobian
        for group in self._quadratic_rows:
            xi = x[group["index"]]
            values[group["jac"]] = np.einsum("bij,bj->bi", group["Q"], xi) + group["lin"]
        for group in self.groups:
            # the mapped Jacobian's nonzeros: instance by instance, each in column order
            values[group.jac_offsets] = group.jacobian(self._local(group, x)).nonzeros()
        self.evaluation_time_s += time.perf_counter() - start
        return values

    def hessianstructure(self) -> tuple[np.ndarray, np.ndarray]:
        return self._hess_rows, self._hess_cols

    def hessian(self, x: np.ndarray, lagrange: np.ndarray, obj_factor: float) -> np.ndarray:
        start = time.perf_counter()
        parts = [obj_factor * values for values in self._quadratic_cost_lower]
        for group in self._quadratic_rows:
            i, j = group["tril"]
            parts.append((lagrange[group["rows"], None] * group["Q"][:, i, j]).ravel())
        for group in self.groups:
            weights = lagrange[group.rows].T  # (rows, instances)
            parts.append(np.asarray(group.hessian(self._local(group, x), weights).nonzeros()))
        g = self.cost_group
        if g is not None:
            weights = (obj_factor * g.weights).reshape(1, -1)
            parts.append(np.asarray(g.hessian(self._local(g, x), weights).nonzeros()))
        values = np.bincount(self._hess_positions, weights=np.concatenate(parts),
                             minlength=len(self._hess_rows))  # fmt: skip
        self.evaluation_time_s += time.perf_counter() - start
        return values
