"""Command line: ``python -m planning.lip --scenario straight|turn|stairs|FILE.yaml --out DIR``.

Progress over the stages is shown on stderr when it is a terminal. Exit codes: 0 success, 2 bad
or physically impossible input (one line on stderr), 1 when an output cannot be written, 3 when
the full-model inverse kinematics finds no pose (one line on stderr; the other outputs and the
JSON, with ``"status": "ik_failed"``, are still written).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from tqdm import tqdm

from planning.errors import PlanningInputError
from planning.lip.pipeline import LipRun, lip_stages
from planning.lip.report import dynamics_summary
from planning.lip.scenario import SHIPPED_SCENARIOS, load_scenario, resolve_scenario_path


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m planning.lip",
        description="3D-LIP walking pattern: footsteps, CoM and swing trajectories, "
        "an xy plot (PNG), a 3D animation (GIF) and, on the full Cassie model, a kinematic "
        "playback with its inverse dynamics and a meshcat replay (HTML).",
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
    parser.add_argument(
        "--no-full-model",
        dest="full_model",
        action="store_false",
        help="skip the full-model stages (kinematic playback, inverse dynamics, HTML replay)",
    )
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the CLI and return its exit code."""
    args = _parser().parse_args(argv)
    try:
        scenario = load_scenario(path=resolve_scenario_path(spec=args.scenario))
        run = LipRun(scenario=scenario, out_dir=args.out)
        stages = lip_stages(write_json=args.json, full_model=args.full_model)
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
        "status": run.status,
        "steps": len(scenario.steps),
        "final_com_position_m": [round(float(v), 6) for v in final],
        "max_adjustment_m": round(max(f.adjustment_m for f in plan.footsteps), 6),
        "outputs": {kind: str(path) for kind, path in run.outputs.items()},
    }
    if run.dynamics is not None:
        summary["full_model"] = dynamics_summary(run.dynamics)
    if args.json:
        print(json.dumps(summary))
    else:
        for kind, path in run.outputs.items():
            print(f"{kind}: {path}")
    if run.full_model_error is not None:
        print(f"error: {run.full_model_error}", file=sys.stderr)
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main())
