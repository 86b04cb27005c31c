"""Run plain APF, APF with escape and A* on the same seeded random scenes and score them.

Metrics per planner (paths in the world frame, metres):

* ``success_rate``: fraction of scenes where the planner reached the goal;
* ``mean_length_ratio``: mean of path length / A* path length over the planner's successes;
* ``mean_time_s``: mean wall-clock planning time over all scenes (seconds);
* ``min_clearance_m``: smallest gap between robot disc and obstacle over all successful paths
  (exact along segments); ``mean_min_clearance_m``: mean of the per-path minima;
* ``mean_turning_rad``: mean total absolute heading change of successful paths (radians).

Only scenes that A* solves are kept: an unsolvable draw is replaced by the next draw.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from planning.apf import ApfConfig, ApfStatus, EscapeConfig, plan_apf
from planning.astar import AstarConfig, plan_astar
from planning.errors import NoPathError, PlanningInputError
from planning.path_geometry import min_clearance_m, path_length_m, total_turning_rad
from planning.scene import Scene
from planning.scene_generation import RandomSceneConfig, random_scene

PLANNERS = ("apf", "apf_escape", "astar")
_REACHED = ApfStatus.REACHED.value


@dataclass(frozen=True)
class ComparisonConfig:
    """Planner and scene parameters of a comparison.

    Attributes:
        apf: Potential field parameters shared by both APF variants.
        escape: Escape parameters of ``apf_escape``.
        astar: Grid parameters of ``astar``.
        scenes: Random scene distribution.
        max_draws_per_scene: Give up after this many unsolvable draws in a row.
    """

    apf: ApfConfig = field(default_factory=ApfConfig)
    escape: EscapeConfig = field(default_factory=EscapeConfig)
    astar: AstarConfig = field(default_factory=AstarConfig)
    scenes: RandomSceneConfig = field(default_factory=RandomSceneConfig)
    max_draws_per_scene: int = 100


@dataclass(frozen=True)
class PlannerRun:
    """One planner on one scene.

    Attributes:
        success: True if the goal was reached.
        status: End status (``"reached"``, ``"local_minimum"``, ...).
        path_m: Path, shape (N, 2), metres.
        time_s: Wall-clock planning time (s).
        length_m: Path length (m).
        min_clearance_m: Smallest robot-obstacle gap along the path (m).
        turning_rad: Total absolute heading change (rad).
    """

    success: bool
    status: str
    path_m: np.ndarray
    time_s: float
    length_m: float
    min_clearance_m: float
    turning_rad: float


@dataclass(frozen=True)
class SceneRuns:
    """All planners on one scene."""

    scene: Scene
    runs: dict[str, PlannerRun]


def iter_scene_runs(
    count: int, *, seed: int, config: ComparisonConfig | None = None
) -> Iterator[SceneRuns]:
    """Lazily run every planner on ``count`` solvable random scenes (checked eagerly).

    Args:
        count: Number of scenes (>= 1).
        seed: Seed of the scene generator; equal seeds give equal scenes.
        config: Comparison parameters; defaults to ``ComparisonConfig()``.

    Raises:
        PlanningInputError: If ``count`` < 1 or no solvable scene is drawn in
            ``max_draws_per_scene`` draws.
    """
    if count < 1:
        raise PlanningInputError(f"the scene count must be >= 1, got {count}")
    config = config or ComparisonConfig()
    rng = np.random.default_rng(seed)
    return (_solvable_scene_runs(rng, config) for _ in range(count))


def summarize(scene_runs: Sequence[SceneRuns]) -> dict[str, Any]:
    """Aggregate metrics per planner (see the module docstring), JSON-serialisable."""
    planners: dict[str, Any] = {}
    for name in PLANNERS:
        runs = [item.runs[name] for item in scene_runs]
        wins = [(item.runs[name], item.runs["astar"]) for item in scene_runs]
        wins = [(run, ref) for run, ref in wins if run.success]
        clearances = [run.min_clearance_m for run, _ in wins]
        planners[name] = {
            "success_rate": len(wins) / len(runs),
            "mean_length_ratio": _mean([run.length_m / ref.length_m for run, ref in wins]),
            "mean_time_s": _mean([run.time_s for run in runs]),
            "min_clearance_m": min(clearances) if clearances else None,
            "mean_min_clearance_m": _mean(clearances),
            "mean_turning_rad": _mean([run.turning_rad for run, _ in wins]),
            "statuses": dict(sorted(Counter(run.status for run in runs).items())),
        }
    return {"scenes": len(scene_runs), "planners": planners}


def example_indices(scene_runs: Sequence[SceneRuns], count: int = 6) -> list[int]:
    """Indices of scenes to show: up to half where plain APF failed, the rest in order."""
    failed = [i for i, item in enumerate(scene_runs) if not item.runs["apf"].success]
    chosen = failed[: count // 2]
    chosen += [i for i in range(len(scene_runs)) if i not in chosen][: count - len(chosen)]
    return sorted(chosen)


def run_planners(scene: Scene, config: ComparisonConfig | None = None) -> SceneRuns:
    """Run every planner of :data:`PLANNERS` on ``scene``, timing each.

    Raises:
        NoPathError: If A* finds the goal unreachable.
    """
    config = config or ComparisonConfig()
    astar, astar_time = _timed(plan_astar, scene, config=config.astar)
    plain, plain_time = _timed(plan_apf, scene, config=config.apf)
    escape, escape_time = _timed(plan_apf, scene, config=config.apf, escape=config.escape)
    return SceneRuns(
        scene=scene,
        runs={
            "apf": _run(scene, plain.path_m, plain.status.value, plain_time),
            "apf_escape": _run(scene, escape.path_m, escape.status.value, escape_time),
            "astar": _run(scene, astar.path_m, _REACHED, astar_time),
        },
    )


def _solvable_scene_runs(rng: np.random.Generator, config: ComparisonConfig) -> SceneRuns:
    for _ in range(config.max_draws_per_scene):
        try:
            return run_planners(random_scene(rng, config.scenes), config)
        except NoPathError:
            continue
    raise PlanningInputError(
        f"no solvable scene in {config.max_draws_per_scene} draws; check the scene parameters"
    )


def _timed(plan: Callable[..., Any], *args: Any, **kwargs: Any) -> tuple[Any, float]:
    begin = time.perf_counter()
    result = plan(*args, **kwargs)
    return result, time.perf_counter() - begin


def _run(scene: Scene, path: np.ndarray, status: str, time_s: float) -> PlannerRun:
    return PlannerRun(
        success=status == _REACHED,
        status=status,
        path_m=path,
        time_s=time_s,
        length_m=path_length_m(path),
        min_clearance_m=min_clearance_m(path, scene.obstacle_array, scene.robot_radius_m),
        turning_rad=total_turning_rad(path),
    )


def _mean(values: Sequence[float]) -> float | None:
    return float(np.mean(values)) if values else None
