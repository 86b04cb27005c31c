"""Benchmark: cold and warm gait solves over speeds.

Run from the repository root::

    python -m bench.solve_gait [--speeds -1,-0.5,0,0.5,1] [--solver ipopt] [--knots 16]
                               [--out out/bench]

For every speed v: a cold solve (standing-pose guess), then a warm solve started from the cold
solution of the neighbouring library speed one 0.1 m/s step nearer zero, v - 0.1 sign(v) (0.1
for v = 0), as the library build warm-starts each speed from that neighbour (a neighbour not
in the list gets a cold solve of its own, a row of kind ``cold``). An IPOPT warm solve is
primal-dual (the neighbour's decision vector and multipliers, optimize.solver). Prints wall
time, iterations, time in the Python evaluators (dynamics and kinematics), worst dense-grid
violation and forward-simulation deviation, as a Markdown table for
``docs/benchmarks.md``, and writes ``DIR/solve_gait.json``.
"""

from __future__ import annotations

import json
import platform
from pathlib import Path

from tqdm import tqdm

from cassie_model.cli import OneLineParser, atomic_write_text
from gaitlib.build_plan import SPEED_DECIMALS, SpeedSpecError, parse_speeds
from optimize.config import GaitProblem, SolverConfig
from optimize.solver import solve_gait

LIBRARY_STEP_MPS = 0.1


def _row(kind: str, gait) -> dict:
    return {"kind": kind, **gait.summary()}


def warm_neighbour(speed: float) -> float:
    """The library speed a warm solve at ``speed`` starts from: one step nearer zero.

    >>> warm_neighbour(0.5), warm_neighbour(-1.0), warm_neighbour(0.0)
    (0.4, -0.9, 0.1)
    """
    if speed == 0:
        return LIBRARY_STEP_MPS
    return round(speed - LIBRARY_STEP_MPS * (1 if speed > 0 else -1), SPEED_DECIMALS) + 0.0


def main(argv: list[str] | None = None) -> None:
    parser = OneLineParser(prog="python -m bench.solve_gait", description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", default="-1,-0.5,0,0.5,1", help="comma list (m/s)")
    parser.add_argument("--solver", default="ipopt", help="ipopt or snopt")
    parser.add_argument("--knots", type=int, default=16)
    parser.add_argument("--out", type=Path, default=Path("out/bench"))
    args = parser.parse_args(argv)
    try:
        speeds = parse_speeds(args.speeds)
    except SpeedSpecError as e:
        parser.error(str(e))

    def problem(speed: float) -> GaitProblem:
        return GaitProblem(speed_mps=speed, num_knots=args.knots,
                           solver=SolverConfig(name=args.solver)).validate()  # fmt: skip

    rows, cold = [], {}
    cold_speeds = sorted({*speeds, *(warm_neighbour(v) for v in speeds)})
    for speed in tqdm(cold_speeds, desc="cold solves", disable=None):
        cold[speed] = solve_gait(problem(speed))
        rows.append(_row("cold", cold[speed]))
    for speed in tqdm(speeds, desc="warm solves", disable=None):
        neighbour = cold[warm_neighbour(speed)]
        rows.append(_row("warm", solve_gait(problem(speed), warm_start=neighbour)))
    report = {"machine": {"cpu": platform.processor() or platform.machine(),
                          "python": platform.python_version()},
              "solver": args.solver, "knots": args.knots, "rows": rows}  # fmt: skip
    args.out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out / "solve_gait.json", json.dumps(report, indent=2))
    print("| kind | speed (m/s) | status | wall (s) | iterations | evaluators (s) | cost | "
          "worst violation | forward sim (m) |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['kind']} | {r['speed_mps']:+.2f} | {r['status']} | {r['solve_time_s']:.1f} | "
              f"{r['iterations']} | {r['dynamics_time_s']:.1f} | {r['cost']['total']:.0f} | "
              f"{r['worst_violation']:.1e} | {r['forward_sim_deviation_m']:.1e} |")  # fmt: skip


if __name__ == "__main__":
    main()
