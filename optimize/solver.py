"""Solve one step: build the transcription, guess, run IPOPT or SNOPT, extract and validate.

A solver failure is a result (``Gait.status == "failed"`` with the solver's reason), not an
exception.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

import numpy as np
from pydrake.solvers import SnoptSolver, SolverOptions

from cassie_model.contact import FOOT_ROWS
from optimize.config import ConfigError, GaitProblem, SolverConfig
from optimize.dircon import StepTranscription
from optimize.exact_nlp import ExactProgramNlp
from optimize.gait import Gait, gait_file_stem, stair_pattern_stem
from optimize.initial_guess import standing_guess
from optimize.nlp import num_nlp_constraints, solve_ipopt
from optimize.pair import PairTranscription, stair_pattern_steps
from optimize.symbolic import SymbolicStep
from optimize.validate import DenseTrajectory, validate, validate_pair


@dataclass
class SolveOutcome:
    """What a solver run returned, in a solver-independent form."""

    x: np.ndarray
    success: bool
    status: str
    iterations: int
    wall_time_s: float
    multipliers: tuple | None = None
    """IPOPT's ``(mult_g, mult_x_L, mult_x_U)``; None from SNOPT."""
    evaluation_time_s: float | None = None
    """Wall time in the cost and constraint callbacks (s); None where not measured."""


def _ipopt_options(settings: SolverConfig) -> dict:
    if settings.hessian == "exact":
        # Newton steps, stopped by IPOPT's own test at the tolerance. Each setting below cut
        # a cold solve's iterations (docs/benchmarks.md, "Gait optimization with the exact
        # Hessian"): the monotone barrier update (the adaptive one drives mu to its floor
        # while the dual infeasibility is still large), a small first barrier parameter
        # (the standing guess is near the constraints it will hold), the inertia-free curvature test
        # (Chiang and Zavala 2016: a step of positive curvature is taken without the Hessian
        # regularization that the nonconvex dynamics otherwise ask for at every iteration),
        # and MUMPS's AMD ordering (faster factorizations of these KKT systems).
        return {
            "tol": settings.tolerance,
            "constr_viol_tol": settings.tolerance,
            "max_iter": settings.max_iterations,
            "mu_strategy": "monotone",
            "mu_init": settings.exact_mu_init,
            "neg_curv_test_tol": 1e-12,
            "mumps_pivot_order": 0,
            "obj_scaling_factor": settings.objective_scale,
            "print_level": settings.print_level,
        }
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


def _warm_start_options(settings: SolverConfig) -> dict:
    """IPOPT's options for a primal-dual warm start (on top of :func:`_ipopt_options`)."""
    push = settings.warm_start_bound_push
    return {
        "warm_start_init_point": "yes",
        "mu_init": settings.warm_start_mu_init,
        "warm_start_bound_push": push,
        "warm_start_slack_bound_push": push,
        "warm_start_mult_bound_push": settings.warm_start_mult_bound_push,
        "max_iter": settings.warm_start_max_iterations,
    }


def _run_ipopt(tr: StepTranscription | PairTranscription, guess, settings: SolverConfig,
               multipliers: tuple | None = None, *,
               last_stage_mu_init: float | None = None) -> SolveOutcome:
    """IPOPT on ``tr`` from ``guess`` (and ``multipliers``: a primal-dual warm start, capped
    at ``warm_start_max_iterations`` so that a wandering start gives way to a cold retry,
    unless ``last_stage_mu_init`` is given: the barrier parameter of the second stage of a
    cold solve, which has no retry after it and runs to ``max_iterations``)."""
    options = _ipopt_options(settings)
    if multipliers is not None:
        options |= _warm_start_options(settings)
        if last_stage_mu_init is not None:
            options["max_iter"] = settings.max_iterations
            options["mu_init"] = last_stage_mu_init
    if settings.hessian == "exact" and tr.problem.lift_off_pitch_rate:
        # An impulse-free touchdown leaves the lift-off rate row, the impact's rows and the
        # touchdown speed bounds dependent at the optimum; IPOPT's permanent perturbation of
        # the constraint block keeps the steps defined (docs/benchmarks.md, "formulation 5").
        options["perturb_always_cd"] = "yes"
    nlp = None
    if settings.hessian == "exact":
        nlp = ExactProgramNlp(tr.prog, SymbolicStep(tr), compiled=settings.compiled)
    result = solve_ipopt(tr.prog, guess, options, tr.jacobians, multipliers=multipliers,
                         nlp=nlp)  # fmt: skip
    return SolveOutcome(x=result.x, success=result.success,
                        status=f"{result.message} (IPOPT status {result.status}, "
                               f"{settings.hessian} Hessian)",
                        iterations=result.iterations, wall_time_s=result.wall_time_s,
                        multipliers=result.multipliers,
                        evaluation_time_s=result.evaluation_time_s)  # fmt: skip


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
    """Warm start: the gait resampled at this transcription's knots and interior nodes (of a
    Hermite-Simpson gait at the same knots, its midpoint forces and velocity corrections as
    they are); either collocation from either."""
    traj = DenseTrajectory(gait, tr.model)
    times = tr.times
    mids = tr.node_times
    guess = np.zeros(tr.prog.num_vars())
    V = tr.vars

    def put(variables, values, name=""):
        if len(variables) == 0:
            return
        values = tr.to_decision(name, values)
        tr.prog.SetDecisionVariableValueInVector(variables, values, guess)

    q = [traj.q(t) for t in times]
    v, a = zip(*(traj.v_and_vdot(t) for t in times), strict=True)
    put(V.q, q)
    put(V.v, v)
    put(V.a, a, "a")
    put(V.qp, tr.task_configurations(q, v, a))
    put(V.u, [traj.torques(t) for t in times], "u")
    put(V.lam, [traj.forces(t) for t in times], "lam")
    put(V.qc, [traj.q(t) for t in mids])
    put(V.vc, [traj.v_and_vdot(t)[0] for t in mids])
    put(V.vhat, [traj.v_and_vdot(t)[0] for t in mids])
    put(V.ac, [traj.v_and_vdot(t)[1] for t in mids], "ac")
    put(V.uc, [traj.torques(t) for t in mids], "uc")
    same_knots = (len(gait.times_s) == tr.N and np.allclose(gait.times_s, times)
                  and gait.problem.collocation == tr.problem.collocation)  # fmt: skip
    if same_knots:  # the node forces (and DIRCON's velocity corrections) themselves
        put(V.lamc, gait.lamc, "lamc")
        put(V.gam, gait.gam)
    else:
        put(V.lamc, [traj.forces(t) for t in mids], "lamc")
    put(V.v_post, gait.v_post)
    put(V.impulse, gait.impulse, "impulse")
    _, context, _ = tr.model.bind(gait.q[0], gait.v[0])
    phi, _, _ = tr.model.mode(tr.model.stance, False).evaluate(context)
    put(V.p_stance, phi[:FOOT_ROWS])
    return guess


def primal_dual_start(tr: StepTranscription, gait: Gait) -> tuple | None:
    """``(x, multipliers)`` of ``gait`` for a primal-dual warm start of ``tr``, or None.

    Only a solved IPOPT gait of the same transcription qualifies: same knots, stance and step
    time, and its decision vector and multipliers sized for ``tr``'s variables and IPOPT's
    constraint rows (the variable and constraint order of a transcription depends only on
    those, not on the speed or the other bounds).
    """
    p, q = tr.problem, gait.problem
    multipliers = gait.multipliers
    if (
        not p.solver.primal_dual_warm_start
        or p.solver.name != "ipopt"
        or gait.solver != "ipopt"
        or gait.status != "solved"
        or multipliers is None
        or (p.num_knots, p.refined_end_intervals, p.stance, p.step_time_s, p.collocation)
        != (q.num_knots, q.refined_end_intervals, q.stance, q.step_time_s, q.collocation)
    ):
        return None
    n = tr.prog.num_vars()
    mult_g, mult_x_L, mult_x_U = multipliers
    if not (len(gait.decision) == len(mult_x_L) == len(mult_x_U) == n
            and len(mult_g) == num_nlp_constraints(tr.prog)):  # fmt: skip
        return None
    return np.array(gait.decision, dtype=float), tuple(np.array(m, dtype=float)
                                                       for m in multipliers)  # fmt: skip


COLD_TOUCHDOWN_FIRST = "cold, touchdown-only first"
"""``Gait.initial_guess`` of a cold solve started from the touchdown-only optimum."""

COLD_UNBANDED_FIRST = "cold, without the Lobatto phase bands first"
"""``Gait.initial_guess`` of a cold Lobatto solve started from the optimum without the bands
of :data:`optimize.dircon.LOBATTO_PHASE_BAND`."""


@dataclass
class _Stage:
    """A relaxation a cold solve passes through: its transcription, its label in
    ``Gait.initial_guess`` and the barrier parameter of the stage after it."""

    transcription: StepTranscription
    label: str
    next_mu_init: float


def _cold_stages(problem: GaitProblem) -> list[_Stage]:
    """The relaxed programs a cold exact-Hessian IPOPT solve passes through before its own,
    each from the last one's optimum (primal-dual; the first from the standing guess).

    Under ``cold_start: touchdown_first`` and the whole-swing reading, the touchdown-only
    reading; then, under Lobatto collocation, the program without its phase bands, whose
    narrow two-sided bounds slow the barrier method from far away, while from the unbanded
    optimum a few iterations hold them. Their rows are the problem's (only bounds differ), so
    the multipliers carry over.
    """
    settings = problem.solver
    if settings.name != "ipopt" or settings.hessian != "exact":
        return []
    lobatto = problem.collocation == "lobatto"
    stages = []
    cold_start = settings.cold_start
    if cold_start == "auto":
        cold_start = "standing" if lobatto else "touchdown_first"
    if cold_start == "touchdown_first" and problem.swing_foot_pitch == "whole_swing":
        relaxed = dataclasses.replace(problem, swing_foot_pitch="touchdown")
        stages.append(_Stage(StepTranscription(relaxed, phase_bands=not lobatto),
                             "touchdown-only first", settings.second_stage_mu_init))  # fmt: skip
    if lobatto:
        stages.append(_Stage(StepTranscription(problem, phase_bands=False),
                             "without the Lobatto phase bands first",
                             settings.banded_stage_mu_init))  # fmt: skip
    return stages


def _run_cold_stages(stages: list[_Stage], settings: SolverConfig):
    """Solve ``stages`` in turn; ``(accumulated outcome, label, mu_init of the next stage)``
    of the last, or None without stages. A failed stage is named in the label and the next
    one starts from the standing guess again."""
    if not stages:
        return None
    total, labels, mu_init = None, [], None
    for stage in stages:
        relaxed = stage.transcription
        if total is not None and total.success:
            outcome = _run_ipopt(relaxed, total.x, settings, total.multipliers,
                                 last_stage_mu_init=mu_init)  # fmt: skip
        else:
            outcome = _run_ipopt(relaxed, standing_guess(relaxed), settings)
        labels.append(stage.label if outcome.success
                      else f"{stage.label} (failed: {outcome.status})")  # fmt: skip
        total = outcome if total is None else _after(total, outcome)
        mu_init = stage.next_mu_init
    return total, "cold, " + ", then ".join(labels), mu_init


def _after(first: SolveOutcome, second: SolveOutcome) -> SolveOutcome:
    """``second`` with ``first``'s iterations and times added (one two-stage solve)."""
    evaluation = (None if first.evaluation_time_s is None or second.evaluation_time_s is None
                  else first.evaluation_time_s + second.evaluation_time_s)  # fmt: skip
    return dataclasses.replace(second, iterations=first.iterations + second.iterations,
                               wall_time_s=first.wall_time_s + second.wall_time_s,
                               evaluation_time_s=evaluation)  # fmt: skip


def solve_gait(problem: GaitProblem, *, warm_start: Gait | None = None) -> Gait:
    """Optimize one step; the returned gait carries its validation report.

    ``warm_start``: a gait to start from; primal-dual (:func:`primal_dual_start`) when it
    qualifies, else primal-only (:func:`guess_from_gait`); with none, the standing guess, or
    first the relaxations of :func:`_cold_stages` (``SolverConfig.cold_start``, the
    collocation). ``Gait.initial_guess`` records which (``cold``, :data:`COLD_TOUCHDOWN_FIRST`,
    :data:`COLD_UNBANDED_FIRST`, both, ``warm-primal-dual`` or ``warm-primal``);
    ``iterations`` and times count every stage.
    """
    problem.validate()
    tr = StepTranscription(problem)
    settings = problem.solver
    multipliers, first, mu_init = None, None, None
    staged = _run_cold_stages(_cold_stages(problem), settings) if warm_start is None else None
    if staged is not None:
        first, kind, mu_init = staged
    if first is not None and first.success:
        guess, multipliers = first.x, first.multipliers
    elif first is not None:  # recorded: the last stage starts from the standing guess
        guess, kind, mu_init = standing_guess(tr), f"{kind}; then cold", None
    elif warm_start is None:
        guess, kind = standing_guess(tr), "cold"
    elif (start := primal_dual_start(tr, warm_start)) is not None:
        (guess, multipliers), kind = start, "warm-primal-dual"
    else:
        guess, kind = guess_from_gait(tr, warm_start), "warm-primal"
    tr.evaluation_time_s = 0.0
    if settings.name == "ipopt":
        outcome = _run_ipopt(tr, guess, settings, multipliers, last_stage_mu_init=mu_init)
    else:
        outcome = _run_snopt(tr.prog, guess, settings)
    if first is not None:
        outcome = _after(first, outcome)
    gait = _extract(tr, outcome, kind, cost=tr.cost_terms(outcome.x),
                    evaluation_time_s=tr.evaluation_time_s)  # fmt: skip
    _keep_solver_point(gait, outcome)
    gait.validation = validate(gait, tr.model)
    return gait


def _extract(tr: StepTranscription, outcome: SolveOutcome, kind: str, *, cost: dict,
             evaluation_time_s: float, partner: str = "") -> Gait:  # fmt: skip
    """The gait record of step ``tr`` in the solver's point ``outcome.x`` (not validated)."""
    x, V, settings = outcome.x, tr.vars, tr.problem.solver

    def get(variables, name=""):
        index = tr.prog.FindDecisionVariableIndices(variables.ravel())
        return tr.to_physical(name, x[index].reshape(variables.shape))

    return Gait(
        problem=tr.problem,
        status="solved" if outcome.success else "failed",
        solver=settings.name,
        solver_status=outcome.status,
        iterations=outcome.iterations,
        solve_time_s=outcome.wall_time_s,
        dynamics_time_s=(outcome.evaluation_time_s if outcome.evaluation_time_s is not None
                         else evaluation_time_s),
        cost=cost,
        times_s=tr.times.copy(),
        **{name: get(getattr(V, name), name) for name in Gait.trajectory_fields()},
        initial_guess=kind,
        partner=partner,
    )  # fmt: skip


def _keep_solver_point(gait: Gait, outcome: SolveOutcome) -> None:
    """Store IPOPT's final point and multipliers with ``gait`` (for primal-dual warm starts)."""
    if outcome.multipliers is not None:
        gait.decision = np.array(outcome.x, dtype=float)
        gait.mult_g, gait.mult_x_L, gait.mult_x_U = (np.array(m, dtype=float)
                                                     for m in outcome.multipliers)  # fmt: skip


# --- two-step gaits (lateral speed) ------------------------------------------------------------
COLD_STRAIGHT_FIRST = "cold, the straight one-step gait first"
"""``Gait.initial_guess`` of a pair solved with no warm start: the one-step gait at the same
speed without lateral speed first (itself cold), then the pair primal-dual from it."""


def _pair_start(tr: PairTranscription, gait: Gait) -> tuple[np.ndarray, tuple | None, str]:
    """``(x, multipliers or None, Gait.initial_guess)`` of a pair from ``gait``: a pair's
    step A (its decision vector and multipliers as they are), a one-step gait of the same
    transcription (:meth:`PairTranscription.start_from_step`), or else any gait resampled
    for both steps (primal only)."""
    p, q = tr.problem, gait.problem
    settings = p.solver
    same = (p.num_knots, p.stance, p.step_time_s) == (q.num_knots, q.stance, q.step_time_s)
    dual = (settings.primal_dual_warm_start and gait.solver == "ipopt"
            and gait.status == "solved" and gait.multipliers is not None and same)  # fmt: skip
    n = tr.prog.num_vars()
    if dual and gait.partner and len(gait.decision) == n:
        if len(gait.mult_g) == num_nlp_constraints(tr.prog):
            return (np.array(gait.decision, dtype=float),
                    tuple(np.array(m, dtype=float) for m in gait.multipliers),
                    "warm-primal-dual")  # fmt: skip
    if dual and not gait.partner and 2 * len(gait.decision) == n:
        step = StepTranscription(dataclasses.replace(q, lateral_speed_mps=0.0), model=tr.model)
        if len(gait.mult_g) == num_nlp_constraints(step.prog):
            x, multipliers = tr.start_from_step(np.array(gait.decision, dtype=float),
                                                gait.multipliers, step)  # fmt: skip
            return x, multipliers, "warm-primal-dual from one step"
    guess = guess_from_gait(tr.a, gait) + guess_from_gait(tr.b, gait)
    return guess, None, "warm-primal"


def solve_gait_pair(problem: GaitProblem, *, warm_start: Gait | None = None,
                    steps: tuple[GaitProblem, GaitProblem] | None = None) -> tuple[Gait, Gait]:
    """Optimize a two-step gait (:mod:`optimize.pair`); any lateral speed in range, 0 too.

    Returns ``(a, b)``: step A, the gait's right step (``lateral_speed_mps = +vy``), and step
    B, the right step of the mirrored gait (``-vy``), whose mirror image is the gait's left
    step. Each carries the pair's cost per step in ``cost``, its own in ``step_cost``, the
    other's file stem in ``partner`` and its validation, with the checks over both steps
    under ``validation["pair"]``; ``periodicity_residual`` is the worse of the two ways.

    ``warm_start``: a pair's step A, a one-step gait (primal-dual when it is one of the same
    knots, else primal) or None: the straight one-step gait at the same speed is solved
    first (:data:`COLD_STRAIGHT_FIRST`; its iterations and times are counted in).
    ``steps``: the problems of steps A and B (:class:`~optimize.pair.PairTranscription`),
    such as a stair pattern's; ``problem`` then gives the knots, stance, step time and the
    straight gait of a cold start.

    Raises:
        ConfigError: a bad problem, or a solver other than IPOPT.
    """
    problem.validate()
    settings = problem.solver
    if settings.name != "ipopt":
        raise ConfigError(f"a two-step gait is solved with IPOPT, not {settings.name!r}")
    tr = PairTranscription(problem, steps)
    first = None
    if warm_start is None:
        warm_start = solve_gait(dataclasses.replace(problem, lateral_speed_mps=0.0))
        first = SolveOutcome(x=np.zeros(0), success=True, status="",
                             iterations=warm_start.iterations,
                             wall_time_s=warm_start.solve_time_s,
                             evaluation_time_s=warm_start.dynamics_time_s)  # fmt: skip
    guess, multipliers, kind = _pair_start(tr, warm_start)
    if first is not None:
        kind = f"{COLD_STRAIGHT_FIRST} ({warm_start.initial_guess})"
    tr.evaluation_time_s = 0.0
    outcome = _run_ipopt(tr, guess, settings, multipliers)
    if first is not None:
        outcome = _after(first, outcome)
    stems = [gait_file_stem(**step.problem.grid_point()) for step in tr.steps]
    cost = tr.cost_terms(outcome.x)
    a, b = (_extract(step, outcome, kind, cost=cost, evaluation_time_s=tr.evaluation_time_s,
                     partner=partner)
            for step, partner in zip(tr.steps, reversed(stems), strict=True))  # fmt: skip
    a.step_cost, b.step_cost = (step.cost_terms(outcome.x) for step in tr.steps)
    _keep_solver_point(a, outcome)
    for gait, other in ((a, b), (b, a)):
        gait.validation = validate(gait, tr.model)
        pair = validate_pair(gait, other, tr.model)
        gait.validation["pair"] = pair
        gait.validation["periodicity_residual"] = max(pair["periodicity_a_to_b"],
                                                      pair["periodicity_b_to_a"])  # fmt: skip
    return a, b


# --- stair patterns (two footsteps per tread) ----------------------------------------------------
STAIR_RISE_STAGES = (0.0, 0.2, 0.5, 0.8, 1.0)
"""Fractions of the rise that :func:`solve_stair_pattern` solves in turn, each from the last:
from flat ground (no edge) the first edge takes a few hundred iterations, each later stage a
few dozen (docs/benchmarks.md, session 24)."""


def solve_stair_pattern(problem: GaitProblem, *, run_m: float, rise_m: float, split_m: float,
                        warm_start: Gait | None = None) -> tuple[Gait, Gait]:  # fmt: skip
    """Optimize the two-step walk of :func:`optimize.pair.stair_pattern_steps` on stairs of
    ``rise_m`` (m; negative: down) and ``run_m`` (m), the feet ``split_m`` apart on a tread.

    The pattern is solved at each fraction of the rise in :data:`STAIR_RISE_STAGES`, each
    stage warm-started from the one before (primal-dual); the first from ``warm_start`` (a
    one-step gait of the same knots and step time, or a pattern's step A) or, without one,
    cold from the straight gait at the pattern's mean speed. Returns ``(a, b)`` of the last
    stage (:func:`solve_gait_pair`; of the stage that failed, if one did, with its status),
    naming each other by :func:`~optimize.gait.stair_pattern_stem` (``partner``), with every
    stage's iterations and solve time added in.

    Raises:
        ConfigError: a bad problem or pattern.
    """
    T = problem.step_time_s
    base = dataclasses.replace(problem, speed_mps=run_m / (2 * T), step_height_m=0.0,
                               lateral_speed_mps=0.0, lift_off_height_m=None,
                               edge_x_m=None)  # fmt: skip
    stair_pattern_steps(base, run_m=run_m, rise_m=rise_m, split_m=split_m)  # refuse it early
    stages = [f * rise_m for f in STAIR_RISE_STAGES] if rise_m != 0.0 else [0.0]
    iterations, seconds, warm = 0, 0.0, warm_start
    for rise in stages:
        steps = stair_pattern_steps(base, run_m=run_m, rise_m=rise, split_m=split_m)
        a, b = solve_gait_pair(base, warm_start=warm, steps=steps)
        iterations += a.iterations
        seconds += a.solve_time_s
        if a.status != "solved":
            break
        warm = a
    stems = [stair_pattern_stem(run_m, rise_m, split_m, step) for step in "ab"]
    a.partner, b.partner = stems[1], stems[0]
    for gait in (a, b):
        gait.iterations, gait.solve_time_s = iterations, seconds
    return a, b
