"""Push robustness: the bisection, pushes timed by the step phase, one push survived and one not."""

from __future__ import annotations

import numpy as np
import pytest

import gaitlib.robustness as robustness_cli
from control.commands import CommandError, CommandSchedule, Push, VelocityCommand
from control.robustness import PushCell, PushTrial, largest_survived
from control.run import RunConfig, run_walking
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import DEFAULT_CACHE_DIR


@pytest.fixture(scope="module")
def library() -> GaitLibrary:
    return GaitLibrary.load_walkable(DEFAULT_CACHE_DIR)


@pytest.mark.parametrize("boundary", [0.0, 12.5, 41.0, 99.9])
def test_bisection_brackets_the_boundary_of_a_stand_in(boundary: float) -> None:
    calls = []

    def survives(force: float) -> bool:
        calls.append(force)
        return force <= boundary

    result = largest_survived(survives, 100.0, 7)
    assert result.survived <= boundary < result.failed
    assert result.failed - result.survived == pytest.approx(100.0 / 2**7)
    assert len(calls) == 8 and [t[0] for t in result.trials] == calls


def test_bisection_stops_when_the_upper_end_survives() -> None:
    result = largest_survived(lambda force: True, 60.0, 5)
    assert result.survived == 60.0 and result.failed is None and len(result.trials) == 1
    with pytest.raises(ValueError, match="high > 0"):
        largest_survived(lambda force: True, 0.0, 5)


@pytest.mark.slow
def test_a_phased_push_begins_at_its_phase_of_the_first_step_after_its_start(library) -> None:
    push = Push(20.0, 1.0, 0.1, 90.0, step_phase=0.5)
    schedule = CommandSchedule.constant(VelocityCommand(0.5))
    result = run_walking(library, schedule, library.gait(0.5), RunConfig(duration_s=2.2),
                         pushes=[push])  # fmt: skip
    first_step = min(t for t in result.log.touchdown_times_s if t >= 1.0)
    assert result.push_onsets_s[0] == pytest.approx(first_step + 0.5 * 0.4, abs=1e-3)
    with pytest.raises(CommandError, match="step phase"):
        Push(20.0, 1.0, 0.1, 90.0, step_phase=1.0)


def test_a_push_cell_survives_a_small_push_not_a_large_one_and_ends_as_one_run(library) -> None:
    trial = PushTrial(0.5, "library", 90.0, 0.25, 0.1, force_N=50.0, settle_s=1.0, recover_s=1.5)
    start = library.gait(0.5)
    cell = PushCell(library, start, trial)
    assert not cell.survives(1500.0)
    assert cell.survives(50.0)  # from the same copy of the settled walk, untouched by the fall
    schedule = CommandSchedule.constant(VelocityCommand(0.5))
    whole = run_walking(library, schedule, start, trial.run_config(), pushes=[trial.push()])
    assert not whole.fell
    times_s, samples = cell.samples()
    n = min(len(times_s), len(whole.times_s) - 1)  # run_walking may append the end state
    np.testing.assert_allclose(times_s[:n], whole.times_s[:n], rtol=0, atol=1e-9)
    np.testing.assert_allclose(samples[: whole.positions.shape[0], :n], whole.positions[:, :n],
                               rtol=0, atol=1e-9)  # fmt: skip
    assert times_s[n - 1] >= trial.run_config().duration_s - 0.05


@pytest.mark.parametrize(
    ("argv", "message"),
    [(["--phases", "0,1.5"], "--phases"), (["--durations", "x"], "--durations"),
     (["--speed", "3.0"], "outside the library"), (["--max-impulse", "-1"], "--max-impulse"),
     (["--directions", "0"], "--directions")],
)  # fmt: skip
def test_bad_input_is_refused_in_one_line(capsys, tmp_path, argv, message) -> None:
    with pytest.raises(SystemExit) as exit_info:
        robustness_cli.main([*argv, "--out", str(tmp_path / "out")])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())
