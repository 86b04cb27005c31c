"""``python -m gaitlib.build``: build or resume the gait library over speeds (and step heights).

Every gait is written to the cache (with its fit and a checksummed manifest entry) as soon as
it is solved, so an interrupted build resumes where it stopped; cached gaits of the same
problem that pass their checksums are reused unless ``--force``.

Exit codes: 0 every gait solved, 1 some gait failed (recorded as failed, with the solver's
reason) or a lateral pair's two steps do not join (each such pair named on stderr; a rerun
tries its re-solve again), 2 bad input.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

from tqdm import tqdm

from common.cli import OneLineParser, fail, print_json
from gaitlib.core.build_plan import (
    GridPoint,
    SpeedSpecError,
    attach_speed_values,
    grid_plan,
    parse_lateral_speeds,
    parse_speeds,
    parse_step_heights,
)
from gaitlib.core.builder import (
    EXECUTORS,
    FIRST_GUESSES,
    SCHEDULER_TIMEOUT_S,
    BuildError,
    GaitResult,
    build_library,
    problem_at,
)
from gaitlib.core.manifest import DEFAULT_CACHE_DIR, ManifestError
from gaitlib.core.virtual_constraints import FitConfig
from optimize.config import ConfigError, GaitProblem
from optimize.options import add_problem_options, problem_from_options

EXIT_GAIT_FAILED = 1


def _parser() -> OneLineParser:
    parser = OneLineParser(prog="gaitlib.build", description=__doc__.splitlines()[0])
    parser.add_argument(
        "--speeds",
        required=True,
        help="start:stop:step (inclusive) or a comma list, m/s, within -2..2",
    )
    parser.add_argument(
        "--step-height",
        default=None,
        help="step heights of a staircase grid, every speed at each: start:stop:step or a "
        "comma list, m, within -0.2..0.2 (default: the config's, 0 = flat ground)",
    )
    parser.add_argument(
        "--lateral",
        default=None,
        help="lateral speeds of the grid, at every speed and step height: start:stop:step or "
        "a comma list, m/s, within -0.5..0.5 (default: the config's, 0); a gait at a lateral "
        "speed is the right step of a two-step gait",
    )
    parser.add_argument(
        "--cache",
        type=Path,
        default=DEFAULT_CACHE_DIR,
        help=f"cache folder (default {DEFAULT_CACHE_DIR})",
    )
    parser.add_argument("--force", action="store_true", help="solve every speed again")
    parser.add_argument(
        "--workers",
        type=int,
        default=os.cpu_count() or 1,
        help="parallel solves (default: the number of cores)",
    )
    parser.add_argument(
        "--executor",
        choices=EXECUTORS,
        default="process",
        help="spawned processes, a dask.distributed cluster, or this process",
    )
    parser.add_argument(
        "--scheduler",
        default=None,
        help="dask scheduler address (with --executor dask; default: local)",
    )
    parser.add_argument(
        "--scheduler-timeout",
        type=float,
        default=SCHEDULER_TIMEOUT_S,
        help=f"seconds to wait to connect to --scheduler (default {SCHEDULER_TIMEOUT_S:g})",
    )
    parser.add_argument(
        "--first-guess",
        choices=FIRST_GUESSES,
        default="warm",
        help="initial guess tried first at each speed: the standing pose (cold) or the chain's "
        "previous gait (warm); the other is the retry",
    )
    add_problem_options(parser)
    parser.add_argument(
        "--degree", type=int, default=FitConfig.degree, help="Bezier degree of the outputs"
    )
    parser.add_argument("--json", action="store_true", help="print JSON")
    return parser


def _template(args) -> GaitProblem:
    try:
        return problem_from_options(args)
    except ConfigError as e:
        fail(str(e))


def _check_cache(folder: Path) -> None:
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as e:
        fail(f"cannot write to cache {folder}: {e.strerror or e}")


def _note(result: GaitResult) -> str:
    if result.reused:
        return "verified, reused" + (", refitted" if result.refitted else "")
    note = result.initial_guess
    if result.status != "solved":
        note = f"{note}: {result.solver_status}"
    if result.cache_issues:
        note = f"rebuilt ({'; '.join(result.cache_issues)}), {note}"
    if result.pair_issue:
        note = f"{note}; pair: {result.pair_issue}"
    return note


def _print_table(results: list[GaitResult], folder: Path) -> None:
    print(f"{'speed m/s':>9}  {'vy m/s':>6}  {'step m':>6}  {'status':<6}  {'iter':>5}  "
          f"{'time s':>7}  {'cost':>9}  note")  # fmt: skip
    for r in results:
        cost = f"{r.cost['total']:9.1f}" if r.cost else f"{'-':>9}"
        print(
            f"{r.speed_mps:+9.2f}  {r.lateral_speed_mps:+6.2f}  {r.step_height_m:+6.2f}  "
            f"{r.status:<6}  {r.iterations:5d}  {r.solve_time_s:7.1f}  {cost}  {_note(r)}"
        )
    reused = sum(r.reused for r in results)
    failed = sum(r.status != "solved" for r in results)
    unjoined = sum(bool(r.pair_issue) for r in results)
    print(
        f"{len(results)} gaits in {folder}: {reused} verified and reused, "
        f"{len(results) - reused - failed} solved, {failed} failed"
        + (f", {unjoined} lateral gaits whose pair does not join" if unjoined else "")
    )


def main(argv: list[str] | None = None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    args = _parser().parse_args(
        attach_speed_values(argv, ["--speeds", "--step-height", "--lateral"])
    )
    template = _template(args)
    try:
        speeds = parse_speeds(args.speeds)
        heights = (None if args.step_height is None
                   else parse_step_heights(args.step_height))  # fmt: skip
        laterals = None if args.lateral is None else parse_lateral_speeds(args.lateral)
    except SpeedSpecError as e:
        fail(str(e))
    points = grid_plan(speeds, heights or [template.step_height_m],
                       laterals or [template.lateral_speed_mps]).points  # fmt: skip
    try:
        for point in points:
            problem_at(template, GridPoint(*point))
    except ConfigError as e:
        fail(str(e))
    if args.workers < 1:
        fail(f"--workers {args.workers}: at least 1 is needed")
    if args.scheduler is not None and args.executor != "dask":
        fail("--scheduler needs --executor dask")
    if not args.scheduler_timeout > 0:
        fail(f"--scheduler-timeout {args.scheduler_timeout:g}: it must be positive")
    try:
        fit_config = FitConfig(degree=args.degree).validate()
    except ValueError as e:
        fail(str(e))
    _check_cache(args.cache)
    with tqdm(total=len(points), desc="gait library", unit="gait", disable=None) as bar:

        def progress(result: GaitResult) -> None:
            bar.update(1)
            bar.set_postfix(
                gait=result.point.label,
                status="reused" if result.reused else result.status,
                it=result.iterations,
                time=f"{result.solve_time_s:.0f}s",
                cost=f"{result.cost.get('total', float('nan')):.0f}",
            )
            for issue in result.cache_issues:
                bar.write(f"cache: {issue}; rebuilding it", file=sys.stderr)

        try:
            results = build_library(
                speeds,
                cache_dir=args.cache,
                problem_template=template,
                force=args.force,
                workers=args.workers,
                executor=args.executor,
                scheduler=args.scheduler,
                scheduler_timeout_s=args.scheduler_timeout,
                fit_config=fit_config,
                first_guess=args.first_guess,
                progress=progress,
                step_heights=heights,
                lateral_speeds=laterals,
            )
        except (BuildError, ManifestError) as e:
            fail(str(e))
    if args.json:
        print_json({"cache": str(args.cache), "gaits": [r.as_dict() for r in results]})
    else:
        _print_table(results, args.cache)
    for r in results:
        if r.pair_issue and r.lateral_speed_mps > 0.0:
            print(f"pair {r.point.label} and vy {-r.lateral_speed_mps:+.2f} m/s: {r.pair_issue}",
                  file=sys.stderr)  # fmt: skip
    if any(r.status != "solved" or r.pair_issue for r in results):
        raise SystemExit(EXIT_GAIT_FAILED)


if __name__ == "__main__":
    main()
