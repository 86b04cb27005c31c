"""The walking controller: phase and stance switching, commands and pushes, regulation signs,
fast outputs, foot-load sensing, closed-loop walks of the compliant Cassie, and the
``python -m gaitlib.simulate`` CLI.

The walks use ``tests/data/walking/gait_p0_50``: an 8-knot 0.5 m/s gait solved with
``optimize.solve --knots 8`` and ``posture_weight: 30000`` (the default weight gives this
coarse problem a 50 deg forward torso lean); the CLI tests build a one-gait library from it.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from browser import cassie_pixel_fraction, screenshot
from cli_runner import run_main

import gaitlib.simulate as simulate_cli
from cassie_model.coordinates import CassieCoordinates
from cassie_model.outputs import VirtualOutputs
from control.commands import (
    CommandError,
    CommandSchedule,
    Push,
    PushForce,
    ScheduleSource,
    VelocityCommand,
    load_schedule,
    parse_push,
    schedule_from_entries,
)
from control.estimation import FootLoadEstimator, VelocityEstimator
from control.output_kinematics import OutputKinematics
from control.phase import PhaseConfig, StepPhase
from control.regulation import (
    RegulationConfig,
    keep_foot_depth,
    lateral_kp,
    library_offsets,
    lip_foot_offset_H,
    sagittal_error_mps,
    sagittal_proportional_rad,
)
from control.run import RunConfig, _measured_speed, _yaw_rate, initial_state, run_walking
from control.simulation import build_simulation, make_simulator
from control.standing_controller import StandingController, standing_setpoint
from control.state_kinematics import StateKinematics
from control.walking_controller import WalkingConfig
from gaitlib.core.builder import build_library
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import DEFAULT_CACHE_DIR
from gaitlib.core.virtual_constraints import fit_gait
from optimize.gait import Gait


@pytest.fixture(scope="module")
def gait(walking_gait) -> Gait:
    return walking_gait


@pytest.fixture(scope="module")
def library(gait) -> GaitLibrary:
    return GaitLibrary([fit_gait(gait)], gaits=[gait])


# --- phase and stance switching ------------------------------------------------------------


def test_phase_saturates_and_touchdown_needs_half_a_step():
    config = PhaseConfig(step_time_s=0.4, touchdown_min_phase=0.5, max_phase=1.2,
                         touchdown_hold_s=0.0)  # fmt: skip
    phase = StepPhase(config)
    assert phase.tau(0.1) == pytest.approx(0.25) and phase.tau(0.5) == 1.0
    assert not phase.update(0.19, swing_force_N=500.0)  # tau < 0.5: a scuff, not touchdown
    assert phase.stance == "right" and phase.steps == 0
    assert not phase.update(0.25, swing_force_N=10.0)  # below the threshold
    assert phase.update(0.25, swing_force_N=100.0)
    assert (phase.stance, phase.step_start_s, phase.steps) == ("left", 0.25, 1)
    assert phase.tau(0.25) == 0.0


def test_touchdown_force_must_hold():
    phase = StepPhase(PhaseConfig(touchdown_force_N=35.0, touchdown_hold_s=0.004))
    ticks = 0.3 + 1e-3 * np.arange(9)
    forces = [50, 50, 50, 10, 50, 50, 50, 50, 50]  # a 3 ms spike, then a landing
    switched = [phase.update(t, f) for t, f in zip(ticks, forces, strict=True)]
    assert switched == [False] * 8 + [True]  # loaded from tick 4, held 4 ms at tick 8
    assert phase.stance == "left" and phase.loaded_since_s is None


def test_a_force_with_the_foot_in_the_air_is_not_touchdown():
    phase = StepPhase(PhaseConfig(touchdown_hold_s=0.0, touchdown_max_clearance_m=0.03))
    assert not phase.update(0.3, swing_force_N=40.0, clearance_m=0.13)  # a braking swing leg
    assert phase.loaded_since_s is None and phase.stance == "right"
    assert phase.update(0.31, swing_force_N=40.0, clearance_m=0.005)
    assert phase.stance == "left"


def test_stance_switches_at_the_phase_limit_without_touchdown():
    phase = StepPhase(PhaseConfig())
    assert not phase.update(0.399, swing_force_N=0.0)
    assert phase.update(0.4, swing_force_N=0.0)  # tau = 1, the default limit
    assert phase.update(0.8, swing_force_N=0.0) and phase.stance == "right"
    assert phase.steps == 2
    late = StepPhase(PhaseConfig(max_phase=1.2))
    assert not late.update(0.479, swing_force_N=0.0) and late.update(0.48, swing_force_N=0.0)


def test_bad_phase_config_is_refused():
    with pytest.raises(ValueError, match="touchdown_min_phase"):
        PhaseConfig(max_phase=0.9)


# --- commands and pushes -------------------------------------------------------------------


def test_schedule_is_piecewise_constant(tmp_path):
    path = tmp_path / "schedule.yaml"
    path.write_text(
        "- {time_s: 0, vx_mps: 0.3}\n- {time_s: 5, vx_mps: 0.5, vy_mps: 0.1, yaw_rate_radps: 0.2}\n"
    )
    schedule = load_schedule(path)
    assert schedule.at(0.0) == VelocityCommand(0.3) == schedule.at(4.99)
    assert schedule.at(5.0) == VelocityCommand(0.5, 0.1, 0.2) == schedule.at(100.0)
    assert schedule.speeds_mps() == [0.3, 0.5]
    assert CommandSchedule.constant(VelocityCommand(0.4)).at(7.0).vx_mps == 0.4


def test_schedule_source_outputs_the_command_in_force():
    """The Drake source gives ``schedule.at(t)`` before, at and between its times and after."""
    schedule = CommandSchedule(
        times_s=(0.5, 1.0, 2.0),
        commands=(VelocityCommand(0.1), VelocityCommand(0.2, 0.1), VelocityCommand(-0.3, 0, 0.2)),
    )
    source = ScheduleSource(schedule)
    context = source.CreateDefaultContext()
    for t in (0.0, 0.5, 0.7, 1.0, 1.5, 2.0, 2.5, 10.0):
        context.SetTime(t)
        output = source.GetOutputPort("velocity_command").Eval(context)
        np.testing.assert_array_equal(output, schedule.at(t).as_array(), err_msg=f"t = {t}")


@pytest.mark.parametrize(
    "entries, message",
    [
        ({"time_s": 0, "vx_mps": 0.3}, "must be a list"),
        ([], "non-empty list"),
        ([{"time_s": 0}], r"entries\[0\] is missing keys \['vx_mps'\]"),
        ([{"time_s": 0, "vx_mps": 0.3, "speed": 1}], r"entries\[0\] has unknown keys \['speed'\]"),
        ([{"time_s": 0, "vx_mps": "fast"}], r"entries\[0\].vx_mps must be a number, got 'fast'"),
        (
            [{"time_s": 0, "vx_mps": 0.3}, {"time_s": [1], "vx_mps": 0.3}],
            r"time_s must be a number",
        ),
        ([{"time_s": float("inf"), "vx_mps": 0.3}], r"entries\[0\].time_s must be a finite number"),
        ([{"time_s": 1, "vx_mps": 0.3}, {"time_s": 1, "vx_mps": 0.4}], "increase strictly"),
        ([{"time_s": 0, "vx_mps": float("nan")}], "not finite"),
    ],
)
def test_malformed_schedules_are_refused(entries, message):
    with pytest.raises(CommandError, match=message):
        schedule_from_entries(entries)


def test_schedule_file_names_an_unknown_key_and_a_wrong_type(tmp_path):
    path = tmp_path / "schedule.yaml"
    path.write_text("- {time_s: 0, vx_mps: 0.3, vz_mps: 0.1}\n")
    with pytest.raises(
        CommandError, match=r"schedule .*: entries\[0\] has unknown keys \['vz_mps'\]"
    ):
        load_schedule(path)
    path.write_text("- {time_s: 0, vx_mps: [0.3]}\n")
    with pytest.raises(CommandError, match=r"entries\[0\].vx_mps must be a number, got \[0.3\]"):
        load_schedule(path)
    path.write_bytes(b"- {time_s: 0, vx_mps: 0.3} # \xe9\n")
    with pytest.raises(CommandError, match="not UTF-8 text"):
        load_schedule(path)


def test_pushes_parse_and_act_on_the_pelvis_only_while_on(compliant_plant):
    assert parse_push("50:2:0.2:y") == Push(50.0, 2.0, 0.2, 90.0)
    assert parse_push("30:1:0.1:-45").direction_deg == -45.0
    for bad in ("50:2:0.2", "50:2:0:x", "a:2:0.2:x", "50:2:0.2:up"):
        with pytest.raises(CommandError):
            parse_push(bad)
    push = parse_push("40:1:0.5:-x")
    np.testing.assert_allclose(push.force_W(1.2), [-40.0, 0.0, 0.0], atol=1e-12)
    assert not push.force_W(1.5).any() and not push.force_W(0.99).any()
    system = PushForce(compliant_plant, [push])
    context = system.CreateDefaultContext()
    context.SetTime(1.2)
    (force,) = system.get_output_port(0).Eval(context)
    assert force.body_index == compliant_plant.GetBodyByName("pelvis").index()
    np.testing.assert_allclose(force.F_Bq_W.translational(), [-40.0, 0.0, 0.0], atol=1e-12)
    context.SetTime(2.0)
    assert system.get_output_port(0).Eval(context) == []


def test_a_push_reaches_the_plant(compliant_plant):
    sim = build_simulation(external_force=PushForce(compliant_plant, [Push(100, 0, 1, 0)]))
    context = sim.diagram.CreateDefaultContext()
    plant_context = sim.plant.GetMyContextFromRoot(context)
    forces = sim.plant.get_applied_spatial_force_input_port().Eval(plant_context)
    np.testing.assert_allclose(forces[0].F_Bq_W.translational(), [100.0, 0.0, 0.0])


# --- regulation ----------------------------------------------------------------------------


def test_a_faster_robot_places_its_foot_further_ahead():
    config = RegulationConfig()
    command = VelocityCommand(0.5)

    def offsets(v_x=0.5, distance=0.0, touchdown_y=0.1, vy=0.0):
        walk = VelocityCommand(0.5, vy)
        return library_offsets(v_x, 0.5, distance, touchdown_y, 0.1, walk, config)

    pitch, roll = offsets()
    assert pitch == pytest.approx(0.0) and roll == pytest.approx(0.0)
    assert offsets(v_x=0.7)[0] > 0 > offsets(v_x=0.3)[0]
    assert offsets(distance=0.2)[0] > 0  # ahead of the commanded motion: slow down
    assert offsets(touchdown_y=0.3)[1] > 0  # drifting left: step further left
    # a left command asks for a touchdown velocity k_y vy to the left of the gait's
    assert offsets(touchdown_y=0.1 + config.lateral_command_gain * 0.2, vy=0.2)[1] == (
        pytest.approx(0.0)
    )
    assert offsets(vy=0.2)[1] < 0  # to walk left, first step right
    # the 3D-LIP baseline: more speed, foot further ahead of the centre of mass
    ahead = [
        lip_foot_offset_H(np.array([0.0, -0.1]), np.array([v, 0.0]), 0.1, 0.4, "left",
                          command, config)[0]
        for v in (0.3, 0.5, 0.7)
    ]  # fmt: skip
    assert ahead[0] < ahead[1] < ahead[2]


def test_the_sagittal_gain_bends_at_its_knee():
    """Below the knee the proportional term is Kp e; beyond it the slope is the smaller one,
    continuous at the knee and odd; an infinite knee is the linear rule."""
    config = RegulationConfig(sagittal_knee_mps=0.15, sagittal_kp_beyond_knee_rad_per_mps=0.2)
    kp = config.sagittal_kp_rad_per_mps
    for e in (0.0, 0.05, -0.1, 0.15):
        assert sagittal_proportional_rad(e, config) == pytest.approx(kp * e, abs=1e-15)
    assert sagittal_proportional_rad(0.55, config) == pytest.approx(kp * 0.15 + 0.2 * 0.4)
    assert sagittal_proportional_rad(-0.55, config) == -sagittal_proportional_rad(0.55, config)
    eps = 1e-9
    assert abs(sagittal_proportional_rad(0.15 + eps, config)
               - sagittal_proportional_rad(0.15 - eps, config)) < 1e-8  # fmt: skip
    linear = RegulationConfig(sagittal_knee_mps=math.inf)
    assert sagittal_proportional_rad(0.8, linear) == pytest.approx(kp * 0.8)
    walk = VelocityCommand(0.5)
    bent = library_offsets(0.9, 0.9, 0.0, 0.1, 0.1, walk, config)[0]
    assert bent == pytest.approx(kp * 0.15 + 0.2 * 0.25)
    with pytest.raises(ValueError, match="sagittal_knee_mps"):
        RegulationConfig(sagittal_knee_mps=0.0)


def test_the_sagittal_error_takes_the_prediction_beyond_its_dead_band():
    """Within the band the windowed error is used; beyond it the prediction's difference
    from it enters less the band, continuously; an infinite band is the windowed rule."""
    config = RegulationConfig(sagittal_prediction_deadband_mps=0.3)
    assert sagittal_error_mps(0.2, 0.45, config) == 0.2
    assert sagittal_error_mps(0.9, -0.1, config) == pytest.approx(0.2)
    assert sagittal_error_mps(-0.1, -1.4, config) == pytest.approx(-1.1)
    eps = 1e-9
    assert abs(sagittal_error_mps(0.0, 0.3 + eps, config)
               - sagittal_error_mps(0.0, 0.3 - eps, config)) < 1e-8  # fmt: skip
    windowed = RegulationConfig(sagittal_prediction_deadband_mps=math.inf)
    assert sagittal_error_mps(0.9, -0.1, windowed) == 0.9
    walk = VelocityCommand(0.5)
    # a robot read at 1.4 m/s by the window but predicted to touch down at the gait's speed
    pitch = library_offsets(1.4, 1.4, 0.0, 0.1, 0.1, walk, config, 0.0, 0.45, 0.45)[0]
    assert pitch == pytest.approx(sagittal_proportional_rad(0.3, config))
    with pytest.raises(ValueError, match="sagittal_prediction_deadband_mps"):
        RegulationConfig(sagittal_prediction_deadband_mps=-0.1)


def test_lip_placement_repeats_the_walk_primitive():
    """A pendulum on the commanded primitive is told to step where the primitive steps."""
    config = RegulationConfig(lip_step_width_m=0.27)
    c = np.cosh(0.4 / np.sqrt(config.lip_com_height_m / 9.81))
    tc = np.sqrt(config.lip_com_height_m / 9.81)
    s = np.sinh(0.4 / tc)
    x_bar, y_bar = 0.5 * 0.4 / 2, 0.135
    # right stance, touchdown now: the CoM is at (xbar, ybar) moving with the primitive's
    # terminal velocity, towards the left foot
    velocity = np.array([x_bar * (c + 1) / (tc * s), y_bar * (c - 1) / (tc * s)])
    offset = lip_foot_offset_H(np.array([x_bar, y_bar]), velocity, 0.0, 0.4, "left",
                               VelocityCommand(0.5), config)  # fmt: skip
    np.testing.assert_allclose(offset, [x_bar, y_bar], atol=1e-12)


def test_leg_offsets_keep_the_foot_depth():
    length, angles = 0.85, np.array([0.1, -0.05])
    new_length, _ = keep_foot_depth(length, 0.0, angles, np.zeros(2), np.array([0.2, 0.1]))

    def depth(L, a):
        return L / np.sqrt(1 + np.tan(a[0]) ** 2 + np.tan(a[1]) ** 2)

    assert new_length > length
    assert depth(new_length, angles + [0.2, 0.1]) == pytest.approx(depth(length, angles))
    # the phase derivative matches a finite difference along a moving leg
    rate = np.array([0.3, -0.2])

    def at(tau):
        return keep_foot_depth(length + 0.1 * tau, 0.1, angles + rate * tau, rate,
                               np.array([0.2, 0.1]))[0]  # fmt: skip

    derivative = keep_foot_depth(length, 0.1, angles, rate, np.array([0.2, 0.1]))[1]
    assert derivative == pytest.approx((at(1e-6) - at(-1e-6)) / 2e-6, rel=1e-6)


# --- outputs and estimation ----------------------------------------------------------------


def test_fast_outputs_match_the_autodiff_outputs(compliant_plant, gait):
    coords = CassieCoordinates(compliant_plant)
    q, _ = initial_state(coords, gait)
    rng = np.random.default_rng(0)
    q[7:] += 0.05 * rng.standard_normal(16)
    v = rng.standard_normal(22)
    fast, reference = OutputKinematics(compliant_plant), VirtualOutputs(compliant_plant)
    snapshot = StateKinematics(compliant_plant).read(q, v)
    for stance in ("right", "left"):
        h, J = reference.jacobian_v(q, stance)
        state = fast.evaluate(snapshot, stance)
        np.testing.assert_allclose(state.h, h, atol=1e-12)
        np.testing.assert_allclose(state.J_v, J, atol=1e-12)
        np.testing.assert_allclose(state.hdot, J @ v, atol=1e-12)


def test_foot_fixed_jacobian_turns_the_torso_through_the_stance_hip(compliant_plant):
    setpoint = standing_setpoint(compliant_plant)
    fast = OutputKinematics(compliant_plant)
    snapshot = StateKinematics(compliant_plant).read(setpoint.q, np.zeros(22))
    names = fast.coords.actuator_names
    for stance in ("right", "left"):
        J = fast.evaluate(snapshot, stance).J_motor
        columns = [names[i] for i in fast.motor_columns(stance)]
        assert f"toe_{stance}" not in columns and len(columns) == 9
        hip_pitch = columns.index(f"hip_pitch_{stance}")
        assert abs(J[2, hip_pitch]) == pytest.approx(1.0, abs=0.02)  # torso pitch
        swing = "left" if stance == "right" else "right"
        assert J[5, columns.index(f"hip_yaw_{swing}")] == pytest.approx(1.0)
        for name in columns:
            if name.endswith(swing):
                assert abs(J[2, columns.index(name)]) < 1e-12  # swing motors leave the torso


def test_foot_load_estimate_matches_the_contact_force(compliant_plant):
    setpoint = standing_setpoint(compliant_plant)
    sim = build_simulation(controller=StandingController(compliant_plant, setpoint))
    simulator = make_simulator(sim, setpoint.q)
    simulator.AdvanceTo(0.5)
    context = sim.plant.GetMyContextFromRoot(simulator.get_context())
    q = sim.plant.GetPositions(context)
    u = sim.plant.get_actuation_input_port().Eval(context)
    results = sim.plant.get_contact_results_output_port().Eval(context)
    true = {"left": 0.0, "right": 0.0}
    for i in range(results.num_point_pair_contacts()):
        info = results.point_pair_contact_info(i)
        side = sim.plant.get_body(info.bodyA_index()).name().rsplit("_", 1)[1]
        true[side] += -info.contact_force()[2]  # force on the world, body B
    estimator = FootLoadEstimator()
    snapshot = StateKinematics(compliant_plant).read(q, sim.plant.GetVelocities(context))
    names = CassieCoordinates(compliant_plant).actuator_names
    for side in ("left", "right"):
        estimate = estimator.vertical_force_N(snapshot, side, u[names.index(f"toe_{side}")])
        assert estimate == pytest.approx(true[side], rel=0.03), side


def test_swing_feedforward_engages_as_the_trailing_foot_unloads(compliant_plant, library):
    """After a stance switch the swing leg's feedforward is scaled by the share of its foot's
    load shed since the switch (never decreasing), the stance leg's is not, and all of it
    applies from ``blend_phase``."""
    from types import SimpleNamespace

    from control.walking_controller import WalkingController, WalkingMemory

    controller = WalkingController(compliant_plant, library)
    parts = controller._memory_parts
    memory = WalkingMemory.on(np.zeros(parts["velocity"].stop), parts, controller.config)
    memory.phase.stance, memory.ticks = "left", 100  # a left stance: the right foot lifts
    u_last, u_ff = np.zeros(10), np.arange(1.0, 11.0)
    right = [
        i for i, name in enumerate(controller._coords.actuator_names) if name.endswith("_right")
    ]
    left = [i for i in range(10) if i not in right]

    def scaled(load_N, switched, tau):
        legs = {side: SimpleNamespace(vertical_force_terms_N=np.array([0.0, 0.0]))
                for side in ("left", "right")}  # fmt: skip
        legs["right"].vertical_force_terms_N = np.array([load_N, 0.0])
        snapshot = SimpleNamespace(legs=legs)
        return controller._unloading_feedforward(u_ff, snapshot, u_last, memory, switched, tau)

    at_switch = scaled(300.0, True, 0.0)
    np.testing.assert_allclose(at_switch[right], 0.0)
    np.testing.assert_allclose(at_switch[left], u_ff[left])
    np.testing.assert_allclose(scaled(150.0, False, 0.02)[right], 0.5 * u_ff[right])
    np.testing.assert_allclose(scaled(250.0, False, 0.04)[right], 0.5 * u_ff[right])  # kept
    np.testing.assert_allclose(scaled(250.0, False, controller.config.blend_phase), u_ff)


def test_stride_integral_takes_the_two_step_mean_lateral_speed(compliant_plant, library):
    """At each touchdown the stride integral adds ``g`` times the command less the pelvis's
    mean lateral velocity (heading frame) since the touchdown before the last; nothing
    before two touchdowns, and bounded."""
    from control.walking_controller import WalkingController, WalkingMemory

    controller = WalkingController(compliant_plant, library)
    config = controller.config.regulation
    parts = controller._memory_parts
    vector = np.zeros(parts["velocity"].stop)
    vector[parts["scalars"]] = controller.initial_memory_scalars()
    memory = WalkingMemory.on(vector, parts, controller.config)
    q = np.zeros(controller._nq)
    yaw = np.pi / 2  # heading +y: the pelvis moving -x in the world moves left (+y_H)
    for k, t in enumerate((0.4, 0.8)):  # 0.2 m/s to the left, command 0.3 m/s
        q[4] = -0.2 * t
        controller._stride_update(memory, t, q, yaw, 0.3)
        assert memory.lateral_shift_mps == 0.0, k  # no stride ended yet
    q[4] = -0.2 * 1.2
    controller._stride_update(memory, 1.2, q, yaw, 0.3)
    assert memory.lateral_shift_mps == pytest.approx(config.lateral_integral_gain * 0.1)
    for t in np.arange(1.6, 60.0, 0.4):  # the robot never speeds up: the bound holds
        q[4] = -0.2 * t
        controller._stride_update(memory, float(t), q, yaw, 0.3)
    assert memory.lateral_shift_mps == pytest.approx(config.max_lateral_shift_mps)


def test_velocity_estimator_averages_over_its_window():
    estimator = VelocityEstimator(window_s=0.4, sample_period_s=0.01)
    assert not estimator.velocity_W().any()
    for k in range(100):  # 0.5 m/s forward with a 10 Hz wobble
        t = 0.01 * k
        estimator.add(t, np.array([0.5 * t, 0.02 * np.sin(2 * np.pi * 2.5 * t)]))
    np.testing.assert_allclose(estimator.velocity_W(), [0.5, 0.0], atol=1e-9)
    np.testing.assert_allclose(estimator.velocity_H(np.pi / 2), [0.0, -0.5], atol=1e-9)


# --- closed loop ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def walk(library, gait):
    schedule = CommandSchedule.constant(VelocityCommand(0.5))
    return run_walking(library, schedule, gait, RunConfig(duration_s=3.0))


def test_walks_for_3_s_at_the_commanded_speed(walk):
    print(walk.summary())
    assert not walk.fell
    assert abs(walk.mean_speed_mps - 0.5) <= 0.15
    steps = np.diff(walk.log.touchdown_times_s)
    assert walk.steps >= 6 and steps.min() > 0.3 and steps.max() < 0.48
    assert walk.max_torque_ratio < 1.0
    assert walk.positions[4, -1] > 1.0  # pelvis x (m): it went somewhere


def test_walks_for_3_s_on_the_shipped_library(monkeypatch):
    """The issue's check on the shipped library: 3 s at 0.5 m/s, no fall, mean speed within
    0.15 m/s of the command; on flat ground the step timing (``control.step_timing``) leaves
    every step at its nominal time."""
    library = GaitLibrary.load(DEFAULT_CACHE_DIR)
    schedule = CommandSchedule.constant(VelocityCommand(0.5))
    retimed = []
    monkeypatch.setattr(StepPhase, "retime", lambda self, t, d: retimed.append((t, d)))
    result = run_walking(library, schedule, library.gait(0.5), RunConfig(duration_s=3.0))
    assert not result.fell
    assert abs(result.mean_speed_mps - 0.5) <= 0.15
    assert result.steps >= 6 and result.max_torque_ratio < 1.0
    assert retimed == [] and result.shortened_steps_s == []
    assert result.summary()["steps_shortened"] == 0


def test_both_stances_track_their_outputs(walk):
    stance = np.array(walk.log.stance)
    error = np.array(walk.log.output_error)
    assert {"left", "right"} <= set(stance)
    for side in ("left", "right"):
        rms = np.sqrt((error[stance == side] ** 2).mean(axis=0))
        assert rms[[0, 2]].max() < 0.05  # torso roll and pitch (rad)
        assert rms[[3, 7]].max() < 0.03  # leg lengths (m)


def test_lip_baseline_walks_too(library, gait):
    schedule = CommandSchedule.constant(VelocityCommand(0.5))
    config = RunConfig(
        duration_s=2.0, controller=WalkingConfig(regulation=RegulationConfig(mode="lip"))
    )
    result = run_walking(library, schedule, gait, config)
    assert not result.fell and abs(result.mean_speed_mps - 0.5) <= 0.15


# --- CLI -----------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def library_folder(tmp_path_factory, gait) -> Path:
    folder = tmp_path_factory.mktemp("library")

    def solve(problem, *, warm_start=None):
        return gait

    # an 8-knot gait interpolates coarser than the library's 1e-4 acceptance
    build_library([0.5], cache_dir=folder, problem_template=gait.problem, executor="inline",
                  solve=solve, accepted_dense_violation=1e-2)  # fmt: skip
    return folder


def test_cli_refuses_bad_input_in_one_line(library_folder, tmp_path, capsys):
    bad_schedule = tmp_path / "bad.yaml"
    bad_schedule.write_text("- {time_s: 0, vx_mps: 0.5}\n- {time_s: 0, vx_mps: 0.4}\n")
    cases = [
        (["--speed", "0.5", "--library", str(tmp_path / "none")], "cannot load the gait library"),
        (["--speed", "0.8", "--library", str(library_folder)], "outside the library's range"),
        (["--schedule", str(bad_schedule), "--library", str(library_folder)], "increase"),
        (["--schedule", str(tmp_path / "missing.yaml")], "cannot read schedule"),
        (["--speed", "0.5", "--push", "50:1", "--library", str(library_folder)], "push"),
        (["--speed", "0.5", "--duration", "0"], "--duration"),
        (["--duration", "1"], "one of the arguments --speed --schedule is required"),
    ]
    for argv, message in cases:
        code, _, err = run_main(simulate_cli.main, argv, capsys)
        assert code == 2 and len(err) == 1 and message in err[0], (argv, err)


@pytest.mark.slow
def test_cli_walks_and_writes_json_plots_and_replay(library_folder, tmp_path, capsys):
    argv = ["--speed", "0.5", "--duration", "1", "--library", str(library_folder), "--json",
            "--plots", str(tmp_path / "plots"), "--record", str(tmp_path / "run.html")]  # fmt: skip
    code, out, _ = run_main(simulate_cli.main, argv, capsys)
    result = json.loads(out)
    assert code == 0 and result["fell"] is False and result["fall_time_s"] is None
    for key in ("mean_speed_mps", "speed_rmse_mps", "steps", "max_torque_ratio",
                "real_time_factor"):  # fmt: skip
        assert key in result
    assert sorted(p.name for p in (tmp_path / "plots").iterdir()) == [
        "output_errors.png", "speed.png", "torques.png"
    ]  # fmt: skip
    assert (tmp_path / "run.html").stat().st_size > 100_000
    assert cassie_pixel_fraction(screenshot(tmp_path / "run.html")) > 0.01  # it plays


def test_cli_exits_1_on_a_fall(library_folder, capsys):
    argv = ["--speed", "0.5", "--duration", "3", "--library", str(library_folder), "--json",
            "--push", "400:0.3:0.4:y"]  # fmt: skip
    code, out, _ = run_main(simulate_cli.main, argv, capsys)
    result = json.loads(out)
    assert code == 1 and result["fell"] is True and result["fall_time_s"] < 3.0


def test_cli_extrapolates_only_when_allowed(library_folder, capsys):
    argv = ["--speed", "0.6", "--duration", "0.5", "--library", str(library_folder), "--json",
            "--allow-extrapolation"]  # fmt: skip
    code, out, _ = run_main(simulate_cli.main, argv, capsys)
    assert code == 0 and json.loads(out)["extrapolated"] is True


def test_measured_lateral_speed_and_yaw_rate_on_a_turning_glide():
    """A pelvis gliding at (a, b) = (0.3, 0.1) m/s (forward, left) while turning at r = 0.2
    rad/s. Over a window w the mean velocity in the current heading frame is R(phi) (a, b)
    averaged over phi in [-r w, 0]: mean cos = sin(rw) / rw, mean sin = -(1 - cos rw) / rw."""
    a, b, r, dt = 0.3, 0.1, 0.2, 0.02
    times = np.arange(0.0, 5.0, dt)
    yaw = r * times
    v_world = np.stack([a * np.cos(yaw) - b * np.sin(yaw), a * np.sin(yaw) + b * np.cos(yaw)])
    positions = np.zeros((19, len(times)))
    positions[0], positions[3] = np.cos(yaw / 2), np.sin(yaw / 2)
    positions[4:6, 1:] = np.cumsum((v_world[:, :-1] + v_world[:, 1:]) / 2 * dt, axis=1)
    for window, lateral in ((0.4, False), (0.8, True)):
        rw = r * window
        mean_cos, mean_sin = np.sin(rw) / rw, -(1 - np.cos(rw)) / rw
        expected = a * mean_sin + b * mean_cos if lateral else a * mean_cos - b * mean_sin
        measured = _measured_speed(times, positions, window, lateral=lateral)
        np.testing.assert_allclose(measured[50:], expected, atol=1e-5)
    assert _yaw_rate(times, positions) == pytest.approx(r, abs=1e-9)


def test_lateral_kp_tapers_with_the_gaits_lateral_speed():
    config = RegulationConfig(lateral_kp_rad_per_mps=0.4, lateral_kp_at_taper_end_rad_per_mps=0.2,
                              lateral_kp_taper_mps=(0.1, 0.3))  # fmt: skip
    speeds = [0.0, 0.1, 0.2, -0.2, 0.3, 0.5]
    assert [lateral_kp(vy, config) for vy in speeds] == pytest.approx(
        [0.4, 0.4, 0.3, 0.3, 0.2, 0.2], abs=1e-12)  # fmt: skip
    with pytest.raises(ValueError, match="lateral_kp_taper_mps"):
        RegulationConfig(lateral_kp_taper_mps=(0.3, 0.2))
