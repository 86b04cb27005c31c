"""Self-contained meshcat replays (``Meshcat.StaticHtml()``) of Cassie poses and motions."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pydrake.geometry import (
    Box,
    Cylinder,
    Meshcat,
    MeshcatVisualizer,
    MeshcatVisualizerParams,
    Rgba,
    Role,
    Sphere,
)
from pydrake.math import RigidTransform, RotationMatrix

from cassie_model.builder import make_plant_with_scene_graph

GROUND_COLOR = np.array([0.55, 0.6, 0.65, 1.0])


ARROW_COLOR = Rgba(0.9, 0.35, 0.1, 1.0)
ARROW_HEIGHT_M = 1.25
"""Height of a command arrow's tail above the ground (m)."""
CYLINDER_COLOR = np.array([0.25, 0.25, 0.3, 1.0])
GROUND_MARGIN_M = 2.0


def replay_html(
    times_s: Sequence[float],
    positions: np.ndarray,
    *,
    variant: str = "fixed",
    meshcat=None,
    arrows_W: np.ndarray | None = None,
    cylinders_W: Sequence[tuple[float, float, float, float]] = (),
) -> str:
    """Meshcat HTML that plays Cassie through ``positions`` (one column per time).

    A single column gives a still pose. The ground is drawn at z = 0, at least 6 m square and
    covering the pelvis path with a 2 m margin; the camera aims at the middle of the path.

    Args:
        times_s: increasing sample times (s).
        positions: (nq, len(times_s)) generalized positions of the ``variant`` model.
        variant: model variant the positions belong to.
        meshcat: a ``Meshcat`` to reuse (one is started on localhost otherwise).
        arrows_W: optional (len(times_s), 3) world vectors (e.g. a commanded velocity, m/s
            drawn as m) shown as an arrow above the pelvis at each time.
        cylinders_W: upright cylinders standing on the ground (e.g. obstacles), each
            (centre x, centre y, radius, height) in metres, world frame; the ground covers them.
    """
    positions = np.asarray(positions, dtype=float)
    builder, plant, scene_graph = make_plant_with_scene_graph(variant=variant)
    xy = positions[4:6]
    low = np.minimum(xy.min(axis=1) - GROUND_MARGIN_M, -3.0)
    high = np.maximum(xy.max(axis=1) + GROUND_MARGIN_M, 3.0)
    for k, (x, y, radius, height) in enumerate(cylinders_W):
        low = np.minimum(low, [x - radius - 0.5, y - radius - 0.5])
        high = np.maximum(high, [x + radius + 0.5, y + radius + 0.5])
        plant.RegisterVisualGeometry(
            plant.world_body(), RigidTransform([x, y, height / 2]), Cylinder(radius, height),
            f"cylinder_{k}", CYLINDER_COLOR,
        )  # fmt: skip
    centre, size = (low + high) / 2, high - low
    plant.RegisterVisualGeometry(
        plant.world_body(), RigidTransform([*centre, -0.01]), Box(*size, 0.02), "ground",
        GROUND_COLOR,
    )  # fmt: skip
    plant.Finalize()
    meshcat = meshcat if meshcat is not None else Meshcat()
    meshcat.Delete()
    meshcat.SetProperty("/Grid", "visible", False)
    meshcat.SetProperty("/Axes", "visible", False)
    middle = (xy.min(axis=1) + xy.max(axis=1)) / 2
    spread = float(np.ptp(xy, axis=1).max()) if xy.shape[1] > 1 else 0.0
    distance = 1.0 + 0.6 * spread
    meshcat.SetCameraPose(camera_in_world=[middle[0] + 0.6 * distance, middle[1] - distance,
                                           1.0 + 0.4 * spread],
                          target_in_world=[middle[0], middle[1], 0.55])  # fmt: skip
    params = MeshcatVisualizerParams(role=Role.kIllustration, publish_period=1 / 60)
    visualizer = MeshcatVisualizer.AddToBuilder(builder, scene_graph, meshcat, params)
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    visualizer.StartRecording(set_transforms_while_recording=False)
    for t, q in zip(times_s, positions.T, strict=True):
        context.SetTime(float(t))
        plant.SetPositions(plant_context, q)
        diagram.ForcedPublish(context)
    visualizer.StopRecording()
    if arrows_W is not None:
        _record_arrows(meshcat, visualizer.get_mutable_recording(), times_s, positions, arrows_W)
    visualizer.PublishRecording()
    return meshcat.StaticHtml()


def _record_arrows(meshcat, animation, times_s, positions, arrows_W) -> None:
    """Key an arrow (a shaft scaled to the vector's length, and a ball at its head) into the
    recording at each time; a zero vector shows the ball alone."""
    meshcat.SetObject("/command/shaft", Cylinder(0.015, 1.0), ARROW_COLOR)
    meshcat.SetObject("/command/head", Sphere(0.04), ARROW_COLOR)
    fps = animation.frames_per_second()
    for t, q, vector in zip(times_s, positions.T, np.asarray(arrows_W, dtype=float), strict=True):
        frame = int(round(float(t) * fps))
        length = float(np.linalg.norm(vector))
        z = np.array([0.0, 0.0, 1.0])
        axis = vector / length if length > 1e-9 else z
        rotation = RotationMatrix.MakeFromOneVector(axis, 2)
        tail = np.array([q[4], q[5], ARROW_HEIGHT_M])
        animation.SetTransform(frame, "/command", RigidTransform(rotation, tail))
        animation.SetTransform(frame, "/command/shaft", RigidTransform([0, 0, length / 2]))
        animation.SetProperty(frame, "/command/shaft", "scale", [1.0, 1.0, max(length, 1e-3)])
        animation.SetTransform(frame, "/command/head", RigidTransform([0, 0, length]))
