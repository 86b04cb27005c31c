"""Seeded generator of overhead camera images of circular obstacles, with ground truth.

The image is rendered as reflectance times illumination, then noised (OpenCV drawing):

* floor: light grey with a faint low-frequency texture;
* obstacles: discs of varied radii, drawn anti-aliased with sub-pixel centres, inside the
  image; apart from each other by ``min_gap_m`` except for ``overlap_count_range`` discs, each
  laid over one earlier disc (its centre outside that disc, so each of the two keeps at least
  half of its outline in view); their look is one of:

  - dark, randomly tinted discs of absolute reflectance 0.05 to 0.2 (the default);
  - grey discs of ``obstacle_ratio_range`` times the floor's brightness;
  - the bright-on-dark mirror of the former (``bright_on_dark``): the floor at the range's
    lowest ratio of the usual floor and each disc the floor divided by its ratio, so the
    brightness ratios are the same as in the dark case;
  - colour pairs of equal brightness (``colour_pairs``): a floor and an obstacle colour of
    different hues with the same OpenCV grey level, so only colour tells them apart (the
    obstacle colour is recorded for the detector's colour model);
* soft shadows: each obstacle casts a blurred, partially dark disc offset along a common light
  direction;
* distractors: small dark specks (dirt, smaller than any obstacle) and thin dark tape strips,
  neither touching an obstacle;
* lighting: a linear brightness gradient across the image times a radial vignette;
* optics: a Gaussian blur of ``blur_px``;
* sensor noise: additive Gaussian noise.

The default configuration draws the same random numbers as before the look options existed, so
a seed gives the same images.

Ground truth is in the world frame of
:class:`planning.perception.calibration.PixelCalibration` (metres).
"""

from __future__ import annotations

import colorsys
import math
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from common.cli import atomic_write_bytes
from planning.errors import PlanningInputError
from planning.paths.scene import Circle
from planning.perception.calibration import PixelCalibration

_LUMA_RGB = np.array([0.299, 0.587, 0.114])


@dataclass(frozen=True)
class ObstacleImageConfig:
    """Distribution of generated images.

    Attributes:
        width_px: Image width (px).
        height_px: Image height (px).
        metres_per_pixel_range: Range of the ground sampling distance (m/px).
        obstacle_count_range: Inclusive range of the number of obstacles.
        radius_range_m: Range of obstacle radii (m).
        min_gap_m: Minimum distance between two obstacle edges (m).
        shadow_strength_range: Range of the darkening at a shadow's core (fraction of light).
        shadow_offset_fraction: Shadow offset as a fraction of the obstacle radius.
        light_gradient: Relative brightness change across the image from the gradient.
        vignette: Relative brightness loss in the image corners.
        noise_sigma: Standard deviation of the additive sensor noise (grey levels).
        speck_count_range: Inclusive range of the number of dirt specks.
        speck_radius_px_range: Range of speck radii (px).
        tape_count_range: Inclusive range of the number of tape strips.
        obstacle_ratio_range: Range of an obstacle's grey brightness as a fraction of the
            floor's, or None for dark obstacles of absolute reflectance 0.05 to 0.2.
        bright_on_dark: The bright-on-dark mirror of ``obstacle_ratio_range`` (module
            docstring); needs that range.
        colour_pairs: Floor and obstacles in two colours of equal grey level (module
            docstring); excludes the two options above.
        overlap_count_range: Inclusive range of the number of obstacles laid over another.
        blur_px: Standard deviation of the optical Gaussian blur (px); 0 for none.
    """

    width_px: int = 640
    height_px: int = 480
    metres_per_pixel_range: tuple[float, float] = (0.008, 0.014)
    obstacle_count_range: tuple[int, int] = (0, 6)
    radius_range_m: tuple[float, float] = (0.08, 0.4)
    min_gap_m: float = 0.08
    shadow_strength_range: tuple[float, float] = (0.25, 0.45)
    shadow_offset_fraction: float = 0.35
    light_gradient: float = 0.35
    vignette: float = 0.25
    noise_sigma: float = 5.0
    speck_count_range: tuple[int, int] = (5, 40)
    speck_radius_px_range: tuple[float, float] = (0.7, 2.5)
    tape_count_range: tuple[int, int] = (0, 2)
    obstacle_ratio_range: tuple[float, float] | None = None
    bright_on_dark: bool = False
    colour_pairs: bool = False
    overlap_count_range: tuple[int, int] = (0, 0)
    blur_px: float = 0.0

    def __post_init__(self) -> None:
        ratios = self.obstacle_ratio_range
        if ratios is not None and not 0.0 < ratios[0] <= ratios[1] < 1.0:
            raise PlanningInputError(
                f"obstacle_ratio_range must be 0 < low <= high < 1, got {ratios}"
            )
        if self.bright_on_dark and ratios is None:
            raise PlanningInputError("bright_on_dark needs an obstacle_ratio_range")
        if self.colour_pairs and (ratios is not None or self.bright_on_dark):
            raise PlanningInputError(
                "colour_pairs excludes obstacle_ratio_range and bright_on_dark"
            )
        low, high = self.overlap_count_range
        if not 0 <= low <= high:
            raise PlanningInputError(
                f"overlap_count_range must be 0 <= low <= high, got {self.overlap_count_range}"
            )
        if not (math.isfinite(self.blur_px) and self.blur_px >= 0.0):
            raise PlanningInputError(f"blur_px must be >= 0, got {self.blur_px}")


@dataclass(frozen=True)
class ObstacleImage:
    """A generated image and its ground truth.

    Attributes:
        image_bgr: 8-bit BGR image, shape (height, width, 3).
        calibration: Pixel-to-metre calibration of the image.
        obstacles_m: True obstacles (x, y, radius) in the world frame, metres.
        obstacle_rgb: The obstacles' colour (R, G, B, 0-255) at unit light for
            ``colour_pairs`` images, None otherwise.
    """

    image_bgr: np.ndarray
    calibration: PixelCalibration
    obstacles_m: tuple[Circle, ...]
    obstacle_rgb: tuple[int, int, int] | None = None


def generate_obstacle_image(
    rng: np.random.Generator, config: ObstacleImageConfig | None = None
) -> ObstacleImage:
    """Render one overhead image; the same generator state gives the same image."""
    config = config or ObstacleImageConfig()
    scale = float(rng.uniform(*config.metres_per_pixel_range))
    calibration = PixelCalibration(scale, (float(rng.uniform(-5, 5)), float(rng.uniform(-5, 5))))
    discs_px = _place_discs(rng, config, scale)
    return _render(rng, config, calibration, discs_px)


def render_obstacle_image(
    obstacles_m: Sequence[Circle],
    calibration: PixelCalibration,
    rng: np.random.Generator,
    config: ObstacleImageConfig | None = None,
) -> ObstacleImage:
    """Render given obstacles with the same floor, shadows, distractors, lighting and noise.

    Args:
        obstacles_m: Obstacles (x, y, radius) in the world frame of ``calibration``, metres.
        calibration: Pixel-to-metre calibration; the image is ``config.width_px`` by
            ``config.height_px`` pixels with its bottom-left corner at ``calibration.origin_m``.
        rng: Random generator of the floor, shadows, distractors, lighting and noise.
        config: Image size and appearance; ``metres_per_pixel_range``,
            ``obstacle_count_range`` and ``radius_range_m`` are not used.

    Returns:
        The image, with ``obstacles_m`` as its ground truth.

    Raises:
        PlanningInputError: If an obstacle is not inside the image with a 4 px margin, or two
            obstacles overlap.
    """
    config = config or ObstacleImageConfig()
    scale = calibration.metres_per_pixel
    discs_px = []
    for index, (x_m, y_m, radius_m) in enumerate(obstacles_m):
        u, v = calibration.world_to_pixel(x_m, y_m, config.height_px)
        radius_px = radius_m / scale
        margin = radius_px + 4.0
        inside_u = margin <= u <= config.width_px - margin
        if not (inside_u and margin <= v <= config.height_px - margin):
            raise PlanningInputError(
                f"obstacle {index} {(x_m, y_m, radius_m)} is not inside the "
                f"{config.width_px} x {config.height_px} px image with a 4 px margin"
            )
        for other, (a, b, r) in enumerate(discs_px):
            if math.hypot(u - a, v - b) <= radius_px + r:
                raise PlanningInputError(f"obstacles {other} and {index} overlap")
        discs_px.append((u, v, radius_px))
    image = _render(rng, config, calibration, discs_px)
    return ObstacleImage(image.image_bgr, calibration, tuple(tuple(o) for o in obstacles_m))


def _render(
    rng: np.random.Generator,
    config: ObstacleImageConfig,
    calibration: PixelCalibration,
    discs_px: list[tuple[float, float, float]],
) -> ObstacleImage:
    """Floor, shadows, tapes, discs, specks, lighting and noise around ``discs_px``."""
    height, width = config.height_px, config.width_px
    scale = calibration.metres_per_pixel
    floor = float(rng.uniform(0.7, 0.85))
    texture = cv2.GaussianBlur(rng.normal(0.0, 0.04, (height, width)), (0, 0), 12.0)
    obstacle_bgr = None
    if config.colour_pairs:
        floor_bgr, obstacle_bgr = _colour_pair(rng)
        base = floor_bgr
    elif config.bright_on_dark:
        base = floor * config.obstacle_ratio_range[0]
    else:
        base = floor
    reflect = ((1.0 + texture)[:, :, None] * base * np.ones(3)).astype(np.float32)
    reflect *= rng.uniform(0.94, 1.06, size=3).astype(np.float32)
    _darken_shadows(reflect, rng, config, discs_px)
    _draw_tapes(reflect, rng, config, discs_px)
    for u, v, radius in discs_px:
        _disc(reflect, (u, v), radius, _obstacle_colour(rng, config, floor, obstacle_bgr))
    for _ in range(int(rng.integers(config.speck_count_range[0], config.speck_count_range[1] + 1))):
        u, v = float(rng.uniform(0, width)), float(rng.uniform(0, height))
        radius = float(rng.uniform(*config.speck_radius_px_range))
        if all(math.hypot(u - a, v - b) > r + radius + 3.0 for a, b, r in discs_px):
            _disc(reflect, (u, v), radius, (0.15, 0.15, 0.15))

    light = _illumination(rng, config)
    image = 255.0 * reflect * light[:, :, None]
    if config.blur_px > 0.0:
        image = cv2.GaussianBlur(image, (0, 0), config.blur_px)
    image += rng.normal(0.0, config.noise_sigma, image.shape)
    truth = tuple(
        (*calibration.pixel_to_world(u, v, height), radius * scale) for u, v, radius in discs_px
    )
    rgb = None
    if obstacle_bgr is not None:
        rgb = tuple(int(c) for c in np.clip(np.rint(255.0 * obstacle_bgr[::-1]), 0, 255))
    return ObstacleImage(
        image_bgr=np.clip(np.rint(image), 0, 255).astype(np.uint8),
        calibration=calibration,
        obstacles_m=truth,
        obstacle_rgb=rgb,
    )


def _obstacle_colour(
    rng: np.random.Generator,
    config: ObstacleImageConfig,
    floor: float,
    obstacle_bgr: np.ndarray | None,
) -> tuple[float, float, float]:
    """Reflectance (B, G, R) of one obstacle (module docstring)."""
    if obstacle_bgr is not None:
        colour = obstacle_bgr * rng.uniform(0.97, 1.03, size=3)
    elif config.obstacle_ratio_range is not None:
        ratio = float(rng.uniform(*config.obstacle_ratio_range))
        grey = (
            floor * config.obstacle_ratio_range[0] / ratio
            if config.bright_on_dark
            else (floor * ratio)
        )
        colour = grey * rng.uniform(0.95, 1.05, size=3)
    else:
        level = float(rng.uniform(0.05, 0.2))
        colour = level * rng.uniform(0.7, 1.3, size=3)
    return tuple(float(c) for c in np.clip(colour, 0, 1))


def _colour_pair(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A floor and an obstacle reflectance (B, G, R) of hues 120 to 240 deg apart and the same
    OpenCV grey level (0.299 R + 0.587 G + 0.114 B)."""
    hue = float(rng.uniform(0.0, 1.0))
    hues = (hue + float(rng.uniform(1.0 / 3.0, 2.0 / 3.0))) % 1.0, hue
    saturations = rng.uniform(0.5, 0.8, size=2)
    luma = float(rng.uniform(0.35, 0.5))
    colours = []
    for h, s in zip(hues, saturations, strict=True):
        rgb = np.array(colorsys.hsv_to_rgb(h, float(s), 1.0))
        colours.append(rgb / float(rgb @ _LUMA_RGB))
    luma = min(luma, 0.95 / max(float(np.max(c)) for c in colours))
    floor_rgb, obstacle_rgb = (luma * c for c in colours)
    return floor_rgb[::-1].copy(), obstacle_rgb[::-1].copy()


def write_png(path: str | os.PathLike[str], image: np.ndarray) -> Path:
    """Encode ``image`` as PNG with OpenCV and write it atomically.

    Raises:
        PlanningInputError: If OpenCV cannot encode the array.
    """
    ok, encoded = cv2.imencode(".png", image)
    if not ok:
        raise PlanningInputError(f"cannot encode an image of shape {image.shape} as PNG")
    return atomic_write_bytes(path, encoded.tobytes())


def _place_discs(
    rng: np.random.Generator, config: ObstacleImageConfig, scale: float
) -> list[tuple[float, float, float]]:
    """Non-overlapping discs (u, v, radius) in pixels, inside the image with a margin."""
    count = int(rng.integers(config.obstacle_count_range[0], config.obstacle_count_range[1] + 1))
    gap_px = config.min_gap_m / scale
    discs: list[tuple[float, float, float]] = []
    for _ in range(200 * max(count, 1)):
        if len(discs) == count:
            break
        radius = float(rng.uniform(*config.radius_range_m)) / scale
        margin = radius + 4.0
        if 2 * margin >= min(config.width_px, config.height_px):
            continue
        u = float(rng.uniform(margin, config.width_px - margin))
        v = float(rng.uniform(margin, config.height_px - margin))
        if all(math.hypot(u - a, v - b) > radius + r + gap_px for a, b, r in discs):
            discs.append((u, v, radius))
    low, high = config.overlap_count_range
    if high > 0:
        _overlap_discs(rng, config, scale, discs, int(rng.integers(low, high + 1)))
    return discs


def _overlap_discs(
    rng: np.random.Generator,
    config: ObstacleImageConfig,
    scale: float,
    discs: list[tuple[float, float, float]],
    count: int,
) -> None:
    """Append up to ``count`` discs, each over one earlier disc: centre distance between the
    larger radius and the sum of the radii; the gap to all other discs is kept."""
    gap_px = config.min_gap_m / scale
    placed = 0
    for _ in range(50 * count):
        if placed == count or not discs:
            break
        partner = discs[int(rng.integers(len(discs)))]
        radius = float(rng.uniform(*config.radius_range_m)) / scale
        distance = float(rng.uniform(max(radius, partner[2]), radius + partner[2]))
        angle = float(rng.uniform(0.0, 2.0 * math.pi))
        u = partner[0] + distance * math.cos(angle)
        v = partner[1] + distance * math.sin(angle)
        margin = radius + 4.0
        if not (
            margin <= u <= config.width_px - margin and margin <= v <= config.height_px - margin
        ):
            continue
        if all(
            math.hypot(u - a, v - b) > radius + r + gap_px
            for a, b, r in discs
            if (a, b, r) != partner
        ):
            discs.append((u, v, radius))
            placed += 1


def _darken_shadows(
    reflect: np.ndarray,
    rng: np.random.Generator,
    config: ObstacleImageConfig,
    discs_px: list[tuple[float, float, float]],
) -> None:
    angle = float(rng.uniform(0, 2 * math.pi))
    strength = float(rng.uniform(*config.shadow_strength_range))
    shadow = np.zeros(reflect.shape[:2], dtype=np.float32)
    for u, v, radius in discs_px:
        offset = config.shadow_offset_fraction * radius
        centre = (u + offset * math.cos(angle), v + offset * math.sin(angle))
        _disc(shadow, centre, 1.1 * radius, 1.0)
    blur_px = max(2.0, 0.12 * float(np.mean([r for _, _, r in discs_px] or [20.0])))
    shadow = cv2.GaussianBlur(shadow, (0, 0), blur_px)
    reflect *= (1.0 - strength * shadow)[:, :, None]


def _draw_tapes(
    reflect: np.ndarray,
    rng: np.random.Generator,
    config: ObstacleImageConfig,
    discs_px: list[tuple[float, float, float]],
) -> None:
    """Thin dark strips that do not touch any obstacle (they must be rejected as non-circular)."""
    count = int(rng.integers(config.tape_count_range[0], config.tape_count_range[1] + 1))
    for _ in range(20 * count):
        if count == 0:
            break
        start = rng.uniform((0, 0), (config.width_px, config.height_px))
        angle = float(rng.uniform(0, math.pi))
        length = float(rng.uniform(60, 200))
        end = start + length * np.array([math.cos(angle), math.sin(angle)])
        thickness = float(rng.uniform(2.0, 6.0))
        samples = np.linspace(start, end, 50)
        if all(
            np.min(np.hypot(samples[:, 0] - u, samples[:, 1] - v)) > r + thickness + 6
            for u, v, r in discs_px
        ):
            _strip(reflect, start, end, thickness, (0.2, 0.2, 0.2))
            count -= 1


def _illumination(rng: np.random.Generator, config: ObstacleImageConfig) -> np.ndarray:
    height, width = config.height_px, config.width_px
    v, u = np.mgrid[0:height, 0:width].astype(np.float32)
    angle = float(rng.uniform(0, 2 * math.pi))
    ramp = ((u / width - 0.5) * math.cos(angle) + (v / height - 0.5) * math.sin(angle)) * 2
    radial = ((u - width / 2) ** 2 + (v - height / 2) ** 2) / ((width / 2) ** 2 + (height / 2) ** 2)
    return (1.0 + 0.5 * config.light_gradient * ramp) * (1.0 - config.vignette * radial)


def _disc(
    canvas: np.ndarray, centre: tuple[float, float], radius: float, value: float | tuple
) -> None:
    """Paint a filled disc (sub-pixel centre and radius) with analytic anti-aliasing."""
    u, v = centre
    _paint(
        canvas,
        (u - radius, v - radius, u + radius, v + radius),
        value,
        lambda uu, vv: radius - np.hypot(uu - u, vv - v),
    )


def _strip(
    canvas: np.ndarray,
    start: np.ndarray,
    end: np.ndarray,
    width_px: float,
    value: float | tuple,
) -> None:
    """Paint a straight strip of ``width_px`` from ``start`` to ``end`` (pixel coordinates)."""
    axis = end - start
    length2 = float(axis @ axis)

    def inside_px(uu: np.ndarray, vv: np.ndarray) -> np.ndarray:
        t = np.clip(((uu - start[0]) * axis[0] + (vv - start[1]) * axis[1]) / length2, 0.0, 1.0)
        return 0.5 * width_px - np.hypot(uu - start[0] - t * axis[0], vv - start[1] - t * axis[1])

    low, high = np.minimum(start, end) - width_px, np.maximum(start, end) + width_px
    _paint(canvas, (low[0], low[1], high[0], high[1]), value, inside_px)


def _paint(
    canvas: np.ndarray,
    box_px: tuple[float, float, float, float],
    value: float | tuple,
    inside_px: Callable[[np.ndarray, np.ndarray], np.ndarray],
) -> None:
    """Blend ``value`` into ``canvas`` with coverage ``clip(inside_px + 0.5, 0, 1)``.

    ``inside_px(u, v)`` is the signed distance (px) from each pixel centre to the shape edge,
    positive inside; the clipped ramp is the fraction of the pixel covered by a straight edge.
    """
    height, width = canvas.shape[:2]
    u0, v0 = max(int(math.floor(box_px[0])) - 1, 0), max(int(math.floor(box_px[1])) - 1, 0)
    u1, v1 = min(int(math.ceil(box_px[2])) + 2, width), min(int(math.ceil(box_px[3])) + 2, height)
    if u0 >= u1 or v0 >= v1:
        return
    vv, uu = np.mgrid[v0:v1, u0:u1].astype(np.float32)
    coverage = np.clip(inside_px(uu, vv) + 0.5, 0.0, 1.0).astype(np.float32)
    patch = canvas[v0:v1, u0:u1]
    colour = np.asarray(value, dtype=np.float32)
    if patch.ndim == 3:
        coverage = coverage[:, :, None]
    patch *= 1.0 - coverage
    patch += coverage * colour
