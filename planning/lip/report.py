"""JSON-ready summary of a :class:`~planning.lip.plan.LipPlan` (world frame, SI units)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from planning.lip.pendulum import orbital_energy
from planning.lip.plan import Footstep, LipPlan, SupportPhase


def _vector(values: Any) -> list[float]:
    return [float(v) for v in np.asarray(values, dtype=float).ravel()]


def _footstep(footstep: Footstep) -> dict[str, Any]:
    return {
        "index": footstep.index,
        "side": footstep.side,
        "reference_xy_m": _vector(footstep.reference_xy_m),
        "modified_xy_m": _vector(footstep.modified_xy_m),
        "adjustment_m": footstep.adjustment_m,
        "ground_height_m": footstep.ground_height_m,
        "heading_deg": math.degrees(footstep.heading_rad),
    }


def _phase(plan: LipPlan, phase: SupportPhase, samples: int) -> dict[str, Any]:
    times = np.linspace(0.0, phase.duration_s, samples)
    com = np.array([phase.com_state(t)[0] for t in times])
    com_speed = [np.linalg.norm(phase.com_state(t)[1]) for t in times]
    swing, swing_velocity, _ = phase.swing.state(times)
    end_position, end_velocity = phase.com_state(phase.duration_s)
    pivot = np.asarray(phase.plane.pivot_xy_m)
    energy = orbital_energy(
        np.asarray(phase.com_start_xy_m) - pivot, phase.com_start_velocity_xy_mps, phase.tc_s
    )
    stance = plan.footsteps[phase.index]
    return {
        "index": phase.index,
        "start_time_s": phase.start_time_s,
        "end_time_s": phase.end_time_s,
        "stance_footstep": stance.index,
        "stance_side": stance.side,
        "plane": {
            "slope_x": phase.plane.slope_x,
            "slope_y": phase.plane.slope_y,
            "intercept_m": phase.plane.world_intercept_m(),
            "height_above_stance_foot_m": phase.plane.height_m - stance.ground_height_m,
        },
        "target": {
            "com_xy_m": _vector(phase.target.position_m),
            "com_velocity_xy_mps": _vector(phase.target.velocity_mps),
        },
        "com": {
            "end_position_m": _vector(end_position),
            "end_velocity_mps": _vector(end_velocity),
            "z_min_m": float(com[:, 2].min()),
            "z_max_m": float(com[:, 2].max()),
            "max_speed_mps": float(max(com_speed)),
            "orbital_energy_xy_m2ps2": _vector(energy),
        },
        "swing": {
            "from_footstep": phase.index - 1,
            "to_footstep": phase.index + 1,
            "lift_off_m": _vector(phase.swing.start_m),
            "touch_down_m": _vector(phase.swing.end_m),
            "apex_height_m": float(swing[:, 2].max()),
            "clearance_m": phase.swing.clearance_m,
            "max_speed_mps": float(np.linalg.norm(swing_velocity, axis=1).max()),
        },
    }


def plan_report(plan: LipPlan, *, samples_per_phase: int = 81) -> dict[str, Any]:
    """Return the plan as plain JSON types.

    Contents: parameters; footsteps (reference and modified, with the initial swing foot);
    the CoM state at every step boundary (just after the touch-down: the vertical velocity
    jumps there when the constraint plane changes); a per-phase summary (constraint plane, target,
    CoM and swing extremes, orbital energy); and trajectories sampled every
    ``scenario.output.sample_period_s`` seconds.

    Args:
        plan: The generated plan.
        samples_per_phase: Samples per phase used for the extremes in the phase summary.
    """
    scenario = plan.scenario
    pendulum = scenario.pendulum
    boundaries = []
    for n, time_s in enumerate(plan.boundary_times_s):
        sample = plan.sample(time_s)
        boundaries.append(
            {
                "index": n,
                "time_s": time_s,
                "com_position_m": _vector(sample.com_position_m),
                "com_velocity_mps": _vector(sample.com_velocity_mps),
            }
        )
    samples = [plan.sample(float(t)) for t in plan.sample_times_s(scenario.output.sample_period_s)]
    final = plan.sample(plan.duration_s)
    return {
        "scenario": scenario.name,
        "description": scenario.description,
        "frame": "world: x forward at zero heading, y left, z up; metres, seconds",
        "parameters": {
            "com_height_m": pendulum.com_height_m,
            "support_time_s": pendulum.support_time_s,
            "gravity_mps2": pendulum.gravity_mps2,
            "tc_s": plan.phases[0].tc_s,
            "first_support": scenario.initial.first_support,
            "com_start": scenario.initial.com_start,
            "weight_position": scenario.foot_placement.weight_position,
            "weight_velocity": scenario.foot_placement.weight_velocity,
            "clearance_m": scenario.swing.clearance_m,
            "max_leg_length_m": scenario.limits.max_leg_length_m,
        },
        "summary": {
            "steps": len(scenario.steps),
            "duration_s": plan.duration_s,
            "final_com_position_m": _vector(final.com_position_m),
            "final_heading_deg": math.degrees(plan.final_heading_rad),
            "max_adjustment_m": max(footstep.adjustment_m for footstep in plan.footsteps),
        },
        "initial_swing_foot": _footstep(plan.initial_swing_foot),
        "footsteps": [_footstep(footstep) for footstep in plan.footsteps],
        "boundaries": boundaries,
        "phases": [_phase(plan, phase, samples_per_phase) for phase in plan.phases],
        "trajectory": {
            "period_s": scenario.output.sample_period_s,
            "time_s": [s.time_s for s in samples],
            "stance_footstep": [s.stance_index for s in samples],
            "com_position_m": [_vector(s.com_position_m) for s in samples],
            "com_velocity_mps": [_vector(s.com_velocity_mps) for s in samples],
            "swing_foot_m": [_vector(s.swing_foot_m) for s in samples],
            "swing_foot_velocity_mps": [_vector(s.swing_foot_velocity_mps) for s in samples],
        },
    }
