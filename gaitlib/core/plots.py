"""The library report: PNG figures over speed and the gait space, replays, an index page.

Figures (matplotlib, drawn off-screen with ``matplotlib.figure.Figure``, written atomically);
the ones over speed are of the speed line (lateral speed 0, step height 0):

* ``cost_by_speed.png``: total, torque and posture cost (N^2 m^2 s);
* ``step_length_by_speed.png``: pelvis advance per step (m);
* ``peak_torque_by_speed.png``: peak |u| over the step / the motor's torque limit, per motor;
* ``joint_trajectories.png``: every joint angle (rad) over phase, one curve per speed;
* ``fit_error_by_speed.png``: largest Bezier fit error of each output (rad or m);
* ``solve_time.png``: wall time of each gait's solve (s), failed gaits marked;
* ``cost_grid.png``: the cost over the grid, speed across and lateral speed (or, without
  lateral gaits, step height) up, a panel per value of the remaining axis; failed grid
  points marked.
"""

from __future__ import annotations

import html
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
from matplotlib import colormaps
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.figure import Figure

from common.cli import atomic_write_text, write_figure_png
from gaitlib.core.builder import OUTLIER_LABEL
from gaitlib.core.library import GaitLibrary
from gaitlib.core.virtual_constraints import OUTPUT_UNITS, describe_outputs
from optimize.dircon import StepModel
from optimize.gait import gait_file_stem
from optimize.replay import write_replay
from optimize.validate import DenseTrajectory

DPI = 110
PHASE_SAMPLES = 101
FIRST_JOINT = 7
"""Index of the first joint in q (after the pelvis quaternion and position)."""


def _speed_axis(ax, title: str, ylabel: str) -> None:
    ax.set_xlabel("speed (m/s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)


def cost_figure(library: GaitLibrary) -> Figure:
    """Cost terms of the solved gaits against speed."""
    figure = Figure(figsize=(6, 4))
    ax = figure.subplots()
    for name in ("total", "torque", "posture"):
        ax.plot(library.speeds, [fit.cost[name] for fit in library.fits], "o-", label=name)
    _speed_axis(ax, "Gait cost", "cost (N^2 m^2 s)")
    ax.legend()
    return figure


def step_length_figure(library: GaitLibrary) -> Figure:
    """Step length of the solved gaits against speed."""
    figure = Figure(figsize=(6, 4))
    ax = figure.subplots()
    ax.plot(library.speeds, [fit.step_length_m for fit in library.fits], "o-")
    _speed_axis(ax, "Step length", "pelvis advance per step (m)")
    return figure


def peak_torque_figure(library: GaitLibrary, model: StepModel) -> Figure:
    """Peak |torque| / limit of every motor against speed (first-order hold: peaks at knots)."""
    plant = model.plant
    limits = np.array([plant.get_joint_actuator(i).effort_limit()
                       for i in plant.GetJointActuatorIndices()])  # fmt: skip
    ratio = np.array([np.abs(fit.u_ff).max(axis=0) / limits for fit in library.fits])
    figure = Figure(figsize=(7, 4.5))
    ax = figure.subplots()
    colours = colormaps["tab10"]
    for i, name in enumerate(model.coords.actuator_names):
        style = "-" if name.endswith("_left") else "--"
        ax.plot(library.speeds, ratio[:, i], style, marker="o", color=colours(i % 5), label=name)
    ax.axhline(1.0, color="k", linewidth=0.8)
    _speed_axis(ax, "Peak motor torque", "peak |u| / torque limit")
    ax.legend(fontsize=7, ncol=2)
    return figure


def joint_trajectory_figure(library: GaitLibrary, model: StepModel) -> Figure:
    """Every joint angle over the step's phase, coloured by speed."""
    names = model.coords.position_names[FIRST_JOINT:]
    columns = 4
    rows = -(-len(names) // columns)
    figure = Figure(figsize=(3.2 * columns, 2.4 * rows), layout="constrained")
    axes = figure.subplots(rows, columns, sharex=True, squeeze=False).ravel()
    norm = Normalize(library.speeds.min(), library.speeds.max() + 1e-12)
    cmap = colormaps["viridis"]
    phase = np.linspace(0.0, 1.0, PHASE_SAMPLES)
    for speed in library.speeds:
        gait = library.gait(speed)
        trajectory = DenseTrajectory(gait, model)
        q = np.array([trajectory.q(tau * gait.problem.step_time_s) for tau in phase])
        for k, ax in enumerate(axes[: len(names)]):
            ax.plot(phase, q[:, FIRST_JOINT + k], color=cmap(norm(speed)), linewidth=1.0)
    for k, ax in enumerate(axes):
        if k >= len(names):
            ax.set_visible(False)
            continue
        ax.set_title(names[k], fontsize=9)
        ax.grid(True, alpha=0.3)
        if k % columns == 0:
            ax.set_ylabel("angle (rad)")
        if k >= len(names) - columns:
            ax.set_xlabel("phase")
    figure.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=axes.tolist(), label="speed (m/s)")
    return figure


def fit_error_figure(library: GaitLibrary) -> Figure:
    """Largest Bezier fit error of each output against speed: angles and lengths apart."""
    errors = np.array([fit.fit_error for fit in library.fits])
    figure = Figure(figsize=(11, 4), layout="constrained")
    title = f"Bezier fit error, degree {library.fits[0].degree}"
    for ax, unit in zip(figure.subplots(1, 2), ("rad", "m"), strict=True):
        for i, label in enumerate(describe_outputs()):
            if OUTPUT_UNITS[i] == unit:
                # a floor keeps exactly fitted outputs on the log axis
                ax.semilogy(library.speeds, np.maximum(errors[:, i], 1e-12), "o-", label=label)
        _speed_axis(ax, title, f"max |error| ({unit})")
        ax.legend(fontsize=7)
    return figure


def solve_time_figure(library: GaitLibrary) -> Figure:
    """Solve wall time of every recorded gait (the whole grid), failed ones in red."""
    entries = library.entries
    figure = Figure(figsize=(7, 4))
    ax = figure.subplots()
    colours = ["tab:blue" if entry.status == "solved" else "tab:red" for entry in entries]
    ax.scatter([entry.speed_mps for entry in entries], [entry.solve_time_s for entry in entries],
               c=colours, s=18)  # fmt: skip
    _speed_axis(ax, "Solve time, every grid point (red: failed)", "wall time (s)")
    return figure


def cost_grid_figure(library: GaitLibrary) -> Figure:
    """Total cost over the grid (module docstring), failed points as red crosses."""
    points = [entry.point for entry in library.entries]
    lateral = len({p["lateral_speed_mps"] for p in points}) > 1
    up, panels = (("lateral_speed_mps", "step_height_m") if lateral
                  else ("step_height_m", "lateral_speed_mps"))  # fmt: skip
    labels = {"lateral_speed_mps": "lateral speed (m/s)", "step_height_m": "step height (m)"}
    values = sorted({p[panels] for p in points})
    figure = Figure(figsize=(4.2 * len(values), 3.8), layout="constrained")
    axes = np.atleast_1d(figure.subplots(1, len(values), sharey=True))
    costs = [e.cost["total"] for e in library.entries if e.status == "solved"]
    norm = Normalize(min(costs, default=0.0), max(costs, default=1.0) + 1e-9)
    for ax, value in zip(axes, values, strict=True):
        here = [e for e in library.entries if e.point[panels] == value]
        solved = [e for e in here if e.status == "solved"]
        failed = [e for e in here if e.status != "solved"]
        ax.scatter([e.speed_mps for e in solved], [e.point[up] for e in solved],
                   c=[e.cost["total"] for e in solved], cmap="viridis", norm=norm, marker="s",
                   s=90)  # fmt: skip
        ax.scatter([e.speed_mps for e in failed], [e.point[up] for e in failed], c="tab:red",
                   marker="x", s=60)  # fmt: skip
        ax.set_title(f"{labels[panels]} {value:+.2f}", fontsize=9)
        ax.set_xlabel("speed (m/s)")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel(labels[up])
    figure.colorbar(ScalarMappable(norm=norm, cmap="viridis"), ax=axes.tolist(),
                    label="cost (N^2 m^2 s)")  # fmt: skip
    return figure


FIGURES: dict[str, Callable[[GaitLibrary, StepModel], Figure]] = {
    "cost_by_speed": lambda library, model: cost_figure(library.flat_line()),
    "step_length_by_speed": lambda library, model: step_length_figure(library.flat_line()),
    "peak_torque_by_speed": lambda library, model: peak_torque_figure(
        library.flat_line(), model
    ),  # fmt: skip
    "joint_trajectories": lambda library, model: joint_trajectory_figure(
        library.flat_line(), model
    ),  # fmt: skip
    "fit_error_by_speed": lambda library, model: fit_error_figure(library.flat_line()),
    "solve_time": lambda library, model: solve_time_figure(library),
    "cost_grid": lambda library, model: cost_grid_figure(library),
}
"""File stem of each figure and how it is drawn."""


def _index_html(library: GaitLibrary, images: Sequence[Path], replays: Sequence[Path]) -> str:
    rows = []
    errors = {fit.problem_key: fit.fit_error.max() for fit in library.fits}
    for entry in library.entries:
        error = errors.get(entry.problem_key)
        residual = None
        point = entry.point
        if entry.status == "solved":
            residual = library.gait(point["speed_mps"], point["step_height_m"],
                                    point["lateral_speed_mps"]).validation.get(
                                        "dynamics_residual_N")  # fmt: skip
        cells = [f"{entry.speed_mps:+.2f}", f"{point['lateral_speed_mps']:+.2f}",
                 f"{point['step_height_m']:+.2f}", entry.status,
                 f"{entry.cost.get('total', np.nan):.1f}",
                 str(entry.iterations), f"{entry.solve_time_s:.1f}",
                 "" if error is None else f"{error:.1e}",
                 "" if residual is None else f"{residual:.2f}",
                 "yes" if OUTLIER_LABEL in entry.initial_guess else "",
                 entry.initial_guess, entry.solver_status]  # fmt: skip
        rows.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in cells) + "</tr>")
    header = ["speed (m/s)", "lateral speed (m/s)", "step height (m)", "status", "cost",
              "iterations", "solve time (s)",
              "max fit error (rad or m)", "dynamics residual between knots (N or N m)",
              "re-solved as a cost outlier", "initial guess", "solver"]  # fmt: skip
    links = "".join(f'<li><a href="{p.name}">{html.escape(p.stem)}</a></li>' for p in replays)
    figures = "".join(f'<p><img src="{p.name}" alt="{p.stem}"></p>' for p in images)
    folder = html.escape(str(library.folder))
    return f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>Cassie gait library</title>
<style>body{{font-family:sans-serif;margin:2em}} td,th{{padding:2px 8px;text-align:right}}
img{{max-width:100%}}</style></head><body>
<h1>Cassie gait library</h1>
<p>{len(library.fits)} solved of {len(library.entries)} gaits, cache {folder}</p>
<table><tr>{"".join(f"<th>{h}</th>" for h in header)}</tr>{"".join(rows)}</table>
<h2>Replays</h2><ul>{links or "<li>none</li>"}</ul>
<h2>Figures</h2>{figures}
</body></html>
"""


def write_report(
    library: GaitLibrary,
    out_dir: Path,
    *,
    replay_speeds: Sequence[float] = (),
    steps: int = 4,
    progress: Callable[[str], None] | None = None,
) -> dict:
    """Write the figures, the replays of ``replay_speeds`` (stored speeds) and ``index.html``.

    Args:
        library: a loaded library with at least one solved gait.
        out_dir: output folder (created if missing).
        replay_speeds: speeds (m/s) whose gaits get a meshcat replay of ``steps`` steps.
        steps: mirrored steps per replay.
        progress: called with the name of each file after it is written.

    Returns:
        ``{"index": path, "figures": [paths], "replays": [paths]}``.
    """
    out = Path(out_dir)
    model = StepModel(library.fits[0].stance)
    images, replays = [], []
    for name, draw in FIGURES.items():
        figure = draw(library, model)
        path = out / f"{name}.png"
        images.append(
            write_figure_png(figure, path, dpi=DPI, bbox_inches="tight", tight_layout=False)
        )
        if progress is not None:
            progress(images[-1].name)
    for speed in replay_speeds:
        path = out / f"replay_{gait_file_stem(speed)}.html"
        replays.append(write_replay(library.gait(speed), path, steps=steps))
        if progress is not None:
            progress(path.name)
    index = atomic_write_text(out / "index.html", _index_html(library, images, replays))
    return {"index": index, "figures": images, "replays": replays}


def report_file_count(replay_speeds: Sequence[float]) -> int:
    """Files :func:`write_report` writes besides the index (for a progress bar)."""
    return len(FIGURES) + len(replay_speeds)
