"""What a library build solves, and in which order: speed specs and warm-start chains.

Speeds are given as an inclusive range ``start:stop:step`` (``-1:1:0.1`` is 21 speeds) or a
comma list (``0,0.5,1``), in m/s, rounded to 1e-9 m/s so that ``0.1 * 3`` reads ``0.3``.

Gaits are solved outward from the speed nearest zero: that centre gait first (cold), then
one chain of increasing and one of decreasing speeds, each gait warm-started from the previous
one of its chain. The chains are independent of each other once the centre is solved, so they
run in parallel; :func:`split_jobs` shares them out over the workers.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

from optimize.config import SPEED_RANGE_MPS
from optimize.gait import gait_file_stem

SPEED_DECIMALS = 9
"""Speeds are rounded to 1e-9 m/s."""
MAX_SPEEDS = 10_000


class SpeedSpecError(ValueError):
    """A ``--speeds`` specification that cannot be read or leaves the feasible range."""


@dataclass(frozen=True)
class Chain:
    """Speeds solved one after another, each warm-started from the last success before it."""

    seed_mps: float | None
    """The speed whose gait warm-starts the first speed (None: a cold start)."""
    speeds_mps: tuple[float, ...]


@dataclass(frozen=True)
class BuildPlan:
    """The centre speed (solved first) and the outward chains seeded by it."""

    centre_mps: float
    chains: tuple[Chain, ...]

    @property
    def speeds_mps(self) -> list[float]:
        """Every speed of the plan, increasing."""
        return sorted([self.centre_mps, *(v for chain in self.chains for v in chain.speeds_mps)])


def _number(text: str, spec: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise SpeedSpecError(f"speeds {spec!r}: {text.strip()!r} is not a number") from None
    if not math.isfinite(value):
        raise SpeedSpecError(f"speeds {spec!r}: {text.strip()!r} is not a finite number")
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
    text = spec.strip()
    if not text:
        raise SpeedSpecError("no speeds given")
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise SpeedSpecError(f"speeds {spec!r}: a range is start:stop:step")
        start, stop, step = (_number(part, spec) for part in parts)
        if step <= 0:
            raise SpeedSpecError(f"speeds {spec!r}: the step must be positive")
        if stop < start:
            raise SpeedSpecError(f"speeds {spec!r}: the range decreases (stop < start)")
        count = math.floor((stop - start) / step + 1e-9) + 1
        if count > MAX_SPEEDS:
            raise SpeedSpecError(f"speeds {spec!r}: {count} speeds, more than {MAX_SPEEDS}")
        speeds = [_rounded(start + i * step) for i in range(count)]
    else:
        speeds = [_rounded(_number(part, spec)) for part in text.split(",")]
    lo, hi = SPEED_RANGE_MPS
    outside = [v for v in speeds if not lo <= v <= hi]
    if outside:
        raise SpeedSpecError(f"speed {outside[0]} m/s is outside [{lo}, {hi}] m/s")
    repeated = [v for v, n in Counter(speeds).items() if n > 1]
    if repeated:
        raise SpeedSpecError(f"speed {repeated[0]} m/s is given twice")
    stems: dict[str, float] = {}
    for v in speeds:
        other = stems.setdefault(gait_file_stem(v), v)
        if other != v:
            raise SpeedSpecError(
                f"speeds {other} and {v} m/s share the file name {gait_file_stem(v)} "
                "(the library keeps speeds 0.01 m/s apart)"
            )
    return sorted(speeds)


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
