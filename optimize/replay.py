"""Meshcat replay of a gait: several steps, each the mirror of the last, shifted by the step
(its length and its height)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from cassie_model.visualize import replay_html
from common.cli import atomic_write_text
from optimize.dircon import StepModel, step_shift_q
from optimize.gait import Gait
from optimize.validate import DenseTrajectory

REPLAY_RATE_HZ = 50.0


def walking_positions(gait: Gait, steps: int,
                      partner: Gait | None = None) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Times (s) and positions (nq x samples) of ``steps`` consecutive steps.

    Step n is the gait mirrored n times and moved ahead by n step lengths and up by n step
    heights, so it starts where step n-1 touched down. Of a two-step gait (``partner``, the
    right step of the mirrored gait, :mod:`optimize.pair`), the odd steps are the partner
    mirrored and moved to where the gait's step touched down, and each stride of two steps
    moves by both steps' shifts (along y by twice the lateral speed times the step time).
    """
    model = StepModel(gait.problem.stance)
    T = gait.problem.step_time_s
    local = np.arange(0.0, T, 1.0 / REPLAY_RATE_HZ)
    coords = model.coords
    shift = step_shift_q(gait.problem, coords)
    if partner is None:
        offsets = [shift, shift]
        trajectories = [DenseTrajectory(gait, model)] * 2
    else:  # where the mirrored partner starts, and the stride of the two steps
        offsets = [coords.mirror_q(shift), step_shift_q(partner.problem, coords)]
        trajectories = [DenseTrajectory(gait, model), DenseTrajectory(partner, model)]
    times, columns = [], []
    for n in range(steps):
        for t in local:
            q = trajectories[n % 2].q(t)
            for _ in range(n % 2):
                q = coords.mirror_q(q)
            if partner is None:
                q += n * shift
            else:
                q += (n // 2) * (offsets[0] + offsets[1]) + (n % 2) * offsets[0]
            times.append(n * T + t)
            columns.append(q)
    return np.array(times), np.array(columns).T


def write_replay(gait: Gait, path: Path, *, steps: int = 4, partner: Gait | None = None) -> Path:
    """Write a self-contained HTML replay of ``steps`` steps to ``path`` (``partner``: as in
    :func:`walking_positions`)."""
    times, positions = walking_positions(gait, steps, partner)
    return atomic_write_text(path, replay_html(times, positions, variant="fixed"))
