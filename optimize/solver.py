"""Solve one step: build the transcription, guess, run IPOPT or SNOPT, extract and validate.

A solver failure is a result (``Gait.status == "failed"`` with the solver's reason), not an
exception.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from pydrake.solvers import SnoptSolver, SolverOptions

from cassie_model.contact import FOOT_ROWS
from optimize.config import GaitProblem, SolverConfig
from optimize.dircon import StepTranscription
from optimize.gait import Gait
from optimize.initial_guess import standing_guess
from optimize.nlp import solve_ipopt
from optimize.validate import DenseTrajectory, validate


@dataclass
class SolveOutcome:
    """What a solver run returned, in a solver-independent form."""

    x: np.ndarray
    success: bool
    status: str
    iterations: int
    wall_time_s: float


def _ipopt_options(settings: SolverConfig) -> dict:
    options = {
        "tol": settings.tolerance,
        "constr_viol_tol": settings.tolerance,
        "max_iter": settings.max_iterations,
        "mu_strategy": "adaptive",
        "obj_scaling_factor": settings.objective_scale,
        # L-BFGS crawls near the optimum (hundreds of iterations for the last 0.1 % of
        # cost, and "error in step computation"): also stop at a point feasible to the
        # tolerance whose cost has stopped changing. The scaled overall error is left out of
        # that test (acceptable_tol), as L-BFGS leaves the dual infeasibility large.
        "acceptable_tol": 1e10,
        "acceptable_constr_viol_tol": settings.tolerance,
        "acceptable_compl_inf_tol": 100 * settings.tolerance,
        "acceptable_obj_change_tol": settings.acceptable_cost_change,
        "acceptable_iter": 5,
        "print_level": settings.print_level,
    }
    return options


def _run_ipopt(tr: StepTranscription, guess, settings: SolverConfig) -> SolveOutcome:
    result = solve_ipopt(tr.prog, guess, _ipopt_options(settings), tr.jacobians)
    return SolveOutcome(x=result.x, success=result.success,
                        status=f"{result.message} (IPOPT status {result.status})",
                        iterations=result.iterations, wall_time_s=result.wall_time_s)  # fmt: skip


def _run_snopt(prog, guess, settings: SolverConfig) -> SolveOutcome:
    """Drake's SNOPT; it reports no iteration count through Drake, so ``iterations`` is -1."""
    solver = SnoptSolver()
    if not solver.available() or not solver.enabled():
        raise RuntimeError("SNOPT is not available in this Drake build")
    options = SolverOptions()
    for key, value in {
        "Major optimality tolerance": settings.tolerance,
        "Major feasibility tolerance": settings.tolerance,
        "Major iterations limit": settings.max_iterations,
        "Iterations limit": 100 * settings.max_iterations,
        "Superbasics limit": 5000,
        # SNOPT's own workspace estimate runs short on this problem (exit 83/84)
        "Total real workspace": 20_000_000,
        "Total integer workspace": 5_000_000,
    }.items():
        options.SetOption(solver.solver_id(), key, value)
    start = time.perf_counter()
    result = solver.Solve(prog, guess, options)
    wall = time.perf_counter() - start
    reason = str(result.get_solution_result()).split(".")[-1]
    info = result.get_solver_details().info
    return SolveOutcome(x=result.GetSolution(), success=result.is_success(),
                        status=f"{reason} (SNOPT info {info})", iterations=-1,
                        wall_time_s=wall)  # fmt: skip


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
    tr.evaluation_time_s = 0.0
    settings = problem.solver
    if settings.name == "ipopt":
        outcome = _run_ipopt(tr, guess, settings)
    else:
        outcome = _run_snopt(tr.prog, guess, settings)
    x, V = outcome.x, tr.vars

    def get(variables, name=""):
        index = tr.prog.FindDecisionVariableIndices(variables.ravel())
        return tr.to_physical(name, x[index].reshape(variables.shape))

    gait = Gait(
        problem=problem,
        status="solved" if outcome.success else "failed",
        solver=settings.name,
        solver_status=outcome.status,
        iterations=outcome.iterations,
        solve_time_s=outcome.wall_time_s,
        dynamics_time_s=tr.evaluation_time_s,
        cost=tr.cost_terms(x),
        times_s=np.arange(tr.N) * tr.h,
        q=get(V.q), v=get(V.v), a=get(V.a, "a"), u=get(V.u, "u"), lam=get(V.lam, "lam"),
        qc=get(V.qc), vc=get(V.vc), ac=get(V.ac, "ac"), lamc=get(V.lamc, "lamc"),
        gam=get(V.gam), v_post=get(V.v_post), impulse=get(V.impulse, "impulse"),
    )  # fmt: skip
    gait.validation = validate(gait, tr.model)
    return gait
