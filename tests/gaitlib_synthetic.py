"""Synthetic gaits and a fast fake solver for the gait-library tests (no optimization).

A synthetic gait has the shapes of a real one (fixed-spring Cassie: 19 positions, 18
velocities, 10 motors, 7 constraint forces) and a smooth, speed-dependent motion around the
standing pose; its "cost" is a known function of speed.
"""

from __future__ import annotations

import time

import numpy as np

from gaitlib.core.build_plan import GridPoint
from optimize.config import GaitProblem
from optimize.gait import Gait

NQ, NV, NU, NLAM = 19, 18, 10, 7
PELVIS_X, PELVIS_Y, PELVIS_Z = 4, 5, 6
LEFT_JOINTS, RIGHT_JOINTS = 7, 13  # first joint index of each leg in q
HIP_PITCH, KNEE, ANKLE, TOE = 2, 3, 4, 5  # offsets within a leg


def synthetic_cost(speed_mps: float, step_height_m: float = 0.0,
                   lateral_speed_mps: float = 0.0) -> dict[str, float]:  # fmt: skip
    torque = (
        1000.0 + 500.0 * speed_mps**2 + 4000.0 * step_height_m**2 + 800.0 * lateral_speed_mps**2
    )
    return {"total": torque + 10.0, "torque": torque, "posture": 10.0}


def synthetic_gait(problem: GaitProblem, status: str = "solved") -> Gait:
    """A gait of ``problem``'s shape whose motion depends smoothly on its speed, step height
    and lateral speed."""
    n, T, speed = problem.num_knots, problem.step_time_s, problem.speed_mps
    rise, lateral = problem.step_height_m, problem.lateral_speed_mps
    times = np.linspace(0.0, T, n)
    tau = times / T
    q = np.zeros((n, NQ))
    q[:, 0] = 1.0
    q[:, PELVIS_X] = speed * times
    q[:, PELVIS_Y] = lateral * times
    q[:, PELVIS_Z] = 1.0 + rise * tau
    for first, sign in ((LEFT_JOINTS, 1.0), (RIGHT_JOINTS, -1.0)):
        swing = sign * (0.1 + 0.2 * speed) * np.cos(np.pi * tau)
        q[:, first + HIP_PITCH] = 0.6 + swing + sign * rise * tau
        q[:, first + KNEE] = -1.2 - 0.1 * np.sin(np.pi * tau)
        q[:, first + ANKLE] = np.deg2rad(13.0) - q[:, first + KNEE]
        q[:, first + TOE] = -1.6
    v = np.zeros((n, NV))
    v[:, 3:] = np.gradient(q[:, 4:], times, axis=0)  # pelvis and joint rates
    mids = n - 1
    u = np.outer(np.linspace(0.0, 1.0, n), np.arange(1, NU + 1)) * (1.0 + speed)
    lam = np.tile([0.0, 0.0, 150.0, 0.0, 150.0, 20.0, 20.0], (n, 1)) * (1.0 + 0.1 * speed)
    return Gait(
        problem=problem, status=status, solver="fake",
        solver_status="Solved (synthetic)" if status == "solved" else "Infeasible (synthetic)",
        iterations=7, solve_time_s=0.01, dynamics_time_s=0.0,
        cost=synthetic_cost(speed, rise, lateral),
        times_s=times, q=q, v=v, a=np.zeros((n, NV)), u=u, lam=lam,
        qc=0.5 * (q[1:] + q[:-1]), vc=0.5 * (v[1:] + v[:-1]), ac=np.zeros((mids, NV)),
        lamc=0.5 * (lam[1:] + lam[:-1]), gam=np.zeros((mids, NLAM)), v_post=v[0].copy(),
        impulse=np.zeros(NLAM), initial_guess="cold",
        decision=np.linspace(0.0, 1.0, 5), mult_g=np.full(3, speed), mult_x_L=np.ones(5),
        mult_x_U=np.zeros(5),
    )  # fmt: skip


def fake_solve(
    problem: GaitProblem,
    *,
    warm_start: Gait | None = None,
    fail: dict | None = None,
    delay_s: float = 0.0,
    cold_cost_factor: dict | None = None,
    cost_factor: dict | None = None,
) -> Gait:
    """Solve after ``delay_s``; ``fail`` maps a speed to how it fails there.

    ``cold_cost_factor`` and ``cost_factor`` map a speed to a factor on its cost: of the cold
    solves only (a poorer local optimum that a warm start avoids), or of every solve.

    ``"always"``: every attempt fails; ``"warm"``: warm starts fail, cold ones solve;
    ``"cold"``: cold starts fail, warm ones solve; ``"raise"``: the solver raises. A warm
    start must come with its multipliers (a primal-dual warm start), else the solver raises.
    """
    time.sleep(delay_s)
    mode = (fail or {}).get(problem.speed_mps)
    if mode == "raise":
        raise RuntimeError("synthetic solver crash")
    if warm_start is not None and warm_start.multipliers is None:
        raise RuntimeError("warm start without its multipliers")
    failed = (
        mode == "always"
        or (mode == "warm" and warm_start is not None)
        or (mode == "cold" and warm_start is None)
    )
    gait = synthetic_gait(problem, "failed" if failed else "solved")
    factor = (cost_factor or {}).get(problem.speed_mps, 1.0)
    if warm_start is None:
        factor *= (cold_cost_factor or {}).get(problem.speed_mps, 1.0)
    gait.cost = {name: value * factor for name, value in gait.cost.items()}
    return gait


def traced_solve(problem: GaitProblem, *, warm_start: Gait | None = None,
                 delay_s: float = 0.0) -> Gait:  # fmt: skip
    """:func:`fake_solve`, whose ``solver_status`` names the start it was actually given:
    ``... from cold`` or ``... from <grid point label>`` of the warm start's gait (as
    :attr:`gaitlib.core.build_plan.GridPoint.label` writes it), so that a test can check
    what reached a worker, not only what the builder meant to send."""
    gait = fake_solve(problem, warm_start=warm_start, delay_s=delay_s)
    start = "cold" if warm_start is None else GridPoint(**warm_start.problem.grid_point()).label
    gait.solver_status = f"{gait.solver_status} from {start}"
    return gait
