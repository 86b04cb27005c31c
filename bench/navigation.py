"""Benchmark: the simulated Cassie walks through seeded random obstacle fields.

Run from the repository root::

    python -m bench.navigation [--fields 50] [--seed 0] [--obstacles 20] [--workers 2]
                               [--library DIR] [--out out/bench/navigation] [--json]

Each field is a run scene of :mod:`planning.navigation.run_scene` written to ``DIR/fields/``: start
(0, 0), goal (``FIELD_LENGTH_M``, 0), ``--obstacles`` discs (radius 0.1 to 0.25 m, at least
``MIN_GAP_M`` apart, edges clear of the start and goal by ``ENDPOINT_CLEARANCE_M``) scattered
between them, and an overhead image rendered from them
(:func:`planning.perception.obstacle_image.render_obstacle_image`: shadows, specks, tape, lighting
gradient, vignette, noise). The walk is the whole pipeline of :mod:`control.navigation`: detection
in the image, the shortest path that keeps a margin from the detected obstacles
(:mod:`planning.paths.margin_plan`, the largest of ``GUIDANCE["margins_m"]`` that leaves a path),
followed by arc length at up to ``SPEED_MPS`` (law ``margin_path`` of
:mod:`planning.navigation.guidance`) on the shipped gait library. A field whose true obstacles
leave no path inside the bounds (by the exact shortest path of :mod:`planning.paths.shortest_path`)
is drawn again; the count of those redraws is reported.

Per field: reached, fell, collided (clearance to a true obstacle <= 0), the smallest clearance,
the time, the walked path length (the pelvis path, its sway included) and the planned path
length over the true shortest path around the true obstacles inflated by the robot radius, the
margin the plan kept, detections missed and false. Prints a
table and the totals and writes ``DIR/navigation.json``; ``planning.run --scene
DIR/fields/field_NNN.yaml`` reruns one.
"""

from __future__ import annotations

import concurrent.futures
import json
import math
import multiprocessing
import platform
import time
from pathlib import Path

import numpy as np
import yaml
from tqdm import tqdm

from common.cli import OneLineParser, atomic_write_text, prepare_outputs
from control.navigation import navigate
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import add_library_argument
from planning.errors import NoPathError, PlanningInputError
from planning.navigation.run_scene import load_run_scene
from planning.paths.scene import Scene
from planning.paths.shortest_path import shortest_path
from planning.perception.calibration import PixelCalibration
from planning.perception.obstacle_image import ObstacleImageConfig, render_obstacle_image, write_png

FIELD_LENGTH_M = 10.0
"""Distance from the start to the goal (m)."""
FIELD_HALF_WIDTH_M = 2.5
"""Obstacles lie within this distance of the start-goal line (m)."""
RADIUS_RANGE_M = (0.1, 0.25)
"""Range of the obstacle radii (m)."""
MIN_GAP_M = 0.1
"""Smallest gap between two obstacle edges (m), so that they image as separate discs."""
ENDPOINT_CLEARANCE_M = 0.5
"""Smallest gap between an obstacle edge and the start or the goal (m)."""
SPEED_MPS = 0.3
"""Cruise speed (m/s), that of the shipped obstacle-field scene."""
METRES_PER_PIXEL = 0.015
"""Image scale (m/px)."""
MARGIN_M = 1.0
"""Free border of the image and the planning bounds around the field (m)."""
GUIDANCE = {
    "law": "margin_path",
    "min_forward_speed_mps": -0.25,
    "max_lateral_speed_mps": 0.2,
    "slow_down_radius_m": 1.0,
    "margins_m": [0.25, 0.2, 0.15, 0.1, 0.05],
    "cross_track_gain_per_s": 0.4,
    "preview_s": 0.0,
    "max_turn_rate_radps": 0.5,
    "correction_gain_m4_per_s": 0.0005,
    "correction_influence_m": 0.15,
}
"""The guidance of every field: follow the margin plan (a run-scene ``guidance`` mapping)."""
ROBOT_RADIUS_M = 0.25
"""Pelvis disc radius (m)."""


def draw_obstacles(rng: np.random.Generator, count: int) -> list[tuple[float, float, float]]:
    """``count`` discs (x, y, r) between the start and the goal (module docstring).

    Raises:
        RuntimeError: the discs do not fit after many tries.
    """
    start, goal = np.zeros(2), np.array([FIELD_LENGTH_M, 0.0])
    discs: list[tuple[float, float, float]] = []
    for _ in range(200 * count):
        if len(discs) == count:
            return discs
        r = float(rng.uniform(*RADIUS_RANGE_M))
        x = float(rng.uniform(0.0, FIELD_LENGTH_M))
        y = float(rng.uniform(-FIELD_HALF_WIDTH_M + r, FIELD_HALF_WIDTH_M - r))
        if min(math.dist((x, y), start), math.dist((x, y), goal)) < r + ENDPOINT_CLEARANCE_M:
            continue
        if all(math.dist((x, y), (a, b)) >= r + s + MIN_GAP_M for a, b, s in discs):
            discs.append((x, y, r))
    raise RuntimeError(f"{count} obstacles do not fit in the field")


def write_field(folder: Path, index: int, seed: int, count: int) -> tuple[Path, int]:
    """Draw field ``index`` (redrawing fields without a path), write its image and scene.

    Returns:
        The scene file and the number of fields drawn again because they had no path.
    """
    rng = np.random.default_rng([seed, index])
    bounds = (-MARGIN_M, FIELD_LENGTH_M + MARGIN_M,
              -FIELD_HALF_WIDTH_M - MARGIN_M, FIELD_HALF_WIDTH_M + MARGIN_M)  # fmt: skip
    redraws = 0
    while True:
        obstacles = draw_obstacles(rng, count)
        scene = Scene(start=(0.0, 0.0), goal=(FIELD_LENGTH_M, 0.0), obstacles=tuple(obstacles),
                      robot_radius_m=ROBOT_RADIUS_M, bounds=bounds)  # fmt: skip
        try:
            if shortest_path(scene).within_bounds:
                break
        except NoPathError:
            pass
        redraws += 1
    calibration = PixelCalibration(METRES_PER_PIXEL, (bounds[0], bounds[2]))
    width = math.ceil((bounds[1] - bounds[0]) / METRES_PER_PIXEL)
    height = math.ceil((bounds[3] - bounds[2]) / METRES_PER_PIXEL)
    config = ObstacleImageConfig(width_px=width, height_px=height)
    image = render_obstacle_image(obstacles, calibration, rng, config)
    name = f"field_{index:03d}"
    write_png(folder / f"{name}.png", image.image_bgr)
    document = {
        "description": f"bench.navigation field {index}, seed {seed}, {count} obstacles",
        "start": [0.0, 0.0],
        "goal": [FIELD_LENGTH_M, 0.0],
        "bounds": dict(zip(("x_min", "x_max", "y_min", "y_max"), bounds, strict=True)),
        "robot_radius_m": ROBOT_RADIUS_M,
        "image": {
            "file": f"{name}.png",
            "metres_per_pixel": METRES_PER_PIXEL,
            "origin_m": [bounds[0], bounds[2]],
        },  # fmt: skip
        "obstacles": [list(o) for o in obstacles],
        "speed_mps": SPEED_MPS,
        "timeout_s": 3.0 * FIELD_LENGTH_M / SPEED_MPS,
        "goal_tolerance_m": 0.3,
        "guidance": GUIDANCE,
    }
    path = atomic_write_text(folder / f"{name}.yaml", yaml.safe_dump(document, sort_keys=False))
    return path, redraws


def run_field(scene_file: Path, library_dir: Path) -> dict:
    """Walk one field; the figures as plain data (module docstring)."""
    scene = load_run_scene(scene_file)
    tic = time.perf_counter()
    try:
        outcome = navigate(scene, GaitLibrary.load_walkable(library_dir))
    except PlanningInputError as error:  # e.g. a detected obstacle on the start: a failure
        return {"scene": str(scene_file), "success": False, "reached": False, "fell": False,
                "collided": False, "failure": f"not walked: {error}"}  # fmt: skip
    summary = outcome.summary
    shortest = shortest_path(scene.truth)
    return {
        "scene": str(scene_file),
        **{
            k: summary[k]
            for k in ("success", "reached", "fell", "min_clearance_m", "time_s", "failure")
        },  # fmt: skip
        "collided": summary["min_clearance_m"] <= 0.0,
        "margin_m": summary["plan"]["margin_m"],
        "path_length_m": outcome.path_length_m,
        "shortest_length_m": shortest.length_m,
        "length_ratio": outcome.path_length_m / shortest.length_m,
        "planned_length_ratio": summary["plan"]["planned_length_m"] / shortest.length_m,
        "missed_detections": len(summary["detected"]["missed_truth"]),
        "false_detections": summary["detected"]["false_positives"],
        "real_time_factor": summary["walking"]["real_time_factor"],
        "wall_s": time.perf_counter() - tic,
    }


def _totals(rows: list[dict]) -> dict:
    walked = [r for r in rows if "time_s" in r]
    reached = [r for r in walked if r["reached"]]

    def mean(key: str, among: list[dict]) -> float | None:
        return float(np.mean([r[key] for r in among])) if among else None

    return {
        "fields": len(rows),
        "success": sum(r["success"] for r in rows),
        "reached": len(reached),
        "falls": sum(r["fell"] for r in rows),
        "collisions": sum(r["collided"] for r in rows),
        "not_walked": len(rows) - len(walked),
        "min_clearance_m": min((r["min_clearance_m"] for r in walked), default=None),
        "mean_min_clearance_m": mean("min_clearance_m", walked),
        "mean_time_s": mean("time_s", reached),
        "mean_length_ratio": mean("length_ratio", reached),
        "max_length_ratio": max((r["length_ratio"] for r in reached), default=None),
        "mean_planned_length_ratio": mean("planned_length_ratio", walked),
        "margins_m": {
            str(m): sum(r.get("margin_m") == m for r in rows) for m in GUIDANCE["margins_m"]
        },  # fmt: skip
        "missed_detections": sum(r.get("missed_detections", 0) for r in rows),
        "false_detections": sum(r.get("false_detections", 0) for r in rows),
    }


def main(argv: list[str] | None = None) -> int:
    parser = OneLineParser(prog="python -m bench.navigation", description=__doc__.splitlines()[0])
    parser.add_argument("--fields", type=int, default=50, help="number of fields (default 50)")
    parser.add_argument("--seed", type=int, default=0, help="field seed (default 0)")
    parser.add_argument("--obstacles", type=int, default=20, help="obstacles per field (20)")
    parser.add_argument("--workers", type=int, default=2, help="parallel walks (default 2)")
    add_library_argument(parser)
    parser.add_argument("--out", type=Path, default=Path("out/bench/navigation"))
    parser.add_argument("--json", action="store_true", help="print the totals as JSON")
    args = parser.parse_args(argv)
    for name in ("fields", "obstacles", "workers"):
        if getattr(args, name) < 1:
            parser.error(f"--{name} must be at least 1, got {getattr(args, name)}")
    if args.seed < 0:
        parser.error(f"--seed must be non-negative, got {args.seed}")
    prepare_outputs(folders=[args.out / "fields"])
    fields = [write_field(args.out / "fields", k, args.seed, args.obstacles)
              for k in range(args.fields)]  # fmt: skip
    rows: list[dict] = [{}] * len(fields)
    context = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(args.workers, mp_context=context) as pool:
        futures = {pool.submit(run_field, path, args.library): k
                   for k, (path, _) in enumerate(fields)}  # fmt: skip
        for future in tqdm(concurrent.futures.as_completed(futures), total=len(futures),
                           desc="fields", disable=None):  # fmt: skip
            k = futures[future]
            rows[k] = {"field": k, "redraws": fields[k][1], **future.result()}
    totals = _totals(rows)
    report = {
        "machine": {"cpu": platform.processor() or platform.machine(),
                    "python": platform.python_version()},
        "seed": args.seed, "obstacles": args.obstacles, "speed_mps": SPEED_MPS,
        "redraws": sum(r["redraws"] for r in rows), "totals": totals, "rows": rows,
    }  # fmt: skip
    atomic_write_text(args.out / "navigation.json", json.dumps(report, indent=2))
    if args.json:
        print(json.dumps(totals, indent=2))
        return 0
    print("| field | reached | fell | min clearance (m) | time (s) | length / shortest | "
          "margin (m) | missed / false detections | failure |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        if "time_s" not in r:
            print(f"| {r['field']} | no | no | - | - | - | - | - | {r['failure']} |")
            continue
        print(f"| {r['field']} | {'yes' if r['reached'] else 'no'} | "
              f"{'yes' if r['fell'] else 'no'} | {r['min_clearance_m']:.3f} | {r['time_s']:.1f} | "
              f"{r['length_ratio']:.3f} | {r['margin_m']:.2f} | {r['missed_detections']} / "
              f"{r['false_detections']} | {r['failure'] or ''} |")  # fmt: skip
    print(json.dumps(totals))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
