"""Figures of a closed-loop planning run (PNG, off-screen ``matplotlib.figure.Figure``).

``path.png``: the true obstacles (grey) and the detected ones (red outlines, dotted: inflated by
the robot radius), the walked pelvis path, the guidance reference (slalom) if any, start, goal
and goal tolerance. ``commands.png``: the commanded heading-frame velocity (vx, vy) over time
against the walked world velocity (averaged over a stride). World frame, metres, seconds.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from common.cli import write_figure_png
from planning.paths.scene import Scene

PLOT_NAMES = ("path.png", "commands.png")
VELOCITY_WINDOW_S = 0.8
"""Averaging window of the walked velocity: one stride (two 0.4 s steps), which averages out
the lateral sway (s)."""


def write_run_plots(
    folder: Path,
    *,
    truth: Scene,
    detected_m: np.ndarray,
    path_m: np.ndarray,
    times_s: np.ndarray,
    commands_mps: np.ndarray,
    goal_tolerance_m: float,
    reference_m: np.ndarray | None = None,
    title: str = "",
) -> list[Path]:
    """Write the figures of :data:`PLOT_NAMES` into ``folder`` (created if missing).

    Args:
        folder: Output folder.
        truth: Start, goal, bounds, robot radius and the true obstacles.
        detected_m: Detected obstacles, shape (M, 3): x, y, radius (m).
        path_m: Walked pelvis positions, shape (N, 2), world frame (m).
        times_s: Their times, shape (N,) (s).
        commands_mps: Commanded heading-frame (vx, vy) at those times, shape (N, 2) (m/s).
        goal_tolerance_m: Radius of the goal circle drawn (m).
        reference_m: Optional guidance reference path, shape (K, 2) (m).
        title: Figure title.

    Returns:
        The written files.
    """
    folder = Path(folder)
    fig = Figure(figsize=(10, 4.5))
    ax = fig.subplots()
    for cx, cy, radius in truth.obstacles:
        ax.add_patch(Circle((cx, cy), radius, color="0.5", label=None))
    for cx, cy, radius in np.asarray(detected_m).reshape(-1, 3):
        ax.add_patch(Circle((cx, cy), radius, fill=False, color="tab:red", lw=1.2))
        ax.add_patch(Circle((cx, cy), radius + truth.robot_radius_m, fill=False, ls=":",
                            color="tab:red", lw=0.8))  # fmt: skip
    if reference_m is not None:
        ax.plot(reference_m[:, 0], reference_m[:, 1], "--", color="tab:green", lw=1,
                label="guidance reference")  # fmt: skip
    ax.plot(path_m[:, 0], path_m[:, 1], color="tab:blue", lw=1.5, label="pelvis path")
    ax.add_patch(Circle(truth.goal, goal_tolerance_m, fill=False, color="k", lw=0.8))
    ax.plot(*truth.start, "ko", ms=5, label="start")
    ax.plot(*truth.goal, "k*", ms=10, label="goal")
    ax.plot([], [], color="0.5", lw=6, label="true obstacles")
    ax.plot([], [], color="tab:red", lw=1.2, label="detected (dotted: + robot radius)")
    x_min, x_max, y_min, y_max = truth.bounds
    ax.set(xlim=(x_min, x_max), ylim=(y_min, y_max), xlabel="x (m)", ylabel="y (m)",
           title=title or "Closed-loop run")  # fmt: skip
    ax.set_aspect("equal")
    ax.legend(loc="upper left", fontsize=7, ncol=3)
    paths = [write_figure_png(fig, folder / PLOT_NAMES[0])]

    fig = Figure(figsize=(9, 5))
    axes = fig.subplots(2, 1, sharex=True)
    walked = walked_velocity_mps(times_s, path_m)
    for k, (ax, name) in enumerate(zip(axes, ("x", "y"), strict=True)):
        ax.plot(times_s, commands_mps[:, k], "k--", lw=1, label=f"commanded v{name} (heading)")
        ax.plot(times_s, walked[:, k], color="tab:blue", lw=1,
                label=f"walked v{name} (world, one-stride average)")  # fmt: skip
        ax.set_ylabel(f"v{name} (m/s)")
        ax.legend(loc="best", fontsize=7)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("Commands and walked velocity")
    paths.append(write_figure_png(fig, folder / PLOT_NAMES[1]))
    return paths


def walked_velocity_mps(
    times_s: Sequence[float], path_m: np.ndarray, window_s: float = VELOCITY_WINDOW_S
) -> np.ndarray:
    """World velocity (N, 2) averaged over the last ``window_s`` at each sample (m/s).

    >>> times = np.arange(5) * 0.1
    >>> walked_velocity_mps(times, np.column_stack((0.5 * times, 0 * times)), 0.2)[-1]
    array([0.5, 0. ])
    """
    times = np.asarray(times_s, dtype=float)
    velocity = np.zeros((len(times), 2))
    for k in range(1, len(times)):
        j = min(int(np.searchsorted(times, times[k] - window_s - 1e-9)), k - 1)
        velocity[k] = (path_m[k] - path_m[j]) / (times[k] - times[j])
    return velocity
