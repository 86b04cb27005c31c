"""A built gait library: its gaits and fits over a grid, and interpolation between them.

The grid's axes are :data:`optimize.config.GRID_AXES` (speed, lateral speed, step height).
Between stored gaits the virtual-constraint curves are interpolated multilinearly (the Bezier
coefficients are, which is the same as interpolating the curves, since a curve is linear in
its coefficients): linearly in speed along each stored speed line, then linearly between the
two stored lines around the asked step height (and lateral speed). Each line may have speeds
of its own (the flat line finer than the rest). Outside the stored range of an axis the
nearest end is held and the result names the axis. Feedforward torques and forces are
interpolated linearly in phase (first-order hold between knots) and then over the grid as
the curves are. Phases are ``tau = t / step_time_s``, clipped to [0, 1].
"""

from __future__ import annotations

import bisect
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gaitlib.core import bezier
from gaitlib.core.manifest import (
    MANIFEST_NAME,
    Manifest,
    ManifestEntry,
    ManifestError,
    entry_order,
    verify,
)
from gaitlib.core.virtual_constraints import GaitFit
from optimize.config import GRID_AXES
from optimize.gait import Gait


class CacheIntegrityError(ValueError):
    """A cache file that is missing or whose checksum differs from the manifest's."""


class LibraryUnusableError(ValueError):
    """A library folder that cannot be walked on (the message says why, in one line)."""


@dataclass(frozen=True)
class SpeedSlice:
    """A gait library at one grid point (right stance): desired outputs and feedforward by
    phase.

    Attributes:
        speed_mps: the speed it was taken at (m/s).
        clamped: whether that point was outside the stored range on some axis (the nearest
            end is used there; ``clamped_axes`` names them).
        coefficients: Bezier coefficients of the 9 outputs, ``(degree + 1, 9)`` (rad or m).
        phase: knot phases of the feedforward profiles (increasing, in [0, 1]).
        u_ff: feedforward motor torques at those phases, ``(len(phase), 10)`` (N m).
        lam_ff: stance constraint forces at those phases, ``(len(phase), 7)`` (N).
    """

    speed_mps: float
    clamped: bool
    coefficients: np.ndarray
    phase: np.ndarray
    u_ff: np.ndarray
    lam_ff: np.ndarray
    step_height_m: float = 0.0
    """The step height it was taken at (m)."""
    clamped_axes: tuple[str, ...] = ()
    """The :data:`optimize.config.GRID_AXES` axes on which the point was outside the stored
    range."""

    def __post_init__(self) -> None:
        # the curves in powers of tau (one power vector per evaluation), value and rate
        monomial = bezier.monomial_coefficients(np.asarray(self.coefficients, dtype=float))
        powers = np.arange(len(monomial), dtype=float)
        object.__setattr__(self, "_monomial", monomial)
        object.__setattr__(self, "_monomial_rate", (powers[1:, None] * monomial[1:]))
        object.__setattr__(self, "_powers", powers)
        object.__setattr__(self, "_phase_list", np.asarray(self.phase).tolist())
        object.__setattr__(self, "_ff", np.hstack([self.u_ff, self.lam_ff]))

    def outputs(self, tau: float) -> tuple[np.ndarray, np.ndarray]:
        """``(h_d (9,), dh_d/dtau (9,))`` at phase ``tau`` (clipped to [0, 1])."""
        tau = min(max(float(tau), 0.0), 1.0)
        t = tau**self._powers
        return t @ self._monomial, t[:-1] @ self._monomial_rate

    def feedforward(self, tau: float) -> tuple[np.ndarray, np.ndarray]:
        """``(u_ff (10,) N m, lam_ff (7,) N)`` at phase ``tau`` (clipped to [0, 1]), linear
        between knots."""
        tau = min(max(float(tau), 0.0), 1.0)
        k = min(bisect.bisect_right(self._phase_list, tau), len(self.phase) - 1)
        k = max(k, 1)
        phases = self._phase_list
        w = (tau - phases[k - 1]) / (phases[k] - phases[k - 1])
        both = (1.0 - w) * self._ff[k - 1] + w * self._ff[k]
        nu = self.u_ff.shape[1]
        return both[:nu], both[nu:]


class GaitLibrary:
    """Solved gaits over a grid with their fits.

    Args:
        fits: one fit per grid point (any order; one stance and one Bezier degree).
        folder: the cache folder holding the gaits (needed by :meth:`gait` only).
        entries: the folder's manifest entries, failed ones included (for reports).
        gaits: the fitted gaits themselves, for :meth:`gait` without a folder.

    Raises:
        ValueError: repeated grid points, mixed stances or mixed degrees.
    """

    def __init__(
        self,
        fits: Sequence[GaitFit],
        *,
        folder: Path | None = None,
        entries: Sequence[ManifestEntry] = (),
        gaits: Sequence[Gait] = (),
    ) -> None:
        self.fits = sorted(fits, key=entry_order)
        self._gaits = {gait.problem.key(): gait for gait in gaits}
        self.folder = None if folder is None else Path(folder)
        self.entries = sorted(entries, key=entry_order)
        self._points = np.array([[fit.point[a] for a in GRID_AXES] for fit in self.fits],
                                dtype=float).reshape(-1, len(GRID_AXES))  # fmt: skip
        self._speeds = np.unique(self._points[:, 0])
        if len(np.unique(self._points, axis=0)) != len(self._points):
            raise ValueError(f"repeated grid points in the library: {self._points.tolist()}")
        if len({fit.stance for fit in self.fits}) > 1:
            raise ValueError("the library mixes left- and right-stance gaits")
        if len({fit.degree for fit in self.fits}) > 1:
            raise ValueError("the library mixes Bezier degrees")

    @classmethod
    def load(cls, path: Path | str) -> GaitLibrary:
        """Read the library in cache folder ``path``, checking every file's checksum.

        Raises:
            FileNotFoundError: the folder has no manifest.
            gaitlib.core.manifest.ManifestError: the manifest is malformed.
            CacheIntegrityError: a file is missing or altered (the message names it).
        """
        folder = Path(path)
        if not (folder / MANIFEST_NAME).is_file():
            raise FileNotFoundError(f"{folder} is not a gait library (no {MANIFEST_NAME})")
        manifest = Manifest.load(folder)
        entries = manifest.sorted_entries()
        fits = []
        for entry in entries:
            _check(entry, folder)
            if entry.status != "solved":
                continue
            fit = GaitFit.load(folder / entry.fit_name)
            if fit.problem_key != entry.problem_key:
                raise CacheIntegrityError(f"{entry.fit_name} belongs to another problem")
            fits.append(fit)
        return cls(fits, folder=folder, entries=entries)

    @classmethod
    def load_walkable(cls, path: Path | str) -> GaitLibrary:
        """:meth:`load`, and at least one solved gait.

        Raises:
            LibraryUnusableError: what :meth:`load` raises, or no solved gait (one line).
        """
        try:
            library = cls.load(path)
        except (OSError, ManifestError, CacheIntegrityError, ValueError, KeyError) as e:
            raise LibraryUnusableError(f"cannot load the gait library: {e}") from None
        if len(library.speeds) == 0:
            raise LibraryUnusableError(f"the gait library in {path} has no solved gaits")
        return library

    @property
    def speeds(self) -> np.ndarray:
        """The stored speeds (m/s, on any line of the grid), increasing."""
        return self._speeds.copy()

    @property
    def step_heights(self) -> np.ndarray:
        """The stored step heights (m), increasing."""
        return np.unique(self._points[:, GRID_AXES_INDEX["step_height_m"]])

    @property
    def points(self) -> np.ndarray:
        """Every fit's grid point, ``(fits, len(GRID_AXES))``, in :attr:`fits` order."""
        return self._points.copy()

    def flat_line(self) -> GaitLibrary:
        """The gaits (and entries) at lateral speed 0 and step height 0: the speed line."""

        def flat(point: dict) -> bool:
            return point["lateral_speed_mps"] == 0.0 and point["step_height_m"] == 0.0

        return GaitLibrary([f for f in self.fits if flat(f.point)], folder=self.folder,
                           entries=[e for e in self.entries if flat(e.point)],
                           gaits=list(self._gaits.values()))  # fmt: skip

    @property
    def lateral_speeds(self) -> np.ndarray:
        """The stored lateral speeds (m/s), increasing."""
        return np.unique(self._points[:, GRID_AXES_INDEX["lateral_speed_mps"]])

    def nearest(self, speed_mps: float, step_height_m: float = 0.0,
                lateral_speed_mps: float = 0.0) -> GaitFit:  # fmt: skip
        """The fit at the stored point nearest (speed, step height, lateral speed): the
        nearest lateral speed first, then the nearest step height there, then the nearest
        speed on that line (the lower one on a tie)."""
        self._require_gaits()
        rows = np.arange(len(self.fits))
        for name, value in (
            ("lateral_speed_mps", lateral_speed_mps),
            ("step_height_m", step_height_m),
            ("speed_mps", speed_mps),
        ):
            column = self._points[rows, GRID_AXES_INDEX[name]]
            values = np.unique(column)
            rows = rows[column == values[int(np.argmin(np.abs(values - value)))]]
        return self.fits[int(rows[0])]

    def gait(self, speed_mps: float, step_height_m: float = 0.0,
             lateral_speed_mps: float = 0.0) -> Gait:  # fmt: skip
        """The stored gait nearest (speed, step height, lateral speed) (:meth:`nearest`):
        verified against the manifest when first read, then kept in memory (as a gait given
        in memory is).

        Raises:
            LookupError: the library has no gaits, or neither the gait nor a folder.
            CacheIntegrityError: its files changed since the library was loaded.
        """
        fit = self.nearest(speed_mps, step_height_m, lateral_speed_mps)
        if fit.problem_key in self._gaits:
            return self._gaits[fit.problem_key]
        if self.folder is None:
            raise LookupError("this library has no cache folder to read gaits from")
        entry = next(e for e in self.entries if e.problem_key == fit.problem_key)
        _check(entry, self.folder)
        gait = self._gaits[fit.problem_key] = Gait.load(self.folder / entry.stem)
        return gait

    def at_speed(self, speed_mps: float) -> SpeedSlice:
        """The library at one speed on flat ground (:meth:`at` at step height 0)."""
        return self.at(speed_mps)

    def at(self, speed_mps: float, step_height_m: float = 0.0,
           lateral_speed_mps: float = 0.0) -> SpeedSlice:  # fmt: skip
        """The library at one grid point: outputs and feedforward as functions of phase only.

        Args:
            speed_mps: commanded speed (m/s).
            step_height_m: height of the coming step (m).
            lateral_speed_mps: lateral speed (m/s, + left) of the right-stance step.

        Each axis is held at the nearest stored value outside its stored range (the slice
        names it in ``clamped_axes``).
        """
        self._require_gaits()
        query = {
            "speed_mps": float(speed_mps),
            "step_height_m": float(step_height_m),
            "lateral_speed_mps": float(lateral_speed_mps),
        }
        clamped: set[str] = set()
        weights = _weights(self._points, np.arange(len(self.fits)),
                           [query[a] for a in GRID_AXES], 0, clamped)  # fmt: skip
        fits = [(self.fits[i], w) for i, w in weights]
        phase = np.unique(np.concatenate([fit.phase for fit, _ in fits]))

        def blend(profile: str) -> np.ndarray:
            # a blend of first-order holds is the first-order hold on the union of knots
            return sum(w * np.column_stack([np.interp(phase, fit.phase, c)
                                            for c in getattr(fit, profile).T])
                       for fit, w in fits)  # fmt: skip

        axes = tuple(a for a in GRID_AXES if a in clamped)
        return SpeedSlice(
            speed_mps=float(speed_mps),
            clamped=bool(axes),
            coefficients=sum(w * fit.coefficients for fit, w in fits),
            phase=phase,
            u_ff=blend("u_ff"),
            lam_ff=blend("lam_ff"),
            step_height_m=float(step_height_m),
            clamped_axes=axes,
        )

    def outputs(self, speed_mps: float, tau: float) -> tuple[np.ndarray, np.ndarray, bool]:
        """Desired outputs at a speed and phase.

        Args:
            speed_mps: commanded speed (m/s).
            tau: phase (clipped to [0, 1]).

        Returns:
            ``(h_d, dh_d/dtau, clamped)``: the 9 outputs (rad or m), their phase derivatives,
            and whether ``speed_mps`` was outside the stored range (then the end gait is used).
        """
        at = self.at_speed(speed_mps)
        h, dh = at.outputs(tau)
        return h, dh, at.clamped

    def feedforward(self, speed_mps: float, tau: float) -> tuple[np.ndarray, np.ndarray]:
        """Feedforward motor torques (10, N m) and stance forces (7, N) at a speed and phase.

        Linear in phase between knots, then linear in speed; held outside the stored speeds.
        """
        return self.at_speed(speed_mps).feedforward(tau)

    def _require_gaits(self) -> None:
        if not self.fits:
            raise LookupError("the library has no solved gaits")


GRID_AXES_INDEX = {name: i for i, name in enumerate(GRID_AXES)}


_INTERPOLATION_ORDER = (GRID_AXES_INDEX["lateral_speed_mps"], GRID_AXES_INDEX["step_height_m"],
                        GRID_AXES_INDEX["speed_mps"])  # fmt: skip
"""Grid columns in the order :func:`_weights` brackets them, outermost first."""


def _weights(points: np.ndarray, rows: np.ndarray, query: list[float], depth: int,
             clamped: set[str]) -> list[tuple[int, float]]:  # fmt: skip
    """Multilinear weights ``(row, weight)`` of the stored ``points[rows]`` at ``query``.

    Along the column :data:`_INTERPOLATION_ORDER` ``[depth]``: linear between the two stored
    values around the query (held at the nearest end outside them, the axis then added to
    ``clamped``), each of the two sub-grids at those values weighted the same way over the
    next column, speed last. On a full grid this is multilinear interpolation; a line may
    have its own speeds.
    """
    column = _INTERPOLATION_ORDER[depth]
    values = np.unique(points[rows, column])
    (i, j, w), out = speed_bracket(values, query[column])
    if out:
        clamped.add(list(GRID_AXES)[column])
    ends = [(values[i], 1.0 - w), (values[j], w)] if j != i else [(values[i], 1.0)]
    result = []
    for value, weight in ends:
        sub = rows[points[rows, column] == value]
        if depth == len(_INTERPOLATION_ORDER) - 1:
            result.append((int(sub[0]), weight))
        else:
            result += [(r, weight * x)
                       for r, x in _weights(points, sub, query, depth + 1, clamped)]  # fmt: skip
    return result


def speed_bracket(speeds_mps: np.ndarray, speed_mps: float) -> tuple[tuple[int, int, float], bool]:
    """Indices ``(i, j)`` of the increasing ``speeds_mps`` around ``speed_mps``, the weight
    ``w`` of ``j`` for linear interpolation, and whether the speed was clamped to the range
    (then ``i == j`` is the nearest end).

    >>> speed_bracket(np.array([0.0, 0.5, 1.0]), 0.75)
    ((1, 2, 0.5), False)
    >>> speed_bracket(np.array([0.0, 0.5, 1.0]), 1.5)
    ((2, 2, 0.0), True)
    """
    s, last = speeds_mps, len(speeds_mps) - 1
    if speed_mps <= s[0]:
        return (0, 0, 0.0), bool(speed_mps < s[0])
    if speed_mps >= s[last]:
        return (last, last, 0.0), bool(speed_mps > s[last])
    j = int(np.searchsorted(s, speed_mps, side="right"))
    return (j - 1, j, float((speed_mps - s[j - 1]) / (s[j] - s[j - 1]))), False


def _check(entry: ManifestEntry, folder: Path) -> None:
    problems = verify(entry, folder)
    if problems:
        raise CacheIntegrityError(f"{folder}: {'; '.join(problems)}")
