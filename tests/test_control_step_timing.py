"""Step timing: a step retimed at its phase, the 3D-LIP rule that shortens it, and (slow) a
late backward push at 0 m/s that the shortened step survives."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from scipy.optimize import brentq

from control.phase import PhaseConfig, StepPhase
from control.step_timing import StepTimingConfig, shortened_remaining_s, touchdown_excess_mps

TC_S = 0.3


def test_retime_keeps_the_phase_and_a_switch_restores_the_nominal_step():
    step = StepPhase(PhaseConfig(step_time_s=0.4, touchdown_hold_s=0.0))
    step.retime(0.1, 0.3)  # at tau 0.25
    assert step.raw_phase(0.1) == pytest.approx(0.25)
    assert step.remaining_s(0.1) == pytest.approx(0.75 * 0.3)
    assert StepPhase.from_vector(step.config, step.to_vector()) == step
    assert not step.update(0.299, swing_force_N=0.0)
    assert step.update(0.325, swing_force_N=0.0)  # tau = 1 at 0.1 + 0.225 s
    assert step.duration_s == 0.4 and step.step_start_s == pytest.approx(0.325)


def test_no_shortening_inside_the_bands():
    config = StepTimingConfig(sagittal_band_mps=0.5, lateral_band_mps=0.5)
    # at rest over the stance foot: the pendulum stays, the gait's touchdown velocity 0.3 m/s
    r = shortened_remaining_s([0.0, 0.0], [0.0, 0.0], 0.3, 0.1, [0.3, -0.3], TC_S, config)
    assert r == 0.3


def test_the_step_ends_before_the_touchdown_speed_leaves_its_band():
    """A centre of mass 0.05 m ahead at 0.8 m/s against a gait that lands at 0.4 m/s: the
    remaining time is the largest candidate inside the band, checked against the root of the
    pendulum's closed form ``x / Tc sinh(r / Tc) + v cosh(r / Tc) = 0.4 + band``."""
    config = StepTimingConfig(sagittal_band_mps=0.6, lateral_band_mps=0.6, candidates=21)
    com, velocity, gait = [0.05, 0.0], [0.8, 0.0], [0.4, 0.0]
    remaining, shortest = 0.3, 0.1
    assert touchdown_excess_mps(com, velocity, remaining, gait, TC_S, config) > 0
    r = shortened_remaining_s(com, velocity, remaining, shortest, gait, TC_S, config)
    root = brentq(lambda s: 0.05 / TC_S * math.sinh(s / TC_S) + 0.8 * math.cosh(s / TC_S)
                  - 1.0, 0.0, remaining)  # fmt: skip
    step = (remaining - shortest) / (config.candidates - 1)
    assert root - step - 1e-12 <= r <= root + 1e-12
    assert touchdown_excess_mps(com, velocity, r, gait, TC_S, config) <= 0


def test_a_step_that_shortening_cannot_help_keeps_its_time():
    """Lateral: a centre of mass 0.1 m beside the stance foot moving back towards it at
    0.35 m/s slows down in the pendulum; a shorter step would land it faster (further from
    the gait's 0 m/s), so the time is kept."""
    config = StepTimingConfig(sagittal_band_mps=0.1, lateral_band_mps=0.1)
    remaining = 0.3
    com, velocity, gait = [0.0, 0.1], [0.0, -0.35], [0.0, 0.0]
    assert touchdown_excess_mps(com, velocity, remaining, gait, TC_S, config) > 0
    assert shortened_remaining_s(com, velocity, remaining, 0.1, gait, TC_S, config) == remaining


def test_bad_step_timing_config_is_refused():
    with pytest.raises(ValueError, match="min_step_time_s -0.1"):
        StepTimingConfig(min_step_time_s=-0.1)
    with pytest.raises(ValueError, match="candidates 1"):
        StepTimingConfig(candidates=1)


@pytest.mark.slow
def test_a_late_backward_push_at_rest_is_survived_on_a_shortened_step(monkeypatch):
    """(0 m/s, 180 deg, phase 0.75) took 16.9 N s before the step timing
    (docs/benchmarks.md, session 17); 20 N s in 0.1 s is survived now, and the log shows a
    step was shortened."""
    from control.robustness import PushCell, PushTrial
    from gaitlib.core.library import GaitLibrary
    from gaitlib.core.manifest import DEFAULT_CACHE_DIR

    library = GaitLibrary.load_walkable(Path(DEFAULT_CACHE_DIR))
    trial = PushTrial(0.0, "library", 180.0, 0.75, 0.1)
    cell = PushCell(library, library.gait(0.0), trial)
    shortened = []
    original = StepPhase.retime

    def recorded(self, time_s, duration_s):
        shortened.append(duration_s)
        original(self, time_s, duration_s)

    monkeypatch.setattr(StepPhase, "retime", recorded)
    assert cell.survives(200.0)
    assert shortened and min(shortened) < 0.4 - 1e-6
