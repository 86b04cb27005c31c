"""Command line: ``python -m planning.lip --scenario straight|turn|stairs|FILE.yaml --out DIR``.

Progress over the stages is shown on stderr when it is a terminal. Exit codes (each failure is
one line on stderr):

* 0: success;
* 2: bad or physically impossible input, or an output folder that cannot be written (checked
  once the plan is made, before any output);
* 1: an output that cannot be written later on;
* 3: the full-model inverse kinematics finds no pose (the other outputs and the JSON, with
  ``"status": "ik_failed"``, are still written);
* 4: the full-model playback breaks a physical limit: a motor torque above its effort limit, a
  pulling contact or a slipping foot (all outputs are written, the JSON with
  ``"status": "limits_exceeded"`` and the worst figure of each limit under ``violations``).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from tqdm import tqdm

from common.cli import OneLineParser, prepare_outputs
from planning.errors import PlanningInputError
from planning.lip.pipeline import PLAN_STAGE, LipRun, lip_stages
from planning.lip.report import dynamics_summary, violations_line, violations_report
from planning.lip.scenario import SHIPPED_SCENARIOS, load_scenario, resolve_scenario_path

EXIT_IK_FAILED = 3
EXIT_LIMITS_EXCEEDED = 4


def _parser() -> OneLineParser:
    parser = OneLineParser(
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
        checked = False
        for stage in tqdm(stages, desc=scenario.name, unit="stage", disable=None):
            if stage.name != PLAN_STAGE and not checked:
                prepare_outputs(folders=[args.out])  # the plan is valid; before any output
                checked = True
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
        "violations": violations_report(run.violations),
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
        return EXIT_IK_FAILED
    if run.violations:
        print(f"error: {violations_line(run.violations)}", file=sys.stderr)
        return EXIT_LIMITS_EXCEEDED
    return 0


if __name__ == "__main__":
    sys.exit(main())
