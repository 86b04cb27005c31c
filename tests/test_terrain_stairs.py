"""The stairs and slope terrains' contact geometry and ``Terrain.height_m`` of every kind, checked
against Drake's geometry."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from pydrake.geometry import AddContactMaterial, ProximityProperties, QueryObject, Sphere
from pydrake.math import RigidTransform
from pydrake.multibody.plant import (
    AddMultibodyPlantSceneGraph,
    ContactModel,
    CoulombFriction,
    DiscreteContactApproximation,
)
from pydrake.multibody.tree import SpatialInertia
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

import gaitlib.simulate as simulate_cli
from cassie_model.builder import ModelError
from cassie_model.coordinates import CassieCoordinates
from cassie_model.parameters import GRAVITY_MPS2
from control.simulation import (
    SimulationConfig,
    build_simulation,
    ground_reaction_force_W,
    load_simulation_config,
    make_simulator,
    record,
)
from control.standing_controller import StandingController, standing_setpoint
from control.terrain import Terrain, add_terrain, parse_terrain

REPO = Path(__file__).resolve().parents[1]


def _material() -> ProximityProperties:
    properties = ProximityProperties()
    AddContactMaterial(properties, point_stiffness=2e5, friction=CoulombFriction(0.6, 0.6))
    return properties


def _terrain_query(terrain: Terrain) -> tuple[QueryObject, tuple]:
    """The query object of a scene graph holding the terrain alone, and what it reads from:
    the diagram and its context, which the caller keeps alive while it queries (the query
    object points into them)."""
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlantSceneGraph(builder, 0.0)
    add_terrain(plant, terrain, _material())
    plant.Finalize()
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    query = plant.get_geometry_query_input_port().Eval(plant.GetMyContextFromRoot(context))
    return query, (diagram, context)


def _probe_height_m(query: QueryObject, x_m: float, y_m: float,
                    range_m: tuple[float, float]) -> float:  # fmt: skip
    """Surface height above (x, y) (m) by a vertical probe: bisection on z in ``range_m``
    (the bottom inside the ground, the top above it) of the least signed distance from
    (x, y, z) to the scene's geometry (positive outside it, negative inside)."""

    def clearance_m(z_m: float) -> float:
        found = query.ComputeSignedDistanceToPoint(np.array([x_m, y_m, z_m]), 10.0)
        return min(d.distance for d in found)

    low, high = range_m
    assert clearance_m(low) < 0.0 < clearance_m(high)
    for _ in range(50):
        middle = (low + high) / 2
        low, high = (low, middle) if clearance_m(middle) > 0.0 else (middle, high)
    return (low + high) / 2


def _interior_points_x(edges_x_m: np.ndarray, per_span: int = 4) -> np.ndarray:
    """``per_span`` evenly spaced x values inside each span between consecutive edges and in
    0.5 m either side (none on an edge)."""
    bounds = np.concatenate([[edges_x_m[0] - 0.5], edges_x_m, [edges_x_m[-1] + 0.5]])
    return np.concatenate([np.linspace(a, b, per_span + 2)[1:-1]
                           for a, b in zip(bounds[:-1], bounds[1:], strict=True)])  # fmt: skip


def _assert_heights_match_the_geometry(
    terrain: Terrain, xs: np.ndarray, ys: np.ndarray, probe_range_m=(-1.5, 1.5)
) -> None:
    query, _owners = _terrain_query(terrain)
    x_grid, y_grid = np.meshgrid(xs, ys)
    heights = terrain.height_m(x_grid, y_grid)
    assert heights.shape == x_grid.shape
    for x, y, height in zip(x_grid.ravel(), y_grid.ravel(), heights.ravel(), strict=True):
        assert terrain.height_m(float(x), float(y)) == height
        probed = _probe_height_m(query, x, y, probe_range_m)
        assert probed == pytest.approx(height, abs=1e-9), (x, y)


@pytest.mark.parametrize(
    "terrain",
    [Terrain(kind="stairs", stairs_rise_m=0.1, stairs_run_m=0.3, stairs_count=5),
     Terrain(kind="stairs", stairs_rise_m=-0.17, stairs_run_m=0.45, stairs_count=3,
             stairs_start_m=-0.6, stairs_landing_m=0.45)],
    ids=["up_then_down", "pit"],
)  # fmt: skip
def test_stairs_heights_match_the_geometry(terrain: Terrain) -> None:
    edges, levels = terrain.stairs_profile_m()
    xs = np.concatenate([_interior_points_x(edges), edges - 1e-4, edges + 1e-4])
    _assert_heights_match_the_geometry(terrain, xs, np.array([-3.0, 0.0, 0.4]))
    assert set(np.round(terrain.height_m(xs, 0.0) / terrain.stairs_rise_m, 9)) == set(
        range(terrain.stairs_count + 1)
    )


@pytest.mark.parametrize(
    "terrain",
    [Terrain(), Terrain(kind="slope", slope_deg=5.0), Terrain(kind="slope", slope_deg=-4.0),
     Terrain(kind="side_slope", slope_deg=3.0)],
    ids=["flat", "uphill", "downhill", "side_slope"],
)  # fmt: skip
def test_other_kinds_heights_match_the_geometry(terrain: Terrain) -> None:
    # the slope starts at x = 0.5 m (the flat slab's end face, avoided); below the uphill
    # slab's first 0.44 m its leaning end face leaves a void, under 0.57 m deep at x = 0.55 m
    _assert_heights_match_the_geometry(terrain, np.linspace(-0.95, 6.05, 15),
                                       np.array([-1.3, 0.2, 1.1]), (-0.5, 1.5))  # fmt: skip


def test_bump_heights_match_the_geometry() -> None:
    bumps = Terrain(kind="bumps", bump_height_m=0.03, bump_count=12,
                    bump_region_m=[0.6, 3.0, -0.4, 0.4], seed=2)  # fmt: skip
    xs, ys = np.linspace(0.4, 3.2, 57), np.linspace(-0.5, 0.5, 9)
    _assert_heights_match_the_geometry(bumps, xs, ys)
    assert set(np.unique(bumps.height_m(*np.meshgrid(xs, ys)))) == {0.0, 0.03}


def test_stairs_profile_by_hand() -> None:
    stairs = parse_terrain("stairs:0.1:0.3:2")  # from x = 1 m, a 0.35 m landing
    edges, levels = stairs.stairs_profile_m()
    np.testing.assert_allclose(edges, [1.0, 1.3, 1.65, 1.95], atol=1e-12)
    np.testing.assert_allclose(levels, [0.0, 0.1, 0.2, 0.1, 0.0], atol=1e-12)
    xs = np.array([0.5, 1.1, 1.5, 1.6, 1.8, 2.1])
    np.testing.assert_allclose(stairs.height_m(xs, 7.0), [0.0, 0.1, 0.2, 0.2, 0.1, 0.0])
    assert stairs.height_m(1.3, 0.0) == pytest.approx(0.2)  # on a riser: the higher tread
    assert isinstance(stairs.height_m(1.5, 0.0), float)
    assert stairs.height_m(xs[:, None], np.zeros(3)).shape == (6, 3)
    pit = Terrain(kind="stairs", stairs_rise_m=-0.15, stairs_count=2, stairs_start_m=0.5,
                  stairs_landing_m=0.65)  # fmt: skip
    np.testing.assert_allclose(pit.height_m(np.array([0.4, 0.6, 0.9, 1.5, 1.8]), 0.0),
                               [0.0, -0.15, -0.3, -0.15, 0.0])  # fmt: skip
    assert pit.height_m(0.8, 0.0) == 0.0 - 0.15  # riser into the pit's bottom: the higher
    assert Terrain(kind="slope").stairs_profile_m()[0].size == 0


def test_stairs_parse_and_yaml() -> None:
    stairs = parse_terrain("stairs:0.1:0.3:5")
    assert (stairs.kind, stairs.stairs_rise_m, stairs.stairs_run_m, stairs.stairs_count) == (
        "stairs", 0.1, 0.3, 5)  # fmt: skip
    assert parse_terrain("stairs:-0.3:0.1:1").stairs_rise_m == -0.3


def test_stairs_in_a_plant_config(tmp_path: Path) -> None:
    path = tmp_path / "plant.yaml"
    path.write_text("terrain: {kind: stairs, stairs_rise_m: 0.12, stairs_count: 2, "
                    "stairs_start_m: 2.0}\n")  # fmt: skip
    terrain = load_simulation_config(path).terrain
    assert terrain.height_m(2.1, 0.0) == pytest.approx(0.12)
    assert terrain.stairs_run_m == 0.3 and terrain.stairs_landing_m == 0.35


@pytest.mark.parametrize(
    ("text", "message"),
    [("stairs:abc:0.3:5", "'abc' is not a number"),
     ("stairs:0.1:x:5", "'x' is not a number"),
     ("stairs:0.5:0.3:5", "stairs_rise_m 0.5 is"),
     ("stairs:-0.31:0.3:5", "stairs_rise_m -0.31 is"),
     ("stairs:0:0.3:5", "stairs_rise_m 0.0 is"),
     ("stairs:nan:0.3:5", "stairs_rise_m nan is"),
     ("stairs:0.1:0.05:5", "stairs_run_m 0.05 is"),
     ("stairs:0.1:-0.3:5", "stairs_run_m -0.3 is"),
     ("stairs:0.1:inf:5", "stairs_run_m inf is"),
     ("stairs:0.1:0.3:0", "stairs_count 0 is"),
     ("stairs:0.1:0.3:-2", "stairs_count -2 is"),
     ("stairs:0.1:0.3:51", "stairs_count 51 is"),
     ("stairs:0.1:0.3:2.5", "COUNT 2.5 is not a whole number"),
     ("stairs:0.1:0.3:inf", "COUNT inf is not a whole number"),
     ("stairs:0.1:0.3", "stairs:RISE_M:RUN_M:COUNT"),
     ("stairs:0.1:0.3:5:1", "stairs:RISE_M:RUN_M:COUNT"),
     ("bumps:0.02:nan", "SEED nan is not a whole number")],
)  # fmt: skip
def test_bad_stairs_are_refused_in_one_line(text: str, message: str) -> None:
    with pytest.raises(ModelError) as error:
        parse_terrain(text)
    assert message in str(error.value) and "\n" not in str(error.value)


@pytest.mark.parametrize(
    ("fields", "message"),
    [({"stairs_landing_m": -0.1}, "stairs_landing_m -0.1"),
     ({"stairs_start_m": float("nan")}, "stairs_start_m nan"),
     ({"stairs_count": True}, "stairs_count True"),
     ({"stairs_count": 2.0}, "stairs_count 2.0")],
)  # fmt: skip
def test_bad_stairs_fields_are_refused(fields: dict, message: str) -> None:
    with pytest.raises(ModelError, match=message):
        Terrain(kind="stairs", **fields)


def test_simulate_refuses_a_bad_stairs_spec_in_one_line() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "gaitlib.simulate", "--speed", "0.5", "--duration", "1",
         "--terrain", "stairs:abc:0.3:5"],
        cwd=REPO, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    lines = [line for line in result.stderr.splitlines()
             if line.strip() and not line.startswith("INFO:drake")]  # fmt: skip
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    assert lines == ["error: terrain 'stairs:abc:0.3:5': 'abc' is not a number"]


def test_simulate_refuses_a_too_high_rise(capsys) -> None:
    with pytest.raises(SystemExit) as exit_info:
        simulate_cli.main(["--speed", "0.5", "--terrain", "stairs:0.4:0.3:5"])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "stairs_rise_m 0.4" in err


def _dropped_spheres(terrain: Terrain, xs: np.ndarray, *, radius_m: float, mass_kg: float,
                     drop_m: float, time_step_s: float, duration_s: float):  # fmt: skip
    """Where free spheres (point contact, SAP) dropped from ``drop_m`` above the terrain at
    each of ``xs`` (y = 0) are after ``duration_s``: an array (len(xs), 3) of world positions
    (m)."""
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlantSceneGraph(builder, time_step_s)
    plant.set_discrete_contact_approximation(DiscreteContactApproximation.kSap)
    plant.set_contact_model(ContactModel.kPoint)
    add_terrain(plant, terrain, _material())
    balls = []
    for k in range(len(xs)):
        ball = plant.AddRigidBody(f"ball_{k}", SpatialInertia.SolidSphereWithMass(
            mass_kg, max(radius_m, 0.01)))  # fmt: skip
        plant.RegisterCollisionGeometry(ball, RigidTransform(), Sphere(radius_m), "ball",
                                        _material())  # fmt: skip
        balls.append(ball)
    plant.Finalize()
    simulator = Simulator(builder.Build())
    context = plant.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    for ball, x, height in zip(balls, xs, terrain.height_m(xs, 0.0), strict=True):
        plant.SetFreeBodyPose(context, ball, RigidTransform([x, 0.0, height + drop_m]))
    simulator.AdvanceTo(duration_s)
    return np.array([plant.EvalBodyPoseInWorld(context, ball).translation() for ball in balls])


def test_spheres_come_to_rest_on_the_treads() -> None:
    stairs = Terrain(kind="stairs", stairs_rise_m=0.12, stairs_run_m=0.3, stairs_count=2,
                     stairs_start_m=0.0)  # fmt: skip
    pit = Terrain(kind="stairs", stairs_rise_m=-0.12, stairs_count=2, stairs_start_m=0.0)
    radius_m, mass_kg, stiffness_N_per_m = 0.04, 1.0, 1e5
    sag_m = mass_kg * GRAVITY_MPS2 / stiffness_N_per_m  # the two 2e5 N/m materials in series
    for terrain in (stairs, pit):
        xs = _interior_points_x(terrain.stairs_profile_m()[0], per_span=1)
        positions = _dropped_spheres(terrain, xs, radius_m=radius_m, mass_kg=mass_kg,
                                     drop_m=0.1, time_step_s=1e-3, duration_s=1.0)  # fmt: skip
        assert positions[:, 0] == pytest.approx(xs, abs=1e-6)
        heights = terrain.height_m(xs, 0.0)
        assert positions[:, 2] == pytest.approx(heights + radius_m - sag_m, abs=2e-5)


def test_contact_points_beside_a_riser_rest_on_the_lower_tread() -> None:
    # A zero-radius contact point (the robot's toe points) carrying 10 kg sinks about 1 mm
    # into the tread at rest; dropped 0.3 mm past a riser on the lower tread, it is then
    # nearer the riser's plane than the tread's top. Boxes that met in a seam under the
    # riser gave it only the seam's side faces to push on: it sank through the step.
    stairs = Terrain(kind="stairs", stairs_rise_m=0.01, stairs_run_m=0.3, stairs_count=3,
                     stairs_start_m=0.0)  # fmt: skip
    edges, _ = stairs.stairs_profile_m()
    offset_m, mass_kg, stiffness_N_per_m = 3e-4, 10.0, 1e5  # two 2e5 N/m in series
    up = len(edges) // 2  # the lower side of a riser: before it going up, after it going down
    xs = np.concatenate([edges[:up] - offset_m, edges[up:] + offset_m])
    positions = _dropped_spheres(stairs, xs, radius_m=0.0, mass_kg=mass_kg, drop_m=0.002,
                                 time_step_s=5e-4, duration_s=0.5)  # fmt: skip
    sag_m = mass_kg * GRAVITY_MPS2 / stiffness_N_per_m
    assert positions[:, 2] == pytest.approx(stairs.height_m(xs, 0.0) - sag_m, abs=1e-4)


def test_cassie_stands_on_the_landing(compliant_plant) -> None:
    # the top tread, 0.2 m up, runs from x = -0.7 m to 0.8 m under the robot standing at x = 0
    stairs = Terrain(kind="stairs", stairs_rise_m=0.1, stairs_run_m=0.3, stairs_count=2,
                     stairs_start_m=-1.0, stairs_landing_m=1.5)  # fmt: skip
    setpoint = standing_setpoint(compliant_plant)
    sim = build_simulation(SimulationConfig(terrain=stairs),
                           controller=StandingController(compliant_plant, setpoint))  # fmt: skip
    pelvis_z = CassieCoordinates(sim.plant).q_index("pelvis_z")
    q0 = setpoint.q.copy()
    q0[pelvis_z] += 0.2
    simulator = make_simulator(sim, q0)
    recording = record(sim, simulator, 1.0)
    z = recording.positions[pelvis_z]
    assert np.abs(z - q0[pelvis_z]).max() <= 0.05
    force = ground_reaction_force_W(sim, simulator.get_context())
    weight = sim.plant.CalcTotalMass(sim.plant.CreateDefaultContext()) * GRAVITY_MPS2
    assert force[2] == pytest.approx(weight, rel=0.05)


@pytest.mark.parametrize("slope_deg", [5.0, 15.0])
def test_contact_points_at_the_foot_of_an_uphill_slope_rest_on_it(slope_deg) -> None:
    # At the concave edge where the flat ground meets an uphill slab, a loaded zero-radius
    # contact point within its penetration depth of the edge is nearer the flat box's end
    # face and the slab's end face than either top: boxes that met there pushed it only
    # sideways, and it sank through the ground (0.07 to 0.9 m). Where the flat box runs on
    # under the slab, both tops carry a point within the sag of the edge: it sinks less.
    slope = Terrain(kind="slope", slope_deg=slope_deg, slope_start_m=0.0)
    offset_m, mass_kg, stiffness_N_per_m = 3e-4, 10.0, 1e5  # two 2e5 N/m in series
    xs = np.array([-offset_m, offset_m, 3 * offset_m])
    positions = _dropped_spheres(slope, xs, radius_m=0.0, mass_kg=mass_kg, drop_m=0.002,
                                 time_step_s=5e-4, duration_s=0.5)  # fmt: skip
    sag_m = mass_kg * GRAVITY_MPS2 / stiffness_N_per_m
    depth_m = slope.height_m(positions[:, 0], 0.0) - positions[:, 2]
    assert np.all((depth_m > -1e-4) & (depth_m < sag_m + 1e-4)), depth_m
