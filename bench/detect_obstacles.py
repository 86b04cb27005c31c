"""Benchmark: obstacle detection on generated or Drake-rendered overhead images.

Run from the repository root::

    python -m bench.detect_obstacles [--images 100] [--seed 0] [--source generated|drake]
                                     [--out out/bench]

``--source generated`` (default): :func:`planning.obstacle_image.generate_obstacle_image`
(soft shadows, lighting gradient, vignette, noise, specks, tape). ``--source drake``:
:func:`planning.scene_render.render_scene` of seeded 12 m x 3 m scenes of 0 to 6 poles,
radius 0.1 to 0.3 m, pole height 0.5 to 1.5 m, 0.008 to 0.014 m/px, camera 500 m up.
Each image goes through a PNG file on disk (image -> PNG -> ``load_image`` -> detector).
Prints the maximum and mean centre and radius errors, false positives and false negatives, and
the mean times per image, and writes them to ``DIR/detect_obstacles.json`` (``--source drake``:
``DIR/detect_obstacles_drake.json``).
"""

from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from cassie_model.cli import OneLineParser, atomic_write_text
from planning.detection_evaluation import score_detections
from planning.obstacle_detection import detect_obstacles, load_image
from planning.obstacle_image import ObstacleImage, generate_obstacle_image, write_png

MATCH_RADIUS_M = 0.1
DRAKE_BOUNDS = (0.0, 12.0, -1.5, 1.5)


def drake_image(rng: np.random.Generator) -> ObstacleImage:
    """A Drake render of a seeded scene (see the module docstring)."""
    from planning.scene_render import OverheadCamera, random_obstacles, render_scene

    obstacles = random_obstacles(rng, DRAKE_BOUNDS, count_range=(0, 6), radius_range_m=(0.1, 0.3))
    camera = OverheadCamera(metres_per_pixel=float(rng.uniform(0.008, 0.014)))
    pole_height_m = float(rng.uniform(0.5, 1.5))
    return render_scene(obstacles, DRAKE_BOUNDS, pole_height_m=pole_height_m, camera=camera)


def main(argv: list[str] | None = None) -> int:
    parser = OneLineParser(
        prog="python -m bench.detect_obstacles", description=__doc__.splitlines()[0]
    )
    parser.add_argument("--images", type=int, default=100, help="number of images (100)")
    parser.add_argument("--seed", type=int, default=0, help="generator seed (0)")
    parser.add_argument(
        "--source",
        choices=("generated", "drake"),
        default="generated",
        help="generated images or Drake renders (generated)",
    )
    parser.add_argument("--out", type=Path, default=Path("out/bench"), help="output directory")
    args = parser.parse_args(argv)
    if args.images < 1:
        parser.error(f"--images must be >= 1, got {args.images}")
    rng = np.random.default_rng(args.seed)
    centre_errors, radius_errors = [], []
    false_positives = false_negatives = obstacles = empty_images = 0
    detect_time_s = make_time_s = 0.0
    make_image = drake_image if args.source == "drake" else generate_obstacle_image
    with tempfile.TemporaryDirectory() as folder:
        for index in tqdm(range(args.images), desc="images", file=sys.stderr):
            begin = time.perf_counter()
            generated = make_image(rng)
            make_time_s += time.perf_counter() - begin
            path = write_png(Path(folder) / f"image_{index:03d}.png", generated.image_bgr)
            begin = time.perf_counter()
            found = detect_obstacles(load_image(path), generated.calibration)
            detect_time_s += time.perf_counter() - begin
            score = score_detections(found, generated.obstacles_m, match_radius_m=MATCH_RADIUS_M)
            centre_errors += score.centre_errors_m
            radius_errors += score.radius_errors_m
            false_positives += score.false_positives
            false_negatives += score.false_negatives
            obstacles += len(generated.obstacles_m)
            empty_images += not generated.obstacles_m
    result = {
        "source": args.source,
        "images": args.images,
        "seed": args.seed,
        "obstacles": obstacles,
        "images_without_obstacles": empty_images,
        "matched": len(centre_errors),
        "max_centre_error_m": max(centre_errors, default=None),
        "mean_centre_error_m": float(np.mean(centre_errors)) if centre_errors else None,
        "max_radius_error_m": max(radius_errors, default=None),
        "mean_radius_error_m": float(np.mean(radius_errors)) if radius_errors else None,
        "false_positives": false_positives,
        "false_negatives": false_negatives,
        "mean_detect_time_s": detect_time_s / args.images,
        "mean_image_time_s": make_time_s / args.images,
    }
    name = "detect_obstacles.json" if args.source == "generated" else "detect_obstacles_drake.json"
    output = atomic_write_text(args.out / name, json.dumps(result, indent=2))
    for key, value in result.items():
        print(f"{key:>26}: {value:.4f}" if isinstance(value, float) else f"{key:>26}: {value}")
    print(f"{'json':>26}: {output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
