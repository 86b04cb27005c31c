"""``python -m gaitlib.report``: figures, replays and an index page of a built gait library.

Exit codes: 0 written, 2 bad input (no library, a damaged cache, an unknown replay speed).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from tqdm import tqdm

from common.cli import OneLineParser, fail, print_json
from gaitlib.core.build_plan import SpeedSpecError, attach_speed_values, parse_speeds
from gaitlib.core.library import CacheIntegrityError, GaitLibrary
from gaitlib.core.manifest import DEFAULT_CACHE_DIR, ManifestError
from gaitlib.core.plots import report_file_count, write_report


def _parser() -> OneLineParser:
    parser = OneLineParser(prog="gaitlib.report", description=__doc__.splitlines()[0])
    parser.add_argument(
        "--cache",
        type=Path,
        default=DEFAULT_CACHE_DIR,
        help=f"library cache folder (default {DEFAULT_CACHE_DIR})",
    )
    parser.add_argument("--out", type=Path, required=True, help="output folder")
    parser.add_argument(
        "--replay", default=None, help="comma list of stored speeds (m/s) to replay, e.g. 0.5,1.0"
    )
    parser.add_argument("--steps", type=int, default=4, help="mirrored steps in each replay")
    parser.add_argument("--json", action="store_true", help="print JSON")
    return parser


def _library(folder: Path) -> GaitLibrary:
    try:
        library = GaitLibrary.load(folder)
    except (OSError, ManifestError, CacheIntegrityError) as e:
        fail(f"cannot read the gait library: {e}")
    if not library.fits:
        fail(f"{folder} holds no solved gait")
    return library


def _replay_speeds(spec: str | None, library: GaitLibrary) -> list[float]:
    if spec is None:
        return []
    try:
        speeds = parse_speeds(spec)
    except SpeedSpecError as e:
        fail(f"--replay: {e}")
    stored = library.speeds
    for speed in speeds:
        if not np.isclose(stored, speed, rtol=0.0, atol=1e-9).any():
            fail(f"--replay: no gait at {speed} m/s; stored: {', '.join(f'{v:g}' for v in stored)}")
    return speeds


def main(argv: list[str] | None = None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    args = _parser().parse_args(attach_speed_values(argv, ["--replay"]))
    if args.steps < 1:
        fail(f"--steps {args.steps}: at least 1 is needed")
    library = _library(args.cache)
    replays = _replay_speeds(args.replay, library)
    try:
        args.out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        fail(f"cannot write to {args.out}: {e.strerror}")
    with tqdm(total=report_file_count(replays), desc="report", unit="file", disable=None) as bar:

        def progress(name: str) -> None:
            bar.update(1)
            bar.set_postfix_str(name)

        files = write_report(
            library, args.out, replay_speeds=replays, steps=args.steps, progress=progress
        )
    result = {
        "index": str(files["index"]),
        "figures": [str(p) for p in files["figures"]],
        "replays": [str(p) for p in files["replays"]],
        "speeds_mps": library.speeds.tolist(),
    }
    if args.json:
        print_json(result)
    else:
        print(
            f"report of {len(library.fits)} gaits: {result['index']} "
            f"({len(result['figures'])} figures, {len(result['replays'])} replays)"
        )


if __name__ == "__main__":
    main()
