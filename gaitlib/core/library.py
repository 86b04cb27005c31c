"""A built gait library: its gaits and fits over speed, and interpolation between them.

Between two stored speeds the virtual-constraint curves are interpolated linearly in speed
(the Bezier coefficients are, which is the same as interpolating the curves, since a curve
is linear in its coefficients); outside the stored range they are held at the nearest end and
the result says so. Feedforward torques and forces are interpolated linearly in phase
(first-order hold between knots) and then in speed. Phases are ``tau = t / step_time_s``,
clipped to [0, 1].
"""

from __future__ import annotations

import bisect
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gaitlib.core import bezier
from gaitlib.core.manifest import MANIFEST_NAME, Manifest, ManifestEntry, ManifestError, verify
from gaitlib.core.virtual_constraints import GaitFit
from optimize.gait import Gait


class CacheIntegrityError(ValueError):
    """A cache file that is missing or whose checksum differs from the manifest's."""


class LibraryUnusableError(ValueError):
    """A library folder that cannot be walked on (the message says why, in one line)."""


@dataclass(frozen=True)
class SpeedSlice:
    """A gait library at one speed (right stance): desired outputs and feedforward by phase.

    Attributes:
        speed_mps: the speed it was taken at (m/s).
        clamped: whether that speed was outside the stored range (the end gait is used).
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
        """The stored speeds (m/s), increasing."""
        return self._speeds.copy()

    def nearest(self, speed_mps: float) -> GaitFit:
        """The fit at the stored speed nearest ``speed_mps`` (the lower one on a tie)."""
        self._require_gaits()
        return self.fits[int(np.argmin(np.abs(self._speeds - speed_mps)))]

    def gait(self, speed_mps: float) -> Gait:
        """The stored gait at the speed nearest ``speed_mps``: verified against the manifest
        when first read, then kept in memory (as a gait given in memory is).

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
        gait = self._gaits[fit.problem_key] = Gait.load(self.folder / entry.stem)
        return gait

    def at_speed(self, speed_mps: float) -> SpeedSlice:
        """The library at one speed: outputs and feedforward as functions of phase only.

        Args:
            speed_mps: commanded speed (m/s); held at the nearest stored speed outside the
                stored range (the slice says so in ``clamped``).
        """
        (i, j, w), clamped = self._bracket(speed_mps)
        low, high = self.fits[i], self.fits[j]
        phase = np.union1d(low.phase, high.phase)

        def blend(profile_low: np.ndarray, profile_high: np.ndarray) -> np.ndarray:
            # a blend of two first-order holds is the first-order hold on the union of knots
            def at(fit: GaitFit, profile: np.ndarray) -> np.ndarray:
                return np.column_stack([np.interp(phase, fit.phase, c) for c in profile.T])

            return (1.0 - w) * at(low, profile_low) + w * at(high, profile_high)

        return SpeedSlice(
            speed_mps=float(speed_mps),
            clamped=clamped,
            coefficients=(1.0 - w) * low.coefficients + w * high.coefficients,
            phase=phase,
            u_ff=blend(low.u_ff, high.u_ff),
            lam_ff=blend(low.lam_ff, high.lam_ff),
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


def _check(entry: ManifestEntry, folder: Path) -> None:
    problems = verify(entry, folder)
    if problems:
        raise CacheIntegrityError(f"{folder}: {'; '.join(problems)}")
