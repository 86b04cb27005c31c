"""3D-LIP walking-pattern generator: the paper's Table 1 algorithm.

1. Set ``Tsup``, the table ``(s_x, s_y, s_theta)``, the initial CoM state (given, or the
   start of the phase-0 walk primitive) and the initial support foot ``p*^(0) = p^(0)`` (not
   modified: the robot already stands on it).
2. ``T := 0``, ``n := 0``.
3. Move the LIP from ``T`` to ``T + Tsup`` about ``p*^(n)`` (closed form, no integration error).
4. ``T := T + Tsup``, ``n := n + 1``.
5. Next reference footstep ``p^(n)`` (rotated by the heading ``theta^(n)``).
6. Next walk primitive ``(xbar^(n), ybar^(n))`` from row ``n + 1``, rotated by ``theta^(n+1)``.
7. Target state ``x^d = p^(n) + xbar^(n)``, ``v^d = vbar^(n)`` on each axis.
8. Modified placement ``p*^(n)`` minimising ``N``. 9. Back to 3.

The loop runs the N phases of a table with N rows; phase ``n`` needs row ``n + 1``, so the
last footstep ``p^(N)`` has no walk primitive after it and is placed at its reference (it is
the final touch-down, where the plan ends). Heights follow :mod:`planning.lip.stairs`, swing
feet :mod:`planning.lip.swing`, and the result is checked by :mod:`planning.lip.feasibility`.
"""

from __future__ import annotations

import numpy as np

from planning.lip.feasibility import check_plan, check_step_table
from planning.lip.footsteps import (
    WalkTarget,
    footstep_headings_rad,
    footstep_side,
    lateral_sign,
    modified_foot_placement,
    reference_footsteps_m,
    rotation,
    terminal_state,
    walk_target,
)
from planning.lip.pendulum import ConstraintPlane, StepHyperbolics, time_constant_s
from planning.lip.plan import Footstep, LipPlan, SupportPhase
from planning.lip.scenario import Scenario
from planning.lip.stairs import boundary_com_heights_m, phase_plane
from planning.lip.swing import SwingTrajectory


def _initial_swing_foot(scenario: Scenario) -> Footstep:
    """Return the foot lifted in phase 0 (footstep -1), beside footstep 0 unless given."""
    initial = scenario.initial
    side = footstep_side(-1, initial.first_support)
    if initial.swing_foot_xy_m is None:
        across = np.array([0.0, lateral_sign(side) * scenario.steps[0].sy_m])
        xy = np.asarray(initial.support_foot_xy_m) + rotation(scenario.initial_heading_rad) @ across
    else:
        xy = np.asarray(initial.swing_foot_xy_m, dtype=float)
    point = (float(xy[0]), float(xy[1]))
    return Footstep(-1, side, point, point, initial.ground_height_m, scenario.initial_heading_rad)


def _support_phases(
    scenario: Scenario,
    constants: StepHyperbolics,
    targets: list[WalkTarget],
    com_xy: np.ndarray,
    com_v: np.ndarray,
    grounds: list[float],
) -> tuple[list[np.ndarray], list[tuple[np.ndarray, np.ndarray, WalkTarget, ConstraintPlane]]]:
    """Run steps 3-9 of Table 1 over all phases.

    Args:
        scenario: The request.
        constants: Support-phase constants.
        targets: Walk-primitive target of each phase.
        com_xy: CoM position at t = 0, world xy, metres.
        com_v: CoM velocity at t = 0, world xy, m/s.
        grounds: Ground heights of footsteps -1..N, metres.

    Returns:
        The placements ``p*^(0..N-1)`` (world xy, metres) and, per phase, its start CoM
        position and velocity, target and constraint plane.
    """
    zc = scenario.pendulum.com_height_m
    boundary_z = boundary_com_heights_m(grounds, zc)
    weights = scenario.foot_placement
    com_z = float(boundary_z[0])
    placed = [np.asarray(scenario.initial.support_foot_xy_m, dtype=float)]
    phase_data = []
    for n, target in enumerate(targets):
        if n > 0:
            placed.append(
                modified_foot_placement(
                    com_xy,
                    com_v,
                    target,
                    constants,
                    weights.weight_position,
                    weights.weight_velocity,
                )
            )
        end_xy, end_v = terminal_state(com_xy, com_v, placed[n], constants)
        plane = phase_plane(
            phase_index=n,
            pivot_xy_m=placed[n],
            pivot_ground_m=grounds[n + 1],
            com_height_m=zc,
            start_m=[*com_xy, com_z],
            end_m=[*end_xy, boundary_z[n + 1]],
        )
        phase_data.append((com_xy, com_v, target, plane))
        com_xy, com_v, com_z = end_xy, end_v, float(boundary_z[n + 1])
    return placed, phase_data


def generate_plan(scenario: Scenario) -> LipPlan:
    """Generate the walking pattern of ``scenario``.

    Raises:
        InfeasiblePlanError: If a table row, or a modified footstep, is beyond the leg reach,
            or the CoM cannot follow a height change.
    """
    check_step_table(scenario)
    pendulum = scenario.pendulum
    tc_s = time_constant_s(pendulum.com_height_m, pendulum.gravity_mps2)
    constants = StepHyperbolics.from_support_time(tc_s=tc_s, support_time_s=pendulum.support_time_s)
    rows = scenario.steps
    first = scenario.initial.first_support
    headings = footstep_headings_rad(rows, scenario.initial_heading_rad)
    reference = reference_footsteps_m(
        rows, scenario.initial.support_foot_xy_m, scenario.initial_heading_rad, first
    )
    swing_start = _initial_swing_foot(scenario)
    grounds = [swing_start.ground_height_m, scenario.initial.ground_height_m]
    grounds += [row.ground_height_m for row in rows]

    targets = [
        walk_target(
            reference[n], rows[n], float(headings[n + 1]), footstep_side(n + 1, first), constants
        )
        for n in range(len(rows))
    ]
    if scenario.initial.com_start == "walk_primitive":
        com_xy, com_v = targets[0].start_state(reference[0])
    else:
        com_xy = np.asarray(scenario.initial.com_xy_m, dtype=float)
        com_v = np.asarray(scenario.initial.com_velocity_xy_mps, dtype=float)
    placed, phase_data = _support_phases(scenario, constants, targets, com_xy, com_v, grounds)
    placed.append(reference[-1])

    footsteps = tuple(
        Footstep(
            index=n,
            side=footstep_side(n, first),
            reference_xy_m=(float(reference[n][0]), float(reference[n][1])),
            modified_xy_m=(float(placed[n][0]), float(placed[n][1])),
            ground_height_m=grounds[n + 1],
            heading_rad=float(headings[n]),
        )
        for n in range(len(rows) + 1)
    )
    lifted = (swing_start, *footsteps)
    phases = tuple(
        SupportPhase(
            index=n,
            start_time_s=n * pendulum.support_time_s,
            duration_s=pendulum.support_time_s,
            tc_s=tc_s,
            com_start_xy_m=(float(start_xy[0]), float(start_xy[1])),
            com_start_velocity_xy_mps=(float(start_v[0]), float(start_v[1])),
            target=target,
            plane=plane,
            swing=SwingTrajectory(
                start_m=tuple(map(float, lifted[n].position_m)),
                end_m=tuple(map(float, footsteps[n + 1].position_m)),
                start_yaw_rad=lifted[n].heading_rad,
                end_yaw_rad=footsteps[n + 1].heading_rad,
                duration_s=pendulum.support_time_s,
                clearance_m=scenario.swing.clearance_m,
            ),
        )
        for n, (start_xy, start_v, target, plane) in enumerate(phase_data)
    )
    plan = LipPlan(scenario, footsteps, swing_start, phases)
    check_plan(plan)
    return plan
