"""Benchmark: the library's interpolation against gaits solved off its grid.

Run from the repository root::

    python -m bench.interpolation_error [--library DIR] [--points 20] [--seed 0] [--compiled]
        [--grid-of OLD_DIR] [--out out/bench]

Draws seeded points strictly inside the library's grid of speeds, step heights and lateral
speeds (on no stored value of any axis the grid spans), solves the gait there warm from the
nearest stored one (a two-step gait where the lateral speed is not 0, its right step compared),
fits it as the library fits its gaits, and compares its virtual-constraint outputs with the
library's interpolated ones on 101 phases. Prints the largest error of each output (rad or m)
and the point where it occurs as a Markdown table for ``docs/benchmarks.md``, and writes
``OUT/interpolation_error.json``. ``--grid-of OLD_DIR`` draws the points from another library's
grid (the same seeded points as a run on that library: a before/after comparison of a refined
grid, whose added speeds would otherwise change which draws are kept).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
from tqdm import tqdm

from cassie_model.outputs import OUTPUT_NAMES
from common.cli import OneLineParser, atomic_write_text
from gaitlib.core import bezier
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import add_library_argument
from gaitlib.core.virtual_constraints import OUTPUT_UNITS, fit_gait
from optimize.config import GaitProblem, SolverConfig
from optimize.gait import Gait
from optimize.solver import solve_gait, solve_gait_pair

PHASES = np.linspace(0.0, 1.0, 101)


def off_grid_points(library: GaitLibrary, count: int,
                    seed: int) -> list[tuple[float, float, float]]:  # fmt: skip
    """Seeded (speed m/s, step height m, lateral speed m/s) points inside the library's grid,
    none on a stored value of an axis that has more than one (the speeds drawn from those of
    the gaits off the flat line, where the grid has them)."""
    rng = np.random.default_rng(seed)
    heights, laterals = library.step_heights, library.lateral_speeds
    off_flat = library.points[(library.points[:, 1] != 0.0) | (library.points[:, 2] != 0.0)]
    speeds = np.unique(off_flat[:, 0]) if len(off_flat) else library.speeds
    points = []

    def draw(values: np.ndarray, gap: float) -> float | None:
        if len(values) < 2:
            return float(values[0]) if len(values) else 0.0
        value = rng.uniform(values.min(), values.max())
        return None if np.min(np.abs(values - value)) < gap else round(float(value), 4)

    while len(points) < count:
        v, h, vy = draw(speeds, 0.01), draw(heights, 0.005), draw(laterals, 0.005)
        if None not in (v, h, vy):
            points.append((v, h, vy))
    return points


def _solve(library: GaitLibrary, v: float, h: float, vy: float, compiled: bool) -> Gait:
    """The gait at the point warm from the nearest stored one: a two-step gait's right step
    where the lateral speed is not 0."""
    start = library.gait(v, h, vy)
    problem = GaitProblem(**{**vars(start.problem), "speed_mps": v, "step_height_m": h,
                             "lateral_speed_mps": vy,
                             "solver": SolverConfig(compiled=compiled)})  # fmt: skip
    if vy == 0.0:
        return solve_gait(problem, warm_start=start)
    return solve_gait_pair(problem, warm_start=start)[0]


def main(argv: list[str] | None = None) -> None:
    parser = OneLineParser(prog="python -m bench.interpolation_error",
                           description=__doc__.splitlines()[0])  # fmt: skip
    add_library_argument(parser)
    parser.add_argument("--points", type=int, default=20, help="off-grid points")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--compiled", action="store_true", help="as for python -m gaitlib.build")
    parser.add_argument(
        "--grid-of",
        type=Path,
        default=None,
        metavar="OLD_DIR",
        help="draw the points from this library's grid (default: --library)",
    )
    parser.add_argument("--out", type=Path, default=Path("out/bench"))
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    library = GaitLibrary.load_walkable(args.library)
    grid = library if args.grid_of is None else GaitLibrary.load_walkable(args.grid_of)
    rows = []
    for v, h, vy in tqdm(off_grid_points(grid, args.points, args.seed),
                         desc="off-grid gaits", disable=None):  # fmt: skip
        gait = _solve(library, v, h, vy, args.compiled)
        point = {"speed_mps": v, "step_height_m": h, "lateral_speed_mps": vy}
        if gait.status != "solved":
            rows.append({**point, "status": gait.status})
            continue
        solved = fit_gait(gait).coefficients
        interpolated = library.at(v, h, vy).coefficients
        error = np.abs(
            bezier.evaluate(solved, PHASES)[0] - bezier.evaluate(interpolated, PHASES)[0]
        )
        rows.append({**point, "status": "solved", "max_error": error.max(axis=0).tolist()})
    solved = [r for r in rows if r["status"] == "solved"]
    worst = np.array([r["max_error"] for r in solved]) if solved else np.zeros((0, 9))
    report = {"library": str(args.library), "seed": args.seed, "points": rows,
              "grid_of": str(args.grid_of or args.library),
              "max_error_by_output": worst.max(axis=0).tolist() if solved else [],
              "max_error": float(worst.max()) if solved else None}  # fmt: skip
    args.out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out / "interpolation_error.json", json.dumps(report, indent=2))
    print(f"{len(solved)} of {len(rows)} off-grid gaits solved")
    print("| output | max error | unit | at (m/s, m, m/s) |")
    print("|---|---|---|---|")
    for i, (name, unit) in enumerate(zip(OUTPUT_NAMES, OUTPUT_UNITS, strict=True)):
        if not solved:
            break
        k = int(np.argmax(worst[:, i]))
        print(f"| {name} | {worst[k, i]:.4f} | {unit} | "
              f"({solved[k]['speed_mps']:+.3f}, {solved[k]['step_height_m']:+.3f}, "
              f"{solved[k]['lateral_speed_mps']:+.3f}) |")  # fmt: skip


if __name__ == "__main__":
    main()
