"""A gait with lateral speed: its periodic unit, two steps, as one program of two right steps.
The same program holds a stair pattern's two steps (:func:`stair_pattern_steps`), each with
its own length, height and stair edge.

A gait walking sideways at ``vy`` is not its own mirror image: its left step is not the right
step mirrored. By the sagittal symmetry of the robot, though, the left step of the gait at
``+vy`` is the mirror image of the right step of the gait at ``-vy``. So the two-step unit is
transcribed as two right-stance steps of :class:`~optimize.dircon.StepTranscription` in one
``MathematicalProgram``, with the same model and the same CasADi functions (so the same
compiled cache):

* step A, the right step of the gait, with ``lateral_speed_mps = +vy``;
* step B, the right step of the mirrored gait (``-vy``): the gait's left step mirrored.

In the world, the gait is A, then B mirrored and translated (``mirror(B) + d``), then A
again one stride on. Each step keeps its own impact; the two periodicity constraints of the
one-step transcription become a cross coupling (:func:`~optimize.dircon.add_step_coupling`):
``q_B0 = mirror(q_AN) - shift_A``, ``v_B0 = mirror(v_A_post)`` and the same from B to A. The
shifts (:func:`~optimize.dircon.step_shift_q`) move x by the step's length (speed x step
time) and z by the step height in both; in y, ``shift_A = -vy T`` and ``shift_B = +vy T``, so
that the pelvis's lateral advance over the two steps, ``(y_AN - y_A0) - (y_BN - y_B0)``
(B is mirrored, hence the minus), is ``shift_B - shift_A = 2 vy T``.

A translation of the whole gait in y (A by +dy, B by -dy in their own frames) leaves every
constraint and the cost unchanged; it is pinned by putting both steps' front stance toe
points at the same y (each step's x is pinned by its own stance toe at x = 0, as in one
step). At ``vy = 0`` the one-step optimum, taken for both steps, satisfies this and every
other constraint of the pair with the one-step multipliers on both couplings: it is the
pair's optimum (``tests/test_optimize_pair.py``).

The rows that :meth:`StepTranscription._knot_bounds` and the impact leave free because
periodicity implies them (knot 0's stance velocity and swing heights, the last knot's rods,
quaternion norm and swing heights, the touchdown heights) are implied the same way by the
coupling, each from the other step's end instead of its own.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from pydrake.solvers import BoundingBoxConstraint, MathematicalProgram

from cassie_model.parameters import SOLE_LENGTH_M
from optimize.config import ConfigError, GaitProblem
from optimize.dircon import PAIR_PREFIX, StepModel, StepTranscription, add_step_coupling

FRONT_TOE_Y = 1
"""Row of the front stance toe point's y in ``StepVariables.p_stance``."""


def step_problems(problem: GaitProblem) -> tuple[GaitProblem, GaitProblem]:
    """The problems of step A (the gait's right step, ``+vy``) and step B (the right step of
    the mirrored gait, ``-vy``)."""
    vy = problem.lateral_speed_mps
    return (dataclasses.replace(problem, lateral_speed_mps=vy),
            dataclasses.replace(problem, lateral_speed_mps=-vy))  # fmt: skip


def stair_pattern_steps(problem: GaitProblem, *, run_m: float, rise_m: float, split_m: float,
                        first_foot_m: float | None = None,
                        ) -> tuple[GaitProblem, GaitProblem]:  # fmt: skip
    """The two steps of a walk with two footsteps on every tread of a staircase.

    The robot puts one foot on a tread with its sole's midpoint ``first_foot_m`` past the
    tread's rear edge, then the other ``split_m`` ahead of it on the same tread, then the
    first on the next tread: every swing foot moves one tread on (``run_m`` along x,
    ``rise_m`` up; down where negative) over one stair edge, and the steps alternate between

    * step A, ``split_m`` long, landing on the stance tread (step height 0), the swing foot
      lifting off the tread behind (``-rise_m``) over the stance tread's rear edge, and
    * step B, ``run_m - split_m`` long and ``rise_m`` high, lifting off the stance tread
      and landing on the next over its edge.

    Both walk straight, in ``problem.step_time_s`` each; their speeds are their lengths over
    it. Each carries its edge (:attr:`~optimize.config.GaitProblem.edge_x_m`, crossed at
    ``problem.edge_phases``).
    ``rise_m = 0`` is the same uneven walk on flat ground, without edges.

    Args:
        problem: knots, stance, step time and the paper's constraints of both steps.
        run_m: tread depth (m).
        rise_m: height of each tread above the last (m).
        split_m: distance between the two feet on a tread (m), in (0, ``run_m``).
        first_foot_m: the first foot's sole midpoint from the tread's rear edge (m); None:
            the two soles centred on the tread.

    >>> from optimize.config import GaitProblem
    >>> a, b = stair_pattern_steps(GaitProblem(step_time_s=0.5), run_m=0.3, rise_m=0.1,
    ...                            split_m=0.05)
    >>> round(a.speed_mps, 6), a.step_height_m, a.lift_off_height_m
    (0.1, 0.0, -0.1)
    >>> round(b.speed_mps, 6), b.step_height_m, b.lift_off_height_m
    (0.5, 0.1, 0.0)
    >>> round(b.edge_x_m - a.edge_x_m, 6)  # the next tread's edge, one tread less the split on
    0.25

    Raises:
        ConfigError: a split outside (0, ``run_m``), soles that do not fit on the tread with
            the edge margin, or a problem with lateral speed.
    """
    if not 0.0 < split_m < run_m:
        raise ConfigError(f"split {split_m} m: need 0 < split < run ({run_m} m)")
    if problem.lateral_speed_mps != 0.0:
        raise ConfigError(f"lateral speed {problem.lateral_speed_mps} m/s: a stair pattern "
                          "walks straight")  # fmt: skip
    half = SOLE_LENGTH_M / 2
    first = (run_m - split_m) / 2 if first_foot_m is None else first_foot_m
    margin = problem.edge_margin_m
    if first - half < margin or first + split_m + half > run_m - margin:
        raise ConfigError(f"feet at {first:.3f} and {first + split_m:.3f} m on a {run_m} m "
                          f"tread: the {2 * half:.3f} m soles need {margin} m from its "
                          "edges")  # fmt: skip
    T = problem.step_time_s
    # the stance tread's rear edge (A), the next tread's (B); flat ground has none
    edge_a, edge_b = ((-half - first, -half - first - split_m + run_m) if rise_m != 0.0
                      else (None, None))  # fmt: skip
    a = dataclasses.replace(problem, speed_mps=split_m / T, step_height_m=0.0,
                            lift_off_height_m=-rise_m, edge_x_m=edge_a)  # fmt: skip
    b = dataclasses.replace(problem, speed_mps=(run_m - split_m) / T, step_height_m=rise_m,
                            lift_off_height_m=0.0, edge_x_m=edge_b)  # fmt: skip
    return a.validate(), b.validate()


class PairTranscription:
    """The program of a two-step gait: steps A and B coupled (see module docstring).

    It offers what :class:`~optimize.symbolic.SymbolicStep`,
    :class:`~optimize.exact_nlp.ExactProgramNlp` and the solver read of a
    :class:`~optimize.dircon.StepTranscription` (program, model, knots, Jacobians, posture
    costs and their weights over both steps).

    Args:
        problem: a :class:`~optimize.config.GaitProblem` with the gait's lateral speed
            (m/s, +y left; 0 allowed); its stance is step A's and B's.
        steps: the problems of steps A and B themselves, in place of
            :func:`step_problems` of ``problem`` (two steps of other lengths and heights,
            :func:`stair_pattern_steps`); same knots, stance and step time as ``problem``.
    """

    def __init__(self, problem: GaitProblem,
                 steps: tuple[GaitProblem, GaitProblem] | None = None) -> None:  # fmt: skip
        self.problem = problem.validate()
        self.prog = MathematicalProgram()
        self.model = StepModel(problem.stance)
        problem_a, problem_b = step_problems(problem) if steps is None else steps
        same = [(s.num_knots, s.stance, s.step_time_s, s.collocation)
                for s in (problem_a, problem_b)]  # fmt: skip
        if any(x != (problem.num_knots, problem.stance, problem.step_time_s,
                     problem.collocation) for x in same):  # fmt: skip
            raise ConfigError("the steps of a pair need the knots, stance, step time and "
                              "collocation of its problem")  # fmt: skip
        self.a = StepTranscription(problem_a, prog=self.prog, model=self.model, periodic=False)
        self.b = StepTranscription(problem_b, prog=self.prog, model=self.model,
                                   prefix=PAIR_PREFIX, periodic=False)  # fmt: skip
        self.steps = (self.a, self.b)
        # B starts where A ends (mirrored, moved back by A's step) and A where B ends
        self.coupling = {"b_start": add_step_coupling(self.a, self.b),
                         "a_start": add_step_coupling(self.b, self.a)}  # fmt: skip
        pa, pb = self.a.vars.p_stance[FRONT_TOE_Y], self.b.vars.p_stance[FRONT_TOE_Y]
        self.pin = self.prog.AddLinearEqualityConstraint(pa - pb, 0.0)
        self.N, self.hs, self.times = self.a.N, self.a.hs, self.a.times
        self.lobatto, self.node_phases = self.a.lobatto, self.a.node_phases
        self.task_phases = self.a.task_phases
        self.torque_limits, self.units = self.a.torque_limits, self.a.units
        self.jacobians = {**self.a.jacobians, **self.b.jacobians}
        self.posture_costs = [*self.a.posture_costs, *self.b.posture_costs]
        self.posture_weights = np.concatenate([self.a.posture_weights, self.b.posture_weights])

    @property
    def evaluation_time_s(self) -> float:
        """Wall time in both steps' Python evaluators (s)."""
        return self.a.evaluation_time_s + self.b.evaluation_time_s

    @evaluation_time_s.setter
    def evaluation_time_s(self, value: float) -> None:
        self.a.evaluation_time_s, self.b.evaluation_time_s = value, 0.0

    hermite_weights = staticmethod(StepTranscription.hermite_weights)

    def _quadrature_weights(self) -> np.ndarray:
        return self.a._quadrature_weights()

    def cost_terms(self, x) -> dict[str, float]:
        """The pair's cost per step (the mean of both steps' :meth:`cost_terms`, N^2 m^2 s):
        comparable with a one-step gait's."""
        a, b = self.a.cost_terms(x), self.b.cost_terms(x)
        return {name: (a[name] + b[name]) / 2 for name in a}

    # --- primal-dual start from a one-step gait ------------------------------------------------
    def start_from_step(self, decision: np.ndarray, multipliers: tuple,
                        step: StepTranscription) -> tuple[np.ndarray, tuple]:  # fmt: skip
        """The pair's decision vector and IPOPT multipliers from a one-step solution of
        ``step`` (same knots, stance and step time): the step's values for both A and B, its
        periodicity multipliers on both couplings, 0 on the pin.

        Rows are matched binding by binding: a binding of the pair in step A or B is the
        one-step binding of the same kind over the same local variables (the n-th of them,
        in the order added); IPOPT's rows follow the program's binding order
        (:class:`optimize.nlp.ProgramNlp`).
        """
        n = step.prog.num_vars()
        if self.prog.num_vars() != 2 * n:
            raise ValueError("the one-step transcription does not match the pair's steps")
        mult_g, mult_x_L, mult_x_U = multipliers
        one_step = _row_ranges(step.prog, lambda index: tuple(sorted(index)))
        periodicity = {key: one_step[(*key, 0)]
                       for key in map(lambda b: _binding_key(step.prog, b),
                                      step.periodicity_bindings)}  # fmt: skip

        def local(index):
            index = np.asarray(index)
            side = "a" if (index < n).all() else "b" if (index >= n).all() else "coupling"
            return side, tuple(sorted(index % n))

        pair = _row_ranges(self.prog, local)
        g = np.zeros(sum(len(rows) for rows in pair.values()))
        for (kind, (side, index), count), rows in pair.items():
            if side == "coupling":  # that pair of ends' periodicity in one step; the pin: none
                match = periodicity.get((kind, index))
            else:
                match = one_step.get((kind, index, count))
            if match is not None:
                g[rows] = mult_g[match]
        x0 = np.concatenate([decision, decision])
        return x0, (g, np.concatenate([mult_x_L, mult_x_L]), np.concatenate([mult_x_U, mult_x_U]))


def _binding_key(prog, binding) -> tuple:
    index = prog.FindDecisionVariableIndices(binding.variables())
    return type(binding.evaluator()).__name__, tuple(sorted(index))


def _row_ranges(prog, locate) -> dict:
    """IPOPT's constraint rows of each binding of ``prog`` (every one but the bounding boxes),
    keyed by (evaluator type, ``locate(variable indices)``, how many came before it with that
    same key)."""
    ranges, seen, row = {}, {}, 0
    for binding in prog.GetAllConstraints():
        evaluator = binding.evaluator()
        if isinstance(evaluator, BoundingBoxConstraint):
            continue
        where = locate(prog.FindDecisionVariableIndices(binding.variables()))
        head = (type(evaluator).__name__, where)
        count = seen.get(head, 0)
        seen[head] = count + 1
        ranges[(*head, count)] = np.arange(row, row + evaluator.num_constraints())
        row += evaluator.num_constraints()
    return ranges
