"""Find circular obstacles in an overhead camera image (OpenCV).

Pipeline:

1. scale check: the obstacle radius range in pixels (:func:`radius_range_px`) must start at
   :data:`MIN_RADIUS_PX` or more and its smallest disc must fit in the image, so that a wrong
   scale is refused before any filtering (and no filter grows with a tiny scale);
2. contrast images, each zero on the floor and positive on an obstacle, so that both obstacle
   kinds go through the same steps:

   * ``dark``: ``1 - gray / floor`` and ``bright``: ``1 - floor / gray``, where ``floor`` is
     the floor brightness under each pixel (:func:`floor_brightness`, objects up to the
     largest radius removed); the ratio cancels lighting gradients and vignetting, and both
     are 1 - (darker / brighter), so a dark obstacle and its bright-on-dark mirror score alike;
     when both kinds are searched, a candidate must also differ from the local median
     (:func:`median_floor`) by half the threshold, so that the floor between bright obstacles
     is not taken for a dark one; edges of bright obstacles are located on
     ``gray / floor - 1``, which is linear in the grey level;
   * ``colour`` (when the obstacle colour is given): each pixel's colour divided by the local
     floor brightness (:func:`median_floor`, so lighting cancels), projected onto the line
     from the floor's colour (the image median) to the obstacle's, 0 on the floor and 1 on
     the obstacle; this separates colours of equal brightness;

3. candidates: connected regions above ``min_contrast`` after a light Gaussian smoothing;
   regions smaller than half the smallest obstacle radius are counted as specks (dirt, sensor
   noise) and go no further;
4. each candidate is re-thresholded at half its own contrast (95th percentile of the region),
   which puts the outline near the edge whatever the obstacle's contrast; every point of the
   outline is moved along the contrast gradient to the sub-pixel position of the steepest
   contrast change (the edge of a blurred step), which is where a blurred edge really is;
5. circles are fitted to these edge points (:func:`planning.perception.circle_fitting.fit_circles`):
   one per disc, so touching or overlapping discs come apart, each from the visible part of
   its outline; where one region holds several circles (discs that touch or overlap), each
   is then refitted to edge positions measured on radial profiles of the edge image around
   it (:func:`_refine_circle`), leaving out the profiles near where another disc's outline
   crosses it and keeping, inside another disc, the step of a disc lying on top;
6. each circle must have a radius in range, lie inside the image and be filled by the
   region; edge points no circle explains are reported as an unexplained outline.

Nothing is dropped silently: every candidate or circle that fails a step is a
:class:`RejectedCandidate` with its reason. Output positions are in the world frame of
:class:`planning.perception.calibration.PixelCalibration` (x right, y up, metres).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from planning.errors import PlanningInputError, require_numbers
from planning.perception.calibration import PixelCalibration
from planning.perception.circle_fitting import CircleFit, arc_fraction, fit_circle, fit_circles

CONTRASTS = ("dark", "bright", "either")
MIN_RADIUS_PX = 2.0
"""Smallest obstacle radius (px) whose edge can be fitted; a finer scale is needed below it."""

REJECTION_REASONS = (
    "radius_below_min",
    "radius_above_max",
    "cut_by_border",
    "not_filled",
    "no_circular_outline",
    "outline_unexplained",
    "below_half_contrast",
    "gap_between_obstacles",
    "deep_overlap",
    "partial_outline",
)
"""Reasons a candidate is rejected; see :class:`RejectedCandidate`."""

# Edge search along the gradient: +- 3 px around the outline, in quarter pixels.
_SEARCH_PX = 3.0
_SEARCH_STEP_PX = 0.25
_MIN_CHROMA_DISTANCE = 0.03
# The candidate threshold is at least this many standard deviations of the smoothed contrast
# image's noise, so that sensor noise on a dark floor does not make candidates.
_NOISE_FACTOR = 5.0
# An obstacle whose edge points lie on obstacles of the other contrast for this share is the
# floor enclosed between them.
_GAP_SHARE = 0.5
# Largest share of the smaller disc's area two circles of one region may have in common.
_MAX_OVERLAP_SHARE = 0.5
# A region's only circle must lie on at least this share of the region's edge points.
_MIN_LONE_SHARE = 0.5
# Edge points on no circle, more than this many, are reported as an unexplained outline (the
# visible sliver of a disc hidden between others has a few tens).
_MIN_LEFTOVER_POINTS = 8
# Refit of each circle on radial profiles (:func:`_refine_circle`): profiles closer than this
# to another circle of the region are left out (px); each spans this much either side of the
# circle (px); its edge may lie this far from the circle (px); its levels are averaged over
# the profiles within this arc length (px); its step must be this share of the median step
# on the floor side; the refit turns linear (Huber) beyond this residual (px).
_CLEARANCE_PX = 4.0
_PROFILE_HALF_PX = 4.0
_PROFILE_TOLERANCE_PX = 3.0
_LEVEL_ARC_PX = 3.0
_MIN_STEP_SHARE = 0.2
_HUBER_PX = 0.5


@dataclass(frozen=True)
class DetectionConfig:
    """How obstacles look and the filters they must pass.

    Attributes:
        contrast: ``"dark"`` (darker than the floor), ``"bright"`` (brighter) or ``"either"``;
            not used when ``obstacle_rgb`` is given.
        obstacle_rgb: Colour of the obstacles as imaged under the scene's light (R, G, B,
            0-255), or None to find them by brightness contrast; a colour whose chromaticity
            equals the floor's is refused.
        min_contrast: Candidate threshold on the contrast image: 1 - (darker / brighter) for
            brightness contrast (0.25: a quarter darker than the floor, or the floor a quarter
            darker than the obstacle) or the fraction of the way from the floor's
            chromaticity to the obstacle's.
        min_radius_m: Smallest obstacle radius reported (m).
        max_radius_m: Largest obstacle radius reported (m); also the size of the objects the
            floor estimate removes.
        min_arc_fraction: Smallest fraction of a circle's circumference its edge points must
            cover (1 for a lone disc; an overlapped disc shows only part of its outline).
        min_fill: Smallest fraction of a circle's interior that must lie in its region (rejects
            arcs fitted to the outline of non-circular shapes).
        edge_tolerance_px: Largest distance of an edge point from its circle (px).
        smoothing_px: Standard deviation of the Gaussian smoothing of the contrast image (px).
        background_downsample: Downsampling factor of the floor estimate (speed).
    """

    contrast: str = "either"
    obstacle_rgb: tuple[int, int, int] | None = None
    min_contrast: float = 0.25
    min_radius_m: float = 0.05
    max_radius_m: float = 0.8
    min_arc_fraction: float = 1.0 / 3.0
    min_fill: float = 0.9
    edge_tolerance_px: float = 1.5
    smoothing_px: float = 1.0
    background_downsample: int = 4

    def __post_init__(self) -> None:
        if self.contrast not in CONTRASTS:
            raise PlanningInputError(f"contrast must be one of {CONTRASTS}, got {self.contrast!r}")
        if self.obstacle_rgb is not None:
            rgb = tuple(self.obstacle_rgb)
            if len(rgb) != 3 or not all(
                isinstance(c, (int, np.integer)) and not isinstance(c, bool) and 0 <= c <= 255
                for c in rgb
            ):
                raise PlanningInputError(
                    f"obstacle_rgb must be three integers 0-255, got {self.obstacle_rgb!r}"
                )
        if not 0.0 < self.min_contrast < 1.0:
            raise PlanningInputError(f"min_contrast must be in (0, 1), got {self.min_contrast}")
        if not (
            math.isfinite(self.min_radius_m)
            and math.isfinite(self.max_radius_m)
            and 0.0 < self.min_radius_m < self.max_radius_m
        ):
            raise PlanningInputError(
                f"need 0 < min_radius_m < max_radius_m, got {self.min_radius_m}, "
                f"{self.max_radius_m}"
            )
        for name in ("min_arc_fraction", "min_fill"):
            value = getattr(self, name)
            if not 0.0 < value <= 1.0:
                raise PlanningInputError(f"{name} must be in (0, 1], got {value}")
        require_numbers(self, ("edge_tolerance_px", "smoothing_px"), positive=True)
        if self.background_downsample < 1:
            raise PlanningInputError(
                f"background_downsample must be >= 1, got {self.background_downsample}"
            )


@dataclass(frozen=True)
class DetectedObstacle:
    """One detected obstacle.

    Attributes:
        x_m: Centre x in the world frame (m).
        y_m: Centre y in the world frame (m).
        radius_m: Radius (m).
        contrast: ``"dark"``, ``"bright"`` or ``"colour"``: the contrast image it was found in.
        arc_fraction: Fraction of its circumference seen as edge (1 for a lone disc).
        edge_rms_m: Root-mean-square distance of its edge points from the circle (m).
    """

    x_m: float
    y_m: float
    radius_m: float
    contrast: str
    arc_fraction: float
    edge_rms_m: float


@dataclass(frozen=True)
class RejectedCandidate:
    """A candidate region or fitted circle that is not reported as an obstacle.

    Attributes:
        x_m: Centre x of the circle, or of the region or edge points, world frame (m).
        y_m: Centre y (m).
        size_m: The circle's radius, or the region's equivalent radius sqrt(area / pi) (m).
        contrast: The contrast image it came from (as in :class:`DetectedObstacle`).
        reason: One of :data:`REJECTION_REASONS`: ``radius_below_min`` /
            ``radius_above_max`` (circle outside the radius range), ``cut_by_border`` (circle
            not inside the image), ``not_filled`` (circle interior not covered by the region),
            ``no_circular_outline`` (no circle covers enough of the region's outline),
            ``outline_unexplained`` (part of a region's outline fits no circle; the circles
            found on the rest are reported separately), ``below_half_contrast`` (part of a
            candidate fainter than half the contrast of the rest of it),
            ``gap_between_obstacles`` (a circle whose edge lies on obstacles of the other
            contrast: the floor enclosed between them), ``deep_overlap`` (a circle covering
            more than half of a smaller one's area, or the reverse, in the same region: the
            one with less of its outline in view is rejected, as a disc more than half hidden,
            or the outer edge of a shadow round an obstacle), ``partial_outline`` (the only
            circle of its region lies on less than half of the region's outline: a
            non-circular blob, such as a shadow's crescent, with a circular piece).
        detail: The measured value behind the reason, in words.
    """

    x_m: float
    y_m: float
    size_m: float
    contrast: str
    reason: str
    detail: str


@dataclass(frozen=True)
class DetectionReport:
    """Everything one detection run found.

    Attributes:
        obstacles: Accepted obstacles, sorted by x then y.
        rejected: Candidates and circles that failed a filter, with reasons.
        specks: Regions above the contrast threshold smaller than half the smallest obstacle
            radius (not candidates).
        radius_range_px: Radius range searched (px): the configured range, its top cut to
            half the shorter image side.
    """

    obstacles: tuple[DetectedObstacle, ...]
    rejected: tuple[RejectedCandidate, ...]
    specks: int
    radius_range_px: tuple[float, float]


def load_image(path: str | os.PathLike[str]) -> np.ndarray:
    """Read an image file as 8-bit BGR (a grayscale file gives three equal channels).

    Raises:
        PlanningInputError: If the file is missing, empty or not a decodable image.
    """
    file_path = Path(path)
    if not file_path.is_file():
        raise PlanningInputError(f"image {file_path} does not exist or is not a file")
    if file_path.stat().st_size == 0:
        raise PlanningInputError(f"image {file_path} is empty (0 bytes)")
    try:
        data = np.fromfile(file_path, dtype=np.uint8)
    except OSError as error:
        raise PlanningInputError(f"cannot read image {file_path}: {error}") from error
    # The failure is reported by the exception below; keep OpenCV's own log line off stderr.
    log_level = cv2.utils.logging.getLogLevel()
    cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_SILENT)
    try:
        image = cv2.imdecode(data, cv2.IMREAD_COLOR)
    finally:
        cv2.utils.logging.setLogLevel(log_level)
    if image is None or image.size == 0:
        raise PlanningInputError(f"image {file_path} cannot be decoded as an image")
    return image


def radius_range_px(
    calibration: PixelCalibration, config: DetectionConfig, image_shape: tuple[int, ...]
) -> tuple[float, float]:
    """The obstacle radius range in pixels for an image, checked against the image.

    Args:
        calibration: Scale of the image.
        config: The radius range in metres.
        image_shape: Shape of the image array, (height, width[, channels]).

    Returns:
        (smallest, largest) radius (px); the largest is cut to half the shorter image side, as
        a larger disc cannot lie inside the image.

    Raises:
        PlanningInputError: If the smallest radius is below :data:`MIN_RADIUS_PX` pixels, or
            its disc does not fit in the image; the message names the scale.
    """
    scale = calibration.metres_per_pixel
    height, width = int(image_shape[0]), int(image_shape[1])
    low = config.min_radius_m / scale
    if low < MIN_RADIUS_PX:
        raise PlanningInputError(
            f"metres_per_pixel {scale:g} makes the smallest obstacle radius "
            f"({config.min_radius_m:g} m) {low:.3g} px, below the {MIN_RADIUS_PX:g} px an edge "
            "fit needs: give the image's true scale or a larger smallest radius"
        )
    fit = 0.5 * min(height, width)
    if low > fit:
        raise PlanningInputError(
            f"metres_per_pixel {scale:g} makes the smallest obstacle radius "
            f"({config.min_radius_m:g} m) {low:.3g} px, too large for the {width} x {height} px "
            f"image (at most {fit:g} px): give the image's true scale or a smaller radius range"
        )
    return (low, min(config.max_radius_m / scale, fit))


def find_obstacles(
    image: np.ndarray, calibration: PixelCalibration, config: DetectionConfig | None = None
) -> DetectionReport:
    """Detect circular obstacles and report the rejected candidates; see the module docstring.

    Args:
        image: 8-bit grayscale (H, W) or BGR (H, W, 3) image from an overhead camera; BGR is
            needed for a colour model.
        calibration: Pixel-to-metre calibration of the image.
        config: Appearance and filters; defaults to ``DetectionConfig()``.

    Returns:
        The accepted obstacles, the rejected candidates and the speck count.

    Raises:
        PlanningInputError: If the image is not an 8-bit grayscale or BGR array of at least
            8 x 8 pixels, the scale does not suit it (:func:`radius_range_px`), or a colour
            model is asked of a grayscale image or has the floor's chromaticity.
    """
    config = config or DetectionConfig()
    gray = _grayscale(image)
    radii_px = radius_range_px(calibration, config, gray.shape)
    finder = _Finder(gray.shape, calibration, config, radii_px)
    for name, contrast, edge, noise in _contrast_images(image, gray, radii_px[1], config):
        finder.search(name, contrast, edge, noise)
    finder.drop_gaps()
    obstacles = sorted(finder.obstacles, key=lambda o: (o.x_m, o.y_m))
    return DetectionReport(tuple(obstacles), tuple(finder.rejected), finder.specks, radii_px)


def detect_obstacles(
    image: np.ndarray, calibration: PixelCalibration, config: DetectionConfig | None = None
) -> list[DetectedObstacle]:
    """The accepted obstacles of :func:`find_obstacles`, sorted by x then y."""
    return list(find_obstacles(image, calibration, config).obstacles)


def floor_brightness(
    gray: np.ndarray, max_radius_px: float, downsample: int, obstacles: str = "dark"
) -> np.ndarray:
    """Floor brightness under each pixel, with objects up to ``max_radius_px`` removed.

    Grey morphology with a disc a quarter larger than the largest obstacle, on a downsampled
    and smoothed copy, smoothed again and scaled back up: for dark obstacles a closing (removes
    dark objects) then an opening (removes bright ones), for bright obstacles the opposite
    order. The obstacles' own kind goes first so that neighbouring obstacles are removed one by
    one rather than merged by the other operation into a mass too large to remove.

    Args:
        gray: 8-bit grayscale image.
        max_radius_px: Radius of the largest object to remove (px).
        downsample: Work on an image this many times smaller (speed).
        obstacles: ``"dark"`` or ``"bright"``: the kind of obstacle searched for.

    Returns:
        float32 array of the image's shape, grey levels.
    """
    height, width = gray.shape
    small_size = (max(1, width // downsample), max(1, height // downsample))
    small = cv2.resize(gray, small_size, interpolation=cv2.INTER_AREA).astype(np.float32)
    small = cv2.GaussianBlur(small, (0, 0), 1.0)
    kernel_px = 2 * math.ceil(1.25 * max_radius_px / downsample) + 1
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (kernel_px, kernel_px))
    order = (cv2.MORPH_CLOSE, cv2.MORPH_OPEN)
    for operation in order if obstacles == "dark" else order[::-1]:
        small = cv2.morphologyEx(small, operation, kernel, borderType=cv2.BORDER_REPLICATE)
    floor = cv2.GaussianBlur(small, (0, 0), 0.25 * kernel_px)
    return cv2.resize(floor, (width, height), interpolation=cv2.INTER_LINEAR)


def median_floor(gray: np.ndarray, max_radius_px: float, downsample: int) -> np.ndarray:
    """Local median brightness in a window of twice the largest obstacle radius (float32).

    The floor wherever obstacles cover less than half of the window; used to tell which side
    of an edge is floor when obstacles may be darker or brighter than it.
    """
    height, width = gray.shape
    small_size = (max(1, width // downsample), max(1, height // downsample))
    small = cv2.resize(gray, small_size, interpolation=cv2.INTER_AREA)
    kernel_px = 2 * math.ceil(2.0 * max_radius_px / downsample) + 1
    median = cv2.medianBlur(small, kernel_px).astype(np.float32)
    median = cv2.GaussianBlur(median, (0, 0), 0.1 * kernel_px)
    return np.maximum(cv2.resize(median, (width, height), interpolation=cv2.INTER_LINEAR), 1.0)


def _contrast_images(
    image: np.ndarray, gray: np.ndarray, max_radius_px: float, config: DetectionConfig
) -> list[tuple[str, np.ndarray, np.ndarray, np.ndarray]]:
    """The (name, contrast image, edge image, noise) searched (module docstring).

    Both images are float32, zero on the floor and positive on an obstacle. The contrast image
    is bounded by 1 and is thresholded; the edge image is linear in the grey level (the same
    for dark obstacles, ``gray / floor - 1`` for bright ones) so that the steepest change of a
    blurred edge stays where the edge is. The noise is the standard deviation of the smoothed
    contrast image's noise under each pixel.
    """
    if config.obstacle_rgb is not None:
        colour = _colour_contrast(image, gray, max_radius_px, config)
        noise = np.float32(_noise_sigma(colour, config.smoothing_px))
        return [("colour", colour, colour, np.full_like(colour, noise))]
    level = np.maximum(gray.astype(np.float32), 1.0)
    noise_grey = _noise_sigma(gray.astype(np.float32), config.smoothing_px)
    images = []
    # Searching both kinds, the floor is also told by a local median, so that the floor
    # between bright obstacles is not taken for dark ones (nor the reverse).
    median = None
    if config.contrast == "either":
        median = median_floor(gray, max_radius_px, config.background_downsample)
    for name in ("dark", "bright"):
        if config.contrast not in (name, "either"):
            continue
        floor = floor_brightness(gray, max_radius_px, config.background_downsample, name)
        ratio = level / np.maximum(floor, 1.0)
        if name == "dark":
            contrast = np.maximum(1.0 - ratio, -1.0)
            edge = contrast
        else:
            contrast, edge = np.maximum(1.0 - 1.0 / ratio, -1.0), ratio - 1.0
        if median is not None:
            relative = level / median if name == "dark" else median / level
            contrast = np.where(relative < 1.0 - 0.5 * config.min_contrast, contrast, 0.0)
        # Contrast noise at a floor pixel: grey-level noise over the floor brightness.
        noise = (noise_grey / np.maximum(floor, 1.0)).astype(np.float32)
        images.append((name, contrast.astype(np.float32), edge.astype(np.float32), noise))
    return images


def _colour_contrast(
    image: np.ndarray, gray: np.ndarray, max_radius_px: float, config: DetectionConfig
) -> np.ndarray:
    """Colour contrast image: 0 on the floor's colour, 1 on the obstacle's (module docstring)."""
    array = np.asarray(image)
    rgb = tuple(config.obstacle_rgb)
    if array.ndim != 3:
        raise PlanningInputError(
            f"a colour model (obstacle_rgb {rgb}) needs a BGR image, got shape {array.shape}"
        )
    # Colour divided by the local floor brightness: linear in the pixel values (so a blurred
    # edge keeps its place) and free of lighting gradients.
    light = median_floor(gray, max_radius_px, config.background_downsample)
    normalised = array.astype(np.float32) / light[:, :, None]
    step = max(1, gray.size // 50_000)
    floor = np.median(normalised.reshape(-1, 3)[::step], axis=0)
    target = np.array(rgb[::-1], dtype=np.float32) / float(np.median(gray))
    direction = target - floor
    distance = float(np.linalg.norm(direction / (1.0 + floor.sum())))
    chroma_distance = float(
        np.linalg.norm(target / max(target.sum(), 1e-6) - floor / max(floor.sum(), 1e-6))
    )
    if chroma_distance < _MIN_CHROMA_DISTANCE or distance == 0.0:
        raise PlanningInputError(
            f"obstacle_rgb {rgb} has nearly the floor's chromaticity (distance "
            f"{chroma_distance:.3f} < {_MIN_CHROMA_DISTANCE}): find the obstacles by brightness "
            "contrast instead"
        )
    return ((normalised - floor) @ (direction / float(direction @ direction))).astype(np.float32)


class _Finder:
    """Candidates, edge points, circle fits and filters on one image (module docstring)."""

    def __init__(
        self,
        shape: tuple[int, int],
        calibration: PixelCalibration,
        config: DetectionConfig,
        radii_px: tuple[float, float],
    ) -> None:
        self.height, self.width = shape
        self.calibration = calibration
        self.config = config
        self.radii_px = radii_px
        self.obstacles: list[DetectedObstacle] = []
        self.rejected: list[RejectedCandidate] = []
        self.specks = 0
        self._circles_px: list[tuple[float, float, float]] = []
        self._edges_px: list[np.ndarray] = []

    def search(self, name: str, contrast: np.ndarray, edge: np.ndarray, noise: np.ndarray) -> None:
        """Candidates of one contrast image (above the threshold and ``_NOISE_FACTOR`` times
        the noise); edges located on the matching edge image."""
        smooth = cv2.GaussianBlur(contrast, (0, 0), self.config.smoothing_px)
        edge = cv2.GaussianBlur(edge, (0, 0), self.config.smoothing_px)
        gradient_u = cv2.Sobel(edge, cv2.CV_32F, 1, 0, ksize=3) / 8.0
        gradient_v = cv2.Sobel(edge, cv2.CV_32F, 0, 1, ksize=3) / 8.0
        threshold = np.maximum(self.config.min_contrast, _NOISE_FACTOR * noise)
        seeds = (smooth > threshold).astype(np.uint8)
        count, labels, stats, _ = cv2.connectedComponentsWithStats(seeds, connectivity=8)
        speck_area = math.pi * (0.5 * self.radii_px[0]) ** 2
        margin = int(math.ceil(self.radii_px[1])) + 4
        for label in range(1, count):
            x, y, w, h, area = (int(s) for s in stats[label])
            if area < speck_area:
                self.specks += 1
                continue
            u0, v0 = max(x - margin, 0), max(y - margin, 0)
            u1, v1 = min(x + w + margin, self.width), min(y + h + margin, self.height)
            window = smooth[v0:v1, u0:u1]
            seed = labels[v0:v1, u0:u1] == label
            level = 0.5 * float(np.percentile(window[seed], 95))
            region = (window > level).astype(np.uint8)
            parts, part_labels = cv2.connectedComponents(region, connectivity=8)
            covered = np.zeros_like(seed)
            for part in np.unique(part_labels[seed & (region > 0)]):
                if part == 0:
                    continue
                blob = part_labels == part
                covered |= blob
                self._blob(name, blob, (u0, v0), edge, gradient_u, gradient_v)
            self._uncovered(name, seed & ~covered, (u0, v0), level)

    def _blob(
        self,
        name: str,
        blob: np.ndarray,
        offset: tuple[int, int],
        smooth: np.ndarray,
        gradient_u: np.ndarray,
        gradient_v: np.ndarray,
    ) -> None:
        """Edge points of one region, the circles through them, and their filters."""
        mask = blob.astype(np.uint8)
        contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        outline = max(contours, key=len)[:, 0, :].astype(np.float32) + np.float32(offset)
        points, normals = _edge_points(outline, smooth, gradient_u, gradient_v)
        area_px = float(mask.sum())
        centre = outline.mean(axis=0)
        if len(points) < 6:
            self._reject(name, centre, math.sqrt(area_px / math.pi), "no_circular_outline",
                         f"{len(points)} edge points")  # fmt: skip
            return
        low, high = self.radii_px
        circles, leftover = fit_circles(
            points,
            normals,
            radius_range_px=(0.5 * low, max(1.5 * high, 2.0 * math.sqrt(area_px / math.pi))),
            tolerance_px=self.config.edge_tolerance_px,
            min_arc_fraction=self.config.min_arc_fraction,
        )
        if not circles:
            self._reject(name, centre, math.sqrt(area_px / math.pi), "no_circular_outline",
                         f"no circle covers {self.config.min_arc_fraction:.2f} of its outline "
                         f"within {self.config.edge_tolerance_px:g} px")  # fmt: skip
            return
        kept: list[CircleFit] = []
        for circle in sorted(circles, key=lambda c: -c.arc_fraction):
            share = max((_overlap_share(circle, other) for other in kept), default=0.0)
            if share > _MAX_OVERLAP_SHARE:
                self._reject(name, np.array([circle.u_px, circle.v_px]), circle.radius_px,
                             "deep_overlap", f"{share:.2f} of the smaller disc under another "
                             "circle with more of its outline in view")  # fmt: skip
                continue
            kept.append(circle)
        if len(kept) > 1:  # discs that touch or overlap: each refitted to its own visible arc
            kept = [_refine_circle(c, [o for o in kept if o is not c], smooth) for c in kept]
        lone_outline = len(points) if len(kept) == 1 else None
        for circle in kept:
            self._circle(name, circle, points[circle.inliers], mask, offset, lone_outline)
        if len(leftover) > _MIN_LEFTOVER_POINTS:
            self._reject(name, points[leftover].mean(axis=0),
                         math.sqrt(area_px / math.pi), "outline_unexplained",
                         f"{len(leftover)} of {len(points)} edge points on no circle")  # fmt: skip

    def _circle(
        self,
        name: str,
        circle: CircleFit,
        edge_px: np.ndarray,
        mask: np.ndarray,
        offset: tuple[int, int],
        lone_outline: int | None = None,
    ) -> None:
        """Filter one fitted circle and record it as an obstacle or a rejection
        (``lone_outline``: the region's edge-point count when the circle is its only one)."""
        u, v, radius = circle.u_px, circle.v_px, circle.radius_px
        if self._duplicate(u, v, radius):
            return
        low, high = self.radii_px
        scale = self.calibration.metres_per_pixel
        centre = np.array([u, v])
        if radius < low:
            reason, detail = (
                "radius_below_min",
                f"radius {radius * scale:.3f} m < {low * scale:g} m",
            )
        elif radius > high:
            reason, detail = (
                "radius_above_max",
                f"radius {radius * scale:.3f} m > {high * scale:g} m",
            )
        elif (
            u - radius < -0.5
            or v - radius < -0.5
            or u + radius > self.width - 0.5
            or (v + radius > self.height - 0.5)
        ):
            reason, detail = "cut_by_border", "the circle is not inside the image"
        elif lone_outline is not None and len(edge_px) < _MIN_LONE_SHARE * lone_outline:
            reason, detail = (
                "partial_outline",
                f"the region's one circle lies on {len(edge_px)} of its {lone_outline} edge points",
            )
        else:
            fill = _fill_fraction(mask, (u - offset[0], v - offset[1]), radius - 1.5)
            if fill < self.config.min_fill:
                reason, detail = "not_filled", f"{fill:.2f} of its interior in the region"
            else:
                self._circles_px.append((u, v, radius))
                self._edges_px.append(edge_px)
                x_m, y_m = self.calibration.pixel_to_world(u, v, self.height)
                self.obstacles.append(DetectedObstacle(x_m, y_m, radius * scale, name,
                                                       circle.arc_fraction,
                                                       circle.rms_px * scale))  # fmt: skip
                return
        self._reject(name, centre, radius, reason, detail)

    def drop_gaps(self) -> None:
        """Reject obstacles whose edge lies on obstacles of the other contrast (floor pockets
        enclosed by a cluster, found when both contrasts are searched)."""
        tolerance = self.config.edge_tolerance_px
        gaps = []
        for index, (obstacle, edge) in enumerate(zip(self.obstacles, self._edges_px, strict=True)):
            on_others = np.zeros(len(edge), dtype=bool)
            for other, (u, v, radius) in zip(self.obstacles, self._circles_px, strict=True):
                if other.contrast != obstacle.contrast:
                    distance = np.hypot(edge[:, 0] - u, edge[:, 1] - v)
                    on_others |= np.abs(distance - radius) <= tolerance
            if on_others.mean() >= _GAP_SHARE:
                gaps.append((index, on_others.mean()))
        for index, share in reversed(gaps):
            obstacle = self.obstacles.pop(index)
            u, v, radius = self._circles_px.pop(index)
            self._edges_px.pop(index)
            self._reject(obstacle.contrast, np.array([u, v]), radius, "gap_between_obstacles",
                         f"{share:.2f} of its edge on obstacles of the other contrast")  # fmt: skip

    def _uncovered(
        self, name: str, rest: np.ndarray, offset: tuple[int, int], level: float
    ) -> None:
        """Report the part of a candidate left out by its half-contrast regions, if sizeable."""
        rest = cv2.erode(rest.astype(np.uint8), np.ones((3, 3), np.uint8))
        count, _, stats, centroids = cv2.connectedComponentsWithStats(rest, connectivity=8)
        for label in range(1, count):
            area = float(stats[label, cv2.CC_STAT_AREA])
            radius = math.sqrt(area / math.pi)
            if radius >= 0.5 * self.radii_px[0]:
                centre = centroids[label] + np.asarray(offset, dtype=float)
                self._reject(name, centre, radius, "below_half_contrast",
                             f"fainter than the contrast {level:.2f}")  # fmt: skip

    def _duplicate(self, u: float, v: float, radius: float) -> bool:
        """Whether an obstacle was already found there (from another candidate or contrast
        image)."""
        return any(
            math.hypot(u - a, v - b) < 0.3 * min(radius, r) and abs(radius - r) < 0.3 * r
            for a, b, r in self._circles_px
        )

    def _reject(
        self, name: str, centre_px: np.ndarray, size_px: float, reason: str, detail: str
    ) -> None:
        x_m, y_m = self.calibration.pixel_to_world(
            float(centre_px[0]), float(centre_px[1]), self.height
        )
        size_m = size_px * self.calibration.metres_per_pixel
        self.rejected.append(RejectedCandidate(x_m, y_m, size_m, name, reason, detail))


def _noise_sigma(image: np.ndarray, smoothing_px: float) -> float:
    """Standard deviation of the noise of ``image`` (float32) after the Gaussian smoothing of
    ``smoothing_px``, in the image's units (robust, from the pixel residuals).

    The residual of each pixel from a 2 px Gaussian average is mostly noise (the floor covers
    most pixels); its median absolute value gives the pixel noise, and white noise smoothed by
    a Gaussian of sigma s px keeps 1 / (2 sqrt(pi) s) of it.
    """
    step = max(1, image.size // 100_000)
    residual = (image - cv2.GaussianBlur(image, (0, 0), 2.0)).reshape(-1)[::step]
    pixel = 1.4826 * float(np.median(np.abs(residual))) / 0.93
    return pixel * min(1.0, 1.0 / (2.0 * math.sqrt(math.pi) * smoothing_px))


def _edge_points(
    outline: np.ndarray, smooth: np.ndarray, gradient_u: np.ndarray, gradient_v: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Sub-pixel edge points and outward normals of an outline (module docstring, step 4).

    Each outline pixel is moved along the contrast gradient to the maximum of the contrast's
    fall-off within +- 3 px (parabola through the three samples around the largest one); points
    without a clear interior maximum are dropped.
    """
    iu, iv = outline[:, 0].astype(int), outline[:, 1].astype(int)
    gradient = np.column_stack([gradient_u[iv, iu], gradient_v[iv, iu]])
    magnitude = np.hypot(gradient[:, 0], gradient[:, 1])
    keep = magnitude > 1e-6
    outline, normals = outline[keep], -gradient[keep] / magnitude[keep, None]
    steps = np.arange(-_SEARCH_PX, _SEARCH_PX + 1e-9, _SEARCH_STEP_PX, dtype=np.float32)
    map_u = (outline[:, 0, None] + steps[None, :] * normals[:, 0, None]).astype(np.float32)
    map_v = (outline[:, 1, None] + steps[None, :] * normals[:, 1, None]).astype(np.float32)
    samples = cv2.remap(smooth, map_u, map_v, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    fall = samples[:, :-2] - samples[:, 2:]  # contrast drop over two steps, centred
    peak = np.argmax(fall, axis=1)
    rows = np.arange(len(fall))
    inner = (peak > 0) & (peak < fall.shape[1] - 1)
    peak_c = np.clip(peak, 1, fall.shape[1] - 2)
    left, mid, right = fall[rows, peak_c - 1], fall[rows, peak_c], fall[rows, peak_c + 1]
    curvature = left - 2.0 * mid + right
    good = inner & (mid > 0) & (curvature < 0)
    shift = np.where(good, 0.5 * (left - right) / np.where(curvature < 0, curvature, -1.0), 0.0)
    t = steps[1 + peak_c] + shift * _SEARCH_STEP_PX
    points = outline + t[:, None] * normals
    return points[good].astype(float), normals[good].astype(float)


def _refine_circle(circle: CircleFit, others: list[CircleFit], edge: np.ndarray) -> CircleFit:
    """The circle refitted to edge positions measured on radial profiles of ``edge``.

    Profiles of ``edge`` (the contrast image whose steps are the obstacle edges) are sampled
    along the circle's radius about every pixel of its circumference, ``_PROFILE_HALF_PX``
    either side of it. Profiles within ``_CLEARANCE_PX`` of another circle of the region are
    left out: where two discs' outlines cross, blur mixes their edges. The edge position on a
    profile is its start plus the area under it scaled between its inner level H and its
    outer level L, sum((f - L) / (H - L)) * step: for any symmetric blur this is where the step
    is, and it averages the noise of every sample rather than resting on the few around a
    gradient peak. The levels are averaged over the profiles within ``_LEVEL_ARC_PX`` along
    the circle (they change slowly, with light and shadow). A profile is used if its step
    H - L is at least ``_MIN_STEP_SHARE`` of the median step on the floor side and its edge
    lies within ``_PROFILE_TOLERANCE_PX`` of the circle; inside another disc this keeps the edge of
    a disc lying on top (its own step against the other's level) and drops the hidden part
    of one lying underneath (no step). The circle is refitted to the positions with Huber
    loss, twice; the first fit is kept if fewer than 6 profiles are usable or they cover less
    than half of the arc the first fit was made on.

    Args:
        circle: A circle fitted to the region's outline (pixels).
        others: The other circles of the same region.
        edge: Smoothed edge image the outline was located on (float32).

    Returns:
        The refitted circle, with the first fit's inliers and arc fraction.
    """
    u, v, radius = circle.u_px, circle.v_px, circle.radius_px
    count = max(24, int(round(2.0 * math.pi * radius)))
    angles = np.linspace(-math.pi, math.pi, count, endpoint=False)
    half = min(_PROFILE_HALF_PX, 0.8 * radius)
    steps = np.arange(-half, half + 1e-9, _SEARCH_STEP_PX, dtype=np.float32)
    ends = max(2, int(round(1.0 / _SEARCH_STEP_PX)))
    height, width = edge.shape
    centre_radius = (u, v, radius)
    points = np.zeros((0, 2))
    for _ in range(2):
        cu, cv, cr = centre_radius
        cos, sin = np.cos(angles), np.sin(angles)
        ring_u, ring_v = cu + cr * cos, cv + cr * sin
        clear = np.ones(count, dtype=bool)
        floor_side = np.ones(count, dtype=bool)
        for other in others:
            distance = np.hypot(ring_u - other.u_px, ring_v - other.v_px) - other.radius_px
            clear &= np.abs(distance) >= _CLEARANCE_PX
            floor_side &= distance > 0.0
        rho = (cr + steps)[None, :]
        map_u = (cu + rho * cos[:, None]).astype(np.float32)
        map_v = (cv + rho * sin[:, None]).astype(np.float32)
        clear &= (
            (map_u.min(axis=1) >= 0) & (map_u.max(axis=1) <= width - 1)
            & (map_v.min(axis=1) >= 0) & (map_v.max(axis=1) <= height - 1)
        )  # fmt: skip
        samples = cv2.remap(edge, map_u, map_v, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        # Averaging over neighbours stays on one side of another disc's outline: those on
        # either side are at least twice the clearance apart.
        gap = np.abs(np.angle(np.exp(1j * (angles[:, None] - angles[None, :]))))
        near = ((gap * cr <= _LEVEL_ARC_PX) & clear[None, :]).astype(np.float32)
        weight = np.maximum(near.sum(axis=1), 1.0)
        high = near @ samples[:, :ends].mean(axis=1) / weight
        low = near @ samples[:, -ends:].mean(axis=1) / weight
        step = high - low
        reference = np.abs(step[clear & floor_side])
        if reference.size == 0:
            return circle
        usable = clear & (np.abs(step) >= _MIN_STEP_SHARE * float(np.median(reference)))
        usable &= np.abs(step) > 1e-6
        share = (samples - low[:, None]) / np.where(usable, step, 1.0)[:, None]
        position = (
            cr + steps[0] + (share[:, :-1] + share[:, 1:]).sum(axis=1) * (0.5 * _SEARCH_STEP_PX)
        )
        usable &= np.abs(position - cr) <= _PROFILE_TOLERANCE_PX
        if usable.sum() < 6:
            return circle
        points = np.column_stack([cu + position * cos, cv + position * sin])[usable]
        if arc_fraction(points, (cu, cv), cr) < 0.5 * circle.arc_fraction:
            return circle
        centre_radius = fit_circle(points, huber_px=_HUBER_PX)
    u, v, radius = centre_radius
    residual = np.hypot(points[:, 0] - u, points[:, 1] - v) - radius
    return CircleFit(u, v, radius, circle.inliers, circle.arc_fraction,
                     float(np.sqrt(np.mean(residual**2))))  # fmt: skip


def _overlap_share(a: CircleFit, b: CircleFit) -> float:
    """Area common to two circles as a share of the smaller one's area."""
    distance = math.hypot(a.u_px - b.u_px, a.v_px - b.v_px)
    r1, r2 = sorted((a.radius_px, b.radius_px))
    if distance >= r1 + r2:
        return 0.0
    if distance <= r2 - r1:
        return 1.0
    # Lens area of two intersecting circles.
    alpha = math.acos(np.clip((distance**2 + r1**2 - r2**2) / (2 * distance * r1), -1, 1))
    beta = math.acos(np.clip((distance**2 + r2**2 - r1**2) / (2 * distance * r2), -1, 1))
    lens = r1**2 * (alpha - math.sin(2 * alpha) / 2) + r2**2 * (beta - math.sin(2 * beta) / 2)
    return lens / (math.pi * r1**2)


def _fill_fraction(mask: np.ndarray, centre_px: tuple[float, float], radius_px: float) -> float:
    """Share of the pixels within ``radius_px`` of ``centre_px`` that are set in ``mask``."""
    if radius_px <= 0.5:
        return 1.0
    height, width = mask.shape
    u, v = centre_px
    u0, u1 = max(int(u - radius_px), 0), min(int(u + radius_px) + 2, width)
    v0, v1 = max(int(v - radius_px), 0), min(int(v + radius_px) + 2, height)
    vv, uu = np.mgrid[v0:v1, u0:u1]
    inside = (uu - u) ** 2 + (vv - v) ** 2 <= radius_px**2
    total = int(np.count_nonzero(inside))
    return float(np.count_nonzero(mask[v0:v1, u0:u1][inside])) / total if total else 0.0


def _grayscale(image: np.ndarray) -> np.ndarray:
    array = np.asarray(image)
    if array.dtype != np.uint8:
        raise PlanningInputError(f"the image must be 8-bit, got dtype {array.dtype}")
    if array.ndim == 3 and array.shape[2] == 3:
        array = cv2.cvtColor(array, cv2.COLOR_BGR2GRAY)
    if array.ndim != 2 or min(array.shape) < 8:
        raise PlanningInputError(
            f"the image must be grayscale or BGR of at least 8 x 8 pixels, got shape {array.shape}"
        )
    return array
