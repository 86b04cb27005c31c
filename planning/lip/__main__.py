"""Command line: ``python -m planning.lip --scenario straight|turn|stairs|FILE.yaml --out DIR``.

Progress over the stages is shown on stderr when it is a terminal. Exit codes: 0 success, 2 bad
or physically impossible input (one line on stderr), 1 when an output cannot be written.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from tqdm import tqdm

from planning.errors import PlanningInputError
from planning.lip.pipeline import LipRun, lip_stages
from planning.lip.scenario import SHIPPED_SCENARIOS, load_scenario, resolve_scenario_path


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m planning.lip",
        description="3D-LIP walking pattern: footsteps, CoM and swing trajectories, "
        "an xy plot (PNG) and a 3D animation (GIF).",
    )
    parser.add_argument(
        "--scenario",
        required=True,
        help=f"shipped scenario ({', '.join(SHIPPED_SCENARIOS)}) or a scenario YAML file",
    )
    parser.add_argument("--out", required=True, type=Path, help="output directory")
    parser.add_argument(
        "--json",
        action="store_true",
        help="also write <name>_plan.json and print a JSON summary on stdout",
    )
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the CLI and return its exit code."""
    args = _parser().parse_args(argv)
    try:
        scenario = load_scenario(path=resolve_scenario_path(spec=args.scenario))
        run = LipRun(scenario=scenario, out_dir=args.out)
        stages = lip_stages(write_json=args.json)
        for stage in tqdm(stages, desc=scenario.name, unit="stage", disable=None):
            stage.run(run)
    except PlanningInputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    except OSError as error:
        print(f"error: cannot write output: {error}", file=sys.stderr)
        return 1
    plan = run.require_plan()
    final = plan.sample(plan.duration_s).com_position_m
    summary = {
        "scenario": scenario.name,
        "steps": len(scenario.steps),
        "final_com_position_m": [round(float(v), 6) for v in final],
        "max_adjustment_m": round(max(f.adjustment_m for f in plan.footsteps), 6),
        "outputs": {kind: str(path) for kind, path in run.outputs.items()},
    }
    if args.json:
        print(json.dumps(summary))
    else:
        for kind, path in run.outputs.items():
            print(f"{kind}: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
