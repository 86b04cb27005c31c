"""Print where the gait space bends along speed and the build commands that refine it there.

Run from the repository root::

    python -m tools.refine_grid [--library library_cache] [--factor 1.5] [--json]

Reads the library's manifest (solved entries: grid point and total cost), applies the rule of
:mod:`gaitlib.core.refinement` (a cell is flagged where the cost's second divided difference
along speed is above ``factor`` times its median at both of the cell's ends; its midpoint is
added on its line and on the mirrored lateral line) and prints the flagged cells, the new points
and the ``python -m gaitlib.build`` commands that add them into the same folder. Builds nothing.
"""

from __future__ import annotations

import sys

import numpy as np

from common.cli import OneLineParser, fail, print_json
from gaitlib.core.manifest import Manifest, ManifestError, add_library_argument
from gaitlib.core.refinement import (
    DEFAULT_FACTOR,
    build_commands,
    cell_midpoints,
    flagged_cells,
)
from optimize.config import GRID_AXES

COMMAND = "python -m gaitlib.build {args} --cache {library} --workers 1 --compiled"
"""The printed build command (one core; the library folder the rule read)."""
RAW_STEP_MPS = 0.2
"""Second differences are also printed as raw differences at this spacing (the gait space's
speed step), the figure docs/benchmarks.md quotes."""


def main(argv: list[str] | None = None) -> int:
    parser = OneLineParser(prog="python -m tools.refine_grid",
                           description=__doc__.splitlines()[0])  # fmt: skip
    add_library_argument(parser)
    parser.add_argument("--factor", type=float, default=DEFAULT_FACTOR,
                        help="threshold in medians of the cost's |second difference| "
                             f"(default {DEFAULT_FACTOR})")  # fmt: skip
    parser.add_argument("--json", action="store_true", help="print JSON")
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    if not args.factor > 0.0:
        fail(f"--factor {args.factor}: must be a positive number of medians")
    try:
        entries = [e for e in Manifest.load(args.library).sorted_entries()
                   if e.status == "solved"]  # fmt: skip
    except (OSError, ManifestError) as e:
        fail(f"cannot read the library's manifest: {e}")
    points = np.array([[e.point[a] for a in GRID_AXES] for e in entries], dtype=float)
    costs = [e.cost["total"] for e in entries]
    cells, threshold = flagged_cells(points, costs, args.factor)
    new = cell_midpoints(cells, points)
    commands = [COMMAND.format(args=a, library=args.library) for a in build_commands(cells)]
    if args.json:
        print_json({"threshold": threshold, "factor": args.factor,
                    "cells": [{"lateral_speed_mps": c.lateral_speed_mps,
                               "step_height_m": c.step_height_m, "speeds_mps": c.speeds_mps,
                               "curvature": c.curvature} for c in cells],
                    "new_points": [dict(zip(GRID_AXES, p, strict=True)) for p in new],
                    "commands": commands})  # fmt: skip
        return 0
    raw = RAW_STEP_MPS**2
    print(
        f"threshold {threshold:.0f} N^2 m^2 s/(m/s)^2 ({threshold * raw:.1f} as a second "
        f"difference at {RAW_STEP_MPS} m/s), {len(cells)} cells flagged, {len(new)} new points"
    )
    print("| vy (m/s) | h (m) | cell (m/s) | second difference at its ends (at 0.2 m/s) |")
    print("|---|---|---|---|")
    for c in cells:
        print(f"| {c.lateral_speed_mps:+.1f} | {c.step_height_m:+.2f} | "
              f"{c.speeds_mps[0]:+.1f} to {c.speeds_mps[1]:+.1f} | "
              f"{c.curvature[0] * raw:.1f}, {c.curvature[1] * raw:.1f} |")  # fmt: skip
    for command in commands:
        print(command)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
