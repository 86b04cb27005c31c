"""Benchmark: cold solves of stair patterns (two footsteps per tread) over rises.

Run from the repository root::

    python -m bench.stair_patterns [--rises=-0.1,0.1] [--run 0.3] [--split 0.03]
        [--step-time 0.4] [--compiled] [--out out/bench] [--json]

Each rise is solved cold, as ``python -m optimize.solve --stair-pattern RUN:RISE:SPLIT`` does
(:func:`optimize.solver.solve_stair_pattern`: the straight gait at the pattern's mean speed,
then the pattern by continuation in the rise). Prints, per rise, the status, IPOPT's
iterations and time over all stages, the end-to-end wall time, the cost per step (the pair's,
and A's and B's own), how deep the sole reaches into a tread's block on the dense grid
(A / B), the dynamics residual between the knots and the worst other dense-grid row, as a
Markdown table for ``docs/benchmarks.md``, and writes ``OUT/stair_patterns.json``.
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

from tqdm import tqdm

from common.cli import OneLineParser, atomic_write_text, fail, print_json
from optimize.config import ConfigError, GaitProblem, SolverConfig
from optimize.pair import stair_pattern_steps
from optimize.solver import solve_stair_pattern


def _rises(text: str) -> list[float]:
    try:
        rises = [float(part) for part in text.split(",")]
    except ValueError:
        fail(f"--rises {text!r}: expected a comma list of rises in m")
    if not rises:
        fail(f"--rises {text!r}: no rise")
    return rises


def solve(problem: GaitProblem, run_m: float, rise_m: float, split_m: float) -> dict:
    """One cold pattern solve and its figures."""
    tic = time.perf_counter()
    a, b = solve_stair_pattern(problem, run_m=run_m, rise_m=rise_m, split_m=split_m)
    wall = time.perf_counter() - tic
    worst_other = max(value for gait in (a, b)
                      for name, value in gait.validation["max_violation"].items()
                      if name != "stair_edge_m")  # fmt: skip
    return {
        "rise_m": rise_m, "status": a.status if a.status == b.status else "failed",
        "iterations": a.iterations, "solve_time_s": a.solve_time_s, "wall_s": wall,
        "cost": a.cost["total"], "cost_a": a.step_cost["total"], "cost_b": b.step_cost["total"],
        "penetration_m": [g.validation["max_violation"].get("stair_edge_m", 0.0) for g in (a, b)],
        "dynamics_residual_N": [g.validation["dynamics_residual_N"] for g in (a, b)],
        "worst_other_violation": worst_other,
        "periodicity_residual": a.validation["periodicity_residual"],
    }  # fmt: skip


def main(argv: list[str] | None = None) -> None:
    parser = OneLineParser(prog="python -m bench.stair_patterns",
                           description=__doc__.splitlines()[0])  # fmt: skip
    parser.add_argument("--rises", default="-0.1,0.1",
                        help="comma list of rises (m); --rises=-0.1,0.1 when it starts with -")
    parser.add_argument("--run", type=float, default=0.3, help="tread depth (m)")
    parser.add_argument("--split", type=float, default=0.03,
                        help="distance between the two feet on a tread (m)")  # fmt: skip
    parser.add_argument("--step-time", type=float, default=GaitProblem.step_time_s,
                        help="step time (s)")  # fmt: skip
    parser.add_argument("--compiled", action="store_true",
                        help="CasADi functions compiled to C (cached; the first solve compiles)")
    parser.add_argument("--out", type=Path, default=Path("out/bench"))
    parser.add_argument("--json", action="store_true", help="print JSON")
    args = parser.parse_args(argv)
    rises = _rises(args.rises)
    problem = GaitProblem(step_time_s=args.step_time,
                          solver=SolverConfig(compiled=args.compiled))  # fmt: skip
    try:
        problem.validate()
    except ConfigError as e:
        fail(str(e))
    for rise in rises:  # refused before any solve
        try:
            stair_pattern_steps(problem, run_m=args.run, rise_m=rise, split_m=args.split)
        except ConfigError as e:
            fail(f"pattern {args.run}:{rise}:{args.split}: {e}")
    try:
        args.out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        fail(f"cannot write to {args.out}: {e.strerror}")
    rows = []
    for rise in tqdm(rises, desc="stair patterns", disable=None):
        rows.append(solve(problem, args.run, rise, args.split))
    result = {"machine": platform.processor() or platform.machine(), "run_m": args.run,
              "split_m": args.split, "step_time_s": args.step_time, "rows": rows}  # fmt: skip
    atomic_write_text(args.out / "stair_patterns.json", json.dumps(result, indent=1))
    if args.json:
        print_json(result)
        return
    print(f"{args.run} m treads, {args.split} m split, {args.step_time} s steps\n")
    print("| rise (m) | status | iterations | solve time (s) | wall (s) | cost (A / B) | "
          "sole in a block, A / B (mm) | dynamics residual, A / B (N) | worst other row |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        pa, pb = (1000 * p for p in r["penetration_m"])
        da, db = r["dynamics_residual_N"]
        print(f"| {r['rise_m']:+.3f} | {r['status']} | {r['iterations']} | "
              f"{r['solve_time_s']:.1f} | {r['wall_s']:.0f} | {r['cost']:.1f} "
              f"({r['cost_a']:.1f} / {r['cost_b']:.1f}) | {pa:.2f} / {pb:.2f} | "
              f"{da:.2f} / {db:.2f} | {r['worst_other_violation']:.1e} |")


if __name__ == "__main__":
    main()
