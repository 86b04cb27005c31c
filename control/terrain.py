"""The ground of the simulation: flat, a slope, or seeded bumps (world frame, z up, metres).

The walking controller is not told about the terrain; it is a disturbance. Kinds:

* ``flat``: the half-space z <= 0.
* ``slope`` along x: flat up to ``slope_start_m``, then a plane rising (``slope_deg`` > 0,
  uphill) or falling (< 0, downhill) along +x; two boxes, the flat one ending where the
  sloped slab begins.
* ``side_slope``: the plane through the origin rising towards +y by ``slope_deg``.
* ``bumps``: the flat ground with ``bump_count`` square blocks (side ``bump_size_m``, height
  ``bump_height_m``) at seeded uniform positions in ``bump_region_m``.

A terrain is given on the command line as ``flat``, ``slope:DEG``, ``side_slope:DEG`` or
``bumps:HEIGHT_M[:SEED]`` (:func:`parse_terrain`).
"""

import math
from dataclasses import dataclass, field

import numpy as np
from pydrake.geometry import Box, HalfSpace, ProximityProperties
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.plant import MultibodyPlant

from cassie_model.builder import ModelError

KINDS = ("flat", "slope", "side_slope", "bumps")
_SLAB_LENGTH_M = 60.0
_SLAB_WIDTH_M = 60.0
_SLAB_THICKNESS_M = 5.0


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
    """

    kind: str = "flat"
    slope_deg: float = 0.0
    slope_start_m: float = 0.5
    bump_height_m: float = 0.015
    bump_size_m: float = 0.15
    bump_count: int = 60
    bump_region_m: list[float] = field(default_factory=lambda: [0.6, 12.0, -1.0, 1.0])
    seed: int = 0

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
        return self

    def bump_centres_m(self) -> np.ndarray:
        """Block centres (x, y), shape (bump_count, 2) (m); empty unless ``bumps``."""
        if self.kind != "bumps":
            return np.zeros((0, 2))
        x_min, x_max, y_min, y_max = self.bump_region_m
        rng = np.random.default_rng(self.seed)
        return np.column_stack([rng.uniform(x_min, x_max, self.bump_count),
                                rng.uniform(y_min, y_max, self.bump_count)])  # fmt: skip

    def height_m(self, x_m: float, y_m: float) -> float:
        """Height of the ground surface at (x, y) (m)."""
        grade = math.tan(math.radians(self.slope_deg))
        if self.kind == "slope":
            return grade * (x_m - self.slope_start_m) if x_m > self.slope_start_m else 0.0
        if self.kind == "side_slope":
            return grade * y_m
        if self.kind == "bumps":
            half = self.bump_size_m / 2
            for cx, cy in self.bump_centres_m():
                if abs(x_m - cx) <= half and abs(y_m - cy) <= half:
                    return self.bump_height_m
        return 0.0


def parse_terrain(text: str) -> Terrain:
    """A terrain from ``flat``, ``slope:DEG``, ``side_slope:DEG`` or ``bumps:HEIGHT_M[:SEED]``.

    >>> parse_terrain("slope:-5").slope_deg
    -5.0
    >>> parse_terrain("bumps:0.02:3").seed
    3

    Raises:
        ModelError: malformed text or a bad value.
    """
    kind, *values = text.strip().split(":")
    arity = {"flat": (0, 0), "slope": (1, 1), "side_slope": (1, 1), "bumps": (1, 2)}
    if kind not in arity or not arity[kind][0] <= len(values) <= arity[kind][1]:
        raise ModelError(f"terrain {text!r} is not flat, slope:DEG, side_slope:DEG or "
                         "bumps:HEIGHT_M[:SEED]")  # fmt: skip
    try:
        numbers = [float(v) for v in values]
    except ValueError:
        raise ModelError(f"terrain {text!r}: a value is not a number") from None
    if kind in ("slope", "side_slope"):
        return Terrain(kind=kind, slope_deg=numbers[0])
    if kind == "bumps":
        seed = numbers[1] if len(numbers) > 1 else 0.0
        if seed != int(seed):
            raise ModelError(f"terrain {text!r}: the seed must be a whole number")
        return Terrain(kind=kind, bump_height_m=numbers[0], seed=int(seed))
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
        flat_centre = [terrain.slope_start_m - _SLAB_LENGTH_M / 2, 0.0, -_SLAB_THICKNESS_M / 2]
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
