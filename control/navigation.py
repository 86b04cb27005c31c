"""Walking to a goal around obstacles seen in an overhead image: the closed-loop pipeline.

Overhead image -> obstacle detection (:mod:`planning.perception.obstacle_detection`) -> planning
scene (checked reachable by A*) -> guidance law (:mod:`planning.navigation.guidance`: reactive APF,
tracking of the APF planner's path, the paper's slalom, or following the shortest path that keeps a
margin from the detected obstacles, :mod:`planning.paths.margin_plan`) -> velocity commands at
every 20 ms sample of the closed-loop walk (:func:`control.run.run_walking`, the library
controller). The ground-truth obstacles only score the run: the clearance is the smallest gap
between the pelvis disc (the scene's robot radius) and any true obstacle along the walked path.

The scene frame is the simulation's world frame shifted so that the pelvis starts at the
scene's start; the robot starts on the library gait nearest the first command, facing +x.
The guidance reads the state estimate, as the controller does (:class:`GuidanceCommands`).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, LeafSystem

from cassie_model.coordinates import pelvis_yaw_rad
from common.velocity_command import VelocityCommand
from control.run import RunConfig, RunResult, run_walking
from gaitlib.core.library import GaitLibrary
from planning.errors import PlanningInputError
from planning.navigation.guidance import (
    ArcLengthPath,
    Guidance,
    PathReference,
    SlalomCourse,
)
from planning.navigation.run_scene import RunScene
from planning.paths.apf import EscapeConfig, plan_apf
from planning.paths.astar import plan_astar
from planning.paths.margin_plan import plan_with_margin
from planning.paths.path_geometry import min_clearance_m
from planning.paths.scene import Scene
from planning.perception.detection_evaluation import match_detections
from planning.perception.obstacle_detection import DetectedObstacle, detect_obstacles, load_image

MATCH_RADIUS_M = 0.2
"""A detection farther than this from every true obstacle is a false positive (m)."""


def detect_scene_obstacles(scene: RunScene) -> list[DetectedObstacle]:
    """Obstacles found in the scene's image; no obstacle at all is bad input."""
    found = detect_obstacles(load_image(scene.image_path), scene.calibration, scene.detection)
    if not found:
        raise PlanningInputError(
            f"no obstacles detected in {scene.image_path} (the scene lists "
            f"{len(scene.truth.obstacles)}): nothing to plan around"
        )
    return found


def planning_scene(scene: RunScene, detected: list[DetectedObstacle]) -> Scene:
    """The scene with the detected obstacles, its goal checked reachable (A*).

    Raises:
        PlanningInputError: Start or goal inside a detected obstacle, or an unreachable goal
            (``NoPathError``).
    """
    planning = scene.planning_scene(detected)
    plan_astar(planning)
    return planning


def scene_guidance(scene: RunScene, planning: Scene, library: GaitLibrary) -> tuple[Guidance, dict]:
    """The scene's law on the detected obstacles, its vx range narrowed to the library's.

    Returns:
        The guidance and a JSON-able report of its plan: for ``margin_path`` the margin kept,
        the larger margins refused (with their reasons), the planned length and the planned
        clearance to the detected obstacles; empty for the other laws.

    Raises:
        PlanningInputError: A speed outside the library, a failed APF plan, no path with any
            of the margins, or detected poles that do not make a slalom.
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
    reference, path, report = None, None, {}
    if scene.law == "margin_path":
        plan = plan_with_margin(planning, scene.margin_plan)
        path = ArcLengthPath.from_path(plan.path_m)
        report = {
            "margin_m": plan.margin_m,
            "refused_margins": [{"margin_m": m, "reason": why} for m, why in plan.refused],
            "planned_length_m": plan.length_m,
            "planned_clearance_m": plan.clearance_m,
        }
    elif scene.law == "apf_plan":
        planned = plan_apf(planning, config=config.apf, escape=EscapeConfig())
        if not planned.success:
            raise PlanningInputError(
                f"the APF planner found no path to the goal ({planned.status.value})"
            )
        reference = PathReference.from_path(planned.path_m)
    elif scene.law == "slalom":
        reference = SlalomCourse.from_poles(
            obstacles, amplitude_m=scene.slalom.amplitude_m, first_side=scene.slalom.first_side
        )
    guidance = Guidance(
        planning.goal,
        obstacles,
        planning.robot_radius_m,
        config,
        reference,
        scene.tracking,
        path,
        scene.following,
    )
    return guidance, report


class GuidanceCommands(LeafSystem):
    """A guidance law as a Drake system: velocity commands from the estimated pelvis pose.

    Input port ``state_estimate``: ``[q; v]`` of the simulated plant. Output port
    ``velocity_command``: ``(vx m/s, vy m/s, yaw rate rad/s)``, heading frame, updated every
    ``period_s`` from the estimated pelvis position (in the scene frame: the simulation world
    shifted by ``offset_m``) and yaw. Once the estimate is within the goal tolerance the
    command is zero and :meth:`finished` is true.

    Args:
        guidance: the law with its scene.
        num_states: size of the state estimate (nq + nv).
        offset_m: scene frame minus simulation world frame (m, x and y).
        initial: the command before the first update.
        period_s: update period (s).
    """

    def __init__(
        self,
        guidance: Guidance,
        num_states: int,
        offset_m: np.ndarray,
        initial: VelocityCommand,
        period_s: float = 0.02,
    ) -> None:
        super().__init__()
        self.guidance = guidance
        self._offset_m = np.asarray(offset_m, dtype=float)
        self.DeclareVectorInputPort("state_estimate", num_states)
        self._command_index = self.DeclareDiscreteState(initial.as_array())
        self._reached_index = self.DeclareDiscreteState(1)
        self.DeclareStateOutputPort("velocity_command", self._command_index)
        self.DeclarePeriodicDiscreteUpdateEvent(period_s, 0.0, self._update)

    def _update(self, context: Context, state) -> None:
        q = self.get_input_port(0).Eval(context)
        position_m = q[4:6] + self._offset_m
        reached = self.guidance.reached(position_m)
        command = (
            VelocityCommand(0.0, 0.0, 0.0)
            if reached
            else self.guidance.command(position_m, pelvis_yaw_rad(q))
        )
        state.get_mutable_vector(self._command_index).SetFromVector(command.as_array())
        state.get_mutable_vector(self._reached_index).SetAtIndex(0, float(reached))

    def finished(self, context: Context) -> bool:
        """Whether the estimate reached the goal (at this system's context)."""
        return bool(context.get_discrete_state(self._reached_index).GetAtIndex(0) > 0.5)


def walk_scene(
    scene: RunScene,
    guidance: Guidance,
    library: GaitLibrary,
    progress: Callable[[float], None] | None = None,
) -> tuple[RunResult, np.ndarray, RunConfig]:
    """Run the closed loop from the scene's start until the goal, a fall or the timeout.

    Args:
        scene: the run scene.
        guidance: its guidance law on the detected obstacles.
        library: the gait library walked on.
        progress: called with the simulated time (s) about every sample.

    Returns:
        The run, the offset from the simulation world to the scene frame (m, x and y) and the
        run's configuration.
    """
    start_xy = np.asarray(scene.truth.start, dtype=float)
    gait = library.gait(guidance.command(start_xy, 0.0).vx_mps)
    offset = start_xy - gait.q[0][4:6]  # simulation world -> scene frame
    config = RunConfig(duration_s=scene.timeout_s)
    first = guidance.command(start_xy, pelvis_yaw_rad(gait.q[0]))

    def commands(plant: MultibodyPlant) -> GuidanceCommands:
        return GuidanceCommands(guidance, plant.num_multibody_states(), offset, first,
                                period_s=1.0 / config.sample_rate_hz)  # fmt: skip

    result = run_walking(library, commands, gait, config, progress=progress)
    return result, offset, config


def score_walk(scene: RunScene, result: RunResult, path_m: np.ndarray) -> dict:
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


def detection_report(scene: RunScene, detected: list[DetectedObstacle]) -> dict:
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


@dataclass
class Navigation:
    """A finished walk to a scene's goal.

    Attributes:
        detected: the obstacles found in the scene's image.
        guidance: the guidance law on them.
        result: the closed-loop run (simulation world frame; its ``commands`` are those the
            guidance issued).
        config: the run's configuration.
        positions: the run's positions with the pelvis x, y in the scene frame (nq, samples).
        path_m: the pelvis path in the scene frame (samples, 2), metres.
        summary: :func:`score_walk`'s figures, the steps, :func:`detection_report` and the
            run's own summary (JSON-able).
    """

    detected: list[DetectedObstacle]
    guidance: Guidance
    result: RunResult
    config: RunConfig
    positions: np.ndarray
    path_m: np.ndarray
    summary: dict

    @property
    def path_length_m(self) -> float:
        """Length of the walked pelvis path (m)."""
        return float(np.linalg.norm(np.diff(self.path_m, axis=0), axis=1).sum())


def navigate(
    scene: RunScene, library: GaitLibrary, progress: Callable[[float], None] | None = None
) -> Navigation:
    """Detect, plan, guide and walk one scene (module docstring).

    Raises:
        PlanningInputError: before any walking, for no detected obstacle, a start or goal in a
            detected obstacle, an unreachable goal, a speed outside the library, a failed APF
            plan, no path with any margin, or poles that make no slalom.
    """
    detected = detect_scene_obstacles(scene)
    planning = planning_scene(scene, detected)
    guidance, plan = scene_guidance(scene, planning, library)
    result, offset, config = walk_scene(scene, guidance, library, progress)
    positions = result.positions.copy()
    positions[4:6] += offset[:, None]
    path_m = positions[4:6].T
    summary = {"scene": str(scene.path), "law": scene.law, **score_walk(scene, result, path_m)}
    summary["plan"] = plan
    summary["steps"] = result.steps
    summary["detected"] = detection_report(scene, detected)
    summary["walking"] = result.summary()
    return Navigation(detected, guidance, result, config, positions, path_m, summary)
