"""Benchmark: closed-loop walking of the simulated compliant Cassie, real-time factor and figures.

Run from the repository root::

    python -m bench.simulate [--library DIR | --gait STEM ...] [--speeds 0.3,0.5]
                             [--duration 10] [--repeats 1] [--controllers library,lip]
                             [--out out/bench]

For every speed and controller: ``--repeats`` walks of ``--duration`` seconds from the gait
nearest the speed (:func:`control.run.run_walking`), their fall, mean speed, speed RMSE,
steps, largest torque ratio, wall time and real-time factor; and, as the plant's own cost on
the same motion, the real-time factor of the plant alone replaying the walk's motor torques
(every control tick's, held as the walk held them, from a C++ trajectory source: no Python
in the loop), right after each walk, with the largest distance between the replayed and the
walked pelvis after t = 0 (m; 0 when the replay repeats the walk exactly, as it does). A
walk's ratio is its real-time factor over its replay's (the controller's share of the walk's
time is 1 minus it). A virtual machine's speed drifts by tens of per cent over minutes, so
only neighbouring runs are compared. ``--gait`` (repeatable) fits gait files into a library
in memory instead of reading a built one. Prints a Markdown table for ``docs/benchmarks.md``
and writes ``DIR/simulate.json``.
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import Adder, MatrixGain, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from cassie_model.builder import make_plant
from cassie_model.coordinates import CassieCoordinates
from common.cli import OneLineParser, atomic_write_text, bounded_int
from control.commands import CommandSchedule, VelocityCommand
from control.regulation import REGULATORS, RegulationConfig
from control.run import RunConfig, initial_state, run_walking
from control.simulation import build_simulation, make_simulator, record
from control.walking_controller import WalkingConfig
from gaitlib.core.build_plan import SpeedSpecError, parse_speeds
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import add_library_argument
from gaitlib.core.virtual_constraints import fit_gait
from optimize.gait import Gait


def _torque_replay(times_s: np.ndarray, torques_Nm: np.ndarray, state_size: int) -> Diagram:
    """A controller-shaped diagram (input 0: the state estimate, unused; output 0: torque)
    whose torque is the walk's: the torque of the update at ``times_s[j]`` from a quarter
    tick after it, so that the plant steps half a tick and a tick after the update read it,
    as in the walk (discrete updates at one time read the state before them)."""
    nu = torques_Nm.shape[1]
    period_s = float(np.median(np.diff(times_s)))
    breaks = np.concatenate([[0.0], times_s + 0.25 * period_s])
    values = np.vstack([np.zeros(nu), torques_Nm, torques_Nm[-1:]]).T
    builder = DiagramBuilder()
    source = builder.AddSystem(TrajectorySource(
        PiecewisePolynomial.ZeroOrderHold(np.append(breaks, breaks[-1] + period_s), values)
    ))  # fmt: skip
    unused = builder.AddSystem(MatrixGain(np.zeros((nu, state_size))))
    total = builder.AddSystem(Adder(2, nu))
    builder.Connect(unused.get_output_port(), total.get_input_port(0))
    builder.Connect(source.get_output_port(), total.get_input_port(1))
    builder.ExportInput(unused.get_input_port(), "state_estimate")
    builder.ExportOutput(total.get_output_port(), "motor_torque")
    return builder.Build()


def _replay(result, start: Gait, config: RunConfig) -> tuple[float, float]:
    """(real-time factor, largest pelvis distance to the walk (m)) of the plant alone under
    the walk's torques over the walk's duration."""
    log = result.log
    plant = make_plant(variant=config.simulation.variant)
    state_size = plant.num_positions() + plant.num_velocities()
    sim = build_simulation(config.simulation, _torque_replay(log.times_s, log.torque_Nm,
                                                             state_size))  # fmt: skip
    q0, v0 = initial_state(CassieCoordinates(sim.plant), start)
    end_s = float(result.times_s[-1])
    recording = record(sim, make_simulator(sim, q0, v0), end_s, rate_hz=config.sample_rate_hz)
    n = min(recording.positions.shape[1], result.positions.shape[1])
    # from the second sample: the walk's logger sampled t = 0 at initialization, the
    # recording after the updates at t = 0
    gap = recording.positions[4:7, 1:n] - result.positions[4:7, 1:n]
    return recording.real_time_factor, float(np.linalg.norm(gap, axis=0).max())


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
                # the diagnostics of every tick: the torques the replay holds
                controller=WalkingConfig(regulation=RegulationConfig(mode=controller),
                                         log_period_s=0.001),  # fmt: skip
            )
            for repeat in range(args.repeats):
                tic = time.perf_counter()
                result = run_walking(
                    library, CommandSchedule.constant(VelocityCommand(speed)), start(speed), config
                )
                wall = time.perf_counter() - tic
                alone, gap = _replay(result, start(speed), config)
                summary = result.summary()
                rows.append({"speed_mps": speed, "controller": controller, "repeat": repeat,
                             "wall_s": wall, **summary,
                             "plant_alone_real_time_factor": alone,
                             "replay_pelvis_gap_m": gap,
                             "ratio": summary["real_time_factor"] / alone})  # fmt: skip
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
          "max torque / limit | wall (s) | real-time factor | plant alone (replay) | "
          "replay's pelvis gap (m) | ratio |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        fell = f"at {r['fall_time_s']:.2f} s" if r["fell"] else "no"
        print(f"| {r['speed_mps']:+.2f} | {r['controller']} | {fell} | {r['mean_speed_mps']:.3f} | "
              f"{r['speed_rmse_mps']:.3f} | {r['steps']} | {r['max_torque_ratio']:.2f} | "
              f"{r['wall_s']:.1f} | {r['real_time_factor']:.2f} | "
              f"{r['plant_alone_real_time_factor']:.2f} | {r['replay_pelvis_gap_m']:.1e} | "
              f"{r['ratio']:.3f} |")  # fmt: skip
    for name, ratio in medians.items():
        print(f"median ratio to the plant alone (torque replay), {name}: {ratio:.3f}")

if __name__ == "__main__":
    main()
