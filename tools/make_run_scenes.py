"""Render the overhead images of closed-loop run scenes from their ground-truth obstacles.

Run from the repository root::

    python tools/make_run_scenes.py [planning/scenes/slalom.yaml ...]

For each run scene (default: every ``planning/scenes/*.yaml``) the image named by its
``image.file`` is rendered by :func:`planning.perception.obstacle_image.render_obstacle_image` (soft
shadows, specks and tape, lighting gradient, vignette, sensor noise) with the scene's
calibration, covering the scene's bounds from ``image.origin_m``, and written atomically. The
random appearance is seeded by the file name, so a rerun writes the same images.
"""

from __future__ import annotations

import math
import sys
import zlib
from dataclasses import replace
from pathlib import Path

import numpy as np

from common.cli import OneLineParser, fail
from planning.errors import PlanningInputError
from planning.navigation.run_scene import RunScene, load_run_scene
from planning.perception.obstacle_image import ObstacleImageConfig, render_obstacle_image, write_png

SCENES_DIR = Path(__file__).resolve().parents[1] / "planning" / "scenes"


def image_config(scene: RunScene) -> ObstacleImageConfig:
    """Image size that covers the scene's bounds from the calibration's origin (px)."""
    scale = scene.calibration.metres_per_pixel
    origin_x, origin_y = scene.calibration.origin_m
    _, x_max, _, y_max = scene.truth.bounds
    width = math.ceil((x_max - origin_x) / scale - 1e-9)
    height = math.ceil((y_max - origin_y) / scale - 1e-9)
    return replace(ObstacleImageConfig(), width_px=width, height_px=height)


def render(scene: RunScene) -> Path:
    """Render and write ``scene``'s image; returns its path."""
    rng = np.random.default_rng(zlib.crc32(scene.image_path.name.encode()))
    image = render_obstacle_image(scene.truth.obstacles, scene.calibration, rng,
                                  image_config(scene))  # fmt: skip
    return write_png(scene.image_path, image.image_bgr)


def main(argv: list[str] | None = None) -> int:
    parser = OneLineParser(prog="tools/make_run_scenes.py", description=__doc__.splitlines()[0])
    parser.add_argument("scenes", nargs="*", type=Path, help="run scene YAML files")
    args = parser.parse_args(argv)
    for path in args.scenes or sorted(SCENES_DIR.glob("*.yaml")):
        try:
            written = render(load_run_scene(path))
        except PlanningInputError as error:
            fail(str(error))
        print(f"wrote {written}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
