"""CLI: detect circular obstacles in an overhead camera image.

Usage::

    python -m planning.detect IMAGE.png --metres-per-pixel X [--origin X,Y] [--json]

Prints the obstacles (centre x, y and radius in metres, world frame; ``--origin`` is the world
position of the image's bottom-left corner). An image without obstacles prints an empty list and a
note on stderr, exit code 0. Bad input: one line on stderr, exit code 2.
"""

from __future__ import annotations

import json
import sys
from dataclasses import asdict

from cassie_model.cli import OneLineParser
from planning.calibration import PixelCalibration
from planning.errors import PlanningInputError
from planning.obstacle_detection import detect_obstacles, load_image


def main(argv: list[str] | None = None) -> int:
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
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")
    args = parser.parse_args(argv)
    try:
        calibration = PixelCalibration(args.metres_per_pixel, _origin(args.origin))
        obstacles = detect_obstacles(load_image(args.image), calibration)
    except PlanningInputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    note = None if obstacles else f"no obstacles found in {args.image}"
    if note:
        print(f"note: {note}", file=sys.stderr)
    if args.json:
        payload = {"image": args.image, "obstacles": [asdict(o) for o in obstacles], "note": note}
        print(json.dumps(payload, indent=2))
    else:
        print(f"{'x_m':>9} {'y_m':>9} {'radius_m':>9} {'circularity':>11}")
        for o in obstacles:
            print(f"{o.x_m:>9.3f} {o.y_m:>9.3f} {o.radius_m:>9.3f} {o.circularity:>11.3f}")
    return 0


def _origin(text: str) -> tuple[float, float]:
    parts = text.split(",")
    try:
        if len(parts) != 2:
            raise ValueError
        return (float(parts[0]), float(parts[1]))
    except ValueError:
        raise PlanningInputError(f"--origin must be X,Y in metres, got {text!r}") from None


if __name__ == "__main__":
    sys.exit(main())
