"""``python -m planning.run``: walk the simulated Cassie to a goal around obstacles in an image.

The obstacles are detected in the scene's overhead image (:mod:`planning.obstacle_detection`),
the goal is checked reachable around them (A* on the inflated grid), and at every 20 ms sample
of the closed-loop walk (:func:`control.run.run_walking`, the library controller of
``gaitlib.simulate``) the guidance law of :mod:`planning.guidance` turns the pelvis position
and heading into the next velocity command: reactive APF, tracking of the path the APF planner
plans around the detected obstacles, or the paper's slalom. The ground-truth
obstacles only score the run: the clearance is the smallest gap between the pelvis disc (the
scene's robot radius) and any true obstacle along the walked path.

The scene frame is the simulation's world frame shifted so that the pelvis starts at the
scene's start; the robot starts on the library gait nearest the first command, facing +x.

Exit codes: 0 the goal was reached (within the scene's tolerance) with no fall and a positive
clearance; 1 the run failed (fell, timed out, or touched an obstacle); 2 bad input (malformed
scene, unreadable or empty image, no obstacles detected, start or goal inside an obstacle,
unreachable goal, a speed outside the gait library).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from cassie_model.cli import (
    OneLineParser,
    atomic_write_text,
    fail,
    prepare_outputs,
    print_json,
    simulated_time_bar,
)
from cassie_model.coordinates import pelvis_yaw_rad
from cassie_model.visualize import replay_html
from control.commands import LiveSchedule, VelocityCommand, command_arrows_W
from control.plots import write_plots
from control.run import RunConfig, RunResult, run_walking
from gaitlib.library import GaitLibrary, LibraryUnusableError
from gaitlib.manifest import DEFAULT_CACHE_DIR
from planning.apf import ApfConfig, EscapeConfig, plan_apf
from planning.astar import plan_astar
from planning.detection_evaluation import match_detections
from planning.errors import PlanningInputError
from planning.guidance import Guidance, PathReference, PlanarCommand, SlalomCourse
from planning.obstacle_detection import DetectedObstacle, detect_obstacles, load_image
from planning.path_geometry import min_clearance_m
from planning.run_plots import write_run_plots
from planning.run_scene import RunScene, load_run_scene, obstacle_array
from planning.scene import Scene

EXIT_FAILED = 1
MATCH_RADIUS_M = 0.2
"""A detection farther than this from every true obstacle is a false positive (m)."""
OBSTACLE_HEIGHT_M = 1.0
"""Height of the obstacles drawn in the replay (m)."""


def _parser() -> OneLineParser:
    parser = OneLineParser(prog="python -m planning.run", description=__doc__.splitlines()[0])
    parser.add_argument("--scene", type=Path, required=True, help="run scene YAML file")
    parser.add_argument(
        "--library",
        type=Path,
        default=DEFAULT_CACHE_DIR,
        help=f"gait library folder (default {DEFAULT_CACHE_DIR})",
    )
    parser.add_argument("--record", type=Path, help="write a meshcat HTML replay here")
    parser.add_argument("--plots", type=Path, help="write path, command and walking plots here")
    parser.add_argument("--json", action="store_true", help="print JSON")
    return parser


def _detect(scene: RunScene) -> list[DetectedObstacle]:
    """Obstacles found in the scene's image; no obstacle at all is bad input."""
    found = detect_obstacles(load_image(scene.image_path), scene.calibration, scene.detection)
    if not found:
        raise PlanningInputError(
            f"no obstacles detected in {scene.image_path} (the scene lists "
            f"{len(scene.truth.obstacles)}): nothing to plan around"
        )
    return found


def _planning_scene(scene: RunScene, detected: list[DetectedObstacle]) -> Scene:
    """The scene with the detected obstacles, its goal checked reachable (A*).

    Raises:
        PlanningInputError: Start or goal inside a detected obstacle, or an unreachable goal
            (``NoPathError``).
    """
    planning = scene.planning_scene(detected)
    plan_astar(planning)
    return planning


def _guidance(scene: RunScene, planning: Scene, library: GaitLibrary) -> Guidance:
    """The scene's law on the detected obstacles, its vx range narrowed to the library's.

    Raises:
        PlanningInputError: A speed outside the library, a failed APF plan, or detected poles
            that do not make a slalom.
    """
    low, high = scene.guidance.forward_speed_range_mps
    lo, hi = float(library.speeds.min()), float(library.speeds.max())
    if not lo - 1e-9 <= scene.guidance.cruise_speed_mps <= hi + 1e-9:
        raise PlanningInputError(
            f"speed_mps {scene.guidance.cruise_speed_mps} is outside the gait library's range "
            f"[{lo:+.2f}, {hi:+.2f}] m/s"
        )
    config = dataclasses.replace(
        scene.guidance, forward_speed_range_mps=(max(low, lo), min(high, hi))
    )
    obstacles = planning.obstacle_array
    reference = None
    if scene.law == "apf_plan":
        apf = ApfConfig(
            attractive_switch_distance_m=config.attractive_switch_distance_m,
            repulsive_gain_m4_per_s=config.repulsive_gain_m4_per_s,
            repulsive_influence_m=config.repulsive_influence_m,
        )
        planned = plan_apf(planning, config=apf, escape=EscapeConfig())
        if not planned.success:
            raise PlanningInputError(
                f"the APF planner found no path to the goal ({planned.status.value})"
            )
        reference = PathReference.from_path(planned.path_m)
    elif scene.law == "slalom":
        reference = SlalomCourse.from_poles(
            obstacles, amplitude_m=scene.slalom.amplitude_m, first_side=scene.slalom.first_side
        )
    return Guidance(
        planning.goal, obstacles, planning.robot_radius_m, config, reference, scene.tracking
    )


def _velocity_command(command: PlanarCommand) -> VelocityCommand:
    return VelocityCommand(command.vx_mps, command.vy_mps, command.yaw_rate_radps)


def _walk(scene: RunScene, guidance: Guidance, library: GaitLibrary):
    """Run the closed loop; returns the run, the commands and the scene-frame offset (m)."""
    start_xy = np.asarray(scene.truth.start, dtype=float)
    first = guidance.command(start_xy, 0.0)
    gait = library.gait(first.vx_mps)
    offset = start_xy - gait.q[0][4:6]  # simulation world -> scene frame
    commands = LiveSchedule(
        _velocity_command(guidance.command(start_xy, pelvis_yaw_rad(gait.q[0])))
    )

    def on_sample(t: float, q: np.ndarray) -> bool:
        position = q[4:6] + offset
        if guidance.reached(position):
            return True
        commands.set(t, _velocity_command(guidance.command(position, pelvis_yaw_rad(q))))
        return False

    config = RunConfig(duration_s=scene.timeout_s)
    with simulated_time_bar(scene.timeout_s, "walking") as bar:
        result = run_walking(library, commands, gait, config, on_sample=on_sample,
                             progress=lambda t: bar.update(t - bar.n))  # fmt: skip
    return result, commands, offset, config


def _score(scene: RunScene, result: RunResult, path_m: np.ndarray) -> dict:
    """Reached, fell, clearance and the failure reason (JSON-able)."""
    truth = scene.truth
    tolerance = scene.guidance.goal_tolerance_m
    distances = np.linalg.norm(path_m - np.asarray(truth.goal), axis=1)
    reached = bool(distances[-1] <= tolerance) and not result.fell
    per_obstacle = [min_clearance_m(path_m, np.array([o]), truth.robot_radius_m)
                    for o in truth.obstacles]  # fmt: skip
    clearance = float(min(per_obstacle))
    nearest = int(np.argmin(per_obstacle))
    reasons = []
    if result.fell:
        x, y = path_m[-1]
        reasons.append(f"fell at {result.fall_time_s:.2f} s at ({x:.2f}, {y:.2f}) m")
    elif not reached:
        reasons.append(f"timed out {distances[-1]:.2f} m from the goal")
    if clearance <= 0.0:
        reasons.append(f"touched obstacle {nearest} (clearance {clearance:.3f} m)")
    return {
        "success": reached and clearance > 0.0,
        "reached": reached,
        "fell": result.fell,
        "fall_time_s": result.fall_time_s,
        "min_clearance_m": clearance,
        "nearest_obstacle": nearest,
        "clearance_per_obstacle_m": per_obstacle,
        "time_s": float(result.times_s[-1]),
        "final_distance_m": float(distances[-1]),
        "final_position_m": [float(c) for c in path_m[-1]],
        "goal_tolerance_m": tolerance,
        "failure": "; ".join(reasons) or None,
    }


def _detections(scene: RunScene, detected: list[DetectedObstacle]) -> dict:
    """Each detection with its errors against the matched true obstacle (JSON-able)."""
    truth = np.asarray(scene.truth.obstacles, dtype=float)
    pairs = dict(match_detections(detected, scene.truth.obstacles, match_radius_m=MATCH_RADIUS_M))
    rows = []
    for index, found in enumerate(detected):
        row = {
            "x_m": found.x_m,
            "y_m": found.y_m,
            "radius_m": found.radius_m,
            "truth_index": pairs.get(index),
            "centre_error_m": None,
            "radius_error_m": None,
        }
        if index in pairs:
            real = truth[pairs[index]]
            row["centre_error_m"] = float(math.hypot(found.x_m - real[0], found.y_m - real[1]))
            row["radius_error_m"] = float(abs(found.radius_m - real[2]))
        rows.append(row)
    missed = sorted(set(range(len(truth))) - set(pairs.values()))
    return {"obstacles": rows, "missed_truth": missed,
            "false_positives": len(detected) - len(pairs)}  # fmt: skip


def _reference(guidance: Guidance, scene: RunScene) -> np.ndarray | None:
    """The tracked reference path sampled for the plot (K, 2), metres; None for ``apf``."""
    if guidance.reference is None:
        return None
    x = np.linspace(scene.truth.start[0], scene.truth.goal[0], 400)
    return np.column_stack((x, [guidance.reference.reference_y_m(v) for v in x]))


def main(argv: list[str] | None = None) -> None:
    args = _parser().parse_args(argv)
    try:
        scene = load_run_scene(args.scene)
        detected = _detect(scene)
        planning = _planning_scene(scene, detected)
    except PlanningInputError as e:  # NoPathError included
        fail(str(e))
    try:
        library = GaitLibrary.load_walkable(args.library)
    except LibraryUnusableError as e:
        fail(str(e))
    try:
        guidance = _guidance(scene, planning, library)
    except PlanningInputError as e:
        fail(str(e))
    prepare_outputs(files=[args.record], folders=[args.plots])
    result, commands, offset, config = _walk(scene, guidance, library)

    positions = result.positions.copy()
    positions[4:6] += offset[:, None]
    path_m = positions[4:6].T
    summary = {"scene": str(scene.path), "law": scene.law, **_score(scene, result, path_m)}
    summary["steps"] = result.steps
    summary["detected"] = _detections(scene, detected)
    summary["walking"] = result.summary()
    files = {}
    if args.record is not None:
        cylinders = [(x, y, r, OBSTACLE_HEIGHT_M) for x, y, r in scene.truth.obstacles]
        html = replay_html(
            result.times_s,
            positions,
            variant=config.simulation.variant,
            arrows_W=command_arrows_W(commands, result.times_s, result.positions),
            cylinders_W=cylinders,
        )
        files["replay"] = str(atomic_write_text(args.record, html))
    if args.plots is not None:
        sampled = [commands.at(float(t)) for t in result.times_s]
        written = write_run_plots(
            args.plots,
            truth=scene.truth,
            detected_m=obstacle_array(detected),
            path_m=path_m,
            times_s=result.times_s,
            commands_mps=np.array([(c.vx_mps, c.vy_mps) for c in sampled]),
            goal_tolerance_m=scene.guidance.goal_tolerance_m,
            reference_m=_reference(guidance, scene),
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
