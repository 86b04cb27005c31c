"""The ground of the simulation: flat, a slope, seeded bumps or stairs (world frame, z up, m).

The walking controller is not told about the terrain; it is a disturbance. Kinds:

* ``flat``: the half-space z <= 0.
* ``slope`` along x: flat up to ``slope_start_m``, then a plane rising (``slope_deg`` > 0,
  uphill) or falling (< 0, downhill) along +x; two boxes, the flat one ending where the
  sloped slab begins downhill and running on under it uphill (so that no pair of end faces
  meets at the concave edge).
* ``side_slope``: the plane through the origin rising towards +y by ``slope_deg``.
* ``bumps``: the flat ground with ``bump_count`` square blocks (side ``bump_size_m``, height
  ``bump_height_m``) at seeded uniform positions in ``bump_region_m``.
* ``stairs`` along x: flat up to ``stairs_start_m``, then ``stairs_count`` steps up, each
  rising ``stairs_rise_m`` over a tread ``stairs_run_m`` deep, the top tread (the landing)
  ``stairs_landing_m`` deep, then as many steps down (same rise and run) to the flat ground at
  z = 0; a negative rise gives the mirror image, steps down into a pit and up out of it
  (:meth:`Terrain.stairs_profile_m`). Nested boxes spanning the width in y: one per tread
  height over every run of treads at least that high, so that no seam lies under a tread.

:meth:`Terrain.height_m` gives the surface height of every kind at any horizontal point. A
terrain is given on the command line as ``flat``, ``slope:DEG``, ``side_slope:DEG``,
``bumps:HEIGHT_M[:SEED]`` or ``stairs:RISE_M:RUN_M:COUNT`` (:func:`parse_terrain`).
"""

import bisect
import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from pydrake.geometry import Box, HalfSpace, ProximityProperties
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.plant import MultibodyPlant

from cassie_model.builder import ModelError

KINDS = ("flat", "slope", "side_slope", "bumps", "stairs")
_SLAB_LENGTH_M = 60.0
_SLAB_WIDTH_M = 60.0
_SLAB_THICKNESS_M = 5.0
MAX_STAIRS_RISE_M = 0.3
"""Largest stair rise magnitude accepted (m)."""
MIN_STAIRS_RUN_M = 0.1
"""Shallowest stair tread accepted (m)."""
MAX_STAIRS_RUN_M = 2.0
"""Deepest stair tread accepted (m)."""
MAX_STAIRS_COUNT = 50
"""Most steps up (and down) accepted."""
_USAGE = ("flat, slope:DEG, side_slope:DEG, bumps:HEIGHT_M[:SEED] or "
          "stairs:RISE_M:RUN_M:COUNT")  # fmt: skip


@dataclass
class Terrain:
    """A terrain (module docstring).

    Attributes:
        kind: one of :data:`KINDS`.
        slope_deg: slope angle (deg), positive rising along +x (``slope``) or +y
            (``side_slope``); magnitude below 30.
        slope_start_m: x where a ``slope`` begins (m).
        bump_height_m: block height (m).
        bump_size_m: block side (m).
        bump_count: number of blocks.
        bump_region_m: x_min, x_max, y_min, y_max of the block centres (m).
        seed: seed of the block positions.
        stairs_rise_m: height of each step (m); positive: up then down, negative: down into
            a pit then up; magnitude in (0, :data:`MAX_STAIRS_RISE_M`].
        stairs_run_m: tread depth along x (m), in
            [:data:`MIN_STAIRS_RUN_M`, :data:`MAX_STAIRS_RUN_M`].
        stairs_count: number of steps up (and of steps down), in [1, :data:`MAX_STAIRS_COUNT`].
        stairs_start_m: x of the first riser (m), in [-20, 20]; the robot starts near x = 0.
        stairs_landing_m: depth of the top tread, the landing (the bottom one for a pit) (m),
            in [0.1, 10].
    """

    kind: str = "flat"
    slope_deg: float = 0.0
    slope_start_m: float = 0.5
    bump_height_m: float = 0.015
    bump_size_m: float = 0.15
    bump_count: int = 60
    bump_region_m: list[float] = field(default_factory=lambda: [0.6, 12.0, -1.0, 1.0])
    seed: int = 0
    stairs_rise_m: float = 0.1
    stairs_run_m: float = 0.3
    stairs_count: int = 3
    stairs_start_m: float = 1.0
    stairs_landing_m: float = 0.35

    def __post_init__(self) -> None:
        self.validate()

    def validate(self) -> "Terrain":
        """Check the values; returns self.

        Raises:
            ModelError: a bad value (the message names it).
        """
        if self.kind not in KINDS:
            raise ModelError(f"terrain kind {self.kind!r} is not one of {', '.join(KINDS)}")
        if not (math.isfinite(self.slope_deg) and abs(self.slope_deg) < 30.0):
            raise ModelError(f"terrain slope_deg {self.slope_deg} is outside (-30, 30)")
        if not (0.0 < self.bump_height_m < 0.3 and 0.0 < self.bump_size_m < 2.0):
            raise ModelError(
                f"terrain bumps need 0 < bump_height_m < 0.3 and 0 < bump_size_m < 2, got "
                f"{self.bump_height_m}, {self.bump_size_m}"
            )
        if self.bump_count < 0 or self.seed < 0:
            raise ModelError(f"terrain bump_count {self.bump_count} and seed {self.seed} "
                             "must not be negative")  # fmt: skip
        x_min, x_max, y_min, y_max = self.bump_region_m
        if not (x_min < x_max and y_min < y_max):
            raise ModelError(f"terrain bump_region_m {self.bump_region_m} is empty")
        self._validate_stairs()
        return self

    def _validate_stairs(self) -> None:
        rise, run = self.stairs_rise_m, self.stairs_run_m
        if not (math.isfinite(rise) and 0.0 < abs(rise) <= MAX_STAIRS_RISE_M):
            raise ModelError(f"terrain stairs_rise_m {rise} is zero or outside "
                             f"[-{MAX_STAIRS_RISE_M}, {MAX_STAIRS_RISE_M}]")  # fmt: skip
        if not MIN_STAIRS_RUN_M <= run <= MAX_STAIRS_RUN_M:
            raise ModelError(f"terrain stairs_run_m {run} is outside "
                             f"[{MIN_STAIRS_RUN_M}, {MAX_STAIRS_RUN_M}]")  # fmt: skip
        count = self.stairs_count
        if isinstance(count, bool) or not isinstance(count, int | np.integer) or not (
                1 <= count <= MAX_STAIRS_COUNT):  # fmt: skip
            raise ModelError(f"terrain stairs_count {count!r} is not a whole number in "
                             f"[1, {MAX_STAIRS_COUNT}]")  # fmt: skip
        if not -20.0 <= self.stairs_start_m <= 20.0:
            raise ModelError(f"terrain stairs_start_m {self.stairs_start_m} is outside [-20, 20]")
        if not 0.1 <= self.stairs_landing_m <= 10.0:
            raise ModelError(f"terrain stairs_landing_m {self.stairs_landing_m} is outside "
                             "[0.1, 10]")  # fmt: skip

    def bump_centres_m(self) -> np.ndarray:
        """Block centres (x, y), shape (bump_count, 2) (m); empty unless ``bumps``."""
        if self.kind != "bumps":
            return np.zeros((0, 2))
        x_min, x_max, y_min, y_max = self.bump_region_m
        rng = np.random.default_rng(self.seed)
        return np.column_stack([rng.uniform(x_min, x_max, self.bump_count),
                                rng.uniform(y_min, y_max, self.bump_count)])  # fmt: skip

    def stairs_profile_m(self) -> tuple[np.ndarray, np.ndarray]:
        """The stairs' risers and tread heights, world frame (m); empty unless ``stairs``.

        With N = ``stairs_count``, r = ``stairs_rise_m``, d = ``stairs_run_m``, s =
        ``stairs_start_m`` and L = ``stairs_landing_m``: the risers up are at x = s + i d
        (i = 0 .. N-1), the top tread (height N r, the landing) runs L, ending at
        e = s + (N - 1) d + L, and
        the risers down are at x = e + i d (i = 0 .. N-1). Between them the treads are
        r, 2 r, ..., N r, ..., 2 r, r high; the ground is 0 before the first riser and after
        the last. A negative r gives the pit of the same shape.

        Returns:
            ``edges_x_m``, shape (2N,), the increasing riser positions along x, and
            ``levels_m``, shape (2N + 1,), the surface height before ``edges_x_m[0]``, between
            consecutive edges and after the last (``levels_m[0] = levels_m[-1] = 0``). Other
            kinds: ``edges_x_m`` empty, ``levels_m = [0]``.
        """
        if self.kind != "stairs":
            return np.zeros(0), np.zeros(1)
        count, run = self.stairs_count, self.stairs_run_m
        steps = np.arange(count)
        top_end_m = self.stairs_start_m + (count - 1) * run + self.stairs_landing_m
        edges = np.concatenate([self.stairs_start_m + steps * run, top_end_m + steps * run])
        levels = self.stairs_rise_m * np.concatenate([np.arange(count + 1),
                                                      np.arange(count - 1, -1, -1)])  # fmt: skip
        return edges, levels

    def height_function(self) -> Callable[[float, float], float] | None:
        """:meth:`height_m` at one point on floats, for code run at every simulator step
        (the fall test): a function of (x m, y m), or None on flat ground (height 0).

        >>> slope = Terrain(kind="slope", slope_deg=-5.0, slope_start_m=0.5).height_function()
        >>> round(slope(0.4, 0.0), 6), round(slope(1.5, 0.0), 6)
        (0.0, -0.087489)
        """
        grade, start = math.tan(math.radians(self.slope_deg)), self.slope_start_m
        if self.kind == "slope":
            return lambda x, y: grade * (x - start) if x > start else 0.0
        if self.kind == "side_slope":
            return lambda x, y: grade * y
        if self.kind == "bumps":
            half, top = self.bump_size_m / 2, self.bump_height_m
            boxes = [(cx - half, cx + half, cy - half, cy + half)
                     for cx, cy in self.bump_centres_m().tolist()]  # fmt: skip

            def bumps(x: float, y: float) -> float:
                for x0, x1, y0, y1 in boxes:
                    if x0 <= x <= x1 and y0 <= y <= y1:
                        return top
                return 0.0

            return bumps
        if self.kind == "stairs":
            edges, levels = (a.tolist() for a in self.stairs_profile_m())

            def stairs(x: float, y: float) -> float:
                return max(levels[bisect.bisect_left(edges, x)],
                           levels[bisect.bisect_right(edges, x)])  # fmt: skip

            return stairs
        return None

    def height_m(self, x_m: float | np.ndarray, y_m: float | np.ndarray) -> float | np.ndarray:
        """Height of the ground surface above the world point (x, y) (m).

        Where two surfaces meet at a vertical face (a riser, a bump's side) the height is the
        higher one's. Heights continue the shapes' tops beyond the slabs' finite extent.

        Args:
            x_m: world x (m); a float or an array.
            y_m: world y (m); a float or an array broadcastable with ``x_m``.

        Returns:
            The world z of the surface (m): a float for float inputs, else an array of the
            broadcast shape.
        """
        x, y = np.broadcast_arrays(np.asarray(x_m, dtype=float), np.asarray(y_m, dtype=float))
        grade = math.tan(math.radians(self.slope_deg))
        if self.kind == "slope":
            z = np.where(x > self.slope_start_m, grade * (x - self.slope_start_m), 0.0)
        elif self.kind == "side_slope":
            z = grade * y
        elif self.kind == "bumps":
            half = self.bump_size_m / 2
            centres = self.bump_centres_m()
            inside = ((np.abs(x[..., None] - centres[:, 0]) <= half)
                      & (np.abs(y[..., None] - centres[:, 1]) <= half))  # fmt: skip
            z = np.where(inside.any(axis=-1), self.bump_height_m, 0.0)
        elif self.kind == "stairs":
            edges, levels = self.stairs_profile_m()
            below = levels[np.searchsorted(edges, x, side="left")]
            above = levels[np.searchsorted(edges, x, side="right")]
            z = np.maximum(below, above)
        else:
            z = np.zeros(x.shape)
        return float(z) if z.ndim == 0 else z


def _whole_number(text: str, name: str, value: float) -> int:
    if not (math.isfinite(value) and value == int(value)):
        raise ModelError(f"terrain {text!r}: {name} {value:g} is not a whole number")
    return int(value)


def parse_terrain(text: str) -> Terrain:
    """A terrain from ``flat``, ``slope:DEG``, ``side_slope:DEG``, ``bumps:HEIGHT_M[:SEED]``
    or ``stairs:RISE_M:RUN_M:COUNT`` (the other fields their defaults).

    >>> parse_terrain("slope:-5").slope_deg
    -5.0
    >>> parse_terrain("bumps:0.02:3").seed
    3
    >>> parse_terrain("stairs:0.1:0.3:5").stairs_count
    5

    Raises:
        ModelError: malformed text or a bad value (the message names it).
    """
    kind, *values = text.strip().split(":")
    arity = {"flat": (0, 0), "slope": (1, 1), "side_slope": (1, 1), "bumps": (1, 2),
             "stairs": (3, 3)}  # fmt: skip
    if kind not in arity or not arity[kind][0] <= len(values) <= arity[kind][1]:
        raise ModelError(f"terrain {text!r} is not {_USAGE}")
    numbers = []
    for value in values:
        try:
            numbers.append(float(value))
        except ValueError:
            raise ModelError(f"terrain {text!r}: {value!r} is not a number") from None
    if kind in ("slope", "side_slope"):
        return Terrain(kind=kind, slope_deg=numbers[0])
    if kind == "bumps":
        seed = _whole_number(text, "SEED", numbers[1]) if len(numbers) > 1 else 0
        return Terrain(kind=kind, bump_height_m=numbers[0], seed=seed)
    if kind == "stairs":
        rise, run, count = numbers
        return Terrain(kind=kind, stairs_rise_m=rise, stairs_run_m=run,
                       stairs_count=_whole_number(text, "COUNT", count))  # fmt: skip
    return Terrain()


def add_terrain(plant: MultibodyPlant, terrain: Terrain, material: ProximityProperties) -> int:
    """Register the terrain's collision geometry on the world body; returns how many shapes.

    Args:
        plant: a plant not yet finalized, registered with a scene graph.
        terrain: the terrain.
        material: the contact material of every shape.
    """
    world = plant.world_body()
    shapes = []
    if terrain.kind == "slope":
        angle = math.radians(terrain.slope_deg)
        # uphill, the flat box runs on under the slab: where two end faces met at the
        # concave edge, a contact point there got only their sideways forces and sank
        flat_end = terrain.slope_start_m + (_SLAB_LENGTH_M / 2 if angle > 0 else 0.0)
        flat_centre = [flat_end - _SLAB_LENGTH_M / 2, 0.0, -_SLAB_THICKNESS_M / 2]
        shapes.append((RigidTransform(flat_centre), "flat"))
        # the slab's top-left edge sits at (slope_start_m, 0); it turns about y by -angle
        rotation = RollPitchYaw(0.0, -angle, 0.0).ToRotationMatrix()
        centre = rotation.multiply([_SLAB_LENGTH_M / 2, 0.0, -_SLAB_THICKNESS_M / 2])
        offset = np.asarray(centre) + [terrain.slope_start_m, 0.0, 0.0]
        shapes.append((RigidTransform(rotation, offset), "slab"))
        box = Box(_SLAB_LENGTH_M, _SLAB_WIDTH_M, _SLAB_THICKNESS_M)
        for pose, name in shapes:
            plant.RegisterCollisionGeometry(world, pose, box, f"ground_{name}", material)
        return len(shapes)
    if terrain.kind == "stairs":
        return _add_stairs(plant, terrain, material)
    if terrain.kind == "side_slope":
        rotation = RollPitchYaw(math.radians(terrain.slope_deg), 0.0, 0.0).ToRotationMatrix()
        plant.RegisterCollisionGeometry(world, RigidTransform(rotation, np.zeros(3)),
                                        HalfSpace(), "ground", material)  # fmt: skip
        return 1
    plant.RegisterCollisionGeometry(world, RigidTransform(), HalfSpace(), "ground", material)
    count = 1
    size, height = terrain.bump_size_m, terrain.bump_height_m
    for index, (x, y) in enumerate(terrain.bump_centres_m()):
        pose = RigidTransform([x, y, height / 2])
        plant.RegisterCollisionGeometry(world, pose, Box(size, size, height), f"bump_{index}",
                                        material)  # fmt: skip
        count += 1
    return count


def _add_stairs(plant: MultibodyPlant, terrain: Terrain, material: ProximityProperties) -> int:
    """The stairs of :meth:`Terrain.stairs_profile_m` as nested boxes; returns how many.

    For each tread height, one box spans every run of consecutive treads at least that high
    (the lowest height spans the whole ground), its top at that height and its bottom
    :data:`_SLAB_THICKNESS_M` below the lowest surface. A tread is then the top face of one
    box, and the boxes of lower treads continue under it. Adjacent boxes of one tread each
    would meet in a seam under every riser: a zero-radius contact point that lands within
    penetration depth of the seam is nearer the boxes' side faces than their tops, gets only
    horizontal contact forces from both, and sinks through the step.
    """
    edges, levels = terrain.stairs_profile_m()
    bottom_m = min(0.0, float(levels.min())) - _SLAB_THICKNESS_M
    starts = np.concatenate([[edges[0] - _SLAB_LENGTH_M], edges])
    ends = np.concatenate([edges, [edges[-1] + _SLAB_LENGTH_M]])
    boxes = []
    for top in np.unique(levels):
        high = np.flatnonzero(levels >= top)
        runs = np.split(high, np.flatnonzero(np.diff(high) > 1) + 1)
        boxes += [(starts[run[0]], ends[run[-1]], float(top)) for run in runs]
    for index, (start, end, top) in enumerate(boxes):
        pose = RigidTransform([(start + end) / 2, 0.0, (top + bottom_m) / 2])
        box = Box(end - start, _SLAB_WIDTH_M, top - bottom_m)
        plant.RegisterCollisionGeometry(plant.world_body(), pose, box, f"ground_stairs_{index}",
                                        material)  # fmt: skip
    return len(boxes)
