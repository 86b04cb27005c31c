"""Score the planners on the same seeded random scenes against the exact shortest path.

Planners (:data:`PLANNERS`), all on the same scenes:

* ``apf``: plain artificial potential field (:func:`planning.paths.apf.plan_apf`);
* ``apf_escape``: APF with boundary-following escape from local minima;
* ``apf_escape_shortcut``: the ``apf_escape`` path shortened by straight shortcuts that keep a
  gap of ``shortcut_gap_m`` (:func:`planning.paths.path_geometry.shortcut_path`);
* ``astar``: 8-connected A* on the inflated occupancy grid, unsmoothed;
* ``theta_star``: Lazy Theta* on the same grid with exact line of sight.

The yardstick of every length is the exact shortest path around the inflated circles
(:func:`planning.paths.shortest_path.shortest_path`), so a ratio is >= 1 for any collision-free
path. A scene that the exact planner proves unreachable (the inflated discs separate the goal
from the start) cannot be solved by any planner; it is replaced by the next draw and the
replacements are counted in the summary. Every other failure is kept. A successful path is
closed to the exact goal by a straight segment (APF stops within its goal tolerance), so
every planner is measured from the start to the same goal.

Metrics per planner (world frame, metres; a failed scene has a length ratio of infinity):

* ``success_rate`` and ``failures``: over all scenes; ``statuses``: end status counts;
* ``mean_length_ratio`` and ``median_length_ratio``: over all scenes, failures as infinity
  (``None`` when infinite);
* ``mean_length_ratio_common``: over the scenes that every planner solved (their number is
  the summary's ``common_scenes``);
* ``mean_length_ratio_successes`` and ``max_length_ratio_successes``: over the planner's own
  successes;
* ``mean_time_s``: mean wall-clock planning time over all scenes (seconds);
* ``min_clearance_m``: smallest gap between robot disc and obstacle over all successful paths
  (exact along segments); ``mean_min_clearance_m``: mean of the per-path minima;
* ``mean_turning_rad``: mean total absolute heading change of successful paths (radians).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections import Counter
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from planning.errors import NoPathError, PlanningInputError
from planning.paths.apf import ApfConfig, ApfStatus, EscapeConfig, plan_apf
from planning.paths.astar import AstarConfig, plan_astar
from planning.paths.path_geometry import (
    min_clearance_m,
    path_length_m,
    shortcut_path,
    total_turning_rad,
)
from planning.paths.scene import Scene
from planning.paths.scene_generation import RandomSceneConfig, random_scene
from planning.paths.shortest_path import ExactPath, ExactPathConfig, shortest_path
from planning.paths.theta_star import plan_theta_star

PLANNERS = ("apf", "apf_escape", "apf_escape_shortcut", "astar", "theta_star")
REACHED = ApfStatus.REACHED.value
NO_PATH = "no_path"
"""Status of a grid planner that found the goal unreachable on its grid."""
ENDPOINT_CELL_BLOCKED = "endpoint_cell_blocked"
"""Status of a grid planner whose start or goal cell overlaps an inflated obstacle."""


@dataclass(frozen=True)
class ComparisonConfig:
    """Planner and scene parameters of a comparison.

    Attributes:
        apf: Potential field parameters shared by the APF variants.
        escape: Escape parameters of ``apf_escape`` and ``apf_escape_shortcut``.
        shortcut_gap_m: Gap to the obstacles kept by the shortcuts of
            ``apf_escape_shortcut`` (m).
        astar: Grid of ``astar`` and ``theta_star``.
        exact: Settings of the exact shortest path (the yardstick).
        scenes: Random scene distribution.
        max_draws_per_scene: Give up after this many provably unsolvable draws in a row.
    """

    apf: ApfConfig = field(default_factory=ApfConfig)
    escape: EscapeConfig = field(default_factory=EscapeConfig)
    shortcut_gap_m: float = 0.1
    astar: AstarConfig = field(default_factory=AstarConfig)
    exact: ExactPathConfig = field(default_factory=ExactPathConfig)
    scenes: RandomSceneConfig = field(default_factory=RandomSceneConfig)
    max_draws_per_scene: int = 100

    def __post_init__(self) -> None:
        if not (math.isfinite(self.shortcut_gap_m) and self.shortcut_gap_m >= 0.0):
            raise PlanningInputError(f"shortcut_gap_m must be >= 0, got {self.shortcut_gap_m}")
        if self.max_draws_per_scene < 1:
            raise PlanningInputError(
                f"max_draws_per_scene must be >= 1, got {self.max_draws_per_scene}"
            )


@dataclass(frozen=True)
class PlannerRun:
    """One planner on one scene.

    Attributes:
        success: True if the goal was reached.
        status: End status (``"reached"``, ``"local_minimum"``, ``"no_path"``, ...).
        path_m: Path, shape (N, 2), metres (only the start when a grid planner failed).
        time_s: Wall-clock planning time (s).
        length_m: Path length (m); infinity on failure.
        length_ratio: ``length_m`` over the exact shortest length; infinity on failure.
        min_clearance_m: Smallest robot-obstacle gap along the path (m).
        turning_rad: Total absolute heading change (rad).
    """

    success: bool
    status: str
    path_m: np.ndarray
    time_s: float
    length_m: float
    length_ratio: float
    min_clearance_m: float
    turning_rad: float


@dataclass(frozen=True)
class SceneRuns:
    """All planners on one scene.

    Attributes:
        scene: The scene.
        exact: Its exact shortest path (the yardstick).
        exact_time_s: Wall-clock time of the exact planner (s).
        runs: Planner name -> its run.
        unsolvable_draws: Provably unsolvable draws replaced by this scene.
    """

    scene: Scene
    exact: ExactPath
    exact_time_s: float
    runs: dict[str, PlannerRun]
    unsolvable_draws: int = 0


def iter_scene_runs(
    count: int, *, seed: int, config: ComparisonConfig | None = None
) -> Iterator[SceneRuns]:
    """Lazily run every planner on ``count`` random scenes that have a path (checked eagerly).

    Args:
        count: Number of scenes (>= 1).
        seed: Seed of the scene generator (>= 0); equal seeds give equal scenes.
        config: Comparison parameters; defaults to ``ComparisonConfig()``.

    Raises:
        PlanningInputError: If ``count`` < 1, ``seed`` < 0, or ``max_draws_per_scene`` draws in
            a row are all provably unsolvable.
    """
    if count < 1:
        raise PlanningInputError(f"the scene count must be >= 1, got {count}")
    if seed < 0:
        raise PlanningInputError(f"the seed must be >= 0, got {seed}")
    config = config or ComparisonConfig()
    rng = np.random.default_rng(seed)
    return (_solvable_scene_runs(rng, config) for _ in range(count))


def summarize(scene_runs: Sequence[SceneRuns]) -> dict[str, Any]:
    """Aggregate metrics per planner (see the module docstring), JSON-serialisable."""
    common = [item for item in scene_runs if all(run.success for run in item.runs.values())]
    planners: dict[str, Any] = {}
    for name in PLANNERS:
        runs = [item.runs[name] for item in scene_runs]
        wins = [run for run in runs if run.success]
        ratios = [run.length_ratio for run in runs]
        clearances = [run.min_clearance_m for run in wins]
        planners[name] = {
            "success_rate": len(wins) / len(runs),
            "failures": len(runs) - len(wins),
            "mean_length_ratio": _finite(float(np.mean(ratios))),
            "median_length_ratio": _finite(float(np.median(ratios))),
            "mean_length_ratio_common": _mean([item.runs[name].length_ratio for item in common]),
            "mean_length_ratio_successes": _mean([run.length_ratio for run in wins]),
            "max_length_ratio_successes": max((run.length_ratio for run in wins), default=None),
            "mean_time_s": _mean([run.time_s for run in runs]),
            "min_clearance_m": min(clearances) if clearances else None,
            "mean_min_clearance_m": _mean(clearances),
            "mean_turning_rad": _mean([run.turning_rad for run in wins]),
            "statuses": dict(sorted(Counter(run.status for run in runs).items())),
        }
    return {
        "scenes": len(scene_runs),
        "yardstick": "exact shortest path around the inflated circles (tangent visibility graph)",
        "unsolvable_draws_replaced": sum(item.unsolvable_draws for item in scene_runs),
        "exact_outside_bounds": sum(not item.exact.within_bounds for item in scene_runs),
        "common_scenes": len(common),
        "exact": {
            "mean_length_m": _mean([item.exact.length_m for item in scene_runs]),
            "mean_time_s": _mean([item.exact_time_s for item in scene_runs]),
        },
        "planners": planners,
    }


def example_indices(scene_runs: Sequence[SceneRuns], count: int = 6) -> list[int]:
    """Indices of scenes to show: up to half where plain APF failed, the rest in order."""
    failed = [i for i, item in enumerate(scene_runs) if not item.runs["apf"].success]
    chosen = failed[: count // 2]
    chosen += [i for i in range(len(scene_runs)) if i not in chosen][: count - len(chosen)]
    return sorted(chosen)


def run_planners(scene: Scene, config: ComparisonConfig | None = None) -> SceneRuns:
    """Run the exact planner and every planner of :data:`PLANNERS` on ``scene``, timing each.

    Raises:
        NoPathError: If the exact planner proves the goal unreachable.
    """
    config = config or ComparisonConfig()
    exact, exact_time = _timed(shortest_path, scene, config=config.exact)
    plain, plain_time = _timed(plan_apf, scene, config=config.apf)
    begin = time.perf_counter()
    escape = plan_apf(scene, config=config.apf, escape=config.escape)
    escape_time = time.perf_counter() - begin
    shortened = shortcut_path(
        escape.path_m, scene.obstacle_array, scene.robot_radius_m, min_gap_m=config.shortcut_gap_m
    )
    shortcut_time = time.perf_counter() - begin
    astar, astar_status, astar_time = _grid_plan(plan_astar, scene, config.astar)
    theta, theta_status, theta_time = _grid_plan(plan_theta_star, scene, config.astar)
    runs = {
        "apf": (plain.path_m, plain.status.value, plain_time),
        "apf_escape": (escape.path_m, escape.status.value, escape_time),
        "apf_escape_shortcut": (shortened, escape.status.value, shortcut_time),
        "astar": (astar, astar_status, astar_time),
        "theta_star": (theta, theta_status, theta_time),
    }
    return SceneRuns(
        scene=scene,
        exact=exact,
        exact_time_s=exact_time,
        runs={name: _run(scene, exact, *run) for name, run in runs.items()},
    )


def _grid_plan(
    plan: Callable[..., Any], scene: Scene, config: AstarConfig
) -> tuple[np.ndarray, str, float]:
    """Path, status and time of a grid planner; a failure is a status, not an exception."""
    begin = time.perf_counter()
    try:
        path, status = plan(scene, config=config).path_m, REACHED
    except NoPathError:
        path, status = np.array([scene.start]), NO_PATH
    except PlanningInputError:
        path, status = np.array([scene.start]), ENDPOINT_CELL_BLOCKED
    return path, status, time.perf_counter() - begin


def _solvable_scene_runs(rng: np.random.Generator, config: ComparisonConfig) -> SceneRuns:
    for draws in range(config.max_draws_per_scene):
        try:
            runs = run_planners(random_scene(rng, config.scenes), config)
        except NoPathError:
            continue
        return dataclasses.replace(runs, unsolvable_draws=draws)
    raise PlanningInputError(
        f"{config.max_draws_per_scene} draws in a row had no path from start to goal; "
        "check the scene parameters"
    )


def _timed(plan: Callable[..., Any], *args: Any, **kwargs: Any) -> tuple[Any, float]:
    begin = time.perf_counter()
    result = plan(*args, **kwargs)
    return result, time.perf_counter() - begin


def _run(
    scene: Scene, exact: ExactPath, path: np.ndarray, status: str, time_s: float
) -> PlannerRun:
    success = status == REACHED
    goal = np.asarray(scene.goal, dtype=float)
    if success and not np.array_equal(path[-1], goal):
        path = np.vstack((path, goal))
    length_m = path_length_m(path) if success else math.inf
    return PlannerRun(
        success=success,
        status=status,
        path_m=path,
        time_s=time_s,
        length_m=length_m,
        length_ratio=length_m / exact.length_m,
        min_clearance_m=min_clearance_m(path, scene.obstacle_array, scene.robot_radius_m),
        turning_rad=total_turning_rad(path),
    )


def _finite(value: float) -> float | None:
    return value if math.isfinite(value) else None


def _mean(values: Sequence[float]) -> float | None:
    return float(np.mean(values)) if values else None
