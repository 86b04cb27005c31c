"""What a library build solves, and in which order: axis specs and warm-start chains.

Speeds (and step heights) are given as an inclusive range ``start:stop:step`` (``-1:1:0.1`` is
21 speeds) or a comma list (``0,0.5,1``), in m/s (m), rounded to 1e-9 so that ``0.1 * 3``
reads ``0.3``.

Gaits are solved outward from the speed nearest zero: that centre gait first (cold), then
one chain of increasing and one of decreasing speeds, each gait warm-started from the previous
one of its chain. The chains are independent of each other once the centre is solved, so they
run in parallel; :func:`split_jobs` shares them out over the workers. On a grid of speeds, step
heights and lateral speeds (:func:`grid_plan`) that is the line at the step height and lateral
speed nearest zero; then, at every speed, one chain up and one down the step heights, seeded by
that line's gait; then, at every speed and step height, one chain up and one down the lateral
speeds: each gait starts from its nearest solved neighbour on the grid.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

from optimize.config import LATERAL_SPEED_RANGE_MPS, SPEED_RANGE_MPS, STEP_HEIGHT_RANGE_M
from optimize.gait import gait_file_stem

SPEED_DECIMALS = 9
"""Speeds are rounded to 1e-9 m/s."""
MAX_SPEEDS = 10_000


class SpeedSpecError(ValueError):
    """A ``--speeds`` (or ``--step-height``) specification that cannot be read or leaves the
    feasible range."""


class GridPoint(NamedTuple):
    """A gait's place in the library's space, one value per
    :data:`optimize.config.GRID_AXES` axis, in that order."""

    speed_mps: float
    lateral_speed_mps: float = 0.0
    step_height_m: float = 0.0

    @property
    def stem(self) -> str:
        """The gait's file stem (:func:`optimize.gait.gait_file_stem`)."""
        return gait_file_stem(**self._asdict())

    @property
    def line(self) -> tuple[float, float]:
        """The point's axes other than speed: the speed line it lies on."""
        return self.lateral_speed_mps, self.step_height_m

    @property
    def label(self) -> str:
        """``+0.30 m/s``, with the other axes where they are not 0 (``, h +0.10 m``).

        >>> GridPoint(0.3).label, GridPoint(-0.5, step_height_m=0.1).label
        ('+0.30 m/s', '-0.50 m/s, h +0.10 m')
        """
        text = f"{self.speed_mps:+.2f} m/s"
        if self.lateral_speed_mps != 0.0:
            text += f", vy {self.lateral_speed_mps:+.2f} m/s"
        if self.step_height_m != 0.0:
            text += f", h {self.step_height_m:+.2f} m"
        return text


@dataclass(frozen=True)
class Chain:
    """Speeds (or grid points) solved one after another, each warm-started from the last
    success before it."""

    seed_mps: float | GridPoint | None
    """The speed (point) whose gait warm-starts the first one (None: a cold start)."""
    speeds_mps: tuple
    """The speeds (m/s) or :class:`GridPoint` of the chain, in solving order."""


@dataclass(frozen=True)
class BuildPlan:
    """The centre speed (solved first) and the outward chains seeded by it."""

    centre_mps: float
    chains: tuple[Chain, ...]

    @property
    def speeds_mps(self) -> list[float]:
        """Every speed of the plan, increasing."""
        return sorted([self.centre_mps, *(v for chain in self.chains for v in chain.speeds_mps)])


def _number(text: str, spec: str, what: str = "speeds") -> float:
    try:
        value = float(text)
    except ValueError:
        raise SpeedSpecError(f"{what} {spec!r}: {text.strip()!r} is not a number") from None
    if not math.isfinite(value):
        raise SpeedSpecError(f"{what} {spec!r}: {text.strip()!r} is not a finite number")
    return value


def _rounded(value: float) -> float:
    return round(value, SPEED_DECIMALS) + 0.0  # + 0.0 turns -0.0 into 0.0


def parse_speeds(spec: str) -> list[float]:
    """Speeds (m/s, increasing) of a range ``start:stop:step`` or a comma list.

    Raises:
        SpeedSpecError: malformed text, an empty, decreasing or zero-step range, repeated
            speeds, speeds that share a file stem, or speeds outside
            :data:`optimize.config.SPEED_RANGE_MPS`.

    >>> parse_speeds("0:0.3:0.1")
    [0.0, 0.1, 0.2, 0.3]
    >>> len(parse_speeds("-1:1:0.1")), parse_speeds("0.5, -0.5")
    (21, [-0.5, 0.5])
    """
    return _parse_axis(spec, what="speeds", unit="m/s", limits=SPEED_RANGE_MPS)


def parse_step_heights(spec: str) -> list[float]:
    """Step heights (m, increasing) of a range or a comma list, as :func:`parse_speeds`,
    within :data:`optimize.config.STEP_HEIGHT_RANGE_M`.

    >>> parse_step_heights("-0.1:0.1:0.05")
    [-0.1, -0.05, 0.0, 0.05, 0.1]
    """
    return _parse_axis(spec, what="step heights", unit="m", limits=STEP_HEIGHT_RANGE_M)


def parse_lateral_speeds(spec: str) -> list[float]:
    """Lateral speeds (m/s, increasing) of a range or a comma list, as :func:`parse_speeds`,
    within :data:`optimize.config.LATERAL_SPEED_RANGE_MPS`.

    >>> parse_lateral_speeds("-0.3:0.3:0.1")
    [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3]
    """
    return _parse_axis(spec, what="lateral speeds", unit="m/s", limits=LATERAL_SPEED_RANGE_MPS)


def _parse_axis(spec: str, *, what: str, unit: str, limits: tuple[float, float]) -> list[float]:
    text = spec.strip()
    if not text:
        raise SpeedSpecError(f"no {what} given")
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise SpeedSpecError(f"{what} {spec!r}: a range is start:stop:step")
        start, stop, step = (_number(part, spec, what) for part in parts)
        if step <= 0:
            raise SpeedSpecError(f"{what} {spec!r}: the step must be positive")
        if stop < start:
            raise SpeedSpecError(f"{what} {spec!r}: the range decreases (stop < start)")
        count = math.floor((stop - start) / step + 1e-9) + 1
        if count > MAX_SPEEDS:
            raise SpeedSpecError(f"{what} {spec!r}: {count} values, more than {MAX_SPEEDS}")
        values = [_rounded(start + i * step) for i in range(count)]
    else:
        values = [_rounded(_number(part, spec, what)) for part in text.split(",")]
    lo, hi = limits
    name = what.removesuffix("s")
    outside = [v for v in values if not lo <= v <= hi]
    if outside:
        raise SpeedSpecError(f"{name} {outside[0]} {unit} is outside [{lo}, {hi}] {unit}")
    repeated = [v for v, n in Counter(values).items() if n > 1]
    if repeated:
        raise SpeedSpecError(f"{name} {repeated[0]} {unit} is given twice")
    stems: dict[str, float] = {}
    for v in values:
        other = stems.setdefault(gait_file_stem(v), v)
        if other != v:
            raise SpeedSpecError(
                f"{what} {other} and {v} {unit} share the file name {gait_file_stem(v)} "
                f"(the library keeps {what} 0.01 {unit} apart)"
            )
    return sorted(values)


def warm_start_chains(speeds_mps: list[float]) -> BuildPlan:
    """The centre speed (nearest zero, the lower on a tie) and the chains outward from it.

    >>> plan = warm_start_chains([-0.2, -0.1, 0.0, 0.1])
    >>> plan.centre_mps, [(c.seed_mps, c.speeds_mps) for c in plan.chains]
    (0.0, [(0.0, (0.1,)), (0.0, (-0.1, -0.2))])
    """
    if not speeds_mps:
        raise ValueError("no speeds to plan")
    speeds = sorted(speeds_mps)
    centre = min(speeds, key=lambda v: (abs(v), v))
    up = tuple(v for v in speeds if v > centre)
    down = tuple(v for v in reversed(speeds) if v < centre)
    return BuildPlan(centre, tuple(Chain(centre, c) for c in (up, down) if c))


@dataclass(frozen=True)
class GridPlan:
    """A build over a grid of speeds and step heights, in phases run one after another; the
    chains of a phase run in parallel, seeded by gaits of earlier phases."""

    centre: GridPoint
    phases: tuple[tuple[Chain, ...], ...]
    """The centre alone, then the speed chains of the centre's line, then the step-height
    chains from it at every speed, then the lateral-speed chains at every speed and step
    height."""

    @property
    def points(self) -> list[GridPoint]:
        """Every point of the plan, by line then speed."""
        points = [p for phase in self.phases for chain in phase for p in chain.speeds_mps]
        return sorted(points, key=lambda p: (p.line, p.speed_mps))


def grid_plan(
    speeds_mps: Sequence[float],
    step_heights_m: Sequence[float] = (0.0,),
    lateral_speeds_mps: Sequence[float] = (0.0,),
) -> GridPlan:
    """The phases of a build over ``speeds_mps`` x ``step_heights_m`` x ``lateral_speeds_mps``
    (module docstring).

    >>> plan = grid_plan([0.0, 0.1], [0.0, 0.05])
    >>> [[(c.seed_mps and c.seed_mps.label, [p.label for p in c.speeds_mps]) for c in phase]
    ...  for phase in plan.phases]  # doctest: +NORMALIZE_WHITESPACE
    [[(None, ['+0.00 m/s'])], [('+0.00 m/s', ['+0.10 m/s'])],
     [('+0.00 m/s', ['+0.00 m/s, h +0.05 m']), ('+0.10 m/s', ['+0.10 m/s, h +0.05 m'])]]
    """
    line = warm_start_chains(list(speeds_mps))
    heights = warm_start_chains(list(step_heights_m))
    laterals = warm_start_chains(list(lateral_speeds_mps))
    h0, y0 = heights.centre_mps, laterals.centre_mps
    centre = GridPoint(line.centre_mps, y0, h0)
    speed_chains = tuple(
        Chain(GridPoint(c.seed_mps, y0, h0), tuple(GridPoint(v, y0, h0) for v in c.speeds_mps))
        for c in line.chains
    )  # fmt: skip
    height_chains = tuple(
        Chain(GridPoint(v, y0, h0), tuple(GridPoint(v, y0, h) for h in c.speeds_mps))
        for v in line.speeds_mps
        for c in heights.chains
    )  # fmt: skip
    lateral_chains = tuple(
        Chain(GridPoint(v, y0, h), tuple(GridPoint(v, y, h) for y in c.speeds_mps))
        for v in line.speeds_mps
        for h in heights.speeds_mps
        for c in laterals.chains
    )  # fmt: skip
    phases = ((Chain(None, (centre,)),), speed_chains, height_chains, lateral_chains)
    return GridPlan(centre, tuple(phase for phase in phases if phase))


def split_jobs(chains: tuple[Chain, ...] | list[Chain], workers: int) -> list[list[Chain]]:
    """Share the chains out over at most ``workers`` jobs, balancing their speed counts.

    Each job runs its chains one after another; the jobs run in parallel. A chain is never
    cut: its tail would lose its warm start. So more workers than chains stay idle.

    >>> jobs = split_jobs([Chain(0.0, (0.1, 0.2, 0.3)), Chain(0.0, (-0.1,))], 1)
    >>> [[c.speeds_mps for c in job] for job in jobs]
    [[(0.1, 0.2, 0.3), (-0.1,)]]
    """
    if workers < 1:
        raise ValueError(f"{workers} workers: at least 1 is needed")
    jobs: list[list[Chain]] = [[] for _ in range(min(workers, len(chains)))]
    for chain in sorted(chains, key=lambda c: -len(c.speeds_mps)):
        min(jobs, key=lambda job: sum(len(c.speeds_mps) for c in job)).append(chain)
    return jobs


def attach_speed_values(argv: Sequence[str], options: Sequence[str]) -> list[str]:
    """``argv`` with every ``OPTION -VALUE`` of ``options`` joined into ``OPTION=-VALUE``.

    argparse takes a value that starts with ``-`` (``--speeds -1:1:0.1``) for an option;
    joined, it is read as the option's value.

    >>> attach_speed_values(["--speeds", "-1:1:0.1", "--json"], ["--speeds"])
    ['--speeds=-1:1:0.1', '--json']
    """
    out: list[str] = []
    for arg in argv:
        if (
            out
            and out[-1] in options
            and len(arg) > 1
            and arg[0] == "-"
            and arg[1] in "0123456789."
        ):
            out[-1] = f"{out[-1]}={arg}"
        else:
            out.append(arg)
    return out
