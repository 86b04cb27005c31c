"""Where the gait space bends along speed: the cells of the grid that get a midpoint.

The library interpolates linearly in speed along each (lateral speed, step height) line
(:mod:`gaitlib.core.library`), so its error in a cell grows with how much the optimal gait
family bends there. The bend is read from the stored gaits' cost (N^2 m^2 s): on every line
with at least three speeds, the second divided difference of the cost at each interior speed

    d_i = 2 [(c_{i+1} - c_i) / (v_{i+1} - v_i) - (c_i - c_{i-1}) / (v_i - v_{i-1})]
          / (v_{i+1} - v_{i-1})                                 (N^2 m^2 s per (m/s)^2)

(a curvature, so lines with other spacings compare). The rule (:func:`refinement_points`):

1. the threshold is ``factor`` (1.5) times the median of ``|d_i|`` over every interior speed
   of every line;
2. a cell ``[v_i, v_{i+1}]`` is flagged when ``|d|`` is above the threshold at *both* its ends
   (both interior speeds): the bend lies between them, where linear interpolation cuts the
   corner; a single high speed with ordinary neighbours is a bend at a stored speed, which the
   interpolation follows;
3. a flagged cell gets its midpoint speed on its line, and the mirrored line (lateral speed
   ``-vy``, same step height) gets it too: a point at ``vy`` stores the right step of a two-step
   gait whose left step is the mirror of the point at ``-vy``, so the two are built together.

Points that are already stored are not returned. :func:`build_commands` groups the cells into
``python -m gaitlib.build`` commands whose speed lists also hold each midpoint's cell ends (so
that every new gait is warm-started from a stored neighbour on its line).

The rule is one pass over the grid as built: its threshold follows the median, and a refined
line has new interior speeds, so the rule applied again to a refined library may flag other
cells (docs/benchmarks.md, session 16, lists what it flags on the shipped library).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

DEFAULT_FACTOR = 1.5
"""Threshold of :func:`refinement_points`: this many times the median ``|d|``."""
DECIMALS = 6
"""Speeds, lateral speeds and step heights are compared rounded to 1e-6."""


@dataclass(frozen=True)
class FlaggedCell:
    """A cell of one speed line whose cost bends at both ends.

    Attributes:
        lateral_speed_mps: the line's lateral speed (m/s).
        step_height_m: the line's step height (m).
        speeds_mps: the cell's two end speeds (m/s), increasing.
        curvature: ``|d|`` at those ends (N^2 m^2 s per (m/s)^2).
    """

    lateral_speed_mps: float
    step_height_m: float
    speeds_mps: tuple[float, float]
    curvature: tuple[float, float]

    @property
    def midpoint_mps(self) -> float:
        """The speed added to the line (m/s)."""
        return round(0.5 * sum(self.speeds_mps), DECIMALS)


def _lines(points: np.ndarray, costs: np.ndarray) -> dict[tuple[float, float], np.ndarray]:
    """``(vy, h) -> (n, 2)`` array of (speed, cost) rows sorted by speed."""
    lines: dict[tuple[float, float], list] = defaultdict(list)
    for (v, vy, h), c in zip(np.round(points, DECIMALS), costs, strict=True):
        lines[(float(vy), float(h))].append((float(v), float(c)))
    return {key: np.array(sorted(rows)) for key, rows in lines.items()}


def second_differences(speeds_mps: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Second divided differences of ``values`` at the interior ``speeds_mps`` (increasing):
    ``values``' units per (m/s)^2; ``len(speeds_mps) - 2`` of them.

    >>> second_differences(np.array([0.0, 0.2, 0.3]), np.array([0.0, 0.04, 0.09]))
    array([2.])
    """
    v, c = np.asarray(speeds_mps, dtype=float), np.asarray(values, dtype=float)
    slopes = np.diff(c) / np.diff(v)
    return 2.0 * np.diff(slopes) / (v[2:] - v[:-2])


def flagged_cells(points: np.ndarray, costs: Sequence[float],
                  factor: float = DEFAULT_FACTOR) -> tuple[list[FlaggedCell], float]:  # fmt: skip
    """The cells of rule steps 1 and 2 (module docstring), with the threshold used.

    Args:
        points: stored grid points, ``(n, 3)``: speed (m/s), lateral speed (m/s), step
            height (m) (the order of :data:`optimize.config.GRID_AXES`).
        costs: their total costs (N^2 m^2 s).
        factor: the threshold in medians of ``|d|``.

    Returns:
        ``(cells, threshold)``: the flagged cells by line then speed, and the threshold
        (N^2 m^2 s per (m/s)^2; 0 if no line has three speeds).
    """
    lines = _lines(np.asarray(points, dtype=float).reshape(-1, 3), np.asarray(costs, float))
    curvature = {key: np.abs(second_differences(rows[:, 0], rows[:, 1]))
                 for key, rows in lines.items() if len(rows) >= 3}  # fmt: skip
    if not curvature:
        return [], 0.0
    threshold = factor * float(np.median(np.concatenate(list(curvature.values()))))
    cells = []
    for (vy, h), d in sorted(curvature.items()):
        speeds = lines[(vy, h)][:, 0]
        for i in range(len(d) - 1):  # interior speeds i + 1 and i + 2 bound a cell
            if d[i] > threshold and d[i + 1] > threshold:
                cells.append(FlaggedCell(vy, h, (float(speeds[i + 1]), float(speeds[i + 2])),
                                         (float(d[i]), float(d[i + 1]))))  # fmt: skip
    return cells, threshold


def refinement_points(
    points: np.ndarray, costs: Sequence[float], factor: float = DEFAULT_FACTOR
) -> list[tuple[float, float, float]]:
    """The new grid points of the rule (module docstring): :func:`cell_midpoints` of the
    :func:`flagged_cells`.

    Args:
        points: as for :func:`flagged_cells`.
        costs: as for :func:`flagged_cells`.
        factor: as for :func:`flagged_cells`.

    Returns:
        ``(speed m/s, lateral speed m/s, step height m)`` points, sorted.

    >>> v = np.round(np.arange(-1, 1.01, 0.2), 6)
    >>> pts = np.array([(s, y, 0.0) for y in (-0.1, 0.0, 0.1) for s in v])
    >>> cost = [s * s + (y == -0.1) * abs(s - 0.5) for s, y, _ in pts]  # a kink at 0.5
    >>> refinement_points(pts, cost)
    [(0.5, -0.1, 0.0), (0.5, 0.1, 0.0)]
    """
    return cell_midpoints(flagged_cells(points, costs, factor)[0], points)


def cell_midpoints(cells: Sequence[FlaggedCell],
                   points: np.ndarray) -> list[tuple[float, float, float]]:  # fmt: skip
    """Each cell's midpoint on its line and on the mirrored line (rule step 3), less the
    stored ``points`` (``(n, 3)`` as for :func:`flagged_cells`); sorted."""
    stored = {tuple(p) for p in np.round(np.asarray(points, dtype=float), DECIMALS).tolist()}
    new = set()
    for cell in cells:
        for vy in {cell.lateral_speed_mps, -cell.lateral_speed_mps}:
            point = (cell.midpoint_mps, round(vy + 0.0, DECIMALS), cell.step_height_m)
            if point not in stored:
                new.add(point)
    return sorted(new)


def _spec(values: Sequence[float]) -> str:
    return ",".join(f"{x + 0.0:g}" for x in sorted(values))


def build_commands(cells: Sequence[FlaggedCell]) -> list[str]:
    """``python -m gaitlib.build`` argument strings that build the midpoints of ``cells`` on
    their lines and the mirrored lines, each speed list holding the cells' ends too (stored
    gaits, reused as warm starts; a midpoint already stored is reused as well).

    Lines are grouped by lateral speed magnitude and speed list; step heights sharing one
    list go into one command.

    >>> build_commands([FlaggedCell(-0.3, 0.0, (-0.6, -0.4), (2e3, 2e3))])
    ['--speeds -0.6,-0.5,-0.4 --lateral -0.3,0.3 --step-height 0']
    """
    speeds: dict[tuple[float, float], set[float]] = defaultdict(set)
    for c in cells:
        speeds[(abs(c.lateral_speed_mps), c.step_height_m)] |= {*c.speeds_mps, c.midpoint_mps}
    groups: dict[tuple[float, tuple[float, ...]], list[float]] = defaultdict(list)
    for (ay, h), vs in sorted(speeds.items()):
        groups[(ay, tuple(sorted(vs)))].append(h)
    commands = []
    for (ay, vs), heights in sorted(groups.items()):
        lateral = _spec({ay, -ay}) if ay else "0"
        commands.append(f"--speeds {_spec(vs)} --lateral {lateral} "
                        f"--step-height {_spec(heights)}")  # fmt: skip
    return commands
