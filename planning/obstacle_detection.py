"""Find dark circular obstacles in an overhead camera image (OpenCV).

Pipeline:

1. grayscale;
2. flat-field: estimate the floor brightness by a grey morphological closing (dark objects up
   to ``max_radius_m`` are removed) on a downsampled, smoothed copy, then divide, which cancels
   lighting gradients and vignetting;
3. threshold: a pixel is obstacle if darker than ``darkness_threshold`` times the local floor;
   soft shadows darken the floor by less than that and drop out here;
4. external contours; a contour touching the image border is dropped (its circle is cut);
5. filters: the equivalent radius ``sqrt(area / pi)`` must lie in [min_radius_m, max_radius_m]
   (rejects dirt and noise) and the circularity ``4 pi area / perimeter^2`` must reach
   ``min_circularity`` (rejects strips, merged blobs and shadow fragments);
6. centre from the blob's image moments and radius from its pixel area, converted to metres
   with :class:`planning.calibration.PixelCalibration` (world frame, x right, y up).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from planning.calibration import PixelCalibration
from planning.errors import PlanningInputError


@dataclass(frozen=True)
class DetectionConfig:
    """Detection thresholds.

    Attributes:
        darkness_threshold: Obstacle pixels are darker than this fraction of the local floor.
        min_radius_m: Smallest obstacle radius reported (m).
        max_radius_m: Largest obstacle radius reported; also the size the floor estimate
            removes, so larger dark regions are treated as floor (m).
        min_circularity: Smallest ``4 pi area / perimeter^2`` accepted (1 for a disc).
        background_downsample: Downsampling factor of the floor estimate.
    """

    darkness_threshold: float = 0.45
    min_radius_m: float = 0.05
    max_radius_m: float = 0.6
    min_circularity: float = 0.8
    background_downsample: int = 4

    def __post_init__(self) -> None:
        if not 0.0 < self.darkness_threshold < 1.0:
            raise PlanningInputError(
                f"darkness_threshold must be in (0, 1), got {self.darkness_threshold}"
            )
        if not 0.0 < self.min_radius_m < self.max_radius_m:
            raise PlanningInputError(
                f"need 0 < min_radius_m < max_radius_m, got {self.min_radius_m}, "
                f"{self.max_radius_m}"
            )
        if not 0.0 < self.min_circularity <= 1.0:
            raise PlanningInputError(
                f"min_circularity must be in (0, 1], got {self.min_circularity}"
            )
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
        circularity: ``4 pi area / perimeter^2`` of the contour (dimensionless).
    """

    x_m: float
    y_m: float
    radius_m: float
    circularity: float


def load_image(path: str | os.PathLike[str]) -> np.ndarray:
    """Read an image file as 8-bit grayscale.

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
        image = cv2.imdecode(data, cv2.IMREAD_GRAYSCALE)
    finally:
        cv2.utils.logging.setLogLevel(log_level)
    if image is None or image.size == 0:
        raise PlanningInputError(f"image {file_path} cannot be decoded as an image")
    return image


def detect_obstacles(
    image: np.ndarray, calibration: PixelCalibration, config: DetectionConfig | None = None
) -> list[DetectedObstacle]:
    """Detect circular obstacles; see the module docstring for the pipeline.

    Args:
        image: 8-bit grayscale (H, W) or BGR (H, W, 3) image from an overhead camera.
        calibration: Pixel-to-metre calibration of the image.
        config: Thresholds; defaults to ``DetectionConfig()``.

    Returns:
        The obstacles sorted by x then y; empty if there are none.

    Raises:
        PlanningInputError: If the image is not an 8-bit grayscale or BGR array of at least
            8 x 8 pixels.
    """
    config = config or DetectionConfig()
    gray = _grayscale(image)
    scale = calibration.metres_per_pixel
    max_radius_px = config.max_radius_m / scale
    min_radius_px = config.min_radius_m / scale
    floor = floor_brightness(gray, max_radius_px, config.background_downsample)
    mask = (gray.astype(np.float32) < config.darkness_threshold * floor).astype(np.uint8)
    contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    height, width = gray.shape
    found = []
    for contour in contours:
        x, y, w, h = cv2.boundingRect(contour)
        if x == 0 or y == 0 or x + w == width or y + h == height:
            continue
        blob = np.zeros((h, w), dtype=np.uint8)
        cv2.drawContours(blob, [contour], -1, 1, thickness=cv2.FILLED, offset=(-x, -y))
        moments = cv2.moments(blob, binaryImage=True)
        area_px = moments["m00"]
        radius_px = math.sqrt(area_px / math.pi)
        if not min_radius_px <= radius_px <= max_radius_px:
            continue
        circularity = 4.0 * math.pi * area_px / max(cv2.arcLength(contour, True), 1.0) ** 2
        if circularity < config.min_circularity:
            continue
        u = x + moments["m10"] / area_px
        v = y + moments["m01"] / area_px
        x_m, y_m = calibration.pixel_to_world(u, v, height)
        found.append(DetectedObstacle(x_m, y_m, radius_px * scale, min(circularity, 1.0)))
    return sorted(found, key=lambda o: (o.x_m, o.y_m))


def floor_brightness(gray: np.ndarray, max_radius_px: float, downsample: int) -> np.ndarray:
    """Floor brightness under each pixel, with dark objects up to ``max_radius_px`` removed.

    Args:
        gray: 8-bit grayscale image.
        max_radius_px: Radius of the largest dark object to remove (px).
        downsample: Work on an image this many times smaller (speed).

    Returns:
        float32 array of the image's shape, grey levels.
    """
    height, width = gray.shape
    small_size = (max(1, width // downsample), max(1, height // downsample))
    small = cv2.resize(gray, small_size, interpolation=cv2.INTER_AREA).astype(np.float32)
    small = cv2.GaussianBlur(small, (0, 0), 1.0)
    kernel_px = 2 * math.ceil(1.25 * max_radius_px / downsample) + 1
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (kernel_px, kernel_px))
    closed = cv2.morphologyEx(small, cv2.MORPH_CLOSE, kernel, borderType=cv2.BORDER_REPLICATE)
    closed = cv2.GaussianBlur(closed, (0, 0), 0.25 * kernel_px)
    return cv2.resize(closed, (width, height), interpolation=cv2.INTER_LINEAR)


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
