"""Benchmark: obstacle detection on generated or Drake-rendered overhead images.

Run from the repository root::

    python -m bench.detect_obstacles [--images 100] [--seed 0]
                                     [--source generated|drake|sweep] [--out out/bench] [--json]
                                     [--grey-ratio LOW HIGH] [--shadow-strength LOW HIGH]

``--source generated`` (default): :func:`planning.perception.obstacle_image.generate_obstacle_image`
(soft shadows, lighting gradient, vignette, noise, specks, tape). ``--source drake``:
:func:`planning.perception.scene_render.render_scene` of seeded 12 m x 3 m scenes of 0 to 6 poles,
radius 0.1 to 0.3 m, pole height 0.5 to 1.5 m, 0.008 to 0.014 m/px, camera 500 m up.
``--source sweep``: the generator over the conditions of :func:`sweep_case`, the images taking
turns between dark obstacles, their bright-on-dark mirror and colour pairs of equal brightness
(detected with the obstacle colour given).
Each image goes through a PNG file on disk (image -> PNG -> ``load_image`` -> detector).
Prints the found share, false positives and negatives, the centre and radius errors (maximum,
95th percentile, mean, count above 1 cm), the rejected candidates by reason, whether every
miss was reported as a rejected candidate nearby, and the mean times per image (per look for
the sweep), and writes
them to ``DIR/detect_obstacles_SOURCE.json`` (``DIR/detect_obstacles.json`` for
``generated``).
"""

from __future__ import annotations

import functools
import json
import math
import sys
import tempfile
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm import tqdm

from common.cli import OneLineParser, atomic_write_text, prepare_outputs, print_json
from planning.perception.detection_evaluation import match_detections, score_detections
from planning.perception.obstacle_detection import DetectionConfig, find_obstacles, load_image
from planning.perception.obstacle_image import (
    ObstacleImage,
    ObstacleImageConfig,
    generate_obstacle_image,
    write_png,
)

MATCH_RADIUS_M = 0.1
TOLERANCE_M = 0.01  # issue 18's centre and radius target
DRAKE_BOUNDS = (0.0, 12.0, -1.5, 1.5)
SOURCES = ("generated", "drake", "sweep")
SWEEP_LOOKS = ("dark", "bright", "colour")
SWEEP_RATIO_RANGE = (0.25, 0.45)
SWEEP_RADIUS_RANGE_M = (0.1, 0.75)
SWEEP_BLUR_PX = (0.0, 2.0)
SWEEP_NOISE_SIGMA = (0.0, 20.0)
SWEEP_LIGHT_GRADIENT = (0.0, 0.6)
SWEEP_SHADOW_STRENGTH = (0.1, 0.2)

Case = Callable[[np.random.Generator, int], tuple[str, ObstacleImage, DetectionConfig]]


def drake_image(rng: np.random.Generator) -> ObstacleImage:
    """A Drake render of a seeded scene (see the module docstring)."""
    from planning.perception.scene_render import OverheadCamera, random_obstacles, render_scene

    obstacles = random_obstacles(rng, DRAKE_BOUNDS, count_range=(0, 6), radius_range_m=(0.1, 0.3))
    camera = OverheadCamera(metres_per_pixel=float(rng.uniform(0.008, 0.014)))
    pole_height_m = float(rng.uniform(0.5, 1.5))
    return render_scene(obstacles, DRAKE_BOUNDS, pole_height_m=pole_height_m, camera=camera)


def sweep_case(
    rng: np.random.Generator,
    index: int,
    *,
    ratio_range: tuple[float, float] = SWEEP_RATIO_RANGE,
    shadow_strength_range: tuple[float, float] = SWEEP_SHADOW_STRENGTH,
) -> tuple[str, ObstacleImage, DetectionConfig]:
    """One image of the sweep, its look and the detector configuration for it.

    The look cycles through :data:`SWEEP_LOOKS` with ``index``. Each image draws its optical
    blur (px), noise sigma (grey levels) and lighting gradient uniformly from
    :data:`SWEEP_BLUR_PX`, :data:`SWEEP_NOISE_SIGMA` and :data:`SWEEP_LIGHT_GRADIENT`; 1 to 5
    separate obstacles and 0 to 2 laid over one of them, radii in :data:`SWEEP_RADIUS_RANGE_M`,
    grey ratios in ``ratio_range`` (dark and bright looks), shadows darkening the floor by
    ``shadow_strength_range`` at their core, the generator's vignette, specks and tape. Dark
    and bright images are searched for either contrast; colour images with the obstacle colour
    given.
    """
    look = SWEEP_LOOKS[index % len(SWEEP_LOOKS)]
    config = ObstacleImageConfig(
        obstacle_count_range=(1, 5),
        overlap_count_range=(0, 2),
        radius_range_m=SWEEP_RADIUS_RANGE_M,
        obstacle_ratio_range=None if look == "colour" else ratio_range,
        bright_on_dark=look == "bright",
        colour_pairs=look == "colour",
        blur_px=float(rng.uniform(*SWEEP_BLUR_PX)),
        noise_sigma=float(rng.uniform(*SWEEP_NOISE_SIGMA)),
        light_gradient=float(rng.uniform(*SWEEP_LIGHT_GRADIENT)),
        shadow_strength_range=shadow_strength_range,
    )
    image = generate_obstacle_image(rng, config)
    detection = DetectionConfig(obstacle_rgb=image.obstacle_rgb)
    return look, image, detection


def _generated_case(
    rng: np.random.Generator, index: int
) -> tuple[str, ObstacleImage, DetectionConfig]:
    return "generated", generate_obstacle_image(rng), DetectionConfig()


def _drake_case(rng: np.random.Generator, index: int) -> tuple[str, ObstacleImage, DetectionConfig]:
    return "drake", drake_image(rng), DetectionConfig()


CASES: dict[str, Case] = {"generated": _generated_case, "drake": _drake_case, "sweep": sweep_case}


@dataclass
class _Tally:
    """Scores accumulated over the images of one look."""

    images: int = 0
    obstacles: int = 0
    centre_errors_m: list[float] = field(default_factory=list)
    radius_errors_m: list[float] = field(default_factory=list)
    false_positives: int = 0
    false_negatives: int = 0
    misses_reported: int = 0
    rejected: Counter = field(default_factory=Counter)
    detect_time_s: float = 0.0
    make_time_s: float = 0.0

    def summary(self) -> dict:
        centre, radius = np.asarray(self.centre_errors_m), np.asarray(self.radius_errors_m)
        return {
            "images": self.images,
            "obstacles": self.obstacles,
            "matched": len(centre),
            "found_fraction": len(centre) / self.obstacles if self.obstacles else None,
            "false_positives": self.false_positives,
            "false_negatives": self.false_negatives,
            "misses_reported": self.misses_reported,
            **_distribution("centre_error_m", centre),
            **_distribution("radius_error_m", radius),
            "centre_errors_over_1cm": int(np.count_nonzero(centre > TOLERANCE_M)),
            "radius_errors_over_1cm": int(np.count_nonzero(radius > TOLERANCE_M)),
            "rejected": dict(sorted(self.rejected.items())),
            "mean_detect_time_s": self.detect_time_s / max(self.images, 1),
            "mean_image_time_s": self.make_time_s / max(self.images, 1),
        }


def _distribution(name: str, values: np.ndarray) -> dict:
    if values.size == 0:
        return {f"max_{name}": None, f"p95_{name}": None, f"mean_{name}": None}
    return {
        f"max_{name}": float(values.max()),
        f"p95_{name}": float(np.percentile(values, 95)),
        f"mean_{name}": float(values.mean()),
    }


def _parser() -> OneLineParser:
    parser = OneLineParser(
        prog="python -m bench.detect_obstacles", description=__doc__.splitlines()[0]
    )
    parser.add_argument("--images", type=int, default=100, help="number of images (100)")
    parser.add_argument("--seed", type=int, default=0, help="generator seed, >= 0 (0)")
    parser.add_argument(
        "--source",
        choices=SOURCES,
        default="generated",
        help="generated images, Drake renders or the condition sweep (generated)",
    )
    parser.add_argument(
        "--grey-ratio",
        type=float,
        nargs=2,
        metavar=("LOW", "HIGH"),
        default=SWEEP_RATIO_RANGE,
        help="sweep: obstacle / floor grey ratio range of the dark look (its mirror for the "
        f"bright look) ({SWEEP_RATIO_RANGE[0]:g} {SWEEP_RATIO_RANGE[1]:g})",
    )
    parser.add_argument(
        "--shadow-strength",
        type=float,
        nargs=2,
        metavar=("LOW", "HIGH"),
        default=SWEEP_SHADOW_STRENGTH,
        help="sweep: range of the shadows' darkening of the floor at their core "
        f"({SWEEP_SHADOW_STRENGTH[0]:g} {SWEEP_SHADOW_STRENGTH[1]:g})",
    )
    parser.add_argument("--out", type=Path, default=Path("out/bench"), help="output directory")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    if args.images < 1:
        parser.error(f"--images must be >= 1, got {args.images}")
    if args.seed < 0:
        parser.error(f"--seed must be >= 0, got {args.seed}")
    low, high = args.grey_ratio
    if not 0.0 < low <= high < 1.0:
        parser.error(f"--grey-ratio must be 0 < LOW <= HIGH < 1, got {low:g} {high:g}")
    low, high = args.shadow_strength
    if not 0.0 <= low <= high < 1.0:
        parser.error(f"--shadow-strength must be 0 <= LOW <= HIGH < 1, got {low:g} {high:g}")
    name = (
        "detect_obstacles.json"
        if args.source == "generated"
        else f"detect_obstacles_{args.source}.json"
    )
    prepare_outputs(files=[args.out / name])
    rng = np.random.default_rng(args.seed)
    make_case = CASES[args.source]
    if args.source == "sweep":
        make_case = functools.partial(
            sweep_case,
            ratio_range=tuple(args.grey_ratio),
            shadow_strength_range=tuple(args.shadow_strength),
        )
    tallies: dict[str, _Tally] = {}
    with tempfile.TemporaryDirectory() as folder:
        for index in tqdm(range(args.images), desc="images", file=sys.stderr, disable=None):
            begin = time.perf_counter()
            look, generated, config = make_case(rng, index)
            made_s = time.perf_counter() - begin
            path = write_png(Path(folder) / f"image_{index:03d}.png", generated.image_bgr)
            begin = time.perf_counter()
            report = find_obstacles(load_image(path), generated.calibration, config)
            tally = tallies.setdefault(look, _Tally())
            tally.detect_time_s += time.perf_counter() - begin
            tally.make_time_s += made_s
            _score(tally, report, generated)
    result = {
        "source": args.source,
        "images": args.images,
        "seed": args.seed,
        **(
            {"grey_ratio": list(args.grey_ratio), "shadow_strength": list(args.shadow_strength)}
            if args.source == "sweep"
            else {}
        ),
        "all": _merged(tallies.values()).summary(),
    }
    if args.source == "sweep":
        result["by_look"] = {
            look: tallies[look].summary() for look in SWEEP_LOOKS if look in tallies
        }
    output = atomic_write_text(args.out / name, json.dumps(result, indent=2))
    if args.json:
        print_json(result)
        return 0
    print(f"{'source':>26}: {args.source}  ({args.images} images, seed {args.seed})")
    for look, summary in [("all", result["all"]), *result.get("by_look", {}).items()]:
        print(f"--- {look}")
        for key, value in summary.items():
            text = f"{value:.4f}" if isinstance(value, float) else f"{value}"
            print(f"{key:>26}: {text}")
    print(f"{'json':>26}: {output}")
    return 0


def _score(tally: _Tally, report, generated: ObstacleImage) -> None:
    found, truth = report.obstacles, generated.obstacles_m
    score = score_detections(found, truth, match_radius_m=MATCH_RADIUS_M)
    tally.images += 1
    tally.obstacles += len(truth)
    tally.centre_errors_m += score.centre_errors_m
    tally.radius_errors_m += score.radius_errors_m
    tally.false_positives += score.false_positives
    tally.false_negatives += score.false_negatives
    tally.rejected.update(r.reason for r in report.rejected)
    matched = {t for _, t in match_detections(found, truth, match_radius_m=MATCH_RADIUS_M)}
    for index, (x, y, radius) in enumerate(truth):
        if index not in matched and any(
            math.hypot(r.x_m - x, r.y_m - y) <= radius + MATCH_RADIUS_M for r in report.rejected
        ):
            tally.misses_reported += 1


def _merged(tallies) -> _Tally:
    total = _Tally()
    for tally in tallies:
        for key in ("images", "obstacles", "false_positives", "false_negatives",
                    "misses_reported", "detect_time_s", "make_time_s"):  # fmt: skip
            setattr(total, key, getattr(total, key) + getattr(tally, key))
        total.centre_errors_m += tally.centre_errors_m
        total.radius_errors_m += tally.radius_errors_m
        total.rejected.update(tally.rejected)
    return total


if __name__ == "__main__":
    sys.exit(main())
