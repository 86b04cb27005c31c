"""Closed-loop sideways walks at the lateral corners of the shipped library, in place: the
lateral speed the library ends at, where the lateral loop has the least margin (a roll gain
too high for the gaits there lets the lateral sway grow over ten seconds into a fall)."""

import pytest

from control.commands import CommandSchedule, VelocityCommand
from control.run import RunConfig, run_walking
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import DEFAULT_CACHE_DIR

DURATION_S = 20.0
LATERAL_TOLERANCE_MPS = 0.02
"""Mean lateral speed against the command (m/s); a walk that sways into a fall is 0.05 to
0.06 m/s short over its window."""
RMSE_LIMIT_MPS = 0.03
"""Forward and lateral speed RMSE over the score window (m/s); about 0.01 in a steady walk,
above 0.1 where the sway grows."""


@pytest.fixture(scope="module")
def library() -> GaitLibrary:
    return GaitLibrary.load(DEFAULT_CACHE_DIR)


@pytest.mark.slow  # 20 s of simulation, about 20 s here
@pytest.mark.parametrize("vy_mps", [0.3, -0.3])
def test_walks_sideways_in_place_at_the_librarys_lateral_end(library, vy_mps):
    commands = CommandSchedule.constant(VelocityCommand(0.0, vy_mps, 0.0))
    result = run_walking(library, commands, library.gait(0.0), RunConfig(duration_s=DURATION_S))
    assert not result.fell, result.fall_time_s
    assert result.mean_lateral_speed_mps == pytest.approx(vy_mps, abs=LATERAL_TOLERANCE_MPS)
    assert result.lateral_speed_rmse_mps < RMSE_LIMIT_MPS
    assert result.speed_rmse_mps < RMSE_LIMIT_MPS
