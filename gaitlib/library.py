"""A built gait library: its gaits and fits over speed, and interpolation between them.

Between two stored speeds the virtual-constraint curves are interpolated linearly in speed
(the Bezier coefficients are, which is the same as interpolating the curves, since a curve
is linear in its coefficients); outside the stored range they are held at the nearest end and
the result says so. Feedforward torques and forces are interpolated linearly in phase
(first-order hold between knots) and then in speed. Phases are ``tau = t / step_time_s``,
clipped to [0, 1].
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from gaitlib import bezier
from gaitlib.manifest import MANIFEST_NAME, Manifest, ManifestEntry, ManifestError, verify
from gaitlib.virtual_constraints import GaitFit
from optimize.gait import Gait


class CacheIntegrityError(ValueError):
    """A cache file that is missing or whose checksum differs from the manifest's."""


class LibraryUnusableError(ValueError):
    """A library folder that cannot be walked on (the message says why, in one line)."""


class GaitLibrary:
    """Solved gaits over speed with their fits.

    Args:
        fits: one fit per speed (any order; one stance and one Bezier degree).
        folder: the cache folder holding the gaits (needed by :meth:`gait` only).
        entries: the folder's manifest entries, failed ones included (for reports).
        gaits: the fitted gaits themselves, for :meth:`gait` without a folder.

    Raises:
        ValueError: repeated speeds, mixed stances or mixed degrees.
    """

    def __init__(
        self,
        fits: Sequence[GaitFit],
        *,
        folder: Path | None = None,
        entries: Sequence[ManifestEntry] = (),
        gaits: Sequence[Gait] = (),
    ) -> None:
        self.fits = sorted(fits, key=lambda fit: fit.speed_mps)
        self._gaits = {gait.problem.key(): gait for gait in gaits}
        self.folder = None if folder is None else Path(folder)
        self.entries = sorted(entries, key=lambda entry: entry.speed_mps)
        self._speeds = np.array([fit.speed_mps for fit in self.fits], dtype=float)
        if np.unique(self._speeds).size != self._speeds.size:
            raise ValueError(f"repeated speeds in the library: {self._speeds.tolist()}")
        if len({fit.stance for fit in self.fits}) > 1:
            raise ValueError("the library mixes left- and right-stance gaits")
        if len({fit.degree for fit in self.fits}) > 1:
            raise ValueError("the library mixes Bezier degrees")

    @classmethod
    def load(cls, path: Path | str) -> GaitLibrary:
        """Read the library in cache folder ``path``, checking every file's checksum.

        Raises:
            FileNotFoundError: the folder has no manifest.
            gaitlib.manifest.ManifestError: the manifest is malformed.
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
        """The stored speeds (m/s), increasing."""
        return self._speeds.copy()

    def nearest(self, speed_mps: float) -> GaitFit:
        """The fit at the stored speed nearest ``speed_mps`` (the lower one on a tie)."""
        self._require_gaits()
        return self.fits[int(np.argmin(np.abs(self._speeds - speed_mps)))]

    def gait(self, speed_mps: float) -> Gait:
        """The stored gait at the speed nearest ``speed_mps`` (re-verified before reading,
        unless it was given in memory).

        Raises:
            LookupError: the library has no gaits, or neither the gait nor a folder.
            CacheIntegrityError: its files changed since the library was loaded.
        """
        fit = self.nearest(speed_mps)
        if fit.problem_key in self._gaits:
            return self._gaits[fit.problem_key]
        if self.folder is None:
            raise LookupError("this library has no cache folder to read gaits from")
        entry = next(e for e in self.entries if e.problem_key == fit.problem_key)
        _check(entry, self.folder)
        return Gait.load(self.folder / entry.stem)

    def outputs(self, speed_mps: float, tau: float) -> tuple[np.ndarray, np.ndarray, bool]:
        """Desired outputs at a speed and phase.

        Args:
            speed_mps: commanded speed (m/s).
            tau: phase (clipped to [0, 1]).

        Returns:
            ``(h_d, dh_d/dtau, clamped)``: the 9 outputs (rad or m), their phase derivatives,
            and whether ``speed_mps`` was outside the stored range (then the end gait is used).
        """
        (i, j, w), clamped = self._bracket(speed_mps)
        coefficients = (1.0 - w) * self.fits[i].coefficients + w * self.fits[j].coefficients
        h, dh = bezier.evaluate(coefficients, float(np.clip(tau, 0.0, 1.0)))
        return h, dh, clamped

    def feedforward(self, speed_mps: float, tau: float) -> tuple[np.ndarray, np.ndarray]:
        """Feedforward motor torques (10, N m) and stance forces (7, N) at a speed and phase.

        Linear in phase between knots, then linear in speed; held outside the stored speeds.
        """
        (i, j, w), _ = self._bracket(speed_mps)
        tau = float(np.clip(tau, 0.0, 1.0))
        u_i, lam_i = _profiles_at(self.fits[i], tau)
        u_j, lam_j = _profiles_at(self.fits[j], tau)
        return (1.0 - w) * u_i + w * u_j, (1.0 - w) * lam_i + w * lam_j

    def _require_gaits(self) -> None:
        if not self.fits:
            raise LookupError("the library has no solved gaits")

    def _bracket(self, speed_mps: float) -> tuple[tuple[int, int, float], bool]:
        """Indices of the stored speeds around ``speed_mps``, the weight of the upper one,
        and whether the speed was clamped to the stored range."""
        self._require_gaits()
        return speed_bracket(self._speeds, speed_mps)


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


def _profiles_at(fit: GaitFit, tau: float) -> tuple[np.ndarray, np.ndarray]:
    def hold(x: np.ndarray) -> np.ndarray:
        return np.array([np.interp(tau, fit.phase, column) for column in x.T])

    return hold(fit.u_ff), hold(fit.lam_ff)


def _check(entry: ManifestEntry, folder: Path) -> None:
    problems = verify(entry, folder)
    if problems:
        raise CacheIntegrityError(f"{folder}: {'; '.join(problems)}")
