"""CLI: compare the APF, A* and Theta* planners on seeded random scenes, against the exact
shortest path.

Usage::

    python -m planning.compare --scenes 200 --seed 0 --json [--out DIR]

Writes ``compare.json``, ``compare_paths.png`` (example random scenes) and ``trap_scenes.png``
(the two APF trap scenes) into DIR and prints the summary (JSON with ``--json``, else a table;
the metrics are those of :mod:`planning.paths.comparison`). Exit code 2 with one line on stderr on
bad arguments (a scene count outside [1, MAX_SCENES], a negative seed) or an output folder
that cannot be written, checked before the scenes are run.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from tqdm import tqdm

from common.cli import OneLineParser, atomic_write_text, bounded_int, prepare_outputs
from planning.errors import PlanningInputError
from planning.paths.comparison import (
    PLANNERS,
    example_indices,
    iter_scene_runs,
    run_planners,
    summarize,
)
from planning.paths.plotting import save_scene_grid
from planning.paths.scene_generation import blocked_line_scene, u_pocket_scene

MAX_SCENES = 100_000
"""Largest accepted ``--scenes`` (about an hour of planning)."""


def main(argv: list[str] | None = None) -> int:
    parser = OneLineParser(prog="python -m planning.compare", description=__doc__.splitlines()[0])
    parser.add_argument(
        "--scenes",
        type=bounded_int(1, MAX_SCENES),
        default=200,
        help=f"number of scenes, 1 to {MAX_SCENES} (default 200)",
    )
    parser.add_argument(
        "--seed", type=bounded_int(0), default=0, help="scene generator seed, >= 0 (default 0)"
    )
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.add_argument(
        "--out", type=Path, default=Path("out/compare"), help="output directory (out/compare)"
    )
    args = parser.parse_args(argv)
    prepare_outputs(folders=[args.out])
    try:
        runs = list(
            tqdm(
                iter_scene_runs(args.scenes, seed=args.seed),
                total=args.scenes,
                desc="scenes",
                unit="scene",
                file=sys.stderr,
            )
        )
        summary = summarize(runs) | {"seed": args.seed}
        shown = example_indices(runs)
        figure = save_scene_grid(
            args.out / "compare_paths.png",
            [runs[i].scene for i in shown],
            [_paths(runs[i]) for i in shown],
            [f"scene {i}: apf {runs[i].runs['apf'].status}" for i in shown],
        )
        traps = {"blocked_line": blocked_line_scene(), "u_pocket": u_pocket_scene()}
        trap_runs = {name: run_planners(scene) for name, scene in traps.items()}
        trap_figure = save_scene_grid(
            args.out / "trap_scenes.png",
            [item.scene for item in trap_runs.values()],
            [_paths(item) for item in trap_runs.values()],
            [
                f"{trap}: apf {item.runs['apf'].status}, escape {item.runs['apf_escape'].status}"
                for trap, item in trap_runs.items()
            ],
        )
        summary["trap_scenes"] = {
            trap: {name: run.status for name, run in item.runs.items()}
            for trap, item in trap_runs.items()
        }
        summary["figures"] = [str(figure), str(trap_figure)]
        atomic_write_text(args.out / "compare.json", json.dumps(summary, indent=2) + "\n")
    except (PlanningInputError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(_table(summary))
    return 0


def _paths(item) -> dict:
    """Planner name -> path of one scene, with the exact shortest path."""
    return {"exact": item.exact.path_m} | {name: run.path_m for name, run in item.runs.items()}


def _table(summary: dict) -> str:
    header = (
        f"{'planner':<20} {'success':>8} {'mean':>7} {'common':>7} {'own':>7} {'max own':>8} "
        f"{'time ms':>8} {'min clr m':>9}"
    )
    lines = [
        f"{summary['scenes']} scenes, seed {summary['seed']}; length / exact shortest path: "
        "mean over all scenes (failures infinite), over the "
        f"{summary['common_scenes']} scenes every planner solved, over the planner's own "
        f"successes; {summary['unsolvable_draws_replaced']} provably unsolvable draws replaced",
        header,
    ]
    for name in PLANNERS:
        row = summary["planners"][name]
        mean = "inf" if row["mean_length_ratio"] is None else f"{row['mean_length_ratio']:.3f}"
        lines.append(
            f"{name:<20} {row['success_rate']:>8.1%} {mean:>7} "
            f"{_fmt(row['mean_length_ratio_common'], 3):>7} "
            f"{_fmt(row['mean_length_ratio_successes'], 3):>7} "
            f"{_fmt(row['max_length_ratio_successes'], 3):>8} "
            f"{1000 * row['mean_time_s']:>8.1f} {_fmt(row['min_clearance_m'], 3):>9}"
        )
    exact = summary["exact"]
    lines.append(
        f"{'exact':<20} {'100.0%':>8} {1.0:>7.3f} {1.0:>7.3f} {1.0:>7.3f} {1.0:>8.3f} "
        f"{1000 * exact['mean_time_s']:>8.1f} {0.0:>9.3f}"
    )
    for trap, statuses in summary["trap_scenes"].items():
        lines.append(f"trap {trap}: " + ", ".join(f"{k} {v}" for k, v in statuses.items()))
    lines.append("figures: " + ", ".join(summary["figures"]))
    return "\n".join(lines)


def _fmt(value: float | None, digits: int) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


if __name__ == "__main__":
    sys.exit(main())
