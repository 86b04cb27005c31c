"""Closed-loop simulation groundwork: floating compliant Cassie on SAP, standing for 2 s."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest
from browser import cassie_pixel_fraction, screenshot
from pydrake.systems.analysis import Simulator

from cassie_model.builder import ModelError
from cassie_model.coordinates import CassieCoordinates
from cassie_model.kinematics import CassieKinematics
from cassie_model.parameters import GRAVITY_MPS2
from cassie_model.visualize import replay_html
from control.simulation import (
    CassieSimulation,
    Recording,
    SimulationConfig,
    build_simulation,
    ground_reaction_force_W,
    make_simulator,
    record,
)
from control.standing_controller import StandingController, standing_setpoint


@dataclass
class StandingRun:
    sim: CassieSimulation
    simulator: Simulator
    recording: Recording
    q0: np.ndarray


@pytest.fixture(scope="module")
def standing_run(compliant_plant) -> StandingRun:
    setpoint = standing_setpoint(compliant_plant)
    sim = build_simulation(controller=StandingController(compliant_plant, setpoint))
    simulator = make_simulator(sim, setpoint.q)
    recording = record(sim, simulator, 2.0)
    print(f"real-time factor {recording.real_time_factor:.2f} at a 0.5 ms time step")
    return StandingRun(sim, simulator, recording, setpoint.q)


def test_pelvis_floats_and_rods_are_sap_constraints(standing_run):
    plant = standing_run.sim.plant
    assert plant.GetBodyByName("pelvis").is_floating_base_body()  # is_floating() is deprecated
    assert plant.num_positions() == 23 and plant.num_velocities() == 22
    rods = plant.GetDefaultDistanceConstraintParams()
    assert set(rods) == set(plant.GetConstraintIds())  # the two rods, no welds or supports
    assert [rod.distance() for rod in rods.values()] == pytest.approx([0.5012, 0.5012])
    assert plant.time_step() == pytest.approx(5e-4)


def test_saturation_clips_commands_to_effort_limits():
    sim = build_simulation()
    context = sim.diagram.CreateDefaultContext()
    limit = sim.u_limit_Nm
    command = np.where(np.arange(len(limit)) % 2 == 0, 3.0, -3.0) * limit
    command[0] = 0.5 * limit[0]  # within the limit: passed through
    sim.diagram.GetInputPort("motor_torque").FixValue(context, command)
    applied = sim.plant.get_actuation_input_port().Eval(sim.plant.GetMyContextFromRoot(context))
    np.testing.assert_array_equal(applied, np.clip(command, -limit, limit))
    assert limit.max() == pytest.approx(195.2)  # knee and hip-pitch motors, joint side


def test_standing_keeps_pelvis_height_and_rods_closed(standing_run):
    plant, positions = standing_run.sim.plant, standing_run.recording.positions
    coords = CassieCoordinates(plant)
    z = positions[coords.q_index("pelvis_z")]
    assert np.abs(z - z[0]).max() <= 0.05
    assert np.abs(z[-1] - z[0]) <= 0.02
    kin, context = CassieKinematics(plant), plant.CreateDefaultContext()
    residual = []
    for q in positions.T:
        plant.SetPositions(context, q)
        residual.append(np.abs(kin.rod_closure_residual_m(context)).max())
        assert np.abs(kin.pelvis_rpy(context)[:2]).max() <= 0.1  # upright throughout
    assert max(residual) <= 1e-3  # SAP's near-rigid constraint: about 3e-7 m seen


def test_contact_forces_carry_the_weight_at_the_end(standing_run):
    sim = standing_run.sim
    force = ground_reaction_force_W(sim, standing_run.simulator.get_context())
    weight = sim.plant.CalcTotalMass(sim.plant.CreateDefaultContext()) * GRAVITY_MPS2
    assert force[2] == pytest.approx(weight, rel=0.05)
    assert np.hypot(force[0], force[1]) <= 0.05 * weight


@pytest.mark.slow
def test_recording_replays_in_a_browser(standing_run, tmp_path):
    recording = standing_run.recording
    assert recording.positions.shape == (23, 101)
    np.testing.assert_allclose(np.diff(recording.times_s), 0.02)
    html = tmp_path / "standing.html"
    html.write_text(replay_html(recording.times_s, recording.positions, variant="compliant"))
    assert cassie_pixel_fraction(screenshot(html)) > 0.01


def _estimate_and_state(sim: CassieSimulation, q0: np.ndarray, steps: int):
    simulator = make_simulator(sim, q0)
    context = simulator.get_context()
    sim.diagram.GetInputPort("motor_torque").FixValue(
        simulator.get_mutable_context(), np.zeros(len(sim.u_limit_Nm))
    )
    estimates, states = [], []
    for k in range(1, steps + 1):  # samples after 1, 2, ... plant steps
        simulator.AdvanceTo(k * sim.config.time_step_s)
        estimates.append(sim.estimate_output.Eval(context).copy())
        states.append(sim.state_output.Eval(context).copy())
    return np.array(estimates), np.array(states)


def test_estimate_is_ideal_by_default_and_can_be_delayed(standing_run):
    ideal, state = _estimate_and_state(build_simulation(), standing_run.q0, 20)
    np.testing.assert_array_equal(ideal, state)
    delayed, state = _estimate_and_state(
        build_simulation(SimulationConfig(estimate_delay_steps=3)), standing_run.q0, 20
    )
    np.testing.assert_array_equal(delayed[3:], state[:-3])
    x0 = np.concatenate([standing_run.q0, np.zeros(22)])
    np.testing.assert_array_equal(delayed[:3], [x0] * 3)  # the buffer starts at x0


def test_estimate_noise_is_gaussian_and_seeded(standing_run):
    config = SimulationConfig(position_noise_std=1e-3, velocity_noise_std=1e-2, noise_seed=7)
    noisy, state = _estimate_and_state(build_simulation(config), standing_run.q0, 200)
    again, _ = _estimate_and_state(build_simulation(config), standing_run.q0, 200)
    np.testing.assert_array_equal(noisy, again)
    noise = noisy - state
    assert np.std(noise[:, :23]) == pytest.approx(1e-3, rel=0.1)
    assert np.std(noise[:, 23:]) == pytest.approx(1e-2, rel=0.1)
    other, _ = _estimate_and_state(
        build_simulation(SimulationConfig(position_noise_std=1e-3, noise_seed=8)),
        standing_run.q0,
        5,
    )
    assert not np.allclose(other[:, :23], noisy[:5, :23])


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"time_step_s": 2e-3}, "outside"),
        ({"friction_coefficient": 0.0}, "positive"),
        ({"variant": "rigid"}, "unknown model variant"),
        ({"estimate_delay_steps": -1}, "delay"),
    ],
)
def test_bad_configs_are_refused(kwargs, message):
    with pytest.raises(ModelError, match=message):
        SimulationConfig(**kwargs)
