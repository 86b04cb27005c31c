"""Benchmark: build the gait library from scratch with 1 and/or 2 workers.

Run from the repository root::

    python -m bench.build_library [--speeds -1:1:0.1] [--step-height A:B:S] [--lateral A:B:S]
        [--workers 1,2] [--first-guess cold|warm] [--knots N]
        [--collocation hermite_simpson|lobatto] [--compiled] [--out out/bench]

Each build goes into a fresh temporary cache (the shipped ``library_cache/`` is not touched).
Prints the wall time of every build and the per-gait solve-time distribution as a Markdown
table for ``docs/benchmarks.md``, and writes ``DIR/build_library.json``.
"""

from __future__ import annotations

import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from common.cli import OneLineParser, atomic_write_text
from gaitlib.core.build_plan import (
    SpeedSpecError,
    attach_speed_values,
    parse_lateral_speeds,
    parse_speeds,
    parse_step_heights,
)
from gaitlib.core.builder import FIRST_GUESSES, build_library
from optimize.config import COLLOCATIONS, ConfigError, GaitProblem, SolverConfig
from optimize.dircon import StepTranscription
from optimize.exact_nlp import ExactProgramNlp
from optimize.symbolic import SymbolicStep


def main(argv: list[str] | None = None) -> None:
    parser = OneLineParser(prog="python -m bench.build_library",
                           description=__doc__.splitlines()[0])  # fmt: skip
    parser.add_argument("--speeds", default="-1:1:0.1", help="as for python -m gaitlib.build")
    parser.add_argument("--step-height", default="0", help="as for python -m gaitlib.build")
    parser.add_argument("--lateral", default="0", help="as for python -m gaitlib.build")
    parser.add_argument("--workers", default="1,2", help="comma list of worker counts")
    parser.add_argument("--first-guess", choices=FIRST_GUESSES, default="warm",
                        help="as for python -m gaitlib.build")  # fmt: skip
    parser.add_argument(
        "--compiled",
        action="store_true",
        help="as for python -m gaitlib.build (compiled once before the timing)",
    )
    parser.add_argument("--knots", type=int, default=GaitProblem.num_knots,
                        help=f"collocation knots (default {GaitProblem.num_knots})")
    parser.add_argument("--collocation", choices=COLLOCATIONS, default=GaitProblem.collocation,
                        help="transcription between knots (lobatto needs odd --knots)")
    parser.add_argument("--out", type=Path, default=Path("out/bench"))
    argv = sys.argv[1:] if argv is None else argv
    args = parser.parse_args(attach_speed_values(argv, ("--speeds", "--step-height", "--lateral")))
    try:
        speeds = parse_speeds(args.speeds)
        heights = parse_step_heights(args.step_height)
        laterals = parse_lateral_speeds(args.lateral)
        worker_counts = [int(w) for w in args.workers.split(",")]
    except (SpeedSpecError, ValueError) as e:
        parser.error(str(e))
    template = GaitProblem(num_knots=args.knots, collocation=args.collocation,
                           solver=SolverConfig(compiled=args.compiled))
    try:
        template.validate()
    except ConfigError as e:
        parser.error(str(e))
    if args.compiled:  # the first transcription compiles: outside the timed builds
        transcription = StepTranscription(template)
        ExactProgramNlp(transcription.prog, SymbolicStep(transcription), compiled=True)
    rows = []
    for workers in worker_counts:
        with tempfile.TemporaryDirectory() as cache:
            start = time.perf_counter()
            results = build_library(speeds, cache_dir=Path(cache), problem_template=template,
                                    workers=workers, first_guess=args.first_guess,
                                    step_heights=heights, lateral_speeds=laterals)  # fmt: skip
            wall = time.perf_counter() - start
        times = np.array([r.solve_time_s for r in results])
        rows.append({
            "workers": workers, "wall_time_s": wall, "gaits": len(results),
            "failed": [list(r.point) for r in results if r.status != "solved"],
            "solve_time_s": {"min": float(times.min()), "median": float(np.median(times)),
                             "max": float(times.max()), "sum": float(times.sum())},
            "per_gait": [r.as_dict() for r in results],
        })  # fmt: skip
        print(f"{workers} worker(s): {wall:.0f} s for {len(results)} gaits", flush=True)
    report = {"machine": {"cpu": platform.processor() or platform.machine(),
                          "cores": os.cpu_count(), "python": platform.python_version()},
              "speeds": speeds, "step_heights": heights, "lateral_speeds": laterals,
              "first_guess": args.first_guess,
              "knots": args.knots, "collocation": args.collocation,
              "compiled": args.compiled,
              "builds": rows}  # fmt: skip
    args.out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out / "build_library.json", json.dumps(report, indent=2))
    print("| workers | gaits | failed | wall (s) | solve time min / median / max (s) |")
    print("|---|---|---|---|---|")
    for row in rows:
        t = row["solve_time_s"]
        print(
            f"| {row['workers']} | {row['gaits']} | {len(row['failed'])} | "
            f"{row['wall_time_s']:.0f} | {t['min']:.0f} / {t['median']:.0f} / {t['max']:.0f} |"
        )


if __name__ == "__main__":
    main()
