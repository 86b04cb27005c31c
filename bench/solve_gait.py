"""Benchmark: cold and warm gait solves over speeds.

Run from the repository root::

    python -m bench.solve_gait [--speeds -1,-0.5,0,0.5,1] [--solver ipopt] [--knots 11]
                               [--collocation hermite_simpson|lobatto]
                               [--cold-start auto|touchdown_first|standing]
                               [--hessian exact,lbfgs] [--swing-foot-pitch whole_swing|touchdown]
                               [--cold-only] [--out out/bench]

For every speed v: a cold solve (standing-pose guess), then a warm solve started from the cold
solution of the neighbouring library speed one 0.1 m/s step nearer zero, v - 0.1 sign(v) (0.1
for v = 0), as the library build warm-starts each speed from that neighbour (a neighbour not
in the list gets a cold solve of its own, a row of kind ``cold``; ``--cold-only`` runs the cold
solves at the listed speeds alone, for the cold medians and their ratio where a quasi-Newton
solve takes minutes). An IPOPT warm solve is primal-dual (the neighbour's decision vector and
multipliers, optimize.solver). Each IPOPT Hessian mode of ``--hessian`` runs the whole set in
turn, in the same process, and the summary gives each mode's medians and the ratio of the cold
medians. Prints IPOPT's wall time, the end-to-end time of each solve (transcription, symbolic
functions, IPOPT and validation), iterations, time in the cost and constraint callbacks, worst
dense-grid violation and forward-simulation deviation, as a Markdown table for
``docs/benchmarks.md``, and writes ``DIR/solve_gait.json``.
"""

from __future__ import annotations

import json
import platform
import statistics
import time
from pathlib import Path

from tqdm import tqdm

from common.cli import OneLineParser, atomic_write_text
from gaitlib.core.build_plan import SPEED_DECIMALS, SpeedSpecError, parse_speeds
from optimize.config import (
    COLD_STARTS,
    COLLOCATIONS,
    HESSIANS,
    SWING_FOOT_PITCH_READINGS,
    GaitProblem,
    SolverConfig,
)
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


def _median(values):
    return float(statistics.median(values)) if values else float("nan")


def main(argv: list[str] | None = None) -> None:
    parser = OneLineParser(prog="python -m bench.solve_gait", description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", default="-1,-0.5,0,0.5,1", help="comma list (m/s)")
    parser.add_argument("--solver", default="ipopt", help="ipopt or snopt")
    parser.add_argument(
        "--hessian",
        default="exact,lbfgs",
        help="comma list of IPOPT Hessian modes, each run in turn (exact, lbfgs)",
    )
    parser.add_argument("--knots", type=int, default=GaitProblem.num_knots)
    parser.add_argument("--collocation", choices=COLLOCATIONS, default=GaitProblem.collocation,
                        help="transcription between knots (lobatto needs odd --knots)")
    parser.add_argument(
        "--compiled",
        action="store_true",
        help="exact mode: CasADi functions compiled to C (cached; the first "
        "solve compiles for minutes)",
    )
    parser.add_argument(
        "--swing-foot-pitch",
        choices=SWING_FOOT_PITCH_READINGS,
        default=GaitProblem.swing_foot_pitch,
        help="reading of the paper's swing-foot pitch row (default: whole_swing)",
    )
    parser.add_argument("--cold-start", choices=COLD_STARTS, default=SolverConfig.cold_start,
                        help="how a cold solve starts (default: auto, standing under Lobatto)")
    parser.add_argument("--cold-only", action="store_true",
                        help="only the cold solves at --speeds (no warm solves, no neighbours)")
    parser.add_argument("--out", type=Path, default=Path("out/bench"))
    args = parser.parse_args(argv)
    try:
        speeds = parse_speeds(args.speeds)
    except SpeedSpecError as e:
        parser.error(str(e))
    modes = args.hessian.split(",")
    for mode in modes:
        if mode not in HESSIANS:
            parser.error(f"unknown Hessian mode {mode!r}; choose from {', '.join(HESSIANS)}")

    def problem(speed: float, mode: str) -> GaitProblem:
        solver = SolverConfig(name=args.solver, hessian=mode, compiled=args.compiled,
                              cold_start=args.cold_start)
        return GaitProblem(speed_mps=speed, num_knots=args.knots, solver=solver,
                           collocation=args.collocation,
                           swing_foot_pitch=args.swing_foot_pitch).validate()  # fmt: skip

    def timed(kind, mode, speed, warm_start=None):
        start = time.perf_counter()
        gait = solve_gait(problem(speed, mode), warm_start=warm_start)
        row = {
            "kind": kind,
            "hessian": mode,
            **gait.summary(),
            "end_to_end_s": time.perf_counter() - start,
        }
        return gait, row

    rows = []
    kinds = ("cold",) if args.cold_only else ("cold", "warm")
    warm_speeds = [] if args.cold_only else speeds
    cold_speeds = sorted({*speeds, *(warm_neighbour(v) for v in warm_speeds)})
    if args.compiled and "exact" in modes:  # compile once, outside the timed solves
        solve_gait(problem(cold_speeds[0], "exact"))
    for mode in modes:
        cold = {}
        for speed in tqdm(cold_speeds, desc=f"{mode}: cold solves", disable=None):
            cold[speed], row = timed("cold", mode, speed)
            rows.append(row)
        for speed in tqdm(warm_speeds, desc=f"{mode}: warm solves", disable=None):
            rows.append(timed("warm", mode, speed, cold[warm_neighbour(speed)])[1])
    summary = {}
    for mode in modes:
        for kind in kinds:
            picked = [r for r in rows if r["hessian"] == mode and r["kind"] == kind
                      and r["speed_mps"] in speeds]  # fmt: skip
            summary[f"{mode}_{kind}_median_s"] = _median([r["solve_time_s"] for r in picked])
            summary[f"{mode}_{kind}_median_iterations"] = _median([r["iterations"] for r in picked])
    if "exact" in modes and "lbfgs" in modes:
        summary["cold_median_ratio_lbfgs_over_exact"] = (
            summary["lbfgs_cold_median_s"] / summary["exact_cold_median_s"]
        )
    report = {"machine": {"cpu": platform.processor() or platform.machine(),
                          "python": platform.python_version()},
              "solver": args.solver, "knots": args.knots, "collocation": args.collocation,
              "cold_start": args.cold_start,
              "swing_foot_pitch": args.swing_foot_pitch, "rows": rows,
              "summary": summary}  # fmt: skip
    args.out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out / "solve_gait.json", json.dumps(report, indent=2))
    print("| Hessian | kind | speed (m/s) | IPOPT status | wall (s) | end to end (s) | "
          "iterations | evaluators (s) | cost | worst violation | forward sim (m) | "
          "dynamics residual (N) |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        status = r["solver_status"].split("IPOPT status ")[-1].split(",")[0].rstrip(")")
        print(f"| {r['hessian']} | {r['kind']} | {r['speed_mps']:+.2f} | {status} | "
              f"{r['solve_time_s']:.1f} | {r['end_to_end_s']:.1f} | {r['iterations']} | "
              f"{r['dynamics_time_s']:.1f} | {r['cost']['total']:.1f} | "
              f"{r['worst_violation']:.1e} | {r['forward_sim_deviation_m']:.1e} | "
              f"{r['dynamics_residual_N']:.2f} |")  # fmt: skip
    for key, value in summary.items():
        print(f"{key}: {value:.2f}")


if __name__ == "__main__":
    main()
