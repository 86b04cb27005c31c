"""Benchmark: obstacle detection on generated overhead images with ground truth.

Run from the repository root::

    python -m bench.detect_obstacles [--images 100] [--seed 0] [--out out/bench]

Each image goes through a PNG file on disk (generator -> PNG -> ``load_image`` -> detector).
Prints the maximum and mean centre and radius errors, false positives and false negatives, and
writes them to ``DIR/detect_obstacles.json``.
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
from planning.obstacle_image import generate_obstacle_image, write_png

MATCH_RADIUS_M = 0.1


def main(argv: list[str] | None = None) -> int:
    parser = OneLineParser(
        prog="python -m bench.detect_obstacles", description=__doc__.splitlines()[0]
    )
    parser.add_argument("--images", type=int, default=100, help="number of images (100)")
    parser.add_argument("--seed", type=int, default=0, help="generator seed (0)")
    parser.add_argument("--out", type=Path, default=Path("out/bench"), help="output directory")
    args = parser.parse_args(argv)
    if args.images < 1:
        parser.error(f"--images must be >= 1, got {args.images}")
    rng = np.random.default_rng(args.seed)
    centre_errors, radius_errors = [], []
    false_positives = false_negatives = obstacles = empty_images = 0
    detect_time_s = 0.0
    with tempfile.TemporaryDirectory() as folder:
        for index in tqdm(range(args.images), desc="images", file=sys.stderr):
            generated = generate_obstacle_image(rng)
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
    }
    output = atomic_write_text(args.out / "detect_obstacles.json", json.dumps(result, indent=2))
    for key, value in result.items():
        print(f"{key:>26}: {value:.4f}" if isinstance(value, float) else f"{key:>26}: {value}")
    print(f"{'json':>26}: {output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
