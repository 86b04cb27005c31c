"""Figures of a plan: xy footprint plot (PNG) and 3D LIP animation (GIF), written atomically.

Both use matplotlib's Agg backend (no display). Feet are drawn as 0.17 m x 0.05 m rectangles,
about the span of Cassie's toe contact points, oriented by the footstep heading.
"""

from __future__ import annotations

import io
import os
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import PillowWriter  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

from common.cli import atomic_write_bytes  # noqa: E402
from planning.lip.footsteps import rotation  # noqa: E402
from planning.lip.plan import Footstep, LipPlan  # noqa: E402

FOOT_LENGTH_M = 0.17
FOOT_WIDTH_M = 0.05
_SIDE_COLOURS = {"left": "tab:blue", "right": "tab:red"}


def foot_outline_m(xy_m: tuple[float, float], heading_rad: float) -> np.ndarray:
    """Return the 4 corners (world xy, metres) of a foot rectangle centred on ``xy_m``."""
    half = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]]) * [FOOT_LENGTH_M, FOOT_WIDTH_M] / 2
    return np.asarray(xy_m) + half @ rotation(heading_rad).T


def _com_path(plan: LipPlan) -> tuple[np.ndarray, np.ndarray]:
    times = plan.sample_times_s(plan.scenario.output.sample_period_s)
    return times, np.array([plan.sample(float(t)).com_position_m for t in times])


def _draw_foot(axes: plt.Axes, footstep: Footstep, *, modified: bool) -> None:
    xy = footstep.modified_xy_m if modified else footstep.reference_xy_m
    colour = _SIDE_COLOURS[footstep.side]
    axes.add_patch(
        Polygon(
            foot_outline_m(xy, footstep.heading_rad),
            closed=True,
            facecolor=colour if modified else "none",
            edgecolor=colour,
            alpha=0.55 if modified else 0.9,
            linestyle="-" if modified else "--",
        )
    )


def write_footprint_plot(plan: LipPlan, path: str | os.PathLike[str]) -> Path:
    """Write the xy-plane plot (CoM path, reference and modified footprints) as a PNG.

    Args:
        plan: The plan to draw.
        path: Destination PNG file.

    Returns:
        The written path.
    """
    _, com = _com_path(plan)
    figure, axes = plt.subplots(figsize=(7.0, 6.0), dpi=110)
    try:
        axes.plot(com[:, 0], com[:, 1], color="k", linewidth=1.5, label="CoM path")
        swing = plan.initial_swing_foot
        axes.add_patch(Polygon(foot_outline_m(swing.modified_xy_m, swing.heading_rad), color="0.6"))
        for footstep in plan.footsteps:
            _draw_foot(axes, footstep, modified=False)
            _draw_foot(axes, footstep, modified=True)
            x, y = footstep.modified_xy_m
            label = f"{footstep.index}"
            if footstep.ground_height_m != plan.initial_swing_foot.ground_height_m:
                label += f"\nz={footstep.ground_height_m:.2f}"
            axes.annotate(label, (x, y), fontsize=7, ha="center", va="center")
            if footstep.adjustment_m > 1e-3:
                axes.annotate(
                    "",
                    xy=footstep.modified_xy_m,
                    xytext=footstep.reference_xy_m,
                    arrowprops={"arrowstyle": "->", "color": "0.3", "linewidth": 0.8},
                )
        axes.plot([], [], color="tab:red", linewidth=6, alpha=0.55, label="right foot (p*)")
        axes.plot([], [], color="tab:blue", linewidth=6, alpha=0.55, label="left foot (p*)")
        axes.plot([], [], color="0.3", linestyle="--", label="reference p (dashed)")
        axes.set_aspect("equal", adjustable="datalim")
        axes.autoscale_view()
        axes.grid(True, linewidth=0.3)
        axes.set_xlabel("x (m)")
        axes.set_ylabel("y (m)")
        axes.set_title(f"3D-LIP {plan.scenario.name}: CoM path and footprints (world xy)")
        axes.legend(loc="best", fontsize=8)
        buffer = io.BytesIO()
        figure.savefig(buffer, format="png")
    finally:
        plt.close(figure)
    return atomic_write_bytes(path, buffer.getvalue())


def write_animation(plan: LipPlan, path: str | os.PathLike[str]) -> Path:
    """Write a real-time 3D animation of the LIP (CoM, legs, feet, treads) as a GIF.

    Args:
        plan: The plan to animate.
        path: Destination GIF file.

    Returns:
        The written path.
    """
    fps = plan.scenario.output.animation_fps
    frame_times = np.append(np.arange(0.0, plan.duration_s, 1.0 / fps), plan.duration_s)
    _, com = _com_path(plan)
    footsteps = (plan.initial_swing_foot, *plan.footsteps)
    figure = plt.figure(figsize=(6.0, 5.0), dpi=80)
    axes = figure.add_subplot(projection="3d")
    try:
        treads = [
            np.column_stack(
                [foot_outline_m(f.modified_xy_m, f.heading_rad), np.full(4, f.ground_height_m)]
            )
            for f in footsteps
        ]
        axes.add_collection3d(
            Poly3DCollection(
                treads,
                facecolors=[_SIDE_COLOURS[f.side] for f in footsteps],
                alpha=0.5,
            )
        )
        axes.plot(com[:, 0], com[:, 1], com[:, 2], color="0.7", linewidth=0.8)
        (trail,) = axes.plot([], [], [], color="k", linewidth=1.5)
        (stance_leg,) = axes.plot([], [], [], color="tab:green", linewidth=2.5, marker="o")
        (swing_leg,) = axes.plot([], [], [], color="tab:orange", linewidth=1.5, marker="o")
        corners = np.vstack([*treads, com])
        low = corners.min(axis=0) - [0.15, 0.15, 0.0]
        high = corners.max(axis=0) + [0.15, 0.15, 0.1]
        axes.set_xlim(low[0], high[0])
        axes.set_ylim(low[1], high[1])
        axes.set_zlim(low[2], high[2])
        axes.set_box_aspect(tuple(high - low))
        axes.set_xlabel("x (m)")
        axes.set_ylabel("y (m)")
        axes.set_zlabel("z (m)")
        title = axes.set_title("")

        frames = [plan.sample(float(t)) for t in frame_times]
        frame_com = np.array([sample.com_position_m for sample in frames])

        def draw(frame: int) -> None:
            sample = frames[frame]
            done = frame_com[: frame + 1]
            trail.set_data_3d(done[:, 0], done[:, 1], done[:, 2])
            for leg, foot in ((stance_leg, sample.stance_foot_m), (swing_leg, sample.swing_foot_m)):
                ends = np.array([foot, sample.com_position_m])
                leg.set_data_3d(ends[:, 0], ends[:, 1], ends[:, 2])
            title.set_text(f"3D-LIP {plan.scenario.name}  t = {sample.time_s:.2f} s")

        writer = PillowWriter(fps=fps)
        with tempfile.TemporaryDirectory() as scratch:
            temporary = Path(scratch) / "animation.gif"
            with writer.saving(figure, temporary, dpi=figure.dpi):
                for frame in range(len(frames)):
                    draw(frame)
                    writer.grab_frame()
            data = temporary.read_bytes()
    finally:
        plt.close(figure)
    return atomic_write_bytes(path, data)
