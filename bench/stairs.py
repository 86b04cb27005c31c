"""Benchmark: stairs up, a landing and stairs down, walked at one speed over a range of rises.

Run from the repository root::

    python -m bench.stairs [--library DIR] [--rises 0.02:0.1:0.01] [--run 0.3] [--count 5]
        [--speed 0.3] [--duration 20] [--workers 2] [--out out/bench] [--json]

Each rise is walked twice from x = 0 (the first riser at x = 1 m, ``--count`` steps up, the
0.35 m landing, as many down; ``control.terrain``): once blind (the terrain a disturbance
the controller is not told of) and once with ``--known-terrain`` (footsteps kept on treads,
each step's gait looked up at its step height). A run walks the stairs when it does not fall
in ``--duration`` s and its pelvis ends past the last riser. Prints a Markdown table for
``docs/benchmarks.md`` and the largest rise walked each way (with every smaller rise walked
too, and at all), and writes ``OUT/stairs.json``.
"""

from __future__ import annotations

import concurrent.futures
import json
import multiprocessing
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from common.cli import OneLineParser, atomic_write_text, bounded_int, fail, print_json
from common.velocity_command import VelocityCommand
from control.commands import CommandSchedule
from control.run import RunConfig, run_walking
from control.simulation import SimulationConfig
from control.terrain import Terrain
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import add_library_argument


def walk(library: str, rise_m: float, run_m: float, count: int, speed_mps: float,
         duration_s: float, known: bool) -> dict:  # fmt: skip
    """One run over the stairs; its figures and wall time."""
    tic = time.perf_counter()
    terrain = Terrain(kind="stairs", stairs_rise_m=rise_m, stairs_run_m=run_m,
                      stairs_count=count)  # fmt: skip
    gaits = GaitLibrary.load_walkable(library)
    config = RunConfig(duration_s=duration_s, simulation=SimulationConfig(terrain=terrain),
                       known_terrain=known)  # fmt: skip
    schedule = CommandSchedule.constant(VelocityCommand(vx_mps=speed_mps))
    result = run_walking(gaits, schedule, gaits.gait(speed_mps), config)
    end_x_m = float(result.positions[4, -1])  # q[4]: the pelvis x (the floating base first)
    last_riser_m = float(terrain.stairs_profile_m()[0][-1])
    return {"rise_m": rise_m, "known_terrain": known, "fell": result.fell,
            "fall_time_s": result.fall_time_s, "end_x_m": end_x_m,
            "walked": not result.fell and end_x_m > last_riser_m,
            "mean_speed_mps": result.mean_speed_mps, "steps": result.steps,
            "steps_shortened": len(result.shortened_steps_s),
            "wall_s": time.perf_counter() - tic}  # fmt: skip


def _rises(text: str) -> list[float]:
    try:
        start, stop, step = (float(part) for part in text.split(":"))
    except ValueError:
        fail(f"--rises {text!r}: expected START:STOP:STEP in m")
    if not (0.0 < start <= stop <= 0.3 and step > 0.0):
        fail(f"--rises {text!r}: need 0 < START <= STOP <= 0.3 m and STEP > 0")
    return [round(float(r), 6) for r in np.arange(start, stop + step / 2, step)]


def largest_walked(runs: list[dict], known: bool) -> dict:
    """The largest rise walked, and the largest below which every rise was walked (m)."""
    mine = sorted((r for r in runs if r["known_terrain"] == known), key=lambda r: r["rise_m"])
    walked = [r["rise_m"] for r in mine if r["walked"]]
    every = 0.0
    for r in mine:
        if not r["walked"]:
            break
        every = r["rise_m"]
    return {"largest_m": max(walked, default=0.0), "every_rise_up_to_m": every}


def main(argv: list[str] | None = None) -> None:
    parser = OneLineParser(prog="python -m bench.stairs", description=__doc__.splitlines()[0])
    add_library_argument(parser)
    parser.add_argument("--rises", default="0.02:0.1:0.01", help="START:STOP:STEP (m)")
    parser.add_argument("--run", type=float, default=0.3, help="tread depth (m)")
    parser.add_argument("--count", type=bounded_int(1, 20), default=5, help="steps up")
    parser.add_argument("--speed", type=float, default=0.3, help="forward speed (m/s)")
    parser.add_argument("--duration", type=float, default=20.0, help="simulated time (s)")
    parser.add_argument("--workers", type=bounded_int(1), default=2, help="parallel runs")
    parser.add_argument("--out", default="out/bench", help="folder of the JSON file")
    parser.add_argument("--json", action="store_true", help="print JSON")
    args = parser.parse_args(argv)
    rises = _rises(args.rises)
    if not 0.1 <= args.run <= 2.0:
        fail(f"--run {args.run}: tread depth must be in [0.1, 2] m")
    if not 0.0 < args.duration <= 120.0:
        fail(f"--duration {args.duration}: must be in (0, 120] s")
    library = GaitLibrary.load_walkable(args.library)
    if not library.speeds.min() <= args.speed <= library.speeds.max():
        fail(f"--speed {args.speed}: outside the library's speeds")
    jobs = [(str(args.library), rise, args.run, args.count, args.speed, args.duration, known)
            for rise in rises for known in (False, True)]  # fmt: skip
    context = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(args.workers, mp_context=context) as pool:
        futures = [pool.submit(walk, *job) for job in jobs]
        runs = [f.result() for f in tqdm(futures, desc="stairs runs", disable=None)]
    result = {"run_m": args.run, "count": args.count, "speed_mps": args.speed,
              "duration_s": args.duration, "runs": runs, "blind": largest_walked(runs, False),
              "known": largest_walked(runs, True)}  # fmt: skip
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "stairs.json", json.dumps(result, indent=2))
    if args.json:
        print_json(result)
        return
    print("| rise (m) | terrain | walked | fell at (s) | pelvis ends at x (m) | mean speed (m/s) "
          "| steps shortened |\n|---|---|---|---|---|---|---|")  # fmt: skip
    for r in runs:
        fell = f"{r['fall_time_s']:.2f}" if r["fell"] else "-"
        print(f"| {r['rise_m']:.3f} | {'known' if r['known_terrain'] else 'blind'} | "
              f"{'yes' if r['walked'] else 'no'} | {fell} | {r['end_x_m']:.2f} | "
              f"{r['mean_speed_mps']:+.3f} | {r['steps_shortened']} |")  # fmt: skip
    for name in ("blind", "known"):
        print(f"{name}: largest rise walked {result[name]['largest_m']:.3f} m, every rise up "
              f"to {result[name]['every_rise_up_to_m']:.3f} m")  # fmt: skip


if __name__ == "__main__":
    main()
