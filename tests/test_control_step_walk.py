"""Short closed-loop walks onto a step, on the shipped library: the controller not told of
the step (a disturbance), and told of flat ground (which must change nothing)."""

import numpy as np
import pytest

from cassie_model.builder import make_plant
from cassie_model.coordinates import CassieCoordinates
from control.commands import CommandSchedule, VelocityCommand
from control.footstep import FootstepConfig
from control.run import RunConfig, run_walking
from control.simulation import SimulationConfig
from control.terrain import Terrain
from control.walking_controller import WalkingConfig
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import DEFAULT_CACHE_DIR

SPEED_MPS = 0.3
STEP = Terrain(kind="stairs", stairs_rise_m=0.05, stairs_run_m=0.3, stairs_count=1,
               stairs_start_m=0.5, stairs_landing_m=5.0)  # fmt: skip


@pytest.fixture(scope="module")
def library() -> GaitLibrary:
    return GaitLibrary.load(DEFAULT_CACHE_DIR)


def _walk(library, terrain, duration_s, known, footstep: FootstepConfig | None = None):
    config = RunConfig(duration_s=duration_s, simulation=SimulationConfig(terrain=terrain),
                       controller=WalkingConfig(footstep=footstep or FootstepConfig()),
                       known_terrain=known)  # fmt: skip
    commands = CommandSchedule.constant(VelocityCommand(SPEED_MPS, 0.0, 0.0))
    return run_walking(library, commands, library.gait(SPEED_MPS), config)


def test_a_walk_onto_a_5_cm_step(library):
    result = _walk(library, STEP, 5.0, known=False)
    assert not result.fell
    coords = CassieCoordinates(make_plant(variant="compliant"))
    x = result.positions[coords.q_index("pelvis_x"), -1]
    z = result.positions[coords.q_index("pelvis_z"), -1]
    assert x > STEP.stairs_start_m + 0.3  # well onto the step
    assert STEP.height_m(x, 0.0) == pytest.approx(0.05)
    assert z > 0.85 + 0.05  # standing on it, not collapsed


def test_a_known_flat_ground_changes_nothing(library):
    unknown = _walk(library, Terrain(), 1.0, known=False)
    known = _walk(library, Terrain(), 1.0, known=True)
    np.testing.assert_allclose(known.positions, unknown.positions, atol=1e-9)
    assert np.all(known.log.step_height_m == 0.0)


def test_a_known_flat_ground_with_a_footstep_plan_changes_nothing(library):
    unknown = _walk(library, Terrain(), 1.0, known=False)
    known = _walk(library, Terrain(), 1.0, known=True, footstep=FootstepConfig(plan_steps=5))
    np.testing.assert_allclose(known.positions, unknown.positions, atol=1e-9)
    assert np.all(known.log.step_height_m == 0.0)
