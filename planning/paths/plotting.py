"""Figures of planning scenes and paths (matplotlib, Agg backend), written atomically."""

from __future__ import annotations

import io
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

from common.cli import atomic_write_bytes  # noqa: E402
from planning.paths.scene import Scene  # noqa: E402

_STYLES = {
    "apf": {"color": "tab:orange", "linestyle": "--", "zorder": 4},
    "apf_escape": {"color": "tab:green", "linestyle": "-", "zorder": 3},
    "apf_escape_shortcut": {"color": "tab:olive", "linestyle": "-.", "zorder": 3},
    "astar": {"color": "tab:blue", "linestyle": ":", "zorder": 2},
    "theta_star": {"color": "tab:purple", "linestyle": "-", "zorder": 2},
    "exact": {"color": "black", "linestyle": "-", "linewidth": 0.8, "zorder": 5},
}


def draw_scene(axes: Axes, scene: Scene, paths: Mapping[str, np.ndarray]) -> None:
    """Draw obstacles (grey), inflated outlines (dotted), start, goal and labelled paths."""
    for cx, cy, radius in scene.obstacles:
        axes.add_patch(Circle((cx, cy), radius, color="0.45"))
        axes.add_patch(
            Circle((cx, cy), radius + scene.robot_radius_m, fill=False, ls=":", color="0.6")
        )
    for name, path in paths.items():
        style = {"linewidth": 1.4} | _STYLES.get(name, {})
        axes.plot(path[:, 0], path[:, 1], label=name, **style)
    axes.plot(*scene.start, "ko", markersize=5)
    axes.plot(*scene.goal, "k*", markersize=9)
    x_min, x_max, y_min, y_max = scene.bounds
    axes.set_xlim(x_min, x_max)
    axes.set_ylim(y_min, y_max)
    axes.set_aspect("equal")
    axes.set_xlabel("x [m]")
    axes.set_ylabel("y [m]")


def save_scene_grid(
    path: str | os.PathLike[str],
    scenes: Sequence[Scene],
    paths: Sequence[Mapping[str, np.ndarray]],
    titles: Sequence[str],
) -> Path:
    """Save a grid of scene panels as a PNG.

    Args:
        path: Destination PNG file.
        scenes: One scene per panel.
        paths: Per panel, planner name -> path of shape (N, 2) in metres.
        titles: Per panel title.

    Returns:
        The written file.
    """
    columns = min(3, len(scenes))
    rows = math.ceil(len(scenes) / columns)
    figure, axes_grid = plt.subplots(rows, columns, figsize=(4.2 * columns, 4.2 * rows))
    flat_axes = np.atleast_1d(axes_grid).ravel()
    for axes, scene, panel_paths, title in zip(
        flat_axes[: len(scenes)], scenes, paths, titles, strict=True
    ):
        draw_scene(axes, scene, panel_paths)
        axes.set_title(title, fontsize=9)
    for axes in flat_axes[len(scenes) :]:
        axes.set_visible(False)
    flat_axes[0].legend(loc="upper left", fontsize=8)
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=110)
    plt.close(figure)
    return atomic_write_bytes(path, buffer.getvalue())
