"""The gait-library cache folder: gait files, fit files and the checksummed manifest.

Layout of a cache folder::

    manifest.yaml            one entry per gait (below), rewritten atomically
    gait_p0_50.yaml          the optimize.gait.Gait of +0.50 m/s (metadata)
    gait_p0_50.npz           its arrays
    gait_p0_50_fit.npz       its gaitlib.core.virtual_constraints.GaitFit (solved gaits only)

A manifest entry records ``speed_mps``, ``grid`` (the value on every grid axis: speed,
lateral speed, step height), ``problem_key`` (``GaitProblem.key()``), ``stem``,
``status`` (``solved`` or ``failed``), ``solver_status`` (the solver's reason),
``initial_guess`` (``cold`` or ``warm from <speed>``), ``cost`` (N^2 m^2 s), ``solve_time_s``,
``iterations``, ``sha256`` (the SHA-256 of every file of the entry, by file name),
``fit_config`` (the fit's Bezier ``degree`` and ``num_samples``; none for a failed gait) and
``worker`` (``host:pid`` of the process that solved it; empty in older manifests).

One build at a time writes the folder: it holds an exclusive ``flock`` on the folder.
Consistency under a kill at any instant: every file is written atomically (temporary file,
fsync, rename); :meth:`Manifest.store` first drops a stem's old entry from the manifest, then
writes the gait and fit files, then records the new entry with the checksums of the files as
they are on disk. The manifest therefore never names a file whose content it has not
checksummed; files that no entry names, and stray temporary files, are leftovers of an
interrupted write and are ignored (temporary files are removed by the next build).
"""

from __future__ import annotations

import hashlib
from dataclasses import asdict, dataclass, field
from pathlib import Path

import yaml

from common.cli import atomic_write_text
from gaitlib.core.virtual_constraints import GaitFit
from optimize.config import GRID_AXES, full_grid_point
from optimize.gait import Gait

DEFAULT_CACHE_DIR = Path(__file__).resolve().parents[2] / "library_cache"
"""The shipped library, ``library_cache/`` at the repository root."""


def add_library_argument(parser) -> None:
    """The ``--library DIR`` option of every command that reads a gait library (an
    ``argparse`` parser; default :data:`DEFAULT_CACHE_DIR`)."""
    parser.add_argument(
        "--library",
        type=Path,
        default=DEFAULT_CACHE_DIR,
        help=f"gait library folder (default {DEFAULT_CACHE_DIR})",
    )


MANIFEST_NAME = "manifest.yaml"
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
SAFE_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
"""PyYAML's safe loader and dumper, libyaml's C versions where PyYAML has them: the same
documents, read and written several times faster, which matters for a gait space's manifest
(hundreds of entries) that a build rewrites after every gait (docs/benchmarks.md)."""
MANIFEST_FORMAT_VERSION = 2
READABLE_FORMAT_VERSIONS = (1, 2)
"""Version 1 has no ``grid``: its gaits are speeds on flat ground."""
FIT_SUFFIX = "_fit.npz"
TEMP_PATTERN = ".*.tmp"
"""Temporary files of ``common.cli.atomic_write_bytes``."""
STATUSES = ("solved", "failed")


class ManifestError(ValueError):
    """A manifest that cannot be read or does not follow the format."""


@dataclass
class ManifestEntry:
    """One speed of the library (see the module docstring for the fields)."""

    speed_mps: float
    problem_key: str
    stem: str
    status: str
    solver_status: str
    initial_guess: str
    cost: dict[str, float]
    solve_time_s: float
    iterations: int
    sha256: dict[str, str] = field(default_factory=dict)
    fit_config: dict | None = None
    """``degree`` and ``num_samples`` of the fit (None without a fit)."""
    grid: dict[str, float] = field(default_factory=dict)
    """The gait's value on every grid axis by name (``GaitProblem.grid_point()``); an axis
    missing here (or the whole dict, in a version-1 manifest) is at its default."""
    worker: str = ""
    """``host:pid`` of the process that solved the gait (empty: not recorded)."""

    @property
    def point(self) -> dict[str, float]:
        """The value on every :data:`optimize.config.GRID_AXES` axis, defaults filled in."""
        return full_grid_point(self.speed_mps, self.grid)

    @property
    def fit_name(self) -> str | None:
        """File name of the entry's fit, or None for a failed gait."""
        return f"{self.stem}{FIT_SUFFIX}" if self.status == "solved" else None


def entry_order(entry: ManifestEntry | GaitFit) -> tuple[float, ...]:
    """Sort key of entries (or fits): the grid axes other than speed, then speed."""
    point = entry.point
    return (*(point[name] for name in GRID_AXES if name != "speed_mps"), point["speed_mps"])


def sha256_file(path: Path) -> str:
    """Hex SHA-256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def verify(entry: ManifestEntry, folder: Path) -> list[str]:
    """Problems with the files of ``entry`` in ``folder``, one line each (empty: all good).

    Every checksum is recomputed; a missing file and a file whose bytes changed are named.
    """
    problems = []
    for name, expected in entry.sha256.items():
        path = Path(folder) / name
        if not path.is_file():
            problems.append(f"{name} is missing")
        elif sha256_file(path) != expected:
            problems.append(f"{name} is altered or corrupt (SHA-256 differs from the manifest)")
    return problems


def remove_temp_files(folder: Path) -> list[Path]:
    """Delete the temporary files that interrupted atomic writes left in ``folder``.

    Only safe while no other process writes to the folder (hold the build lock).
    """
    stray = sorted(Path(folder).glob(TEMP_PATTERN))
    for path in stray:
        path.unlink(missing_ok=True)
    return stray


class Manifest:
    """The entries of one cache folder, keyed by file stem; every change is saved at once.

    Args:
        folder: the cache folder.
        entries: its entries by stem.
    """

    def __init__(self, folder: Path, entries: dict[str, ManifestEntry] | None = None) -> None:
        self.folder = Path(folder)
        self.entries = dict(entries or {})

    @property
    def path(self) -> Path:
        return self.folder / MANIFEST_NAME

    @classmethod
    def load(cls, folder: Path) -> Manifest:
        """The manifest of ``folder``; empty if the folder has none yet.

        Raises:
            ManifestError: the manifest exists but is unreadable or malformed.
        """
        path = Path(folder) / MANIFEST_NAME
        if not path.exists():
            return cls(folder)
        try:
            text = path.read_text()
        except (OSError, UnicodeDecodeError) as e:
            raise ManifestError(f"cannot read {path}: {e}") from None
        return cls.from_text(folder, text, str(path))

    @classmethod
    def from_text(cls, folder: Path, text: str, source: str) -> Manifest:
        """The manifest of ``folder`` from its YAML ``text`` (read elsewhere, e.g. from git);
        ``source`` names it in errors.

        Raises:
            ManifestError: the text is malformed.
        """
        try:
            data = yaml.load(text, Loader=SAFE_LOADER)
            if not isinstance(data, dict) or not isinstance(data.get("entries"), list):
                raise ValueError("no list of entries")
            if data.get("format_version") not in READABLE_FORMAT_VERSIONS:
                raise ValueError(f"format version {data.get('format_version')!r}, "
                                 f"expected one of {READABLE_FORMAT_VERSIONS}")  # fmt: skip
            entries = [ManifestEntry(**item) for item in data["entries"]]
        except (yaml.YAMLError, TypeError, ValueError) as e:
            raise ManifestError(f"cannot read {source}: {e}") from None
        for entry in entries:
            if entry.status not in STATUSES:
                raise ManifestError(f"{source}: {entry.stem} has unknown status {entry.status!r}")
        return cls(folder, {entry.stem: entry for entry in entries})

    def sorted_entries(self) -> list[ManifestEntry]:
        """The entries by grid line (lateral speed, step height), then increasing speed."""
        return sorted(self.entries.values(), key=entry_order)

    def save(self) -> Path:
        """Write ``manifest.yaml`` atomically."""
        data = {
            "format_version": MANIFEST_FORMAT_VERSION,
            "entries": [asdict(entry) for entry in self.sorted_entries()],
        }
        text = yaml.dump(data, Dumper=SAFE_DUMPER, sort_keys=False)
        return atomic_write_text(self.path, text)

    def discard(self, stem: str) -> None:
        """Drop the entry of ``stem`` (if any) and save."""
        if self.entries.pop(stem, None) is not None:
            self.save()

    def store(
        self, gait: Gait, fit: GaitFit | None, *, stem: str, initial_guess: str, worker: str = ""
    ) -> ManifestEntry:
        """Write a gait (and its fit, for a solved gait) under ``stem`` and record it, with
        ``worker`` (``host:pid``) as the process that solved it.

        The order (old entry dropped, files written, new entry saved) keeps the folder
        consistent if the process is killed at any instant (module docstring).

        Raises:
            ValueError: a solved gait without a fit.
        """
        if gait.status == "solved" and fit is None:
            raise ValueError(f"solved gait {stem} needs its fit")
        self.discard(stem)
        meta, arrays = gait.save(self.folder / stem)
        files = [meta, arrays]
        if fit is not None:
            files.append(fit.save(self.folder / f"{stem}{FIT_SUFFIX}"))
        entry = ManifestEntry(
            speed_mps=float(gait.speed_mps),
            problem_key=gait.problem.key(),
            stem=stem,
            status=gait.status,
            solver_status=gait.solver_status,
            initial_guess=initial_guess,
            cost={name: float(value) for name, value in gait.cost.items()},
            solve_time_s=float(gait.solve_time_s),
            iterations=int(gait.iterations),
            sha256={path.name: sha256_file(path) for path in files},
            fit_config=None if fit is None else asdict(fit.config),
            grid=gait.problem.grid_point(),
            worker=worker,
        )
        self.entries[stem] = entry
        self.save()
        return entry

    def record_failure(self, entry: ManifestEntry) -> None:
        """Record a speed that produced no gait at all (no files), replacing its old entry."""
        self.entries[entry.stem] = entry
        self.save()
