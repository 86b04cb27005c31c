"""JSON-ready summaries of a :class:`~planning.lip.plan.LipPlan`, its full-model playback and
the playback's inverse dynamics (world frame, SI units)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from planning.lip.dynamics import DynamicEvaluation, LimitViolation
from planning.lip.pendulum import orbital_energy
from planning.lip.plan import Footstep, LipPlan, SupportPhase
from planning.lip.playback import Playback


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


def playback_report(playback: Playback) -> dict[str, Any]:
    """Return the full-model kinematic playback's settings and IK residuals as JSON types."""
    residuals = playback.residuals
    return {
        "status": "ok",
        "kind": "kinematic playback: inverse kinematics per sample, not a dynamic simulation",
        "model": "cassie fixed-spring (springs rigid at rest, achilles rods closed)",
        "constraints": "whole-robot CoM on the LIP CoM; sole midpoints on the stance footstep "
        "and the swing trajectory, sole lines level along the foot yaws; pelvis upright at the "
        "mean of the two foot yaws; joint limits",
        "sample_rate_hz": playback.sample_rate_hz,
        "samples": int(sum(len(phase.times_s) for phase in playback.phases)),
        "ik_residuals": {
            "foot_position_max_m": residuals.foot_position_max_m,
            "rod_closure_max_m": residuals.rod_closure_max_m,
            "com_max_m": residuals.com_max_m,
            "pelvis_orientation_max_rad": residuals.pelvis_orientation_max_rad,
            "joint_limit_violation_max_rad": residuals.joint_limit_violation_max_rad,
        },
    }


def dynamics_report(evaluation: DynamicEvaluation) -> dict[str, Any]:
    """Return the inverse-dynamics baseline (cost, violations, residuals) as JSON types.

    Sign convention of every ``*_violation*``: positive means violated, negative is a margin.
    """
    ratio = evaluation.torque_ratio_max
    base_moment = np.linalg.norm(evaluation.base_residual[:, :3], axis=1)
    base_force = np.linalg.norm(evaluation.base_residual[:, 3:], axis=1)
    per_phase = zip(evaluation.cost_torque, evaluation.cost_posture, strict=True)
    return {
        "kind": "inverse dynamics of the kinematic playback, stance toe points and rods in "
        "contact; joint rows exact, base rows least squares; unilateral and friction not imposed",
        "differentiation": "per phase, derivative of the interpolating quintic spline of q "
        "(quaternion rate to angular velocity by MapQDotToVelocity), then of v",
        "cost": {
            "units": "N^2 m^2 s",
            "total": float(evaluation.cost_torque.sum() + evaluation.cost_posture.sum()),
            "torque": float(evaluation.cost_torque.sum()),
            "posture": float(evaluation.cost_posture.sum()),
            "per_phase": [
                {"phase": n, "torque": float(torque), "posture": float(posture)}
                for n, (torque, posture) in enumerate(per_phase)
            ],
        },
        "max_torque_ratio": float(ratio.max()),
        "torque_ratio_by_motor": dict(zip(evaluation.motor_names, ratio.tolist(), strict=True)),
        "torque_violation": float(ratio.max() - 1.0),
        "friction_coefficient": evaluation.friction_coefficient,
        "friction_violation_N": evaluation.friction_violation_N,
        "foot_friction_violation_N": evaluation.foot_friction_violation_N,
        "min_normal_force_N": evaluation.min_normal_force_N,
        "unilateral_violation_N": -evaluation.min_normal_force_N,
        "base_residual": {
            "about": "stance sole midpoint, world frame",
            "max_moment_Nm": float(base_moment.max()),
            "rms_moment_Nm": float(np.sqrt(np.mean(base_moment**2))),
            "max_force_N": float(base_force.max()),
        },
        "joint_equation_residual_max": evaluation.joint_residual_max,
        "com_velocity_error_max_mps": evaluation.com_velocity_error_max_mps,
        "samples": len(evaluation.times_s),
    }


def dynamics_summary(evaluation: DynamicEvaluation) -> dict[str, float]:
    """Return the headline numbers of :func:`dynamics_report` (for a one-line summary)."""
    report = dynamics_report(evaluation)
    return {
        "cost_total": round(report["cost"]["total"], 3),
        "max_torque_ratio": round(report["max_torque_ratio"], 4),
        "friction_violation_N": round(report["friction_violation_N"], 3),
        "unilateral_violation_N": round(report["unilateral_violation_N"], 3),
        "base_residual_max_moment_Nm": round(report["base_residual"]["max_moment_Nm"], 4),
    }


def violations_report(violations: tuple[LimitViolation, ...]) -> list[dict[str, Any]]:
    """Return each broken limit with its worst figure as JSON types (see
    :class:`~planning.lip.dynamics.LimitViolation` for the units of ``value``)."""
    return [
        {"kind": v.kind, "value": v.value, "time_s": v.time_s, "where": v.where} for v in violations
    ]


def violations_line(violations: tuple[LimitViolation, ...]) -> str:
    """One line naming each broken limit and its worst figure."""
    texts = {
        "torque_limit_exceeded": "motor torque {value:.2f} times its limit ({where})",
        "pulling_contact": "pulling normal force {value:.1f} N ({where})",
        "friction_exceeded": "friction cone exceeded by {value:.1f} N ({where})",
    }
    parts = [
        texts[v.kind].format(value=v.value, where=v.where) + f" at t = {v.time_s:.3f} s"
        for v in violations
    ]
    return "the full-model playback breaks its limits: " + "; ".join(parts)
