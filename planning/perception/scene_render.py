"""Overhead camera renders of the simulated scene with Drake's VTK renderer (robot-free).

The scene is a light grey ground plane (top face at z = 0) and the obstacles as dark upright
cylinders of one given height standing on it; the robot is not drawn. An ``RgbdSensor`` with
a ``RenderEngineVtk`` pinhole camera looks straight down from ``camera.height_m`` above the
centre of the scene's bounds, lit by VTK's default headlight (a directional light along the
optical axis: the top faces and the ground are lit evenly, the cylinder sides, seen edge-on,
stay dark). The image covers the bounds plus ``camera.margin_m`` on every side.

Camera frame: optical axis -z of the world, image u along world +x and v along world -y, so
the image is the planning frame seen from above, as
:class:`planning.perception.calibration.PixelCalibration` expects (nadir at the image centre,
square pixels).

Calibration. A straight-down pinhole camera at height H with focal length f (px) maps the
horizontal plane at height z linearly, (H - z) / f metres per pixel. Seen from above, a pole of
height h and radius r at ground distance d from the nadir is the convex hull of its bottom
disc (plane z = 0) and its top disc (z = h); the calibration is the one of the pole's
half-height plane z = h / 2, so the two discs appear at d (1 -+ h / (2H)) with radii
r (1 -+ h / (2H)) to first order in h / H: their mean, which the detector's centroid and area
measure, is the true pole. What is left is the hull's stretch delta = d h / H along the radius
from the nadir, which biases the area radius by about delta / pi and the centre by O(delta^2 / r).
The camera is therefore high with a narrow field of view (default 500 m, 1.7 degrees across a
15 m image): for the 14 m x 3 m run scenes (d <= 7.2 m) and 1 m poles, delta <= 1.5 cm and the
radius bias <= 5 mm; a taller camera shrinks it further. Depth precision does not matter (only
the colour image is used); the clipping range hugs the scene.

Drake 1.51's VTK camera puts the principal point (center_x, center_y) at pixel coordinates
(center_x - 0.5, center_y - 0.5) of the calibration's convention (pixel centres at integers;
measured by rendering a disc under the nadir), so the camera's principal point is set to
(width / 2, height / 2) (px) to put the nadir at the image centre (width / 2 - 0.5,
height / 2 - 0.5).

The shipped slalom scene's example, ``docs/slalom_drake_render.png``, is made from the
repository root by::

    from planning.perception.scene_render import write_scene_render
    write_scene_render("planning/scenes/slalom.yaml", "docs/slalom_drake_render.png")
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from planning.errors import PlanningInputError, require_numbers
from planning.paths.scene import Bounds, Circle, load_scene
from planning.perception.calibration import PixelCalibration
from planning.perception.obstacle_image import ObstacleImage, write_png

GROUND_RGBA = (0.7, 0.7, 0.7, 1.0)
OBSTACLE_RGBA = (0.1, 0.1, 0.1, 1.0)


@dataclass(frozen=True)
class OverheadCamera:
    """A pinhole camera looking straight down at the centre of the scene's bounds.

    Attributes:
        metres_per_pixel: Ground sampling distance at the poles' half-height plane (m/px).
        height_m: Height of the camera above the ground (m); see the module docstring for the
            parallax it leaves.
        margin_m: Ground shown around the scene's bounds on every side (m).
    """

    metres_per_pixel: float = 0.01
    height_m: float = 500.0
    margin_m: float = 0.5

    def __post_init__(self) -> None:
        require_numbers(self, ("metres_per_pixel", "height_m"), positive=True)
        require_numbers(self, ["margin_m"], positive=False)


def render_scene(
    obstacles_m: Sequence[Circle],
    bounds: Bounds,
    *,
    pole_height_m: float = 1.0,
    camera: OverheadCamera | None = None,
    ground_rgba: Sequence[float] = GROUND_RGBA,
    obstacle_rgba: Sequence[float] = OBSTACLE_RGBA,
) -> ObstacleImage:
    """Render the ground and the obstacles (upright cylinders) from an overhead camera.

    Args:
        obstacles_m: Obstacles (x, y, radius) in the world frame, metres.
        bounds: Scene rectangle (x_min, x_max, y_min, y_max), metres; the image covers it
            plus ``camera.margin_m`` and is centred on it.
        pole_height_m: Height of every cylinder (m).
        camera: Camera; defaults to ``OverheadCamera()``.
        ground_rgba: Diffuse colour of the ground plane (RGBA in [0, 1]).
        obstacle_rgba: Diffuse colour of the cylinders (RGBA in [0, 1]).

    Returns:
        The 8-bit BGR image (H, W, 3), its calibration (exact at the poles' half-height
        plane) and ``obstacles_m`` as the ground truth.

    Raises:
        PlanningInputError: If the bounds are empty, the pole height is not in
            (0, camera height / 10], or an obstacle has a radius <= 0 or is not inside the
            image with a 4 px margin.
    """
    camera = camera or OverheadCamera()
    x_min, x_max, y_min, y_max = (float(b) for b in bounds)
    if not (x_max > x_min and y_max > y_min):
        raise PlanningInputError(f"bounds {tuple(bounds)} are empty")
    if not (math.isfinite(pole_height_m) and 0.0 < pole_height_m <= 0.1 * camera.height_m):
        raise PlanningInputError(
            f"pole_height_m must be in (0, {0.1 * camera.height_m:g}] (a tenth of the camera "
            f"height), got {pole_height_m}"
        )
    scale = camera.metres_per_pixel
    width_px = math.ceil((x_max - x_min + 2 * camera.margin_m) / scale - 1e-9)
    height_px = math.ceil((y_max - y_min + 2 * camera.margin_m) / scale - 1e-9)
    centre = (0.5 * (x_min + x_max), 0.5 * (y_min + y_max))
    calibration = PixelCalibration(
        scale, (centre[0] - 0.5 * width_px * scale, centre[1] - 0.5 * height_px * scale)
    )
    truth = tuple((float(x), float(y), float(r)) for x, y, r in obstacles_m)
    for index, (x_m, y_m, radius_m) in enumerate(truth):
        if not radius_m > 0.0:
            raise PlanningInputError(f"obstacle {index} has radius {radius_m} <= 0")
        u, v = calibration.world_to_pixel(x_m, y_m, height_px)
        margin = radius_m / scale + 4.0
        if not (margin <= u <= width_px - margin and margin <= v <= height_px - margin):
            raise PlanningInputError(
                f"obstacle {index} {(x_m, y_m, radius_m)} is not inside the "
                f"{width_px} x {height_px} px image with a 4 px margin"
            )
    rgb = _render_rgb(
        truth, centre, (width_px, height_px), pole_height_m, camera, ground_rgba, obstacle_rgba
    )
    return ObstacleImage(np.ascontiguousarray(rgb[:, :, ::-1]), calibration, truth)


def render_scene_file(
    path: str | os.PathLike[str],
    *,
    pole_height_m: float = 1.0,
    camera: OverheadCamera | None = None,
) -> ObstacleImage:
    """:func:`render_scene` of the ``obstacles`` and ``bounds`` of a scene YAML file.

    The file is a scene (:func:`planning.paths.scene.load_scene`) or a run scene; its start, goal,
    bounds, robot radius and obstacles are read and checked as a scene's.

    Raises:
        PlanningInputError: If the file cannot be read or is not a valid scene.
    """
    truth = load_scene(path=path, allow_unknown=True)
    obstacles, box = truth.obstacles, truth.bounds
    return render_scene(obstacles, box, pole_height_m=pole_height_m, camera=camera)


def write_scene_render(
    scene_path: str | os.PathLike[str],
    image_path: str | os.PathLike[str],
    *,
    pole_height_m: float = 1.0,
    camera: OverheadCamera | None = None,
) -> Path:
    """Render a scene YAML file (:func:`render_scene_file`) and write the PNG atomically."""
    rendered = render_scene_file(scene_path, pole_height_m=pole_height_m, camera=camera)
    return write_png(image_path, rendered.image_bgr)


def random_obstacles(
    rng: np.random.Generator,
    bounds: Bounds = (0.0, 12.0, -1.5, 1.5),
    *,
    count_range: tuple[int, int] = (0, 6),
    radius_range_m: tuple[float, float] = (0.1, 0.3),
    min_gap_m: float = 0.1,
) -> tuple[Circle, ...]:
    """Seeded non-overlapping obstacles (x, y, radius) inside ``bounds`` (metres).

    The count is drawn from the inclusive ``count_range``; fewer are returned if they do not
    fit after 200 tries each.
    """
    x_min, x_max, y_min, y_max = bounds
    count = int(rng.integers(count_range[0], count_range[1] + 1))
    placed: list[Circle] = []
    for _ in range(200 * max(count, 1)):
        if len(placed) == count:
            break
        radius = float(rng.uniform(*radius_range_m))
        x = float(rng.uniform(x_min + radius, x_max - radius))
        y = float(rng.uniform(y_min + radius, y_max - radius))
        if all(math.hypot(x - a, y - b) > radius + r + min_gap_m for a, b, r in placed):
            placed.append((x, y, radius))
    return tuple(placed)


def _render_rgb(
    obstacles: Sequence[Circle],
    centre: tuple[float, float],
    size_px: tuple[int, int],
    pole_height_m: float,
    camera: OverheadCamera,
    ground_rgba: Sequence[float],
    obstacle_rgba: Sequence[float],
) -> np.ndarray:
    """The RGB image (H, W, 3) of the RgbdSensor's colour port."""
    from pydrake.geometry import (
        Box,
        ClippingRange,
        ColorRenderCamera,
        Cylinder,
        DepthRange,
        DepthRenderCamera,
        MakeRenderEngineVtk,
        RenderCameraCore,
        RenderEngineVtkParams,
        SceneGraph,
    )
    from pydrake.math import RigidTransform, RotationMatrix
    from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.sensors import CameraInfo, RgbdSensor

    width_px, height_px = size_px
    height = camera.height_m
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    scene_graph.AddRenderer("vtk", MakeRenderEngineVtk(RenderEngineVtkParams()))
    world = plant.world_body()
    extent = 2.0 * camera.metres_per_pixel * max(width_px, height_px) + 2.0
    plant.RegisterVisualGeometry(
        world,
        RigidTransform([centre[0], centre[1], -0.01]),
        Box(extent, extent, 0.02),
        "ground",
        np.asarray(ground_rgba, dtype=float),
    )
    for index, (x_m, y_m, radius_m) in enumerate(obstacles):
        plant.RegisterVisualGeometry(
            world,
            RigidTransform([x_m, y_m, 0.5 * pole_height_m]),
            Cylinder(radius_m, pole_height_m),
            f"obstacle_{index}",
            np.asarray(obstacle_rgba, dtype=float),
        )
    plant.Finalize()
    focal_px = (height - 0.5 * pole_height_m) / camera.metres_per_pixel
    # Principal point (W/2, H/2) px: VTK renders it at (W/2 - 0.5, H/2 - 0.5) in
    # the calibration's pixel-centre convention, the image centre (module docstring).
    info = CameraInfo(width_px, height_px, focal_px, focal_px, width_px / 2, height_px / 2)
    near, far = height - pole_height_m - 1.0, height + 1.0
    core = RenderCameraCore("vtk", info, ClippingRange(near, far), RigidTransform())
    # Camera axes in the world: x -> +x (image u), y -> -y (image v downwards), z -> -z (down).
    X_WC = RigidTransform(RotationMatrix(np.diag([1.0, -1.0, -1.0])), [*centre, height])
    with _quiet_drake():  # depth beyond the 16-bit depth image's 65 m: unused here
        sensor = builder.AddSystem(
            RgbdSensor(
                SceneGraph.world_frame_id(),
                X_WC,
                ColorRenderCamera(core, False),
                DepthRenderCamera(core, DepthRange(near + 0.5, far - 0.5)),
            )
        )
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    image = sensor.color_image_output_port().Eval(sensor.GetMyContextFromRoot(context))
    return np.array(image.data[:, :, :3], dtype=np.uint8)


@contextlib.contextmanager
def _quiet_drake() -> Iterator[None]:
    logger = logging.getLogger("drake")
    level = logger.level
    logger.setLevel(logging.ERROR)
    try:
        yield
    finally:
        logger.setLevel(level)
