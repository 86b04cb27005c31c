"""Benchmark: a library's gait costs against a reference library's, grid point by grid point.

Run from the repository root::

    python -m bench.library_costs --library DIR --reference REF [--limit-percent 0.5]
        [--out out/bench] [--json]

``REF`` is a library folder or ``REV:FOLDER``, the manifest of that folder at git revision
``REV`` (e.g. ``4d58917:library_cache``, the library shipped when issue 14 was filed). Both
manifests are read by :class:`gaitlib.core.manifest.Manifest`; the solved grid points both
hold (forward speed, lateral speed, step height) are compared by the paper's cost. Prints a
Markdown table for ``docs/benchmarks.md`` (cost, reference cost, change in percent, IPOPT's
status line) and the largest change, and writes ``OUT/library_costs.json``. Exit code 1 if a
change exceeds ``--limit-percent``.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from common.cli import OneLineParser, atomic_write_text, fail, print_json
from gaitlib.core.manifest import MANIFEST_NAME, Manifest, ManifestEntry, ManifestError
from optimize.config import GRID_AXES

AXES = tuple(GRID_AXES)


def read_manifest(reference: str) -> Manifest:
    """The manifest of a library folder, or of ``REV:FOLDER`` at a git revision."""
    folder = Path(reference)
    try:
        if folder.is_dir():
            return Manifest.load(folder)
        if ":" not in reference:
            fail(f"reference {reference!r}: neither a library folder nor REV:FOLDER")
        revision, path = reference.split(":", 1)
        shown = subprocess.run(["git", "show", f"{revision}:{path.rstrip('/')}/{MANIFEST_NAME}"],
                               capture_output=True, text=True)  # fmt: skip
        if shown.returncode != 0:
            fail(f"reference {reference!r}: {shown.stderr.strip().splitlines()[-1]}")
        return Manifest.from_text(Path(path), shown.stdout, reference)
    except ManifestError as e:
        fail(str(e))


def costs_by_point(manifest: Manifest) -> dict[tuple[float, ...], ManifestEntry]:
    """Grid point (speed, lateral speed, step height) -> its solved entry (the axes a
    version-1 manifest lacks at their defaults)."""
    return {tuple(round(entry.point[axis], 6) for axis in AXES): entry
            for entry in manifest.entries.values() if entry.status == "solved"}  # fmt: skip


def main(argv: list[str] | None = None) -> None:
    parser = OneLineParser(prog="python -m bench.library_costs",
                           description=__doc__.splitlines()[0])  # fmt: skip
    parser.add_argument("--library", required=True, help="library folder")
    parser.add_argument("--reference", required=True,
                        help="library folder, or REV:FOLDER at a git revision")  # fmt: skip
    parser.add_argument("--limit-percent", type=float, default=None,
                        help="exit 1 if a cost exceeds its reference by more (%%)")  # fmt: skip
    parser.add_argument("--out", default="out/bench", help="folder of the JSON file")
    parser.add_argument("--json", action="store_true", help="print JSON")
    args = parser.parse_args(argv)
    if not Path(args.library, MANIFEST_NAME).is_file():
        fail(f"--library {args.library}: no {MANIFEST_NAME} there")
    ours = costs_by_point(read_manifest(args.library))
    theirs = costs_by_point(read_manifest(args.reference))
    common = sorted(set(ours) & set(theirs))
    if not common:
        fail(f"--library {args.library} and --reference {args.reference} share no grid point")
    rows = []
    for point in common:
        cost, reference = ours[point].cost["total"], theirs[point].cost["total"]
        rows.append({**dict(zip(AXES, point, strict=True)), "cost": cost,
                     "reference_cost": reference, "change_percent": 100 * (cost / reference - 1),
                     "solver_status": ours[point].solver_status})  # fmt: skip
    worst = max(rows, key=lambda row: row["change_percent"])
    result = {"library": args.library, "reference": args.reference, "rows": rows,
              "largest_change_percent": worst["change_percent"],
              "limit_percent": args.limit_percent}  # fmt: skip
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "library_costs.json", json.dumps(result, indent=2))
    if args.json:
        print_json(result)
    else:
        print("| vx (m/s) | vy (m/s) | h (m) | cost | reference | change | status |")
        print("|---|---|---|---|---|---|---|")
        for row in rows:
            status = row["solver_status"].rsplit("(", 1)[-1].rstrip(")")
            print(f"| {row['speed_mps']:+.2f} | {row['lateral_speed_mps']:+.2f} | "
                  f"{row['step_height_m']:+.2f} | {row['cost']:.1f} | {row['reference_cost']:.1f}"
                  f" | {row['change_percent']:+.2f} % | {status} |")  # fmt: skip
        print(f"largest change: {worst['change_percent']:+.2f} % at {worst['speed_mps']:+.2f} m/s"
              f" ({len(rows)} grid points)")  # fmt: skip
    if args.limit_percent is not None and worst["change_percent"] > args.limit_percent:
        sys.exit(1)


if __name__ == "__main__":
    main()
