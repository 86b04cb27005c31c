"""Self-contained meshcat replays (``Meshcat.StaticHtml()``) of Cassie poses and motions."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pydrake.geometry import Box, Meshcat, MeshcatVisualizer, MeshcatVisualizerParams, Role
from pydrake.math import RigidTransform

from cassie_model.builder import make_plant_with_scene_graph

GROUND_COLOR = np.array([0.55, 0.6, 0.65, 1.0])


def replay_html(
    times_s: Sequence[float], positions: np.ndarray, *, variant: str = "fixed", meshcat=None
) -> str:
    """Meshcat HTML that plays Cassie through ``positions`` (one column per time).

    A single column gives a still pose. The ground is drawn at z = 0.

    Args:
        times_s: increasing sample times (s).
        positions: (nq, len(times_s)) generalized positions of the ``variant`` model.
        variant: model variant the positions belong to.
        meshcat: a ``Meshcat`` to reuse (one is started on localhost otherwise).
    """
    positions = np.asarray(positions, dtype=float)
    builder, plant, scene_graph = make_plant_with_scene_graph(variant=variant)
    plant.RegisterVisualGeometry(
        plant.world_body(), RigidTransform([0, 0, -0.01]), Box(6, 6, 0.02), "ground", GROUND_COLOR
    )
    plant.Finalize()
    meshcat = meshcat if meshcat is not None else Meshcat()
    meshcat.Delete()
    meshcat.SetProperty("/Grid", "visible", False)
    meshcat.SetProperty("/Axes", "visible", False)
    meshcat.SetCameraPose(camera_in_world=[1.1, -1.5, 1.0], target_in_world=[0.0, 0.0, 0.55])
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
    visualizer.PublishRecording()
    return meshcat.StaticHtml()
