"""CLI: compare plain APF, APF with escape and A* on seeded random scenes.

Usage::

    python -m planning.compare --scenes 200 --seed 0 --json [--out DIR]

Writes ``compare.json``, ``compare_paths.png`` (example random scenes) and ``trap_scenes.png``
(the two APF trap scenes) into DIR and prints the summary (JSON with ``--json``, else a table).
Exit code 2 with one line on stderr on bad arguments.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from tqdm import tqdm

from cassie_model.cli import OneLineParser, atomic_write_text
from planning.comparison import (
    PLANNERS,
    example_indices,
    iter_scene_runs,
    run_planners,
    summarize,
)
from planning.errors import PlanningInputError
from planning.plotting import save_scene_grid
from planning.scene_generation import blocked_line_scene, u_pocket_scene


def main(argv: list[str] | None = None) -> int:
    parser = OneLineParser(prog="python -m planning.compare", description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=int, default=200, help="number of scenes (default 200)")
    parser.add_argument("--seed", type=int, default=0, help="scene generator seed (default 0)")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.add_argument(
        "--out", type=Path, default=Path("out/compare"), help="output directory (out/compare)"
    )
    args = parser.parse_args(argv)
    try:
        runs = list(
            tqdm(
                iter_scene_runs(args.scenes, seed=args.seed),
                total=max(args.scenes, 0),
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
            [{name: run.path_m for name, run in runs[i].runs.items()} for i in shown],
            [f"scene {i}: apf {runs[i].runs['apf'].status}" for i in shown],
        )
        traps = {"blocked_line": blocked_line_scene(), "u_pocket": u_pocket_scene()}
        trap_runs = {name: run_planners(scene) for name, scene in traps.items()}
        trap_figure = save_scene_grid(
            args.out / "trap_scenes.png",
            [item.scene for item in trap_runs.values()],
            [{name: run.path_m for name, run in item.runs.items()} for item in trap_runs.values()],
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


def _table(summary: dict) -> str:
    header = f"{'planner':<11} {'success':>8} {'len/A*':>7} {'time ms':>8} {'min clr m':>9}"
    lines = [f"{summary['scenes']} scenes, seed {summary['seed']}", header]
    for name in PLANNERS:
        row = summary["planners"][name]
        lines.append(
            f"{name:<11} {row['success_rate']:>8.1%} {_fmt(row['mean_length_ratio'], 3):>7} "
            f"{1000 * row['mean_time_s']:>8.1f} {_fmt(row['min_clearance_m'], 3):>9}"
        )
    for trap, statuses in summary["trap_scenes"].items():
        lines.append(f"trap {trap}: " + ", ".join(f"{k} {v}" for k, v in statuses.items()))
    lines.append("figures: " + ", ".join(summary["figures"]))
    return "\n".join(lines)


def _fmt(value: float | None, digits: int) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


if __name__ == "__main__":
    sys.exit(main())
