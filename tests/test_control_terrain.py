"""Terrain in the simulation's scene graph and a simulated plant that differs from the model."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from cli_runner import run_main
from pydrake.multibody.tree import ForceElementIndex, RevoluteSpring

import gaitlib.simulate as simulate_cli
from cassie_model.builder import ModelError
from control.simulation import (
    SimulationConfig,
    build_simulation,
    load_simulation_config,
    make_simulator,
)
from control.standing_controller import standing_setpoint
from control.terrain import Terrain, parse_terrain


def _distances_to_ground(config: SimulationConfig, points: np.ndarray) -> list[float]:
    """Signed distance (m) from each point to the nearest world geometry, by the scene graph."""
    sim = build_simulation(config)
    simulator = make_simulator(sim, standing_setpoint(sim.plant).q)
    plant_context = sim.plant.GetMyContextFromRoot(simulator.get_context())
    query = sim.plant.get_geometry_query_input_port().Eval(plant_context)
    inspector = query.inspector()
    world = inspector.world_frame_id()
    distances = []
    for point in points:
        found = [d.distance for d in query.ComputeSignedDistanceToPoint(point, 10.0)
                 if inspector.GetFrameId(d.id_G) == world]  # fmt: skip
        distances.append(min(found))
    return distances


@pytest.mark.parametrize("slope_deg", [5.0, -5.0])
def test_slope_surface_in_the_scene_graph(slope_deg: float) -> None:
    terrain = Terrain(kind="slope", slope_deg=slope_deg, slope_start_m=0.5)
    probes = np.array([[3.0, 0.2, 1.0], [6.0, -0.5, 1.0], [-1.0, 0.0, 1.0]])
    distances = _distances_to_ground(SimulationConfig(terrain=terrain), probes)
    cosine = math.cos(math.radians(slope_deg))
    assert terrain.height_m(3.0, 0.2) == pytest.approx(math.tan(math.radians(slope_deg)) * 2.5)
    for (x, y, z), distance in zip(probes, distances, strict=True):
        expected = (z - terrain.height_m(x, y)) * (cosine if x > 0.5 else 1.0)
        assert distance == pytest.approx(expected, abs=1e-9)


def test_side_slope_and_bumps_in_the_scene_graph() -> None:
    side = Terrain(kind="side_slope", slope_deg=3.0)
    probes = np.array([[2.0, 0.8, 1.0], [2.0, -0.8, 1.0]])
    cosine = math.cos(math.radians(3.0))
    for (x, y, z), d in zip(probes, _distances_to_ground(SimulationConfig(terrain=side), probes),
                            strict=True):  # fmt: skip
        assert d == pytest.approx((z - side.height_m(x, y)) * cosine, abs=1e-9)
    bumps = Terrain(kind="bumps", bump_height_m=0.02, bump_count=5, seed=4)
    centres = bumps.bump_centres_m()
    assert len(centres) == 5 and np.all(centres[:, 0] >= 0.6)
    probes = np.column_stack([centres, np.full(5, 0.5)])
    for d, (x, y, _) in zip(_distances_to_ground(SimulationConfig(terrain=bumps), probes),
                            probes, strict=True):  # fmt: skip
        assert bumps.height_m(x, y) == 0.02
        assert d == pytest.approx(0.5 - 0.02, abs=1e-9)
    assert bumps.height_m(-5.0, 0.0) == 0.0


@pytest.mark.parametrize(
    ("text", "message"),
    [("hills", "is not flat"), ("slope", "is not flat"), ("slope:abc", "not a number"),
     ("slope:45", "outside (-30, 30)"), ("bumps:0.02:1.5", "whole number"),
     ("bumps:-0.01", "bump_height_m")],
)  # fmt: skip
def test_bad_terrains_are_refused(text: str, message: str) -> None:
    with pytest.raises(ModelError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_terrain(text)


def test_a_mismatched_plant_differs_from_the_controllers_model(tmp_path: Path) -> None:
    path = tmp_path / "plant.yaml"
    path.write_text(
        "link_mass_scale: 1.1\npelvis_payload_kg: 6.5\nspring_stiffness_scale: 0.8\n"
        "friction_coefficient: 0.4\nterrain: {kind: slope, slope_deg: 3.0}\n"
    )
    config = load_simulation_config(path)
    assert config.terrain.slope_deg == 3.0 and config.friction_coefficient == 0.4
    sim = build_simulation(config)
    nominal_context = sim.plant.CreateDefaultContext()
    simulator = make_simulator(sim, standing_setpoint(sim.plant).q)
    context = sim.plant.GetMyContextFromRoot(simulator.get_context())
    instance = sim.parts.instance
    nominal = sim.plant.CalcTotalMass(nominal_context, [instance])
    assert sim.plant.CalcTotalMass(context, [instance]) == pytest.approx(1.1 * nominal + 6.5)
    springs = [sim.plant.get_force_element(i) for i in _spring_indices(sim.plant)]
    assert len(springs) == 4
    for spring in springs:
        assert spring.GetStiffness(context) == pytest.approx(0.8 * spring.default_stiffness())
        assert spring.GetStiffness(nominal_context) == spring.default_stiffness()


def _spring_indices(plant) -> list[ForceElementIndex]:
    indices = [ForceElementIndex(i) for i in range(plant.num_force_elements())]
    return [i for i in indices if isinstance(plant.get_force_element(i), RevoluteSpring)]


@pytest.mark.parametrize(
    ("content", "message"),
    [("link_mass_scale: 0.0\n", "link_mass_scale 0.0"),
     ("pelvis_payload_kg: -1\n", "pelvis_payload_kg -1"),
     ("mass_scale: 1.1\n", "mass_scale"),
     ("terrain: {kind: hills}\n", "hills"),
     ("link_mass_scale: [1, 2]\n", "plant config")],
)  # fmt: skip
def test_bad_plant_configs_are_refused_in_one_line(
    tmp_path: Path, capsys, content: str, message: str
) -> None:
    path = tmp_path / "plant.yaml"
    path.write_text(content)
    with pytest.raises(SystemExit) as exit_info:
        simulate_cli.main(["--speed", "0.5", "--plant-config", str(path)])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err and "Traceback" not in err


@pytest.mark.parametrize("spec", ["slope:-5", "slope:4", "side_slope:3", "bumps:0.015:3",
                                  "stairs:0.1:0.3:5", "stairs:-0.1:0.3:3"])  # fmt: skip
def test_the_scalar_height_is_the_arrays(spec):
    """The fall test's scalar ground height (pure Python) equals the NumPy one everywhere."""
    terrain = parse_terrain(spec)
    rng = np.random.default_rng(1)
    x, y = rng.uniform(-1.0, 13.0, 4000), rng.uniform(-1.5, 1.5, 4000)
    height = terrain.height_function()
    scalar = [height(a, b) for a, b in zip(x.tolist(), y.tolist(), strict=True)]
    np.testing.assert_allclose(scalar, terrain.height_m(x, y), rtol=0.0, atol=1e-12)
    assert np.count_nonzero(scalar) > 20
    assert parse_terrain("flat").height_function() is None


@pytest.mark.slow
def test_walking_down_a_slope_past_the_fall_height_is_not_a_fall(capsys):
    """5 deg downhill at 0.5 m/s for 12 s: the pelvis ends about 0.5 m below the world
    origin's height, which a fall test in world heights (``min_pelvis_height_m`` 0.55 m
    below a 1 m pelvis) read as a fall near 11 s; above the ground it is walking."""
    argv = ["--speed", "0.5", "--duration", "12", "--terrain", "slope:-5", "--json"]
    code, out, _ = run_main(simulate_cli.main, argv, capsys)
    result = json.loads(out)
    assert code == 0 and result["fell"] is False
    assert result["mean_speed_mps"] == pytest.approx(0.5, abs=0.05)
