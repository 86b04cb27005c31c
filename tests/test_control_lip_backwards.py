"""The 3D-LIP baseline walking backwards on the shipped library: where its lateral sway has
the least margin (a walk primitive too wide for the gaits lets the sway grow over ten seconds
into a spin and a fall)."""

import pytest

from control.commands import CommandSchedule, VelocityCommand
from control.regulation import RegulationConfig
from control.run import RunConfig, run_walking
from control.walking_controller import WalkingConfig
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import DEFAULT_CACHE_DIR

DURATION_S = 20.0
LATERAL_RMSE_LIMIT_MPS = 0.1
"""Lateral speed RMSE over the score window (m/s); about 0.02 in a steady walk, 0.3 to 0.5
where the sway grows."""
YAW_RATE_LIMIT_RADPS = 0.05
"""Mean yaw rate over the score window (rad/s); under 0.01 in a steady walk, 0.3 and more
where the robot spins."""


@pytest.fixture(scope="module")
def library() -> GaitLibrary:
    return GaitLibrary.load(DEFAULT_CACHE_DIR)


@pytest.mark.slow  # 20 s of simulation, about 20 s here
@pytest.mark.parametrize("vx_mps", [-0.75, -0.5])
def test_lip_baseline_walks_backwards_without_a_growing_sway(library, vx_mps):
    commands = CommandSchedule.constant(VelocityCommand(vx_mps, 0.0, 0.0))
    config = RunConfig(duration_s=DURATION_S,
                       controller=WalkingConfig(regulation=RegulationConfig(mode="lip")))
    result = run_walking(library, commands, library.gait(vx_mps), config)
    assert not result.fell, result.fall_time_s
    assert result.mean_speed_mps < 0.5 * vx_mps  # backwards (the baseline walks short)
    assert result.lateral_speed_rmse_mps < LATERAL_RMSE_LIMIT_MPS
    assert abs(result.mean_yaw_rate_radps) < YAW_RATE_LIMIT_RADPS
