"""Meshcat HTML replay of a full-model kinematic playback (fixed-spring Cassie).

The playback is subsampled to about ``rate_hz`` (50 Hz by default: about 1.5 MB per second of
motion). :func:`cassie_model.visualize.replay_html` draws the flat ground at z = 0 and aims at
the origin; here the camera frames all footsteps, and raised footsteps (stairs) get a grey pad
under the foot so the robot is not seen standing in the air.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from pydrake.geometry import Box, Meshcat, Rgba
from pydrake.math import RigidTransform, RotationMatrix

from cassie_model.visualize import GROUND_COLOR, replay_html
from planning.lip.plan import LipPlan
from planning.lip.playback import Playback

REPLAY_RATE_HZ = 50.0
"""Default frame rate of the replay (Hz)."""
PAD_SIZE_M = (0.3, 0.24)
"""Length (along the foot) and width of the pad drawn under a raised footstep (m)."""
RAISED_HEIGHT_M = 1e-3
"""Footsteps higher than this above z = 0 get a pad (m)."""
CAMERA_DIRECTION = np.array([0.45, -0.75, 0.35]) / np.linalg.norm([0.45, -0.75, 0.35])
"""From the middle of the footsteps towards the camera (world, unit)."""
CAMERA_TARGET_HEIGHT_M = 0.5
CAMERA_MIN_DISTANCE_M = 2.0
CAMERA_DISTANCE_PER_EXTENT = 1.3
"""Camera distance per metre of the footsteps' largest xy extent."""


class _PlanSceneMeshcat(Meshcat):
    """A ``Meshcat`` that frames the whole walk and adds footstep pads before its HTML is taken.

    ``replay_html`` clears the scene and aims its camera at the origin when it starts, so both
    are done at the end.
    """

    def __init__(self, plan: LipPlan) -> None:
        super().__init__()
        self._plan = plan

    def StaticHtml(self) -> str:  # noqa: N802 (Drake's method name)
        xy = np.array([f.modified_xy_m for f in self._plan.footsteps])
        centre = np.append(xy.mean(axis=0), CAMERA_TARGET_HEIGHT_M)
        extent = float(np.ptp(xy, axis=0).max())
        distance = max(CAMERA_MIN_DISTANCE_M, CAMERA_DISTANCE_PER_EXTENT * extent)
        self.SetCameraPose(centre + distance * CAMERA_DIRECTION, centre)
        color = Rgba(*GROUND_COLOR)
        raised = (f for f in self._plan.footsteps if f.ground_height_m > RAISED_HEIGHT_M)
        for footstep in raised:
            height = footstep.ground_height_m
            path = f"/footstep_pads/{footstep.index}"
            self.SetObject(path, Box(*PAD_SIZE_M, height), color)
            centre = [*footstep.modified_xy_m, height / 2]
            pose = RigidTransform(RotationMatrix.MakeZRotation(footstep.heading_rad), centre)
            self.SetTransform(path, pose)
        return super().StaticHtml()


def replay_frames(
    playback: Playback, rate_hz: float = REPLAY_RATE_HZ
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Return times (n,) s and positions (n, nq) every ``round(sample rate / rate_hz)``-th
    sample of the playback, the last pose always included."""
    times, q = playback.motion()
    stride = max(round(playback.sample_rate_hz / rate_hz), 1)
    keep = np.unique(np.append(np.arange(0, len(times), stride), len(times) - 1))
    return times[keep], q[keep]


def full_model_replay_html(
    plan: LipPlan, playback: Playback, *, rate_hz: float = REPLAY_RATE_HZ
) -> str:
    """Self-contained meshcat HTML of the full model walking ``plan`` (kinematic playback)."""
    times, q = replay_frames(playback, rate_hz)
    return replay_html(times, q.T, variant="fixed", meshcat=_PlanSceneMeshcat(plan))
