"""Leg-reach feasibility of a step table and of a generated plan.

Criterion: the hip is taken at the CoM (Cassie's hip-pitch joints sit within a few centimetres
of its CoM height; the lateral hip offset of about 0.135 m is neglected, which is conservative
for the stance leg), and no foot on the ground may be farther than ``max_leg_length_m`` from it.

* Table check, before generation: at the touch-down of footstep ``n`` the reference CoM is at
  the end of the walk primitive, half-way between footsteps ``n - 1`` and ``n`` and ``zc``
  above their mean ground height. So the half step ``sqrt(sx^2 + sy^2) / 2`` must not exceed
  the horizontal reach ``sqrt(L^2 - (zc + |dz| / 2)^2)``, ``dz`` being the height change.
* Plan check, after generation (the modified placement p* moves feet): the distance from the
  CoM to the stance foot during each phase, and to the initial swing foot at t = 0, must not
  exceed ``L``.
"""

from __future__ import annotations

import math

import numpy as np

from planning.errors import PlanningInputError
from planning.lip.plan import LipPlan
from planning.lip.scenario import Scenario

_SAMPLES_PER_PHASE = 101
_TOLERANCE_M = 1e-9


class InfeasiblePlanError(PlanningInputError):
    """Raised when a table or its plan is physically impossible for the legs."""


def horizontal_reach_m(*, max_leg_length_m: float, drop_m: float) -> float:
    """Return the horizontal reach ``sqrt(L^2 - drop^2)`` of a leg, metres (0 if drop >= L).

    >>> round(horizontal_reach_m(max_leg_length_m=1.0, drop_m=0.85), 4)
    0.5268
    """
    return math.sqrt(max(max_leg_length_m**2 - drop_m**2, 0.0))


def check_step_table(scenario: Scenario) -> None:
    """Raise :class:`InfeasiblePlanError` naming the first table row the legs cannot reach."""
    leg_m = scenario.limits.max_leg_length_m
    zc = scenario.pendulum.com_height_m
    previous_ground_m = scenario.initial.ground_height_m
    for n, row in enumerate(scenario.steps, start=1):
        rise_m = row.ground_height_m - previous_ground_m
        drop_m = zc + abs(rise_m) / 2.0
        half_step_m = math.hypot(row.sx_m, row.sy_m) / 2.0
        reach_m = horizontal_reach_m(max_leg_length_m=leg_m, drop_m=drop_m)
        if drop_m >= leg_m or half_step_m > reach_m + _TOLERANCE_M:
            raise InfeasiblePlanError(
                f"steps row n={n}: half step {half_step_m:.3f} m (sx_m={row.sx_m}, "
                f"sy_m={row.sy_m}, rise {rise_m:+.3f} m) exceeds the leg reach "
                f"{reach_m:.3f} m = sqrt({leg_m}^2 - ({zc} + {abs(rise_m):.3f}/2)^2)"
            )
        previous_ground_m = row.ground_height_m


def check_plan(plan: LipPlan) -> None:
    """Raise :class:`InfeasiblePlanError` if a foot on the ground is beyond the leg length."""
    leg_m = plan.scenario.limits.max_leg_length_m
    first = plan.phases[0]
    start_com, _ = first.com_state(0.0)
    swing_distance_m = float(np.linalg.norm(start_com - plan.initial_swing_foot.position_m))
    if swing_distance_m > leg_m + _TOLERANCE_M:
        raise InfeasiblePlanError(
            f"initial.swing_foot_xy_m is {swing_distance_m:.3f} m from the initial CoM, "
            f"beyond limits.max_leg_length_m = {leg_m} m"
        )
    for phase in plan.phases:
        foot = plan.footsteps[phase.index]
        times = np.linspace(0.0, phase.duration_s, _SAMPLES_PER_PHASE)
        distances = [np.linalg.norm(phase.com_state(t)[0] - foot.position_m) for t in times]
        worst_m = float(max(distances))
        if worst_m > leg_m + _TOLERANCE_M:
            raise InfeasiblePlanError(
                f"phase n={phase.index}: the CoM gets {worst_m:.3f} m from stance footstep "
                f"{foot.index} (moved {foot.adjustment_m:.3f} m by p*), beyond "
                f"limits.max_leg_length_m = {leg_m} m"
            )
