"""The model report behind ``python -m cassie_model info``: mass, sizes, leg length, standing."""

from __future__ import annotations

import numpy as np

from cassie_model.builder import VARIANTS, make_plant
from cassie_model.coordinates import CassieCoordinates
from cassie_model.kinematics import CassieKinematics, closed_form_leg_length_m
from cassie_model.standing import solve_standing_pose, static_torques

LEG_LENGTH_KNEES_RAD = np.round(np.arange(-0.7, -2.4 - 1e-9, -0.1), 10)
"""Knee angles (rad) of the leg-length table: -0.7 to -2.4 in steps of 0.1."""


def leg_length_table(plant, knees_rad=LEG_LENGTH_KNEES_RAD) -> list[dict[str, float]]:
    """FK leg length (rods closed, springs at rest) against the closed form, per knee angle."""
    kin = CassieKinematics(plant)
    context = plant.CreateDefaultContext()
    rows = []
    for knee in knees_rad:
        plant.GetJointByName("knee_left").set_angle(context, float(knee))
        tarsus = kin.close_rod(context, "left")
        fk = float(kin.leg_quantities(context, "left")["length"])
        rows.append(
            {
                "knee_rad": float(knee),
                "tarsus_rad": tarsus,
                "fk_length_m": fk,
                "closed_form_length_m": float(closed_form_leg_length_m(knee)),
            }
        )
    return rows


def model_info(*, knee_rad: float | None = -1.2, pelvis_height_m: float | None = None,
               stance_width_m: float = 0.27, progress=None) -> dict:  # fmt: skip
    """Everything ``info --json`` prints (SI units).

    Args:
        knee_rad, pelvis_height_m, stance_width_m: the standing pose (one of the first two).
        progress: optional callable taking a stage name, for a progress bar.
    """
    step = progress or (lambda _stage: None)
    step("variants")
    plants = {v: make_plant(variant=v) for v in VARIANTS}
    fixed = plants["fixed"]
    context = fixed.CreateDefaultContext()
    step("leg length")
    rows = leg_length_table(fixed)
    step("standing pose")
    pose = solve_standing_pose(
        knee_rad=knee_rad if pelvis_height_m is None else None,
        pelvis_height_m=pelvis_height_m,
        stance_width_m=stance_width_m,
        plant=fixed,
    )
    step("static torques")
    statics = static_torques(pose.q, plant=fixed)
    coords = CassieCoordinates(fixed)
    errors = [abs(r["fk_length_m"] - r["closed_form_length_m"]) for r in rows]
    by_motor = dict.fromkeys(coords.actuator_names)
    return {
        "total_mass_kg": fixed.CalcTotalMass(context),
        "num_actuators": fixed.num_actuators(),
        "variants": {
            v: {"positions": p.num_positions(), "velocities": p.num_velocities()}
            for v, p in plants.items()
        },
        "leg_length": rows,
        "leg_length_max_error_m": max(errors),
        "standing": {
            "knee_rad": pose.knee_rad,
            "stance_width_m": stance_width_m,
            "pelvis_height_m": pose.pelvis_height_m,
            "com_height_m": float(pose.com_W_m[2]),
            "rod_closure_residual_m": pose.rod_closure_residual_m,
            "foot_height_residual_m": pose.contact_height_max_m,
            "joint_angles_rad": {k: float(v) for k, v in coords.joint_positions(pose.q).items()},
            "gravity_torque_Nm": dict(zip(by_motor, statics.u_Nm.tolist(), strict=True)),
            "gravity_torque_ratio": dict(zip(by_motor, statics.torque_ratio.tolist(), strict=True)),
            "contact_normal_force_N": statics.contact_forces_N[:, 2].tolist(),
            "statics_residual": statics.equilibrium_residual,
            "within_friction_cone": statics.friction_ok,
        },
    }
