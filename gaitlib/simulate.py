"""``python -m gaitlib.simulate``: walk the simulated compliant Cassie on a gait library.

The floating compliant Cassie (Drake SAP, 0.5 ms steps, ground friction 0.6) walks on its
10 motor torques under the virtual-constraint controller of
:mod:`control.walking_controller`, following the library's gaits at the commanded speed,
from the initial state of the library gait nearest the first commanded speed. A fall
(pelvis below 0.55 m or torso tilted over 45 deg) ends the run.

The simulated plant may differ from the controller's model (``--plant-config``: link masses,
a pelvis payload, spring stiffness, friction, sensor noise and delay) and walk on a terrain the
controller is not told of (``--terrain``, :mod:`control.terrain`) or is (``--known-terrain``:
each step's gait then comes from the library's staircase gaits at its step height).

Exit codes: 0 walked the whole duration, 1 fell, 2 bad input (no library, a speed outside the
library's range without ``--allow-extrapolation``, a malformed schedule, push, terrain or
plant config).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

from cassie_model.builder import ModelError
from cassie_model.visualize import replay_html
from common.cli import (
    OneLineParser,
    atomic_write_text,
    fail,
    prepare_outputs,
    print_json,
    simulated_time_bar,
)
from control.commands import (
    CommandError,
    CommandSchedule,
    VelocityCommand,
    command_arrows_W,
    load_schedule,
    parse_push,
)
from control.footstep import FootstepConfig
from control.plots import write_plots
from control.regulation import REGULATORS, RegulationConfig
from control.run import RunConfig, run_walking
from control.simulation import SimulationConfig, load_simulation_config
from control.terrain import parse_terrain
from control.walking_controller import WalkingConfig
from gaitlib.core.library import GaitLibrary, LibraryUnusableError
from gaitlib.core.manifest import add_library_argument

EXIT_FELL = 1


def _parser() -> OneLineParser:
    parser = OneLineParser(prog="gaitlib.simulate", description=__doc__.splitlines()[0])
    command = parser.add_mutually_exclusive_group(required=True)
    command.add_argument("--speed", type=float, help="constant forward speed command (m/s)")
    command.add_argument(
        "--schedule",
        type=Path,
        help="YAML list of {time_s, vx_mps, vy_mps, yaw_rate_radps} commands",
    )
    parser.add_argument("--duration", type=float, default=10.0, help="simulated time (s)")
    add_library_argument(parser)
    parser.add_argument(
        "--controller",
        choices=REGULATORS,
        default="library",
        help="speed regulation: the library's swing-leg rule or 3D-LIP foot placement",
    )
    parser.add_argument(
        "--push",
        action="append",
        default=[],
        metavar="FORCE_N:START_S:DURATION_S:DIRECTION",
        help="push on the pelvis; DIRECTION in deg from world x, or x, y, -x, -y (repeatable)",
    )
    parser.add_argument(
        "--terrain",
        help="ground the controller is not told of (unless --known-terrain): flat, slope:DEG "
        "(+ uphill along x), side_slope:DEG, bumps:HEIGHT_M[:SEED] or stairs:RISE_M:RUN_M:COUNT "
        "(from x = 1 m; a negative rise is a pit) (overrides the plant config's)",
    )
    parser.add_argument(
        "--known-terrain",
        action="store_true",
        help="tell the controller the terrain's heights (experimental): footsteps are kept on "
        "treads and each step's gait is looked up at its step height (a library with "
        "staircase gaits, gaitlib.build --step-height)",
    )
    parser.add_argument(
        "--footstep-plan",
        type=int,
        default=0,
        metavar="STEPS",
        help="with --known-terrain: plan this many footsteps together where the ground ahead "
        "is not flat, by the speeds they make (control.footstep.plan_footsteps); 0 (the "
        "default) moves one footstep at a time",
    )
    parser.add_argument(
        "--plant-config",
        type=Path,
        help="YAML of control.simulation.SimulationConfig: the simulated plant (masses, "
        "springs, friction, noise, delay, terrain) where it differs from the controller's model",
    )
    parser.add_argument("--record", type=Path, help="write a meshcat HTML replay here")
    parser.add_argument("--plots", type=Path, help="write speed, torque and error plots here")
    parser.add_argument(
        "--allow-extrapolation",
        action="store_true",
        help="accept speeds outside the library (its end gaits are used, regulation does the rest)",
    )
    parser.add_argument("--json", action="store_true", help="print JSON")
    return parser


def _schedule(args) -> CommandSchedule:
    try:
        if args.schedule is not None:
            return load_schedule(args.schedule)
        return CommandSchedule.constant(VelocityCommand(vx_mps=args.speed))
    except CommandError as e:
        fail(str(e))


def _simulation(args) -> SimulationConfig:
    """The simulated plant of ``--plant-config`` (defaults without), ``--terrain`` applied."""
    try:
        config = SimulationConfig() if args.plant_config is None else (
            load_simulation_config(args.plant_config))  # fmt: skip
        if args.terrain is not None:
            config = dataclasses.replace(config, terrain=parse_terrain(args.terrain))
    except ModelError as e:
        fail(str(e))
    return config


def _check_speeds(library: GaitLibrary, schedule: CommandSchedule, allow: bool) -> None:
    lo, hi = float(library.speeds.min()), float(library.speeds.max())
    for speed in schedule.speeds_mps():
        if not allow and not lo - 1e-9 <= speed <= hi + 1e-9:
            fail(
                f"speed {speed:+.2f} m/s is outside the library's range [{lo:+.2f}, {hi:+.2f}] "
                "m/s (use --allow-extrapolation to walk on its end gaits)"
            )


def main(argv: list[str] | None = None) -> None:
    args = _parser().parse_args(argv)
    if not (math.isfinite(args.duration) and args.duration > 0):
        fail(f"--duration {args.duration}: must be a positive number of seconds")
    if args.footstep_plan < 0:
        fail(f"--footstep-plan {args.footstep_plan}: must be 0 or more steps")
    if args.speed is not None and not math.isfinite(args.speed):
        fail(f"--speed {args.speed}: not a number")
    schedule = _schedule(args)
    simulation = _simulation(args)
    try:
        pushes = [parse_push(text) for text in args.push]
    except CommandError as e:
        fail(str(e))
    try:
        library = GaitLibrary.load_walkable(args.library)
    except LibraryUnusableError as e:
        fail(str(e))
    _check_speeds(library, schedule, args.allow_extrapolation)
    prepare_outputs(files=[args.record], folders=[args.plots])
    start = library.gait(schedule.at(0.0).vx_mps)
    config = RunConfig(
        duration_s=args.duration,
        simulation=simulation,
        controller=WalkingConfig(regulation=RegulationConfig(mode=args.controller),
                                 footstep=FootstepConfig(plan_steps=args.footstep_plan)),
        known_terrain=args.known_terrain,
    )
    with simulated_time_bar(args.duration, "simulating") as bar:
        result = run_walking(library, schedule, start, config, pushes=pushes,
                             progress=lambda t: bar.update(t - bar.n))  # fmt: skip

    files = {}
    if args.record is not None:
        arrows_W = command_arrows_W(schedule, result.times_s, result.positions)
        html = replay_html(result.times_s, result.positions, variant=config.simulation.variant,
                           arrows_W=arrows_W)  # fmt: skip
        files["replay"] = str(atomic_write_text(args.record, html))
    if args.plots is not None:
        files["plots"] = [str(p) for p in write_plots(result, args.plots)]
    summary = {**result.summary(), "controller": args.controller, "files": files}
    if args.json:
        print_json(summary)
    else:
        state = f"fell at {result.fall_time_s:.2f} s" if result.fell else "walked"
        print(
            f"{state}: {result.steps} steps, mean speed {result.mean_speed_mps:+.3f} m/s, "
            f"speed RMSE {result.speed_rmse_mps:.3f} m/s, max torque ratio "
            f"{result.max_torque_ratio:.2f}, real-time factor {result.real_time_factor:.2f}"
        )
    if result.fell:
        raise SystemExit(EXIT_FELL)


if __name__ == "__main__":
    main()
