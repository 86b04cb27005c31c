"""``python -m planning.run``: walk the simulated Cassie to a goal around obstacles in an image.

The pipeline (detection, planning scene, guidance law, closed-loop walk, scoring against the
ground truth) is :mod:`control.navigation`; this module reads the scene and the library,
writes the replay, plots and JSON.

Exit codes: 0 the goal was reached (within the scene's tolerance) with no fall and a positive
clearance; 1 the run failed (fell, timed out, or touched an obstacle); 2 bad input (malformed
or non-UTF-8 scene, unreadable or empty image, no obstacles detected, start or goal inside an
obstacle, unreachable goal, a speed outside the gait library, a ``--record`` or ``--plots``
destination that cannot be written, checked right after the scene is read).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from cassie_model.visualize import replay_html
from common.cli import (
    OneLineParser,
    atomic_write_text,
    fail,
    prepare_outputs,
    print_json,
    simulated_time_bar,
)
from control.commands import command_arrows_W
from control.navigation import navigate
from control.plots import write_plots
from gaitlib.core.library import GaitLibrary, LibraryUnusableError
from gaitlib.core.manifest import add_library_argument
from planning.errors import PlanningInputError
from planning.navigation.guidance import Guidance
from planning.navigation.run_plots import write_run_plots
from planning.navigation.run_scene import RunScene, load_run_scene, obstacle_array

EXIT_FAILED = 1
MATCH_RADIUS_M = 0.2
"""A detection farther than this from every true obstacle is a false positive (m)."""
OBSTACLE_HEIGHT_M = 1.0
"""Height of the obstacles drawn in the replay (m)."""


def _parser() -> OneLineParser:
    parser = OneLineParser(prog="python -m planning.run", description=__doc__.splitlines()[0])
    parser.add_argument("--scene", type=Path, required=True, help="run scene YAML file")
    add_library_argument(parser)
    parser.add_argument("--record", type=Path, help="write a meshcat HTML replay here")
    parser.add_argument("--plots", type=Path, help="write path, command and walking plots here")
    parser.add_argument("--json", action="store_true", help="print JSON")
    return parser


def _reference(guidance: Guidance, scene: RunScene) -> np.ndarray | None:
    """The tracked or followed path sampled for the plot (K, 2), metres; None for ``apf``."""
    if guidance.path is not None:
        return guidance.path.points_m
    if guidance.reference is None:
        return None
    x = np.linspace(scene.truth.start[0], scene.truth.goal[0], 400)
    return np.column_stack((x, [guidance.reference.reference_y_m(v) for v in x]))


def main(argv: list[str] | None = None) -> None:
    args = _parser().parse_args(argv)
    try:
        scene = load_run_scene(args.scene)
    except PlanningInputError as e:
        fail(str(e))
    prepare_outputs(files=[args.record], folders=[args.plots])
    try:
        library = GaitLibrary.load_walkable(args.library)
    except LibraryUnusableError as e:
        fail(str(e))
    with simulated_time_bar(scene.timeout_s, "walking") as bar:
        try:
            walk = navigate(scene, library, progress=lambda t: bar.update(t - bar.n))
        except PlanningInputError as e:  # NoPathError included; raised before any walking
            fail(str(e))
    result, positions, path_m = walk.result, walk.positions, walk.path_m
    commands = result.commands
    summary = walk.summary
    files = {}
    if args.record is not None:
        cylinders = [(x, y, r, OBSTACLE_HEIGHT_M) for x, y, r in scene.truth.obstacles]
        html = replay_html(
            result.times_s,
            positions,
            variant=walk.config.simulation.variant,
            arrows_W=command_arrows_W(commands, result.times_s, result.positions),
            cylinders_W=cylinders,
        )
        files["replay"] = str(atomic_write_text(args.record, html))
    if args.plots is not None:
        sampled = [commands.at(float(t)) for t in result.times_s]
        written = write_run_plots(
            args.plots,
            truth=scene.truth,
            detected_m=obstacle_array(walk.detected),
            path_m=path_m,
            times_s=result.times_s,
            commands_mps=np.array([(c.vx_mps, c.vy_mps) for c in sampled]),
            goal_tolerance_m=scene.guidance.goal_tolerance_m,
            reference_m=_reference(walk.guidance, scene),
            title=scene.description,
        )
        files["plots"] = [str(p) for p in written + write_plots(result, args.plots)]
    summary["files"] = files
    if args.json:
        print_json(summary)
    else:
        state = "reached the goal" if summary["success"] else f"failed ({summary['failure']})"
        print(
            f"{state}: {summary['time_s']:.2f} s simulated, {summary['final_distance_m']:.2f} m "
            f"from the goal, min clearance {summary['min_clearance_m']:+.3f} m, "
            f"{result.steps} steps"
        )
    if not summary["success"]:
        raise SystemExit(EXIT_FAILED)


if __name__ == "__main__":
    main()
