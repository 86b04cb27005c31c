"""Benchmark: closed-loop walking of the simulated compliant Cassie, real-time factor and figures.

Run from the repository root::

    python -m bench.simulate [--library DIR | --gait STEM ...] [--speeds 0.3,0.5]
                             [--duration 10] [--repeats 1] [--controllers library,lip]
                             [--out out/bench]

For every speed and controller: ``--repeats`` walks of ``--duration`` seconds from the gait
nearest the speed (:func:`control.run.run_walking`), their fall, mean speed, speed RMSE,
steps, largest torque ratio, wall time and real-time factor; and, as the plant's own cost, the
real-time factor of the same plant standing under the light PD controller of
:mod:`control.standing_controller` for as long, right before and right after each walk. A
walk's ratio is its real-time factor over the mean of the two around it (a virtual machine's
speed drifts by tens of per cent over minutes, so only neighbouring runs are compared); the
table gives each walk and the median ratio. ``--gait`` (repeatable) fits gait files into a
library in memory instead of reading a built one. Prints a Markdown table for
``docs/benchmarks.md`` and writes ``DIR/simulate.json``.
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np

from cassie_model.builder import make_plant
from common.cli import OneLineParser, atomic_write_text, bounded_int
from control.commands import CommandSchedule, VelocityCommand
from control.regulation import REGULATORS, RegulationConfig
from control.run import RunConfig, run_walking
from control.simulation import build_simulation, make_simulator, record
from control.standing_controller import StandingController, standing_setpoint
from control.walking_controller import WalkingConfig
from gaitlib.core.build_plan import SpeedSpecError, parse_speeds
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import add_library_argument
from gaitlib.core.virtual_constraints import fit_gait
from optimize.gait import Gait


def _standing_real_time_factor(duration_s: float) -> float:
    plant = make_plant(variant="compliant")
    setpoint = standing_setpoint(plant)
    sim = build_simulation(controller=StandingController(plant, setpoint))
    return record(sim, make_simulator(sim, setpoint.q), duration_s).real_time_factor


def main(argv: list[str] | None = None) -> None:
    parser = OneLineParser(prog="python -m bench.simulate", description=__doc__.splitlines()[0])
    add_library_argument(parser)
    parser.add_argument("--gait", type=Path, action="append", default=[], help="gait file stem")
    parser.add_argument("--speeds", default="0.3,0.5", help="comma list (m/s)")
    parser.add_argument("--duration", type=float, default=10.0, help="seconds per walk")
    parser.add_argument("--repeats", type=bounded_int(1, 100), default=1, help="walks per row")
    parser.add_argument("--controllers", default="library,lip", help="comma list")
    parser.add_argument("--out", type=Path, default=Path("out/bench"))
    args = parser.parse_args(argv)
    try:
        speeds = parse_speeds(args.speeds)
    except SpeedSpecError as e:
        parser.error(str(e))
    controllers = args.controllers.split(",")
    if not set(controllers) <= set(REGULATORS):
        parser.error(f"--controllers must be among {', '.join(REGULATORS)}")
    if args.gait:
        gaits = [Gait.load(stem) for stem in args.gait]
        library = GaitLibrary([fit_gait(gait) for gait in gaits], gaits=gaits)

        def start(speed: float) -> Gait:
            return min(gaits, key=lambda gait: abs(gait.speed_mps - speed))
    else:
        try:
            library = GaitLibrary.load(args.library)
        except (OSError, ValueError) as e:
            parser.error(f"cannot load the gait library: {e}")
        start = library.gait

    rows = []
    for speed in speeds:
        for controller in controllers:
            config = RunConfig(
                duration_s=args.duration,
                controller=WalkingConfig(regulation=RegulationConfig(mode=controller)),
            )
            for repeat in range(args.repeats):
                before = _standing_real_time_factor(args.duration)
                tic = time.perf_counter()
                result = run_walking(
                    library, CommandSchedule.constant(VelocityCommand(speed)), start(speed), config
                )
                wall = time.perf_counter() - tic
                after = _standing_real_time_factor(args.duration)
                standing = 0.5 * (before + after)
                summary = result.summary()
                rows.append({"speed_mps": speed, "controller": controller, "repeat": repeat,
                             "wall_s": wall, **summary,
                             "standing_real_time_factors": [before, after],
                             "ratio": summary["real_time_factor"] / standing})  # fmt: skip
    medians = {
        f"{speed:+.2f} {controller}": float(np.median([
            r["ratio"] for r in rows if r["speed_mps"] == speed and r["controller"] == controller
        ]))
        for speed in speeds for controller in controllers
    }  # fmt: skip
    report = {
        "machine": {"cpu": platform.processor() or platform.machine(),
                    "python": platform.python_version()},
        "duration_s": args.duration, "rows": rows, "median_ratio": medians,
    }  # fmt: skip
    args.out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out / "simulate.json", json.dumps(report, indent=2))
    print("| speed (m/s) | controller | fell | mean speed (m/s) | speed RMSE (m/s) | steps | "
          "max torque / limit | wall (s) | real-time factor | plant alone before / after | "
          "ratio |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        fell = f"at {r['fall_time_s']:.2f} s" if r["fell"] else "no"
        before, after = r["standing_real_time_factors"]
        print(f"| {r['speed_mps']:+.2f} | {r['controller']} | {fell} | {r['mean_speed_mps']:.3f} | "
              f"{r['speed_rmse_mps']:.3f} | {r['steps']} | {r['max_torque_ratio']:.2f} | "
              f"{r['wall_s']:.1f} | {r['real_time_factor']:.2f} | {before:.2f} / {after:.2f} | "
              f"{r['ratio']:.3f} |")  # fmt: skip
    for name, ratio in medians.items():
        print(f"median ratio to the plant alone (standing PD), {name}: {ratio:.3f}")


if __name__ == "__main__":
    main()
