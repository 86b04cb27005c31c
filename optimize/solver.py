"""Solve one step: build the transcription, guess, run IPOPT or SNOPT, extract and validate.

A solver failure is a result (``Gait.status == "failed"`` with the solver's reason), not an
exception.
"""

from __future__ import annotations

import re
import tempfile
import time
from pathlib import Path

import numpy as np
from pydrake.solvers import IpoptSolver, SnoptSolver, SolverOptions

from cassie_model.contact import FOOT_ROWS
from optimize.config import GaitProblem
from optimize.dircon import COST_SCALE, StepTranscription
from optimize.gait import Gait
from optimize.initial_guess import standing_guess
from optimize.validate import DenseTrajectory, validate


def _solver_and_options(problem: GaitProblem, log: Path):
    settings = problem.solver
    options = SolverOptions()
    if settings.name == "ipopt":
        solver = IpoptSolver()
        sid = solver.solver_id()
        for key, value in {
            "tol": settings.tolerance,
            "constr_viol_tol": settings.tolerance,
            "max_iter": settings.max_iterations,
            "mu_strategy": "adaptive",
            # L-BFGS stalls near the optimum ("error in step computation"): stop at points
            # feasible to the tolerance and near-optimal instead.
            "acceptable_tol": 100 * settings.tolerance,
            "acceptable_constr_viol_tol": settings.tolerance,
            "acceptable_iter": 5,
            "spral_scaling": "ruiz",  # SPRAL's default matching scaling is 4x slower here
            "print_level": settings.print_level,
            "output_file": str(log),
            "file_print_level": 3,
        }.items():
            options.SetOption(sid, key, value)
    else:
        solver = SnoptSolver()
        sid = solver.solver_id()
        for key, value in {
            "Major optimality tolerance": settings.tolerance,
            "Major feasibility tolerance": settings.tolerance,
            "Major iterations limit": settings.max_iterations,
            "Iterations limit": 100 * settings.max_iterations,
            "Superbasics limit": 5000,
            # SNOPT's own workspace estimate runs short on this problem (exit 83/84)
            "Total real workspace": 20_000_000,
            "Total integer workspace": 5_000_000,
            "Print file": str(log),
        }.items():
            options.SetOption(sid, key, value)
    if not solver.available() or not solver.enabled():
        raise RuntimeError(f"solver {settings.name} is not available in this Drake build")
    return solver, options


def _iterations(log: Path) -> int:
    """Iteration count from the solver's log (IPOPT summary line or SNOPT major count)."""
    text = log.read_text(errors="replace") if log.exists() else ""
    match = re.search(r"Number of Iterations\.+:\s+(\d+)", text)
    if match:
        return int(match.group(1))
    match = re.search(r"No\. of major iterations\s+(\d+)", text)
    return int(match.group(1)) if match else -1


def guess_from_gait(tr: StepTranscription, gait: Gait) -> np.ndarray:
    """Warm start: the gait resampled at this transcription's knots and midpoints."""
    traj = DenseTrajectory(gait, tr.model)
    times = np.arange(tr.N) * tr.h
    mids = times[:-1] + tr.h / 2
    guess = np.zeros(tr.prog.num_vars())
    V = tr.vars

    def put(variables, values, name=""):
        values = tr.to_decision(name, values)
        tr.prog.SetDecisionVariableValueInVector(variables, values, guess)

    put(V.q, [traj.q(t) for t in times])
    put(V.v, [traj.v_and_vdot(t)[0] for t in times])
    put(V.a, [traj.v_and_vdot(t)[1] for t in times], "a")
    put(V.u, [traj.hold(gait.u, t) for t in times], "u")
    put(V.lam, [traj.hold(gait.lam, t) for t in times], "lam")
    put(V.qc, [traj.q(t) for t in mids])
    put(V.vc, [traj.v_and_vdot(t)[0] for t in mids])
    put(V.vhat, [traj.v_and_vdot(t)[0] for t in mids])
    put(V.ac, [traj.v_and_vdot(t)[1] for t in mids], "ac")
    put(V.lamc, [traj.hold(gait.lam, t) for t in mids], "lamc")
    put(V.v_post, gait.v_post)
    put(V.impulse, gait.impulse, "impulse")
    _, context, _ = tr.model.bind(gait.q[0], gait.v[0])
    phi, _, _ = tr.model.mode(tr.model.stance, False).evaluate(context)
    put(V.p_stance, phi[:FOOT_ROWS])
    return guess


def solve_gait(problem: GaitProblem, *, warm_start: Gait | None = None) -> Gait:
    """Optimize one step; the returned gait carries its validation report."""
    problem.validate()
    tr = StepTranscription(problem)
    guess = guess_from_gait(tr, warm_start) if warm_start is not None else standing_guess(tr)
    with tempfile.TemporaryDirectory() as folder:
        log = Path(folder) / "solver.log"
        solver, options = _solver_and_options(problem, log)
        tr.evaluation_time_s = 0.0
        start = time.perf_counter()
        result = solver.Solve(tr.prog, guess, options)
        wall = time.perf_counter() - start
        iterations = _iterations(log)
    x = result.GetSolution()
    V = tr.vars

    def get(variables, name=""):
        return tr.to_physical(name, np.asarray(result.GetSolution(variables), dtype=float))

    torque = tr.prog.EvalBinding(tr.torque_cost, x)[0] / COST_SCALE
    posture = tr.prog.EvalBinding(tr.posture_cost, x)[0] / COST_SCALE
    details = result.get_solver_details()
    reason = str(result.get_solution_result()).split(".")[-1]
    code = getattr(details, "status", getattr(details, "info", None))
    gait = Gait(
        problem=problem,
        status="solved" if result.is_success() else "failed",
        solver=problem.solver.name,
        solver_status=f"{reason} (solver code {code})",
        iterations=iterations,
        solve_time_s=wall,
        dynamics_time_s=tr.evaluation_time_s,
        cost={"total": float(torque + posture), "torque": float(torque), "posture": float(posture)},
        times_s=np.arange(tr.N) * tr.h,
        q=get(V.q), v=get(V.v), a=get(V.a, "a"), u=get(V.u, "u"), lam=get(V.lam, "lam"),
        qc=get(V.qc), vc=get(V.vc), ac=get(V.ac, "ac"), lamc=get(V.lamc, "lamc"),
        gam=get(V.gam), v_post=get(V.v_post), impulse=get(V.impulse, "impulse"),
    )  # fmt: skip
    gait.validation = validate(gait, tr.model)
    return gait
