"""CLI: detect circular obstacles in an overhead camera image.

Usage::

    python -m planning.detect IMAGE.png --metres-per-pixel X [--origin X,Y]
        [--contrast dark|bright|either] [--obstacle-rgb R,G,B]
        [--min-radius-m R] [--max-radius-m R] [--json]

Prints the obstacles (centre x, y and radius in metres, world frame; ``--origin`` is the world
position of the image's bottom-left corner), darker or brighter than the floor (``--contrast``,
default either) or of a given colour (``--obstacle-rgb``, as imaged). ``--json`` also lists
every rejected candidate with its reason (:mod:`planning.perception.obstacle_detection`); the table
notes their number on stderr. An image without obstacles prints an empty list and a note on
stderr, exit code 0. Bad input, including a scale that does not suit the image: one line on
stderr, exit code 2.
"""

from __future__ import annotations

import sys
from dataclasses import asdict

from common.cli import OneLineParser, print_json
from planning.errors import PlanningInputError
from planning.perception.calibration import PixelCalibration
from planning.perception.obstacle_detection import (
    CONTRASTS,
    DetectionConfig,
    find_obstacles,
    load_image,
)


def main(argv: list[str] | None = None) -> int:
    defaults = DetectionConfig()
    parser = OneLineParser(prog="python -m planning.detect", description=__doc__.splitlines()[0])
    parser.add_argument("image", help="overhead image file (PNG, JPEG, ...)")
    parser.add_argument(
        "--metres-per-pixel", type=float, required=True, help="ground size of one pixel (m/px)"
    )
    parser.add_argument(
        "--origin",
        default="0,0",
        help="world X,Y of the bottom-left image corner (m), default 0,0; "
        "write negative values as --origin=-1.5,2",
    )
    parser.add_argument(
        "--contrast", choices=CONTRASTS, default=defaults.contrast,
        help=f"obstacles darker or brighter than the floor ({defaults.contrast})",
    )  # fmt: skip
    parser.add_argument(
        "--obstacle-rgb", help="the obstacles' colour R,G,B (0-255) as imaged: a colour model"
    )
    parser.add_argument(
        "--min-radius-m", type=float, default=defaults.min_radius_m,
        help=f"smallest obstacle radius (m), default {defaults.min_radius_m:g}",
    )  # fmt: skip
    parser.add_argument(
        "--max-radius-m", type=float, default=defaults.max_radius_m,
        help=f"largest obstacle radius (m), default {defaults.max_radius_m:g}",
    )  # fmt: skip
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")
    args = parser.parse_args(argv)
    try:
        calibration = PixelCalibration(args.metres_per_pixel, _origin(args.origin))
        rgb = None if args.obstacle_rgb is None else _rgb(args.obstacle_rgb)
        config = DetectionConfig(
            contrast=args.contrast,
            obstacle_rgb=rgb,
            min_radius_m=args.min_radius_m,
            max_radius_m=args.max_radius_m,
        )
        report = find_obstacles(load_image(args.image), calibration, config)
    except PlanningInputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    note = None if report.obstacles else f"no obstacles found in {args.image}"
    if note:
        print(f"note: {note}", file=sys.stderr)
    if args.json:
        print_json(
            {
                "image": args.image,
                "obstacles": [asdict(o) for o in report.obstacles],
                "rejected": [asdict(r) for r in report.rejected],
                "specks": report.specks,
                "radius_range_px": list(report.radius_range_px),
                "note": note,
            }
        )
        return 0
    print(f"{'x_m':>9} {'y_m':>9} {'radius_m':>9} {'contrast':>8} {'arc':>5}")
    for o in report.obstacles:
        print(
            f"{o.x_m:>9.3f} {o.y_m:>9.3f} {o.radius_m:>9.3f} {o.contrast:>8} {o.arc_fraction:>5.2f}"
        )
    if report.rejected:
        print(
            f"note: {len(report.rejected)} candidates rejected (reasons: --json)", file=sys.stderr
        )
    return 0


def _origin(text: str) -> tuple[float, float]:
    parts = text.split(",")
    try:
        if len(parts) != 2:
            raise ValueError
        return (float(parts[0]), float(parts[1]))
    except ValueError:
        raise PlanningInputError(f"--origin must be X,Y in metres, got {text!r}") from None


def _rgb(text: str) -> tuple[int, int, int]:
    parts = text.split(",")
    try:
        if len(parts) != 3:
            raise ValueError
        return tuple(int(p) for p in parts)
    except ValueError:
        raise PlanningInputError(
            f"--obstacle-rgb must be R,G,B integers 0-255, got {text!r}"
        ) from None


if __name__ == "__main__":
    sys.exit(main())
