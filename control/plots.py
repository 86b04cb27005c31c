"""Figures of a walking run: speed (with the planned step durations), motor torques and output
tracking errors (PNG).

Drawn off-screen with ``matplotlib.figure.Figure`` and written atomically.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from cassie_model.outputs import OUTPUT_NAMES
from common.cli import write_figure_png
from control.run import RunResult

PLOT_NAMES = ("speed.png", "torques.png", "output_errors.png")


def write_plots(result: RunResult, folder: Path) -> list[Path]:
    """Write the three figures of :data:`PLOT_NAMES` into ``folder``; return their paths.

    Args:
        result: the run.
        folder: output folder (created if missing).
    """
    folder = Path(folder)
    log = result.log
    times = np.array(log.times_s)
    paths = []

    fig = Figure(figsize=(8, 4))
    ax = fig.subplots()
    ax.plot(result.times_s, result.command_vx_mps, "k--", label="commanded")
    ax.plot(result.times_s, result.speed_mps, label="measured (one-step average)")
    if len(times):
        ax.plot(times, np.array(log.velocity_H)[:, 0], alpha=0.5, label="controller estimate")
    for t in log.touchdown_times_s:
        ax.axvline(t, color="0.9", lw=0.5, zorder=0)
    ax.set(xlabel="time (s)", ylabel="forward speed (m/s)", title="Speed")
    ax.legend(loc="best")
    if len(times):  # the step timing's work: the duration planned for each step
        steps = ax.twinx()
        steps.step(times, log.step_duration_s, where="post", color="0.6", lw=0.8)
        steps.set_ylabel("planned step duration (s)", color="0.4")
    paths.append(write_figure_png(fig, folder / PLOT_NAMES[0]))

    fig = Figure(figsize=(8, 5))
    ax = fig.subplots()
    if len(times):
        ratio = np.array(log.torque_Nm) / result.u_limit_Nm
        for k, name in enumerate(result.actuator_names):
            ax.plot(times, ratio[:, k], lw=0.8, label=name)
    ax.axhline(1.0, color="k", lw=0.5)
    ax.axhline(-1.0, color="k", lw=0.5)
    ax.set(xlabel="time (s)", ylabel="torque / limit", title="Commanded motor torques")
    ax.legend(loc="upper right", ncol=2, fontsize=7)
    paths.append(write_figure_png(fig, folder / PLOT_NAMES[1]))

    fig = Figure(figsize=(10, 7))
    axes = fig.subplots(3, 3, sharex=True)
    errors = np.array(log.output_error) if len(times) else np.zeros((0, 9))
    for k, (ax, name) in enumerate(zip(axes.ravel(), OUTPUT_NAMES, strict=True)):
        if len(times):
            ax.plot(times, errors[:, k], lw=0.8)
        unit = "m" if "length" in name else "rad"
        ax.set_title(f"{name} ({unit})", fontsize=9)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    fig.suptitle("Output tracking errors h0 - h_d")
    paths.append(write_figure_png(fig, folder / PLOT_NAMES[2]))
    return paths
