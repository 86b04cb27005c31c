"""Export of a gait library in a plain layout that another language reads without gaitlib.

An export folder holds::

    header.json        format, provenance, axes, points, units, conventions, mirror rule,
                       the layout of every array and the SHA-256 of every other file
    library.npz        the arrays (NumPy ``.npz``, no pickled objects)
    points.csv         per grid point and stance: problem key, step time, knot count
    coefficients.csv   Bezier coefficients of the 9 outputs
    phase.csv          knot phases of the feedforward
    u_ff.csv           feedforward motor torques at the knots
    lam_ff.csv         stance constraint forces at the knots

**Grid.** The header lists named axes with units and values: forward speed ``vx_mps``
always, lateral speed ``vy_mps`` and step height ``step_height_m`` where the library holds
more than one value of them; every exported point carries its index and value on each axis. A
later axis is one more entry in ``axes`` and one more column in
``point_axis_index``/``point_axis_value`` and in the CSVs: the format stays.
Points are the library's solved gaits; failed ones are left out (``skipped`` in the header),
so a grid need not be full.

**Stances.** The library stores right-stance gaits; the export holds both stances explicitly,
``stance`` index 0 right, 1 left, the left one the right-stance gait at the opposite lateral
speed (the same gait at lateral speed 0; NaN where the library lacks it), mirrored left to
right (the controller's rule, stated in the header's ``mirror``): roll and yaw outputs change
sign; left and right motors swap and the hip roll and hip yaw torques change sign; the stance
forces' world y components change sign and the two rods swap.

**Conventions.** Phase ``tau = t / step_time_s`` in [0, 1] from the step's start. Output ``i``
of degree ``n`` is ``h_i(tau) = sum_k C(n, k) tau^k (1 - tau)^(n - k) c[k, i]`` (rad or m) and
``dh_i/dtau = n sum_k C(n - 1, k) tau^k (1 - tau)^(n - 1 - k) (c[k + 1, i] - c[k, i])``.
Feedforward torques (N m) and forces (N) are linear in phase between knots. Between grid
points gaitlib interpolates coefficients and feedforward multilinearly, in this order:
linearly between the two stored lateral speeds around the query, at each of them between the
two stored step heights, and at each (lateral speed, step height) line between the two of
*that line's* speeds around the query (a line may hold more speeds than others where the
space was refined, ``gaitlib.core.refinement``); each axis is held at its end outside.

**Writing.** Every file is written atomically (temporary file, rename). ``header.json`` is
removed first and written last, so a folder with a header holds a complete export whose
files match the header's checksums.
"""

from __future__ import annotations

import csv
import datetime
import hashlib
import importlib.metadata
import io
import json
import re
import subprocess
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cassie_model.builder import make_plant
from cassie_model.contact import CONSTRAINT_MIRROR_PERM, CONSTRAINT_MIRROR_SIGN, CONSTRAINT_NAMES
from cassie_model.coordinates import CassieCoordinates, actuator_mirror
from cassie_model.outputs import OUTPUT_MIRROR_SIGN, OUTPUT_NAMES
from common.cli import atomic_write_bytes
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import MANIFEST_NAME, sha256_file
from gaitlib.core.virtual_constraints import OUTPUT_UNITS

EXPORT_FORMAT = "gaitlib-export"
EXPORT_FORMAT_VERSION = 1
HEADER_NAME = "header.json"
NPZ_NAME = "library.npz"
CSV_NAMES = ("points.csv", "coefficients.csv", "phase.csv", "u_ff.csv", "lam_ff.csv")
STANCES = ("right", "left")
"""Stance order of the exported arrays' stance dimension."""
REPO_ROOT = Path(__file__).resolve().parents[2]
"""The folder holding the ``gaitlib`` package (a git checkout when run from source)."""

_AXES = {
    "speed_mps": ("vx_mps", "m/s", "forward walking speed, pelvis x per step time (m/s)"),
    "lateral_speed_mps": ("vy_mps", "m/s", "lateral walking speed, + left, averaged over the "
                          "two steps of a gait (m/s)"),
    "step_height_m": ("step_height_m", "m", "height each step lands above the last: a "
                      "periodic staircase (m)"),
}  # fmt: skip
"""Export name, unit and description of each :data:`optimize.config.GRID_AXES` axis."""


@dataclass(frozen=True)
class GridAxis:
    """One axis of the gait grid.

    Attributes:
        name: the axis name with its unit, e.g. ``"vx_mps"``.
        unit: e.g. ``"m/s"``.
        values: the axis values, increasing (the library's planned grid, failed points
            included).
        description: one line on what the axis is.
    """

    name: str
    unit: str
    values: tuple[float, ...]
    description: str


@dataclass
class LibraryExport:
    """The arrays and header fields of an export, before writing (module docstring).

    ``P`` points, stances in :data:`STANCES` order, ``K`` knots at most (``num_knots`` per
    point; phases and profiles past it are NaN).

    Attributes:
        axes: the grid axes.
        point_axis_index: ``(P, len(axes))``, each point's index into every axis's values.
        point_axis_value: ``(P, len(axes))``, the same as values.
        problem_keys: ``(P,)`` the gaits' ``GaitProblem.key()``.
        stems: ``(P,)`` the gaits' file stems in the library folder.
        step_time_s: ``(P, 2)`` step time (s).
        coefficients: ``(P, 2, degree + 1, 9)`` Bezier coefficients (rad or m).
        num_knots: ``(P, 2)`` knots of the feedforward.
        phase: ``(P, 2, K)`` knot phases, increasing from 0 to 1.
        u_ff: ``(P, 2, K, 10)`` motor torques (N m), in ``actuator_names`` order.
        lam_ff: ``(P, 2, K, 7)`` stance constraint forces (N), in ``constraint_names`` order.
        stored_stance: the stance the library stores (the other one is mirrored).
        actuator_names: the plant's actuator names (``"hip_roll_left"``, ...).
        constraint_names: :data:`cassie_model.contact.CONSTRAINT_NAMES`.
        mirror: the mirror rule as header JSON (outputs, actuators, constraints).
        skipped: the library's gaits that are not exported, with their reason.
        library_folder: the folder the library was read from.
    """

    axes: list[GridAxis]
    point_axis_index: np.ndarray
    point_axis_value: np.ndarray
    problem_keys: list[str]
    stems: list[str]
    step_time_s: np.ndarray
    coefficients: np.ndarray
    num_knots: np.ndarray
    phase: np.ndarray
    u_ff: np.ndarray
    lam_ff: np.ndarray
    stored_stance: str
    actuator_names: list[str]
    constraint_names: list[str]
    mirror: dict
    skipped: list[dict]
    library_folder: Path | None

    @property
    def num_points(self) -> int:
        return len(self.problem_keys)

    @property
    def degree(self) -> int:
        return self.coefficients.shape[2] - 1


@dataclass(frozen=True)
class ExportedFile:
    """One written file: name in the export folder, size (bytes), SHA-256 (hex)."""

    name: str
    path: Path
    size_bytes: int
    sha256: str

    def as_dict(self) -> dict:
        return {"name": self.name, "path": str(self.path), "bytes": self.size_bytes,
                "sha256": self.sha256}  # fmt: skip


def build_export(
    library: GaitLibrary, actuator_names: Sequence[str] | None = None
) -> LibraryExport:
    """Collect the arrays of an export from a loaded library, both stances explicit.

    Args:
        library: a library as :meth:`GaitLibrary.load` returns it (one stance, one degree).
        actuator_names: the plant's actuator names in the fits' ``u_ff`` order (read from the
            fixed-spring plant if not given).

    Raises:
        ValueError: the library has no solved gait.
    """
    if not library.fits:
        raise ValueError("the gait library has no solved gait to export")
    if actuator_names is None:
        actuator_names = CassieCoordinates(make_plant()).actuator_names
    names = list(actuator_names)
    u_perm, u_sign = actuator_mirror(names)
    entries = library.entries
    fits = library.fits
    values = {name: sorted({float(e.point[name]) for e in entries}
                           | {float(f.point[name]) for f in fits})
              for name in _AXES}  # fmt: skip
    used = [name for name in _AXES if name == "speed_mps" or len(values[name]) > 1]
    axes = [GridAxis(_AXES[n][0], _AXES[n][1], tuple(values[n]), _AXES[n][2]) for n in used]

    def index_of(point: dict) -> dict:
        return {_AXES[n][0]: values[n].index(float(point[n])) for n in used}

    def value_of(point: dict) -> dict:
        return {_AXES[n][0]: float(point[n]) for n in used}

    def key(point: dict) -> tuple:
        return tuple(float(point[n]) for n in _AXES)

    by_point = {key(fit.point): fit for fit in fits}
    stored = STANCES.index(fits[0].stance)
    num_knots = max(len(fit.phase) for fit in fits)
    P, D = len(fits), fits[0].coefficients.shape[0]

    def pad(rows: np.ndarray) -> np.ndarray:
        out = np.full((num_knots, *rows.shape[1:]), np.nan)
        out[: len(rows)] = rows
        return out

    stems = {e.problem_key: e.stem for e in entries}
    coefficients = np.empty((P, 2, D, len(OUTPUT_NAMES)))
    phase = np.empty((P, 2, num_knots))
    u_ff = np.empty((P, 2, num_knots, len(names)))
    lam_ff = np.empty((P, 2, num_knots, len(CONSTRAINT_NAMES)))
    step_time = np.empty((P, 2))
    knots = np.zeros((P, 2), dtype=np.int64)
    for p, fit in enumerate(fits):
        s, m = stored, 1 - stored
        coefficients[p, s] = fit.coefficients
        phase[p, s] = pad(fit.phase)
        u_ff[p, s] = pad(fit.u_ff)
        lam_ff[p, s] = pad(fit.lam_ff)
        step_time[p, s], knots[p, s] = fit.step_time_s, len(fit.phase)
        # the other stance: the stored gait at the opposite lateral speed, mirrored
        opposite = dict(fit.point, lateral_speed_mps=-fit.point["lateral_speed_mps"] + 0.0)
        other = by_point.get(key(opposite))
        if other is None:
            for array in (coefficients, phase, u_ff, lam_ff):
                array[p, m] = np.nan
            step_time[p, m], knots[p, m] = np.nan, 0
            continue
        coefficients[p, m] = other.coefficients * OUTPUT_MIRROR_SIGN
        phase[p, m] = pad(other.phase)
        u_ff[p, m] = pad(other.u_ff[:, u_perm] * u_sign)
        lam_ff[p, m] = pad(other.lam_ff[:, CONSTRAINT_MIRROR_PERM] * CONSTRAINT_MIRROR_SIGN)
        step_time[p, m], knots[p, m] = other.step_time_s, len(other.phase)
    point_index = np.array([list(index_of(fit.point).values()) for fit in fits], dtype=np.int64)
    return LibraryExport(
        axes=axes,
        point_axis_index=point_index,
        point_axis_value=np.array(
            [list(value_of(fit.point).values()) for fit in fits], dtype=float
        ),  # fmt: skip
        problem_keys=[fit.problem_key for fit in fits],
        stems=[stems.get(fit.problem_key, "") for fit in fits],
        step_time_s=step_time,
        coefficients=coefficients,
        num_knots=knots,
        phase=phase,
        u_ff=u_ff,
        lam_ff=lam_ff,
        stored_stance=STANCES[stored],
        actuator_names=names,
        constraint_names=list(CONSTRAINT_NAMES),
        mirror=_mirror_rule(names, u_perm, u_sign),
        skipped=[
            {
                "axis_index": index_of(e.point),
                "axis_value": value_of(e.point),
                "problem_key": e.problem_key,
                "stem": e.stem,
                "reason": f"{e.status}: {e.solver_status}",
            }
            for e in entries
            if e.status != "solved"
        ],
        library_folder=library.folder,
    )


def _mirror_rule(names: list[str], u_perm: np.ndarray, u_sign: np.ndarray) -> dict:
    """The left/right mirror as header JSON: ``mirrored[i] = sign[i] * stored[from[i]]``."""

    def rule(labels, perm, sign) -> list[dict]:
        return [{"name": labels[i], "from": labels[int(perm[i])], "sign": float(sign[i])}
                for i in range(len(labels))]  # fmt: skip

    outputs = rule(list(OUTPUT_NAMES), np.arange(len(OUTPUT_NAMES)), OUTPUT_MIRROR_SIGN)
    return {
        "description": (
            "the other stance is the stored one reflected through the pelvis's sagittal "
            "(x-z) plane: mirrored[name] = sign * stored[from] for every output, actuator "
            "and constraint; roll and yaw outputs change sign (outputs are named by stance "
            "and swing leg, so none swap), left and right motors swap and the hip roll and "
            "hip yaw torques change sign, the stance forces' world y components change sign "
            "and the two rods swap"
        ),
        "outputs": outputs,
        "actuators": rule(names, u_perm, u_sign),
        "constraints": rule(list(CONSTRAINT_NAMES), CONSTRAINT_MIRROR_PERM, CONSTRAINT_MIRROR_SIGN),
    }


def package_version(root: Path = REPO_ROOT) -> str | None:
    """gaitlib's version: the checkout's ``pyproject.toml`` when run from one, else the
    installed package's metadata (None if neither says)."""
    pyproject = root / "pyproject.toml"
    if pyproject.is_file():
        text = pyproject.read_text(encoding="utf-8")
        project = re.search(r"^\[project\](.*?)(?=^\[|\Z)", text, re.M | re.S)
        name = project and re.search(r'^name\s*=\s*"([^"]+)"', project.group(1), re.M)
        version = project and re.search(r'^version\s*=\s*"([^"]+)"', project.group(1), re.M)
        if name and version and name.group(1) == "gaitlib":
            return version.group(1)
    try:
        return importlib.metadata.version("gaitlib")
    except importlib.metadata.PackageNotFoundError:
        return None


def git_state(root: Path = REPO_ROOT) -> dict | None:
    """``{"commit": hex, "dirty": bool}`` of the git checkout at ``root``, or None if ``root``
    is not the top of a checkout or git is missing or fails. Dirty: ``git status
    --porcelain`` lists anything (untracked files included)."""

    def git(*args: str) -> str:
        done = subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True,
                              timeout=30, check=True)  # fmt: skip
        return done.stdout.strip()

    try:
        if Path(git("rev-parse", "--show-toplevel")).resolve() != Path(root).resolve():
            return None
        return {"commit": git("rev-parse", "HEAD"), "dirty": bool(git("status", "--porcelain"))}
    except (OSError, subprocess.SubprocessError):
        return None


def write_export(export: LibraryExport, out: Path | str) -> list[ExportedFile]:
    """Write ``export`` to folder ``out`` (created if missing): the data files, then the header.

    Returns:
        The written files, ``header.json`` last.

    Raises:
        OSError: the folder cannot be created or written.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / HEADER_NAME).unlink(missing_ok=True)
    written = [_write(out, NPZ_NAME, npz_bytes(export))]
    for name, text in csv_texts(export).items():
        written.append(_write(out, name, text.encode("utf-8")))
    header = header_fields(export, written)
    text = json.dumps(header, indent=2, allow_nan=False) + "\n"
    written.append(_write(out, HEADER_NAME, text.encode("utf-8")))
    return written


def _write(out: Path, name: str, data: bytes) -> ExportedFile:
    path = atomic_write_bytes(out / name, data)
    return ExportedFile(name, path, len(data), hashlib.sha256(data).hexdigest())


def _strings(values: Sequence[str]) -> np.ndarray:
    """A fixed-width unicode array (loads with ``allow_pickle=False``)."""
    return np.array(list(values), dtype=str)


def npz_bytes(export: LibraryExport) -> bytes:
    """The bytes of ``library.npz`` (see :data:`NPZ_ARRAYS`)."""
    buffer = io.BytesIO()
    arrays = {
        "format_version": np.array(EXPORT_FORMAT_VERSION, dtype=np.int64),
        "axis_names": _strings([a.name for a in export.axes]),
        "axis_units": _strings([a.unit for a in export.axes]),
        **{f"axis_{a.name}": np.array(a.values, dtype=float) for a in export.axes},
        "point_axis_index": export.point_axis_index,
        "point_axis_value": export.point_axis_value,
        "point_problem_key": _strings(export.problem_keys),
        "stance_names": _strings(STANCES),
        "output_names": _strings(OUTPUT_NAMES),
        "output_units": _strings(OUTPUT_UNITS),
        "actuator_names": _strings(export.actuator_names),
        "constraint_names": _strings(export.constraint_names),
        "step_time_s": export.step_time_s,
        "coefficients": export.coefficients,
        "num_knots": export.num_knots,
        "phase": export.phase,
        "u_ff": export.u_ff,
        "lam_ff": export.lam_ff,
    }
    # no object arrays: the file loads with allow_pickle=False (strings are fixed-width unicode)
    assert all(array.dtype != object for array in arrays.values())
    np.savez(buffer, **arrays)
    return buffer.getvalue()


def _point_columns(export: LibraryExport) -> list[str]:
    columns = ["point"]
    for axis in export.axes:
        columns += [f"{axis.name}_index", axis.name]
    return columns + ["stance"]


def _point_cells(export: LibraryExport, p: int, s: int) -> list:
    cells: list = [p]
    for a in range(len(export.axes)):
        cells += [int(export.point_axis_index[p, a]), float(export.point_axis_value[p, a])]
    return cells + [STANCES[s]]


def csv_texts(export: LibraryExport) -> dict[str, str]:
    """The CSV files by name (see :data:`CSV_COLUMNS`): long format, one value per row,
    numbers in Python's shortest round-trip form (they read back to the NPZ's exact floats)."""
    key = _point_columns(export)
    tables: dict[str, list[list]] = {
        "points.csv": [key + ["problem_key", "step_time_s", "degree", "num_knots"]],
        "coefficients.csv": [key + ["output", "unit", "bezier_index", "value"]],
        "phase.csv": [key + ["knot", "phase"]],
        "u_ff.csv": [key + ["knot", "phase", "actuator", "torque_Nm"]],
        "lam_ff.csv": [key + ["knot", "phase", "constraint", "force_N"]],
    }
    for p in range(export.num_points):
        for s in range(len(STANCES)):
            cells = _point_cells(export, p, s)
            n = int(export.num_knots[p, s])
            tables["points.csv"].append(cells + [export.problem_keys[p],
                                                 float(export.step_time_s[p, s]), export.degree,
                                                 n])  # fmt: skip
            for k in range(export.degree + 1 if n else 0):  # none for a stance not held
                for i, (name, unit) in enumerate(zip(OUTPUT_NAMES, OUTPUT_UNITS, strict=True)):
                    value = float(export.coefficients[p, s, k, i])
                    tables["coefficients.csv"].append(cells + [name, unit, k, value])
            for k in range(n):
                tau = float(export.phase[p, s, k])
                tables["phase.csv"].append(cells + [k, tau])
                for i, name in enumerate(export.actuator_names):
                    value = float(export.u_ff[p, s, k, i])
                    tables["u_ff.csv"].append(cells + [k, tau, name, value])
                for i, name in enumerate(export.constraint_names):
                    value = float(export.lam_ff[p, s, k, i])
                    tables["lam_ff.csv"].append(cells + [k, tau, name, value])
    texts = {}
    for name in CSV_NAMES:
        buffer = io.StringIO()
        csv.writer(buffer, lineterminator="\n").writerows(tables[name])
        texts[name] = buffer.getvalue()
    return texts


NPZ_ARRAYS = {
    "format_version": ([], "", "the export format version"),
    "axis_names": (["axis"], "", "grid axis names, in point_axis_* column order"),
    "axis_units": (["axis"], "", "their units"),
    "axis_<name>": (["value"], "axis unit", "the values of axis <name>, increasing"),
    "point_axis_index": (["point", "axis"], "", "each point's index into each axis's values"),
    "point_axis_value": (["point", "axis"], "axis unit", "each point's value on each axis"),
    "point_problem_key": (["point"], "", "the gait's problem key (GaitProblem.key())"),
    "stance_names": (["stance"], "", "stance order: right, left"),
    "output_names": (["output"], "", "the 9 virtual-constraint outputs"),
    "output_units": (["output"], "", "their units, rad or m"),
    "actuator_names": (["actuator"], "", "the 10 motors, in the plant's actuator order"),
    "constraint_names": (["constraint"], "", "the 7 stance constraints"),
    "step_time_s": (["point", "stance"], "s", "step time"),
    "coefficients": (["point", "stance", "bezier_index", "output"], "rad or m (output_units)",
                     "Bezier coefficients of the outputs over phase"),
    "num_knots": (["point", "stance"], "", "feedforward knots; entries past it are NaN"),
    "phase": (["point", "stance", "knot"], "1", "knot phases, 0 to 1, increasing"),
    "u_ff": (["point", "stance", "knot", "actuator"], "N m", "feedforward motor torques"),
    "lam_ff": (["point", "stance", "knot", "constraint"], "N",
               "stance constraint forces (multipliers of the world-frame constraint Jacobian)"),
}  # fmt: skip
"""The arrays of ``library.npz``: dimensions, unit, meaning."""

CSV_COLUMNS = {
    "point": "point index (row of the NPZ arrays' point dimension)",
    "<axis>_index": "the point's index into the axis's values",
    "<axis>": "the point's value on the axis (axis unit)",
    "stance": "right or left",
    "problem_key": "the gait's problem key",
    "step_time_s": "step time (s)",
    "degree": "Bezier degree of the outputs",
    "num_knots": "feedforward knots",
    "output": "output name",
    "unit": "the output's unit (rad or m)",
    "bezier_index": "coefficient index k, 0 to degree",
    "value": "Bezier coefficient (rad or m)",
    "knot": "knot index",
    "phase": "knot phase (0 to 1)",
    "actuator": "motor name",
    "torque_Nm": "feedforward motor torque (N m)",
    "constraint": "stance constraint name",
    "force_N": "stance constraint force (N)",
}
"""Columns of the CSV files; a point's key columns are ``point``, then ``<axis>_index`` and
``<axis>`` for every axis in order, then ``stance``."""


def header_fields(export: LibraryExport, files: Sequence[ExportedFile]) -> dict:
    """The content of ``header.json``: format, provenance, grid, conventions, file checksums."""
    folder = export.library_folder
    manifest = None if folder is None else Path(folder) / MANIFEST_NAME
    names = list(OUTPUT_NAMES)
    return {
        "format": EXPORT_FORMAT,
        "format_version": EXPORT_FORMAT_VERSION,
        "created_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "gaitlib": {"version": package_version(), "git": git_state()},
        "source": {
            "library_folder": None if folder is None else str(Path(folder).resolve()),
            "manifest_sha256": sha256_file(manifest) if manifest and manifest.is_file() else None,
        },
        "axes": [
            {"name": a.name, "unit": a.unit, "values": list(a.values), "description": a.description}
            for a in export.axes
        ],  # fmt: skip
        "stances": [
            {"name": name, "source": "stored" if name == export.stored_stance else "mirrored"}
            for name in STANCES
        ],
        "points": [
            {
                "point": p,
                "axis_index": {
                    a.name: int(export.point_axis_index[p, j]) for j, a in enumerate(export.axes)
                },
                "axis_value": {
                    a.name: float(export.point_axis_value[p, j]) for j, a in enumerate(export.axes)
                },
                "problem_key": export.problem_keys[p],
                "stem": export.stems[p],
            }
            for p in range(export.num_points)
        ],  # fmt: skip
        "skipped": export.skipped,
        "outputs": [{"name": n, "unit": u} for n, u in zip(names, OUTPUT_UNITS, strict=True)],
        "actuators": [{"name": n, "unit": "N m"} for n in export.actuator_names],
        "constraints": [{"name": n, "unit": "N"} for n in export.constraint_names],
        "bezier_degree": export.degree,
        "conventions": {
            "phase": "tau = t / step_time_s in [0, 1], t from the step's start (touchdown)",
            "outputs": (
                "h_i(tau) = sum_{k=0..n} C(n,k) tau^k (1-tau)^(n-k) c[k,i]; dh_i/dtau = "
                "n sum_{k=0..n-1} C(n-1,k) tau^k (1-tau)^(n-1-k) (c[k+1,i] - c[k,i]); "
                "n = bezier_degree; outputs as gaitlib's cassie_model.outputs defines them "
                "for the stance leg"
            ),
            "feedforward": (
                "u_ff and lam_ff are linear in phase between knots; lam_ff are the stance "
                "toe points' world-frame forces (front x y z, rear y z) and the two achilles "
                "rods' forces along the rods"
            ),
            "grid": (
                "gaitlib interpolates coefficients and feedforward multilinearly: between "
                "the two stored vy_mps around the query, at each between the two stored "
                "step_height_m, and at each (vy_mps, step_height_m) line between the two of "
                "that line's own vx_mps around it (a refined line holds more speeds); each "
                "axis is held at its end outside"
            ),
        },
        "mirror": export.mirror,
        "arrays": {
            name: {"dims": dims, "unit": unit, "description": text}
            for name, (dims, unit, text) in NPZ_ARRAYS.items()
        },
        "csv_columns": CSV_COLUMNS,
        "files": [{"name": f.name, "bytes": f.size_bytes, "sha256": f.sha256} for f in files],
    }
