"""``python -m optimize.solve``: optimize one Cassie walking step and write it with a replay.

With ``--lateral-speed`` other than 0 the gait's periodic unit is two steps
(:mod:`optimize.pair`): both are written, the gait's right step (``..._vy_p0_20``) and the
right step of the mirrored gait (``..._vy_m0_20``), each naming the other as its partner;
the JSON is the first's summary with the second's under ``partner_step``. With
``--stair-pattern RUN:RISE:SPLIT`` the pair is the walk with two footsteps on every tread
(:func:`optimize.solver.solve_stair_pattern`; its speed is the tread over two step times), written
as ``stairs_run_..._a`` and ``..._b``.

Exit codes: 0 solved, 2 bad input, 3 the solver failed (the gait is still written, with
status ``failed`` and the solver's reason).
"""

from __future__ import annotations

import sys
from pathlib import Path

from tqdm import tqdm

from common.cli import OneLineParser, fail, print_json
from optimize.config import SOLVERS, ConfigError, GaitProblem
from optimize.gait import Gait, gait_file_stem, stair_pattern_stem
from optimize.options import add_problem_options, problem_from_options
from optimize.pair import stair_pattern_steps
from optimize.replay import write_replay
from optimize.solver import solve_gait, solve_gait_pair, solve_stair_pattern

EXIT_SOLVER_FAILED = 3


def _parser() -> OneLineParser:
    parser = OneLineParser(prog="optimize.solve", description=__doc__.splitlines()[0])
    parser.add_argument("--speed", type=float, default=None,
                        help="target speed (m/s), -2..2; required but with --stair-pattern")
    parser.add_argument("--stair-pattern", default=None, metavar="RUN:RISE:SPLIT",
                        help="two footsteps per tread of stairs RUN deep and RISE high (m; "
                        "negative: down), the feet SPLIT apart on a tread (m)")  # fmt: skip
    parser.add_argument("--step-height", type=float, default=None,
                        help="height each step lands above the last (m), -0.2..0.2; a periodic "
                        "staircase (default: the config's, 0 = flat ground)")  # fmt: skip
    parser.add_argument("--lateral-speed", type=float, default=None,
                        help="average lateral speed (m/s, +y left), -0.5..0.5; other than 0 a "
                        "two-step gait, both steps written (default: the config's, 0)")  # fmt: skip
    parser.add_argument("--solver", default=None, help=f"one of {', '.join(SOLVERS)}")
    add_problem_options(parser)
    parser.add_argument("--warm-start", type=Path, default=None, help="gait file to start from")
    parser.add_argument("--out", type=Path, required=True, help="output folder")
    parser.add_argument("--steps", type=int, default=4, help="mirrored steps in the replay")
    parser.add_argument("--no-replay", action="store_true", help="skip the HTML replay")
    parser.add_argument("--json", action="store_true", help="print JSON")
    return parser


def _problem(args) -> GaitProblem:
    try:
        problem = problem_from_options(args)
    except ConfigError as e:
        fail(str(e))
    if args.speed is None and args.stair_pattern is None:
        fail("--speed is required (or --stair-pattern)")
    if args.speed is not None:
        problem.speed_mps = args.speed
    if args.step_height is not None:
        problem.step_height_m = args.step_height
    if args.lateral_speed is not None:
        problem.lateral_speed_mps = args.lateral_speed
    if args.solver is not None:
        problem.solver.name = args.solver
    try:
        return problem.validate()
    except ConfigError as e:
        fail(str(e))


def _stair_pattern(text: str | None) -> tuple[float, float, float] | None:
    if text is None:
        return None
    try:
        run, rise, split = (float(part) for part in text.split(":"))
    except ValueError:
        fail(f"--stair-pattern {text!r}: expected RUN:RISE:SPLIT in m")
    return run, rise, split


def main(argv: list[str] | None = None) -> None:
    args = _parser().parse_args(argv)
    problem = _problem(args)
    pattern = _stair_pattern(args.stair_pattern)
    if pattern is not None:
        try:
            stair_pattern_steps(problem, run_m=pattern[0], rise_m=pattern[1],
                                split_m=pattern[2])  # fmt: skip
        except ConfigError as e:
            fail(f"--stair-pattern {args.stair_pattern}: {e}")
    warm = None
    if args.warm_start is not None:
        try:
            warm = Gait.load(args.warm_start)
        except (OSError, ValueError, KeyError) as e:
            fail(f"cannot read warm start {args.warm_start}: {e}")
    try:
        args.out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        fail(f"cannot write to {args.out}: {e.strerror}")
    stages = ["solve and validate", "write"] + ([] if args.no_replay else ["replay"])
    name = (gait_file_stem(**problem.grid_point()) if pattern is None
            else stair_pattern_stem(*pattern, "a"))  # fmt: skip
    pair = problem.lateral_speed_mps != 0.0 or pattern is not None
    with tqdm(total=len(stages), desc=name, disable=None, leave=False) as bar:
        bar.set_postfix_str(stages[0])
        try:
            if pattern is not None:
                gaits = solve_stair_pattern(problem, run_m=pattern[0], rise_m=pattern[1],
                                            split_m=pattern[2], warm_start=warm)  # fmt: skip
            elif pair:
                gaits = solve_gait_pair(problem, warm_start=warm)
            else:
                gaits = (solve_gait(problem, warm_start=warm),)
        except ConfigError as e:
            fail(str(e))
        bar.update(1)
        files = []
        for gait, step in zip(gaits, "ab", strict=False):
            stem = args.out / (gait_file_stem(**gait.problem.grid_point()) if pattern is None
                               else stair_pattern_stem(*pattern, step))  # fmt: skip
            meta, npz = gait.save(stem)
            files.append({"gait": str(meta), "arrays": str(npz)})
        bar.update(1)
        if not args.no_replay:
            stem = Path(files[0]["gait"]).with_suffix("")
            partner = gaits[1] if pair else None
            replay = write_replay(gaits[0], stem.with_suffix(".html"), steps=args.steps,
                                  partner=partner)  # fmt: skip
            files[0]["replay"] = str(replay)
            bar.update(1)
    gait = gaits[0]
    result = {**gait.summary(), "files": files[0]}
    if pair:
        result["partner_step"] = {**gaits[1].summary(), "files": files[1]}
    if args.json:
        print_json(result)
    else:
        for step in gaits:
            summary = step.summary()
            lateral = f", lateral {step.problem.lateral_speed_mps:+.2f} m/s" if pair else ""
            print(
                f"{step.status}: {step.speed_mps:+.2f} m/s{lateral}, cost "
                f"{step.cost['total']:.1f}, {step.iterations} iterations, "
                f"{step.solve_time_s:.1f} s, worst violation {summary['worst_violation']:.2e}, "
                f"forward sim {summary['forward_sim_deviation_m']:.2e} m"
            )
    if gait.status != "solved":
        print(f"error: solver failed: {gait.solver_status}", file=sys.stderr)
        raise SystemExit(EXIT_SOLVER_FAILED)


if __name__ == "__main__":
    main()
