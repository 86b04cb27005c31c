"""``python -m gaitlib.robustness``: the push envelope of the walking controller.

For every push direction (``--directions`` evenly spaced from the walking direction, world x) and
step phase (``--phases``) and each push duration (``--durations``), the largest impulse survived
while walking at ``--speed`` on the gait library (:mod:`control.robustness`: bisection on the
force, ``--iterations`` halvings of ``[0, --max-impulse / duration]``; the push comes on the first
step after 3 s of walking, and the robot must still stand 3 s after it; the push-free first 3 s are
simulated once per cell, :class:`control.robustness.PushCell`). Cells run in parallel processes
(``--workers``). Writes ``envelope.json``, ``envelope.md`` (a table, N s, direction x phase) and
``envelope.png`` (a polar plot per duration, the smallest over the phases) to ``--out``.

Exit codes: 0 done, 2 bad input.
"""

import concurrent.futures
import json
import math
import multiprocessing
import time
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from tqdm import tqdm

from common.cli import (
    OneLineParser,
    atomic_write_text,
    bounded_int,
    fail,
    prepare_outputs,
    write_figure_png,
)
from control.regulation import REGULATORS
from control.robustness import PushCell, PushTrial, largest_survived
from gaitlib.core.library import GaitLibrary, LibraryUnusableError
from gaitlib.core.manifest import add_library_argument

_LIBRARY: dict[str, GaitLibrary] = {}


def _floats(name: str, text: str, low: float, high: float) -> list[float]:
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        fail(f"{name} {text!r}: not a comma list of numbers")
    if not values or not all(math.isfinite(v) and low <= v < high for v in values):
        fail(f"{name} {text!r}: every value must lie in [{low}, {high})")
    return values


def _cell(library_dir: str, trial: PushTrial, high_N: float, iterations: int) -> dict:
    """One bisection (runs in a worker process)."""
    library = _LIBRARY.get(library_dir)
    if library is None:
        library = _LIBRARY[library_dir] = GaitLibrary.load_walkable(Path(library_dir))
    start = library.gait(trial.speed_mps)
    tic = time.perf_counter()

    cell = PushCell(library, start, trial)
    result = largest_survived(cell.survives, high_N, iterations)
    return {
        "direction_deg": trial.direction_deg,
        "step_phase": trial.step_phase,
        "duration_s": trial.duration_s,
        "survived_N": result.survived,
        "failed_N": result.failed,
        "survived_impulse_Ns": result.survived * trial.duration_s,
        "failed_impulse_Ns": None if result.failed is None else result.failed * trial.duration_s,
        "trials": [list(t) for t in result.trials],
        "wall_s": time.perf_counter() - tic,
    }


def _table(cells: list[dict], directions: list[float], phases: list[float]) -> str:
    lines = []
    for duration in sorted({c["duration_s"] for c in cells}):
        lines.append(f"\n{duration:.2f} s pushes, largest impulse survived (N s):\n")
        lines.append("| direction (deg) | " + " | ".join(f"phase {p:.2f}" for p in phases) + " |")
        lines.append("|---|" + "---|" * len(phases))
        for direction in directions:
            row = [next(c for c in cells if c["duration_s"] == duration and
                        c["direction_deg"] == direction and c["step_phase"] == phase)
                   for phase in phases]  # fmt: skip
            cells_text = [f"{c['survived_impulse_Ns']:.1f}" for c in row]
            lines.append(f"| {direction:.0f} | " + " | ".join(cells_text) + " |")
    return "\n".join(lines) + "\n"


def _polar(cells: list[dict], directions: list[float], path: Path) -> Path:
    fig = Figure(figsize=(5, 5))
    ax = fig.add_subplot(projection="polar")
    for duration in sorted({c["duration_s"] for c in cells}):
        worst = [min(c["survived_impulse_Ns"] for c in cells
                     if c["duration_s"] == duration and c["direction_deg"] == d)
                 for d in directions]  # fmt: skip
        angles = np.radians([*directions, directions[0]])
        ax.plot(angles, [*worst, worst[0]], marker="o", label=f"{duration:.2f} s")
    ax.set_title("largest impulse survived (N s), worst phase")
    ax.legend(loc="lower right", fontsize=8)
    return write_figure_png(fig, path)


def main(argv: list[str] | None = None) -> int:
    parser = OneLineParser(prog="python -m gaitlib.robustness",
                           description=__doc__.splitlines()[0])  # fmt: skip
    parser.add_argument("--speed", type=float, default=0.5, help="walking speed (m/s)")
    parser.add_argument("--controller", choices=REGULATORS, default="library")
    add_library_argument(parser)
    parser.add_argument("--directions", type=bounded_int(1, 72), default=8,
                        help="evenly spaced push directions (default 8)")  # fmt: skip
    parser.add_argument("--phases", default="0,0.25,0.5,0.75", help="step phases, in [0, 1)")
    parser.add_argument("--durations", default="0.1,0.3", help="push durations (s)")
    parser.add_argument("--max-impulse", type=float, default=60.0,
                        help="upper end of the bisection (N s, default 60)")  # fmt: skip
    parser.add_argument("--iterations", type=bounded_int(0, 20), default=5,
                        help="bisection halvings (default 5)")  # fmt: skip
    parser.add_argument("--workers", type=bounded_int(1, 64), default=2)
    parser.add_argument("--out", type=Path, default=Path("out/robustness"))
    parser.add_argument("--json", action="store_true", help="print the cells as JSON")
    args = parser.parse_args(argv)
    if not math.isfinite(args.speed):
        fail(f"--speed {args.speed}: not a number")
    if not (math.isfinite(args.max_impulse) and args.max_impulse > 0):
        fail(f"--max-impulse {args.max_impulse}: must be a positive number of N s")
    phases = _floats("--phases", args.phases, 0.0, 1.0)
    durations = _floats("--durations", args.durations, 0.01, 2.0)
    try:
        library = GaitLibrary.load_walkable(args.library)
    except LibraryUnusableError as e:
        fail(str(e))
    lo, hi = float(library.speeds.min()), float(library.speeds.max())
    if not lo - 1e-9 <= args.speed <= hi + 1e-9:
        fail(f"--speed {args.speed:+.2f} m/s is outside the library's range [{lo:+.2f}, {hi:+.2f}]")
    prepare_outputs(folders=[args.out])
    directions = [360.0 * k / args.directions for k in range(args.directions)]
    jobs = [(PushTrial(args.speed, args.controller, d, p, t), args.max_impulse / t)
            for t in durations for d in directions for p in phases]  # fmt: skip
    context = multiprocessing.get_context("spawn")
    tic = time.perf_counter()
    with concurrent.futures.ProcessPoolExecutor(args.workers, mp_context=context) as pool:
        futures = [pool.submit(_cell, str(args.library), trial, high, args.iterations)
                   for trial, high in jobs]  # fmt: skip
        cells = [f.result() for f in tqdm(futures, desc="push cells", disable=None)]
    report = {
        "speed_mps": args.speed, "controller": args.controller, "directions_deg": directions,
        "phases": phases, "durations_s": durations, "max_impulse_Ns": args.max_impulse,
        "iterations": args.iterations, "wall_s": time.perf_counter() - tic, "cells": cells,
    }  # fmt: skip
    atomic_write_text(args.out / "envelope.json", json.dumps(report, indent=2))
    table = _table(cells, directions, phases)
    atomic_write_text(args.out / "envelope.md", table)
    _polar(cells, directions, args.out / "envelope.png")
    print(json.dumps(report, indent=2) if args.json else table)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
