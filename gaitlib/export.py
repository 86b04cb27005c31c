"""``python -m gaitlib.export``: write the gait library in a plain layout (NPZ, CSV, JSON).

The folder ``--out`` gets ``header.json`` (provenance, grid axes and points, units,
conventions, the left/right mirror rule, array layouts, file checksums), ``library.npz`` and
one long-format CSV per array kind, both stances explicit; the layout is in
:mod:`gaitlib.core.export`. Failed gaits are left out and listed in the header.

Exit codes: 0 written, 2 bad input (an unwritable or non-folder ``--out``, no library, a
damaged cache).
"""

from __future__ import annotations

import sys
from pathlib import Path

from common.cli import OneLineParser, fail, prepare_outputs, print_json
from gaitlib.core.export import build_export, write_export
from gaitlib.core.library import GaitLibrary, LibraryUnusableError
from gaitlib.core.manifest import add_library_argument


def _parser() -> OneLineParser:
    parser = OneLineParser(prog="gaitlib.export", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="output folder")
    add_library_argument(parser)
    parser.add_argument("--json", action="store_true", help="print a JSON summary")
    return parser


def main(argv: list[str] | None = None) -> None:
    args = _parser().parse_args(sys.argv[1:] if argv is None else argv)
    if args.out.exists() and not args.out.is_dir():
        fail(f"--out {args.out}: not a folder")
    prepare_outputs(folders=[args.out])
    try:
        library = GaitLibrary.load_walkable(args.library)
    except LibraryUnusableError as e:
        fail(str(e))
    export = build_export(library)
    try:
        files = write_export(export, args.out)
    except OSError as e:
        fail(f"cannot write the export to {args.out}: {e.strerror or e}")
    if args.json:
        print_json({
            "out": str(args.out),
            "library": str(args.library),
            "points": export.num_points,
            "skipped": len(export.skipped),
            "files": [f.as_dict() for f in files],
        })  # fmt: skip
    else:
        size_kb = sum(f.size_bytes for f in files) / 1024
        print(
            f"exported {export.num_points} gaits x 2 stances ({len(export.skipped)} skipped) "
            f"to {args.out}: {len(files)} files, {size_kb:.0f} kB"
        )


if __name__ == "__main__":
    main()
